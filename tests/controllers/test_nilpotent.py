"""The nilpotent approximation, the cyclic profiles and the Lie-algebraic facts of Sect. 4."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.nilpotent import (
    EIGHT_SEGMENT_SIGNS,
    FOUR_SEGMENT_SIGNS,
    CycleProfile,
    NilpotentApproximation,
    accessibility_matrix,
    delta_dq2_eq9,
    lie_brackets,
    linearization,
    vector_fields,
)
from underactuated_env import dynamics, integrator

K = 0.5


def _true_cycle(q2I: float, dq2I: float, profile: CycleProfile, substeps: int = 16) -> np.ndarray:
    dt = profile.duration / len(profile.signs) / substeps
    s = np.array([0.0, q2I, 0.0, dq2I])
    for u in profile.inputs(dt):
        s = integrator.step(s, u, K, dt)
    return s


def _numeric_bracket(a, b, x: np.ndarray, eps: float = 1e-6) -> np.ndarray:  # type: ignore[no-untyped-def]
    """[a, b](x) = Db a - Da b with central-difference Jacobians (independent of the closed forms)."""
    n = len(x)
    Da, Db = np.zeros((n, n)), np.zeros((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = eps
        Da[:, j] = (a(x + e) - a(x - e)) / (2 * eps)
        Db[:, j] = (b(x + e) - b(x - e)) / (2 * eps)
    return Db @ a(x) - Da @ b(x)


def test_profiles_have_vanishing_moments() -> None:
    """u, its first integral (dq1) and second (q1) return to zero; eight segments also give int z3 = 0."""
    for signs in (EIGHT_SEGMENT_SIGNS, FOUR_SEGMENT_SIGNS):
        u = np.asarray(signs, dtype=float)
        t = np.arange(len(u)) + 0.5
        assert u.sum() == 0 and (u * t).sum() == 0
    u = np.asarray(EIGHT_SEGMENT_SIGNS, dtype=float)
    t = np.arange(8) + 0.5
    assert (u * (t**2 + 1.0 / 12.0)).sum() == pytest.approx(0.0, abs=1e-13)  # third integral
    i_z2sq, i_z3, _ = CycleProfile(2.0, 1.5).moments()
    assert i_z3 == pytest.approx(0.0, abs=1e-15)
    assert i_z2sq == pytest.approx(1.5**3 * 2.0**2 / 192.0, rel=1e-14)
    _, i_z3_four, _ = CycleProfile(2.0, 1.5, FOUR_SEGMENT_SIGNS).moments()
    assert i_z3_four == pytest.approx(-2.0 * 1.5**3 / 32.0, rel=1e-14)


@pytest.mark.parametrize(("q2I", "dq2I"), [(math.pi / 8, 0.23), (2.0, -0.3), (-0.7, 0.1), (-2.5, 0.0)])
def test_eq9_holds_for_the_implemented_profile(q2I: float, dq2I: float) -> None:
    """(b): the approximating system's change of dq2 over one cycle is eq. (9), to rounding."""
    na = NilpotentApproximation(K, q2I, dq2I)
    for A, T in [(1.0, 1.0), (3.0, 0.5), (0.2, 2.0)]:
        pred = na.predict_cycle(CycleProfile(A, T))
        assert pred[3] - dq2I == pytest.approx(delta_dq2_eq9(K, q2I, A, T), rel=1e-10, abs=1e-15)
        assert pred[1] - q2I == pytest.approx(dq2I * T, abs=1e-14)  # eq. (7)
        np.testing.assert_allclose(pred[[0, 2]], 0.0, atol=1e-14)  # q1, dq1 return


def test_eq8_second_term_for_the_four_segment_cycle() -> None:
    """With int z3 != 0, eq. (8): Delta dq2 = K^2 s c int z2^2 - K c dq2^2 int z3."""
    q2I, dq2I = 0.6, 0.4
    profile = CycleProfile(1.5, 1.0, FOUR_SEGMENT_SIGNS)
    i_z2sq, i_z3, _ = profile.moments()
    expected = K**2 * math.sin(q2I) * math.cos(q2I) * i_z2sq - K * math.cos(q2I) * dq2I**2 * i_z3
    pred = NilpotentApproximation(K, q2I, dq2I).predict_cycle(profile)
    assert pred[3] - dq2I == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize(("q2I", "dq2I"), [(math.pi / 8, 0.23), (2.0, -0.3)])
def test_one_cycle_prediction_error_shrinks_at_least_as_T2_to_the_fourth(q2I: float, dq2I: float) -> None:
    """(a): halving T2 (fixed A) divides the prediction error of q2 and dq2 by at least ~2^4."""
    na = NilpotentApproximation(K, q2I, dq2I)
    errors = []
    for T in (0.4, 0.2, 0.1):
        profile = CycleProfile(2.0, T)
        errors.append(np.abs(na.predict_cycle(profile) - _true_cycle(q2I, dq2I, profile))[[1, 3]])
    errors_arr = np.array(errors)
    ratios = errors_arr[:-1] / errors_arr[1:]
    assert np.all(ratios > 2**4 * 0.85), ratios
    # and the prediction is a real one: the error is small against the change itself
    profile = CycleProfile(2.0, 0.4)
    true = _true_cycle(q2I, dq2I, profile)
    assert abs(na.predict_cycle(profile)[3] - true[3]) < 0.2 * abs(true[3] - dq2I)


