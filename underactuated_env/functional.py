"""The reduced model as a functional env in JAX: ``Underactuated2RJax-v0`` (the ``[jax]`` extra).

:class:`Underactuated2RFunctional` is Gymnasium's ``FuncEnv`` of the task of ``Underactuated2R-v0``: pure
functions ``initial``, ``transition``, ``observation``, ``reward`` and ``terminal`` of an explicit
:data:`STATE_SIZE` array and :class:`Params`, so ``jax.jit``, ``jax.vmap``, ``jax.lax.scan`` and ``jax.grad`` apply
to them and the same code runs on a CPU, a GPU or a TPU. ``gym.make("Underactuated2RJax-v0")`` and
``gym.make_vec("Underactuated2RJax-v0", num_envs=N, vectorization_mode="vector_entry_point")`` wrap it with
Gymnasium's ``FunctionalJaxEnv`` / ``FunctionalJaxVectorEnv`` (JAX arrays in and out; add
``gymnasium.wrappers.JaxToNumpy`` for numpy); :mod:`underactuated_env.gymnax_env` adapts it to gymnax's
``reset(key, params)`` / ``step(key, state, action, params)``.

One source of truth with the numpy and compiled backends: the elbow substep
(:func:`underactuated_env.integrator.elbow_substep`), the substep rule
(:func:`~underactuated_env.integrator.substep_count`), the exact base step
(:func:`~underactuated_env.integrator.base_step`), the start and goal draw
(:func:`underactuated_env.task.scale_start_and_goal`) and the task's rules (reward, success, velocity
limit, termination) are the same functions, called with ``jax.numpy``. Only the loop differs: a state's
substeps run in a ``lax.fori_loop`` of a fixed length (:attr:`Underactuated2RFunctional.max_substeps`, the
most any state inside the velocity limit needs), masked past the state's own count, so ``vmap`` and
``grad`` see no Python control flow on traced values. In float64 (``jax.config.update("jax_enable_x64",
True)``) a step equals the numpy backend's to rounding (tests/underactuated_env/test_functional.py holds it
to 1e-12); in JAX's default float32 the states drift from float64 as the performance page reports.

Not here: the disturbances of the numpy env (noise, delays, impulses, friction, K mismatch), the fixed-goal
variant (``Underactuated2RPaper-v0``) and rendering. The single env draws its start and goal with numpy's
generator exactly as ``Underactuated2R-v0`` does, so the same seed gives the same episode; ``initial`` (and
the vector env's resets) draws them with ``jax.random``.

State ``(7,)``: q1, q2, dq1, dq2 [rad, rad/s], goal g1, g2 [rad], and whether the last transition hit the
velocity limit (1.0 or 0.0). Observation ``(10,)`` float32, the layout of
:mod:`underactuated_env.task`. Action ``(1,)`` in [-1, 1] (clipped), ``u = a u_max``.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple, cast

import gymnasium as gym
import numpy as np
from gymnasium import spaces

try:
    import jax
    import jax.numpy as jnp
    from gymnasium.envs.functional_jax_env import FunctionalJaxEnv, FunctionalJaxVectorEnv
except ImportError as err:  # the core install has no JAX
    raise ImportError(
        f"Underactuated2RJax-v0 (underactuated_env.functional) needs JAX: pip install 'underactuated-env[jax]' ({err})"
    ) from err
from gymnasium.experimental.functional import FuncEnv
from gymnasium.utils import EzPickle
from gymnasium.vector import AutoresetMode

from underactuated_env.dynamics import one_turn, wrap_angle_with
from underactuated_env.env import DEFAULT_DT, DEFAULT_MAX_VELOCITY, DEFAULT_U_MAX
from underactuated_env.integrator import PHASE_STEP, base_step, elbow_substep, step_speed, substep_count
from underactuated_env.params import DEFAULT_K
from underactuated_env.task import (
    OBS_DIM,
    clip_action,
    reward_rule,
    scale_start_and_goal,
    success_rule,
    terminated_rule,
    velocity_limit_rule,
)

__all__ = [
    "STATE_SIZE",
    "Params",
    "Underactuated2RFunctional",
    "Underactuated2RJaxEnv",
    "Underactuated2RJaxVectorEnv",
    "jax_step",
]


class Params(NamedTuple):
    """The arm and the task (a pytree: every field may be traced). The defaults are ``Underactuated2R-v0``'s."""

    K: float = DEFAULT_K
    dt: float = DEFAULT_DT
    """Control period [s]."""
    u_max: float = DEFAULT_U_MAX
    """Base acceleration at a = 1 [rad/s^2]."""
    max_velocity: float = DEFAULT_MAX_VELOCITY
    """Joint speed bound [rad/s]: beyond it the episode ends."""
    init_velocity_range: float = 0.5
    """Start velocities uniform in [-v, v] [rad/s]."""
    goal_range: float = math.inf
    """Goal within this distance [rad] of the start angles; ``inf``: uniform on the torus."""
    angle_tolerance: float = 1e-3
    velocity_tolerance: float = 1e-3
    terminate_on_success: bool = True
    angle_weight: float = 1.0
    velocity_weight: float = 0.1
    action_weight: float = 0.01
    velocity_limit_penalty: float = 1000.0
    success_bonus: float = 0.0


