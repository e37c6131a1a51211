"""The integrator: the reduced model over one control period with the input held (zero-order hold).

The base joint is a double integrator and is stepped exactly (``q1 += dq1 dt + u dt^2 / 2``,
``dq1 += u dt``). The passive elbow, ``ddq2 = -K sin(q2) w(t)^2 - (1 + K cos q2) u`` with the exact
base velocity ``w(t) = dq1 + u t``, is stepped by Richardson-extrapolated Runge-Kutta-Nystrom
substeps (6th order). Every state gets its own number of substeps from its own speed
(:func:`substeps_for`), so its update never depends on the rest of its batch.

Backends: the compiled extension ``underactuated_env._integrator`` (built at install where a C
compiler is found; glibc's vector ``sin``/``cos`` on x86-64 Linux, libm's elsewhere) or, without
it, the same scheme in numpy with ``np.sin``/``np.cos``. The two agree to rounding (about 1e-15
per step; tests/test_integrator.py holds them to 1e-12), and each is tested against
``scipy.integrate.solve_ivp(DOP853)``. :func:`backend` tells which is in use;
``UNDERACTUATED_ENV_NO_KERNELS=1`` before the import forces numpy.

``state (..., 4): q1, q2, dq1, dq2`` [rad, rad, rad/s, rad/s]; ``u`` [rad/s^2]; ``dt`` [s].
"""

from __future__ import annotations

import importlib
import math
import os
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env.dynamics import KLike, passive_acceleration_with

__all__ = [
    "PHASE_STEP",
    "backend",
    "base_step",
    "damped_rk4",
    "damped_substep",
    "elbow_substep",
    "get_num_threads",
    "kernels_available",
    "phase_rate",
    "set_num_threads",
    "sincos",
    "sincos_scalar",
    "step",
    "step_rows",
    "step_runs",
    "step_scalar",
    "step_speed",
    "substep_count",
    "substeps_for",
]

FloatArray = NDArray[np.float64]

_compiled: Any
try:
    _compiled = importlib.import_module("underactuated_env._integrator")
except ImportError:  # pragma: no cover - the extension was not built
    _compiled = None
if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):  # force the numpy implementation
    _compiled = None

PHASE_STEP = 0.125
"""Largest phase advance [rad] of the elbow dynamics per substep (the compiled code uses the same)."""


def kernels_available() -> bool:
    """Whether the compiled integrator is in use."""
    return _compiled is not None


def backend() -> str:
    """``"compiled (libmvec-avx2)"``, ``"compiled (libm)"`` or ``"numpy"``: what :func:`step` runs on."""
    return f"compiled ({_compiled.trig_backend()})" if _compiled is not None else "numpy"


def set_num_threads(threads: int) -> None:
    """Threads the compiled integrator splits a batch of at least 8192 states across (default: the
    CPUs this process may run on, or ``UNDERACTUATED_ENV_THREADS``). Results do not depend on it.

    Raises:
        ValueError: unless ``1 <= threads <= 64``.
    """
    _check_threads(threads)
    if _compiled is not None:
        _compiled.set_num_threads(threads)


def _check_threads(threads: object, optional: bool = False) -> None:
    """Raise ValueError unless ``threads`` is an int from 1 to 64 (or None where ``optional``)."""
    if optional and threads is None:
        return
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= 64:
        raise ValueError(f"threads must be {'None or ' if optional else ''}an int between 1 and 64, got {threads!r}")


def get_num_threads() -> int:
    """Threads the compiled integrator uses for large batches (1 without it)."""
    return int(_compiled.get_num_threads()) if _compiled is not None else 1


def _default_threads() -> int:
    env = os.environ.get("UNDERACTUATED_ENV_THREADS")
    if env:
        try:
            return int(env)
        except ValueError:
            raise ValueError(f"UNDERACTUATED_ENV_THREADS must be an int between 1 and 64, got {env!r}") from None
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(64, cpus))


