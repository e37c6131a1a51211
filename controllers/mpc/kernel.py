"""The bang-bang planner of :mod:`controllers.arcs`, compiled by numba, one problem per thread.

:mod:`controllers.arcs` runs Levenberg-Marquardt on the arcs' durations for a batch of problems as numpy
calls: some 0.1 s a warm re-fit and 0.55 s a fresh plan, too slow for a controller at the control rate. Here
the same method runs as compiled loops over one problem at a time (threads over problems, ``prange``), built
from the functions the numpy planner and the env call: the planning model's step
(:func:`controllers.arcs.planning_substep`), the env's elbow substep
(:func:`underactuated_env.integrator.elbow_substep`) and base step, and the wrap. The substep rule of the
env's integrator appears here once more as scalar arithmetic (as in
:func:`underactuated_env.integrator.step_scalar`); a test holds :func:`period` to that function.

Two residuals, as in :mod:`controllers.arcs`: *continuous* (switches anywhere, the elbow by RK4 with
``substeps`` steps an arc) for fresh plans, and *sampled* (each period's input the maneuver's average over
it, integrated by the env's scheme) for re-fits as the env applies them. Residual rows: the final errors
(e1, e2 wrapped, dq1, dq2), the root of the squared speed excess over ``speed_bound``, and ``weight`` times
the total duration.

numba is the ``[fast]`` extra; importing this module without it raises ImportError naming it. Compiled
code is cached on disk (numba's ``cache=True``), so only the first import on a machine compiles.
"""

from __future__ import annotations

import math

import numpy as np

try:
    import numba
    from numba import extending
except ImportError as err:  # pragma: no cover - numba is the [fast] extra
    raise ImportError(f"controllers.mpc needs numba: pip install 'underactuated-env[fast]' ({err})") from err

from controllers import arcs as _arcs
from underactuated_env import dynamics as _dynamics
from underactuated_env import integrator as _integrator
from underactuated_env.integrator import PHASE_STEP

__all__ = ["period", "polish_batch", "rollout_continuous", "rollout_sampled", "solve_batch"]

# The shared rules, compiled where jitted code calls them (the Python functions stay as they are).
for _rule in (
    _dynamics.passive_acceleration_with,
    _dynamics.wrap_angle_scalar,
    _integrator.base_step,
    _integrator.damped_rk4,
):
    extending.register_jitable(inline="always")(_rule)
_jit = numba.njit(cache=True, nogil=True)
_inline = numba.njit(cache=True, nogil=True, inline="always")
_sin = _inline(lambda x: math.sin(x))
_cos = _inline(lambda x: math.cos(x))
_planning_substep = _inline(_arcs.planning_substep)
_elbow_substep = _inline(_integrator.elbow_substep)
_damped_substep = _inline(_integrator.damped_substep)
_wrap = _dynamics.wrap_angle_scalar
_base_step = _integrator.base_step

CONTINUOUS, SAMPLED = 0, 1
"""Residual kinds."""
ROWS = 6
"""Residual rows: four final errors, the speed excess, the weighted duration."""


@_jit
def period(
    q1: float, q2: float, dq1: float, dq2: float, u: float, K: float, dt: float, friction: float
) -> tuple[float, float, float, float]:
    """One control period of the env's integrator with ``u`` [rad/s^2] held and the elbow's viscous
    ``friction`` [1/s]: the substep rule (``ceil(dt omega / PHASE_STEP)``, and ``friction h <= 0.125``), the
    elbow's substeps, the exact base."""
    speed = max(abs(dq1) + abs(u) * dt, abs(dq2))
    omega = max(1.0, K) * speed + 2.0 * math.sqrt(K * abs(u))
    phase = dt * omega / PHASE_STEP
    n = math.ceil(phase) if (phase > 1.0 and phase < 9.0e18) else 1  # a non-finite state: one substep
    if friction > 0.0:
        n = max(n, math.ceil(friction * dt / 0.125))
    h = dt / n
    for i in range(n):
        w = dq1 + (i * h) * u
        if friction > 0.0:
            q2, dq2 = _damped_substep(q2, dq2, w, u, K, friction, h, _sin, _cos)
        else:
            q2, dq2 = _elbow_substep(q2, dq2, w, u, K, h, _sin, _cos)
    nq1, ndq1 = _base_step(q1, dq1, u, dt)
    return nq1, q2, ndq1, dq2