def test_nilpotent_fields_change_of_coordinates_consistency() -> None:
    """Along the approximating flow, eq. (6) reproduces dq1 = z2 and q1' = dq1 exactly (Sect. 4.1)."""
    na = NilpotentApproximation(K, 0.9, -0.2, q1I=0.3)
    z = np.array([0.3, 0.2, -0.05, 0.01])
    for u in (0.0, 1.7):
        zdot = na.f_hat(z) + na.g_hat(z) * u
        assert zdot[0] == 1.0  # z1 = t
        eps = 1e-7
        x0, x1 = na.to_state(z), na.to_state(z + eps * zdot)
        rate = (x1 - x0) / eps
        assert rate[0] == pytest.approx(x0[2], abs=1e-6)  # dq1/dt of q1 = dq1
        assert rate[2] == pytest.approx(u, abs=1e-6)  # ddq1 = u, exactly recovered


def test_nilpotent_undefined_on_singular_lines() -> None:
    for q2 in (0.0, math.pi / 2, -math.pi):
        with pytest.raises(ValueError, match="k pi/2"):
            NilpotentApproximation(K, q2, 0.1)


def test_closed_form_brackets_match_numerical_brackets() -> None:
    rng = np.random.default_rng(0)
    for _ in range(10):
        x = rng.uniform(-2, 2, 4)
        f = lambda y: vector_fields(y, K)[0]  # noqa: E731
        g = lambda y: vector_fields(y, K)[1]  # noqa: E731
        fg = lambda y: lie_brackets(y, K)["[f,g]"]  # noqa: E731
        gfg = lambda y: lie_brackets(y, K)["[g,[f,g]]"]  # noqa: E731
        b = lie_brackets(x, K)
        np.testing.assert_allclose(_numeric_bracket(f, g, x), b["[f,g]"], atol=1e-6)
        np.testing.assert_allclose(_numeric_bracket(g, fg, x), b["[g,[f,g]]"], atol=1e-6)
        np.testing.assert_allclose(_numeric_bracket(f, gfg, x), b["[f,[g,[f,g]]]"], atol=1e-6)


def test_accessibility_rank_four_off_singular_lines_and_drops_on_them() -> None:
    """(c): {g, [f,g], [g,[f,g]], [f,[g,[f,g]]]} spans R^4 iff q2 != k pi/2."""
    rng = np.random.default_rng(1)
    for _ in range(50):
        x = rng.uniform(-3, 3, 4)
        if min(abs(math.remainder(x[1], math.pi / 2)), 1.0) < 1e-3:
            continue
        M = accessibility_matrix(x, K)
        assert np.linalg.matrix_rank(M) == 4
        assert abs(np.linalg.det(M)) == pytest.approx(K**4 * math.sin(2 * x[1]) ** 2, rel=1e-9)
    for k in range(-2, 3):
        x = np.array([0.4, k * math.pi / 2, 0.3, -0.7])
        assert np.linalg.matrix_rank(accessibility_matrix(x, K), tol=1e-9) < 4


def test_linearization_at_equilibrium_is_not_controllable() -> None:
    """(d): at any equilibrium the controllability matrix [B, AB, A^2B, A^3B] has rank 2.

    The drift's dq1^2 term vanishes to first order at rest, so the linearization only sees
    the double integrator and the kinematic coupling of q2 to q1: no linear feedback can
    steer the elbow independently.
    """
    for q2 in (0.3, 1.0, -2.0, math.pi / 2):
        A, B = linearization([0.0, q2, 0.0, 0.0], K)
        ctrb = np.column_stack([B, A @ B, A @ A @ B, A @ A @ A @ B])
        assert np.linalg.matrix_rank(ctrb) == 2
        # the linearization is the Jacobian of the true vector field
        x0 = np.array([0.0, q2, 0.0, 0.0])
        eps = 1e-6
        J = np.column_stack(
            [
                (dynamics.reduced_rhs(x0 + eps * e, 0.0, K) - dynamics.reduced_rhs(x0 - eps * e, 0.0, K)) / (2 * eps)
                for e in np.eye(4)
            ]
        )
        np.testing.assert_allclose(J, A, atol=1e-8)


def test_profile_inputs_require_whole_periods() -> None:
    assert CycleProfile(1.0, 1.0).inputs(0.025).shape == (40,)
    with pytest.raises(ValueError, match="multiple of dt"):
        CycleProfile(1.0, 1.0).inputs(0.03)