STATE_SIZE = 7
"""The functional state ``(7,)``: q1, q2, dq1, dq2 [rad, rad/s], the goal g1, g2 [rad], and 1.0 if the last
transition hit the velocity limit (else 0.0). One array, as Gymnasium's ``FunctionalJaxVectorEnv`` needs."""
ARM, GOAL, LIMIT = slice(0, 4), slice(4, 6), 6


def jax_step(state: Any, u: Any, K: Any, dt: Any, max_substeps: int) -> Any:
    """One control period of the reduced model in JAX: ``state (4,)`` -> ``(4,)`` with ``u`` [rad/s^2] held.

    The numpy backend's scheme (:func:`underactuated_env.integrator.step`): ``n`` substeps of the elbow by the
    substep rule, the base exactly. The loop runs ``max_substeps`` times, a substep past ``n`` leaving the
    state as it is; ``n`` above ``max_substeps`` (beyond the velocity limit the bound was made for) is
    capped there.
    """
    q1, q2, dq1, dq2 = state[0], state[1], state[2], state[3]
    n = jnp.minimum(substep_count(step_speed(dq1, dq2, u, dt, jnp), jnp.abs(u), dt, K, PHASE_STEP, jnp), max_substeps)
    h = dt / n

    def substep(i: Any, elbow: tuple[Any, Any]) -> tuple[Any, Any]:
        Q, V = elbow
        nQ, nV = elbow_substep(Q, V, dq1 + (i * h) * u, u, K, h, jnp.sin, jnp.cos)
        return jnp.where(i < n, nQ, Q), jnp.where(i < n, nV, V)

    q2, dq2 = jax.lax.fori_loop(0, max_substeps, substep, (q2, dq2))
    nq1, ndq1 = base_step(q1, dq1, u, dt)
    return jnp.stack([nq1, q2, ndq1, dq2])


def _action(action: Any) -> Any:
    """The clipped normalized action as a scalar of JAX's float type (float64 under x64, as numpy computes u)."""
    return clip_action(jnp.asarray(action, dtype=jnp.result_type(float)).reshape(-1)[0])


