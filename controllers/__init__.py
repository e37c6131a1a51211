"""Reference controllers for the underactuated 2R arm.

:class:`ThreePhaseController` is the three-phase steering controller of De Luca, Mattone
and Oriolo (1996) (alignment, transition, contraction by iterative steering on a
nilpotent approximation), behind stable-baselines3's ``predict`` interface. Every controller's ``from_env(env)``
returns it behind the layers for what the env declares (:mod:`controllers.robust`); ``robust=False`` gives the
bare law.
:class:`OptimalController` (minimum-time maneuvers tracked by TVLQR) is imported on first use,
as it needs CasADi (``pip install underactuated-env[optimal]``), and :class:`MPCController` (the real-time
minimum-time controller, :mod:`controllers.mpc`) as it needs numba (``[fast]``).
"""

from typing import Any

from controllers.alignment import bang_bang_alignment, paper_terminal_law
from controllers.nilpotent import CycleProfile, NilpotentApproximation
from controllers.three_phase import ControllerConfig, PhaseRecord, ThreePhaseController

__all__ = [
    "ControllerConfig",
    "CycleProfile",
    "MPCController",
    "NilpotentApproximation",
    "OptimalController",
    "PhaseRecord",
    "ThreePhaseController",
    "bang_bang_alignment",
    "paper_terminal_law",
]


def __getattr__(name: str) -> Any:
    if name == "OptimalController":  # lazily: the core install has no CasADi
        from controllers.optimal import OptimalController

        return OptimalController
    if name == "MPCController":  # lazily: it needs numba (the [fast] extra)
        from controllers.mpc import MPCController

        return MPCController
    raise AttributeError(f"module 'controllers' has no attribute {name!r}")