@_jit
def rollout_continuous(
    x: np.ndarray,
    goal2: float,
    sign: float,
    d: np.ndarray,
    K: float,
    level: float,
    substeps: int,
    bound: float,
    friction: float,
) -> tuple[np.ndarray, float, float]:
    """Final errors ``(4,)``, peak speed and squared speed excess of the maneuver ``(sign, d (arcs,))`` from
    ``x (4,)`` (goal's frame) on the planning model (:func:`controllers.arcs.final_state`'s arithmetic), the
    elbow's viscous ``friction`` [1/s] in it."""
    e1, q2, w1, w2 = x[0], x[1], x[2], x[3]
    peak = max(abs(w1), abs(w2))
    excess = 0.0
    for k in range(d.shape[0]):
        u = sign * level * (1.0 if k % 2 == 0 else -1.0)
        h = d[k] / substeps
        for _ in range(substeps):
            q2, w2 = _planning_substep(q2, w1, w2, u, h, K, _sin, _cos, friction)
            e1 = e1 + h * w1 + 0.5 * u * h * h
            w1 = w1 + h * u
            peak = max(peak, max(abs(w1), abs(w2)))
            excess += max(abs(w1) - bound, 0.0) ** 2 + max(abs(w2) - bound, 0.0) ** 2
    errors = np.empty(4)
    errors[0], errors[1], errors[2], errors[3] = _wrap(e1), _wrap(q2 - goal2), w1, w2
    return errors, peak, excess


@_jit
def _period_input(sign: float, d: np.ndarray, level: float, t0: float, dt: float) -> float:
    """The maneuver's input averaged over ``[t0, t0 + dt]`` (:func:`controllers.arcs.sampled_inputs`)."""
    total, start = 0.0, 0.0
    for k in range(d.shape[0]):
        value = sign * level * (1.0 if k % 2 == 0 else -1.0)
        a = min(max(t0 - start, 0.0), d[k])
        b = min(max(t0 + dt - start, 0.0), d[k])
        total += value * (b - a)
        start += d[k]
    return total / dt


@_jit
def rollout_sampled(
    x: np.ndarray,
    goal2: float,
    sign: float,
    d: np.ndarray,
    K: float,
    level: float,
    dt: float,
    steps: int,
    bound: float,
    friction: float,
) -> tuple[np.ndarray, float, float]:
    """:func:`rollout_continuous` for the maneuver as the env applies it: ``steps`` periods of ``dt`` [s], each
    holding the maneuver's average input, on the env's integrator (:func:`period`). Only the base's speed
    enters the excess (exact from the inputs); the peak is the larger joint speed over the periods' ends (the
    base's exact; the elbow's as the env's integrator gives it, so a re-fit that takes a stiff arm's elbow
    through the limit is seen)."""
    q1, q2, w1, w2 = x[0], x[1], x[2], x[3]
    base = w1
    peak = 0.0
    excess = 0.0
    for p in range(steps):
        u = _period_input(sign, d, level, p * dt, dt)
        q1, q2, w1, w2 = period(q1, q2, w1, w2, u, K, dt, friction)
        base = base + u * dt
        peak = max(peak, abs(base), abs(w2))
        excess += max(abs(base) - bound, 0.0) ** 2
    errors = np.empty(4)
    errors[0], errors[1], errors[2], errors[3] = _wrap(q1), _wrap(q2 - goal2), w1, w2
    return errors, peak, excess


Model = tuple[float, float, int, float, float, int, float]
"""A residual's model: ``(K, level [rad/s^2], substeps an arc, speed bound [rad/s], dt [s], periods,
friction [1/s])`` (``dt`` and periods are the sampled residual's, substeps the continuous one's)."""


@_jit
def _residual(
    kind: int, x: np.ndarray, goal2: float, sign: float, d: np.ndarray, weight: float, model: Model, r: np.ndarray
) -> tuple[np.ndarray, float]:
    """Fill ``r (ROWS,)``; return the final errors ``(4,)`` and the peak speed."""
    K, level, substeps, bound, dt, steps, friction = model
    if kind == CONTINUOUS:
        errors, peak, excess = rollout_continuous(x, goal2, sign, d, K, level, substeps, bound, friction)
    else:
        errors, peak, excess = rollout_sampled(x, goal2, sign, d, K, level, dt, steps, bound, friction)
    for i in range(4):
        r[i] = errors[i]
    r[4] = math.sqrt(excess + 1e-30)
    r[5] = weight * d.sum()
    return errors, peak