class Underactuated2RFunctional(FuncEnv):
    """``Underactuated2R-v0``'s task as Gymnasium's functional env (pure methods of state, params and keys).

    ``max_substeps`` (default: what a state at ``max_velocity`` with ``|u| = u_max`` needs under the default
    params) bounds the substep loop; ``params`` override :class:`Params` fields for :meth:`get_default_params`.
    """

    def __init__(self, max_substeps: int | None = None, **params: Any) -> None:
        unknown = set(params) - set(Params._fields)
        if unknown:
            raise ValueError(f"unknown parameters {sorted(unknown)}; expected some of {list(Params._fields)}")
        self._overrides = params
        super().__init__()
        p = self._params(None)
        for name in ("K", "dt", "u_max", "max_velocity"):
            value = float(getattr(p, name))
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value}")
        if max_substeps is None:
            speed = p.max_velocity + p.u_max * p.dt
            max_substeps = int(substep_count(speed, p.u_max, p.dt, p.K, PHASE_STEP))
        if not 1 <= max_substeps <= 10_000:
            raise ValueError(f"max_substeps must be an int in [1, 10000], got {max_substeps}")
        self.max_substeps = int(max_substeps)
        high = np.ones(OBS_DIM, dtype=np.float32)
        high[4:6] = p.max_velocity
        self.observation_space = spaces.Box(-high, high, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)

    def _params(self, params: Params | None) -> Params:
        return cast(Params, self.default_params) if params is None else params

    def get_default_params(self, **kwargs: Any) -> Params:
        return Params(**{**getattr(self, "_overrides", {}), **kwargs})

    def initial_from_draws(self, r: Any, params: Params | None = None) -> Any:
        """The start and goal of six uniform draws ``r`` in [0, 1) (numpy's or ``jax.random``'s)."""
        p = self._params(params)
        everywhere = jnp.isinf(p.goal_range)
        uniform = scale_start_and_goal(r, p.init_velocity_range, None, None)
        near = scale_start_and_goal(r, p.init_velocity_range, jnp.where(everywhere, 0.0, p.goal_range), None)
        q1, q2, dq1, dq2, g1, g2 = (jnp.where(everywhere, a, b) for a, b in zip(uniform, near, strict=True))
        angles = wrap_angle_with(jnp.stack([q1, q2]), jnp)
        state = jnp.stack([angles[0], angles[1], jnp.asarray(dq1, angles.dtype), jnp.asarray(dq2, angles.dtype)])
        goal = wrap_angle_with(jnp.stack([g1, g2]), jnp)
        return jnp.concatenate([state, goal, jnp.zeros(1, goal.dtype)])

    def initial(self, rng: Any, params: Params | None = None) -> Any:
        return self.initial_from_draws(jax.random.uniform(rng, (6,), dtype=jnp.result_type(float)), params)

    def transition(self, state: Any, action: Any, rng: Any, params: Params | None = None) -> Any:
        p = self._params(params)
        u = _action(action) * p.u_max
        nxt = jax_step(state[ARM], u, p.K, p.dt, self.max_substeps)
        finite = jnp.all(jnp.isfinite(nxt))
        limit = velocity_limit_rule(finite, nxt[2], nxt[3], p.max_velocity)
        moved = jnp.concatenate([wrap_angle_with(nxt[:2], jnp), nxt[2:]])
        flag = jnp.asarray(limit, state.dtype)[None]
        return jnp.concatenate([jnp.where(finite, moved, state[ARM]), state[GOAL], flag])

    def observation(self, state: Any, rng: Any, params: Params | None = None) -> Any:
        p = self._params(params)
        q, g, v = state[ARM], state[GOAL], p.max_velocity
        return jnp.stack(
            [
                *(f(q[k]) for k in (0, 1) for f in (jnp.cos, jnp.sin)),
                jnp.clip(q[2], -v, v),
                jnp.clip(q[3], -v, v),
                *(f(g[k]) for k in (0, 1) for f in (jnp.cos, jnp.sin)),
            ]
        ).astype(jnp.float32)

    def _errors_and_success(self, state: Any, p: Params) -> tuple[Any, Any, Any]:
        # both angles lie in [-pi, pi), so their difference is within a turn of it: wrap_angle's one-turn
        # move is all it needs (what wrap_angle itself does there), and costs no remainder
        e, _ = one_turn(state[0:2] - state[GOAL])
        w = state[2:4]
        return e, w, success_rule(e[0], e[1], w[0], w[1], p.angle_tolerance, p.velocity_tolerance)

    def outcome(self, action: Any, next_state: Any, params: Params | None = None) -> tuple[Any, Any, Any]:
        """``(reward, terminated, success)`` of a transition to ``next_state`` under ``action``, computed once
        (:meth:`reward` and :meth:`terminal` are its parts, for the ``FuncEnv`` interface)."""
        p = self._params(params)
        e, w, success = self._errors_and_success(next_state, p)
        weights = (p.angle_weight, p.velocity_weight, p.action_weight, p.velocity_limit_penalty, p.success_bonus)
        limit = next_state[LIMIT] > 0.5
        reward = reward_rule(e[0], e[1], w[0], w[1], _action(action), limit, success, *weights)
        return reward, terminated_rule(limit, success, p.terminate_on_success), success

    def reward(self, state: Any, action: Any, next_state: Any, rng: Any, params: Params | None = None) -> Any:
        return self.outcome(action, next_state, params)[0]

    def terminal(self, state: Any, rng: Any, params: Params | None = None) -> Any:
        p = self._params(params)
        _, _, success = self._errors_and_success(state, p)
        return terminated_rule(state[LIMIT] > 0.5, success, p.terminate_on_success)

    def state_info(self, state: Any, params: Params | None = None) -> dict[str, Any]:
        return {"state": state[..., ARM], "goal": state[..., GOAL]}

    def transition_info(self, state: Any, action: Any, next_state: Any, params: Params | None = None) -> dict[str, Any]:
        p = self._params(params)
        _, _, success = self._errors_and_success(next_state, p)
        return {"state": next_state[ARM], "is_success": success, "velocity_limit_exceeded": next_state[LIMIT] > 0.5}


