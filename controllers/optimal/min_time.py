"""Minimum-time maneuvers of the 2R arm to a goal at rest, landing on the env's own grid.

:meth:`MinTimeSolver.solve` runs two stages:

1. **Free final time** (:class:`~controllers.optimal.transcription.FreeTimeNLP`): from several
   initial guesses (sinusoids and bang-bang profiles of the input, at two durations) and for the
   neighbouring whole-turn representatives of the goal angles, keep the shortest local optimum
   ``T*``. A local solver gives an **upper bound** on the true minimum; every local optimum found
   is kept in :attr:`Maneuver.local_optima` so the multi-start spread can be reported.
2. **The env's grid** (:class:`~controllers.optimal.transcription.GridNLP`): ``n = ceil(T* / dt)``
   periods (then ``n + 1``, ...) with ``u`` constant per period, warm-started from stage 1. Its
   inputs, replayed by :func:`underactuated_env.integrator.step` from the start state, land on
   the goal; :attr:`Maneuver.landing_error` is that replay's largest error.

The bounds are the env's, less a margin: ``|u| <= (1 - u_margin) u_max`` and
``|dq1|, |dq2| <= (1 - v_margin) max_velocity`` at every period boundary, so a tracking controller
keeps some authority and the speed between nodes stays inside the env's limit.

``state (4,): q1, q2, dq1, dq2`` [rad, rad, rad/s, rad/s]; ``goal (2,): q1, q2`` [rad].
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from controllers.optimal.transcription import FreeTimeNLP, GridNLP, Solution
from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle
from underactuated_env.validation import finite_vector

FloatArray = NDArray[np.float64]
Start = tuple[FloatArray, float, FloatArray]
"""A warm start of the free-time stage: ``(goal representative (2,) [rad], T [s], u (intervals,) [rad/s^2])``."""

__all__ = ["Maneuver", "MinTimeConfig", "MinTimeSolver", "Start"]


@dataclass(frozen=True)
class MinTimeConfig:
    """Settings of :class:`MinTimeSolver` (defaults chosen on seeds 1000-1019 of ``Underactuated2R-v0``)."""

    intervals: int = 50
    """Shooting intervals of the free-time stage (each ``T / intervals`` long)."""
    free_substeps: int = 2
    """Elbow substeps per free-time interval (the stage only has to find ``T*`` and a warm start)."""
    u_margin: float = 0.02
    """Fraction of ``u_max`` kept in reserve: the plan uses ``|u| <= (1 - u_margin) u_max``."""
    v_margin: float = 0.1
    """Fraction of ``max_velocity`` kept in reserve at the period boundaries."""
    durations: tuple[float, ...] = (2.0, 3.5)
    """Initial-guess durations [s] of the free-time stage."""
    profiles: tuple[str, ...] = ("sin2", "neg-sin2", "sin1", "neg-sin1")
    """Initial-guess input shapes: ``sinJ`` is ``0.8 u sin(2 pi J t / T)``, ``bangJ`` its sign, ``neg-`` negates."""
    turns: tuple[tuple[int, int], ...] = ((0, 0), (0, 1), (1, 0))
    """Goal representatives tried: ``(0, 0)`` the nearest turn of both angles, ``(0, 1)`` the
    second-nearest of q2, ``(1, 0)`` the second-nearest of q1, ``(1, 1)`` both."""
    T_max: float = 30.0
    """Longest maneuver the free-time stage may return [s]."""
    extra_periods: int = 4
    """Grid lengths tried after ``ceil(T* / dt)`` before giving up."""
    grid_cache: int = 24
    """Grid transcriptions kept built (one per length; a T* run over 200 episodes otherwise held ~100, 7 GB)."""
    arcs_starts: int = 0
    """Warm starts from bang-bang maneuvers (:meth:`MinTimeSolver.arcs_starts`, the compiled planner of
    :mod:`controllers.mpc`, which needs numba): the shortest this many distinct ones, each on the goal
    representative it ends at, besides the profiles above. 0: none."""
    arcs_restarts: int = 48
    """Random starts of the bang-bang planner behind ``arcs_starts``."""
    fallback_above: float = math.inf
    """[s]: when no start converges, or the shortest optimum is longer than this, the default multi-start
    (:class:`MinTimeConfig`'s own durations and profiles) runs too, on its goal representatives one after
    the other until an optimum is no longer than this. inf: never."""

    def check(self) -> None:
        """Raise ValueError naming the first field out of its range."""
        c = self
        if not 0.0 <= c.u_margin < 1.0 or not 0.0 <= c.v_margin < 1.0:
            raise ValueError(f"margins must lie in [0, 1), got u_margin={c.u_margin}, v_margin={c.v_margin}")
        for name in c.profiles:
            check_profile(name)
        if isinstance(c.grid_cache, bool) or not isinstance(c.grid_cache, int) or c.grid_cache < 1:
            raise ValueError(f"grid_cache must be an int >= 1, got {c.grid_cache!r}")
        if not c.turns or (c.arcs_starts == 0 and not (c.durations and c.profiles)):
            raise ValueError("turns, and durations and profiles (unless arcs_starts > 0), must hold an entry each")
        for name in ("arcs_starts", "arcs_restarts"):
            value = getattr(c, name)
            if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 10_000:
                raise ValueError(f"{name} must be an int in [0, 10000], got {value!r}")


@dataclass(frozen=True)
class Maneuver:
    """A minimum-time maneuver on the env's grid.

    ``u (n,)`` [rad/s^2] is held for one period each; ``states (n + 1, 4)`` are the planned states at
    the period boundaries (angles unwrapped, ending at :attr:`goal_angles` at rest).
    """

    T_free: float
    """Shortest free-time optimum found [s]: the reported ``T*`` (an upper bound on the true minimum)."""
    dt: float
    u: FloatArray
    states: FloatArray
    goal_angles: FloatArray
    """The representative of the goal the maneuver ends at (goal + whole turns) [rad]."""
    landing_error: float
    """Largest absolute final error (rad, rad/s) of the plan replayed by the env's integrator."""
    local_optima: tuple[float, ...] = field(default=())
    """Every converged free-time optimum [s], over starts and goal representatives, sorted."""

    @property
    def periods(self) -> int:
        return len(self.u)

    @property
    def T(self) -> float:
        """Duration on the grid, ``n dt`` [s] (``>= T_free``)."""
        return self.periods * self.dt


def check_profile(name: str) -> tuple[float, str, int]:
    """``(sign, kind, J)`` of an initial-guess profile name such as ``sin2``, ``neg-bang1``.

    Raises:
        ValueError: for anything else.
    """
    negated = name.startswith("neg-")
    body = name[4:] if negated else name
    kind, digits = body.rstrip("0123456789"), body[len(body.rstrip("0123456789")) :]
    if kind not in ("sin", "bang") or not digits or int(digits) < 1:
        raise ValueError(f"unknown profile {name!r}: expected sinJ or bangJ (J >= 1), optionally neg-sinJ, neg-bangJ")
    return (-1.0 if negated else 1.0), kind, int(digits)


def _profile(name: str, N: int, u: float) -> FloatArray:
    sign, kind, j = check_profile(name)
    wave = np.sin(2.0 * math.pi * j * (np.arange(N) + 0.5) / N)
    shape = 0.8 * wave if kind == "sin" else np.sign(wave)
    return sign * u * shape


def _nearest_turns(angle: float, target: float) -> tuple[float, float]:
    """The representative of ``target`` + whole turns nearest to ``angle``, and the second nearest."""
    near = angle + float(wrap_angle(target - angle))
    other = near + (2.0 * math.pi if near < angle else -2.0 * math.pi)
    return near, other


class MinTimeSolver:
    """Minimum-time maneuvers for one arm: coupling ``K``, input bound ``u_max`` [rad/s^2], period
    ``dt`` [s], speed bound ``max_velocity`` [rad/s]. Transcriptions are built once and reused."""

    def __init__(
        self, K: float, u_max: float, dt: float, max_velocity: float, config: MinTimeConfig | None = None
    ) -> None:
        self.K, self.u_max, self.dt, self.max_velocity = float(K), float(u_max), float(dt), float(max_velocity)
        self.config = config or MinTimeConfig()
        self.config.check()
        c = self.config
        self.u_bound = (1.0 - c.u_margin) * self.u_max
        self.v_bound = (1.0 - c.v_margin) * self.max_velocity
        self._free = FreeTimeNLP(
            self.K, c.intervals, self.u_bound, self.v_bound, c.free_substeps, (4.0 * self.dt, c.T_max)
        )
        self._grid: OrderedDict[int, GridNLP] = OrderedDict()
        """Built grid transcriptions by length, least recently used first (at most ``grid_cache``)."""
        # the env's substep rule at the plan's speed and input bounds, so the plan is as accurate as the env
        self.grid_substeps = int(integrator.substeps_for(self.v_bound + self.u_bound * self.dt, self.u_bound, dt, K))

    @classmethod
    def from_env(cls, env: Any, config: MinTimeConfig | None = None) -> MinTimeSolver:
        """The solver for a (possibly wrapped) ``Underactuated2R`` env's arm."""
        base = env.unwrapped
        return cls(base.K, base.u_max, base.dt, base.max_velocity, config)

    # ------------------------------------------------------------------ stages
    def _rollout(self, x0: FloatArray, u: FloatArray, h: float) -> FloatArray:
        xs = np.empty((len(u) + 1, 4))
        xs[0] = x0
        for k, uk in enumerate(u):
            xs[k + 1] = integrator.step(xs[k], uk, self.K, h)
        return xs

    def initial_guesses(self) -> list[tuple[float, FloatArray]]:
        """The configured guesses ``(T, u (intervals,))``: every profile at every duration."""
        N = self.config.intervals
        return [(T, _profile(name, N, self.u_bound)) for T in self.config.durations for name in self.config.profiles]

    def free_time(
        self, state: ArrayLike, goal_angles: ArrayLike, guesses: list[tuple[float, FloatArray]] | None = None
    ) -> list[Solution]:
        """Every converged free-time optimum from ``state`` to ``goal_angles`` (exactly these angles,
        at rest), one per initial guess ``(T [s], u (intervals,) [rad/s^2])``, shortest first."""
        x0 = finite_vector("state", state, 4)
        xg = np.concatenate([finite_vector("goal_angles", goal_angles, 2), [0.0, 0.0]])
        N = self.config.intervals
        found = []
        for T, u in self.initial_guesses() if guesses is None else guesses:
            sol = self._free.solve(x0, xg, T, u, self._rollout(x0, u, T / N))
            if sol.success:
                found.append(sol)
        return sorted(found, key=lambda s: s.T)

    def resample(self, u: FloatArray, intervals: int | None = None) -> FloatArray:
        """A piecewise-constant input ``u (m,)`` on equal intervals, resampled onto ``intervals`` of them
        (default: the free-time stage's ``config.intervals``)."""
        N = self.config.intervals if intervals is None else intervals
        t = (np.arange(N) + 0.5) / N
        return np.asarray(u, dtype=np.float64)[np.minimum((t * len(u)).astype(int), len(u) - 1)]

    def _grid_nlp(self, n: int) -> GridNLP:
        """The grid transcription of ``n`` periods, built on first use; the cache keeps the
        ``grid_cache`` most recently used (each holds a compiled IPOPT problem of tens of MB)."""
        nlp = self._grid.get(n)
        if nlp is None:
            nlp = self._grid[n] = GridNLP(self.K, n, self.dt, self.u_bound, self.v_bound, self.grid_substeps)
            while len(self._grid) > self.config.grid_cache:
                self._grid.popitem(last=False)
        self._grid.move_to_end(n)
        return nlp

    def on_grid(self, state: ArrayLike, goal_angles: ArrayLike, warm: Solution) -> tuple[Solution, float] | None:
        """The grid stage from the free-time solution ``warm``: the shortest feasible grid solution and
        its replayed landing error, or None when ``extra_periods`` longer grids fail too."""
        x0 = finite_vector("state", state, 4)
        xg = np.concatenate([finite_vector("goal_angles", goal_angles, 2), [0.0, 0.0]])
        n0 = max(1, math.ceil(warm.T / self.dt - 1e-9))
        for n in range(n0, n0 + self.config.extra_periods + 1):
            u = self.resample(warm.u, n)  # the free-time input stretched onto n periods, rolled out as the guess
            nlp = self._grid_nlp(n)
            sol = nlp.solve(x0, xg, n * self.dt, u, self._rollout(x0, u, self.dt))
            if sol.success:
                replay = self._rollout(x0, sol.u, self.dt)
                return sol, float(np.max(np.abs(replay[-1] - xg)))
        return None

    def goal_representatives(
        self, state: ArrayLike, goal: ArrayLike, turns: tuple[tuple[int, int], ...] | None = None
    ) -> list[FloatArray]:
        """The goal angles + whole turns tried from ``state`` (``turns``, default :attr:`MinTimeConfig.turns`)."""
        s = finite_vector("state", state, 4)
        g = finite_vector("goal", goal, 2)
        options = [_nearest_turns(float(s[i]), float(g[i])) for i in range(2)]
        return [np.array([options[0][i], options[1][j]]) for i, j in (self.config.turns if turns is None else turns)]

    @staticmethod
    def nearest_representative(state: ArrayLike, goal: ArrayLike) -> FloatArray:
        """The goal angles + whole turns nearest to the state's angles [rad]."""
        s, g = np.asarray(state, dtype=np.float64), np.asarray(goal, dtype=np.float64)
        return np.array([_nearest_turns(float(s[i]), float(g[i]))[0] for i in range(2)])

    def arcs_starts(self, state: ArrayLike, goal: ArrayLike, count: int | None = None) -> list[Start]:
        """Up to ``count`` (default ``config.arcs_starts``) warm starts ``(goal representative, T [s], u
        (intervals,) [rad/s^2])`` from the shortest distinct bang-bang maneuvers the compiled planner finds
        (:mod:`controllers.mpc.kernel`; ``config.arcs_restarts`` random starts), at the plan's input bound and
        under its speed bound. Each one's representative is where it ends; its input is the maneuver's
        average over each of the free-time stage's intervals."""
        from controllers.arcs import ArcConfig, sampled_inputs
        from controllers.mpc import kernel

        s = finite_vector("state", state, 4)
        g = finite_vector("goal", goal, 2)
        n = self.config.arcs_starts if count is None else count
        r = self.config.arcs_restarts
        if n <= 0 or r <= 0:
            return []
        arcs = ArcConfig(level=self.u_bound, speed_bound=0.97 * self.v_bound, speed_limit=self.v_bound, iterations=60)
        x = np.array([float(wrap_angle(s[0] - g[0])), s[1], s[2], s[3]])
        signs = np.where(np.arange(r) % 2 == 0, 1.0, -1.0)
        d = np.random.default_rng(0).uniform(0.05, arcs.max_initial, (r, arcs.arcs))
        kernel.warm_up()
        err, peak = kernel.solve_batch(
            np.tile(x, (r, 1)), np.full(r, g[1]), signs, d, arcs.iterations, arcs.polish, arcs.time_weight,
            self.K, arcs.level, arcs.substeps, arcs.speed_bound, 0.0,
        )  # fmt: skip
        T = np.where((err < 1e-6) & (peak < arcs.speed_limit), d.sum(-1), np.inf)
        N = self.config.intervals
        starts: list[Start] = []
        for i in np.argsort(T):
            if not np.isfinite(T[i]) or len(starts) == n:
                break
            u = sampled_inputs(signs[i : i + 1], d[i : i + 1], arcs.level, T[i] / N, N)[0]
            rep = self._rollout(s, u, T[i] / N)[-1, :2]
            rep = g + 2.0 * math.pi * np.round((rep - g) / (2.0 * math.pi))  # the goal + the turns it ends at
            if all(abs(T[i] - t) > 0.01 * t or not np.allclose(rep, q) for q, t, _ in starts):
                starts.append((rep, float(T[i]), u))
        return starts

    def solve(
        self,
        state: ArrayLike,
        goal: ArrayLike,
        guesses: list[tuple[float, FloatArray]] | None = None,
        representatives: list[FloatArray] | None = None,
    ) -> Maneuver:
        """The fastest maneuver found from ``state (4,)`` to ``goal (2,)`` (any whole turns) at rest.

        ``guesses`` replace the configured initial guesses and ``representatives`` the goal
        representatives (a warm-started replan passes one of each); with ``config.arcs_starts`` the
        bang-bang warm starts (:meth:`arcs_starts`) are tried too, unless ``guesses`` are given, and the
        default multi-start after them where ``config.fallback_above`` says so.

        Raises:
            RuntimeError: if no start converges (on any goal representative) or no grid length works.
        """
        s = finite_vector("state", state, 4)
        candidates: list[tuple[Solution, FloatArray]] = []
        reps = self.goal_representatives(s, goal) if representatives is None else representatives
        profiles = guesses is not None or bool(self.config.durations and self.config.profiles)
        for rep in reps if profiles else []:
            candidates += [(sol, rep) for sol in self.free_time(s, rep, guesses)]
        for rep, T, u in self.arcs_starts(s, goal) if guesses is None else []:
            candidates += [(sol, rep) for sol in self.free_time(s, rep, [(T, u)])]
        if guesses is None and min((c[0].T for c in candidates), default=math.inf) > self.config.fallback_above:
            default = MinTimeConfig()
            N, bound = self.config.intervals, self.u_bound
            fallback = [(T, _profile(name, N, bound)) for T in default.durations for name in default.profiles]
            for rep in self.goal_representatives(s, goal, default.turns):  # nearest turns first; enough is enough
                candidates += [(sol, rep) for sol in self.free_time(s, rep, fallback)]
                if min((c[0].T for c in candidates), default=math.inf) <= self.config.fallback_above:
                    break
        if not candidates:
            raise RuntimeError(
                f"no free-time start converged from state {s.tolist()} to goal {np.asarray(goal).tolist()}"
            )
        candidates.sort(key=lambda c: c[0].T)
        optima = tuple(sorted(c[0].T for c in candidates))
        for sol, rep in candidates[:3]:  # the grid stage from the best free-time optima
            grid = self.on_grid(s, rep, sol)
            if grid is not None:
                g, err = grid
                return Maneuver(candidates[0][0].T, self.dt, g.u, g.x, rep, err, optima)
        raise RuntimeError(f"no grid solution near T*={candidates[0][0].T:.3f} s from state {s.tolist()}")
