"""The model: pure, batched dynamics of the horizontal 2R arm with a passive elbow.

Every function here is pure (no hidden state) and works on arrays shaped ``(..., 4)``
(or scalars broadcast against them). The single env, the vector env, the reference
controller and the tests all call these functions; nothing else in the project encodes
the physics.

State order
-----------
``state (..., 4): q1, q2, dq1, dq2`` [rad, rad, rad/s, rad/s], where ``q1`` is the
actuated base joint (angle of link 1 from the x axis) and ``q2`` the passive elbow
(angle of link 2 relative to link 1). The paper (Sect. 4) orders the same quantities as
``Q = (dq1, q1, dq2, q2)``; :func:`state_to_paper` and :func:`paper_to_state` convert.

Reduced model (paper, Sect. 4, after the partial feedback linearization of Sect. 2.1)
----------------------------------------------------------------------------------
    ddq1 = u
    ddq2 = -K sin(q2) dq1^2 - (1 + K cos q2) u

with ``u`` [rad/s^2] the auxiliary input (the base joint's acceleration).

Full model (paper, Sect. 2.1): ``B(q) ddq + h(q, dq) = (tau, 0)`` with joint 2 passive;
:func:`linearizing_torque` is the torque that turns it into the reduced model.

The integrator of the reduced model (one control period under a zero-order hold) is
:mod:`underactuated_env.integrator`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env.params import ArmParameters

__all__ = [
    "STATE_DIM",
    "angular_momentum",
    "full_rhs",
    "h_vector",
    "inertia_matrix",
    "kinetic_energy",
    "linearizing_torque",
    "linearizing_torque_scalar",
    "one_turn",
    "paper_to_state",
    "passive_acceleration",
    "passive_acceleration_with",
    "reduced_rhs",
    "state_to_paper",
    "wrap_angle",
    "wrap_angle_scalar",
    "wrap_angle_with",
]

STATE_DIM = 4
FloatArray = NDArray[np.float64]
KLike = float | NDArray[np.float64]
"""A coupling constant: a scalar, or an array broadcastable to ``state[..., 0]`` (one K per state)."""
Trig = Callable[[Any], Any]


TWO_PI = 2.0 * math.pi


def wrap_angle(angle: ArrayLike) -> FloatArray:
    """Wrap angles [rad] to ``[-pi, pi)``; any shape. Angles already in range are returned unchanged.

    One rule, also on floats (:func:`wrap_angle_scalar`): an angle within one turn of the range moves by
    exactly one turn (``a -+ 2 pi`` is exact there, Sterbenz), any other by the floor remainder of
    ``a + pi`` by ``2 pi``. Without ``np.where`` (slow): the one-turn move is ``- 2 pi (a >= pi) + 2 pi (a < -pi)``.
    """
    a = np.asarray(angle, dtype=np.float64)
    r, far = one_turn(a)
    if far.any():
        r = np.array(r, copy=True)
        with np.errstate(invalid="ignore"):  # inf wraps to NaN
            r[far] = np.mod(a[far] + math.pi, TWO_PI) - math.pi
    return np.asarray(r)


def one_turn(a: Any) -> tuple[Any, Any]:
    """:func:`wrap_angle`'s one-turn move of ``a`` and where it does not suffice (more than a turn out, NaN)."""
    r = (a - TWO_PI * (a >= math.pi)) + TWO_PI * (a < -math.pi)
    return r, ~((r >= -math.pi) & (r < math.pi))


def wrap_angle_with(angle: Any, xp: Any) -> Any:
    """:func:`wrap_angle` on the array module ``xp`` without boolean indexing (``jax.numpy`` under ``jit``);
    the same values."""
    r, far = one_turn(angle)
    return xp.where(far, xp.mod(angle + math.pi, TWO_PI) - math.pi, r)


def state_to_paper(state: ArrayLike) -> FloatArray:
    """``(..., 4)`` project order ``(q1, q2, dq1, dq2)`` -> paper order ``Q = (dq1, q1, dq2, q2)``."""
    s = np.asarray(state, dtype=np.float64)
    return s[..., [2, 0, 3, 1]]