class Underactuated2RJaxEnv(FunctionalJaxEnv, EzPickle):
    """``gym.make("Underactuated2RJax-v0", **params)``: one env, its methods jitted; JAX arrays out.

    ``reset(seed=s)`` draws the start and goal with numpy's generator as ``Underactuated2R-v0`` does, so
    both envs start episode ``s`` in the same state.
    """

    metadata = {"render_modes": [], "jax": True}  # noqa: RUF012 (Gymnasium API)

    def __init__(self, render_mode: str | None = None, max_substeps: int | None = None, **params: Any) -> None:
        EzPickle.__init__(self, render_mode=render_mode, max_substeps=max_substeps, **params)
        if render_mode is not None:
            raise ValueError(f"Underactuated2RJax-v0 does not render, got render_mode={render_mode!r}")
        self._func = Underactuated2RFunctional(max_substeps=max_substeps, **params)
        env = Underactuated2RFunctional(max_substeps=max_substeps, **params)
        env.transform(jax.jit)
        self._initial_from_draws = jax.jit(env.initial_from_draws)
        self._step = jax.jit(self._step_one)
        FunctionalJaxEnv.__init__(self, env, metadata=self.metadata, render_mode=None)

    def _step_one(self, state: Any, key: Any, action: Any) -> tuple[Any, ...]:
        f = self._func
        nxt = f.transition(state, action, None)
        reward, terminated, success = f.outcome(action, nxt)
        return nxt, jax.random.split(key)[1], f.observation(nxt, None), reward, terminated, success

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """One jitted call (transition, reward, termination, observation): the observation stays a JAX array."""
        self.state, self.rng, obs, reward, terminated, success = self._step(self.state, self.rng, jnp.asarray(action))
        info = {"state": self.state[ARM], "is_success": success, "velocity_limit_exceeded": self.state[LIMIT] > 0.5}
        return obs, float(reward), bool(terminated), False, info

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        if options:
            raise ValueError(f"Underactuated2RJax-v0 takes no reset options, got {sorted(options)}")
        gym.Env.reset(self, seed=seed)  # seeds np_random (FunctionalJaxEnv.reset would draw a start of its own)
        if seed is not None:
            self.rng = jax.random.PRNGKey(seed)  # the key of the transitions, as FunctionalJaxEnv seeds it
        draws = jnp.asarray(self.np_random.random(6), dtype=jnp.result_type(float))
        self.state = self._initial_from_draws(draws)
        obs = self.func_env.observation(self.state, self.rng)
        return obs, self.func_env.state_info(self.state)


