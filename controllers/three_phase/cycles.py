"""Cycles of the input and their simulation on the true reduced model.

A cycle of duration ``T2`` is eight segments of ``T2 / 8`` (Fig. 2 of the paper): the eight-segment
sign profile times an amplitude ``a8``, optionally plus the four-segment profile times ``a4`` (the
``int z3 != 0`` mixtures, the dq2^2 term of eq. 8). A zero-order-hold input constant over r periods
is one period of length ``r dt`` for the model (:func:`integrator.step` picks its substeps from the
length), so cycles are simulated run by run, many candidates in one :func:`integrator.step_runs` call.
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import ArrayLike, NDArray

from controllers.nilpotent import EIGHT_SEGMENT_SIGNS, FOUR_SEGMENT_SIGNS
from underactuated_env import integrator

__all__ = ["PLAN_PHASE_STEP", "CycleModel", "constant_runs", "segment_runs", "segment_values"]

FloatArray = NDArray[np.float64]
Runs = list[tuple[int, int]]

PLAN_PHASE_STEP = 0.4
"""Largest phase advance [rad] per substep in the planners' simulations (the env uses 0.125)."""

EIGHT = np.asarray(EIGHT_SEGMENT_SIGNS, dtype=np.float64)
FOUR_BY_SEGMENT = np.repeat(np.asarray(FOUR_SEGMENT_SIGNS, dtype=np.float64), 2)
"""The four-segment profile's sign on each of the eight segments of a cycle."""


def constant_runs(inputs: FloatArray) -> Runs:
    """``[start, stop)`` column ranges over which every row of ``inputs (M, n)`` is constant."""
    n = inputs.shape[1]
    changes = np.flatnonzero(np.any(inputs[:, 1:] != inputs[:, :-1], axis=0)) + 1
    bounds = [0, *changes.tolist(), n]
    return list(itertools.pairwise(bounds))


def segment_values(a8: ArrayLike, a4: ArrayLike = 0.0) -> FloatArray:
    """The input [rad/s^2] on each of the eight segments ``(M, 8)`` of cycles with amplitudes ``a8``, ``a4``
    ``(M,)``: ``a8 E[j] + a4 F[j]`` (the eight- and four-segment signs)."""
    a8_col = np.asarray(a8, dtype=np.float64).reshape(-1, 1)
    a4_col = np.broadcast_to(np.asarray(a4, dtype=np.float64), a8_col.shape[:1]).reshape(-1, 1)
    return a8_col * EIGHT + a4_col * FOUR_BY_SEGMENT


def segment_runs(a8: ArrayLike, a4: ArrayLike = 0.0) -> tuple[FloatArray, Runs]:
    """Cycles of amplitudes ``a8``, ``a4`` ``(M,)`` as constant runs: ``(run_values (M, R), runs)``;
    consecutive segments where every candidate's input is the same make one run."""
    values = segment_values(a8, a4)
    runs = constant_runs(values)
    return values[:, [start for start, _ in runs]], runs