@_jit
def _levenberg_marquardt(
    kind: int,
    x: np.ndarray,
    goal2: float,
    sign: float,
    d: np.ndarray,
    iterations: int,
    polish: int,
    time_weight: float,
    model: Model,
) -> tuple[float, float]:
    """Damped Gauss-Newton on one problem's durations ``d`` (in place; kept >= 0), forward-difference Jacobian;
    ``iterations`` with the duration's weight, then ``polish`` without. Returns (largest final error, peak)."""
    m = d.shape[0]
    lam, eps = 1e-3, 1e-6
    r = np.empty(ROWS)
    r_new = np.empty(ROWS)
    r_shift = np.empty(ROWS)
    J = np.empty((ROWS, m))
    trial = np.empty(m)
    errors = np.zeros(4)
    peak, norm = math.inf, math.inf
    for it in range(iterations + polish):
        weight = time_weight if it < iterations else 0.0
        if it == 0 or it == iterations:
            errors, peak = _residual(kind, x, goal2, sign, d, weight, model, r)
            norm = (r * r).sum()
        for k in range(m):
            trial[:] = d
            trial[k] += eps
            _residual(kind, x, goal2, sign, trial, weight, model, r_shift)
            J[:, k] = (r_shift - r) / eps
        JTJ = J.T @ J
        g = J.T @ r
        floor = 1e-10 * (1.0 + abs(np.trace(JTJ)))
        A = JTJ + (lam + floor) * np.eye(m)
        if not (np.isfinite(A).all() and np.isfinite(g).all()):  # a rollout that blew up: no step from it
            A, g = np.eye(m), np.zeros(m)
        step = -np.linalg.solve(A, g)
        for k in range(m):
            trial[k] = max(d[k] + min(max(step[k], -0.3), 0.3), 0.0)
        errors_new, peak_new = _residual(kind, x, goal2, sign, trial, weight, model, r_new)
        norm_new = (r_new * r_new).sum()
        if norm_new < norm:
            d[:] = trial
            r[:] = r_new
            errors, peak, norm = errors_new, peak_new, norm_new
            lam = max(lam * 0.3, 1e-9)
        else:
            lam = min(lam * 10.0, 1e6)
    return np.abs(errors).max(), peak


@numba.njit(cache=True, nogil=True, parallel=True)
def solve_batch(
    states: np.ndarray,
    goal2: np.ndarray,
    signs: np.ndarray,
    d: np.ndarray,
    iterations: int,
    polish: int,
    time_weight: float,
    K: float,
    level: float,
    substeps: int,
    bound: float,
    friction: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Fit every row of ``d (R, arcs)`` in place from ``states (R, 4)``, ``goal2 (R,)``, ``signs (R,)`` in
    continuous time, the elbow's viscous ``friction`` [1/s] in the model; rows run in parallel. Returns the
    largest final error ``(R,)`` and peak speed ``(R,)``."""
    n = d.shape[0]
    err, peak = np.empty(n), np.empty(n)
    model = (K, level, substeps, bound, 0.0, 0, friction)
    for i in numba.prange(n):
        err[i], peak[i] = _levenberg_marquardt(
            CONTINUOUS, states[i], goal2[i], signs[i], d[i], iterations, polish, time_weight, model
        )
    return err, peak


@_jit
def polish_batch(
    states: np.ndarray,
    goal2: np.ndarray,
    signs: np.ndarray,
    d: np.ndarray,
    iterations: int,
    K: float,
    level: float,
    bound: float,
    dt: float,
    friction: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Weight-free re-fits of the maneuvers ``d (R, arcs)`` (in place) as the env applies them, over each
    maneuver's length plus two periods, the elbow's viscous ``friction`` [1/s] in the model. Returns the
    largest final error ``(R,)`` and peak speed ``(R,)``."""
    n = d.shape[0]
    err, peak = np.empty(n), np.empty(n)
    for i in range(n):
        model = (K, level, 1, bound, dt, math.ceil(d[i].sum() / dt) + 2, friction)
        err[i], peak[i] = _levenberg_marquardt(SAMPLED, states[i], goal2[i], signs[i], d[i], 0, iterations, 0.0, model)
    return err, peak


_warm = False


def warm_up() -> None:
    """Compile (or load from the cache) every entry point on a tiny problem, once per process, so a
    controller's first step does not pay it."""
    global _warm
    if _warm:
        return
    x = np.array([[0.3, 0.5, 0.0, 0.0]])
    g, s, d = np.zeros(1), np.ones(1), np.full((1, 6), 0.2)
    solve_batch(x, g, s, d.copy(), 1, 1, 1e-3, 1.0, 9.8, 2, 8.5, 0.0)
    polish_batch(x, g, s, d.copy(), 1, 1.0, 9.8, 8.5, 0.025, 0.0)
    polish_batch(x, g, s, d.copy(), 1, 1.0, 9.8, 8.5, 0.025, 0.5)
    _warm = True
