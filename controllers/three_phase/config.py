"""Tuning of the three-phase controller: one frozen dataclass, every field with its unit and default."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

__all__ = ["PAPER_CONFIG", "ControllerConfig"]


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
    entry_floor: bool = True
    """Backoffs never make the entry speed slower than what crosses the contraction region in
    ``max_slow_coast``, unless braking capacity asks for it (False: they may go down to 2% of ``min_speed``)."""
    undershoot_boost: float = 1.3
    """After an approach that stalled short of the goal, the entry speed of later approaches is scaled
    by this [-] (with ``entry_backoff`` after overshoots, so two approaches never start alike); 1 turns
    it off."""
    patient_coast: float = 120.0
    """After ``patient_after`` stalled approaches have gone out and back in, a later stall inside the region
    coasts on if that takes at most this long [s], instead of going round again (which can repeat for ever)."""
    patient_after: int | None = 2
    """Stalled approaches that go out and back in before the controller coasts in patiently [-]; None: never."""
    slide_depth: float = 0.01
    """A goal whose contraction region is narrower than this [rad] (next to ``q2 = +-pi/2``) is reached
    through a substitute goal and a slow slide of the base (:mod:`.slide`); 0 turns it off."""
    slide_offset: float = 0.05
    """How much farther from the line the substitute goal lies [rad]."""
    slide_input: float = 0.0005
    """Input bound of the slide [rad/s^2] (what it leaves in dq2 grows as its square root)."""
    slide_speed: float = 1e-5
    """The slide starts once the arm holds on the substitute goal with |dq2| below this [rad/s] ..."""
    slide_hold: float = 5e-4
    """... and after it the arm holds while |e2| stays below this [rad]; beyond, it steers back."""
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
    practical_band: float = 0.0
    """Practical stabilization under noise [rad] (0: off, the exact end game above). Under noise the elbow
    is judged as it will be once the base is back on its goal, ``e2 + c e1`` and ``p = dq2 + c dq1``
    with ``c = 1 + K cos q2`` (both unchanged by the input to first order). Once the base is aligned,
    that elbow error is below the band and ``p`` would not carry it out of ``band_exit`` times the band
    within ``hold_drift_time``, the base is held (:func:`hold_input`, one step at a time) instead of
    steering on; steering resumes when an error leaves the wider band (hysteresis). Only ``z = e2 + c e1``
    is fixed while the base holds, so the base holds at ``e1 = z / (1 + c)``, where the two joints' errors
    are equal (``e2 = z - c e1``): the least worst-joint error the elbow's drift leaves.
    :func:`~controllers.three_phase.policy.noise_settings` sets it from an env's declared noise."""
    band_exit: float = 4.0
    """Hysteresis of the practical band: steering resumes above this multiple of it [-]."""
    hold_drift_time: float = 120.0
    """The band is entered only when the elbow's momentum would take at least this long [s] to carry
    it out of ``band_exit`` times the band."""
    hold_gain: float = 1.0
    """Fraction of the base's speed error the hold removes in one step (:func:`hold_input`) [-]: 1, the least
    speed variance under input noise; less where the speed is known only through noisy measurements."""
    hold_settle_time: float = 2.0
    """Time constant [s] with which the hold brings the base to its holding point."""
    speed_margin: float = 0.8
    """Plans keep both joint speeds below this fraction of the env's ``max_velocity`` [-]: alignments
    are checked on the true model, cycles against the bound ``|dq2| + (1 + K) max |dq1|``."""

    def __post_init__(self) -> None:
        if self.T2_min > self.T2_max:
            raise ValueError(f"ControllerConfig.T2_min ({self.T2_min}) must not exceed T2_max ({self.T2_max})")
        for name in (
            "T2_min",
            "T2_max",
            "braking_T2",
            "transit_T2",
            "max_slow_coast",
            "patient_coast",
            "slide_offset",
            "slide_input",
            "slide_speed",
            "slide_hold",
            "cruise_speed",
            "min_speed",
            "max_coast",
            "gamma",
            "hold_settle_time",
            "hold_drift_time",
        ):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"ControllerConfig.{name} must be finite and > 0, got {value!r}")
        if not math.isfinite(self.entry_safety) or self.entry_safety <= 0:
            raise ValueError(f"ControllerConfig.entry_safety must be finite and > 0, got {self.entry_safety!r}")
        for name in ("eta", "eta1_min", "eta2_min", "eta2_max", "amplitude_fraction", "entry_backoff", "speed_margin"):
            value = getattr(self, name)
            if not 0 < value < 1 and not (name in ("amplitude_fraction", "speed_margin") and value == 1):
                raise ValueError(f"ControllerConfig.{name} must lie in (0, 1), got {value!r}")
        if not math.isfinite(self.undershoot_boost) or self.undershoot_boost < 1:
            raise ValueError(
                f"ControllerConfig.undershoot_boost must be finite and >= 1, got {self.undershoot_boost!r}"
            )
        if not math.isfinite(self.practical_band) or self.practical_band < 0:
            raise ValueError(f"ControllerConfig.practical_band must be finite and >= 0, got {self.practical_band!r}")
        if self.patient_after is not None and (
            isinstance(self.patient_after, bool) or not isinstance(self.patient_after, int) or self.patient_after < 0
        ):
            raise ValueError(f"ControllerConfig.patient_after must be an int >= 0 or None, got {self.patient_after!r}")
        if not math.isfinite(self.slide_depth) or self.slide_depth < 0:
            raise ValueError(f"ControllerConfig.slide_depth must be finite and >= 0, got {self.slide_depth!r}")
        if not math.isfinite(self.hold_gain) or not 0 < self.hold_gain <= 1:
            raise ValueError(f"ControllerConfig.hold_gain must lie in (0, 1], got {self.hold_gain!r}")
        if not math.isfinite(self.band_exit) or self.band_exit < 1:
            raise ValueError(f"ControllerConfig.band_exit must be finite and >= 1, got {self.band_exit!r}")
        for name in ("use_four_segment", "shape_speed", "entry_floor"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"ControllerConfig.{name} must be True or False, got {getattr(self, name)!r}")
        if self.planner not in ("nilpotent", "model"):
            raise ValueError(f"ControllerConfig.planner must be 'nilpotent' or 'model', got {self.planner!r}")
        if self.alignment not in ("bang_bang", "paper"):
            raise ValueError(f"ControllerConfig.alignment must be 'bang_bang' or 'paper', got {self.alignment!r}")


PAPER_CONFIG = ControllerConfig(
    planner="nilpotent",
    T2_min=1.0,
    T2_max=1.0,
    use_four_segment=False,
    shape_speed=False,
    alignment="paper",
    undershoot_boost=1.0,
    entry_floor=False,
    patient_after=None,
    slide_depth=0.0,
)
"""The paper's design: eqs. (7) and (9) in closed form with a constant T2 = 1 s (and none of the later
rules that change how an approach is retried or a goal next to a singular line is reached)."""
