"""The paper's three-phase steering controller as a stable-baselines3-style policy.

De Luca, Mattone and Oriolo (1996), Sects. 2.3 and 4.2. At every decision point the
controller reads the state from the observation (:func:`underactuated_env.obs_to_state`)
and plans one open-loop segment, which it then plays out step by step (sampled feedback
across segments, open loop within one):

1. **alignment** (Sect. 2.3, phase 1): bring ``q1`` to its goal at rest
   (:mod:`controllers.alignment`).
2. **transition** (Sect. 4.2): coasting (``u = 0`` keeps ``dq2`` constant) and
   velocity-shaping cycles until the contraction conditions hold.
3. **contraction** (Sect. 4.2): iterative steering with the cyclic input of Fig. 2, its
   duration ``T2`` from eq. (7) and its amplitude ``A`` from eq. (9), so that
   ``|e2'| <= eta1 |e2|`` (10) and ``|dq2'| <= eta2 |dq2|`` (11). ``q1`` returns to its
   goal at the end of every cycle.

Contraction conditions for every quadrant (generalizing eq. 12): eq. (9) says one cycle at
``q2`` changes ``dq2`` only with the sign of ``sin 2 q2``. To brake, ``dq2`` must have the
opposite sign; to approach the goal, ``dq2`` must point at it. So with
``sigma = sign(sin 2 q2_goal)`` the goal must be approached from the side ``sigma`` (from
above in Q1/Q3, from below in Q2/Q4), through the part of the goal's quadrant on that side,
with ``sign(dq2) = -sigma``. For a goal on a singular line ``q2 = k pi/2`` either side will
do; the controller takes the side its velocity already points from.

Two planners choose ``A`` (and ``T2``) for each cycle:

* ``"nilpotent"``: eqs. (7) and (9) in closed form, as in the paper;
* ``"model"``: the same targets met on the true reduced model, by simulating candidate
  cycles in one batch of the integrator and taking the best (:meth:`ThreePhaseController._best_cycle`).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace
from typing import Any, Literal, NamedTuple

import gymnasium as gym
import numpy as np
from numpy.typing import ArrayLike, NDArray

from controllers.alignment import bang_bang_alignment, paper_terminal_law
from controllers.nilpotent import EIGHT_SEGMENT_SIGNS, FOUR_SEGMENT_SIGNS
from underactuated_env import dynamics, integrator
from underactuated_env.observation import OBS_DIM

__all__ = ["ControllerConfig", "PhaseRecord", "ThreePhaseController"]

HALF_PI = 0.5 * math.pi


@dataclass(frozen=True)
class ControllerConfig:
    """Tuning of :class:`ThreePhaseController`; every field has a unit and a default."""

    T2_min: float = 0.4
    """Shortest contraction cycle [s] chosen from eq. (7) (shorter only to avoid overshoot)."""
    T2_max: float = 2.0
    """Longest contraction cycle [s]. T2_min = T2_max = 1 is the paper's constant T2 = 1 s."""
    eta: float = 0.5
    """Target contraction rate per cycle for both |e2| and |dq2| (eta1 = eta2 < 1)."""
    eta1_min: float = 0.25
    """The drift of one cycle may remove at most (1 - eta1_min) of the q2 error (no overshoot)."""
    eta2_min: float = 0.3
    """A cycle may remove at most (1 - eta2_min) of |dq2| (no velocity reversal)."""
    eta2_max: float = 0.9
    """A contraction cycle removes at least (1 - eta2_max) of |dq2| (when the input bound allows)."""
    amplitude_fraction: float = 0.95
    """Cycle amplitudes stay below this fraction of u_max [-]."""
    planner: Literal["nilpotent", "model"] = "model"
    """How A and T2 are chosen: eqs. (7), (9) in closed form, or on the true reduced model."""
    use_four_segment: bool = True
    """Model planner: also try cycles with int z3 != 0 (the dq2^2 term of eq. 8)."""
    alignment: Literal["bang_bang", "paper"] = "bang_bang"
    """Alignment law: exact discrete time-optimal, or the paper's terminal law then exact finish."""
    gamma: float = 0.5
    """Gain of the paper's terminal law [rad/s^2] (clipped to u_max)."""
    shape_speed: bool = True
    """Transition also speeds the arm up toward the cruise speed and slows it down before the
    last quadrants; False coasts between reversals, as the paper describes."""
    transit_T2: float = 1.5
    """Duration of velocity-shaping cycles in the transition [s]."""
    cruise_speed: float = 0.5
    """Largest |dq2| [rad/s] the transition aims for while travelling to the contraction region."""
    min_speed: float = 0.05
    """Below this |dq2| [rad/s] coasting is too slow: the transition pushes instead."""
    braking_T2: float = 1.0
    """Cycle duration [s] assumed when estimating how much the arm can be braked (eq. 9 is
    trusted only for moderate cycles)."""
    entry_safety: float = 0.8
    """Fraction of the estimated braking capacity of the contraction region used to set the
    speed at which the arm enters it [-]."""
    entry_backoff: float = 0.6
    """After an approach that overshoots, the entry speed of later approaches is scaled by this [-]."""
    max_coast: float = 4.0
    """Longest coasting segment before re-planning [s]."""
    max_slow_coast: float = 25.0
    """Inside the region, a coast longer than this [s] is replaced by a nudge (or going out and
    back in); outside it, by speeding up."""
    qa_brake_zone: float = 0.5
    """Crossing Qa too slowly, the arm speeds up until this close [rad] to the region, then brakes ..."""
    qa_approach_time: float = 5.0
    """... in stages, each aiming at reaching the region in this time [s] (not below the entry speed)."""
    nudge_distance: float = 0.05
    """Stopped short of the goal by less than this [rad], try one cycle toward it first."""
    creep_time: float = 10.0
    """A nudge aims at covering the distance left in this time [s]."""
    align_tolerance: float = 1e-6
    """q1 counts as aligned when |e1| [rad] and |dq1| [rad/s] are below this."""
    hold_angle: float = 3e-4
    """End game: once |e2| [rad] is below this, cycles only brake dq2 (by settle_eta per cycle) ..."""
    settle_eta: float = 0.3
    """... keeping this fraction of |dq2| per cycle [-] (0.3 leaves room for a 20% model error) ..."""
    hold_velocity: float = 1e-7
    """... until |dq2| [rad/s] is below this; then the arm holds still (u = 0): the drift left
    moves q2 by 1e-5 rad in 100 s."""

    def __post_init__(self) -> None:
        if self.T2_min > self.T2_max:
            raise ValueError(f"ControllerConfig.T2_min ({self.T2_min}) must not exceed T2_max ({self.T2_max})")
        for name in (
            "T2_min",
            "T2_max",
            "braking_T2",
            "transit_T2",
            "max_slow_coast",
            "cruise_speed",
            "min_speed",
            "max_coast",
            "gamma",
        ):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"ControllerConfig.{name} must be finite and > 0, got {value!r}")
        if not math.isfinite(self.entry_safety) or self.entry_safety <= 0:
            raise ValueError(f"ControllerConfig.entry_safety must be finite and > 0, got {self.entry_safety!r}")
        for name in ("eta", "eta1_min", "eta2_min", "eta2_max", "amplitude_fraction", "entry_backoff"):
            value = getattr(self, name)
            if not 0 < value < 1 and not (name == "amplitude_fraction" and value == 1):
                raise ValueError(f"ControllerConfig.{name} must lie in (0, 1), got {value!r}")
        if self.planner not in ("nilpotent", "model"):
            raise ValueError(f"ControllerConfig.planner must be 'nilpotent' or 'model', got {self.planner!r}")
        if self.alignment not in ("bang_bang", "paper"):
            raise ValueError(f"ControllerConfig.alignment must be 'bang_bang' or 'paper', got {self.alignment!r}")


