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
"""

from __future__ import annotations

import importlib
import math
import os
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env.params import ArmParameters

_kernels: Any
try:  # the optional compiled kernels (underactuated_env/_kernels.c): same results, bit for bit
    _kernels = importlib.import_module("underactuated_env._kernels")
except ImportError:  # pragma: no cover - the extension was not built
    _kernels = None
if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):  # force the numpy implementation
    _kernels = None

__all__ = [
    "STATE_DIM",
    "angular_momentum",
    "full_rhs",
    "get_num_threads",
    "h_vector",
    "inertia_matrix",
    "kernels_available",
    "kinetic_energy",
    "linearizing_torque",
    "linearizing_torque_scalar",
    "paper_to_state",
    "passive_acceleration",
    "reduced_rhs",
    "set_num_threads",
    "sincos",
    "sincos_scalar",
    "state_to_paper",
    "step",
    "step_runs",
    "step_scalar",
    "substeps_for",
    "wrap_angle",
    "wrap_angle_scalar",
]

STATE_DIM = 4
FloatArray = NDArray[np.float64]
KLike = float | NDArray[np.float64]
"""A coupling constant: a scalar, or an array broadcastable to ``state[..., 0]`` (one K per state)."""


def wrap_angle(angle: ArrayLike) -> FloatArray:
    """Wrap angles [rad] to ``[-pi, pi)``; any shape. Angles already in range are returned unchanged."""
    a = np.asarray(angle, dtype=np.float64)
    inside = (a >= -np.pi) & (a < np.pi)
    return np.where(inside, a, np.mod(a + np.pi, 2.0 * np.pi) - np.pi)


def kernels_available() -> bool:
    """Whether the compiled kernels are in use (they are built at install where a C compiler is found).

    Without them every function computes the same results with numpy, only slower. Setting the
    environment variable ``UNDERACTUATED_ENV_NO_KERNELS=1`` before the import turns them off.
    """
    return _kernels is not None


def set_num_threads(threads: int) -> None:
    """Threads the compiled kernels split a batch of at least 8192 states across (default: the CPUs
    this process may run on, or ``UNDERACTUATED_ENV_THREADS``). Results do not depend on it.

    Raises:
        ValueError: unless ``1 <= threads <= 64``.
    """
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= 64:
        raise ValueError(f"threads must be an int between 1 and 64, got {threads!r}")
    if _kernels is not None:
        _kernels.set_num_threads(threads)


def get_num_threads() -> int:
    """Threads the compiled kernels use for large batches (1 without the kernels)."""
    return int(_kernels.get_num_threads()) if _kernels is not None else 1


def _default_threads() -> int:
    env = os.environ.get("UNDERACTUATED_ENV_THREADS")
    if env:
        try:
            return int(env)
        except ValueError:
            raise ValueError(f"UNDERACTUATED_ENV_THREADS must be an int between 1 and 64, got {env!r}") from None
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(64, cpus))


def state_to_paper(state: ArrayLike) -> FloatArray:
    """``(..., 4)`` project order ``(q1, q2, dq1, dq2)`` -> paper order ``Q = (dq1, q1, dq2, q2)``."""
    s = np.asarray(state, dtype=np.float64)
    return s[..., [2, 0, 3, 1]]


def paper_to_state(Q: ArrayLike) -> FloatArray:
    """Paper order ``Q = (dq1, q1, dq2, q2)`` ``(..., 4)`` -> project order ``(q1, q2, dq1, dq2)``."""
    q = np.asarray(Q, dtype=np.float64)
    return q[..., [1, 3, 0, 2]]


# --------------------------------------------------------------------------- reduced model
#
# The integrator below is written once and runs on numpy arrays or on Python floats, and once
# more in C (_kernels.c): the same operations in the same order everywhere, so a single state
# stepped with floats, inside a numpy batch or by the compiled kernel gives identical bits
# (tests/test_kernels.py). Its sines and cosines are the project's own (_sincos_reduced,
# _rotate: multiply-adds only, so that the kernel can run them in SIMD lanes), not libm's.

Trig = Callable[[Any], Any]


def _accel(q2: Any, dq1: Any, u: Any, K: Any, sin: Trig, cos: Trig) -> Any:
    return -K * sin(q2) * dq1 * dq1 - (1.0 + K * cos(q2)) * u


def passive_acceleration(q2: ArrayLike, dq1: ArrayLike, u: ArrayLike, K: KLike) -> FloatArray:
    """``ddq2 = -K sin(q2) dq1^2 - (1 + K cos q2) u`` [rad/s^2]; arguments broadcast."""
    return np.asarray(_accel(np.asarray(q2, dtype=np.float64), np.asarray(dq1, dtype=np.float64), u, K, np.sin, np.cos))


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


# --------------------------------------------------------------------------- integration


PHASE_STEP = 0.125
"""Largest phase advance [rad] of the q2 dynamics per substep in :func:`step`."""


def substeps_for(
    speed: ArrayLike, u_abs: ArrayLike, dt: float, K: ArrayLike = 1.0, phase_step: float = PHASE_STEP
) -> Any:
    """Number of substeps :func:`step` uses for a control period (elementwise for arrays).

    ``speed`` is the largest joint speed [rad/s] over the period, ``u_abs`` = ``|u|``
    [rad/s^2] and ``K`` the coupling constant. The fastest phase rate of the q2 dynamics is
    bounded by ``omega = max(1, K) speed + 2 sqrt(K |u|)`` [rad/s] (the linearized elbow
    oscillates at ``sqrt(K |u|)`` at most; the coupling ``K sin(q2) dq1^2`` sweeps q2 faster
    for large K), and each substep advances it by at most ``phase_step`` rad; the default 0.125
    keeps the per-step error under 1e-9 rad (tested against DOP853 up to 10 rad/s,
    ``|u| <= 10`` rad/s^2, dt = 0.025 s and K from 0.1 to 10). A coarser ``phase_step`` trades
    accuracy for speed (the controller's planners use 0.4).
    """
    K_arr = np.asarray(K, dtype=np.float64)
    omega = np.maximum(1.0, K_arr) * np.asarray(speed, dtype=np.float64) + 2.0 * np.sqrt(
        K_arr * np.asarray(u_abs, dtype=np.float64)
    )
    n = np.ceil(dt * omega / phase_step)
    n = np.where((n > 1.0) & (n < 9.0e18), n, 1.0).astype(np.int64)  # a non-finite state: one substep
    return int(n) if n.ndim == 0 else n


def _substeps_scalar(dq1: float, dq2: float, u: float, dt: float, K: float) -> int:
    speed = max(abs(dq1) + abs(u) * dt, abs(dq2))
    omega = (K if K > 1.0 else 1.0) * speed + 2.0 * math.sqrt(K * abs(u))
    n = dt * omega / PHASE_STEP
    return math.ceil(n) if 1.0 < n < 9.0e18 else 1  # a non-finite state: one substep


SINCOS_MAX_ARG = 1.0e5
"""Largest ``|x|`` [rad] for which :func:`sincos` reduces ``x`` itself (libm beyond)."""
_TWO_OVER_PI = float.fromhex("0x1.45f306dc9c883p-1")
_PIO2_1 = float.fromhex("0x1.921fb548p+0")  # pi/2 in three parts: 30, 30 and 53 bits
_PIO2_2 = float.fromhex("-0x1.de973dc8p-31")
_PIO2_3 = float.fromhex("-0x1.9d9cceba3f91fp-62")
_ROUND_MAGIC = float.fromhex("0x1.8p52")  # (v + M) - M rounds v to the nearest integer, ties to even


def _sincos_reduced(x: Any) -> tuple[Any, Any]:
    """``sin x, cos x`` for ``|x| <= SINCOS_MAX_ARG``, floats or arrays; within 2 ulp of libm.

    Cody-Waite reduction by pi/2 (``k P1``, ``k P2`` exact) and Taylor polynomials on
    [-pi/4, pi/4] (truncation below 1e-19). Plain multiply-adds and selections, so the compiled
    kernels evaluate it in SIMD lanes, and every implementation gets the same bits.
    """
    k = (x * _TWO_OVER_PI + _ROUND_MAGIC) - _ROUND_MAGIC
    r = ((x - k * _PIO2_1) - k * _PIO2_2) - k * _PIO2_3
    r2 = r * r
    sp = _sin_taylor(r, r2)
    cp = 1.0 + _cos_taylor_m1(r2)
    k4 = k * 0.25
    t = (k4 + _ROUND_MAGIC) - _ROUND_MAGIC
    if isinstance(x, float):
        q = k - 4.0 * (t - 1.0 if t > k4 else t)  # k mod 4 (floor), exactly
        if q == 0.0:
            return sp, cp
        if q == 1.0:
            return cp, -sp
        if q == 2.0:
            return -sp, -cp
        return -cp, sp
    q = k - 4.0 * np.where(t > k4, t - 1.0, t)
    quadrant = [q == 0.0, q == 1.0, q == 2.0]
    return np.select(quadrant, [sp, cp, -sp], -cp), np.select(quadrant, [cp, -sp, -cp], sp)


def sincos(x: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """``sin x, cos x`` of angles ``x`` [rad] (any shape) as the whole project computes them.

    The integrator, the observation encoders and the compiled kernels all use this one
    function (within 2 ulp of libm), so their results agree bit for bit.
    """
    a = np.asarray(x, dtype=np.float64)
    if _kernels is not None:
        sn, cs = np.empty(a.shape), np.empty(a.shape)
        _kernels.sincos_batch(np.ascontiguousarray(a), sn, cs)
        return sn, cs
    sn, cs = _sincos_array(a.reshape(-1))
    return sn.reshape(a.shape), cs.reshape(a.shape)


def sincos_scalar(x: float) -> tuple[float, float]:
    """:func:`sincos` of one float."""
    if _kernels is not None:
        return _kernels.sincos(x)
    return _sincos_scalar(x)


def _sincos_scalar(x: float) -> tuple[float, float]:
    """``sin x, cos x`` as the integrator computes them: :func:`_sincos_reduced`, libm for huge ``|x|``."""
    if abs(x) <= SINCOS_MAX_ARG:
        return _sincos_reduced(x)
    return math.sin(x), math.cos(x)


def _sincos_array(x: FloatArray) -> tuple[FloatArray, FloatArray]:
    """:func:`_sincos_scalar` elementwise."""
    near = np.abs(x) <= SINCOS_MAX_ARG
    sn, cs = _sincos_reduced(np.where(near, x, 0.0))
    if not np.all(near):
        far = ~near
        sn[far], cs[far] = np.sin(x[far]), np.cos(x[far])
    return sn, cs


ROT_MAX = 0.75
"""Largest offset ``|d|`` [rad] from a substep's start angle for which the integrator gets
``sin, cos`` at ``q2 + d`` by rotation (:func:`_rotate`) instead of from libm."""


def _sin_taylor(r: Any, r2: Any) -> Any:
    """``sin r`` by its Taylor polynomial to ``r^17`` (``r2 = r * r``); truncation below 1e-19 for ``|r| <= pi/4``."""
    return r + (r * r2) * (
        -1.0 / 6.0
        + r2
        * (
            1.0 / 120.0
            + r2
            * (
                -1.0 / 5040.0
                + r2
                * (
                    1.0 / 362880.0
                    + r2
                    * (
                        -1.0 / 39916800.0
                        + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0)))
                    )
                )
            )
        )
    )


def _cos_taylor_m1(r2: Any) -> Any:
    """``cos r - 1`` by its Taylor polynomial to ``r^18`` (``r2 = r * r``); below 1e-20 for ``|r| <= pi/4``."""
    return r2 * (
        -0.5
        + r2
        * (
            1.0 / 24.0
            + r2
            * (
                -1.0 / 720.0
                + r2
                * (
                    1.0 / 40320.0
                    + r2
                    * (
                        -1.0 / 3628800.0
                        + r2
                        * (
                            1.0 / 479001600.0
                            + r2
                            * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0 + r2 * (-1.0 / 6402373705728000.0)))
                        )
                    )
                )
            )
        )
    )


def _rotate(S: Any, C: Any, d: Any) -> tuple[Any, Any]:
    """``sin(Q + d), cos(Q + d)`` from ``S = sin Q``, ``C = cos Q`` and Taylor polynomials in ``d``.

    A multiply-add chain instead of two libm calls (the compiled kernels run it in SIMD lanes);
    every implementation evaluates exactly this expression, so all give the same bits. The
    polynomials are :func:`_sincos_reduced`'s, accurate to 1e-19 for ``|d| <= ROT_MAX``.
    """
    d2 = d * d
    sp = _sin_taylor(d, d2)
    cm = _cos_taylor_m1(d2)
    return S + (S * cm + C * sp), C + (C * cm - S * sp)


def _trig_scalar(Q: float, S: float, C: float, d: float) -> tuple[float, float]:
    """``sin, cos`` at ``Q + d``: the rotation for ``|d| <= ROT_MAX``, libm beyond."""
    if abs(d) <= ROT_MAX:
        return _rotate(S, C, d)
    return _sincos_scalar(Q + d)


def _trig_array(Q: FloatArray, S: FloatArray, C: FloatArray, d: FloatArray) -> tuple[FloatArray, FloatArray]:
    """:func:`_trig_scalar` elementwise."""
    sn, cs = _rotate(S, C, d)
    far = np.abs(d) > ROT_MAX
    if np.any(far):
        sn[far], cs[far] = _sincos_array(Q[far] + d[far])
    return sn, cs


def _substep(q2: Any, dq2: Any, w: Any, u: Any, K: Any, h: Any, sincos: Any, trig: Any) -> tuple[Any, Any]:
    """One Richardson-extrapolated RKN substep (6th order) of ``ddq2 = F(t, q2)``.

    A classical 4th-order Runge-Kutta-Nystrom step of ``h`` against two of ``h / 2``, each
    three evaluations of ``F`` (RKN applies as ``F`` does not depend on dq2; the base velocity
    is the exact ``w + u t`` of the double integrator), the first shared: eight in all.
    ``sincos`` (:func:`_sincos_scalar` or :func:`_sincos_array`) runs once, at the start angle;
    the stages get theirs from ``trig`` (:func:`_trig_scalar` or :func:`_trig_array`), by rotation. The compiled kernel
    (``_kernels.c``) performs the same operations in the same order.
    """
    Q, V = q2, dq2
    S, C = sincos(Q)
    negK = -K
    k1 = negK * S * w * w - (1.0 + K * C) * u
    # one step of h
    d = 0.5 * h * V + (h * h / 8.0) * k1
    y = w + 0.5 * h * u
    sn, cs = trig(Q, S, C, d)
    k2 = negK * sn * y * y - (1.0 + K * cs) * u
    d = h * V + (h * h / 2.0) * k2
    y = w + h * u
    sn, cs = trig(Q, S, C, d)
    k3 = negK * sn * y * y - (1.0 + K * cs) * u
    coarse_q2 = Q + (h * V + (h * h / 6.0) * (k1 + 2.0 * k2))
    coarse_dq2 = V + (h / 6.0) * (k1 + 4.0 * k2 + k3)
    # two steps of h / 2 (offsets from Q throughout)
    g = 0.5 * h
    d = 0.5 * g * V + (g * g / 8.0) * k1
    y = w + 0.5 * g * u
    sn, cs = trig(Q, S, C, d)
    k2 = negK * sn * y * y - (1.0 + K * cs) * u
    d = g * V + (g * g / 2.0) * k2
    y = w + g * u
    sn, cs = trig(Q, S, C, d)
    k3 = negK * sn * y * y - (1.0 + K * cs) * u
    da = g * V + (g * g / 6.0) * (k1 + 2.0 * k2)
    a_dq2 = V + (g / 6.0) * (k1 + 4.0 * k2 + k3)
    w2 = w + 0.5 * h * u
    sn, cs = trig(Q, S, C, da)
    k1 = negK * sn * w2 * w2 - (1.0 + K * cs) * u
    d = da + 0.5 * g * a_dq2 + (g * g / 8.0) * k1
    y = w2 + 0.5 * g * u
    sn, cs = trig(Q, S, C, d)
    k2 = negK * sn * y * y - (1.0 + K * cs) * u
    d = da + g * a_dq2 + (g * g / 2.0) * k2
    y = w2 + g * u
    sn, cs = trig(Q, S, C, d)
    k3 = negK * sn * y * y - (1.0 + K * cs) * u
    b_q2 = Q + (da + (g * a_dq2 + (g * g / 6.0) * (k1 + 2.0 * k2)))
    b_dq2 = a_dq2 + (g / 6.0) * (k1 + 4.0 * k2 + k3)
    return b_q2 + (b_q2 - coarse_q2) / 15.0, b_dq2 + (b_dq2 - coarse_dq2) / 15.0


def _rk4_damped(q2: Any, dq2: Any, w: Any, u: Any, K: Any, c: Any, h: Any, sin: Trig, cos: Trig) -> tuple[Any, Any]:
    """One classical RK4 step of ``ddq2 = F(t, q2) - c dq2`` (the damped elbow; RKN does not apply)."""
    a1 = _accel(q2, w, u, K, sin, cos) - c * dq2
    v2 = dq2 + 0.5 * h * a1
    a2 = _accel(q2 + 0.5 * h * dq2, w + 0.5 * h * u, u, K, sin, cos) - c * v2
    v3 = dq2 + 0.5 * h * a2
    a3 = _accel(q2 + 0.5 * h * v2, w + 0.5 * h * u, u, K, sin, cos) - c * v3
    v4 = dq2 + h * a3
    a4 = _accel(q2 + h * v3, w + h * u, u, K, sin, cos) - c * v4
    return q2 + (h / 6.0) * (dq2 + 2.0 * v2 + 2.0 * v3 + v4), dq2 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4)


def _substep_damped(q2: Any, dq2: Any, w: Any, u: Any, K: Any, c: Any, h: Any, sin: Trig, cos: Trig) -> tuple[Any, Any]:
    """Richardson-extrapolated RK4 substep (5th order) of the damped elbow."""
    coarse_q2, coarse_dq2 = _rk4_damped(q2, dq2, w, u, K, c, h, sin, cos)
    half_q2, half_dq2 = _rk4_damped(q2, dq2, w, u, K, c, 0.5 * h, sin, cos)
    half_q2, half_dq2 = _rk4_damped(half_q2, half_dq2, w + 0.5 * h * u, u, K, c, 0.5 * h, sin, cos)
    return half_q2 + (half_q2 - coarse_q2) / 15.0, half_dq2 + (half_dq2 - coarse_dq2) / 15.0


def _friction_substeps(n: Any, c: float, dt: float) -> Any:
    """At least enough substeps that ``c h <= 0.125`` (stiff damping stays stable and accurate)."""
    return np.maximum(n, math.ceil(c * dt / 0.125)) if isinstance(n, np.ndarray) else max(n, math.ceil(c * dt / 0.125))


def step(
    state: ArrayLike,
    u: ArrayLike,
    K: KLike,
    dt: float,
    substeps: ArrayLike | None = None,
    friction: float = 0.0,
    phase_step: float = PHASE_STEP,
) -> FloatArray:
    """Advance the reduced model by one control period with ``u`` held constant (ZOH).

    The base joint is a double integrator and is integrated exactly:
    ``q1 += dq1 dt + u dt^2 / 2``, ``dq1 += u dt``. The passive joint is integrated with
    Richardson-extrapolated 4th-order Runge-Kutta-Nystrom substeps (6th order overall). Each
    state gets its own number of substeps from its own speed (:func:`substeps_for`) unless
    ``substeps`` fixes it (an int, or one per state), so a state's update never depends on
    the rest of its batch; :func:`step_scalar` computes exactly the same for one state. With
    the compiled kernels (:func:`kernels_available`) the frictionless step runs in C, large
    batches on several threads (:func:`set_num_threads`), with the same results.

    Args:
        state: ``(..., 4)``: q1, q2, dq1, dq2 [rad, rad, rad/s, rad/s].
        u: ``(...)`` [rad/s^2], held constant over ``dt``.
        K: coupling constant, scalar or broadcastable to ``state[..., 0]``.
        dt: control period [s] (> 0).
        substeps: substeps (>= 1), scalar or ``(...)``; None chooses them per state.
        friction: viscous friction at the elbow as it enters the reduced model, ``c`` [1/s]
            (``ddq2`` gains ``-c dq2``; ``c = b / B22`` for a joint friction torque ``-b dq2``).
            The paper's model, and the default, is frictionless; with ``c > 0`` the elbow is
            integrated with Richardson-extrapolated RK4 substeps instead.
        phase_step: the substep rule's phase advance (:func:`substeps_for`) when ``substeps`` is
            None; a coarser one trades accuracy for speed (the controller's planners use 0.4).

    Returns:
        ``(..., 4)`` next state (angles are not wrapped).
    """
    s = np.asarray(state, dtype=np.float64)
    batch = np.broadcast_shapes(s.shape[:-1], np.shape(u), np.shape(K))
    flat = np.broadcast_to(s, (*batch, 4)).reshape(-1, 4)
    u_arr = np.broadcast_to(np.asarray(u, dtype=np.float64), batch).reshape(-1)
    K_arr = np.broadcast_to(np.asarray(K, dtype=np.float64), batch).reshape(-1)
    q1, q2, dq1, dq2 = flat[:, 0], flat[:, 1], flat[:, 2], flat[:, 3]
    if substeps is None:
        if friction == 0 and _kernels is not None:  # the kernel chooses the substeps itself
            n = np.zeros(0, dtype=np.int64)
        else:
            speed = np.maximum(np.abs(dq1) + np.abs(u_arr) * dt, np.abs(dq2))
            n = np.atleast_1d(substeps_for(speed, np.abs(u_arr), dt, K_arr, phase_step))
    else:
        if np.any(np.asarray(substeps) < 1):
            raise ValueError(f"substeps must be >= 1, got {substeps}")
        n = np.broadcast_to(np.asarray(substeps, dtype=np.int64), batch).reshape(-1)
    c = float(friction)
    if not math.isfinite(c) or c < 0:
        raise ValueError(f"friction must be a finite number >= 0, got {friction!r}")
    if c == 0 and _kernels is not None:
        out = np.empty((len(u_arr), 4))
        _kernels.step_batch(
            np.ascontiguousarray(flat),
            np.ascontiguousarray(u_arr),
            np.ascontiguousarray(K_arr),
            None if substeps is None else np.ascontiguousarray(n, dtype=np.int64),
            float(dt),
            out,
            float(phase_step),
        )
        return out.reshape(*batch, 4)
    if c > 0:
        n = _friction_substeps(n, c, dt)
    h = dt / n

    def substep(q2: Any, dq2: Any, w: Any, u: Any, K: Any, h: Any) -> tuple[Any, Any]:
        if c == 0:
            return _substep(q2, dq2, w, u, K, h, _sincos_array, _trig_array)
        return _substep_damped(q2, dq2, w, u, K, c, h, np.sin, np.cos)

    # first substep for every state, later ones only for the states that need them
    q2, dq2 = substep(q2, dq2, dq1, u_arr, K_arr, h)
    for i in range(1, int(np.max(n, initial=1))):
        idx = np.flatnonzero(n > i)
        hi = h[idx]
        q2[idx], dq2[idx] = substep(q2[idx], dq2[idx], dq1[idx] + (i * hi) * u_arr[idx], u_arr[idx], K_arr[idx], hi)
    out = np.empty((len(u_arr), 4))
    out[:, 0] = q1 + dq1 * dt + 0.5 * u_arr * dt * dt
    out[:, 1] = q2
    out[:, 2] = dq1 + u_arr * dt
    out[:, 3] = dq2
    return out.reshape(*batch, 4)


def step_runs(
    state: ArrayLike, values: ArrayLike, durations: ArrayLike, K: float, phase_step: float = PHASE_STEP
) -> FloatArray:
    """:func:`step` through a sequence of constant-input runs, in one call (the planners' simulations).

    Args:
        state: ``(M, 4)`` start states [rad, rad/s].
        values: ``(M, R)`` input of each state in each run [rad/s^2].
        durations: ``(R,)`` length of each run [s] (> 0).
        K: coupling constant.
        phase_step: the substep rule's phase advance (:func:`substeps_for`).

    Returns:
        ``(M, 4)`` end states, exactly ``step(... step(step(state, values[:, 0], K, durations[0],
        phase_step=phase_step), values[:, 1], ...) ...)``.
    """
    s = np.ascontiguousarray(state, dtype=np.float64)
    v = np.ascontiguousarray(values, dtype=np.float64)
    d = np.ascontiguousarray(durations, dtype=np.float64).reshape(-1)
    if s.ndim != 2 or s.shape[1] != 4 or v.shape != (s.shape[0], len(d)):
        raise ValueError(f"need state (M, 4), values (M, R) and durations (R,), got {s.shape}, {v.shape}, {d.shape}")
    if not np.all(d > 0):
        raise ValueError(f"durations must be > 0, got {d}")
    K = float(K)
    if _kernels is not None:
        out = np.empty(s.shape)
        _kernels.step_runs(s, v, d, np.full(len(s), K), float(phase_step), out)
        return out
    for r in range(len(d)):
        s = step(s, v[:, r], K, float(d[r]), phase_step=phase_step)
    return s


def step_scalar(
    q1: float, q2: float, dq1: float, dq2: float, u: float, K: float, dt: float, friction: float = 0.0
) -> tuple[float, float, float, float]:
    """:func:`step` for one state in Python floats (the single env's fast path), bit for bit.

    Returns ``(q1, q2, dq1, dq2)`` after one period [rad, rad, rad/s, rad/s].
    """
    if friction == 0.0 and _kernels is not None:
        return _kernels.step_scalar(q1, q2, dq1, dq2, u, K, dt)
    n = _substeps_scalar(dq1, dq2, u, dt, K)
    if friction == 0.0:
        h = dt / n
        for i in range(n):
            w = dq1 + (i * h) * u
            q2, dq2 = _substep(q2, dq2, w, u, K, h, _sincos_scalar, _trig_scalar)
    else:
        if not math.isfinite(friction) or friction < 0:
            raise ValueError(f"friction must be a finite number >= 0, got {friction!r}")
        n = _friction_substeps(n, friction, dt)
        h = dt / n
        for i in range(n):
            w = dq1 + (i * h) * u
            q2, dq2 = _substep_damped(q2, dq2, w, u, K, friction, h, math.sin, math.cos)
    return q1 + dq1 * dt + 0.5 * u * dt * dt, q2, dq1 + u * dt, dq2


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
    """:func:`wrap_angle` for one float, bit for bit."""
    if -math.pi <= angle < math.pi:
        return angle
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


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


if _kernels is not None:
    _kernels.set_num_threads(_default_threads())
