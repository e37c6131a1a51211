"""Minimum-time steering of the 2R arm (needs CasADi: ``pip install underactuated-env[optimal]``).

:class:`MinTimeSolver` finds minimum-time maneuvers on the env's grid; :class:`OptimalController`
plans one and tracks it with time-varying LQR behind SB3's ``predict``.
"""

from controllers.optimal.min_time import Maneuver, MinTimeConfig, MinTimeSolver
from controllers.optimal.policy import OptimalConfig, OptimalController, PlanRecord

__all__ = ["Maneuver", "MinTimeConfig", "MinTimeSolver", "OptimalConfig", "OptimalController", "PlanRecord"]
