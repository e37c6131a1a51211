"""Bang-bang maneuvers by batched shooting on the arcs' durations: short maneuvers in milliseconds.

A maneuver is ``arcs`` arcs of constant base acceleration ``+-level`` with alternating signs, the
first of sign ``sign``, lasting ``durations (arcs,)`` [s] (an arc may be empty). From a start in the
goal's frame (``state (4,): e1, q2, dq1, dq2`` [rad, rad, rad/s, rad/s], the base's angle measured
from its goal) it must end at ``e1 = 0`` and ``q2 = goal2`` (modulo whole turns) at rest, with both
joint speeds below ``speed_bound`` throughout.

:func:`solve` finds such maneuvers for a batch of problems at once: Levenberg-Marquardt on the
durations from several random starts per problem, with both first signs, and keeps the shortest
converged one. Its residual is the final error, a penalty on speed above ``speed_bound`` and a small
weight times the duration, so that the solutions it finds are short; a last few iterations without
that weight polish the landing to ``tolerance``. It is a local method: it finds *short* maneuvers,
upper bounds on the minimum time, not certified optima (:mod:`controllers.optimal.min_time`, on
CasADi/IPOPT, is the reference solver: about 10 s a maneuver against about 0.1 s here, in batches).
Which local solution is kept depends on the random starts: two seeds agree on the first input of
the maneuver from only part of the states of the expert's episodes (measured by ``training.label_consistency``,
now on the research log).

:func:`polish` re-fits given maneuvers, in continuous time or as the env applies them
(:func:`sampled_inputs`: each period's input is the maneuver's average over it, integrated by the
env's own integrator), which is how :class:`controllers.arc_expert.ArcExpert` lands to 1e-8.

The base's motion is exact (``ddq1`` is the input); the elbow's equation
(:func:`underactuated_env.dynamics.passive_acceleration_with`) is integrated by RK4 with
``substeps`` steps per arc, with the base's speed evaluated exactly inside each step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env import integrator
from underactuated_env.dynamics import passive_acceleration_with, wrap_angle

FloatArray = NDArray[np.float64]

__all__ = [
    "ArcConfig",
    "Arcs",
    "Fit",
    "advance",
    "final_state",
    "first_input",
    "planning_substep",
    "polish",
    "sampled_inputs",
    "solve",
]


@dataclass(frozen=True)
class ArcConfig:
    """Settings of :func:`solve`, chosen by trial on random-goal problems, not tuned: with four arcs many
    problems had no maneuver within the speed bound; six arcs and the speed penalty find one for most."""

    arcs: int = 6
    level: float = 9.8
    """Magnitude of the base acceleration on every arc [rad/s^2] (the env's ``u_max`` less 2%)."""
    speed_bound: float = 8.5
    """Joint speeds above this [rad/s] are penalized; a maneuver whose peak exceeds ``speed_limit`` is refused."""
    speed_limit: float = 9.5
    substeps: int = 10
    restarts: int = 24
    """Random starts per problem (half with each first sign)."""
    iterations: int = 40
    polish: int = 8
    """Final iterations without the duration's weight."""
    time_weight: float = 1e-3
    tolerance: float = 1e-8
    """Largest final error [rad, rad/s] of a converged maneuver."""
    max_initial: float = 1.2
    """Random starts draw each duration uniformly in [0.05, max_initial] s."""


@dataclass(frozen=True)
class Arcs:
    """Solutions of :func:`solve`, one row per problem: ``sign (B,)``, ``durations (B, arcs)``, ``ok (B,)``."""

    sign: FloatArray
    durations: FloatArray
    ok: NDArray[np.bool_]
    error: FloatArray
    """Final error of the kept maneuver (largest of e1, e2, dq1, dq2), or inf where none was found."""

    @property
    def T(self) -> FloatArray:
        """Total duration ``(B,)`` [s]; inf where no maneuver was found."""
        return np.where(self.ok, self.durations.sum(-1), np.inf)


def planning_substep(
    q2: Any, w1: Any, w2: Any, u: Any, h: Any, K: Any, sin: Any, cos: Any, friction: Any = 0.0
) -> tuple[Any, Any]:
    """One RK4 step of ``h`` [s] of the planning model's elbow ``(q2, w2)`` under the constant base input ``u``
    [rad/s^2], the base's speed ``w1`` at its start (exact inside the step), with the elbow's viscous
    ``friction`` [1/s] (``ddq2 -= friction dq2``; 0 adds nothing). Generic in its number type (numpy arrays
    here, floats in the compiled planner :mod:`controllers.mpc.kernel`)."""
    half = w1 + 0.5 * h * u
    end = w1 + h * u
    a1 = passive_acceleration_with(q2, w1, u, K, sin, cos) - friction * w2
    p2, v2 = q2 + 0.5 * h * w2, w2 + 0.5 * h * a1
    a2 = passive_acceleration_with(p2, half, u, K, sin, cos) - friction * v2
    p3, v3 = q2 + 0.5 * h * v2, w2 + 0.5 * h * a2
    a3 = passive_acceleration_with(p3, half, u, K, sin, cos) - friction * v3
    p4, v4 = q2 + h * v3, w2 + h * a3
    a4 = passive_acceleration_with(p4, end, u, K, sin, cos) - friction * v4
    return q2 + (h / 6.0) * (w2 + 2.0 * v2 + 2.0 * v3 + v4), w2 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4)