def sincos(x: ArrayLike, out: tuple[FloatArray, FloatArray] | None = None) -> tuple[FloatArray, FloatArray]:
    """``sin x, cos x`` of angles [rad] (any shape) by the backend's libm: what the integrator calls.

    The vector env encodes its observations with it (glibc's vector math is several times faster
    than numpy's loops here); without the compiled integrator it is ``np.sin, np.cos``. ``out``: two
    C-contiguous float64 arrays of ``x``'s shape to write into (the vector env reuses its buffers).
    """
    a = np.ascontiguousarray(x, dtype=np.float64)
    if out is None:
        out = (np.empty(a.shape), np.empty(a.shape))
    else:
        _check_out("out", out[0], a.shape)
        _check_out("out", out[1], a.shape)
    sn, cs = out
    if _compiled is None:
        np.sin(a, out=sn)
        np.cos(a, out=cs)
    else:
        _compiled.sincos(a.reshape(-1), sn.reshape(-1), cs.reshape(-1))
    return sn, cs


def _check_out(name: str, out: Any, shape: tuple[int, ...]) -> None:
    if not (isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == shape and out.flags.c_contiguous):
        raise ValueError(f"{name} must be a C-contiguous float64 array of shape {shape}, got {out!r}")


def sincos_scalar(x: float) -> tuple[float, float]:
    """:func:`sincos` of one float (the same values as inside any array); ``math.sin, math.cos`` in numpy mode."""
    if _compiled is None:
        return (math.sin(x), math.cos(x)) if math.isfinite(x) else (math.nan, math.nan)
    result: tuple[float, float] = _compiled.sincos_one(x)
    return result


def phase_rate(speed: Any, u_abs: Any, K: Any = 1.0, xp: Any = np) -> Any:
    """``omega = max(1, K) speed + 2 sqrt(K |u|)`` [rad/s]: the bound on the elbow dynamics' phase rate
    that :func:`substeps_for` divides a period by (``speed`` [rad/s], ``u_abs`` [rad/s^2]; elementwise).
    ``underactuated_env.validation`` bounds a setting's substeps with it too. ``xp`` is the array module
    (numpy, or ``jax.numpy`` for :mod:`underactuated_env.functional`)."""
    if xp is np:
        speed, u_abs, K = (np.asarray(v, dtype=np.float64) for v in (speed, u_abs, K))
    return xp.maximum(1.0, K) * speed + 2.0 * xp.sqrt(K * u_abs)


def step_speed(dq1: Any, dq2: Any, u: Any, dt: Any, xp: Any = np) -> Any:
    """The joint speed [rad/s] the substep rule uses for a period: ``max(|dq1| + |u| dt, |dq2|)`` (the base
    speed at the period's end, or the elbow's at its start)."""
    return xp.maximum(xp.abs(dq1) + xp.abs(u) * dt, xp.abs(dq2))


def substep_count(speed: Any, u_abs: Any, dt: Any, K: Any = 1.0, phase_step: float = PHASE_STEP, xp: Any = np) -> Any:
    """:func:`substeps_for` as floats on any array module: ``ceil(dt omega / phase_step)``, at least 1, and 1
    for a non-finite state."""
    n = xp.ceil(dt * phase_rate(speed, u_abs, K, xp) / phase_step)
    return xp.where((n > 1.0) & (n < 9.0e18), n, 1.0)


def base_step(q1: Any, dq1: Any, u: Any, dt: Any) -> tuple[Any, Any]:
    """The base joint over a period, exactly: ``(q1 + dq1 dt + u dt^2 / 2, dq1 + u dt)`` (floats or arrays)."""
    return q1 + dq1 * dt + 0.5 * u * dt * dt, dq1 + u * dt


