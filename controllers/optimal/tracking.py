"""Time-varying LQR along a planned maneuver, and the controllability Gramian that justifies it.

No equilibrium of the arm is controllable in the first approximation (at rest, ``u`` moves q1 and
q2 along one fixed direction only), but the linearization along a *moving* trajectory is: the
Gramian of :func:`gramian` is full rank along a minimum-time maneuver and rank 2 at rest
(tests/test_optimal.py). The discrete model is the grid transcription's own period map
(:func:`controllers.optimal.transcription.period_function`), differentiated by CasADi.

``state (4,): q1, q2, dq1, dq2`` [rad, rad, rad/s, rad/s]; ``u`` [rad/s^2].
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from controllers.optimal.transcription import period_function

FloatArray = NDArray[np.float64]

__all__ = ["TrackingGains", "gramian", "linearize", "tvlqr"]


def linearize(K: float, dt: float, substeps: int, states: FloatArray, u: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Jacobians ``A (n, 4, 4)``, ``B (n, 4, 1)`` of the period map at ``states[k] (n(+1), 4)``, ``u[k] (n,)``."""
    F = period_function(K, substeps)
    x, v = ca.SX.sym("x", 4), ca.SX.sym("u")
    nxt = F(x, v, dt)
    jac = ca.Function("period_jacobians", [x, v], [ca.jacobian(nxt, x), ca.jacobian(nxt, v)]).map(len(u))
    A, B = jac(np.asarray(states[: len(u)]).T, np.asarray(u).reshape(1, -1))
    n = len(u)
    A_arr = np.asarray(A).reshape(4, n, 4).transpose(1, 0, 2)
    B_arr = np.asarray(B).reshape(4, n, 1).transpose(1, 0, 2)
    return A_arr, B_arr


def gramian(A: FloatArray, B: FloatArray) -> FloatArray:
    """Discrete controllability Gramian ``sum_k Phi(n, k+1) B_k B_k^T Phi(n, k+1)^T`` ``(4, 4)`` over the horizon."""
    W = np.zeros((4, 4))
    for k in range(len(A)):
        W = A[k] @ W @ A[k].T + B[k] @ B[k].T
    return W


@dataclass(frozen=True)
class TrackingGains:
    """Feedback ``u_k = u_plan[k] - gains[k] @ (x - states[k])``; ``gains (n, 4)`` [rad/s^2 per rad, per rad/s]."""

    gains: FloatArray


def tvlqr(A: FloatArray, B: FloatArray, Q: FloatArray, R: float, terminal: FloatArray) -> TrackingGains:
    """Finite-horizon discrete LQR by the backward Riccati recursion (state weight ``Q``, input ``R``,
    final weight ``terminal``)."""
    P = terminal.copy()
    gains = np.empty((len(A), 4))
    for k in range(len(A) - 1, -1, -1):
        a, b = A[k], B[k]
        S = R + (b.T @ P @ b).item()
        Kk = (b.T @ P @ a) / S
        gains[k] = Kk.reshape(4)
        P = Q + a.T @ P @ (a - b @ Kk)
        P = 0.5 * (P + P.T)
    return TrackingGains(gains)