@dataclass
class PhaseRecord:
    """One planned segment: when it started [s from episode start], its phase and the state then."""

    time: float
    phase: str
    detail: str
    state: NDArray[np.float64]
    goal: NDArray[np.float64]
    duration: float


@dataclass
class _Episode:
    plan: NDArray[np.float32] = field(default_factory=lambda: np.zeros((0, 1), dtype=np.float32))
    """The planned actions ``(k, 1)`` float32; ``plan[cursor]`` is the next."""
    cursor: int = 0
    steps: int = 0
    phase: str = "start"
    history: list[PhaseRecord] = field(default_factory=list)
    keeps_history: bool = True
    """False for envs 1.. of a batch: only env 0's history is kept (memory would grow with N otherwise)."""
    entry_scale: float = 1.0
    """Shrinks after every approach that could not avoid overshooting the goal."""


@dataclass
class _Batch:
    """Plans of n envs for batched ``predict``: row j of ``table`` holds env j's plan, ``length[j]`` long.

    While a controller is in batched mode these arrays, not the episodes' ``plan``, ``cursor``
    and ``steps``, are current; ``ThreePhaseController._unbatch`` writes them back.
    """

    episodes: list[_Episode]
    table: NDArray[np.float32]
    """``(n, L)`` planned actions."""
    length: NDArray[np.int64]
    cursor: NDArray[np.int64]
    steps: NDArray[np.int64]
    rows: NDArray[np.int64]
    """``arange(n)``, to look up every env's next action at once."""

    @classmethod
    def of(cls, episodes: list[_Episode]) -> _Batch:
        """The batched form of the episodes' current plans (nothing is lost on entering batched mode)."""
        n = len(episodes)
        width = max([8, *(len(ep.plan) for ep in episodes)])
        batch = cls(
            episodes,
            np.zeros((n, width), dtype=np.float32),
            np.zeros(n, dtype=np.int64),
            np.zeros(n, dtype=np.int64),
            np.array([ep.steps for ep in episodes], dtype=np.int64),
            np.arange(n),
        )
        for j, ep in enumerate(episodes):
            batch.store(j, ep.plan, ep.cursor)
        return batch

    def store(self, j: int, plan: NDArray[np.float32], cursor: int = 0) -> None:
        """Put env j's plan ``(k, 1)`` in its row (widening the table if needed), its cursor at ``cursor``."""
        k = len(plan)
        if k > self.table.shape[1]:
            wider = np.zeros((len(self.table), max(k, 2 * self.table.shape[1])), dtype=np.float32)
            wider[:, : self.table.shape[1]] = self.table
            self.table = wider
        self.table[j, :k] = plan[:, 0]
        self.length[j] = k
        self.cursor[j] = cursor


def _constant_runs(inputs: NDArray[np.float64]) -> list[tuple[int, int]]:
    """``[start, stop)`` column ranges over which every row of ``inputs (M, n)`` is constant.

    A zero-order-hold input constant over r periods is one period of length r dt for the
    model (:func:`integrator.step` picks its substeps from the length), so the planners
    simulate a cycle segment by segment rather than period by period.
    """
    n = inputs.shape[1]
    changes = np.flatnonzero(np.any(inputs[:, 1:] != inputs[:, :-1], axis=0)) + 1
    bounds = [0, *changes.tolist(), n]
    return list(itertools.pairwise(bounds))


_OBS_SHAPE = (OBS_DIM,)
_EIGHT = np.asarray(EIGHT_SEGMENT_SIGNS, dtype=np.float64)
_FOUR_BY_SEGMENT = np.repeat(np.asarray(FOUR_SEGMENT_SIGNS, dtype=np.float64), 2)
"""The four-segment profile's sign on each of the eight segments of a cycle."""


def _segment_runs(a8: ArrayLike, a4: ArrayLike = 0.0) -> tuple[NDArray[np.float64], list[tuple[int, int]]]:
    """Cycles of amplitudes ``a8``, ``a4`` ``(M,)`` as constant runs: ``(run_values (M, R), runs)``.

    The input on segment j of a cycle is ``a8 E[j] + a4 F[j]`` (the eight- and four-segment
    signs); consecutive segments where every candidate's input is the same make one run.
    """
    a8_col = np.asarray(a8, dtype=np.float64).reshape(-1, 1)
    a4_col = np.broadcast_to(np.asarray(a4, dtype=np.float64), a8_col.shape[:1]).reshape(-1, 1)
    values = a8_col * _EIGHT + a4_col * _FOUR_BY_SEGMENT  # (M, 8): the input on each segment
    runs = _constant_runs(values)
    return values[:, [start for start, _ in runs]], runs


class _CycleCost(NamedTuple):
    """What the end state of a candidate cycle from ``(0, q2, 0, v)`` costs; inf: inadmissible.

    ``kind`` 0, reach a velocity: ``params = (v_target, allow_reversal, has_goal, q2_goal, -d)``;
    the cost is ``|dq2' - v_target|``, inf where dq2 reversed (unless allowed) or where q2 went
    past ``q2_goal`` along d (if given).

    ``kind`` 1, a contraction cycle: ``params = (q2_goal, -d, speed, ratio, 0)``; with ``p'`` the
    distance left to the goal, the cost is ``max(p', ratio |dq2'|)`` plus a penalty for leaving
    the target line ``p = ratio |dq2|`` on either side, more on the fast side (too fast for the
    distance left means overshoot); inf where q2 overshot, dq2 reversed or |dq2| grew.
    """

    kind: int
    v: float
    params: tuple[float, float, float, float, float]

    def values(self, end: NDArray[np.float64]) -> NDArray[np.float64]:
        """Costs ``(M,)`` of end states ``(M, 4)``."""
        v = self.v
        if self.kind == 0:
            v_target, allow_reversal, has_goal, q2_goal, minus_d = self.params
            c = np.abs(end[:, 3] - v_target)
            if not allow_reversal:
                c = np.where(end[:, 3] * v > 0, c, np.inf)
            if has_goal:
                c = np.where(minus_d * dynamics.wrap_angle(end[:, 1] - q2_goal) > 0, c, np.inf)
            return c
        q2_goal, minus_d, speed, ratio, _ = self.params
        p_end = minus_d * dynamics.wrap_angle(end[:, 1] - q2_goal)
        ok = (p_end > 0) & (end[:, 3] * v > 0) & (np.abs(end[:, 3]) <= speed)
        along = ratio * np.abs(end[:, 3])
        value = np.maximum(p_end, along) + 0.5 * np.abs(p_end - along) + 1.5 * np.maximum(along - p_end, 0.0)
        return np.where(ok, value, np.inf)


