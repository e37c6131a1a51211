"""The model against exact solutions, invariants and an independent integrator."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from underactuated_env import ArmParameters, dynamics, integrator

K = 0.5
DT = 0.025


def _reference_step(state: np.ndarray, u: float, K: float, dt: float) -> np.ndarray:
    """One ZOH period integrated by DOP853 at tight tolerance: the independent reference."""
    sol = solve_ivp(
        lambda t, y: dynamics.reduced_rhs(y, u, K),
        (0.0, dt),
        state,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
    )
    return sol.y[:, -1]


def _random_states(rng: np.random.Generator, n: int, vmax: float) -> np.ndarray:
    return rng.uniform(-1, 1, (n, 4)) * np.array([np.pi, np.pi, vmax, vmax])


def test_paper_order_round_trip() -> None:
    s = np.array([1.0, 2.0, 3.0, 4.0])
    Q = dynamics.state_to_paper(s)
    np.testing.assert_array_equal(Q, [3.0, 1.0, 4.0, 2.0])  # (dq1, q1, dq2, q2)
    np.testing.assert_array_equal(dynamics.paper_to_state(Q), s)


def test_reduced_rhs_matches_paper_vector_fields() -> None:
    """Q' = f(Q) + g(Q) u with the paper's f, g (Sect. 4), written out independently."""
    rng = np.random.default_rng(0)
    for s, u in zip(_random_states(rng, 50, 3.0), rng.uniform(-5, 5, 50), strict=True):
        dq1, _, dq2, q2 = dynamics.state_to_paper(s)
        f = np.array([0.0, dq1, -K * np.sin(q2) * dq1**2, dq2])
        g = np.array([1.0, 0.0, -1.0 - K * np.cos(q2), 0.0])
        np.testing.assert_allclose(dynamics.state_to_paper(dynamics.reduced_rhs(s, u, K)), f + g * u, atol=1e-14)


def test_coasting_is_exact_straight_line() -> None:
    """dq1 = 0 and u = 0: dq2 is constant and q2 moves linearly."""
    s = np.array([0.3, 0.2, 0.0, 0.7])
    nxt = integrator.step(s, 0.0, K, 0.5)
    np.testing.assert_allclose(nxt, [0.3, 0.2 + 0.35, 0.0, 0.7], atol=1e-15)


def test_q1_chain_is_exact_double_integrator() -> None:
    rng = np.random.default_rng(1)
    s = _random_states(rng, 100, 5.0)
    u = rng.uniform(-10, 10, 100)
    nxt = integrator.step(s, u, K, DT)
    np.testing.assert_allclose(nxt[:, 0], s[:, 0] + s[:, 2] * DT + 0.5 * u * DT**2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(nxt[:, 2], s[:, 2] + u * DT, rtol=0, atol=1e-15)


# --------------------------------------------------------------------------- full model


@pytest.fixture(
    params=[ArmParameters(), ArmParameters(m1=2.0, m2=0.7, l1=0.8, l2=0.6, d1=0.3, d2=0.25, I1=0.05, I2=0.02)]
)
def params(request: pytest.FixtureRequest) -> ArmParameters:
    return request.param


def test_default_parameters_give_paper_K() -> None:
    assert ArmParameters().K == pytest.approx(0.5, abs=1e-15)


@pytest.mark.parametrize("k", [0.1, 0.5, 1.9, 3.0, 10.0])
def test_from_K_realizes_K_with_nonnegative_inertia(k: float) -> None:
    p = ArmParameters.from_K(k)
    assert p.K == pytest.approx(k, rel=1e-12)
    assert p.I2 >= 0


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_from_K_rejects_bad_K(bad: float) -> None:
    with pytest.raises(ValueError, match="K"):
        ArmParameters.from_K(bad)


def test_parameters_reject_nonpositive_mass() -> None:
    with pytest.raises(ValueError, match="m2"):
        ArmParameters(m2=0.0)


def test_inertia_matrix_symmetric_positive_definite(params: ArmParameters) -> None:
    B = dynamics.inertia_matrix(np.linspace(-np.pi, np.pi, 73), params)
    np.testing.assert_allclose(B, np.swapaxes(B, -1, -2))
    assert np.all(np.linalg.eigvalsh(B) > 0)


def test_linearizing_torque_gives_reduced_model_pointwise(params: ArmParameters) -> None:
    rng = np.random.default_rng(4)
    s = _random_states(rng, 500, 5.0)
    u = rng.uniform(-10, 10, 500)
    tau = dynamics.linearizing_torque(s, u, params)
    np.testing.assert_allclose(
        dynamics.full_rhs(s, tau, params), dynamics.reduced_rhs(s, u, params.K), rtol=1e-11, atol=1e-11
    )


def test_full_model_under_linearizing_torque_tracks_reduced_trajectory(params: ArmParameters) -> None:
    """Full torque model + tau(q, dq, u) integrated on its own reproduces the reduced model's trajectory."""
    rng = np.random.default_rng(5)
    inputs = rng.uniform(-5, 5, 40)
    full = np.array([0.2, -0.6, 0.0, 0.4])
    reduced = full.copy()
    for u in inputs:
        sol = solve_ivp(
            lambda t, y, u=u: dynamics.full_rhs(y, dynamics.linearizing_torque(y, u, params), params),
            (0.0, 0.05),
            full,
            method="DOP853",
            rtol=1e-12,
            atol=1e-12,
        )
        full = sol.y[:, -1]
        reduced = integrator.step(reduced, u, params.K, 0.05)
    np.testing.assert_allclose(full, reduced, atol=1e-8)