def substeps_for(
    speed: ArrayLike, u_abs: ArrayLike, dt: float, K: ArrayLike = 1.0, phase_step: float = PHASE_STEP
) -> Any:
    """Number of substeps :func:`step` uses for a control period (elementwise for arrays).

    ``speed`` is the largest joint speed [rad/s] over the period, ``u_abs`` = ``|u|``
    [rad/s^2] and ``K`` the coupling constant. The fastest phase rate of the elbow dynamics is
    bounded by ``omega = max(1, K) speed + 2 sqrt(K |u|)`` [rad/s] (the linearized elbow
    oscillates at ``sqrt(K |u|)`` at most; the coupling ``K sin(q2) dq1^2`` sweeps q2 faster
    for large K), and each substep advances it by at most ``phase_step`` rad. With the default 0.125
    the tests hold a step to 1e-9 rad against DOP853 at dt = 0.025 s (speeds up to 10 rad/s,
    ``|u| <= 10`` rad/s^2, K from 0.1 to 10). Not everywhere: ``python -m benchmarks.audit_integrator``
    finds up to 2e-9 at K = 1 and dt = 0.025 s where both joints turn at 8-9 rad/s (``speed`` takes the
    faster one only), and up to 2e-8 at dt = 0.1 s (the error per substep is bounded, so a longer period
    sums more of it); see the performance page. A coarser ``phase_step`` trades accuracy for speed (the
    controller's planners use 0.4).
    """
    n = np.asarray(substep_count(speed, u_abs, dt, K, phase_step)).astype(np.int64)  # non-finite: one substep
    return int(n) if n.ndim == 0 else n


def elbow_substep(Q: Any, V: Any, w: Any, u: Any, K: Any, h: Any, sin: Any, cos: Any) -> tuple[Any, Any]:
    """One substep of ``h`` [s] of the elbow from ``(Q, V)`` = (q2, dq2), base velocity ``w`` at its start.

    Generic in its number type: floats, numpy arrays or symbolic expressions (the optimal-control
    transcription in :mod:`controllers.optimal` builds its model from this function with CasADi's
    ``sin``/``cos``), so every user of the scheme integrates the same equations the same way.

    A classical 4th-order Runge-Kutta-Nystrom step of ``h`` against two of ``h / 2`` (RKN applies as
    ``ddq2`` does not depend on dq2), the first evaluation shared, Richardson-extrapolated: eight
    evaluations. The compiled code (``_integrator.c``) computes the same expressions.
    """

    def accel(offset: Any, velocity: Any) -> Any:
        return passive_acceleration_with(Q + offset, velocity, u, K, sin, cos)

    g = 0.5 * h
    k1 = accel(0.0, w)
    k2 = accel(0.5 * h * V + (h * h / 8.0) * k1, w + 0.5 * h * u)
    k3 = accel(h * V + (h * h / 2.0) * k2, w + h * u)
    coarse_q = h * V + (h * h / 6.0) * (k1 + 2.0 * k2)
    coarse_v = V + (h / 6.0) * (k1 + 4.0 * k2 + k3)
    k2 = accel(0.5 * g * V + (g * g / 8.0) * k1, w + 0.5 * g * u)
    k3 = accel(g * V + (g * g / 2.0) * k2, w + g * u)
    da = g * V + (g * g / 6.0) * (k1 + 2.0 * k2)
    av = V + (g / 6.0) * (k1 + 4.0 * k2 + k3)
    k1 = accel(da, w + g * u)
    k2 = accel(da + 0.5 * g * av + (g * g / 8.0) * k1, w + 1.5 * g * u)
    k3 = accel(da + g * av + (g * g / 2.0) * k2, w + 2.0 * g * u)
    bq = da + (g * av + (g * g / 6.0) * (k1 + 2.0 * k2))
    bv = av + (g / 6.0) * (k1 + 4.0 * k2 + k3)
    return Q + (bq + (bq - coarse_q) / 15.0), bv + (bv - coarse_v) / 15.0