FOUR_SEGMENT_MIN_SPEED = 0.0
"""The model planner tries four-segment mixtures when |dq2| [rad/s] exceeds this."""

PLAN_PHASE_STEP = 0.4
"""Largest phase advance [rad] per substep in the planners' simulations (the env uses 0.125)."""


def _decode(obs: list[float]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`obs_to_state` of one observation's 10 values, on floats: ``(state (4,), goal (2,))``."""
    c1, s1, c2, s2, dq1, dq2, gc1, gs1, gc2, gs2 = obs
    state = np.array([math.atan2(s1, c1), math.atan2(s2, c2), dq1, dq2])
    return state, np.array([math.atan2(gs1, gc1), math.atan2(gs2, gc2)])


def _quadrant_bounds(q2: float) -> tuple[float, float]:
    """The singular lines k pi/2 just below and above ``q2`` [rad] (unwrapped)."""
    k = math.floor(q2 / HALF_PI)
    return k * HALF_PI, (k + 1) * HALF_PI


def _distance_to_line(q2: float, v: float) -> float:
    """Distance [rad] from ``q2`` to the next singular line in the direction of ``v``."""
    low, high = _quadrant_bounds(q2)
    return (high - q2) if v > 0 else (q2 - low)


def _quadrant_index(q2: float) -> int:
    """0..3 for Q1..Q4 (Q1 = [0, pi/2), Q2 = [pi/2, pi), Q3 = [-pi, -pi/2), Q4 = [-pi/2, 0))."""
    return math.floor(dynamics.wrap_angle_scalar(float(q2)) / HALF_PI) % 4


def _quadrant_role(q2: float, q2_goal: float, d: int) -> str:
    """Role of q2's quadrant for an approach along d: "R-quad", "Qa", "Qb" or "Qc".

    R-quad holds the contraction region (on the -d side of the goal); moving along d the
    quadrants come in the order Qc, Qb, Qa, R-quad.
    """
    region = _quadrant_index(q2_goal - d * 1e-9)
    offset = (_quadrant_index(q2) - region) * d % 4
    return ("R-quad", "Qc", "Qb", "Qa")[offset]


def _region_depth(q2_goal: float, d: int) -> float:
    """Width [rad] of the contraction region: from the goal to the singular line on the side -d.

    The arm approaches from that side, so the region is the part of the goal's quadrant
    there; a goal on a singular line has a whole quadrant.
    """
    tiny = 1e-12
    if d > 0:
        low = math.floor((q2_goal - tiny) / HALF_PI) * HALF_PI
        return q2_goal - low
    high = (math.floor((q2_goal + tiny) / HALF_PI) + 1) * HALF_PI
    return high - q2_goal


class ThreePhaseController:
    """Reference policy: alignment, transition, contraction (iterative steering).

    Implements stable-baselines3's ``predict`` on observations alone, single ``(10,)`` or
    batched ``(n_envs, 10)``; one plan is kept per env index. Actions are ``u / u_max`` and
    every planned ``|u|`` is at most ``amplitude_fraction * u_max``.

    Args:
        K: coupling constant the controller assumes [-].
        dt: control period of the env [s].
        u_max: input bound of the env [rad/s^2] (action 1.0).
        config: tuning, :class:`ControllerConfig`.
    """

    def __init__(self, K: float, dt: float, u_max: float, config: ControllerConfig | None = None) -> None:
        for name, value in (("K", K), ("dt", dt), ("u_max", u_max)):
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"{name} must be finite and > 0, got {value!r}")
        self.K = float(K)
        self.dt = float(dt)
        self.u_max = float(u_max)
        self.config = config or ControllerConfig()
        self.a_max = self.config.amplitude_fraction * self.u_max
        self._episodes: list[_Episode] = []
        self._batch: _Batch | None = None
        """Batched mode: the episodes' plans, cursors and step counts as arrays (see :class:`_Batch`)."""
        self._episode = _Episode()
        self._entry_cache: dict[tuple[float, int], tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
        self._profile_cache: dict[int, tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
        self._candidate_cache: dict[bool, tuple[NDArray[np.float64], NDArray[np.float64], list[tuple[int, int]]]] = {}

    @classmethod
    def from_env(cls, env: gym.Env[Any, Any], **config: Any) -> ThreePhaseController:
        """Build from an env's ``K``, ``dt`` and ``u_max`` (read from ``env.unwrapped``)."""
        base = env.unwrapped
        for name in ("K", "dt", "u_max"):
            if not hasattr(base, name):
                raise ValueError(f"env has no attribute {name!r}; expected an Underactuated2R env")
        return cls(base.K, base.dt, base.u_max, ControllerConfig(**config))  # type: ignore[attr-defined]

    def with_config(self, **changes: Any) -> ThreePhaseController:
        """A new controller with some config fields changed."""
        return ThreePhaseController(self.K, self.dt, self.u_max, replace(self.config, **changes))

    # ------------------------------------------------------------------ policy API
    def reset(self) -> None:
        """Forget every plan (start of new episodes)."""
        self._episodes = []
        self._batch = None

    @property
    def history(self) -> list[PhaseRecord]:
        """Planned segments of env 0's current episode (one record per replan).

        Only env 0's history is kept: batched over many envs and long episodes, every env's
        records would take memory in proportion to N times the episode length.
        """
        return self._episodes[0].history if self._episodes else []

    @property
    def phase(self) -> str:
        """Phase of env 0's current segment."""
        return self._episodes[0].phase if self._episodes else "start"

    def predict(
        self,
        observation: NDArray[Any],
        state: tuple[NDArray[Any], ...] | None = None,
        episode_start: NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], tuple[NDArray[Any], ...] | None]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` float32 in [-1, 1] for observations ``(10,)`` or ``(n_envs, 10)``.

        ``state`` is passed through (the controller keeps its plans itself); ``episode_start``
        ``(n_envs,)`` clears the plan of each env where it is True. ``deterministic`` is ignored:
        the controller is deterministic.
        """
        episodes = self._episodes
        if (
            episode_start is None
            and len(episodes) == 1
            and type(observation) is np.ndarray
            and observation.shape == _OBS_SHAPE
            and self._batch is None
        ):
            # one env (the common case): between replans the next planned action, the state unread;
            # a finite sum proves every entry finite (cheaper than np.isfinite(...).all())
            values = observation.tolist()
            if not math.isfinite(sum(values)) and not np.isfinite(observation).all():
                raise ValueError("observation contains NaN or inf")
            return self._next_action(episodes[0], values), state
        obs = np.asarray(observation, dtype=np.float64)
        if obs.shape != _OBS_SHAPE and (obs.ndim != 2 or obs.shape[1] != OBS_DIM):
            raise ValueError(f"observation must have shape ({OBS_DIM},) or (n_envs, {OBS_DIM}), got {obs.shape}")
        if not np.all(np.isfinite(obs)):
            raise ValueError("observation contains NaN or inf")
        n = 1 if obs.ndim == 1 else obs.shape[0]
        starts: list[int] = []
        if episode_start is not None:
            flags = np.asarray(episode_start, dtype=bool).reshape(-1)
            if flags.shape != (n,):
                raise ValueError(f"episode_start must have one entry per env ({n}), got shape {flags.shape}")
            starts = np.flatnonzero(flags).tolist()
        if obs.ndim == 1:
            self._unbatch()
            if len(self._episodes) != 1 or starts:
                self._episodes = [_Episode()]
            return self._next_action(self._episodes[0], obs.tolist()), state
        return self._batched_actions(obs, starts), state

    def _next_action(self, ep: _Episode, values: list[float]) -> NDArray[np.float32]:
        """The next planned action ``(1,)`` of one env, planning anew from ``values`` (its observation) if due."""
        k = ep.cursor
        if k >= len(ep.plan):  # sampled feedback: the state is read only when a new plan is made
            self._replan(ep, *_decode(values))
            k = 0
        ep.steps += 1
        ep.cursor = k + 1
        return ep.plan[k]

    def _batched_actions(self, obs: NDArray[np.float64], starts: list[int]) -> NDArray[np.float32]:
        """Actions ``(n, 1)`` for observations ``(n, 10)``: one array lookup for all, a replan only where due."""
        n = obs.shape[0]
        batch = self._batch
        if batch is None or len(batch.episodes) != n:
            if len(self._episodes) != n:
                self._episodes = [_Episode(keeps_history=j == 0) for j in range(n)]
            batch = self._batch = _Batch.of(self._episodes)
        for j in starts:
            batch.episodes[j] = _Episode(keeps_history=j == 0)  # the same list as self._episodes
            batch.length[j] = batch.cursor[j] = batch.steps[j] = 0
        due = np.flatnonzero(batch.cursor >= batch.length)
        if len(due):
            for j, values in zip(due.tolist(), obs[due].tolist(), strict=True):
                ep = batch.episodes[j]
                ep.steps = int(batch.steps[j])
                self._replan(ep, *_decode(values))
                batch.store(j, ep.plan)
        actions = batch.table[batch.rows, batch.cursor].reshape(n, 1)
        batch.cursor += 1
        batch.steps += 1
        return actions

    def _unbatch(self) -> None:
        """Leave batched mode: the plans, cursors and step counts go back to the episodes."""
        batch = self._batch
        if batch is None:
            return
        for j, ep in enumerate(batch.episodes):
            ep.plan = batch.table[j, : batch.length[j]].reshape(-1, 1).copy()
            ep.cursor, ep.steps = int(batch.cursor[j]), int(batch.steps[j])
        self._batch = None

    # ------------------------------------------------------------------ planning
    def _replan(self, ep: _Episode, state: NDArray[np.float64], goal: NDArray[np.float64]) -> None:
        """Plan from ``state (4,)`` and ``goal (2,)`` (fresh arrays, kept in the history)."""
        self._episode = ep
        phase, detail, inputs = self._plan(state, goal)
        if len(inputs) == 0:
            raise RuntimeError(f"the {phase} planner ({detail}) returned an empty plan")
        actions = inputs / self.u_max
        np.minimum(np.maximum(actions, -1.0, out=actions), 1.0, out=actions)  # np.clip's bits, faster
        ep.plan = actions.astype(np.float32).reshape(-1, 1)
        ep.cursor = 0
        ep.phase = phase
        if ep.keeps_history:
            ep.history.append(PhaseRecord(ep.steps * self.dt, phase, detail, state, goal, len(inputs) * self.dt))

    def _plan(self, state: NDArray[np.float64], goal: NDArray[np.float64]) -> tuple[str, str, NDArray[np.float64]]:
        cfg = self.config
        e1 = dynamics.wrap_angle_scalar(float(state[0] - goal[0]))
        w = float(state[2])
        if abs(e1) > cfg.align_tolerance or abs(w) > cfg.align_tolerance:
            return "alignment", cfg.alignment, self._alignment(e1, w, float(state[1]), float(state[3]))
        q2, v = float(state[1]), float(state[3])
        e2 = dynamics.wrap_angle_scalar(float(q2 - goal[1]))
        if abs(e2) < cfg.hold_angle:
            return self._end_game(q2, v, e2)
        return self._phase_two(q2, v, float(goal[1]))

    def _end_game(self, q2: float, v: float, e2: float) -> tuple[str, str, NDArray[np.float64]]:
        """Inside the hold band |e2| < hold_angle: brake what can be braked, else let it drift.

        A cycle at q2 brakes dq2 only if ``sin(2 q2) dq2 < 0`` (eq. 9). A velocity of the other
        sign cannot be removed near the goal (the system is not small-time locally
        controllable there); the arm then drifts until it leaves the band and the transition
        brings it back.
        """
        cfg = self.config
        if abs(v) < cfg.hold_velocity:
            return "hold", "converged", np.zeros(8)
        cycle = 8 * self.dt
        toward = e2 * v < 0
        if math.sin(2.0 * q2) * v < 0:
            if toward:  # never carry q2 past the goal
                T2 = max(cycle, math.floor(min(cfg.T2_max, 0.5 * abs(e2) / abs(v)) / cycle + 1e-9) * cycle)
                inputs, label, _ = self._cycle_for_velocity(
                    q2, v, T2, cfg.settle_eta * v, False, q2 - e2, 1 if v > 0 else -1
                )
            else:
                T2 = cfg.T2_min
                inputs, label, _ = self._cycle_for_velocity(q2, v, T2, cfg.settle_eta * v, False)
            return "contraction", f"settle T2={T2:.3f}s {label}", inputs
        drift = (cfg.hold_angle + abs(e2) if toward else cfg.hold_angle - abs(e2)) / abs(v)
        return "hold", "drifting (cannot be braked here)", np.zeros(max(8, min(round(drift / self.dt) + 1, 400)))

    def _alignment(self, e1: float, w: float, q2: float, v: float) -> NDArray[np.float64]:
        if self.config.alignment == "bang_bang":
            if self.config.planner == "nilpotent" or (abs(e1) < 1e-3 and abs(w) < 1e-3):
                return bang_bang_alignment(e1, w, self.a_max, self.dt)
            # A fast alignment can throw the elbow (the centrifugal term grows as dq1^2): among
            # time-optimal alignments at a few input bounds, take the one leaving the smallest
            # |dq2| on the true model, time counted at 0.1 rad/s per second.
            plans = [bang_bang_alignment(e1, w, f * self.a_max, self.dt) for f in (1.0, 0.6, 0.35, 0.2)]
            costs = []
            for plan in plans:
                end = self._simulate(q2, v, plan[None, :])[0] if len(plan) else np.array([0.0, q2, 0.0, v])
                costs.append(abs(end[3]) + 0.1 * len(plan) * self.dt)
            return plans[int(np.argmin(costs))]
        gamma = min(self.config.gamma, self.a_max)
        # The paper's law, sampled, until it chatters in a band about the goal; then an exact finish.
        if abs(e1) > 2.0 * gamma * self.dt**2 or abs(w) > 2.0 * gamma * self.dt:
            return np.array([paper_terminal_law(e1, w, gamma)])
        return bang_bang_alignment(e1, w, self.a_max, self.dt)

    # -- phase two: transition and contraction ---------------------------------------
    def _approach_side(self, q2_goal: float, v: float) -> int:
        """+1: approach the goal from below (dq2 > 0); -1: from above (dq2 < 0)."""
        s = math.sin(2.0 * q2_goal)
        if abs(s) > 1e-9:
            return -1 if s > 0 else 1
        return 1 if v > 0 else -1

    def _phase_two(self, q2: float, v: float, q2_goal: float) -> tuple[str, str, NDArray[np.float64]]:
        d = self._approach_side(q2_goal, v)
        gap = _region_depth(q2_goal, d)
        # p: distance still to travel towards the goal along d (> 0: goal ahead) [rad]
        p = -d * dynamics.wrap_angle_scalar(q2 - q2_goal)
        if 0.0 < p < gap and d * v > 0.0:
            depth = self._entry_depth(q2_goal, d, gap, abs(v))
            if p / abs(v) > self.config.max_slow_coast and p > 3.0 * self.config.hold_angle:
                nudge = self._nudge(q2, v, p, d, q2_goal)
                if nudge is not None:
                    return nudge
                # far too slow, and nothing speeds this motion up here: go out to Qa and back
                v_back = self._back_speed(self._entry_speed(q2_goal, d, gap))
                return self._shaping_cycle(q2, v, -d * v_back, "reverse (too slow to coast in)")
            if p > depth + 0.01 * gap:
                # slower than the contraction's target line: coasting gets there sooner
                return self._coast((p - depth) / abs(v), "into the contraction region")
            return self._contraction(q2, v, p, d)
        return self._transition(q2, v, p, d, gap, q2_goal)

    def _nudge(
        self, q2: float, v: float, p: float, d: int, q2_goal: float
    ) -> tuple[str, str, NDArray[np.float64]] | None:
        """Close to the goal but (nearly) stopped short of it: one cycle toward it, if the true model has one.

        Near a singular line eq. (9) brakes but cannot push toward the goal; a mixture with the
        four-segment profile can (its large q1 excursion carries q2 to where the coupling acts).
        Aims at ``p / creep_time`` without carrying q2 past the goal; None when no such cycle is
        found (model planner only), and the caller goes out and back in instead.
        """
        cfg = self.config
        if cfg.planner != "model" or p > cfg.nudge_distance:
            return None
        target = d * p / cfg.creep_time
        for T2 in (cfg.T2_min, 0.5 * (cfg.T2_min + cfg.T2_max), cfg.T2_max):
            T2 = max(8 * self.dt, math.floor(T2 / (8 * self.dt) + 1e-9) * 8 * self.dt)
            inputs, label, _ = self._cycle_for_velocity(q2, v, T2, target, True, q2_goal, d)
            end = self._simulate(q2, v, inputs[None, :])[0]
            if end[3] * d > 0.25 * abs(target) and abs(end[3]) < 4.0 * abs(target):
                return "transition", f"nudge toward the goal T2={T2:.3f}s {label}", inputs
        return None

    def _contraction(self, q2: float, v: float, p: float, d: int) -> tuple[str, str, NDArray[np.float64]]:
        """One cycle of iterative steering: T2 from eq. (7), A from eq. (9), so that (10), (11) hold."""
        cfg = self.config
        speed = abs(v)
        cycle = 8 * self.dt
        q2_goal = q2 + d * p
        # (10) with eq. (7): the cycle moves q2 by dq2 T2; aim at p' = eta p, never below eta1_min p
        t_safe = (1.0 - cfg.eta1_min) * p / speed
        T2 = min(max((1.0 - cfg.eta) * p / speed, cfg.T2_min), cfg.T2_max, t_safe)
        T2 = max(cycle, math.floor(T2 / cycle + 1e-9) * cycle)
        longest = max(cycle, math.floor(min(cfg.T2_max, t_safe) / cycle + 1e-9) * cycle)
        # (11): aim at the speed that puts the next cycle on p / |dq2| = T2' / (1 - eta), with T2'
        # the shortest cycle that can brake by (1 - eta) using half the amplitude (eq. 9), so
        # the cycles shorten (and convergence speeds up in time) as the velocity falls
        v_target, t_next = self._contraction_speed_target(q2 + v * T2, speed, p - speed * T2)
        if cfg.planner == "nilpotent":
            inputs, label, reached = self._cycle_for_velocity(q2, v, T2, d * v_target, False)
            if not reached and longest > T2 + 1e-9:
                # not enough braking at full amplitude: a longer cycle brakes more (eq. 9 grows as T2^3)
                T2 = longest
                v_target, _ = self._contraction_speed_target(q2 + v * T2, speed, p - speed * T2)
                inputs, label, _ = self._cycle_for_velocity(q2, v, T2, d * v_target, False)
            return "contraction", f"T2={T2:.3f}s {label}", inputs
        # model planner: on the true model, minimize max(p', r |dq2'|), r = T2' / (1 - eta), the
        # distance to go measured along the target line, without overshoot, reversal or speed-up
        ratio = t_next / (1.0 - cfg.eta)

        cost = _CycleCost(1, v, (q2_goal, float(-d), speed, ratio, 0.0))
        best: tuple[float, float, NDArray[np.float64], str] | None = None
        for T in sorted({T2, longest}):
            inputs, label, value = self._best_cycle(q2, v, T, cost)
            if best is None or value < best[0]:
                best = (value, T, inputs, label)
        assert best is not None
        if not math.isfinite(best[0]):
            inputs, label, _ = self._cycle_for_velocity(q2, v, T2, 0.0, False)
            # the arm came in too fast for this goal: come in slower next time
            self._episode.entry_scale *= cfg.entry_backoff
            return "contraction", f"T2={T2:.3f}s {label} (no cycle avoids overshoot: hardest braking)", inputs
        return "contraction", f"T2={best[1]:.3f}s {best[3]}", best[2]

    def _contraction_speed_target(self, q2: float, speed: float, p_next: float) -> tuple[float, float]:
        """``(|dq2| [rad/s], T2' [s])`` to aim at after a cycle leaving p_next [rad] to go."""
        cfg = self.config
        authority = 0.5 * self.K**2 * max(abs(math.sin(2.0 * q2)), 1e-6) * self.a_max**2 / 384.0
        target = cfg.eta2_max * speed
        for _ in range(3):
            t_next = min(max((1.0 - cfg.eta) * target / authority, 0.0) ** (1.0 / 3.0), cfg.T2_max)
            t_next = max(t_next, cfg.T2_min)
            target = (1.0 - cfg.eta) * max(p_next, 0.0) / t_next
        return min(max(target, cfg.eta2_min * speed), cfg.eta2_max * speed), t_next

    def _transition(
        self, q2: float, v: float, p: float, d: int, gap: float, q2_goal: float
    ) -> tuple[str, str, NDArray[np.float64]]:
        """Coasting and velocity-shaping cycles that lead into the contraction region (Sect. 4.2).

        Quadrants are named by their place relative to the region's quadrant R-quad along the
        approach direction d: ``Qa`` (just before it), ``Qb`` (two before), ``Qc`` (just after).
        A cycle brakes motion along d in R-quad and Qb and accelerates it in Qa and Qc (eq. 9),
        and the other way round for motion against d.
        """
        cfg = self.config
        v_entry = self._entry_speed(q2_goal, d, gap)
        v_back = self._back_speed(v_entry)
        role = _quadrant_role(q2, q2_goal, d)
        sin2 = math.sin(2.0 * q2)
        if abs(v) < min(cfg.min_speed, 0.5 * v_entry):
            # nearly at rest: a cycle changes dq2 with the sign of sin 2q2, whatever we wish
            push = 1.0 if sin2 > 0 else -1.0
            if push * d > 0:
                target = v_entry if role == "Qa" else cfg.cruise_speed
            else:
                target = v_back if role == "R-quad" else cfg.cruise_speed
            return self._shaping_cycle(q2, v, push * target, "push")
        to_line = _distance_to_line(q2, v)
        if d * v > 0:
            if role == "R-quad":  # past the goal: reverse here and come back through the region
                return self._shaping_cycle(q2, v, -d * v_back, "reverse past the goal")
            if role == "Qc":
                if cfg.shape_speed and abs(v) < 0.8 * cfg.cruise_speed:
                    return self._shaping_cycle(q2, v, d * cfg.cruise_speed, "speed up")
                return self._coast(to_line / abs(v), "to the last braking quadrant")
            if role == "Qb":
                return self._brake_late(q2, v, v_entry, d)
            # Qa: eq. 9 cannot brake this motion any more; coast into the region
            if cfg.shape_speed and abs(v) < 0.7 * v_entry:
                return self._shaping_cycle(q2, v, d * v_entry, "speed up to entry speed")
            distance = (p - self._entry_depth(q2_goal, d, gap, abs(v))) % (2.0 * math.pi)
            if cfg.planner == "model" and cfg.shape_speed:
                late = self._qa_slow_entry(q2, v, v_entry, d, distance, to_line)
                if late is not None:
                    return late
            return self._coast(distance / abs(v), "into the contraction region")
        # motion against d: reverse in Qa (next to the region), elsewhere prepare for it
        if role == "Qa":
            return self._shaping_cycle(q2, v, d * v_entry, "reverse")
        if cfg.shape_speed and role == "Qc" and abs(v) > 1.05 * v_back:
            return self._shaping_cycle(q2, v, -d * v_back, "brake before reversal")
        if cfg.shape_speed and role == "R-quad" and abs(v) < 0.7 * v_back:
            return self._shaping_cycle(q2, v, -d * v_back, "speed up toward reversal")
        if cfg.shape_speed and to_line / abs(v) > cfg.max_slow_coast:
            return self._shaping_cycle(q2, v, -d * v_back, "speed up (coasting too slow)")
        return self._coast(to_line / abs(v), "toward the reversal quadrant")

    def _qa_slow_entry(
        self, q2: float, v: float, v_entry: float, d: int, distance: float, to_line: float
    ) -> tuple[str, str, NDArray[np.float64]] | None:
        """Crossing Qa at a tiny entry speed (a goal next to a singular line) would take too long.

        Far from the region, speed up (eq. 9 accelerates the approach in Qa); within
        ``qa_brake_zone`` of it, brake to the entry speed with a cycle the true model finds (the
        four-segment mixtures brake here where eq. 9 cannot), if one gets halfway there at least.
        None: just coast.
        """
        cfg = self.config
        # brake in stages: aim at reaching the line in qa_approach_time, never below the entry speed
        target = max(v_entry, to_line / cfg.qa_approach_time)
        if abs(v) > 1.05 * target and to_line < cfg.qa_brake_zone:
            cycle = 8 * self.dt
            T2 = max(cycle, math.floor(cfg.transit_T2 / cycle) * cycle)
            inputs, label, _ = self._cycle_for_velocity(q2, v, T2, d * target, False)
            end = self._simulate(q2, v, inputs[None, :])[0]
            same_quadrant = _quadrant_index(float(end[1])) == _quadrant_index(q2)
            if abs(end[3] - d * target) <= 0.5 * abs(v - d * target) and same_quadrant:
                return "transition", f"brake in Qa T2={T2:.3f}s {label}", inputs
            return None
        if distance / abs(v) > cfg.max_slow_coast and to_line > cfg.qa_brake_zone:
            v_travel = self._back_speed(v_entry)
            if abs(v) < 0.7 * v_travel:
                return self._shaping_cycle(q2, v, d * v_travel, "speed up across Qa")
        return None

    def _back_speed(self, v_entry: float) -> float:
        """Speed [rad/s] of the motion away from the region toward the reversal quadrant.

        Twice the entry speed (the reversal then has little to brake), but at least fast enough
        to cross a quadrant in ``max_slow_coast``: near singular lines the entry speed is tiny.
        """
        cfg = self.config
        return min(cfg.cruise_speed, max(2.0 * v_entry, HALF_PI / cfg.max_slow_coast))

    def _ratio(self) -> float:
        """``p / |dq2|`` [s] on the contraction's target line (both contract by eta per cycle)."""
        return self.config.T2_max / (1.0 - self.config.eta)

    def _brake_late(self, q2: float, v: float, v_entry: float, d: int) -> tuple[str, str, NDArray[np.float64]]:
        """In the last quadrant that can brake the approach, coast first and brake just in time.

        Braking capacity from eq. (9) with cycles of duration T: ``d(v^2)/dq2 = 2 G |sin 2q2|``,
        ``G = entry_safety K^2 T^2 A_max^2 / 384``; from x rad into the quadrant to its end that
        is ``G (1 + cos 2x)``.
        """
        cfg = self.config
        to_line = _distance_to_line(q2, v)
        if abs(v) <= 1.05 * v_entry:
            return self._coast(to_line / abs(v), "at entry speed")
        G = cfg.entry_safety * self.K**2 * cfg.braking_T2**2 * self.a_max**2 / 384.0
        need = 1.5 * (v * v - v_entry * v_entry)
        x_now = HALF_PI - to_line
        x_start = 0.5 * math.acos(min(1.0, max(-1.0, need / G - 1.0)))
        if x_start - x_now > 0.05:
            return self._coast((x_start - x_now) / abs(v), "before braking to entry speed")
        return self._shaping_cycle(q2, v, d * v_entry, "brake to entry speed")

    def _braking_profile(self, q2_goal: float, d: int, gap: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(p, v_cap)``: the largest speed [rad/s] at distance p [rad] from the goal that can be braked.

        ``b(p)``, the braking of one full-amplitude cycle of duration ``braking_T2`` at
        ``q2 = q2_goal - d p``, is eq. (9) for the nilpotent planner and a simulation on the
        true model for the model planner (near singular lines the true model brakes less than
        eq. 9 says). A cycle of duration T brakes about ``b (T / braking_T2)^3`` while q2 moves
        by ``|dq2| T``, with ``T = min(braking_T2, (1 - eta1_min) p / |dq2|)``; integrating
        ``d(v^2)/dp = 2 entry_safety b (T / braking_T2)^3 / T`` outward from the goal at rest
        gives v_cap.
        """
        cfg = self.config
        key = (round(q2_goal, 12), d)
        cached = self._entry_cache.get(key)
        if cached is not None:
            return cached
        ps = np.linspace(0.0, 0.98 * gap, 200)
        qs = q2_goal - d * ps
        Tb = cfg.braking_T2
        if cfg.planner == "nilpotent":
            brake = np.abs(np.sin(2.0 * qs)) * self.K**2 * Tb**3 * self.a_max**2 / 384.0
        else:
            probe = 0.05 * d
            inputs = self._cycle_inputs(Tb, self.a_max)
            ends = self._simulate_batch(qs, probe, np.stack([inputs, -inputs]))
            brake = np.maximum(0.0, np.maximum(*(-d * (end[:, 3] - probe) for end in ends)))
        # the same float64 operations, in the same order, on Python floats (faster)
        p_list, b_list = ps.tolist(), brake.tolist()
        v2 = [0.0] * len(p_list)
        keep, shortest, gain = 1.0 - cfg.eta1_min, 8 * self.dt, 2.0 * cfg.entry_safety
        for k in range(len(p_list) - 1):
            speed = math.sqrt(v2[k])
            T = Tb if speed == 0.0 else min(Tb, keep * p_list[k] / speed)
            T = max(T, shortest)
            v2[k + 1] = v2[k] + gain * b_list[k] * (T / Tb) ** 3 / T * (p_list[k + 1] - p_list[k])
        profile = (ps, np.sqrt(np.array(v2)))
        self._entry_cache[key] = profile
        return profile

    def _entry_speed(self, q2_goal: float, d: int, gap: float) -> float:
        """Speed [rad/s] at which the arm may enter the contraction region at its edge."""
        cfg = self.config
        v_cap = self._braking_profile(q2_goal, d, gap)[1]
        return float(np.clip(self._episode.entry_scale * v_cap[-1], 0.02 * cfg.min_speed, cfg.cruise_speed))

    def _entry_depth(self, q2_goal: float, d: int, gap: float, speed: float) -> float:
        """Distance p [rad] from the goal at which to start contracting when arriving at ``speed``.

        As deep as the contraction's target line ``p = T2_max / (1 - eta) |dq2|`` asks, but no
        deeper than where ``speed`` can still be braked.
        """
        ps, v_cap = self._braking_profile(q2_goal, d, gap)
        v_cap = self._episode.entry_scale * v_cap
        brakeable = ps[np.searchsorted(v_cap, min(speed, v_cap[-1]))] if speed < v_cap[-1] else ps[-1]
        return float(min(ps[-1], max(self._ratio() * speed, brakeable)))

    def _coast(self, duration: float, label: str) -> tuple[str, str, NDArray[np.float64]]:
        duration = min(duration + 1e-3, self.config.max_coast)
        steps = max(1, math.ceil(duration / self.dt - 1e-9))
        return "transition", f"coast {steps * self.dt:.3f}s ({label})", np.zeros(steps)

    def _shaping_cycle(self, q2: float, v: float, v_target: float, label: str) -> tuple[str, str, NDArray[np.float64]]:
        """A velocity-shaping cycle that keeps q2 inside its quadrant (eq. 9 holds there with one sign)."""
        cfg = self.config
        room = _distance_to_line(q2, v)
        cycle = 8 * self.dt
        t_fit = 0.85 * room / max(abs(v), 1e-9)
        if cfg.planner == "model" and abs(v) > cfg.cruise_speed:
            # fast: eq. 9 would flip sign within the cycle, but the planner simulates the true
            # model, and the dq2^2 term of eq. 8 (four-segment cycles) brakes across quadrants
            t_fit = cfg.transit_T2
        T2 = math.floor(min(cfg.transit_T2, t_fit) / cycle) * cycle
        if T2 < cycle:
            return self._coast(room / max(abs(v), 1e-9), f"to next quadrant before {label}")
        inputs, detail, _ = self._cycle_for_velocity(q2, v, T2, v_target, allow_reversal=True)
        return "transition", f"{label} T2={T2:.3f}s {detail}", inputs

    # -- cycle design ----------------------------------------------------------------
    def _profiles(self, T2: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The eight- and four-segment sign profiles of a cycle of duration T2, one entry per step (cached)."""
        m = round(T2 / (8 * self.dt))
        cached = self._profile_cache.get(m)
        if cached is None:
            eight = np.repeat(np.asarray(EIGHT_SEGMENT_SIGNS, dtype=np.float64), m)
            four = np.repeat(np.asarray(FOUR_SEGMENT_SIGNS, dtype=np.float64), 2 * m)
            cached = self._profile_cache[m] = (eight, four)
        return cached

    def _cycle_inputs(self, T2: float, a8: float, a4: float = 0.0) -> NDArray[np.float64]:
        eight, four = self._profiles(T2)
        return a8 * eight + a4 * four

    def _simulate_cycles(
        self, q2: float, v: float, T2: float, a8: ArrayLike, a4: ArrayLike = 0.0
    ) -> NDArray[np.float64]:
        """:meth:`_simulate` of the cycles ``_cycle_inputs(T2, a8[i], a4[i])``, segment by segment.

        The same constant runs and the same per-run inputs, so the same end states ``(M, 4)``.
        """
        return self._simulate_runs(q2, v, T2, *_segment_runs(a8, a4))

    def _simulate_runs(
        self, q2: float, v: float, T2: float, run_values: NDArray[np.float64], runs: list[tuple[int, int]]
    ) -> NDArray[np.float64]:
        """End states ``(M, 4)`` of cycles of duration T2 given as constant runs (:func:`_segment_runs`)."""
        return self._run(q2, v, run_values, self._run_durations(T2, runs))

    def _run_durations(self, T2: float, runs: list[tuple[int, int]]) -> list[float]:
        """Durations [s] of the constant runs (over a cycle's eight segments) of a cycle of duration T2."""
        m = round(T2 / (8 * self.dt))
        return [((stop - start) * m) * self.dt for start, stop in runs]

    def _run(self, q2: float, v: float, run_values: NDArray[np.float64], durations: list[float]) -> NDArray[np.float64]:
        """End states ``(M, 4)`` from ``(0, q2, 0, v)``, input ``run_values[:, r]`` held for ``durations[r]`` [s]."""
        s = np.zeros((run_values.shape[0], 4))
        s[:, 1] = q2
        s[:, 3] = v
        return integrator.step_runs(s, run_values, durations, self.K, PLAN_PHASE_STEP)

    def _simulate_batch(self, q2s: NDArray[np.float64], v: float, inputs: NDArray[np.float64]) -> NDArray[np.float64]:
        """End states ``(S, M, 4)`` of input sequences ``(S, n)`` from each ``(0, q2s[i], 0, v)``, true model."""
        rows, m = len(inputs), len(q2s)
        s = np.zeros((rows * m, 4))
        s[:, 1] = np.tile(q2s, rows)
        s[:, 3] = v
        runs = _constant_runs(inputs)
        values = np.repeat(inputs[:, [start for start, _ in runs]], m, axis=0)
        durations = [(stop - start) * self.dt for start, stop in runs]
        return integrator.step_runs(s, values, durations, self.K, PLAN_PHASE_STEP).reshape(rows, m, 4)

    def _simulate(self, q2: float, v: float, inputs: NDArray[np.float64]) -> NDArray[np.float64]:
        """End states ``(M, 4)`` of candidate input sequences ``(M, n)`` from ``(0, q2, 0, v)`` on the true model."""
        runs = _constant_runs(inputs)
        durations = [(stop - start) * self.dt for start, stop in runs]
        return self._run(q2, v, inputs[:, [start for start, _ in runs]], durations)

    def _cycle_for_velocity(
        self,
        q2: float,
        v: float,
        T2: float,
        v_target: float,
        allow_reversal: bool,
        q2_goal: float | None = None,
        d: int = 0,
    ) -> tuple[NDArray[np.float64], str, bool]:
        """One cycle of duration T2 bringing dq2 from ``v`` as close as possible to ``v_target``.

        With ``q2_goal`` the model planner rejects cycles that would carry q2 past it along d.
        Returns the inputs, a label, and whether the target is met (to within 10% of the
        change asked for) by the planner's own prediction.
        """
        n = round(T2 / self.dt)
        wanted = v_target - v
        if self.config.planner == "nilpotent":
            # eq. (9): dq2' - dq2 = T2^3 K^2 s2 c2 A^2 / 192
            s2c2 = math.sin(q2) * math.cos(q2)
            if s2c2 * wanted <= 0 or abs(s2c2) < 1e-12:
                return np.zeros(n), "A=0 (eq. 9 has the wrong sign here)", False
            amplitude = math.sqrt(192.0 * wanted / (T2**3 * self.K**2 * s2c2))
            reached = amplitude <= self.a_max
            amplitude = min(amplitude, self.a_max)
            return self._cycle_inputs(T2, amplitude), f"A={amplitude:.4g} (eq. 9)", reached

        has_goal = q2_goal is not None
        cost = _CycleCost(0, v, (v_target, float(allow_reversal), float(has_goal), q2_goal or 0.0, float(-d)))
        inputs, label, value = self._best_cycle(q2, v, T2, cost)
        if not math.isfinite(value):
            return np.zeros(n), "A=0 (no admissible cycle)", False
        return inputs, label, bool(value <= 0.1 * abs(wanted))

    def _candidates(self, four_segment: bool) -> tuple[NDArray[np.float64], NDArray[np.float64], list[tuple[int, int]]]:
        """The model planner's candidate cycles (cached: they do not depend on the state).

        Returns their amplitudes ``(M, 2)`` (eight-segment, four-segment) [rad/s^2] and, from
        :func:`_segment_runs`, their constant runs.
        """
        cached = self._candidate_cache.get(four_segment)
        if cached is None:
            magnitudes = np.concatenate([[0.0], self.a_max * np.logspace(-4.0, 0.0, 49)])
            cands = [(a, 0.0) for a in magnitudes] + [(-a, 0.0) for a in magnitudes[1:]]
            if four_segment:
                for frac in (0.25, 0.5, 0.75, 1.0):
                    for sign in (1.0, -1.0):
                        a4 = sign * frac * self.a_max
                        cands.extend((a, a4) for a in np.linspace(-(self.a_max - abs(a4)), self.a_max - abs(a4), 7))
            amps = np.array(cands)
            run_values, runs = _segment_runs(amps[:, 0], amps[:, 1])
            cached = self._candidate_cache[four_segment] = (amps, np.ascontiguousarray(run_values), runs)
        return cached

    def _best_cycle(self, q2: float, v: float, T2: float, cost: _CycleCost) -> tuple[NDArray[np.float64], str, float]:
        """Model planner: the candidate cycle of duration T2 whose simulated end state costs least.

        Candidates: the eight-segment profile at 49 log-spaced amplitudes of each sign and, when
        ``use_four_segment`` and |dq2| > 0.05 rad/s, mixtures with the four-segment profile
        (``int z3 != 0``, the dq2^2 term of eq. 8). A chosen eight-segment amplitude is refined
        on two zooming grids.
        """
        four_segment = self.config.use_four_segment and abs(v) > FOUR_SEGMENT_MIN_SPEED
        amps, run_values, runs = self._candidates(four_segment)
        a, b, value, refined = self._search(q2, v, T2, cost, amps, run_values, runs)
        if refined:
            return self._cycle_inputs(T2, a), f"A={a:.4g} (model)", value
        return self._cycle_inputs(T2, a, b), f"A8={a:.3f} A4={b:.3f} (model)", value

    def _search(
        self,
        q2: float,
        v: float,
        T2: float,
        cost: _CycleCost,
        amps: NDArray[np.float64],
        run_values: NDArray[np.float64],
        runs: list[tuple[int, int]],
    ) -> tuple[float, float, float, bool]:
        """:meth:`_best_cycle`'s search: ``(a8, a4, cost, refined)``."""
        values = cost.values(self._simulate_runs(q2, v, T2, run_values, runs))
        best = int(np.argmin(values))
        a, b = amps[best].tolist()
        value = float(values[best])
        if not (b == 0.0 and a != 0.0 and math.isfinite(value)):
            return a, b, value, False
        sign, lo, hi = math.copysign(1.0, a), abs(a) / 1.21, min(abs(a) * 1.21, self.a_max)
        for _ in range(2):
            grid = np.linspace(lo, hi, 17)
            refined = cost.values(self._simulate_cycles(q2, v, T2, sign * grid))
            k = int(np.argmin(refined))
            if refined[k] <= value:
                a, value = sign * float(grid[k]), float(refined[k])
            step = grid[1] - grid[0]
            lo, hi = max(0.0, float(grid[k]) - step), min(self.a_max, float(grid[k]) + step)
        return a, b, value, True
