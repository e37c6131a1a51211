"""The stack of layers every model-based controller's ``from_env`` returns: what the env declares, applied.

:func:`declared_layers` wraps ``make_policy(K, friction)`` in the layers the env gives a reason for
(:mod:`controllers.layers` describes them): identification of K under a declared ``plant_K_range`` (and of
the elbow's friction when asked), the delay predictor under declared delays, the Kalman filter under
declared measurement noise. A layer without a reason is left out: on a plain env, without friction
identification, the policy is returned as it is.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import gymnasium as gym

from controllers.adaptation import adapt
from controllers.estimation import estimate
from controllers.latency import compensate

__all__ = ["declared_layers"]


def declared_layers(
    make_policy: Callable[[float, float], Any],
    env: gym.Env[Any, Any],
    identify_friction: bool = False,
    K_tolerance: float = 0.02,
    exact_coupling: bool = False,
) -> Any:
    """``make_policy(K, friction)`` (a policy planning with coupling ``K`` and elbow friction [1/s]) behind the
    layers ``env`` declares a reason for: identification inside (the policy retuned when the K estimate moves
    by ``K_tolerance``, relative; with ``exact_coupling`` on the integrator's regressor), then the delay
    predictor, then the filter."""
    inner = adapt(
        make_policy, env, identify_friction=identify_friction, tolerance=K_tolerance, exact_coupling=exact_coupling
    )
    return estimate(compensate(inner, env), env)