def damped_rk4(q2: Any, dq2: Any, w: Any, u: Any, K: Any, c: Any, h: Any, sin: Any, cos: Any) -> tuple[Any, Any]:
    """One classical RK4 step of ``ddq2 = F(t, q2) - c dq2`` (the damped elbow; RKN does not apply)."""

    def accel(q: Any, velocity: Any, v: Any) -> Any:
        return passive_acceleration_with(q, velocity, u, K, sin, cos) - c * v

    a1 = accel(q2, w, dq2)
    v2 = dq2 + 0.5 * h * a1
    a2 = accel(q2 + 0.5 * h * dq2, w + 0.5 * h * u, v2)
    v3 = dq2 + 0.5 * h * a2
    a3 = accel(q2 + 0.5 * h * v2, w + 0.5 * h * u, v3)
    v4 = dq2 + h * a3
    a4 = accel(q2 + h * v3, w + h * u, v4)
    return q2 + (h / 6.0) * (dq2 + 2.0 * v2 + 2.0 * v3 + v4), dq2 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4)


def damped_substep(q2: Any, dq2: Any, w: Any, u: Any, K: Any, c: Any, h: Any, sin: Any, cos: Any) -> tuple[Any, Any]:
    """Richardson-extrapolated RK4 substep (5th order) of the damped elbow."""
    coarse_q2, coarse_dq2 = damped_rk4(q2, dq2, w, u, K, c, h, sin, cos)
    half_q2, half_dq2 = damped_rk4(q2, dq2, w, u, K, c, 0.5 * h, sin, cos)
    half_q2, half_dq2 = damped_rk4(half_q2, half_dq2, w + 0.5 * h * u, u, K, c, 0.5 * h, sin, cos)
    return half_q2 + (half_q2 - coarse_q2) / 15.0, half_dq2 + (half_dq2 - coarse_dq2) / 15.0


def _friction_substeps(n: Any, c: float, dt: float) -> Any:
    """At least enough substeps that ``c h <= 0.125`` (stiff damping stays stable and accurate)."""
    return np.maximum(n, math.ceil(c * dt / 0.125))


def _check_friction(friction: float) -> float:
    c = float(friction)
    if not math.isfinite(c) or c < 0:
        raise ValueError(f"friction must be a finite number >= 0, got {friction!r}")
    return c


def step(
    state: ArrayLike,
    u: ArrayLike,
    K: KLike,
    dt: float,
    substeps: ArrayLike | None = None,
    friction: float = 0.0,
    phase_step: float = PHASE_STEP,
    out: FloatArray | None = None,
) -> FloatArray:
    """Advance the reduced model by one control period with ``u`` held constant (ZOH).

    Args:
        state: ``(..., 4)``: q1, q2, dq1, dq2 [rad, rad, rad/s, rad/s].
        u: ``(...)`` [rad/s^2], held constant over ``dt``.
        K: coupling constant, scalar or broadcastable to ``state[..., 0]``.
        dt: control period [s] (> 0).
        substeps: substeps (>= 1), scalar or ``(...)``; None chooses them per state.
        friction: viscous friction at the elbow as it enters the reduced model, ``c`` [1/s]
            (``ddq2`` gains ``-c dq2``; ``c = b / B22`` for a joint friction torque ``-b dq2``).
            The paper's model, and the default, is frictionless; with ``c > 0`` the elbow is
            integrated with Richardson-extrapolated RK4 substeps in numpy instead.
        phase_step: the substep rule's phase advance (:func:`substeps_for`) when ``substeps`` is None.
        out: a C-contiguous float64 array of the result's shape to write the result into (not ``state``).

    Returns:
        ``(..., 4)`` next state (angles are not wrapped); ``out`` when given.
    """
    s = np.asarray(state, dtype=np.float64)
    batch = np.broadcast_shapes(s.shape[:-1], np.shape(u), np.shape(K))
    flat = np.ascontiguousarray(np.broadcast_to(s, (*batch, 4)).reshape(-1, 4))
    u_arr = np.ascontiguousarray(np.broadcast_to(np.asarray(u, dtype=np.float64), batch).reshape(-1))
    K_arr = np.ascontiguousarray(np.broadcast_to(np.asarray(K, dtype=np.float64), batch).reshape(-1))
    c = _check_friction(friction)
    n: NDArray[np.int64] | None = None
    if substeps is not None:
        if np.any(np.asarray(substeps) < 1):
            raise ValueError(f"substeps must be >= 1, got {substeps}")
        n = np.ascontiguousarray(np.broadcast_to(np.asarray(substeps, dtype=np.int64), batch).reshape(-1))
    if out is not None:
        _check_out("out", out, (*batch, 4))
        if np.shares_memory(out, flat):
            raise ValueError("out must not share memory with state")
    if c == 0 and _compiled is not None:
        result = np.empty((len(u_arr), 4)) if out is None else out.reshape(-1, 4)
        _compiled.step_runs(flat, u_arr, np.array([float(dt)]), K_arr, n, float(phase_step), result)
        return result.reshape(*batch, 4) if out is None else out
    with np.errstate(invalid="ignore", over="ignore"):  # a non-finite state steps to NaN, as compiled
        result = _step_numpy(flat, u_arr, K_arr, float(dt), n, c, phase_step).reshape(*batch, 4)
    if out is None:
        return result
    out[...] = result
    return out


