"""Nilpotent approximation of the reduced 2R model and the cyclic inputs built on it.

Paper: De Luca, Mattone and Oriolo (1996), Sects. 3 and 4.1-4.2. Everything here is
written in the paper's coordinates where the paper uses them (``Q = (dq1, q1, dq2, q2)``,
privileged coordinates ``z = (z1, z2, z3, z4)``) and converted to the project's state order
``(q1, q2, dq1, dq2)`` at the boundary.

Contents:

* :func:`vector_fields`, :func:`lie_brackets`, :func:`accessibility_matrix`: the drift
  ``f``, input field ``g`` and the brackets ``[f, g]``, ``[g, [f, g]]``,
  ``[f, [g, [f, g]]]`` in closed form (Sect. 4), and :func:`linearization` at an
  equilibrium, whose controllability matrix has rank 2 only.
* :class:`NilpotentApproximation`: the fields ``f^``, ``g^`` of Sect. 4.1 at a point
  ``Q^I`` with ``dq1^I = 0``, the change of coordinates (6), and exact integration of the
  approximating system under piecewise-constant inputs.
* :class:`CycleProfile`: the cyclic piecewise-constant input of Fig. 2 (eight equal
  segments with signs ``+ - - + - + + -``, so ``int u = int int u = int int int u = 0``)
  and a four-segment profile ``+ - - +`` whose ``int z3`` is not zero (the ``dq2^2`` term
  of eq. 8).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env import dynamics

__all__ = [
    "EIGHT_SEGMENT_SIGNS",
    "FOUR_SEGMENT_SIGNS",
    "CycleProfile",
    "NilpotentApproximation",
    "accessibility_matrix",
    "delta_dq2_eq9",
    "lie_brackets",
    "linearization",
    "vector_fields",
]

EIGHT_SEGMENT_SIGNS: tuple[int, ...] = (1, -1, -1, 1, -1, 1, 1, -1)
"""Signs of the eight equal segments of the Fig. 2 profile (Thue-Morse order): the first three
moments of ``u`` vanish, so ``dq1`` and ``q1`` return and ``int z3 dt = 0``."""
FOUR_SEGMENT_SIGNS: tuple[int, ...] = (1, -1, -1, 1)
"""Signs of a four-segment cycle: ``dq1`` and ``q1`` return but ``int z3 dt = -A T^3 / 32``."""

FloatArray = NDArray[np.float64]


# --------------------------------------------------------------------------- Lie algebra


def vector_fields(state: ArrayLike, K: float) -> tuple[FloatArray, FloatArray]:
    """Drift ``f`` and input field ``g`` ``(..., 4)`` of ``x' = f(x) + g(x) u``, project order."""
    s = np.asarray(state, dtype=np.float64)
    f = dynamics.reduced_rhs(s, 0.0, K)
    g = dynamics.reduced_rhs(s, 1.0, K) - f
    return f, g


def lie_brackets(state: ArrayLike, K: float) -> dict[str, FloatArray]:
    """``g``, ``[f,g]``, ``[g,[f,g]]``, ``[f,[g,[f,g]]]`` ``(..., 4)`` in closed form, project order.

    Convention ``[a, b] = (Db) a - (Da) b``. With ``beta = 1 + K cos q2``:

    * ``[f,g] = (-1, beta, 0, K sin q2 (dq2 + 2 dq1))``
    * ``[g,[f,g]] = (0, 0, 0, -K^2 sin 2q2)``
    * ``[f,[g,[f,g]]] = (0, K^2 sin 2q2, 0, -2 K^2 cos 2q2 dq2)``
    """
    s = np.asarray(state, dtype=np.float64)
    q2, dq1, dq2 = s[..., 1], s[..., 2], s[..., 3]
    zero, one = np.zeros_like(q2), np.ones_like(q2)
    beta = 1.0 + K * np.cos(q2)
    s2, sin2, cos2 = np.sin(q2), np.sin(2.0 * q2), np.cos(2.0 * q2)
    return {
        "g": np.stack([zero, zero, one, -beta], axis=-1),
        "[f,g]": np.stack([-one, beta, zero, K * s2 * (dq2 + 2.0 * dq1)], axis=-1),
        "[g,[f,g]]": np.stack([zero, zero, zero, -(K**2) * sin2], axis=-1),
        "[f,[g,[f,g]]]": np.stack([zero, K**2 * sin2, zero, -2.0 * K**2 * cos2 * dq2], axis=-1),
    }


