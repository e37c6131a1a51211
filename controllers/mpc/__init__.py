"""A real-time minimum-time controller: receding-horizon bang-bang maneuvers on a compiled planner.

:class:`~controllers.mpc.policy.MPCController` (``policy``) re-fits its maneuver every period on the numba
planner of :mod:`controllers.mpc.kernel`; it needs the ``[fast]`` extra (numba).
"""

from controllers.mpc.policy import MPCController, mpc_config

__all__ = ["MPCController", "mpc_config"]
