"""Reference controllers for the underactuated 2R arm.

:class:`ThreePhaseController` is the three-phase steering controller of De Luca, Mattone
and Oriolo (1996) (alignment, transition, contraction by iterative steering on a
nilpotent approximation), behind stable-baselines3's ``predict`` interface.
"""

from controllers.alignment import bang_bang_alignment, paper_terminal_law
from controllers.nilpotent import CycleProfile, NilpotentApproximation
from controllers.three_phase import ControllerConfig, PhaseRecord, ThreePhaseController

__all__ = [
    "ControllerConfig",
    "CycleProfile",
    "NilpotentApproximation",
    "PhaseRecord",
    "ThreePhaseController",
    "bang_bang_alignment",
    "paper_terminal_law",
]