def accessibility_matrix(state: ArrayLike, K: float) -> FloatArray:
    """``(..., 4, 4)`` with columns ``g, [f,g], [g,[f,g]], [f,[g,[f,g]]]``.

    Its determinant is ``K^4 sin^2(2 q2)`` (up to sign): full rank off ``q2 = k pi/2``.
    """
    b = lie_brackets(state, K)
    return np.stack([b["g"], b["[f,g]"], b["[g,[f,g]]"], b["[f,[g,[f,g]]]"]], axis=-1)


def linearization(state: ArrayLike, K: float) -> tuple[FloatArray, FloatArray]:
    """Jacobians ``A (4, 4)`` and ``B (4,)`` of ``f + g u`` at ``state`` with ``u = 0``, project order."""
    _, q2, dq1, _ = np.asarray(state, dtype=np.float64)
    A = np.zeros((4, 4))
    A[0, 2] = 1.0
    A[1, 3] = 1.0
    A[3, 1] = -K * math.cos(q2) * dq1**2
    A[3, 2] = -2.0 * K * math.sin(q2) * dq1
    B = np.array([0.0, 0.0, 1.0, -(1.0 + K * math.cos(q2))])
    return A, B


# --------------------------------------------------------------------------- cyclic inputs


@dataclass(frozen=True)
class CycleProfile:
    """A piecewise-constant cyclic input: equal segments of ``amplitude * sign`` [rad/s^2].

    ``duration`` is T2 [s]; each of the ``len(signs)`` segments lasts ``duration / len(signs)``.
    """

    amplitude: float
    duration: float
    signs: tuple[int, ...] = EIGHT_SEGMENT_SIGNS

    def segments(self) -> list[tuple[float, float]]:
        """``[(segment duration [s], u [rad/s^2]), ...]`` in order."""
        h = self.duration / len(self.signs)
        return [(h, self.amplitude * s) for s in self.signs]

    def inputs(self, dt: float) -> FloatArray:
        """The profile sampled for a zero-order hold of period ``dt`` [s]: ``(n_steps,)`` u values.

        Raises:
            ValueError: if a segment is not a whole number of periods ``dt``.
        """
        h = self.duration / len(self.signs)
        m = round(h / dt)
        if m < 1 or abs(m * dt - h) > 1e-9 * max(1.0, h):
            raise ValueError(f"segment length {h} s is not a multiple of dt = {dt} s")
        return np.repeat(self.amplitude * np.asarray(self.signs, dtype=np.float64), m)

    def moments(self) -> tuple[float, float, float]:
        """``(int_0^T z2^2 dt, int_0^T z3 dt, int_0^T u t^2 dt)`` with ``z2 = dq1``, ``z3 = -(q1 - q1^I)``."""
        z2 = z3 = 0.0
        i_z2sq = i_z3 = i_ut2 = 0.0
        t = 0.0
        for h, u in self.segments():
            # z2 = z2 + u tau, z3 = z3 - z2 tau - u tau^2/2 on the segment: integrate exactly.
            i_z2sq += z2 * z2 * h + z2 * u * h * h + u * u * h**3 / 3.0
            i_z3 += z3 * h - z2 * h * h / 2.0 - u * h**3 / 6.0
            i_ut2 += u * ((t + h) ** 3 - t**3) / 3.0
            z3 = z3 - z2 * h - u * h * h / 2.0
            z2 = z2 + u * h
            t += h
        return i_z2sq, i_z3, i_ut2


def delta_dq2_eq9(K: float, q2I: float, amplitude: float, duration: float) -> float:
    """Eq. (9): ``dq2^H - dq2^I = T2^3 K^2 sin(q2^I) cos(q2^I) A^2 / 192`` for the eight-segment cycle."""
    return duration**3 * K**2 * math.sin(q2I) * math.cos(q2I) * amplitude**2 / 192.0


def amplitude_eq9(K: float, q2I: float, delta: float, duration: float) -> float | None:
    """Eq. (9) solved for ``A`` [rad/s^2]: the amplitude that changes dq2 by ``delta`` [rad/s] in one cycle.

    None where eq. (9) has the other sign (``sin 2 q2^I delta <= 0``) or vanishes (a singular line).
    """
    s2c2 = math.sin(q2I) * math.cos(q2I)
    if s2c2 * delta <= 0 or abs(s2c2) < 1e-12:
        return None
    return math.sqrt(192.0 * delta / (duration**3 * K**2 * s2c2))


def braking_eq9(K: float, sin_2q2: Any, amplitude: float, duration: float) -> Any:
    """``|dq2^H - dq2^I|`` of eq. (9) [rad/s], ``T2^3 K^2 |sin 2 q2^I| A^2 / 384``; ``sin_2q2`` float or array."""
    return abs(sin_2q2) * K**2 * duration**3 * amplitude**2 / 384.0


