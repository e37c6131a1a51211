"""The Underactuated2R Gymnasium environment (a thin layer over :mod:`.dynamics`)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import ArrayLike, NDArray

from underactuated_env import dynamics, integrator
from underactuated_env.disturbances import Disturbances, DisturbedPlant
from underactuated_env.params import DEFAULT_K, ArmParameters
from underactuated_env.rendering import ArmRenderer
from underactuated_env.task import OBS_DIM, Task, clip_action, encode_one, scale_start_and_goal, state_to_obs
from underactuated_env.validation import (
    action_array,
    boolean,
    check_seed,
    check_step_bounds,
    finite_vector,
    nonnegative_finite,
    positive_finite,
)

__all__ = ["DEFAULT_DT", "DEFAULT_MAX_VELOCITY", "DEFAULT_U_MAX", "Underactuated2REnv", "action_to_u"]

DEFAULT_DT = 0.025
"""Control period [s] (40 Hz); a multiple of 1/8 s divides the paper's T2 = 1 s cycle evenly."""
DEFAULT_U_MAX = 10.0
"""Largest base joint acceleration |u| [rad/s^2]; action 1.0 maps to it."""
DEFAULT_MAX_VELOCITY = 10.0
"""Joint speed bound [rad/s]: beyond it an episode ends (``info["velocity_limit_exceeded"]``)."""


def action_to_u(action: ArrayLike, u_max: float) -> NDArray[np.float64]:
    """Map normalized actions ``(..., 1)`` in [-1, 1] to ``u = clip(a, -1, 1) * u_max`` [rad/s^2] ``(...)``.

    The one place the action scaling lives: the env, the vector env and every controller use it.
    """
    a = np.asarray(action, dtype=np.float64)
    return np.asarray(clip_action(a[..., 0]) * u_max)