class CycleModel:
    """Builds cycles for an env's ``dt`` and simulates input sequences on the true model with ``K``
    (and the elbow's viscous ``friction`` [1/s], 0 in the paper's model).

    Every simulation starts at ``(0, q2, 0, v)`` (q1 aligned at rest): ``(q1, q2, dq1, dq2)`` [rad, rad/s].
    """

    def __init__(self, K: float, dt: float, friction: float = 0.0) -> None:
        self.K = K
        self.dt = dt
        self.friction = friction
        self._profile_cache: dict[int, tuple[FloatArray, FloatArray]] = {}

    def segment_steps(self, T2: float) -> int:
        """Control periods per segment of a cycle of duration ``T2`` [s]."""
        return round(T2 / (8 * self.dt))

    def profiles(self, T2: float) -> tuple[FloatArray, FloatArray]:
        """The eight- and four-segment sign profiles of a cycle of duration T2, one entry per step (cached)."""
        m = self.segment_steps(T2)
        cached = self._profile_cache.get(m)
        if cached is None:
            eight = np.repeat(EIGHT, m)
            four = np.repeat(np.asarray(FOUR_SEGMENT_SIGNS, dtype=np.float64), 2 * m)
            cached = self._profile_cache[m] = (eight, four)
        return cached

    def inputs(self, T2: float, a8: float, a4: float = 0.0) -> FloatArray:
        """The inputs [rad/s^2], one per control period, of the cycle ``(T2, a8, a4)``."""
        eight, four = self.profiles(T2)
        return a8 * eight + a4 * four

    def run_durations(self, T2: float, runs: Runs) -> list[float]:
        """Durations [s] of the constant runs (over a cycle's eight segments) of a cycle of duration T2."""
        m = self.segment_steps(T2)
        return [((stop - start) * m) * self.dt for start, stop in runs]

    def run(self, q2: float, v: float, run_values: FloatArray, durations: list[float]) -> FloatArray:
        """End states ``(M, 4)`` from ``(0, q2, 0, v)``, input ``run_values[:, r]`` held for ``durations[r]`` [s]."""
        s = np.zeros((run_values.shape[0], 4))
        s[:, 1] = q2
        s[:, 3] = v
        return integrator.step_runs(s, run_values, durations, self.K, PLAN_PHASE_STEP, self.friction)

    def simulate_runs(self, q2: float, v: float, T2: float, run_values: FloatArray, runs: Runs) -> FloatArray:
        """End states ``(M, 4)`` of cycles of duration T2 given as constant runs (:func:`segment_runs`)."""
        return self.run(q2, v, run_values, self.run_durations(T2, runs))

    def simulate_cycles(self, q2: float, v: float, T2: float, a8: ArrayLike, a4: ArrayLike = 0.0) -> FloatArray:
        """End states ``(M, 4)`` of the cycles ``inputs(T2, a8[i], a4[i])``, segment by segment."""
        return self.simulate_runs(q2, v, T2, *segment_runs(a8, a4))

    def simulate(self, q2: float, v: float, inputs: FloatArray) -> FloatArray:
        """End states ``(M, 4)`` of input sequences ``(M, n)`` (one input per period) from ``(0, q2, 0, v)``."""
        runs = constant_runs(inputs)
        durations = [(stop - start) * self.dt for start, stop in runs]
        return self.run(q2, v, inputs[:, [start for start, _ in runs]], durations)

    def peak_speeds(self, state: FloatArray, inputs: FloatArray) -> FloatArray:
        """Largest ``max(|dq1|, |dq2|)`` [rad/s] at the period ends of inputs ``(M, n)`` from ``state (4,)``."""
        s = np.repeat(np.asarray(state, dtype=np.float64).reshape(1, 4), len(inputs), axis=0)
        peak = np.full(len(inputs), float(np.max(np.abs(s[0, 2:]))))
        for k in range(inputs.shape[1]):
            s = integrator.step(s, inputs[:, k], self.K, self.dt, friction=self.friction)
            peak = np.maximum(peak, np.max(np.abs(s[:, 2:]), axis=1))
        return peak

    def simulate_from_many(self, q2s: FloatArray, v: float, inputs: FloatArray) -> FloatArray:
        """End states ``(S, M, 4)`` of input sequences ``(S, n)`` from each ``(0, q2s[i], 0, v)``."""
        rows, m = len(inputs), len(q2s)
        s = np.zeros((rows * m, 4))
        s[:, 1] = np.tile(q2s, rows)
        s[:, 3] = v
        runs = constant_runs(inputs)
        values = np.repeat(inputs[:, [start for start, _ in runs]], m, axis=0)
        durations = [(stop - start) * self.dt for start, stop in runs]
        return integrator.step_runs(s, values, durations, self.K, PLAN_PHASE_STEP, self.friction).reshape(rows, m, 4)