def step_rows(
    state: FloatArray, u: FloatArray, K: FloatArray, dt: float, out: FloatArray, threads: int | None = None
) -> FloatArray:
    """:func:`step` on arrays exactly as the kernel takes them, without :func:`step`'s conversions.

    ``state`` and ``out`` ``(M, 4)``, ``u`` and ``K`` ``(M,)``, all C-contiguous float64 numpy arrays, ``out``
    not sharing memory with ``state``; no broadcasting and no copies. The native vector env calls it on
    slices of its rows every step, where :func:`step`'s checks and conversions (some 20 us) cost more than
    integrating a few thousand arms on another core saves. ``threads`` (1-64) replaces
    :func:`get_num_threads` for this call (the vector env passes 1 from its own threads); the result does not
    depend on it. The result is ``step(state, u, K, dt, out=out)``'s, bit for bit (tested); ``out`` is returned.

    Raises:
        ValueError: on any other shape, dtype or layout (nothing is written), and as :func:`step` does.
    """
    arrays = (state, u, K, out)
    if (
        not all(type(a) is np.ndarray and a.dtype == np.float64 and a.flags.c_contiguous for a in arrays)
        or u.ndim != 1
        or K.shape != u.shape
        or state.shape != (len(u), 4)
        or out.shape != state.shape
    ):
        raise ValueError(
            "step_rows needs C-contiguous float64 arrays state (M, 4), u (M,), K (M,) and out (M, 4); got "
            + ", ".join(f"{type(a).__name__} {getattr(a, 'shape', '')} {getattr(a, 'dtype', '')}" for a in arrays)
        )
    _check_threads(threads, optional=True)
    if _compiled is None:
        return step(state, u, K, dt, out=out)
    if np.shares_memory(out, state):
        raise ValueError("out must not share memory with state")
    _compiled.step_runs(state, u, np.array([float(dt)]), K, None, PHASE_STEP, out, threads or 0)
    return out


def _step_numpy(
    flat: FloatArray, u_arr: FloatArray, K_arr: FloatArray, dt: float, n: Any, c: float, phase_step: float
) -> FloatArray:
    """:func:`step` in numpy on flat arrays: state ``(M, 4)``, ``u``, ``K`` ``(M,)``, substeps ``(M,)`` or None."""
    q1, q2, dq1, dq2 = flat[:, 0], flat[:, 1].copy(), flat[:, 2], flat[:, 3].copy()
    if n is None:
        n = np.atleast_1d(substeps_for(step_speed(dq1, dq2, u_arr, dt), np.abs(u_arr), dt, K_arr, phase_step))
    if c > 0:
        n = _friction_substeps(n, c, dt)
    h = dt / n
    for i in range(int(np.max(n, initial=1))):  # substep i for the states that need it
        idx = np.flatnonzero(n > i)
        hi = h[idx]
        w = dq1[idx] + (i * hi) * u_arr[idx]
        if c == 0:
            q2[idx], dq2[idx] = elbow_substep(q2[idx], dq2[idx], w, u_arr[idx], K_arr[idx], hi, np.sin, np.cos)
        else:
            q2[idx], dq2[idx] = damped_substep(q2[idx], dq2[idx], w, u_arr[idx], K_arr[idx], c, hi, np.sin, np.cos)
    out = np.empty((len(u_arr), 4))
    out[:, 0], out[:, 2] = base_step(q1, dq1, u_arr, dt)
    out[:, 1] = q2
    out[:, 3] = dq2
    return out