# --------------------------------------------------------------------------- approximation

_GAUSS_NODES = np.array([-math.sqrt(0.6), 0.0, math.sqrt(0.6)])
_GAUSS_WEIGHTS = np.array([5.0, 8.0, 5.0]) / 9.0


@dataclass(frozen=True)
class NilpotentApproximation:
    """The nilpotent approximation of Sect. 4.1 at ``Q^I = (0, q1^I, dq2^I, q2^I)``.

    Defined off the singular lines (``sin q2^I != 0`` and ``cos q2^I != 0``). ``z1`` is time,
    ``z2 = dq1``, ``z3 = q1^I - q1``; ``z4`` carries the change of ``dq2``.
    """

    K: float
    q2I: float
    dq2I: float
    q1I: float = 0.0

    def __post_init__(self) -> None:
        if abs(math.sin(self.q2I)) < 1e-12 or abs(math.cos(self.q2I)) < 1e-12:
            raise ValueError(f"the nilpotent approximation is not defined on q2 = k pi/2 (q2I = {self.q2I})")

    @property
    def beta(self) -> float:
        return 1.0 + self.K * math.cos(self.q2I)

    @property
    def gamma(self) -> float:
        return self.K * math.sin(self.q2I) * self.dq2I

    @property
    def delta(self) -> float:
        return self.K**2 * math.sin(2.0 * self.q2I)

    def f_hat(self, z: ArrayLike) -> FloatArray:
        """``f^(z) = (1, 0, -z2, z2^2 / (2 K c2^I))`` ``(..., 4)``."""
        z = np.asarray(z, dtype=np.float64)
        c = math.cos(self.q2I)
        return np.stack(
            [np.ones_like(z[..., 0]), np.zeros_like(z[..., 0]), -z[..., 1], z[..., 1] ** 2 / (2 * self.K * c)], -1
        )

    def g_hat(self, z: ArrayLike) -> FloatArray:
        """``g^(z) = (0, 1, 0, -(dq2^I)^2 z1^2 / (4 K s2^I) - beta z3 / (2 K c2^I))`` ``(..., 4)``."""
        z = np.asarray(z, dtype=np.float64)
        s, c = math.sin(self.q2I), math.cos(self.q2I)
        last = -(self.dq2I**2) * z[..., 0] ** 2 / (4 * self.K * s) - self.beta * z[..., 2] / (2 * self.K * c)
        zero = np.zeros_like(z[..., 0])
        return np.stack([zero, zero + 1.0, zero, last], -1)

    def to_state(self, z: ArrayLike) -> FloatArray:
        """Change of coordinates (6), ``z (..., 4)`` -> project state ``(q1, q2, dq1, dq2)`` ``(..., 4)``."""
        z = np.asarray(z, dtype=np.float64)
        z1, z2, z3, z4 = z[..., 0], z[..., 1], z[..., 2], z[..., 3]
        dq1 = z2
        q1 = self.q1I - z3
        dq2 = self.dq2I - self.beta * z2 + self.gamma * z3 - self.delta * z4 + self.gamma * z1 * z2
        q2 = self.q2I + self.dq2I * z1 + self.beta * z3
        return np.stack([q1, q2, dq1, dq2], axis=-1)

    def integrate(self, segments: list[tuple[float, float]]) -> FloatArray:
        """``z(T) (4,)`` from ``z = 0`` under piecewise-constant ``[(duration [s], u), ...]``, exactly.

        Within a segment ``z1, z2, z3`` are polynomials in time and ``dz4/dt`` one of degree 2,
        which three-point Gauss-Legendre quadrature integrates exactly.
        """
        z = np.zeros(4)
        for h, u in segments:
            taus = 0.5 * h * (_GAUSS_NODES + 1.0)
            zs = np.stack([z[0] + taus, z[1] + u * taus, z[2] - z[1] * taus - 0.5 * u * taus**2, np.zeros(3)], axis=-1)
            rate = self.f_hat(zs)[:, 3] + self.g_hat(zs)[:, 3] * u
            z = np.array(
                [z[0] + h, z[1] + u * h, z[2] - z[1] * h - 0.5 * u * h * h, z[3] + 0.5 * h * (_GAUSS_WEIGHTS @ rate)]
            )
        return z

    def predict_cycle(self, profile: CycleProfile) -> FloatArray:
        """Predicted state ``(q1, q2, dq1, dq2)`` at the end of one cycle from ``Q^I``."""
        return self.to_state(self.integrate(profile.segments()))