class Underactuated2RJaxVectorEnv(FunctionalJaxVectorEnv, EzPickle):
    """``gym.make_vec("Underactuated2RJax-v0", num_envs=N, vectorization_mode="vector_entry_point")``: the
    functional env under ``vmap``; sub-envs restart on the step after they end (next-step autoreset: that
    step ignores their action and returns the new episode's first observation, reward 0, both flags false).

    A step is one jitted call (transition, reward, termination, time limit, restarts and observation), so
    the action crosses to the device once and the results come back once; JAX arrays in and out (wrap with
    ``gymnasium.wrappers.vector.JaxToNumpy`` for numpy). ``info["is_success"]`` flags the sub-envs inside the
    tolerances.
    """

    metadata = {"render_modes": [], "jax": True, "autoreset_mode": AutoresetMode.NEXT_STEP}  # noqa: RUF012

    def __init__(
        self,
        num_envs: int,
        render_mode: str | None = None,
        max_episode_steps: int = 2400,
        max_substeps: int | None = None,
        **params: Any,
    ) -> None:
        EzPickle.__init__(
            self,
            num_envs=num_envs,
            render_mode=render_mode,
            max_episode_steps=max_episode_steps,
            max_substeps=max_substeps,
            **params,
        )
        if render_mode is not None:
            raise ValueError(f"Underactuated2RJax-v0 does not render, got render_mode={render_mode!r}")
        self._func = Underactuated2RFunctional(max_substeps=max_substeps, **params)
        vmapped = Underactuated2RFunctional(max_substeps=max_substeps, **params)
        FunctionalJaxVectorEnv.__init__(
            self, func_env=vmapped, num_envs=num_envs, metadata=self.metadata, max_episode_steps=max_episode_steps
        )  # (it vmaps vmapped's methods, for reset)
        self._step = jax.jit(self._step_all)

    def _step_all(self, state: Any, steps: Any, prev_done: Any, key: Any, action: Any) -> tuple[Any, ...]:
        f, n = self._func, self.num_envs
        key, reset_key = jax.random.split(key)
        nxt = jax.vmap(f.transition, in_axes=(0, 0, None))(state, action, None)
        reward, terminated, success = jax.vmap(f.outcome)(action, nxt)
        steps = steps + 1
        truncated = steps >= self.time_limit if self.time_limit > 0 else jnp.zeros_like(terminated)

        def restart(nxt: Any) -> Any:
            fresh = jax.vmap(f.initial)(jax.random.split(reset_key, n))
            return jnp.where(prev_done[:, None], fresh, nxt)

        nxt = jax.lax.cond(jnp.any(prev_done), restart, lambda s: s, nxt)
        steps = jnp.where(prev_done, 0, steps)
        terminated, truncated = terminated & ~prev_done, truncated & ~prev_done
        reward = jnp.where(prev_done, 0.0, reward)
        obs = jax.vmap(f.observation, in_axes=(0, None))(nxt, None)
        return nxt, steps, terminated | truncated, key, obs, reward, terminated, truncated, success & ~prev_done

    def step(self, action: Any) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        out = self._step(self.state, self.steps, self.prev_done, self.rng, jnp.asarray(action))
        self.state, self.steps, self.prev_done, self.rng, obs, reward, terminated, truncated, success = out
        return obs, reward, terminated, truncated, {"is_success": success}