def step_runs(
    state: ArrayLike,
    values: ArrayLike,
    durations: ArrayLike,
    K: float,
    phase_step: float = PHASE_STEP,
    friction: float = 0.0,
) -> FloatArray:
    """:func:`step` through a sequence of constant-input runs, in one call (the planners' simulations).

    Args:
        state: ``(M, 4)`` start states [rad, rad/s].
        values: ``(M, R)`` input of each state in each run [rad/s^2].
        durations: ``(R,)`` length of each run [s] (> 0).
        K: coupling constant.
        phase_step: the substep rule's phase advance (:func:`substeps_for`).
        friction: the elbow's viscous friction ``c`` [1/s] as in :func:`step` (0: compiled when available).

    Returns:
        ``(M, 4)`` end states: ``step`` of run 0, then of run 1 from there, and so on.
    """
    s = np.ascontiguousarray(state, dtype=np.float64)
    v = np.ascontiguousarray(values, dtype=np.float64)
    d = np.ascontiguousarray(durations, dtype=np.float64).reshape(-1)
    if s.ndim != 2 or s.shape[1] != 4 or v.shape != (s.shape[0], len(d)):
        raise ValueError(f"need state (M, 4), values (M, R) and durations (R,), got {s.shape}, {v.shape}, {d.shape}")
    if not np.all(d > 0):
        raise ValueError(f"durations must be > 0, got {d}")
    c = _check_friction(friction)
    if c == 0 and _compiled is not None:
        out = np.empty(s.shape)
        _compiled.step_runs(s, v, d, np.full(len(s), float(K)), None, float(phase_step), out)
        return out
    for r in range(len(d)):
        s = step(s, v[:, r], K, float(d[r]), phase_step=phase_step, friction=c)
    return s


def step_scalar(
    q1: float, q2: float, dq1: float, dq2: float, u: float, K: float, dt: float, friction: float = 0.0
) -> tuple[float, float, float, float]:
    """:func:`step` for one state in Python floats (the single env's fast path).

    With the compiled integrator the result is bit for bit that of the same state inside any
    batch of :func:`step` (so the single env and the vector env agree exactly).

    Returns ``(q1, q2, dq1, dq2)`` after one period [rad, rad, rad/s, rad/s].
    """
    if friction == 0.0 and _compiled is not None:
        result: tuple[float, float, float, float] = _compiled.step_one(q1, q2, dq1, dq2, u, K, dt)
        return result
    c = _check_friction(friction)
    speed = max(abs(dq1) + abs(u) * dt, abs(dq2))
    n = int(substeps_for(speed, abs(u), dt, K))
    if c > 0:
        n = max(n, math.ceil(c * dt / 0.125))
    h = dt / n
    start = (q1, q2, dq1, dq2)
    try:
        for i in range(n):
            w = dq1 + (i * h) * u
            if c == 0:
                q2, dq2 = elbow_substep(q2, dq2, w, u, K, h, math.sin, math.cos)
            else:
                q2, dq2 = damped_substep(q2, dq2, w, u, K, c, h, math.sin, math.cos)
    except ValueError:  # math.sin of inf: a non-finite state, which numpy carries on as NaN
        q1, q2, dq1, dq2 = step(np.array(start), u, K, dt, friction=c).tolist()
        return q1, q2, dq1, dq2
    nq1, ndq1 = base_step(q1, dq1, u, dt)
    return nq1, q2, ndq1, dq2


if _compiled is not None:
    _compiled.set_num_threads(_default_threads())