def paper_to_state(Q: ArrayLike) -> FloatArray:
    """Paper order ``Q = (dq1, q1, dq2, q2)`` ``(..., 4)`` -> project order ``(q1, q2, dq1, dq2)``."""
    q = np.asarray(Q, dtype=np.float64)
    return q[..., [1, 3, 0, 2]]


# --------------------------------------------------------------------------- reduced model


def passive_acceleration_with(q2: Any, dq1: Any, u: Any, K: Any, sin: Trig, cos: Trig) -> Any:
    """``ddq2 = -K sin(q2) dq1^2 - (1 + K cos q2) u`` [rad/s^2] on floats or arrays, with the given ``sin``/``cos``.

    The one statement of the elbow's equation: :func:`passive_acceleration` and the integrator use it.
    """
    return -K * sin(q2) * dq1 * dq1 - (1.0 + K * cos(q2)) * u


def passive_acceleration(q2: ArrayLike, dq1: ArrayLike, u: ArrayLike, K: KLike) -> FloatArray:
    """``ddq2 = -K sin(q2) dq1^2 - (1 + K cos q2) u`` [rad/s^2]; arguments broadcast."""
    q2_arr, dq1_arr = np.asarray(q2, dtype=np.float64), np.asarray(dq1, dtype=np.float64)
    return np.asarray(passive_acceleration_with(q2_arr, dq1_arr, u, K, np.sin, np.cos))


def reduced_rhs(state: ArrayLike, u: ArrayLike, K: KLike) -> FloatArray:
    """Time derivative of the reduced model.

    Args:
        state: ``(..., 4)``: q1, q2, dq1, dq2 [rad, rad, rad/s, rad/s].
        u: ``(...)`` base joint acceleration [rad/s^2], broadcast against ``state[..., 0]``.
        K: coupling constant (scalar or broadcastable to ``state[..., 0]``).

    Returns:
        ``(..., 4)``: dq1, dq2, ddq1, ddq2.
    """
    s = np.asarray(state, dtype=np.float64)
    u_arr = np.broadcast_to(np.asarray(u, dtype=np.float64), s.shape[:-1])
    out = np.empty(np.broadcast_shapes(s.shape, (*u_arr.shape, 4)))
    out[..., 0] = s[..., 2]
    out[..., 1] = s[..., 3]
    out[..., 2] = u_arr
    out[..., 3] = passive_acceleration(s[..., 1], s[..., 2], u_arr, K)
    return out


# --------------------------------------------------------------------------- full model


def inertia_matrix(q2: ArrayLike, params: ArmParameters) -> FloatArray:
    """Inertia matrix ``B(q)`` ``(..., 2, 2)`` [kg m^2] of the horizontal 2R arm.

    Depends on the elbow angle ``q2`` [rad] only.
    """
    p = params
    c2 = np.cos(np.asarray(q2, dtype=np.float64))
    b22 = p.I2 + p.m2 * p.d2**2
    b12 = b22 + p.m2 * p.l1 * p.d2 * c2
    b11 = p.I1 + p.m1 * p.d1**2 + b22 + p.m2 * p.l1**2 + 2.0 * p.m2 * p.l1 * p.d2 * c2
    B = np.empty((*c2.shape, 2, 2))
    B[..., 0, 0] = b11
    B[..., 0, 1] = b12
    B[..., 1, 0] = b12
    B[..., 1, 1] = b22
    return B


def h_vector(state: ArrayLike, params: ArmParameters) -> FloatArray:
    """Centrifugal and Coriolis terms ``h(q, dq)`` ``(..., 2)`` [N m]; no gravity (horizontal plane).

    ``state (..., 4)``: q1, q2, dq1, dq2 [rad, rad/s].
    """
    s = np.asarray(state, dtype=np.float64)
    a = params.m2 * params.l1 * params.d2 * np.sin(s[..., 1])
    dq1, dq2 = s[..., 2], s[..., 3]
    h = np.empty((*s.shape[:-1], 2))
    h[..., 0] = -a * (2.0 * dq1 * dq2 + dq2 * dq2)
    h[..., 1] = a * dq1 * dq1
    return h


