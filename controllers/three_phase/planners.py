"""The two planners, behind one interface: how a cycle's amplitude (and duration) is chosen.

* :class:`NilpotentPlanner` (``planner="nilpotent"``): eqs. (7) and (9) in closed form, as in the paper.
* :class:`ModelPlanner` (``planner="model"``, the default): the same targets met on the true reduced
  model, by simulating candidate cycles in one batch and taking the best (:mod:`.search`).

Cycles are inputs [rad/s^2] per control period; a cycle's label says how it was chosen.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from controllers.alignment import bang_bang_alignment
from controllers.nilpotent import amplitude_eq9, braking_eq9
from controllers.three_phase.config import ControllerConfig
from controllers.three_phase.cycles import CycleModel
from controllers.three_phase.search import ContractionCost, CycleSearch, VelocityCost

__all__ = ["FOUR_SEGMENT_MIN_SPEED", "ContractionPlan", "ModelPlanner", "NilpotentPlanner", "Planner", "make_planner"]

FloatArray = NDArray[np.float64]
SpeedTarget = Callable[[float, float, float], tuple[float, float]]
"""``(q2 after the cycle, |dq2| now, distance left after it) -> (|dq2| to aim at, next T2)``."""
ContractionPlan = tuple[str, FloatArray, bool]
"""``(label, inputs, overshoots)``: overshoots when no cycle avoids carrying q2 past the goal."""

FOUR_SEGMENT_MIN_SPEED = 0.0
"""The model planner tries four-segment mixtures when |dq2| [rad/s] exceeds this."""


class Planner:
    """What the phases ask of a planner; ``simulates`` tells whether it plans on the true model."""

    simulates: ClassVar[bool] = False
    """True: the phases may rely on simulating cycles (nudges, braking across Qa, fast shaping cycles)."""

    def __init__(
        self, config: ControllerConfig, model: CycleModel, a_max: float, speed_limit: float = math.inf
    ) -> None:
        self.config = config
        self.model = model
        self.a_max = a_max
        self.speed_limit = speed_limit
        """Joint speed [rad/s] plans must stay below (``speed_margin`` times the env's ``max_velocity``)."""
        self.K = model.K
        self.dt = model.dt

    def amplitude_cap(self, v: float, T2: float) -> float:
        """Largest eight-segment amplitude [rad/s^2] of a cycle of duration T2 [s] from ``dq2 = v`` [rad/s]
        whose speed bound ``|dq2| + (1 + K) max |dq1|`` stays below :attr:`speed_limit`."""
        return max(0.0, self.speed_limit - abs(v)) * 8.0 / ((1.0 + abs(self.K)) * T2)

    def cycle_for_velocity(
        self,
        q2: float,
        v: float,
        T2: float,
        v_target: float,
        allow_reversal: bool,
        q2_goal: float | None = None,
        d: int = 0,
        max_distance: float = math.inf,
    ) -> tuple[FloatArray, str, bool]:
        """One cycle of duration T2 [s] bringing dq2 from ``v`` as close as possible to ``v_target`` [rad/s].

        With ``q2_goal`` cycles that would carry q2 past it along d, or leave it farther than
        ``max_distance`` [rad] from it, are rejected (model planner).
        Returns the inputs, a label, and whether the target is met (to within 10% of the change
        asked for, by the planner's own prediction).
        """
        raise NotImplementedError

    def contraction_cycle(
        self, q2: float, v: float, p: float, d: int, T2: float, longest: float, speed_target: SpeedTarget
    ) -> ContractionPlan:
        """One contraction cycle from ``q2`` at ``v``, ``p`` [rad] short of the goal along ``d``, of duration
        ``T2`` (eq. 7) or at most ``longest`` [s]."""
        raise NotImplementedError

    def alignment(self, e1: float, w: float, q2: float, v: float) -> FloatArray:
        """Time-optimal alignment inputs taking ``e1`` [rad], ``w`` [rad/s] to rest at zero."""
        return bang_bang_alignment(e1, w, self.a_max, self.dt)

    def braking(self, qs: FloatArray, d: int, duration: float) -> FloatArray:
        """How much one full-amplitude cycle of ``duration`` [s] at each ``qs`` [rad] brakes motion along d [rad/s]."""
        raise NotImplementedError


class NilpotentPlanner(Planner):
    """Eq. (9) in closed form: ``A = sqrt(192 (dq2' - dq2) / (T2^3 K^2 sin q2 cos q2))``."""

    def cycle_for_velocity(
        self,
        q2: float,
        v: float,
        T2: float,
        v_target: float,
        allow_reversal: bool,
        q2_goal: float | None = None,
        d: int = 0,
        max_distance: float = math.inf,
    ) -> tuple[FloatArray, str, bool]:
        amplitude = amplitude_eq9(self.K, q2, v_target - v, T2)
        if amplitude is None:
            return np.zeros(round(T2 / self.dt)), "A=0 (eq. 9 has the wrong sign here)", False
        bound = min(self.a_max, self.amplitude_cap(v, T2))
        reached = amplitude <= bound
        amplitude = min(amplitude, bound)
        return self.model.inputs(T2, amplitude), f"A={amplitude:.4g} (eq. 9)", reached

    def contraction_cycle(
        self, q2: float, v: float, p: float, d: int, T2: float, longest: float, speed_target: SpeedTarget
    ) -> ContractionPlan:
        speed = abs(v)
        v_target, _ = speed_target(q2 + v * T2, speed, p - speed * T2)
        inputs, label, reached = self.cycle_for_velocity(q2, v, T2, d * v_target, False, None, 0)
        if not reached and longest > T2 + 1e-9:
            # not enough braking at full amplitude: a longer cycle brakes more (eq. 9 grows as T2^3)
            T2 = longest
            v_target, _ = speed_target(q2 + v * T2, speed, p - speed * T2)
            inputs, label, _ = self.cycle_for_velocity(q2, v, T2, d * v_target, False, None, 0)
        return f"T2={T2:.3f}s {label}", inputs, False

    def braking(self, qs: FloatArray, d: int, duration: float) -> FloatArray:
        return np.asarray(braking_eq9(self.K, np.sin(2.0 * qs), self.a_max, duration))


class ModelPlanner(Planner):
    """The targets met on the true model: the best of the candidate cycles (:class:`CycleSearch`)."""

    simulates = True

    def __init__(
        self, config: ControllerConfig, model: CycleModel, a_max: float, speed_limit: float = math.inf
    ) -> None:
        super().__init__(config, model, a_max, speed_limit)
        self.search = CycleSearch(model, a_max, speed_limit)

    def best_cycle(
        self, q2: float, v: float, T2: float, cost: VelocityCost | ContractionCost
    ) -> tuple[FloatArray, str, float]:
        """The cheapest candidate cycle of duration T2: ``(inputs, label, cost)``."""
        four_segment = self.config.use_four_segment and abs(v) > FOUR_SEGMENT_MIN_SPEED
        c = self.search.best(q2, v, T2, cost, four_segment)
        if c.refined:
            return self.model.inputs(T2, c.a8), f"A={c.a8:.4g} (model)", c.value
        return self.model.inputs(T2, c.a8, c.a4), f"A8={c.a8:.3f} A4={c.a4:.3f} (model)", c.value

    def cycle_for_velocity(
        self,
        q2: float,
        v: float,
        T2: float,
        v_target: float,
        allow_reversal: bool,
        q2_goal: float | None = None,
        d: int = 0,
        max_distance: float = math.inf,
    ) -> tuple[FloatArray, str, bool]:
        cost = VelocityCost(v, v_target, allow_reversal, q2_goal, d, max_distance)
        inputs, label, value = self.best_cycle(q2, v, T2, cost)
        if not math.isfinite(value):
            return np.zeros(round(T2 / self.dt)), "A=0 (no admissible cycle)", False
        return inputs, label, bool(value <= 0.1 * abs(v_target - v))

    def contraction_cycle(
        self, q2: float, v: float, p: float, d: int, T2: float, longest: float, speed_target: SpeedTarget
    ) -> ContractionPlan:
        # minimize max(p', r |dq2'|), r = T2' / (1 - eta), the distance to go measured along the target
        # line, without overshoot, reversal or speed-up
        speed = abs(v)
        _, t_next = speed_target(q2 + v * T2, speed, p - speed * T2)
        cost = ContractionCost(v, q2 + d * p, d, speed, t_next / (1.0 - self.config.eta))
        best: tuple[float, float, FloatArray, str] | None = None
        for T in sorted({T2, longest}):
            inputs, label, value = self.best_cycle(q2, v, T, cost)
            if best is None or value < best[0]:
                best = (value, T, inputs, label)
        assert best is not None
        if not math.isfinite(best[0]):
            inputs, label, _ = self.cycle_for_velocity(q2, v, T2, 0.0, False, None, 0)
            return f"T2={T2:.3f}s {label} (no cycle avoids overshoot: hardest braking)", inputs, True
        return f"T2={best[1]:.3f}s {best[3]}", best[2], False

    def alignment(self, e1: float, w: float, q2: float, v: float) -> FloatArray:
        if abs(e1) < 1e-3 and abs(w) < 1e-3:
            return bang_bang_alignment(e1, w, self.a_max, self.dt)
        # A fast alignment can throw the elbow (the centrifugal term grows as dq1^2): among
        # time-optimal alignments at a few input bounds, take the one leaving the smallest
        # |dq2| on the true model, time counted at 0.1 rad/s per second, among those whose joint
        # speeds (simulated from the actual start) stay below the speed limit.
        plan, fast = self._alignment_among(e1, w, q2, v, [1.0, 0.6, 0.35, 0.2])
        if fast and math.isfinite(self.speed_limit):
            # every one of them is too fast: slower ones; a rest-to-rest bang-bang over |e1| at bound a
            # peaks near sqrt(a |e1| + w^2 / 2), and the elbow follows at up to (1 + K) times that
            base_limit = self.speed_limit / (1.0 + abs(self.K))
            cap = (base_limit**2 - 0.5 * w * w) / (self.a_max * max(abs(e1), 1e-9))
            slower = [f for f in (0.1, 0.05, 0.025, 0.0125, cap, 0.5 * cap) if 0.0 < f < 0.2]
            plan, _ = self._alignment_among(e1, w, q2, v, slower)
        return plan

    def _alignment_among(
        self, e1: float, w: float, q2: float, v: float, fractions: list[float]
    ) -> tuple[FloatArray, bool]:
        """The best alignment at these fractions of ``a_max``, and True if all of them exceed the speed limit
        (then the one with the lowest peak speed)."""
        plans = [bang_bang_alignment(e1, w, f * self.a_max, self.dt) for f in fractions]
        costs = []
        for plan in plans:
            end = self.model.simulate(q2, v, plan[None, :])[0] if len(plan) else np.array([0.0, q2, 0.0, v])
            costs.append(abs(end[3]) + 0.1 * len(plan) * self.dt)
        order = np.argsort(costs, kind="stable")
        if not math.isfinite(self.speed_limit):
            return plans[int(order[0])], False
        padded = np.zeros((len(plans), max(len(p) for p in plans)))
        for i, plan in enumerate(plans):
            padded[i, : len(plan)] = plan
        peaks = self.model.peak_speeds(np.array([e1, q2, w, v]), padded)
        fast = peaks > self.speed_limit
        if np.all(fast):
            return plans[int(np.argmin(peaks))], True
        return plans[next(int(i) for i in order if not fast[i])], False

    def braking(self, qs: FloatArray, d: int, duration: float) -> FloatArray:
        # near singular lines the true model brakes less than eq. 9 says
        probe = 0.05 * d
        inputs = self.model.inputs(duration, self.a_max)
        ends = self.model.simulate_from_many(qs, probe, np.stack([inputs, -inputs]))
        return np.maximum(0.0, np.maximum(*(-d * (end[:, 3] - probe) for end in ends)))


def make_planner(config: ControllerConfig, model: CycleModel, a_max: float, speed_limit: float = math.inf) -> Planner:
    """The planner ``config.planner`` names, keeping joint speeds below ``speed_limit`` [rad/s]."""
    return (ModelPlanner if config.planner == "model" else NilpotentPlanner)(config, model, a_max, speed_limit)
