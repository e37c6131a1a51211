"""``OptimalController``: minimum-time maneuvers, tracked by time-varying LQR, behind SB3's ``predict``.

Per env: at the first observation (and whenever the goal changes) it plans a minimum-time
maneuver on the env's grid (:class:`~controllers.optimal.min_time.MinTimeSolver`) and computes
TVLQR gains along it (:mod:`.tracking`). Each step plays ``u_plan[k] - G_k (x - x_plan[k])``,
clipped to ``u_max``. When the state strays more than ``replan_deviation`` from the plan it
replans from where it is, warm-started from the rest of the plan.

The end game, after a maneuver:

- all four errors below ``finish_tolerance``: hold ``u = 0`` (the goal at rest is an equilibrium);
- otherwise a new finishing maneuver from the current state, up to ``finish_attempts`` in
  a row. Under persistent noise each lands at the noise floor, so the controller then stops trying
  and **holds**: a PD law on the base joint (``u = -kp e1 - kd dq1``; the base is a double
  integrator) keeps q1 and dq1 near the goal, while the elbow, which the input reaches only through
  the coupling, drifts slowly. When any error grows above ``resume_tolerance`` (hysteresis) a new
  round of finishing maneuvers starts.

Planning is rationed: two plans of one env are at least ``min_replan_interval`` seconds of
episode time apart (the first plan and a goal change excepted), so a noisy episode cannot turn
into a storm of solves; between plans the controller keeps tracking or holding.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.observations import checked_arm, observation_rows
from controllers.optimal.min_time import Maneuver, MinTimeConfig, MinTimeSolver
from controllers.optimal.tracking import linearize, tvlqr
from controllers.robust import declared_layers
from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import obs_to_state

__all__ = ["OptimalConfig", "OptimalController", "PlanRecord"]


@dataclass(frozen=True)
class OptimalConfig:
    """Tuning of :class:`OptimalController` (chosen on seeds 1000-1019; see docs/controllers.md)."""

    solver: MinTimeConfig = field(default_factory=lambda: MinTimeConfig(durations=(2.0,)))
    """Multi-start of the first plan of an episode (fewer starts than the T* command uses)."""
    replan_deviation: float = 0.05
    """Largest tracking error (rad, rad/s) before the controller replans from the current state."""
    finish_tolerance: float = 5e-4
    """After a maneuver, all four errors (rad, rad/s) below this: hold; above: a new small maneuver."""
    finish_durations: tuple[float, ...] = (2.0, 1.0)
    """Initial-guess durations [s] of the small finishing maneuvers, tried in turn up to the first that
    converges (a finish takes about 1-1.5 s whatever the error: it is a bang-bang loop, not a nudge)."""
    finish_attempts: int = 3
    """Finishing maneuvers in a row that may end above ``finish_tolerance`` before the controller holds."""
    resume_tolerance: float = 0.02
    """While holding, an error (rad, rad/s) above this starts a new round of finishing maneuvers."""
    hold_gains: tuple[float, float] = (25.0, 10.0)
    """``(kp, kd)`` [1/s^2, 1/s] of the base-joint PD law while holding."""
    min_replan_interval: float = 1.0
    """Episode time [s] between two plans of one env (the first plan of a goal excepted)."""
    plan_budget: int = 12
    """Most solves per goal, failed ones included; once spent, the controller only tracks and holds."""
    state_weight: tuple[float, float, float, float] = (100.0, 100.0, 1.0, 1.0)
    """TVLQR weights on the errors of (q1, q2, dq1, dq2)."""
    input_weight: float = 0.01
    """TVLQR weight on ``u`` [per (rad/s^2)^2]."""
    terminal_weight: float = 1e4
    """TVLQR weight on the final state error (each coordinate)."""


@dataclass
class PlanRecord:
    """One plan: the step it was made at (0 = the episode's first), why, its duration and ``T*`` [s] and
    the wall time it took [s]."""

    step: int
    reason: str
    T: float
    T_free: float
    seconds: float


@dataclass
class _Track:
    goal: NDArray[np.float64]
    maneuver: Maneuver | None = None
    gains: NDArray[np.float64] | None = None
    cursor: int = 0
    steps: int = 0
    finishes: int = 0
    """Finishing maneuvers in this round (one round after the maneuver, one per resume)."""
    failures: int = 0
    """Solves that returned no maneuver."""
    last_plan: int = 0
    """The step of the last plan (1-based, as ``steps``)."""
    plans: list[PlanRecord] = field(default_factory=list)


class OptimalController:
    """Minimum-time steering of the 2R arm for an env with coupling ``K``, period ``dt`` [s], input
    bound ``u_max`` [rad/s^2] and speed bound ``max_velocity`` [rad/s]. Needs CasADi (the
    ``[optimal]`` extra). Deterministic; batched ``predict`` keeps one plan per env index."""

    def __init__(
        self,
        K: float,
        dt: float,
        u_max: float,
        max_velocity: float,
        config: OptimalConfig | None = None,
        solver: MinTimeSolver | None = None,
    ) -> None:
        self.K, self.dt, self.u_max, self.max_velocity = checked_arm(K, dt, u_max, max_velocity)
        if config is not None and not isinstance(config, OptimalConfig):
            raise ValueError(f"config must be an OptimalConfig or None, got {config!r}")
        self.config = config or OptimalConfig()
        if solver is not None and (solver.K, solver.dt, solver.u_max, solver.max_velocity) != (
            self.K,
            self.dt,
            self.u_max,
            self.max_velocity,
        ):
            raise ValueError("solver was built for another arm (K, dt, u_max, max_velocity)")
        self.solver = solver or MinTimeSolver(K, u_max, dt, max_velocity, self.config.solver)
        """The planner; pass one to share its built transcriptions between controllers."""
        self._tracks: list[_Track | None] = []

    @classmethod
    def from_env(
        cls,
        env: gym.Env[Any, Any],
        config: OptimalConfig | None = None,
        solver: MinTimeSolver | None = None,
        *,
        robust: bool = True,
    ) -> Any:
        """The controller for an ``Underactuated2R`` env's ``K``, ``dt``, ``u_max`` and ``max_velocity``, behind
        the layers for what the env declares (:func:`controllers.robust.declared_layers`: K identified on a
        declared range, delays predicted, noise filtered; friction is not identified). ``robust=False``
        returns the bare :class:`OptimalController`. One planner per K is built and shared by the envs."""
        base: Any = env.unwrapped
        for name in ("K", "dt", "u_max", "max_velocity"):
            if not hasattr(base, name):
                raise ValueError(f"env has no attribute {name!r}; expected an Underactuated2R env")
        nominal = cls(base.K, base.dt, base.u_max, base.max_velocity, config, solver)
        if not robust:
            return nominal
        solvers = {nominal.K: nominal.solver}

        def build(K: float, friction: float) -> OptimalController:  # friction: never identified here
            if K not in solvers:
                solvers[K] = cls(K, nominal.dt, nominal.u_max, nominal.max_velocity, nominal.config).solver
            return cls(K, nominal.dt, nominal.u_max, nominal.max_velocity, nominal.config, solver=solvers[K])

        return declared_layers(build, env)

    def reset(self) -> None:
        """Forget every plan (start of new episodes)."""
        self._tracks = []

    @property
    def plans(self) -> list[PlanRecord]:
        """The plans of env 0's current episode."""
        track = self._tracks[0] if self._tracks else None
        return track.plans if track is not None else []

    def predict(
        self,
        observation: NDArray[Any],
        state: tuple[NDArray[Any], ...] | None = None,
        episode_start: NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], tuple[NDArray[Any], ...] | None]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` float32 in [-1, 1] for observations ``(10,)`` or ``(n_envs, 10)``.

        ``episode_start`` ``(n_envs,)`` clears the plan of each env where it is True; ``state`` is
        passed through and ``deterministic`` ignored.
        """
        obs, rows, starts = observation_rows(observation, self.max_velocity, episode_start)
        n = len(rows)
        if len(self._tracks) != n:
            self._tracks = [None] * n
        for j in starts:
            self._tracks[j] = None
        x, g = obs_to_state(rows)
        u = np.array([self._control(j, x[j], g[j]) for j in range(n)])
        actions = np.clip(u / self.u_max, -1.0, 1.0).astype(np.float32).reshape(n, 1)
        return (actions[0] if obs.ndim == 1 else actions), state

    # ------------------------------------------------------------------ one env
    def _control(self, j: int, x: NDArray[np.float64], goal: NDArray[np.float64]) -> float:
        track = self._tracks[j]
        new = track is None or np.max(np.abs(wrap_angle(goal - track.goal))) > 1e-6
        if new:
            track = self._tracks[j] = _Track(goal.copy())
        assert track is not None
        track.steps += 1  # this call's step, 1-based
        if new:
            self._plan(track, x, "start")
        c = self.config
        m = track.maneuver
        if m is not None and track.cursor < m.periods:
            deviation = self._deviation(x, m.states[track.cursor])
            if np.max(np.abs(deviation)) > c.replan_deviation and self._may_plan(track):
                self._plan(track, x, "deviation", warm=m.u[track.cursor :])
                m = track.maneuver
                if m is None:
                    return self._hold(x, goal)
                deviation = self._deviation(x, m.states[0])
            return self._track(track, deviation)
        errors = np.array([*wrap_angle(x[:2] - goal), x[2], x[3]])
        worst = float(np.max(np.abs(errors)))
        if worst <= c.finish_tolerance:
            return 0.0
        if worst > c.resume_tolerance and track.finishes >= c.finish_attempts:
            track.finishes = 0  # drifted out of the band while holding: a new round
        if track.finishes < c.finish_attempts and self._may_plan(track):
            track.finishes += 1
            self._plan(track, x, "finish", durations=c.finish_durations)
            m = track.maneuver
            if m is not None and track.cursor < m.periods:
                return self._track(track, self._deviation(x, m.states[0]))
        return self._hold(x, goal)

    @staticmethod
    def _track(track: _Track, deviation: NDArray[np.float64]) -> float:
        """TVLQR along the maneuver: ``u_plan[k] - G_k deviation``, and the cursor moves on."""
        assert track.maneuver is not None and track.gains is not None
        k = track.cursor
        track.cursor += 1
        return float(track.maneuver.u[k] - track.gains[k] @ deviation)

    def _may_plan(self, track: _Track) -> bool:
        """Whether ``min_replan_interval`` has passed since this env's last plan and the budget lasts."""
        c = self.config
        if len(track.plans) + track.failures >= c.plan_budget:
            return False
        return (track.steps - track.last_plan) * self.dt >= c.min_replan_interval - 1e-9

    def _hold(self, x: NDArray[np.float64], goal: NDArray[np.float64]) -> float:
        """The base-joint PD law of the hold, ``-kp e1 - kd dq1`` [rad/s^2]."""
        kp, kd = self.config.hold_gains
        return -kp * float(wrap_angle(x[0] - goal[0])) - kd * float(x[2])

    @staticmethod
    def _deviation(x: NDArray[np.float64], planned: NDArray[np.float64]) -> NDArray[np.float64]:
        """``x - planned`` with the angle differences wrapped (plans use unwrapped angles)."""
        d = x - planned
        d[:2] = wrap_angle(d[:2])
        return d

    def _plan(
        self,
        track: _Track,
        x: NDArray[np.float64],
        reason: str,
        warm: NDArray[np.float64] | None = None,
        durations: tuple[float, ...] | None = None,
    ) -> None:
        """A new maneuver from ``x`` and its gains; on failure, no maneuver (the controller holds)."""
        t0 = time.perf_counter()
        track.last_plan = track.steps
        solver = self.solver
        guesses = None
        reps = None
        if warm is not None and len(warm) > 0 and track.maneuver is not None:
            guesses = [(len(warm) * self.dt, solver.resample(warm))]
            # the same goal turn as the old plan, in the frame of the observed (wrapped) angles
            planned = track.maneuver.states[track.cursor, :2]
            reps = [track.maneuver.goal_angles - planned - wrap_angle(x[:2] - planned) + x[:2]]
        elif durations is not None:  # a small correction: the nearest turn, the first two profiles
            profiles = solver.initial_guesses()[: min(2, len(solver.config.profiles))]
            guesses = [(T, u) for T in durations for _, u in profiles]
            reps = [solver.nearest_representative(x, track.goal)]
        m: Maneuver | None = None
        if durations is not None and guesses is not None:  # a finish: the guesses in turn, to the first that works
            for guess in guesses:
                with contextlib.suppress(RuntimeError):
                    m = solver.solve(x, track.goal, [guess], reps)
                    break
        else:
            with contextlib.suppress(RuntimeError):
                m = solver.solve(x, track.goal, guesses, reps)
        if m is None and warm is not None:  # the warm start failed: a full multi-start
            with contextlib.suppress(RuntimeError):
                m = solver.solve(x, track.goal)
        if m is None:  # no maneuver: the controller holds (a failed finish is retried after the interval)
            track.maneuver, track.failures = None, track.failures + 1
            return
        A, B = linearize(self.K, self.dt, solver.grid_substeps, m.states, m.u)
        c = self.config
        gains = tvlqr(A, B, np.diag(c.state_weight), c.input_weight, c.terminal_weight * np.eye(4))
        track.maneuver, track.gains, track.cursor = m, gains.gains, 0
        track.plans.append(PlanRecord(track.steps - 1, reason, m.T, m.T_free, time.perf_counter() - t0))
