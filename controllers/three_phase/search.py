"""The model planner's search: candidate cycles simulated on the true model, scored by a typed cost.

Candidates: the eight-segment profile at 49 log-spaced amplitudes of each sign (and zero) and, when
asked for, mixtures with the four-segment profile (``int z3 != 0``, the dq2^2 term of eq. 8). A chosen
eight-segment amplitude is refined on two zooming grids of 17 amplitudes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from controllers.three_phase.cycles import CycleModel, Runs, segment_runs, segment_values
from underactuated_env import dynamics

__all__ = ["ContractionCost", "CycleCost", "CycleSearch", "VelocityCost", "peak_base_speed"]

FloatArray = NDArray[np.float64]


class CycleCost(Protocol):
    """What the end states ``(M, 4)`` of candidate cycles cost ``(M,)``; inf: inadmissible."""

    def values(self, end: FloatArray) -> FloatArray: ...


@dataclass(frozen=True)
class VelocityCost:
    """Reach a velocity: the cost is ``|dq2' - v_target|`` [rad/s].

    Inadmissible: dq2 reversed from ``v`` (unless ``allow_reversal``), q2 carried past ``q2_goal`` [rad]
    along ``d`` (when a goal is given), or left farther than ``max_distance`` [rad] from it.
    """

    v: float
    v_target: float
    allow_reversal: bool
    q2_goal: float | None = None
    d: int = 0
    max_distance: float = math.inf

    def values(self, end: FloatArray) -> FloatArray:
        c = np.abs(end[:, 3] - self.v_target)
        if not self.allow_reversal:
            c = np.where(end[:, 3] * self.v > 0, c, np.inf)
        if self.q2_goal is not None:
            gap = dynamics.wrap_angle(end[:, 1] - self.q2_goal)
            c = np.where((-self.d * gap > 0) & (np.abs(gap) <= self.max_distance), c, np.inf)
        return c


@dataclass(frozen=True)
class ContractionCost:
    """A contraction cycle: with ``p'`` the distance left to ``q2_goal`` along ``d``, the cost is
    ``max(p', ratio |dq2'|)`` plus a penalty for leaving the target line ``p = ratio |dq2|`` on either
    side, more on the fast side (too fast for the distance left means overshoot).

    Inadmissible: q2 overshot, dq2 reversed from ``v``, or ``|dq2|`` grew beyond ``speed`` [rad/s].
    """

    v: float
    q2_goal: float
    d: int
    speed: float
    ratio: float
    """[s]: the target line's ``p / |dq2|``."""

    def values(self, end: FloatArray) -> FloatArray:
        p_end = -self.d * dynamics.wrap_angle(end[:, 1] - self.q2_goal)
        ok = (p_end > 0) & (end[:, 3] * self.v > 0) & (np.abs(end[:, 3]) <= self.speed)
        along = self.ratio * np.abs(end[:, 3])
        value = np.maximum(p_end, along) + 0.5 * np.abs(p_end - along) + 1.5 * np.maximum(along - p_end, 0.0)
        return np.where(ok, value, np.inf)


@dataclass(frozen=True)
class Choice:
    """The search's answer: amplitudes [rad/s^2], the cost, and whether ``a8`` came from the refining grids."""

    a8: float
    a4: float
    value: float
    refined: bool


def peak_base_speed(a8: ArrayLike, a4: ArrayLike = 0.0) -> FloatArray:
    """Largest ``|dq1|`` [rad/s] over a cycle of duration 1 s from dq1 = 0, per candidate ``(M,)``.

    ``dq1`` is piecewise linear over the eight segments, so its extremes lie at segment ends; a cycle
    of duration ``T2`` reaches ``T2`` times this.
    """
    return np.max(np.abs(np.cumsum(segment_values(a8, a4), axis=1)), axis=1) / 8.0


class CycleSearch:
    """Candidate cycles with amplitudes up to ``a_max`` [rad/s^2], searched on a :class:`CycleModel`.

    With a ``speed_limit`` [rad/s] a candidate is inadmissible when ``|dq2| + (1 + K) max |dq1|`` over it
    could exceed the limit (the elbow follows the base as ``dq2 = p - (1 + K cos q2) dq1``, with the
    momentum ``p`` changing only at second order).
    """

    def __init__(self, model: CycleModel, a_max: float, speed_limit: float = math.inf) -> None:
        self.model = model
        self.a_max = a_max
        self.speed_limit = speed_limit
        self._candidate_cache: dict[bool, tuple[FloatArray, FloatArray, Runs, FloatArray]] = {}

    def _too_fast(self, v: float, T2: float, peak_per_second: FloatArray) -> NDArray[np.bool_]:
        return abs(v) + (1.0 + abs(self.model.K)) * T2 * peak_per_second > self.speed_limit

    def candidates(self, four_segment: bool) -> tuple[FloatArray, FloatArray, Runs, FloatArray]:
        """Amplitudes ``(M, 2)`` (eight-segment, four-segment), their constant runs and
        :func:`peak_base_speed` (cached)."""
        cached = self._candidate_cache.get(four_segment)
        if cached is None:
            a_max = self.a_max
            magnitudes = np.concatenate([[0.0], a_max * np.logspace(-4.0, 0.0, 49)])
            cands = [(a, 0.0) for a in magnitudes] + [(-a, 0.0) for a in magnitudes[1:]]
            if four_segment:
                for frac in (0.25, 0.5, 0.75, 1.0):
                    for sign in (1.0, -1.0):
                        a4 = sign * frac * a_max
                        cands.extend((a, a4) for a in np.linspace(-(a_max - abs(a4)), a_max - abs(a4), 7))
            amps = np.array(cands)
            run_values, runs = segment_runs(amps[:, 0], amps[:, 1])
            peaks = peak_base_speed(amps[:, 0], amps[:, 1])
            cached = self._candidate_cache[four_segment] = (amps, np.ascontiguousarray(run_values), runs, peaks)
        return cached

    def best(self, q2: float, v: float, T2: float, cost: CycleCost, four_segment: bool) -> Choice:
        """The candidate cycle of duration T2 [s] from ``(0, q2, 0, v)`` whose end state costs least."""
        amps, run_values, runs, peaks = self.candidates(four_segment)
        values = cost.values(self.model.simulate_runs(q2, v, T2, run_values, runs))
        values = np.where(self._too_fast(v, T2, peaks), np.inf, values)
        best = int(np.argmin(values))
        a, b = amps[best].tolist()
        value = float(values[best])
        if not (b == 0.0 and a != 0.0 and math.isfinite(value)):
            return Choice(a, b, value, False)
        sign, lo, hi = math.copysign(1.0, a), abs(a) / 1.21, min(abs(a) * 1.21, self.a_max)
        for _ in range(2):
            grid = np.linspace(lo, hi, 17)
            refined = cost.values(self.model.simulate_cycles(q2, v, T2, sign * grid))
            refined = np.where(self._too_fast(v, T2, grid / 8.0), np.inf, refined)
            k = int(np.argmin(refined))
            if refined[k] <= value:
                a, value = sign * float(grid[k]), float(refined[k])
            step = grid[1] - grid[0]
            lo, hi = max(0.0, float(grid[k]) - step), min(self.a_max, float(grid[k]) + step)
        return Choice(a, b, value, True)
