"""The transition phase (Sect. 4.2), and what every phase after the alignment shares.

Coasting (``u = 0`` keeps ``dq2`` constant) and velocity-shaping cycles that bring the elbow into the
contraction region at a speed it can be braked from: :meth:`Transition._transition`. Quadrants are
named by their place relative to the region's quadrant (:func:`.geometry.quadrant_role`).
Angles [rad], velocities [rad/s], durations [s]; a plan is ``(phase, label, inputs per period)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controllers.nilpotent import braking_eq9
from controllers.three_phase.config import ControllerConfig
from controllers.three_phase.cycles import CycleModel
from controllers.three_phase.geometry import HALF_PI, distance_to_line, quadrant_index, quadrant_role
from controllers.three_phase.planners import make_planner

__all__ = ["EpisodeMemory", "Plan", "Transition"]

Plan = tuple[str, str, NDArray[np.float64]]
"""``(phase, label, inputs [rad/s^2] per control period)``."""


@dataclass
class EpisodeMemory:
    """What the planning of one episode remembers between replans."""

    entry_scale: float = 1.0
    """Shrinks after every approach that could not avoid overshooting the goal."""
    holding: bool = False
    """Inside the practical band (``ControllerConfig.practical_band``) at the last replan."""
    slow_reversals: int = 0
    """Approaches that stalled inside the contraction region and went out and back in."""
    slide_for: tuple[float, float] | None = None
    """The goal :attr:`substitute` was made for."""
    substitute: NDArray[np.float64] | None = None
    """The substitute goal of a goal next to ``q2 = +-pi/2`` (:mod:`.slide`), or None."""
    slid: bool = False
    """The slide from the substitute to the goal has been planned."""


class Transition:
    """The transition phase and the helpers the later phases share (entry speed, coasts, shaping cycles).

    Args:
        K: coupling constant the controller assumes.
        dt: control period [s].
        a_max: largest cycle amplitude [rad/s^2].
        config: tuning.
        speed_limit: joint speed [rad/s] the plans stay below (inf: no limit).
        friction: the elbow's viscous friction [1/s] the cycle model simulates (0: the paper's model).
    """

    def __init__(
        self,
        K: float,
        dt: float,
        a_max: float,
        config: ControllerConfig,
        speed_limit: float = math.inf,
        friction: float = 0.0,
    ) -> None:
        self.K, self.dt, self.a_max, self.config = K, dt, a_max, config
        self.model = CycleModel(K, dt, friction)
        self.planner = make_planner(config, self.model, a_max, speed_limit)
        self._episode = EpisodeMemory()
        self._entry_cache: dict[tuple[float, int], tuple[NDArray[np.float64], NDArray[np.float64]]] = {}

    def _transition(self, q2: float, v: float, p: float, d: int, gap: float, q2_goal: float) -> Plan:
        """Coasting and velocity-shaping cycles that lead into the contraction region (Sect. 4.2).

        Quadrants are named by their place relative to the region's quadrant R-quad along the
        approach direction d: ``Qa`` (just before it), ``Qb`` (two before), ``Qc`` (just after).
        A cycle brakes motion along d in R-quad and Qb and accelerates it in Qa and Qc (eq. 9),
        and the other way round for motion against d.
        """
        cfg = self.config
        v_entry = self._entry_speed(q2_goal, d, gap)
        v_back = self._back_speed(v_entry)
        role = quadrant_role(q2, q2_goal, d)
        sin2 = math.sin(2.0 * q2)
        if abs(v) < min(cfg.min_speed, 0.5 * v_entry):
            # nearly at rest: a cycle changes dq2 with the sign of sin 2q2, whatever we wish
            push = 1.0 if sin2 > 0 else -1.0
            if push * d > 0:
                target = v_entry if role == "Qa" else cfg.cruise_speed
            else:
                target = v_back if role == "R-quad" else cfg.cruise_speed
            return self._shaping_cycle(q2, v, push * target, "push")
        to_line = distance_to_line(q2, v)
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
            if self.planner.simulates and cfg.shape_speed:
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
    ) -> Plan | None:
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
            inputs, label, _ = self.planner.cycle_for_velocity(q2, v, T2, d * target, False)
            end = self.model.simulate(q2, v, inputs[None, :])[0]
            same_quadrant = quadrant_index(float(end[1])) == quadrant_index(q2)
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

    def _brake_late(self, q2: float, v: float, v_entry: float, d: int) -> Plan:
        """In the last quadrant that can brake the approach, coast first and brake just in time.

        Braking capacity from eq. (9) with cycles of duration T: ``d(v^2)/dq2 = 2 G |sin 2q2|``,
        ``G = entry_safety K^2 T^2 A_max^2 / 384``; from x rad into the quadrant to its end that
        is ``G (1 + cos 2x)``.
        """
        cfg = self.config
        to_line = distance_to_line(q2, v)
        if abs(v) <= 1.05 * v_entry:
            return self._coast(to_line / abs(v), "at entry speed")
        G = cfg.entry_safety * braking_eq9(self.K, 1.0, self.a_max, cfg.braking_T2) / cfg.braking_T2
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
        brake = self.planner.braking(qs, d, Tb)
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
        v_cap = self._braking_profile(q2_goal, d, gap)[1][-1]
        # backoffs after overshoots never aim slower than what crosses the region in max_slow_coast (slower
        # stalls for good: on a weak arm, K = 0.1, repeated backoffs crawled at the floor for 500 s), unless
        # braking itself asks for it
        floor = min(v_cap, gap / cfg.max_slow_coast) if cfg.entry_floor else 0.0
        speed = max(self._episode.entry_scale * v_cap, floor)
        return float(np.clip(speed, 0.02 * cfg.min_speed, cfg.cruise_speed))

    def _entry_depth(self, q2_goal: float, d: int, gap: float, speed: float) -> float:
        """Distance p [rad] from the goal at which to start contracting when arriving at ``speed``.

        As deep as the contraction's target line ``p = T2_max / (1 - eta) |dq2|`` asks, but no
        deeper than where ``speed`` can still be braked.
        """
        ps, v_cap = self._braking_profile(q2_goal, d, gap)
        v_cap = self._episode.entry_scale * v_cap
        brakeable = ps[np.searchsorted(v_cap, min(speed, v_cap[-1]))] if speed < v_cap[-1] else ps[-1]
        return float(min(ps[-1], max(self._ratio() * speed, brakeable)))

    def _coast(self, duration: float, label: str) -> Plan:
        duration = min(duration + 1e-3, self.config.max_coast)
        steps = max(1, math.ceil(duration / self.dt - 1e-9))
        return "transition", f"coast {steps * self.dt:.3f}s ({label})", np.zeros(steps)

    def _shaping_cycle(self, q2: float, v: float, v_target: float, label: str) -> Plan:
        """A velocity-shaping cycle that keeps q2 inside its quadrant (eq. 9 holds there with one sign)."""
        cfg = self.config
        room = distance_to_line(q2, v)
        cycle = 8 * self.dt
        t_fit = 0.85 * room / max(abs(v), 1e-9)
        if self.planner.simulates and abs(v) > cfg.cruise_speed:
            # fast: eq. 9 would flip sign within the cycle, but the planner simulates the true
            # model, and the dq2^2 term of eq. 8 (four-segment cycles) brakes across quadrants
            t_fit = cfg.transit_T2
        T2 = math.floor(min(cfg.transit_T2, t_fit) / cycle) * cycle
        if T2 < cycle:
            return self._coast(room / max(abs(v), 1e-9), f"to next quadrant before {label}")
        inputs, detail, _ = self.planner.cycle_for_velocity(q2, v, T2, v_target, allow_reversal=True)
        return "transition", f"{label} T2={T2:.3f}s {detail}", inputs
