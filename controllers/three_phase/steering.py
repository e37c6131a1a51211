"""Phase selection: alignment first, then the transition or the contraction, or the end game.

The alignment (Sect. 2.3, phase 1) brings q1 to its goal at rest (:mod:`controllers.alignment`); then
the elbow is steered: :meth:`Steering._phase_two` decides between transition and contraction from
where q2 is relative to the goal's contraction region (:func:`.geometry.region_depth`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from controllers.alignment import balanced_base_error, bang_bang_alignment, hold_input, paper_terminal_law
from controllers.three_phase.contraction import Contraction
from controllers.three_phase.geometry import approach_side, region_depth
from controllers.three_phase.slide import substitute_goal
from controllers.three_phase.transition import EpisodeMemory, Plan
from underactuated_env import dynamics

__all__ = ["Steering"]


class Steering(Contraction):
    """Plans one open-loop segment from a state and a goal: the three phases together."""

    def plan(self, state: NDArray[np.float64], goal: NDArray[np.float64], episode: EpisodeMemory) -> Plan:
        """The next segment from ``state (4,)`` toward ``goal (2,)``, for the episode ``episode``."""
        self._episode = episode
        if self.config.slide_depth > 0.0 and self.config.practical_band == 0.0:
            return self._through_substitute(state, goal)
        return self._plan(state, goal)

    def _through_substitute(self, state: NDArray[np.float64], goal: NDArray[np.float64]) -> Plan:
        """Goals next to ``q2 = +-pi/2``: steer to the substitute goal, slide the base to the goal, hold."""
        memory = self._episode
        key = (float(goal[0]), float(goal[1]))
        if memory.slide_for != key:
            memory.slide_for, memory.slid = key, False
            memory.substitute = substitute_goal(goal, self.config, self.model)
        if memory.substitute is None:
            return self._plan(state, goal)
        e1 = dynamics.wrap_angle_scalar(float(state[0] - goal[0]))
        w, v = float(state[2]), float(state[3])
        if memory.slid:
            e2 = dynamics.wrap_angle_scalar(float(state[1] - goal[1]))
            tolerance = self.config.align_tolerance
            if abs(e1) < tolerance and abs(w) < tolerance and abs(e2) < self.config.slide_hold:
                return "hold", "after the slide", np.zeros(8)
            memory.slid = False  # drifted away: to the substitute again
        phase, detail, inputs = self._plan(state, memory.substitute)
        if phase == "hold" and abs(v) < self.config.slide_speed:
            memory.slid = True
            slide = bang_bang_alignment(e1, w, self.config.slide_input, self.dt)
            return "alignment", "slide to the goal next to the singular line", slide
        return phase, f"{detail} (to the substitute goal)", inputs

    def _plan(self, state: NDArray[np.float64], goal: NDArray[np.float64]) -> Plan:
        cfg = self.config
        e1 = dynamics.wrap_angle_scalar(float(state[0] - goal[0]))
        w = float(state[2])
        q2, v = float(state[1]), float(state[3])
        noisy = cfg.practical_band > 0.0
        if noisy:
            # the elbow as it will be once the base is back on its goal at rest: to first order in
            # (e1, dq1), q2 + c q1 and the momentum p = c dq1 + dq2 (c = 1 + K cos q2) do not change
            c = 1.0 + self.K * math.cos(q2)
            q2, v = q2 + c * e1, v + c * w
            held = self._practical_hold(e1, w, dynamics.wrap_angle_scalar(float(q2 - goal[1])), v, c)
            if held is not None:
                return held
        if abs(e1) > cfg.align_tolerance or abs(w) > cfg.align_tolerance:
            return "alignment", cfg.alignment, self._alignment(e1, w, float(state[1]), float(state[3]))
        e2 = dynamics.wrap_angle_scalar(float(q2 - goal[1]))
        if abs(e2) < cfg.hold_angle:
            phase, detail, inputs = self._end_game(q2, v, e2)
            if noisy and phase == "hold":  # under noise the base is held by feedback, not left to drift
                return phase, detail, np.array([self._hold_input(e1, w)])
            return phase, detail, inputs
        return self._phase_two(q2, v, float(goal[1]))

    def _hold_input(self, e1: float, w: float) -> float:
        cfg = self.config
        return hold_input(e1, w, self.dt, self.a_max, cfg.hold_gain, cfg.hold_settle_time)

    def _practical_hold(self, e1: float, w: float, e2: float, p: float, c: float) -> Plan | None:
        """One step holding the base when the errors are inside the practical band (with hysteresis):
        ``|e1|, |dq1|`` below the alignment tolerance, ``|e2|`` [rad] (of the elbow once the base is back)
        below the band and, to enter, a momentum ``p`` [rad/s] that keeps it inside ``band_exit`` times the
        band for ``hold_drift_time``. The base holds where the joints' errors are equal, ``e2 / (1 + c)``
        from its goal (``c = 1 + K cos q2``)."""
        cfg = self.config
        memory = self._episode
        scale = cfg.band_exit if memory.holding else 1.0
        base = cfg.band_exit * cfg.practical_band if memory.holding else cfg.align_tolerance
        # entering needs the momentum to keep the elbow inside the wider band for hold_drift_time;
        # leaving takes the errors themselves out of it
        wide = cfg.band_exit * cfg.practical_band
        room = wide - e2 if p > 0 else wide + e2  # [rad] left before the drift carries e2 out
        memory.holding = (
            max(abs(e1), abs(w)) < base
            and abs(e2) < scale * cfg.practical_band
            and (memory.holding or abs(p) * cfg.hold_drift_time < room)
        )
        if not memory.holding:
            return None
        return "hold", "practical band", np.array([self._hold_input(balanced_base_error(e1, e2, c), w)])

    def _alignment(self, e1: float, w: float, q2: float, v: float) -> NDArray[np.float64]:
        if self.config.alignment == "bang_bang":
            return self.planner.alignment(e1, w, q2, v)
        gamma = min(self.config.gamma, self.a_max)
        # The paper's law, sampled, until it chatters in a band about the goal; then an exact finish.
        if abs(e1) > 2.0 * gamma * self.dt**2 or abs(w) > 2.0 * gamma * self.dt:
            return np.array([paper_terminal_law(e1, w, gamma)])
        return bang_bang_alignment(e1, w, self.a_max, self.dt)

    def _phase_two(self, q2: float, v: float, q2_goal: float) -> Plan:
        d = approach_side(q2_goal, v)
        gap = region_depth(q2_goal, d)
        # p: distance still to travel towards the goal along d (> 0: goal ahead) [rad]
        p = -d * dynamics.wrap_angle_scalar(q2 - q2_goal)
        if 0.0 < p < gap and d * v > 0.0:
            depth = self._entry_depth(q2_goal, d, gap, abs(v))
            if p / abs(v) > self.config.max_slow_coast and p > 3.0 * self.config.hold_angle:
                nudge = self._nudge(q2, v, p, d, q2_goal)
                if nudge is not None:
                    return nudge
                cfg = self.config
                patient = cfg.patient_after is not None and self._episode.slow_reversals >= cfg.patient_after
                if patient and p / abs(v) <= cfg.patient_coast:
                    # stalls like this one were met before: going round again could repeat them for ever
                    # (a livelock), so coast in, however slowly
                    return self._coast(
                        p / abs(v), f"slow coast of {p / abs(v):.0f}s (stalled before: no more reversing)"
                    )
                # far too slow, and nothing speeds this motion up here: go out to Qa and back, and come in
                # faster than this time (the same entry would stall in the same place again: a livelock)
                self._episode.slow_reversals += 1
                self._episode.entry_scale *= self.config.undershoot_boost
                v_back = self._back_speed(self._entry_speed(q2_goal, d, gap))
                return self._shaping_cycle(q2, v, -d * v_back, "reverse (too slow to coast in)")
            if p > depth + 0.01 * gap:
                # slower than the contraction's target line: coasting gets there sooner
                return self._coast((p - depth) / abs(v), "into the contraction region")
            return self._contraction(q2, v, p, d)
        return self._transition(q2, v, p, d, gap, q2_goal)
