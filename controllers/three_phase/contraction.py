"""The contraction phase (Sect. 4.2): iterative steering, and the end game at the goal.

One cycle at a time with its duration ``T2`` from eq. (7) and its amplitude from eq. (9) (or the true
model), so that ``|e2'| <= eta1 |e2|`` (10) and ``|dq2'| <= eta2 |dq2|`` (11); q1 returns to its goal
at the end of every cycle. Inside the hold band the end game brakes what can be braked.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.nilpotent import braking_eq9
from controllers.three_phase.transition import Plan, Transition

__all__ = ["Contraction"]


class Contraction(Transition):
    """The contraction phase and the end game, over :class:`Transition`'s shared helpers."""

    def _contraction(self, q2: float, v: float, p: float, d: int) -> Plan:
        """One cycle of iterative steering: T2 from eq. (7), A from eq. (9), so that (10), (11) hold."""
        cfg = self.config
        speed = abs(v)
        cycle = 8 * self.dt
        # (10) with eq. (7): the cycle moves q2 by dq2 T2; aim at p' = eta p, never below eta1_min p
        t_safe = (1.0 - cfg.eta1_min) * p / speed
        T2 = min(max((1.0 - cfg.eta) * p / speed, cfg.T2_min), cfg.T2_max, t_safe)
        T2 = max(cycle, math.floor(T2 / cycle + 1e-9) * cycle)
        longest = max(cycle, math.floor(min(cfg.T2_max, t_safe) / cycle + 1e-9) * cycle)
        # (11): aim at the speed that puts the next cycle on p / |dq2| = T2' / (1 - eta), with T2'
        # the shortest cycle that can brake by (1 - eta) using half the amplitude (eq. 9), so
        # the cycles shorten (and convergence speeds up in time) as the velocity falls
        label, inputs, overshoots = self.planner.contraction_cycle(
            q2, v, p, d, T2, longest, self._contraction_speed_target
        )
        if overshoots:  # the arm came in too fast for this goal: come in slower next time
            self._episode.entry_scale *= cfg.entry_backoff
        return "contraction", label, inputs

    def _contraction_speed_target(self, q2: float, speed: float, p_next: float) -> tuple[float, float]:
        """``(|dq2| [rad/s], T2' [s])`` to aim at after a cycle leaving p_next [rad] to go."""
        cfg = self.config
        # eq. (9) per unit T2^3, at half the braking of a full-amplitude cycle
        authority = 0.5 * braking_eq9(self.K, max(abs(math.sin(2.0 * q2)), 1e-6), self.a_max, 1.0)
        target = cfg.eta2_max * speed
        for _ in range(3):
            t_next = min(max((1.0 - cfg.eta) * target / authority, 0.0) ** (1.0 / 3.0), cfg.T2_max)
            t_next = max(t_next, cfg.T2_min)
            target = (1.0 - cfg.eta) * max(p_next, 0.0) / t_next
        return min(max(target, cfg.eta2_min * speed), cfg.eta2_max * speed), t_next

    def _nudge(self, q2: float, v: float, p: float, d: int, q2_goal: float) -> Plan | None:
        """Close to the goal but (nearly) stopped short of it: one cycle toward it, if the true model has one.

        Near a singular line eq. (9) brakes but cannot push toward the goal; a mixture with the
        four-segment profile can (its large q1 excursion carries q2 to where the coupling acts).
        Aims at ``p / creep_time`` without carrying q2 past the goal; None when no such cycle is
        found (model planner only), and the caller goes out and back in instead.
        """
        cfg = self.config
        if not self.planner.simulates or p > cfg.nudge_distance:
            return None
        target = d * p / cfg.creep_time
        for T2 in (cfg.T2_min, 0.5 * (cfg.T2_min + cfg.T2_max), cfg.T2_max):
            T2 = max(8 * self.dt, math.floor(T2 / (8 * self.dt) + 1e-9) * 8 * self.dt)
            inputs, label, _ = self.planner.cycle_for_velocity(q2, v, T2, target, True, q2_goal, d)
            end = self.model.simulate(q2, v, inputs[None, :])[0]
            if end[3] * d > 0.25 * abs(target) and abs(end[3]) < 4.0 * abs(target):
                return "transition", f"nudge toward the goal T2={T2:.3f}s {label}", inputs
        return None

    def _end_game(self, q2: float, v: float, e2: float) -> Plan:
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
                # nor out of the band: near a singular line a cycle's q1 excursion can carry q2 away
                inputs, label, _ = self.planner.cycle_for_velocity(
                    q2, v, T2, cfg.settle_eta * v, False, q2 - e2, 1 if v > 0 else -1, cfg.hold_angle
                )
            else:  # at least one control period per segment (dt = 0.1 s: 0.8 s, not T2_min = 0.4 s)
                T2 = max(cycle, cfg.T2_min)
                inputs, label, _ = self.planner.cycle_for_velocity(q2, v, T2, cfg.settle_eta * v, False)
            return "contraction", f"settle T2={T2:.3f}s {label}", inputs
        drift = (cfg.hold_angle + abs(e2) if toward else cfg.hold_angle - abs(e2)) / abs(v)
        return "hold", "drifting (cannot be braked here)", np.zeros(max(8, min(round(drift / self.dt) + 1, 400)))