class Underactuated2REnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    r"""
    ## Description

    A planar two-link (2R) arm moving in the **horizontal** plane (no gravity) with a single
    actuator at the base joint and a **passive, frictionless elbow**. The task is to bring
    both joints to a goal configuration at rest. The system is a second-order nonholonomic
    one: it is not controllable in the first approximation (its linearization at any
    equilibrium has rank-2 controllability matrix) and, by Brockett's theorem, no smooth
    time-invariant feedback stabilizes it; yet it is controllable (De Luca, Mattone and
    Oriolo, 1996).

    The env simulates the partially feedback-linearized model of the paper (Sect. 4), in
    which the action sets the base joint's acceleration:

    ```
    ddq1 = u
    ddq2 = -K sin(q2) dq1^2 - (1 + K cos q2) u
    ```

    `K = m2 l1 d2 / (I2 + m2 d2^2)` collects the arm's inertial parameters
    (`underactuated_env.ArmParameters`); the torque that realizes `u` on the full Lagrangian
    model is `underactuated_env.dynamics.linearizing_torque`, reported in `info["tau"]`.
    `u` is held constant over each control period `dt` (zero-order hold); the base joint is
    integrated exactly, the elbow to better than 1e-9 rad per step.

    ## Action Space

    `Box(-1, 1, (1,), float32)`.

    | Num | Action | Min | Max | Unit |
    |-----|--------|-----|-----|------|
    | 0 | normalized base acceleration `a`, `u = a * u_max` | -1 | 1 | (u in rad/s^2) |

    Finite actions outside [-1, 1] are clipped to it. NaN/inf or a wrong shape raise `ValueError`.

    ## Observation Space

    `Box(low, high, (10,), float32)`; `underactuated_env.obs_to_state(obs)` recovers
    `(state, goal)`.

    | Num | Observation | Min | Max | Unit |
    |-----|-------------|-----|-----|------|
    | 0 | cos q1 | -1 | 1 | - |
    | 1 | sin q1 | -1 | 1 | - |
    | 2 | cos q2 | -1 | 1 | - |
    | 3 | sin q2 | -1 | 1 | - |
    | 4 | dq1 | -max_velocity | max_velocity | rad/s |
    | 5 | dq2 | -max_velocity | max_velocity | rad/s |
    | 6 | cos q1_goal | -1 | 1 | - |
    | 7 | sin q1_goal | -1 | 1 | - |
    | 8 | cos q2_goal | -1 | 1 | - |
    | 9 | sin q2_goal | -1 | 1 | - |

    `q1` is the angle of link 1 from the x axis, `q2` the elbow angle (link 2 relative to
    link 1), both in rad.

    ## Rewards

    Dense, every step, from the state reached and the action taken:

    `r = -(angle_weight * (e1^2 + e2^2) + velocity_weight * (dq1^2 + dq2^2) + action_weight * a^2)`

    with `e_i = wrap(q_i - q_i_goal)` in [-pi, pi) [rad], velocities in rad/s and `a` the
    normalized (clipped) action; minus `velocity_limit_penalty` on the step that hits the
    velocity limit (so that ending an episode early never pays); plus `success_bonus` on every
    step that ends inside the success tolerances (0 by default; a shaping aid for learning).

    ## Starting State

    Unless fixed by `reset(options=...)` or the `goal` kwarg, drawn from `self.np_random`:
    `q1, q2 ~ U[-pi, pi)` rad, `dq1, dq2 ~ U[-init_velocity_range, init_velocity_range]`
    rad/s, and the goal `q1_goal, q2_goal ~ U[-pi, pi)` rad (goal velocities are zero), or
    with `goal_range=r` `q_i_goal = q_i + U[-r, r]` (a curriculum on goal distance). With
    `steering_range=s` too, the base travels `a ~ U[-r, r]` and `q2_goal = q2 - (1 + K cos q2) a + U[-s, s]`:
    `s` bounds how far the goal lies off the line the linearization at rest can move along (the
    difficulty ladder of `training.harness.suites`). With `options["state"]` the drawn offsets apply
    to the given start (the line is the drawn start's).
    `options={"state": [q1, q2, dq1, dq2], "goal": [q1_goal, q2_goal]}` fixes either.

    ## Disturbances

    All off by default, all drawn from `self.np_random` (so `reset(seed=...)` reproduces
    them), for robustness studies (`python -m training.harness.robustness`). A policy is told the
    nominal model only: `env.K` and the observation never reveal `plant_K`; success and
    reward use the true state. Per episode, after the start and goal: the plant's K, then
    the impulse times and signs. Per step: the actuator noise, then the measurement noise.
    The delayed action starts as u = 0; the delayed observation starts as the reset one.
    `info["u"]` is the acceleration actually applied; `info["state"]` the true state.
    Friction models an elbow torque `-b dq2`, i.e. `c = b / (I2 + m2 d2^2)`; the base loop
    still realizes `ddq1 = u` (`info["tau"]` includes the friction's reaction).

    ## Episode End

    * Termination (success): with `terminate_on_success=True` (default), when
      `|e1|, |e2| < angle_tolerance` and `|dq1|, |dq2| < velocity_tolerance`.
      `info["is_success"]` reports the same test every step.
    * Termination (velocity limit): when `|dq1|` or `|dq2|` would exceed `max_velocity`;
      the step is still taken, `info["velocity_limit_exceeded"] = True` and the velocities
      in the observation are clipped to the bound. No NaN ever leaves `step()`.
    * Truncation: only through `max_episode_steps` at registration (2400 steps = 60 s at
      the default `dt`).

    ## Arguments

    | Argument | Default | Unit | Meaning |
    |----------|---------|------|---------|
    | `K` | 0.5 | - | coupling constant; ignored if `params` is given |
    | `params` | None | - | `ArmParameters` of the full model (K derived from it) |
    | `dt` | 0.025 | s | control period (zero-order hold on u) |
    | `u_max` | 10.0 | rad/s^2 | base acceleration for action 1.0 |
    | `max_velocity` | 10.0 | rad/s | joint speed bound (observation bound, episode end) |
    | `init_velocity_range` | 0.5 | rad/s | half-width of the initial velocity distribution |
    | `goal` | None | rad | fixed `(q1_goal, q2_goal)` for every episode |
    | `angle_tolerance` | 1e-3 | rad | success tolerance on both angle errors |
    | `velocity_tolerance` | 1e-3 | rad/s | success tolerance on both velocities |
    | `terminate_on_success` | True | - | end the episode on success |
    | `angle_weight` | 1.0 | 1/rad^2 | reward weight of squared angle errors |
    | `velocity_weight` | 0.1 | s^2/rad^2 | reward weight of squared velocities |
    | `action_weight` | 0.01 | - | reward weight of the squared normalized action |
    | `velocity_limit_penalty` | 1000.0 | - | subtracted on the step that hits the velocity limit |
    | `goal_range` | None | rad | draw goals within this of the start angles (a curriculum); None: anywhere |
    | `steering_range` | None | rad | with `goal_range`: the elbow goal's largest offset from the first-order line |
    | `success_bonus` | 0.0 | - | added to the reward on every step inside the success tolerances |
    | `plant_K_range` | None | - | model mismatch: the plant's K ~ U[low, high] per episode; `env.K` stays nominal |
    | `actuator_noise` | 0.0 | rad/s^2 | std of Gaussian noise added to the applied u every step |
    | `observation_noise` | 0.0 | rad, rad/s | std of Gaussian noise on the observed q1, q2, dq1, dq2 |
    | `observation_delay` | 0 | steps | the observation shows the measurement from k steps earlier |
    | `action_delay` | 0 | steps | the plant applies the action from k steps earlier (u = 0 before) |
    | `impulse_count` | 0 | - | impulses on dq2 per episode, at times ~ U[impulse_window] |
    | `impulse_magnitude` | 0.0 | rad/s | size of each impulse (sign +-1 at random) |
    | `impulse_window` | (5, 30) | s | interval the impulse times are drawn from |
    | `elbow_friction` | 0.0 | 1/s | viscous friction at the passive joint: ddq2 gains -c dq2 |
    | `render_mode` | None | - | `"rgb_array"` or `"human"` |

    ```python
    import gymnasium as gym
    import underactuated_env
    env = gym.make("Underactuated2R-v0", K=0.5, render_mode="rgb_array")
    ```

    ## Version History

    * v0: initial release. The integrator's scheme is unchanged since; its sines and cosines have
      come from libm (first release), the project's own polynomials (later) and libm again, now
      glibc's vector math where available (`underactuated_env.integrator`). Trajectories differ
      between these by rounding only (the 1e-9 per-step accuracy against DOP853 is tested on every
      backend), so the id keeps its version.
    """

    metadata: dict[str, Any] = {"render_modes": ["human", "rgb_array"], "render_fps": 40}  # noqa: RUF012 (Gymnasium API)

    def __init__(
        self,
        K: float | None = None,
        params: ArmParameters | None = None,
        dt: float = DEFAULT_DT,
        u_max: float = DEFAULT_U_MAX,
        max_velocity: float = DEFAULT_MAX_VELOCITY,
        init_velocity_range: float = 0.5,
        goal: Sequence[float] | NDArray[np.floating[Any]] | None = None,
        angle_tolerance: float = 1e-3,
        velocity_tolerance: float = 1e-3,
        terminate_on_success: bool = True,
        angle_weight: float = 1.0,
        velocity_weight: float = 0.1,
        action_weight: float = 0.01,
        velocity_limit_penalty: float = 1000.0,
        goal_range: float | None = None,
        steering_range: float | None = None,
        success_bonus: float = 0.0,
        plant_K_range: Sequence[float] | None = None,
        actuator_noise: float = 0.0,
        observation_noise: float = 0.0,
        observation_delay: int = 0,
        action_delay: int = 0,
        impulse_count: int = 0,
        impulse_magnitude: float = 0.0,
        impulse_window: Sequence[float] = (5.0, 30.0),
        elbow_friction: float = 0.0,
        render_mode: str | None = None,
    ) -> None:
        if params is not None:
            if not isinstance(params, ArmParameters):
                raise ValueError(f"params must be an ArmParameters, got {type(params).__name__}")
            self.params = params
        else:
            self.params = ArmParameters.from_K(DEFAULT_K if K is None else positive_finite("K", K))
        self.K = self.params.K
        self.dt = positive_finite("dt", dt)
        self.u_max = positive_finite("u_max", u_max)
        self.max_velocity = positive_finite("max_velocity", max_velocity)
        self.init_velocity_range = nonnegative_finite("init_velocity_range", init_velocity_range)
        if self.init_velocity_range > self.max_velocity:
            raise ValueError(
                f"init_velocity_range ({init_velocity_range}) must not exceed max_velocity ({max_velocity})"
            )
        self._fixed_goal = None if goal is None else finite_vector("goal", goal, 2)
        self.angle_tolerance = positive_finite("angle_tolerance", angle_tolerance)
        self.velocity_tolerance = positive_finite("velocity_tolerance", velocity_tolerance)
        self.terminate_on_success = boolean("terminate_on_success", terminate_on_success)
        self.angle_weight = nonnegative_finite("angle_weight", angle_weight)
        self.velocity_weight = nonnegative_finite("velocity_weight", velocity_weight)
        self.action_weight = nonnegative_finite("action_weight", action_weight)
        self.velocity_limit_penalty = nonnegative_finite("velocity_limit_penalty", velocity_limit_penalty)
        self.goal_range: float | None = None
        self.set_goal_range(goal_range)
        if steering_range is not None:
            if goal_range is None:
                raise ValueError("steering_range needs goal_range (the base's travel it is measured from)")
            steering_range = nonnegative_finite("steering_range", steering_range)
        self.steering_range: float | None = steering_range
        self.success_bonus = nonnegative_finite("success_bonus", success_bonus)
        self.task = Task(
            max_velocity=self.max_velocity,
            angle_tolerance=self.angle_tolerance,
            velocity_tolerance=self.velocity_tolerance,
            terminate_on_success=self.terminate_on_success,
            angle_weight=self.angle_weight,
            velocity_weight=self.velocity_weight,
            action_weight=self.action_weight,
            velocity_limit_penalty=self.velocity_limit_penalty,
            success_bonus=self.success_bonus,
        )
        """The reward and termination rules (:class:`underactuated_env.task.Task`), shared with the vector env."""
        self.disturbances = Disturbances.validated(
            plant_K_range=plant_K_range,
            actuator_noise=actuator_noise,
            observation_noise=observation_noise,
            observation_delay=observation_delay,
            action_delay=action_delay,
            impulse_count=impulse_count,
            impulse_magnitude=impulse_magnitude,
            impulse_window=impulse_window,
            elbow_friction=elbow_friction,
        )
        """The disturbances (all off by default; see the class docstring)."""
        self.disturbed = self.disturbances.active
        """True when any disturbance is on (the env then takes its general, slower step)."""
        self._plant = DisturbedPlant(self.disturbances, self.params, self.dt)
        check_step_bounds(self.K, self.dt, self.u_max, self.max_velocity, self.disturbances, self.task)
        self._t = 0
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": max(1, round(1.0 / self.dt))}

        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        high = np.ones(OBS_DIM, dtype=np.float32)
        high[4:6] = self.max_velocity
        self.observation_space = spaces.Box(-high, high, dtype=np.float32)

        self.state = np.zeros(4)
        self.goal = np.zeros(2) if self._fixed_goal is None else self._fixed_goal.copy()
        self._goal_trig = (1.0, 0.0, 1.0, 0.0)
        self._goal_floats = (float(self.goal[0]), float(self.goal[1]))
        self._renderer: ArmRenderer | None = None

    # ------------------------------------------------------------------ helpers
    def _obs(self) -> NDArray[np.float32]:
        return self._encode(*self.state.tolist())

    def _encode(self, q1: float, q2: float, dq1: float, dq2: float) -> NDArray[np.float32]:
        """The observation ``(10,)`` of a state given as floats (velocities clipped to the bound)."""
        return encode_one(q1, q2, dq1, dq2, self._goal_trig, self.max_velocity)

    def errors(self) -> NDArray[np.float64]:
        """``(4,)``: wrapped angle errors e1, e2 [rad] and velocities dq1, dq2 [rad/s]."""
        q1, q2, dq1, dq2 = self.state.tolist()
        g1, g2 = self.goal.tolist()
        return np.array([*self.task.angle_errors(q1, q2, g1, g2), dq1, dq2])

    def _info(self, errors: NDArray[np.float64], u: float, tau: float, limit: bool) -> dict[str, Any]:
        return {
            "is_success": bool(self.task.success(*errors.tolist())),
            "state": self.state.copy(),
            "goal": self.goal.copy(),
            "errors": errors,
            "u": u,
            "tau": tau,
            "velocity_limit_exceeded": limit,
        }

    def set_goal_range(self, goal_range: float | None) -> None:
        """Draw later goals within ``goal_range`` [rad] of the start angles (None: anywhere).

        The curriculum hook: ``VecEnv.env_method("set_goal_range", r)`` widens it during training.
        Ignored when the goal is fixed (``goal`` kwarg or ``options["goal"]``).
        """
        if goal_range is not None:
            goal_range = positive_finite("goal_range", goal_range)
        self.goal_range = goal_range

    def set_init_velocity_range(self, init_velocity_range: float) -> None:
        """Draw later initial velocities from ``U[-v, v]`` [rad/s] (the curriculum's other knob)."""
        v = nonnegative_finite("init_velocity_range", init_velocity_range)
        if v > self.max_velocity:
            raise ValueError(f"init_velocity_range ({v}) must not exceed max_velocity ({self.max_velocity})")
        self.init_velocity_range = v

    def sample_start_and_goal(self, rng: np.random.Generator) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """A start state ``(4,)`` and goal ``(2,)`` as ``reset`` draws them (the vector env calls it too)."""
        q1, q2, dq1, dq2, g1, g2 = self._sample_floats(rng)
        return np.array([q1, q2, dq1, dq2]), np.array([g1, g2])

    def _sample_floats(self, rng: np.random.Generator) -> tuple[float, float, float, float, float, float]:
        """:meth:`sample_start_and_goal` as floats ``(q1, q2, dq1, dq2, g1, g2)``, from one call of the generator."""
        return self.scale_draws(*rng.random(self.draws_per_reset).tolist())

    @property
    def draws_per_reset(self) -> int:
        """Uniform draws one reset takes from the generator (4 with a fixed goal, else 6)."""
        return 4 if self._fixed_goal is not None else 6

    def scale_draws(self, *r: Any) -> tuple[Any, Any, Any, Any, Any, Any]:
        """This env's start and goal from uniform draws (:func:`underactuated_env.task.scale_start_and_goal`)."""
        return scale_start_and_goal(
            r, self.init_velocity_range, self.goal_range, self._fixed_goal, self.steering_range, self.K
        )

    # ------------------------------------------------------------------ API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        seed = check_seed("seed", seed)  # every check before the generator is touched
        options = {} if options is None else options
        if not isinstance(options, dict):
            raise ValueError(f"options must be a dict, got {type(options).__name__}")
        unknown = set(options) - {"state", "goal"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}; expected 'state' and/or 'goal'")
        state = finite_vector("options['state']", options["state"], 4) if "state" in options else None
        goal = finite_vector("options['goal']", options["goal"], 2) if "goal" in options else None
        if state is not None and np.any(np.abs(state[2:]) > self.max_velocity):
            raise ValueError(f"options['state'] velocities {state[2:]} exceed max_velocity={self.max_velocity}")
        super().reset(seed=seed)

        drawn_state, drawn_goal = self.sample_start_and_goal(self.np_random)
        given_state = state is not None
        if state is None:
            state = drawn_state
        if goal is None:
            goal = drawn_goal
            if given_state and self.goal_range is not None and self._fixed_goal is None:  # relative to the given start
                goal = state[:2] + (drawn_goal - drawn_state[:2])
        self.state = state
        self.state[:2] = dynamics.wrap_angle(self.state[:2])
        self.goal = dynamics.wrap_angle(goal)
        g1, g2 = self.goal.tolist()
        self._goal_floats = (g1, g2)
        (sg1, cg1), (sg2, cg2) = integrator.sincos_scalar(g1), integrator.sincos_scalar(g2)
        self._goal_trig = (cg1, sg1, cg2, sg2)
        self._t = 0
        obs = self._obs()
        if self.disturbed:
            obs = self._reset_disturbances(obs)
        if self.render_mode == "human":
            self.render()
        return obs, self._info(self.errors(), 0.0, 0.0, False)

    @property
    def plant_K(self) -> float:
        """The plant's K this episode (differs from the nominal ``K`` under ``plant_K_range``)."""
        return self._plant.K

    @property
    def impulse_schedule(self) -> dict[int, float]:
        """This episode's impulses: step number -> dq2 kick [rad/s], applied at the end of that step."""
        return self._plant.impulse_schedule

    def _reset_disturbances(self, obs: NDArray[np.float32]) -> NDArray[np.float32]:
        """Draw this episode's disturbances from ``np_random`` (after the start and goal, in a fixed order)."""
        return self._plant.reset(self.np_random, obs, self._measure)

    def _measure(self, obs: NDArray[np.float32]) -> NDArray[np.float32]:
        """The sensor: the observation of the true state plus ``observation_noise`` on q1, q2, dq1, dq2."""
        noise = self.disturbances.observation_noise
        if not noise:
            return obs
        noisy = self.state + self.np_random.normal(0.0, noise, size=4)
        return state_to_obs(noisy, self.goal, self.max_velocity)

    def step(self, action: ArrayLike) -> tuple[NDArray[np.float32], SupportsFloat, bool, bool, dict[str, Any]]:
        if type(action) is np.ndarray and action.shape == (1,) and action.dtype.kind == "f":  # the common case
            a0 = float(action[0])
        else:
            a = action_array("action", action)
            if a.shape != (1,):
                raise ValueError(f"action must have shape (1,), got shape {a.shape}: {action!r}")
            a0 = float(a[0])
        if not math.isfinite(a0):
            raise ValueError(f"action contains NaN or inf: {action!r}")
        a_clipped = clip_action(a0)
        u = a_clipped * self.u_max

        q1, q2, dq1, dq2 = self.state.tolist()
        if self.disturbed:
            u, tau, (nq1, nq2, ndq1, ndq2) = self._plant.step(self.np_random, self._t, u, q1, q2, dq1, dq2)
        else:
            tau = dynamics.linearizing_torque_scalar(q2, dq1, dq2, u, self.params)
            nq1, nq2, ndq1, ndq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, self.K, self.dt)
        task = self.task
        finite = math.isfinite(nq1) and math.isfinite(nq2) and math.isfinite(ndq1) and math.isfinite(ndq2)
        limit = task.velocity_limit(finite, ndq1, ndq2)
        if finite:
            q1, q2, dq1, dq2 = dynamics.wrap_angle_scalar(nq1), dynamics.wrap_angle_scalar(nq2), ndq1, ndq2
        # else: keep the last finite state; the episode ends on the limit flag below.
        state = np.array([q1, q2, dq1, dq2])
        self.state = state
        self._t += 1

        g1, g2 = self._goal_floats
        e1, e2 = task.angle_errors(q1, q2, g1, g2)
        success = task.success(e1, e2, dq1, dq2)
        reward = task.reward(e1, e2, dq1, dq2, a_clipped, limit, success)
        info = {
            "is_success": success,
            "state": state.copy(),
            "goal": self.goal.copy(),
            "errors": np.array([e1, e2, dq1, dq2]),
            "u": u,
            "tau": tau,
            "velocity_limit_exceeded": limit,
        }
        obs = self._encode(q1, q2, dq1, dq2)
        if self.disturbed:
            obs = self._plant.observe(self._measure(obs))  # the measurement from observation_delay steps ago
        if self.render_mode == "human":
            self.render()
        return obs, reward, task.terminated(limit, success), False, info

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode is None:
            gym.logger.warn(
                "You are calling render method without specifying any render mode. "
                'Set render_mode at initialization, e.g. gym.make("Underactuated2R-v0", render_mode="rgb_array")'
            )
            return None
        if self._renderer is None:
            self._renderer = ArmRenderer(self.params)
        frame = self._renderer.draw(self.state, self.goal)
        if self.render_mode == "human":
            self._renderer.show(frame, self.metadata["render_fps"])
            return None
        return frame

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
