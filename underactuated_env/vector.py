"""A native numpy-batched vector env: N arms stepped by one call of :func:`integrator.step`.

    envs = gym.make_vec("Underactuated2R-v0", num_envs=1024, vectorization_mode="vector_entry_point")

Same dynamics (:mod:`.integrator`), observations and task rules (:mod:`.task`) as
:class:`Underactuated2REnv`: sub-env ``i`` reset with ``seed + i`` follows the trajectory of a
single env reset with that seed and fed the same actions (bit for bit with the compiled
integrator, to rounding with the numpy one; tested). After the integrator, a step is one loop
compiled by numba from the task's rule functions (:mod:`.vector_kernel`) where numba is
installed, else the same rules as numpy calls; the two are tested equal bit for bit. On the
compiled path, with at least ``2 PARALLEL_ROWS`` sub-envs, integrator, loop and observation run
on slices of the rows at once, one per thread (:func:`underactuated_env.integrator.get_num_threads`,
by default the CPUs this process may use; :mod:`.parallel`); every row's result is the same bits.
``UNDERACTUATED_ENV_THREADS=1`` (or ``integrator.set_num_threads(1)``) keeps every step on the calling
thread, e.g. with one process per core.

Autoreset mode: ``AutoresetMode.NEXT_STEP`` (Gymnasium 1.x's default): after a sub-env
terminates or truncates, the next ``step`` resets it, ignores its action and returns its
first observation with reward 0 and ``terminated = truncated = False``. Truncation is at
``max_episode_steps`` (taken from the registration, 2400 steps).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numpy.typing import ArrayLike, NDArray

from underactuated_env import dynamics, integrator, vector_kernel
from underactuated_env.env import Underactuated2REnv
from underactuated_env.parallel import split_rows
from underactuated_env.task import clip_action, goal_to_obs, state_to_obs
from underactuated_env.validation import action_array, check_seed, nonnegative_int

__all__ = ["Underactuated2RVectorEnv"]

POOL_DRAWS = 1 << 20
"""Uniform draws the vector env keeps ahead over all its sub-envs (8 MB at most; see ``_draw``)."""
MAX_POOLED_RESETS = 8
"""Resets a sub-env draws ahead at most."""
PARALLEL_ROWS = 2048
"""Sub-envs per thread below which a step runs as one slice (``python -m benchmarks.bench_env --split-sizes``)."""


class Underactuated2RVectorEnv(VectorEnv[NDArray[np.float32], NDArray[np.float32], NDArray[Any]]):
    """``num_envs`` Underactuated2R envs in arrays: state ``(N, 4)``, goal ``(N, 2)``.

    Accepts the single env's keyword arguments (validated the same way) plus ``num_envs``
    and ``max_episode_steps``. ``render_mode`` is not supported.
    """

    metadata: dict[str, Any] = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}  # noqa: RUF012

    def __init__(self, num_envs: int = 1, max_episode_steps: int | None = None, **env_kwargs: Any) -> None:
        num_envs = nonnegative_int("num_envs", num_envs)
        if num_envs < 1:
            raise ValueError(f"num_envs must be an int >= 1, got {num_envs!r}")
        if max_episode_steps is not None:
            max_episode_steps = nonnegative_int("max_episode_steps", max_episode_steps)
            if max_episode_steps < 1:
                raise ValueError(f"max_episode_steps must be an int >= 1 or None, got {max_episode_steps!r}")
        if env_kwargs.get("render_mode") is not None:
            raise ValueError("the vector env does not render; use the single env for frames")
        self._template = Underactuated2REnv(**env_kwargs)  # validates the arguments
        t = self._template
        if t.disturbed:
            raise ValueError(
                "the native vector env simulates the nominal plant only; for disturbances (plant_K_range, "
                "actuator_noise, observation_noise, delays, impulses, elbow_friction) use "
                'gym.make_vec(..., vectorization_mode="sync") over single envs'
            )
        self.num_envs = num_envs
        self.max_episode_steps = max_episode_steps
        self.K, self.dt, self.u_max, self.max_velocity = t.K, t.dt, t.u_max, t.max_velocity
        self.single_observation_space = t.observation_space
        self.single_action_space = t.action_space
        self.observation_space = batch_space(t.observation_space, num_envs)
        self.action_space = batch_space(t.action_space, num_envs)
        self.state = np.zeros((num_envs, 4))
        self.goal = np.zeros((num_envs, 2))
        self._goal_obs = np.zeros((num_envs, 4), dtype=np.float32)
        self._goal_seen = np.zeros((num_envs, 2))  # the goals _goal_obs was made from
        # scratch reused every step: fresh arrays this size page-fault on every step (glibc hands them back)
        self._K_rows = np.full(num_envs, self.K)
        self._u, self._next = np.empty(num_envs), np.empty((num_envs, 4))
        self._angles, self._sin, self._cos = np.empty(2 * num_envs), np.empty(2 * num_envs), np.empty(2 * num_envs)
        self.steps = np.zeros(num_envs, dtype=np.int64)
        self._needs_reset = np.zeros(num_envs, dtype=bool)
        self._rngs: list[np.random.Generator] = [seeding.np_random()[0] for _ in range(num_envs)]
        self._pooled = int(np.clip(POOL_DRAWS // (num_envs * t.draws_per_reset), 1, MAX_POOLED_RESETS))
        self._pool = np.empty((num_envs, self._pooled, t.draws_per_reset))
        self._used = np.full(num_envs, self._pooled)  # resets taken from each row of the pool: all, none left
        self.task = t.task

    # ------------------------------------------------------------------ helpers
    def _draw(self, indices: NDArray[np.intp]) -> None:
        """Reset the sub-envs ``indices``, each from its own generator, drawing exactly what the single env draws.

        A generator's ``random(j k)`` gives the numbers of ``j`` calls of ``random(k)``, in order, so each
        sub-env draws several resets ahead in one call (its row of ``_pool``) and later resets take the
        next ``k`` of them: one call per sub-env every few resets instead of one per reset, the same starts.
        """
        if len(indices) == 0:
            return
        t = self._template
        used = self._used[indices]
        empty = used == self._pooled
        for i in indices[empty]:
            self._pool[i] = self._rngs[i].random(self._pool.shape[1:])  # fills in order: random(j k), reshaped
        used[empty] = 0
        self._used[indices] = used + 1
        r = self._pool[indices, used]  # (m, draws_per_reset)
        q1, q2, dq1, dq2, g1, g2 = t.scale_draws(*r.T)  # the single env's arithmetic, on columns
        drawn = np.empty((len(indices), 6))
        drawn[:, 0], drawn[:, 1], drawn[:, 2], drawn[:, 3], drawn[:, 4], drawn[:, 5] = q1, q2, g1, g2, dq1, dq2
        drawn[:, :4] = dynamics.wrap_angle(drawn[:, :4])  # one call for all four angles
        self.state[indices] = drawn[:, [0, 1, 4, 5]]
        self.goal[indices] = drawn[:, 2:4]
        self.steps[indices] = 0
        self._goal_changed(indices)

    def _obs(self) -> NDArray[np.float32]:
        """Observations ``(N, 10)`` of every sub-env (:func:`underactuated_env.task.state_to_obs`)."""
        if not vector_kernel.AVAILABLE:
            return state_to_obs(self.state, self.goal, self.max_velocity)
        if not np.array_equal(self.goal, self._goal_seen):  # goals set by hand since (a public array)
            self._goal_changed()
        obs = np.empty((self.num_envs, 10), dtype=np.float32)
        self._encode_rows(0, self.num_envs, obs)
        return obs

    def _encode_rows(self, lo: int, hi: int, obs: NDArray[np.float32]) -> None:
        """``obs (hi - lo, 10)`` = the compiled observation of rows ``lo..hi-1`` (goal columns refreshed)."""
        angles, sin, cos = self._angles[2 * lo : 2 * hi], self._sin[2 * lo : 2 * hi], self._cos[2 * lo : 2 * hi]
        vector_kernel.angles(self.state[lo:hi], angles)
        integrator.sincos(angles, out=(sin, cos))
        vector_kernel.encode(sin, cos, self.state[lo:hi], self._goal_obs[lo:hi], self.max_velocity, obs)

    def _goal_changed(self, rows: NDArray[np.intp] | slice = slice(None)) -> None:
        """Refresh the goal's observation columns (6-9, fixed over an episode) of the sub-envs ``rows``."""
        goal = self.goal[rows]
        self._goal_obs[rows] = goal_to_obs(goal)
        self._goal_seen[rows] = goal

    def _errors(self, rows: NDArray[np.intp] | slice = slice(None)) -> NDArray[np.float64]:
        """Errors ``(len(rows), 4)``: wrapped angle errors and velocities of the sub-envs ``rows``."""
        e = self.state[rows].copy()
        e[:, 0], e[:, 1] = self.task.angle_errors(e[:, 0], e[:, 1], self.goal[rows, 0], self.goal[rows, 1])
        return e

    def set_goal_range(self, goal_range: float | None) -> None:
        """As :meth:`Underactuated2REnv.set_goal_range`, for every sub-env's later resets."""
        self._template.set_goal_range(goal_range)

    def set_init_velocity_range(self, init_velocity_range: float) -> None:
        """As :meth:`Underactuated2REnv.set_init_velocity_range`, for every sub-env's later resets."""
        self._template.set_init_velocity_range(init_velocity_range)

    # ------------------------------------------------------------------ API
    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every sub-env; ``seed`` int gives sub-env i the seed ``seed + i``.

        ``options`` may hold ``"state"`` ``(N, 4)`` or ``(4,)`` and ``"goal"`` ``(N, 2)`` or ``(2,)``.
        """
        values = self._reset_options(options)  # every check before anything changes
        seeds = self._reset_seeds(seed)
        if seeds is not None:
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
            self._used[:] = self._pooled  # draws made ahead came from the old generators
        self._draw(np.arange(self.num_envs))
        if "state" in values:
            self.state[:] = values["state"]
        if "goal" in values:
            self.goal[:] = values["goal"]
        self.state[:, :2] = dynamics.wrap_angle(self.state[:, :2])
        self.goal = dynamics.wrap_angle(self.goal)
        self._goal_changed()
        self._needs_reset[:] = False
        return self._obs(), {}

    def _reset_seeds(self, seed: Any) -> list[int | None] | None:
        """``seed`` as one seed per sub-env (``seed + i`` from an int), checked, without side effects."""
        if seed is None:
            return None
        if isinstance(seed, int | np.integer) and not isinstance(seed, bool | np.bool_):
            first = check_seed("seed", seed)
            assert first is not None
            return [first + i for i in range(self.num_envs)]
        if not isinstance(seed, list | tuple):
            raise ValueError(f"seed must be None, an int >= 0 or a list of {self.num_envs} of them, got {seed!r}")
        if len(seed) != self.num_envs:
            raise ValueError(f"seed must list one seed per sub-env ({self.num_envs}), got {len(seed)}")
        return [check_seed(f"seed[{i}]", s) for i, s in enumerate(seed)]

    def _reset_options(self, options: dict[str, Any] | None) -> dict[str, NDArray[np.float64]]:
        """``options["state"]`` as ``(N, 4)`` and ``options["goal"]`` as ``(N, 2)``, checked, without side effects."""
        if options is None:
            return {}
        if not isinstance(options, dict):
            raise ValueError(f"options must be a dict or None, got {options!r}")
        unknown = set(options) - {"state", "goal"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}; expected 'state' and/or 'goal'")
        out = {}
        for key, width in (("state", 4), ("goal", 2)):
            if key not in options:
                continue
            raw = np.asarray(options[key])
            if raw.dtype.kind not in "iuf" or raw.shape not in ((width,), (self.num_envs, width)):
                raise ValueError(
                    f"options[{key!r}] must be {width} numbers or ({self.num_envs}, {width}) of them, "
                    f"got {options[key]!r}"
                )
            value = np.broadcast_to(raw.astype(np.float64), (self.num_envs, width))
            if not np.all(np.isfinite(value)):
                raise ValueError(f"options[{key!r}] must be finite")
            out[key] = value
        if "state" in out and np.any(np.abs(out["state"][:, 2:]) > self.max_velocity):
            raise ValueError(f"options['state'] velocities exceed max_velocity={self.max_velocity}")
        return out

    def step(
        self, actions: ArrayLike
    ) -> tuple[NDArray[np.float32], NDArray[Any], NDArray[Any], NDArray[Any], dict[str, Any]]:
        a = actions if type(actions) is np.ndarray and actions.dtype == np.float64 else action_array("actions", actions)
        if a.shape != (self.num_envs, 1):
            raise ValueError(f"actions must have shape ({self.num_envs}, 1), got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"actions contain NaN or inf at envs {np.flatnonzero(~np.isfinite(a[:, 0])).tolist()}")
        a_clipped = clip_action(a[:, 0])
        resetting = np.flatnonzero(self._needs_reset)
        self._draw(resetting)  # before the step: their rows are frozen in it and score their new start
        np.multiply(a_clipped, self.u_max, out=self._u)
        advance = self._advance_compiled if vector_kernel.AVAILABLE else self._advance_numpy
        obs, e, reward, limit, success, terminated = advance(a_clipped)
        truncated = self._truncated()
        self._autoreset(resetting, reward, terminated, truncated, limit)
        info = {"is_success": success, "errors": e, "velocity_limit_exceeded": limit}
        return obs, reward, terminated, truncated, info

    def _advance_numpy(self, a_clipped: NDArray[np.float64]) -> tuple[NDArray[Any], ...]:
        """The step after the draws in numpy: :mod:`underactuated_env.vector_kernel`'s rules, called on arrays.

        Returns ``(obs (N, 10), errors (N, 4), reward, limit, success, terminated)``; updates :attr:`state`.
        """
        task = self.task
        nxt = integrator.step(self.state, self._u, self._K_rows, self.dt, out=self._next)
        each = np.isfinite(nxt)
        finite = each[:, 0] & each[:, 1] & each[:, 2] & each[:, 3]
        limit = task.velocity_limit(finite, nxt[:, 2], nxt[:, 3])
        moving = finite & ~self._needs_reset
        nxt[:, :2] = dynamics.wrap_angle(nxt[:, :2])
        np.copyto(self.state, nxt, where=moving[:, None])
        e = self._errors()
        success = task.success(e[:, 0], e[:, 1], e[:, 2], e[:, 3])
        reward = task.reward(e[:, 0], e[:, 1], e[:, 2], e[:, 3], a_clipped, limit, success)
        return self._obs(), e, reward, limit, success, task.terminated(limit, success)

    def _advance_compiled(self, a_clipped: NDArray[np.float64]) -> tuple[NDArray[Any], ...]:
        """:meth:`_advance_numpy` as compiled calls on slices of the rows, run at once on several threads.

        Integrator, :func:`underactuated_env.vector_kernel.advance` and the observation of a slice of rows
        (:meth:`_advance_rows`) depend on those rows only; :func:`underactuated_env.parallel.split_rows`
        runs the slices on :func:`underactuated_env.integrator.get_num_threads` threads (the integrator
        then on one thread in each), one slice when there are fewer than ``PARALLEL_ROWS`` rows a thread.
        """
        n = self.num_envs
        if not np.array_equal(self.goal, self._goal_seen):  # goals set by hand since (a public array)
            self._goal_changed()
        outputs = (
            np.empty((n, 10), dtype=np.float32),
            np.empty((n, 4)),
            np.empty(n),
            np.empty(n, dtype=bool),
            np.empty(n, dtype=bool),
            np.empty(n, dtype=bool),
        )
        parts = min(integrator.get_num_threads(), n // PARALLEL_ROWS)
        threads = 1 if parts > 1 else None
        split_rows(lambda lo, hi: self._advance_rows(a_clipped, outputs, threads, lo, hi), n, parts)
        return outputs

    def _advance_rows(
        self, a_clipped: NDArray[np.float64], outputs: tuple[NDArray[Any], ...], threads: int | None, lo: int, hi: int
    ) -> None:
        """Rows ``lo..hi-1`` of :meth:`_advance_compiled`: integrate, advance and observe them into ``outputs``."""
        task, rows = self.task, slice(lo, hi)
        state = self.state[rows]
        nxt = integrator.step_rows(state, self._u[rows], self._K_rows[rows], self.dt, self._next[rows], threads)
        obs, e, reward, limit, success, terminated = (array[rows] for array in outputs)
        vector_kernel.advance(
            nxt,
            state,
            self.goal[rows],
            a_clipped[rows],
            self._needs_reset[rows],
            task.max_velocity,
            task.angle_tolerance,
            task.velocity_tolerance,
            task.terminate_on_success,
            task.reward_weights,
            e,
            reward,
            limit,
            success,
            terminated,
        )
        self._encode_rows(lo, hi, obs)

    def _truncated(self) -> NDArray[np.bool_]:
        self.steps += 1
        if self.max_episode_steps is None:
            return np.zeros(self.num_envs, dtype=bool)
        return self.steps >= self.max_episode_steps

    def _autoreset(
        self,
        resetting: NDArray[np.intp],
        reward: NDArray[np.float64],
        terminated: NDArray[np.bool_],
        truncated: NDArray[np.bool_],
        limit: NDArray[np.bool_],
    ) -> None:
        """NEXT_STEP autoreset: the envs that ended last step restart now, with nothing else happening.

        ``resetting`` were redrawn before the step, which kept their new start (their errors are its
        errors); here their rows of this step's outputs become those of a first observation. ``success`` stays
        as scored on the new start, as the single env's ``reset`` reports ``is_success`` (a start may lie inside
        the tolerances); a reset never terminates.
        """
        if len(resetting):
            self.steps[resetting] = 0
            reward[resetting] = 0.0
            terminated[resetting] = False
            truncated[resetting] = False
            limit[resetting] = False
        self._needs_reset = terminated | truncated