def test_unforced_full_model_conserves_energy_and_angular_momentum(params: ArmParameters) -> None:
    y0 = np.array([0.3, 1.1, 1.5, -2.0])
    sol = solve_ivp(
        lambda t, y: dynamics.full_rhs(y, 0.0, params),
        (0.0, 10.0),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        dense_output=False,
        t_eval=np.linspace(0, 10, 101),
    )
    states = sol.y.T
    energy = dynamics.kinetic_energy(states, params)
    momentum = dynamics.angular_momentum(states, params)
    assert np.ptp(states[:, 1]) > 0.5  # the elbow really moved
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9)
    np.testing.assert_allclose(momentum, momentum[0], rtol=1e-9, atol=1e-12)


def test_torque_changes_angular_momentum_at_rate_tau(params: ArmParameters) -> None:
    """dL/dt = tau: the base torque is the only external moment about the base axis."""
    rng = np.random.default_rng(6)
    s = _random_states(rng, 50, 3.0)
    tau = rng.uniform(-2, 2, 50)
    d = dynamics.full_rhs(s, tau, params)
    eps = 1e-6
    rate = (dynamics.angular_momentum(s + eps * d, params) - dynamics.angular_momentum(s - eps * d, params)) / (2 * eps)
    np.testing.assert_allclose(rate, tau, rtol=1e-6, atol=1e-6)


def test_wrap_angle_range() -> None:
    a = np.array([-10.0, -np.pi, 0.0, np.pi, 7.0])
    w = dynamics.wrap_angle(a)
    assert np.all(w >= -np.pi) and np.all(w < np.pi)
    np.testing.assert_allclose(np.cos(w), np.cos(a), atol=1e-12)
    np.testing.assert_allclose(np.sin(w), np.sin(a), atol=1e-12)


def test_scalar_model_functions_equal_the_batched_ones() -> None:
    """The single env's float paths (torque, wrap) compute the same bits as the array paths."""
    rng = np.random.default_rng(8)
    states = _random_states(rng, 500, 10.0)
    inputs = rng.uniform(-10, 10, 500)
    tau = dynamics.linearizing_torque(states, inputs, ArmParameters())
    tau_scalar = [
        dynamics.linearizing_torque_scalar(s[1], s[2], s[3], u, ArmParameters())
        for s, u in zip(states.tolist(), inputs.tolist(), strict=True)
    ]
    np.testing.assert_array_equal(tau, tau_scalar)
    angles = np.concatenate([rng.uniform(-30, 30, 500), [-np.pi, np.pi, 3 * np.pi, -1e9]])
    np.testing.assert_array_equal(dynamics.wrap_angle(angles), [dynamics.wrap_angle_scalar(a) for a in angles.tolist()])
