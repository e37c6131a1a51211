"""Online identification for model-based policies: the coupling K (model mismatch) and the elbow's friction.

The elbow's equation is linear in K: ``ddq2 + u = -K (sin(q2) dq1^2 + cos(q2) u)``. Over one control
period of ``dt`` with the input ``u`` held, the trapezoidal rule on two successive measured states gives

    y = dq2[k+1] - dq2[k] + u dt,    phi = dt/2 (s[k] + s[k+1]),    s = sin(q2) dq1^2 + cos(q2) u,

and ``y ~= -K phi`` (error O(dt^3) per period). :class:`CouplingEstimator` keeps the least-squares sums
``sum phi y`` and ``sum phi^2`` per env, so ``K_hat = -sum(phi y) / sum(phi^2)``, and
:class:`AdaptiveCoupling` rebuilds the wrapped model-based policy on ``K_hat`` once enough motion has been
seen (``sum phi^2`` above ``excitation``) and ``K_hat`` differs from the K the policy plans with by more
than ``tolerance`` (relative). The rebuilt policy plans from the current state, as at an episode start; a
policy with a ``retuned(K, friction)`` method is asked for its retuned self instead (it may keep its plan).
The estimate is clipped into the env's declared range of K (``plant_K_range``: the designer's uncertainty
about the arm, never the episode's realization).

Viscous friction at the elbow (``ddq2 -= c dq2``, which the paper leaves out and no env declares) leaves a
residual against the frictionless model: with ``f`` one period of the model (nominal K) from the measured
state, ``r = dq2[k+1] - f(state[k], u)[dq2] ~= -c (q2[k+1] - q2[k])`` (the period's integral of dq2, exact;
the rest is O(c^2 dt^2)). :class:`FrictionEstimator` fits ``c`` by least squares with its standard error
(jointly with the coupling's regressor where K is uncertain too), and
the policy is rebuilt on it once it is significant (at least ``0.003`` 1/s and five standard errors) and
``friction_tolerance`` away from the friction the policy plans with. :func:`adapt` wraps a policy when the
env declares ``plant_K_range`` or the policy asks for the friction's identification.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.layers import PolicyLayer
from underactuated_env import dynamics, integrator
from underactuated_env.validation import positive_finite

__all__ = ["AdaptiveCoupling", "CouplingEstimator", "FrictionEstimator", "adapt"]


def coupling_regressor(before: NDArray[np.float64], u: float, after: NDArray[np.float64], dt: float) -> float:
    """``phi = dt/2 (s[k] + s[k+1])``, ``s = sin(q2) dq1^2 + cos(q2) u``: the period's ``y ~= -K phi``
    (module docstring), from the measured ``before``/``after (4,)`` and the held ``u`` [rad/s^2]."""
    s0 = math.sin(before[1]) * before[2] ** 2 + math.cos(before[1]) * u
    s1 = math.sin(after[1]) * after[2] ** 2 + math.cos(after[1]) * u
    return float(0.5 * dt * (s0 + s1))


class CouplingEstimator:
    """Least-squares estimate of K from measured transitions of one env (see the module docstring).

    ``dt`` [s] is the control period; ``K_range (low, high)`` clips the estimate.
    """

    def __init__(self, dt: float, K_range: tuple[float, float], K0: float | None = None) -> None:
        self.dt = positive_finite("dt", dt)
        low, high = (positive_finite("K_range", k) for k in K_range)
        if low > high:
            raise ValueError(f"K_range must be (low, high) with low <= high, got {K_range!r}")
        self.K_range = (low, high)
        self.K0 = None if K0 is None else positive_finite("K0", K0)
        """With a K0, the regressor is the env's integrator's own sensitivity at K0 (:meth:`add`)."""
        self.phi_y = 0.0
        self.phi_phi = 0.0

    def add(self, before: NDArray[np.float64], u: float, after: NDArray[np.float64]) -> None:
        """One period: ``before``/``after (4,): q1, q2, dq1, dq2`` measured, ``u`` [rad/s^2] held between.

        With ``K0``, the trapezoidal regressor (biased by O(dt^2) relative, some 0.2% at the benchmark's speeds)
        gives way to the integrator's: ``f(K)`` one period of :func:`underactuated_env.integrator.step_scalar`
        from ``before``, ``s = d f(K)[dq2] / dK`` at K0 by a forward difference, and
        ``dq2[k+1] ~= f(K0)[dq2] + (K - K0) s`` (first order in ``K - K0``), the same sums as ``phi = -s``,
        ``y = dq2[k+1] - f(K0)[dq2] + K0 s``."""
        if self.K0 is None:
            phi = coupling_regressor(before, u, after, self.dt)
            y = after[3] - before[3] + u * self.dt
        else:
            q1, q2, dq1, dq2 = (float(x) for x in before)
            step = 1e-6 * self.K0
            f0 = integrator.step_scalar(q1, q2, dq1, dq2, u, self.K0, self.dt)[3]
            s = (integrator.step_scalar(q1, q2, dq1, dq2, u, self.K0 + step, self.dt)[3] - f0) / step
            phi, y = -s, float(after[3]) - f0 + self.K0 * s
        if math.isfinite(phi) and math.isfinite(y):
            self.phi_y += phi * y
            self.phi_phi += phi * phi

    @property
    def excitation(self) -> float:
        """``sum phi^2`` [rad^2/s^2]: how much the data constrain K."""
        return self.phi_phi

    def estimate(self) -> float | None:
        """``K_hat`` clipped into ``K_range``, or None before any excitation."""
        if self.phi_phi <= 0.0:
            return None
        return float(np.clip(-self.phi_y / self.phi_phi, *self.K_range))


class FrictionEstimator:
    """Least-squares estimate of the elbow's viscous friction ``c`` [1/s] (see the module docstring).

    ``dt`` [s] is the control period and ``K`` the nominal coupling: each transition is compared with one
    period of the frictionless model with that K. With ``with_coupling`` (K is uncertain too), the
    residual is fitted jointly on the friction's regressor and the coupling's, ``r ~= -dK phi - c dq2``
    with ``phi`` from :func:`coupling_regressor`, so that an error in K is not taken for friction.
    """

    MINIMUM = 0.003
    """Smallest friction [1/s] worth planning with: below it, a 2 s cycle's prediction moves by < 1e-4."""

    def __init__(self, dt: float, K: float, with_coupling: bool = False) -> None:
        self.dt = positive_finite("dt", dt)
        self.K = positive_finite("K", K)
        self.columns = 2 if with_coupling else 1
        self.sums = [0.0] * 6
        """``sum`` of ``x0 x0, x0 x1, x1 x1, x0 r, x1 r, r r`` over the periods (x0 = dq2's integral, x1 = phi)."""
        self.count = 0

    def add(self, before: NDArray[np.float64], u: float, after: NDArray[np.float64]) -> None:
        """One period: ``before``/``after (4,)`` measured, ``u`` [rad/s^2] held between."""
        q1, q2, dq1, dq2 = (float(x) for x in before)
        predicted = integrator.step_scalar(q1, q2, dq1, dq2, u, self.K, self.dt)
        r = float(after[3]) - predicted[3]
        x0 = dynamics.wrap_angle_scalar(float(after[1]) - q2)
        x1 = coupling_regressor(before, u, after, self.dt) if self.columns == 2 else 0.0
        if math.isfinite(x0) and math.isfinite(x1) and math.isfinite(r):
            for i, v in enumerate((x0 * x0, x0 * x1, x1 * x1, x0 * r, x1 * r, r * r)):
                self.sums[i] += v
            self.count += 1

    def estimate(self) -> tuple[float, float] | None:
        """``(c_hat, standard error)`` [1/s], ``c_hat`` clipped to ``[0, 1]``; None before enough motion."""
        g00, g01, g11, m0, m1, rr = self.sums
        if self.columns == 1:
            det, inv00, g01, g11, m1 = g00, 1.0, 0.0, 1.0, 0.0  # the one-column fit, in the same formulas
        else:
            det, inv00 = g00 * g11 - g01 * g01, g11
        if self.count <= self.columns or det <= 1e-12 * (g00 + g11) ** 2 or g00 <= 0.0:
            return None
        c = -(g11 * m0 - g01 * m1) / det
        dK = -(g00 * m1 - g01 * m0) / det
        sse = max(rr + 2.0 * (c * m0 + dK * m1) + c * c * g00 + 2.0 * c * dK * g01 + dK * dK * g11, 0.0)
        variance = sse / (self.count - self.columns) * inv00 / det
        return min(max(c, 0.0), 1.0), math.sqrt(variance)

    def significant(self) -> float | None:
        """The estimate when it is at least :attr:`MINIMUM` and five standard errors, else None."""
        found = self.estimate()
        if found is None or found[0] < max(self.MINIMUM, 5.0 * found[1]):
            return None
        return found[0]


@dataclass
class EnvIdentification:
    """One env's identification: its estimators, its policy, the K and friction it plans with, the last state."""

    coupling: CouplingEstimator | None
    friction_estimator: FrictionEstimator | None
    policy: Any
    K: float
    friction: float = 0.0
    last_state: NDArray[np.float64] | None = None
    """The state measured at the previous step (None at an episode's start)."""


class AdaptiveCoupling(PolicyLayer):
    """A model-based policy rebuilt on what is identified: ``make_policy(K, friction)`` returns an
    SB3-``predict`` policy planning with coupling ``K`` and elbow friction ``friction`` [1/s].

    ``K`` is the nominal coupling, ``dt`` [s], ``u_max`` [rad/s^2], ``max_velocity`` [rad/s] the env's;
    ``K_range`` the declared uncertainty (None: K is known, not identified); ``identify_friction`` whether
    the friction is identified (else ``make_policy`` is always given 0). Per env index it keeps the last
    measured state and action, the estimators and its own policy (built on the nominal K and no friction
    at each episode start).
    """

    keep = 1  # the input of the last step, which took the last measured state to this one

    def __init__(
        self,
        make_policy: Callable[[float, float], Any],
        K: float,
        dt: float,
        u_max: float,
        max_velocity: float,
        K_range: tuple[float, float] | None,
        excitation: float = 0.05,
        tolerance: float = 0.02,
        identify_friction: bool = False,
        friction_tolerance: float = 0.2,
        exact_coupling: bool = False,
    ) -> None:
        super().__init__(make_policy, K, dt, u_max, max_velocity)
        self.exact_coupling = bool(exact_coupling)
        """K identified on the integrator's regressor (:class:`CouplingEstimator` with ``K0`` = the nominal K)."""
        self.make_policy = make_policy
        # validated before anything is kept
        self.K_range = None if K_range is None else CouplingEstimator(dt, K_range).K_range
        self.excitation = positive_finite("excitation", excitation)
        self.tolerance = positive_finite("tolerance", tolerance)
        if not isinstance(identify_friction, bool):
            raise ValueError(f"identify_friction must be True or False, got {identify_friction!r}")
        self.identify_friction = identify_friction
        self.friction_tolerance = positive_finite("friction_tolerance", friction_tolerance)
        self._envs: list[EnvIdentification] = []

    def _resize(self, n: int) -> None:
        self._envs = [self._fresh() for _ in range(n)]

    def _start_env(self, j: int) -> None:
        super()._start_env(j)
        self._envs[j] = self._fresh()

    def _fresh(self) -> EnvIdentification:
        K0 = self.K if self.exact_coupling else None
        coupling = None if self.K_range is None else CouplingEstimator(self.dt, self.K_range, K0)
        friction = FrictionEstimator(self.dt, self.K, self.K_range is not None) if self.identify_friction else None
        return EnvIdentification(coupling, friction, self.make_policy(self.K, 0.0), self.K)

    def planning_K(self, j: int = 0) -> float:
        """The K env ``j``'s policy plans with now."""
        return self._envs[j].K

    def planning_friction(self, j: int = 0) -> float:
        """The friction [1/s] env ``j``'s policy plans with now."""
        return self._envs[j].friction

    def _update(self, env: EnvIdentification, u: float, after: NDArray[np.float64]) -> None:
        """Add the transition under ``u`` [rad/s^2] into ``after`` and rebuild the policy when an estimate has
        moved enough."""
        assert env.last_state is not None
        K, friction = env.K, env.friction
        if env.coupling is not None:
            env.coupling.add(env.last_state, u, after)
            K_hat = env.coupling.estimate()
            if K_hat is not None and env.coupling.excitation >= self.excitation and abs(K_hat - K) > self.tolerance * K:
                K = K_hat
        if env.friction_estimator is not None:
            env.friction_estimator.add(env.last_state, u, after)
            c_hat = env.friction_estimator.significant()
            if c_hat is not None and abs(c_hat - friction) > self.friction_tolerance * c_hat:
                friction = c_hat
        if (K, friction) != (env.K, env.friction):
            retuned = getattr(env.policy, "retuned", None)  # a policy that can keep its plan on new estimates
            env.policy = retuned(K, friction) if retuned is not None else self.make_policy(K, friction)
            env.K, env.friction = K, friction

    def _act(
        self,
        obs: NDArray[np.float64],
        rows: NDArray[np.float64],
        state: Any,
        episode_start: Any,
        deterministic: bool,
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` in [-1, 1], one env at a time through its own policy."""
        measured, _ = self.measured(rows)
        actions = np.empty((len(rows), 1), dtype=np.float32)
        for j, env in enumerate(self._envs):
            if env.last_state is not None:
                self._update(env, self._issued[j][-1], measured[j])
            action, _ = env.policy.predict(rows[j], deterministic=deterministic)
            actions[j] = np.clip(np.asarray(action, dtype=np.float32).reshape(1), -1.0, 1.0)
            env.last_state = measured[j].copy()
        return (actions[0] if obs.ndim == 1 else actions), state


def adapt(
    make_policy: Callable[[float, float], Any],
    env: gym.Env[Any, Any],
    identify_friction: bool = False,
    tolerance: float = 0.02,
    exact_coupling: bool = False,
) -> Any:
    """``make_policy(K, friction)`` behind :class:`AdaptiveCoupling` when ``env`` declares ``plant_K_range``
    or ``identify_friction`` is set, else ``make_policy(K, 0)``. ``tolerance``: the relative change of the K
    estimate that retunes the policy; ``exact_coupling``: K identified on the integrator's regressor
    (:class:`AdaptiveCoupling`).

    Friction is not identified where the env declares actuator or measurement noise: there the residual
    is mostly noise, and the rebuilds it set off cost more than friction does (on the robustness
    benchmark's seed 63000, actuator noise 0.3: 90% -> 82% at 0.05 with the friction identified).
    """
    base: Any = env.unwrapped
    d = getattr(base, "disturbances", None)
    K_range = getattr(d, "plant_K_range", None) if d is not None else None
    if d is not None and (d.actuator_noise > 0 or d.observation_noise > 0):
        identify_friction = False
    if K_range is None and not identify_friction:
        return make_policy(base.K, 0.0)
    return AdaptiveCoupling(
        make_policy,
        base.K,
        base.dt,
        base.u_max,
        base.max_velocity,
        None if K_range is None else tuple(K_range),
        tolerance=tolerance,
        identify_friction=identify_friction,
        exact_coupling=exact_coupling,
    )