def full_rhs(state: ArrayLike, tau: ArrayLike, params: ArmParameters, friction: float = 0.0) -> FloatArray:
    """Time derivative ``(..., 4)`` of the full model ``B ddq + h = (tau, -b dq2)``.

    ``tau (...)`` is the base joint torque [N m]; the elbow is passive, frictionless by
    default. ``friction`` is the reduced model's ``c`` [1/s] (:func:`step`), i.e. the joint's
    viscous coefficient ``b = c B22`` [N m s].
    """
    s = np.asarray(state, dtype=np.float64)
    B = inertia_matrix(s[..., 1], params)
    h = h_vector(s, params)
    tau_arr = np.broadcast_to(np.asarray(tau, dtype=np.float64), s.shape[:-1])
    rhs = np.stack([tau_arr - h[..., 0], -h[..., 1] - friction * B[..., 1, 1] * s[..., 3]], axis=-1)
    ddq = np.linalg.solve(B, rhs[..., None])[..., 0]
    return np.concatenate([s[..., 2:4], ddq], axis=-1)


def _torque(q2: Any, dq1: Any, dq2: Any, u: Any, p: ArmParameters, sin: Trig, cos: Trig, c: float = 0.0) -> Any:
    a = p.m2 * p.l1 * p.d2
    s2, c2 = sin(q2), cos(q2)
    b22 = p.I2 + p.m2 * p.d2**2
    b12 = b22 + a * c2
    b11 = p.I1 + p.m1 * p.d1**2 + b22 + p.m2 * p.l1**2 + 2.0 * a * c2
    h1 = -a * s2 * (2.0 * dq1 * dq2 + dq2 * dq2)
    h2 = a * s2 * dq1 * dq1
    if c == 0.0:
        return (b11 - b12 * b12 / b22) * u + h1 - b12 * h2 / b22
    return (b11 - b12 * b12 / b22) * u + h1 - b12 * h2 / b22 - b12 * c * dq2


def linearizing_torque(state: ArrayLike, u: ArrayLike, params: ArmParameters, friction: float = 0.0) -> FloatArray:
    """Partially linearizing torque of Sect. 2.1 [N m]: with it the full model gives ``ddq1 = u``.

    Solving the passive row for ``ddq2 = -(B12 u + h2 + b dq2) / B22`` and substituting in the
    active row gives ``tau = (B11 - B12^2 / B22) u + h1 - B12 (h2 + b dq2) / B22``, with the
    elbow friction ``b = friction * B22`` (0 in the paper).
    """
    s = np.asarray(state, dtype=np.float64)
    u_arr = np.asarray(u, dtype=np.float64)
    return np.asarray(_torque(s[..., 1], s[..., 2], s[..., 3], u_arr, params, np.sin, np.cos, friction))


def linearizing_torque_scalar(
    q2: float, dq1: float, dq2: float, u: float, params: ArmParameters, friction: float = 0.0
) -> float:
    """:func:`linearizing_torque` for one state in Python floats [N m]."""
    return float(_torque(q2, dq1, dq2, u, params, math.sin, math.cos, friction))


def wrap_angle_scalar(angle: float) -> float:
    """:func:`wrap_angle` for one float, bit for bit (up to the sign of a zero).

    The one-turn move is arithmetic on the comparisons, as in :func:`wrap_angle`, not a branch: the
    vector env's compiled loop (:mod:`underactuated_env.vector_kernel`) wraps errors whose sign is
    random, where a branch is mispredicted half the time.
    """
    r = (angle - TWO_PI * (angle >= math.pi)) + TWO_PI * (angle < -math.pi)
    if -math.pi <= r < math.pi:
        return r
    return (angle + math.pi) % TWO_PI - math.pi


def kinetic_energy(state: ArrayLike, params: ArmParameters) -> FloatArray:
    """Kinetic energy ``dq^T B(q) dq / 2`` [J] ``(...)``; the total energy, as the arm is horizontal."""
    s = np.asarray(state, dtype=np.float64)
    B = inertia_matrix(s[..., 1], params)
    dq = s[..., 2:4]
    return 0.5 * np.einsum("...i,...ij,...j->...", dq, B, dq)


def angular_momentum(state: ArrayLike, params: ArmParameters) -> FloatArray:
    """Total angular momentum about the base axis ``B11 dq1 + B12 dq2`` [kg m^2/s] ``(...)``."""
    s = np.asarray(state, dtype=np.float64)
    B = inertia_matrix(s[..., 1], params)
    return B[..., 0, 0] * s[..., 2] + B[..., 0, 1] * s[..., 3]
