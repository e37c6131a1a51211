"""The cycle clone's experts and the segments they plan: the exact alignment of the base, coasts, Fig. 2 cycles
and pushes, and the fixed-rule memory of goal crossings.

States are in the goal's frame ``(B, 4)`` (``e1, q2, dq1, dq2`` [rad, rad/s]) and elbow goals ``(B,)`` [rad];
segments are normalized actions ``a = u / u_max``, one per step of ``DT``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.three_phase import PAPER_CONFIG, ControllerConfig, ThreePhaseController
from controllers.three_phase.transition import EpisodeMemory
from training.cycle_clone.brake import alignment, brake_push, push
from training.cycle_clone.network import DT, K_DEFAULT, U_MAX
from training.cycle_clone.segments import SegmentPolicy
from underactuated_env.dynamics import wrap_angle

FloatArray = NDArray[np.float64]

__all__ = [
    "CROSS_RANGE",
    "CROSS_SPEED",
    "EXPERTS",
    "KINDS",
    "MAX_COAST",
    "MAX_M",
    "SIMULATED_T2",
    "CycleExpert",
    "GoalCrossings",
    "aligned",
    "base_alignment",
    "cycle",
    "expert_config",
    "expert_policy",
    "parse_segment",
    "push",
]

FIG2_SIGNS = np.array([1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0])
"""Signs of the eight equal segments of a Fig. 2 cycle (:data:`controllers.nilpotent.EIGHT_SEGMENT_SIGNS`)."""
MAX_COAST = 160
"""Longest coast [steps] (the paper design's 4 s ``max_coast``); longer ones are cut and planned again."""
MAX_M = 20
"""Longest cycle segment [steps] (a cycle of 8 m steps fits in ``MAX_COAST``)."""


EXPERTS = ("paper", "simulated", "model")
"""The experts a run can clone (:func:`expert_config`)."""
SIMULATED_T2 = (2.0, 2.0)
"""``(T2_min, T2_max)`` [s] of the ``simulated`` expert: a constant 2 s (the paper's is 1 s, the reference's
0.4 to 2 s). Constant, so that every cycle has segments of the same length (10 steps)."""


def expert_config(expert: str = "paper") -> ControllerConfig:
    """The expert's tuning, with the exact bang-bang alignment that the policy itself uses.

    * ``paper``: the paper's design (:data:`~controllers.three_phase.PAPER_CONFIG`).
    * ``simulated``: the paper's design with each cycle's amplitude met on the true reduced model instead of
      eq. (9) (``planner="model"``) and contraction cycles of 2 s (:data:`SIMULATED_T2`) instead of 1 s.
      Eq. (9) reads the elbow's angle at the cycle's start; next to a singular line, the elbow moving during
      the cycle changes ``sin 2 q2`` enough that the true change of ``dq2`` differs from eq. (9) in size and
      can even have the other sign. A longer cycle brakes more (as T2^3) where braking is weak.
    * ``model``: the reference's model planner without the segments this policy cannot name (four-segment
      cycles, the transition's speed shaping).

    With the base aligned, each plans only coasts, Fig. 2 cycles and pushes (only ``paper`` no pushes).

    Raises:
        ValueError: an unknown expert.
    """
    if expert == "paper":
        return dataclasses.replace(PAPER_CONFIG, alignment="bang_bang")
    if expert == "simulated":
        low, high = SIMULATED_T2
        return dataclasses.replace(PAPER_CONFIG, alignment="bang_bang", planner="model", T2_min=low, T2_max=high)
    if expert == "model":
        return ControllerConfig(use_four_segment=False, shape_speed=False)
    raise ValueError(f"expert must be one of {EXPERTS}, got {expert!r}")


def aligned(x: FloatArray) -> NDArray[np.bool_]:
    """Rows of ``x (B, 4)`` (goal frame) with ``|e1|`` and ``|dq1|`` below the paper design's alignment tolerance."""
    tol = PAPER_CONFIG.align_tolerance
    return (np.abs(wrap_angle(x[:, 0])) < tol) & (np.abs(x[:, 2]) < tol)


def base_alignment(row: FloatArray) -> NDArray[np.float32]:
    """The fewest-steps exact alignment of the base from ``row`` (goal frame) on the default arm."""
    return alignment(row, U_MAX, DT)


def cycle(m: int, amplitude: float, sign: float) -> NDArray[np.float32]:
    """A Fig. 2 cycle of ``m`` steps a segment, ``8 m`` actions of magnitude ``amplitude``, first segment ``sign``."""
    return np.repeat(FIG2_SIGNS * (sign * amplitude), m).astype(np.float32)


KINDS = ("coast", "cycle", "push")
"""The segments the network names, by index (:func:`parse_segment`)."""


def parse_segment(seg: NDArray[np.float32]) -> tuple[float, float, float, float] | None:
    """``(kind, length [steps], amplitude, sign)`` of a segment, or None for one of no kind in :data:`KINDS`.

    The length is ``n`` of a coast, ``m`` of a cycle (steps a segment) and ``k`` of a push (steps a half).
    """
    if not np.any(seg):
        return 0.0, float(max(len(seg), 1)), 0.0, 1.0
    a = float(seg[0])
    amp, sign = abs(a), math.copysign(1.0, a)
    for kind, build, parts in ((1.0, cycle, 8), (2.0, push, 2)):
        if len(seg) % parts == 0 and np.array_equal(build(len(seg) // parts, amp, sign), seg):
            return kind, float(len(seg) // parts), amp, sign
    return None


CROSS_SPEED = 0.05
"""A decision point counts for :class:`GoalCrossings` only with ``|dq2|`` below this [rad/s] ..."""
CROSS_RANGE = 0.5
"""... and the elbow within this of its goal [rad] (an approach, not a transit past the goal)."""


class GoalCrossings:
    """The memory of a ``--memory`` run, a fixed rule, not learned: per row, how often the elbow has been found on
    the other side of its goal at a decision point with the base aligned, slower than :data:`CROSS_SPEED` and
    within :data:`CROSS_RANGE` of it (the approaches that overshot). Its value is ``backoff ** count``, the scale
    of the next approach's entry speed, as the reference's memory shrinks it after every overshoot.
    """

    def __init__(self, backoff: float) -> None:
        self.backoff = backoff
        self.count = np.zeros(0, dtype=np.int64)
        self.side = np.zeros(0)

    def reset(self, n: int, rows: NDArray[np.int64] | None = None) -> None:
        """Forget every row (``rows`` None, ``n`` rows) or only ``rows``."""
        if rows is None or len(self.count) != n:
            self.count, self.side = np.zeros(n, dtype=np.int64), np.zeros(n)
        else:
            self.count[rows], self.side[rows] = 0, 0.0

    def observe(self, x: FloatArray, goal2: FloatArray, rows: NDArray[np.int64]) -> FloatArray:
        """Count the crossings seen at decision points ``x (R, 4)`` of ``rows``: their values ``(R,)``."""
        e2 = wrap_angle(x[:, 1] - goal2)
        near = aligned(x) & (np.abs(x[:, 3]) < CROSS_SPEED) & (np.abs(e2) < CROSS_RANGE) & (e2 != 0.0)
        r, side = rows[near], np.sign(e2[near])
        flipped = (self.side[r] != 0.0) & (self.side[r] != side)
        self.count[r[flipped]] += 1
        self.side[r] = side
        return np.asarray(self.backoff ** self.count[rows].astype(np.float64))


class CycleExpert:
    """The expert (:func:`expert_config`) planning from a fresh memory, or the fixed alignment where the base is off.

    Called on states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``: one segment (actions) per row.

    With ``memory`` it keeps :class:`GoalCrossings` and plans from states ``(B, 5)``: the last column is the
    entry-speed scale its approach gets (``EpisodeMemory.entry_scale``), and backoffs keep the entry speed
    above the region's crawl (``entry_floor``, which a scale of 1 never reaches). With ``brake`` an elbow faster
    than :data:`training.cycle_clone.brake.BRAKE_SPEED` is first braked by a push
    (:func:`training.cycle_clone.brake.brake_push`).
    """

    def __init__(self, expert: str = "paper", memory: bool = False, brake: bool = False) -> None:
        config = expert_config(expert)
        if memory:
            config = dataclasses.replace(config, entry_floor=True)
        self.controller = ThreePhaseController(K_DEFAULT, DT, U_MAX, config)
        self.memory = GoalCrossings(config.entry_backoff) if memory else None
        self.brake = brake

    def __call__(self, x: FloatArray, goal2: FloatArray) -> list[NDArray[np.float32]]:
        out = []
        for row, g, ok in zip(x, goal2, aligned(x), strict=True):
            if not ok:
                out.append(base_alignment(row))
                continue
            braking = brake_push(row[:4], K_DEFAULT, DT, U_MAX, MAX_M) if self.brake else None
            if braking is not None:
                out.append(braking[0])
                continue
            memory = EpisodeMemory(entry_scale=float(row[4]) if self.memory is not None else 1.0)
            _, _, inputs = self.controller.steering.plan(row[:4].copy(), np.array([0.0, g]), memory)
            out.append(np.clip(inputs[:MAX_COAST] / U_MAX, -1.0, 1.0).astype(np.float32))
        return out


def expert_policy(expert: str, env: Any, seed: int | None = None) -> SegmentPolicy:
    """The expert ``expert`` as a policy (``--policy cycleexpert:NAME``; ``NAME+memory`` with :class:`GoalCrossings`,
    ``NAME+brake`` braking a fast elbow first, or both): it plans from the state (and that memory), with the fixed
    alignment, as it labels the clone's states. This is the clone's ceiling.

    Raises:
        ValueError: an unknown expert or option, or an env other than the arm the clones are trained for.
    """
    base = env.unwrapped
    if (base.K, base.dt, base.u_max) != (K_DEFAULT, DT, U_MAX):
        raise ValueError(
            f"the cycle experts plan for K={K_DEFAULT}, dt={DT}, u_max={U_MAX}; the env has {base.K}, {base.dt}, "
            f"{base.u_max}"
        )
    name, *options = expert.split("+")
    if name not in EXPERTS or not set(options) <= {"brake", "memory"} or len(set(options)) < len(options):
        raise ValueError(f"expert must be one of {EXPERTS} with options +brake, +memory, got {expert!r}")
    return SegmentPolicy(CycleExpert(name, "memory" in options, "brake" in options))