def _rollout(
    state: FloatArray, goal2: FloatArray, sign: FloatArray, durations: FloatArray, K: float, cfg: ArcConfig
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Final errors ``(B, 4)``, peak speed ``(B,)`` and the squared speed excess summed over substeps."""
    e1, q2, w1, w2 = (state[:, i].copy() for i in range(4))
    peak = np.maximum(np.abs(w1), np.abs(w2))
    excess = np.zeros(len(e1))
    n = cfg.substeps
    for k in range(durations.shape[1]):
        u = sign * cfg.level * (1.0 if k % 2 == 0 else -1.0)
        h = durations[:, k] / n
        for _ in range(n):
            q2, w2 = planning_substep(q2, w1, w2, u, h, K, np.sin, np.cos)
            e1 = e1 + h * w1 + 0.5 * u * h * h
            w1 = w1 + h * u
            peak = np.maximum(peak, np.maximum(np.abs(w1), np.abs(w2)))
            excess += (
                np.maximum(np.abs(w1) - cfg.speed_bound, 0.0) ** 2 + np.maximum(np.abs(w2) - cfg.speed_bound, 0.0) ** 2
            )
    errors = np.stack([wrap_angle(e1), wrap_angle(q2 - goal2), w1, w2], axis=-1)
    return errors, peak, excess


def final_state(
    state: ArrayLike, goal2: ArrayLike, sign: ArrayLike, durations: ArrayLike, K: float, cfg: ArcConfig | None = None
) -> FloatArray:
    """Final errors ``(B, 4)`` (e1, e2 wrapped, dq1, dq2) of maneuvers ``(sign, durations)`` from ``state (B, 4)``.

    In continuous time, on the planning model (RK4, ``cfg.substeps`` steps an arc)."""
    cfg = cfg or ArcConfig()
    s = np.atleast_2d(np.asarray(state, dtype=np.float64))
    d = np.atleast_2d(np.asarray(durations, dtype=np.float64))
    g = np.broadcast_to(np.asarray(goal2, dtype=np.float64), (len(s),))
    sg = np.broadcast_to(np.asarray(sign, dtype=np.float64), (len(s),))
    return _rollout(s, g, sg, d, K, cfg)[0]


Residual = Callable[[FloatArray, float, int], tuple[FloatArray, FloatArray, FloatArray]]
"""``(durations (reps * B, m), weight, reps) -> (residual rows, errors (., 4), peak (.,))`` of a batch of problems."""


def _continuous(state: FloatArray, goal2: FloatArray, sign: FloatArray, K: float, cfg: ArcConfig) -> Residual:
    """The residual of maneuvers in continuous time (the arcs' switches anywhere)."""

    def residual(d: FloatArray, weight: float, reps: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        s, g, sg = np.tile(state, (reps, 1)), np.tile(goal2, reps), np.tile(sign, reps)
        errors, peak, excess = _rollout(s, g, sg, d, K, cfg)
        rows = [errors, np.sqrt(excess + 1e-30)[:, None], (weight * d.sum(-1))[:, None]]
        return np.concatenate(rows, axis=-1), errors, peak

    return residual


def sampled_inputs(sign: FloatArray, durations: FloatArray, level: float, dt: float, steps: int) -> FloatArray:
    """Each row's input ``(B, steps)`` [rad/s^2] averaged over each period of ``dt``: what a zero-order hold applies.

    The integral of the bang-bang input is piecewise linear in time, so each period's average is a
    difference of it at the period's ends. After the maneuver the input is 0.
    """
    m = durations.shape[1]
    values = sign[:, None] * level * np.where(np.arange(m) % 2 == 0, 1.0, -1.0)[None]
    start = np.cumsum(durations, -1) - durations
    t = np.arange(steps + 1) * dt
    inside = np.clip(t[None, :, None] - start[:, None, :], 0.0, None)
    integral = (values[:, None, :] * np.minimum(inside, durations[:, None, :])).sum(-1)
    return np.diff(integral, axis=-1) / dt


def _sampled(
    state: FloatArray, goal2: FloatArray, sign: FloatArray, K: float, dt: float, steps: int, cfg: ArcConfig
) -> Residual:
    """The residual of maneuvers as the env applies them: :func:`sampled_inputs` over ``steps`` periods,
    integrated by the env's own integrator (one :func:`underactuated_env.integrator.step_runs` call).

    Only the base's speed enters the speed penalty here (it is exact from the inputs); the elbow's was
    bounded when the maneuver was planned.
    """
    runs = np.full(steps, dt)

    def residual(d: FloatArray, weight: float, reps: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        x, g, sg = np.tile(state, (reps, 1)), np.tile(goal2, reps), np.tile(sign, reps)
        u = sampled_inputs(sg, d, cfg.level, dt, steps)
        x = integrator.step_runs(x, u, runs, K)
        base = np.abs(np.tile(state[:, 2], reps)[:, None] + np.cumsum(u, -1) * dt)
        peak = np.maximum(base.max(-1), np.abs(x[:, 3]))
        excess = (np.maximum(base - cfg.speed_bound, 0.0) ** 2).sum(-1)
        errors = np.stack([wrap_angle(x[:, 0]), wrap_angle(x[:, 1] - g), x[:, 2], x[:, 3]], axis=-1)
        rows = [errors, np.sqrt(excess + 1e-30)[:, None], (weight * d.sum(-1))[:, None]]
        return np.concatenate(rows, axis=-1), errors, peak

    return residual


def _levenberg_marquardt(
    residual: Residual, d: FloatArray, iterations: int, polish: int, time_weight: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Damped Gauss-Newton on every row at once (forward-difference Jacobians); durations kept >= 0.

    ``iterations`` with the duration's weight ``time_weight``, then ``polish`` without it.
    """
    b, m = d.shape
    lam = np.full(b, 1e-3)
    eps = 1e-6
    eye = np.eye(m)[None]
    for it in range(iterations + polish):
        weight = time_weight if it < iterations else 0.0
        if it in (0, iterations):
            r, errors, peak = residual(d, weight, 1)
            norm = (r * r).sum(-1)
        shifted = d[None] + eps * np.eye(m)[:, None, :]  # (m, b, m): copy k has duration k moved
        r_shift = residual(shifted.reshape(-1, m), weight, m)[0].reshape(m, b, -1)
        J = ((r_shift - r[None]) / eps).transpose(1, 2, 0)
        JT = J.transpose(0, 2, 1)
        with np.errstate(all="ignore"):
            JTJ, g = JT @ J, JT @ r[..., None]
            floor = 1e-10 * (1.0 + np.abs(np.trace(JTJ, axis1=1, axis2=2)))  # keeps A invertible in floating point
            A = JTJ + (lam + floor)[:, None, None] * eye
        bad = ~(np.isfinite(A).all((1, 2)) & np.isfinite(g).all((1, 2)))  # a rollout that blew up: no step from it
        A[bad], g[bad] = eye[0], 0.0
        step = -np.linalg.solve(A, g)[..., 0]
        trial = np.maximum(d + np.clip(step, -0.3, 0.3), 0.0)
        r_new, errors_new, peak_new = residual(trial, weight, 1)
        norm_new = (r_new * r_new).sum(-1)
        better = norm_new < norm
        d = np.where(better[:, None], trial, d)
        r = np.where(better[:, None], r_new, r)
        errors = np.where(better[:, None], errors_new, errors)
        peak = np.where(better, peak_new, peak)
        norm = np.where(better, norm_new, norm)
        lam = np.clip(np.where(better, lam * 0.3, lam * 10.0), 1e-9, 1e6)
    return d, np.abs(errors).max(-1), peak


Fit = Callable[[FloatArray, FloatArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray, FloatArray]]
"""``(states (R, 4), goal2 (R,), signs (R,), durations (R, arcs)) -> (durations, largest final error (R,), peak
speed (R,))``: the continuous-time fit of every row (numpy's :func:`_levenberg_marquardt` by default, the
compiled one in :mod:`controllers.mpc.kernel`)."""


def solve(
    state: FloatArray,
    goal2: FloatArray,
    K: float,
    cfg: ArcConfig | None = None,
    seed: int = 0,
    fit: Fit | None = None,
) -> Arcs:
    """Short bang-bang maneuvers from ``state (B, 4)`` (goal's frame) to elbow goals ``goal2 (B,)``.

    ``cfg.restarts`` random starts per problem, the same for every row; the shortest maneuver that lands
    within ``cfg.tolerance`` with a peak speed below ``cfg.speed_limit`` is kept. Deterministic for a given
    ``seed``, and a row's maneuver does not depend on the other rows of the batch (a stateless labeller's
    label is a function of its state alone). ``fit`` replaces the numpy fit of the starts (:data:`Fit`).
    """
    cfg = cfg or ArcConfig()
    s = np.asarray(state, dtype=np.float64).reshape(-1, 4)
    g = np.asarray(goal2, dtype=np.float64).reshape(-1)
    if len(g) != len(s):
        raise ValueError(f"goal2 must have one entry per state ({len(s)}), got {len(g)}")
    if not (np.isfinite(s).all() and np.isfinite(g).all()):
        raise ValueError("state and goal2 must be finite")
    b, r = len(s), cfg.restarts
    rng = np.random.default_rng(seed)
    signs = np.tile(np.where(np.arange(r) % 2 == 0, 1.0, -1.0), b)
    d0 = np.tile(rng.uniform(0.05, cfg.max_initial, (r, cfg.arcs)), (b, 1))
    if fit is None:
        residual = _continuous(np.repeat(s, r, 0), np.repeat(g, r), signs, K, cfg)
        d, err, peak = _levenberg_marquardt(residual, d0, cfg.iterations, cfg.polish, cfg.time_weight)
    else:
        d, err, peak = fit(np.repeat(s, r, 0), np.repeat(g, r), signs, d0)
    ok = (err < cfg.tolerance) & (peak < cfg.speed_limit)
    T = np.where(ok, d.sum(-1), np.inf).reshape(b, r)
    best = T.argmin(1)
    rows = np.arange(b) * r + best
    return Arcs(sign=signs[rows], durations=d[rows], ok=ok[rows], error=np.where(ok[rows], err[rows], np.inf))


def first_input(sign: FloatArray, durations: FloatArray, level: float, dt: float) -> FloatArray:
    """The input ``(B,)`` [rad/s^2] averaged over each row's first period (:func:`sampled_inputs`)."""
    return sampled_inputs(sign, durations, level, dt, 1)[:, 0]


def advance(sign: FloatArray, durations: FloatArray, dt: float) -> tuple[FloatArray, FloatArray]:
    """The rest of each maneuver after ``dt``: arcs used up are dropped (the signs shift), empty ones appended."""
    d = durations.copy()
    s = sign.copy()
    left = np.full(len(s), dt)
    for _ in range(d.shape[1]):
        used = np.minimum(d[:, 0], left)
        d[:, 0] -= used
        left -= used
        gone = (d[:, 0] <= 0.0) & (d[:, 1:].sum(-1) > 0.0)
        d = np.where(gone[:, None], np.concatenate([d[:, 1:], np.zeros((len(s), 1))], axis=-1), d)
        s = np.where(gone, -s, s)
    return s, d


def polish(
    state: FloatArray,
    goal2: FloatArray,
    sign: FloatArray,
    durations: FloatArray,
    K: float,
    cfg: ArcConfig,
    iterations: int,
    dt: float | None = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """A few weight-free iterations from given maneuvers: ``(durations, largest final error, peak speed)``.

    With ``dt`` the maneuvers are fitted as the env applies them (:func:`_sampled`, over the plan's
    length plus two periods), else in continuous time.
    """
    if dt is None:
        residual = _continuous(state, goal2, sign, K, cfg)
    else:
        steps = int(np.ceil(durations.sum(-1).max() / dt)) + 2
        residual = _sampled(state, goal2, sign, K, dt, steps, cfg)
    return _levenberg_marquardt(residual, durations, 0, iterations, 0.0)
