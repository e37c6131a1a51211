"""The Kalman filter in front of the model-based policies: its covariance, its errors, its inputs."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import scipy.linalg
from numpy.typing import NDArray

from controllers.estimation import KalmanFiltered, estimate
from underactuated_env import Underactuated2REnv
from underactuated_env.task import obs_to_state

K, DT, U_MAX, VMAX = 0.5, 0.025, 10.0, 10.0
Q2 = 1.1  # the elbow angle the arm rests near in these tests [rad]


class _Recorder:
    """A policy that plays a fixed input sequence and keeps the observations it was shown."""

    def __init__(self, inputs: NDArray[np.float64]) -> None:
        self.inputs, self.k = inputs, 0
        self.seen: list[NDArray[np.float64]] = []

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        self.seen.append(obs_to_state(np.asarray(observation))[0])
        u = self.inputs[self.k % len(self.inputs)]
        self.k += 1
        return np.array([u / U_MAX], dtype=np.float32), state


def _steady_state(observation_noise: float, input_std: float) -> NDArray[np.float64]:
    """Posterior covariance of the filter's linear model at rest at ``Q2`` (scipy's Riccati solver)."""
    F = np.eye(4)
    F[0, 2] = F[1, 3] = DT
    c = 1 + K * math.cos(Q2)
    g = np.array([[DT * DT / 2], [-c * DT * DT / 2], [DT], [-c * DT]])
    Q = g @ g.T * input_std**2 + np.diag([0, 0, 1e-12, 1e-12])
    R = np.eye(4) * observation_noise**2
    prior = scipy.linalg.solve_discrete_are(F.T, np.eye(4), Q, R)
    return (np.eye(4) - prior @ np.linalg.inv(prior + R)) @ prior


def _run(env: Underactuated2REnv, policy: Any, steps: int, seed: int) -> tuple[NDArray[Any], NDArray[Any]]:
    obs, _ = env.reset(seed=seed, options={"state": [0.0, Q2, 0.0, 0.0], "goal": [0.0, Q2]})
    truth = []
    for _ in range(steps):
        truth.append(env.state.copy())
        action, _ = policy.predict(obs)
        obs, *_ = env.step(action)
    return np.array(truth), np.array(policy.policy.seen)


def test_covariance_converges_to_the_riccati_solution() -> None:
    """At rest (measurement noise only, so the arm does not move and c stays that of Q2), the covariance
    tends to the posterior of scipy's discrete Riccati solution for the declared noise levels."""
    s_o, s_a = 1e-3, 0.1
    filtered = KalmanFiltered(_Recorder(np.zeros(1)), K, DT, U_MAX, VMAX, s_o, s_a)
    _run(Underactuated2REnv(observation_noise=s_o), filtered, 2000, 0)
    np.testing.assert_allclose(filtered._P[0], _steady_state(s_o, s_a), rtol=1e-3, atol=1e-14)


def test_errors_have_the_predicted_spread_and_the_momentum_is_averaged() -> None:
    """With both noises present, the filter's errors over many steps have the Riccati solution's spread."""
    s_o, s_a = 1e-3, 0.02  # small enough that the arm stays near Q2 (c nearly constant) for 10 s
    env = Underactuated2REnv(observation_noise=s_o, actuator_noise=s_a)
    errors = []
    for seed in range(16):
        filtered = KalmanFiltered(_Recorder(np.zeros(1)), K, DT, U_MAX, VMAX, s_o, s_a)
        truth, seen = _run(env, filtered, 400, seed)
        e = seen[200:] - truth[200:]
        e[:, :2] = np.angle(np.exp(1j * e[:, :2]))
        errors.append(e)
    expected = _steady_state(s_o, s_a)
    spread = np.concatenate(errors).std(axis=0)
    np.testing.assert_allclose(spread, np.sqrt(np.diag(expected)), rtol=0.3)  # correlated samples
    assert spread.max() < 0.7 * s_o  # better than the raw measurement on every coordinate
    # the elbow's momentum is averaged: far below the measurement noise
    c = 1 + K * math.cos(Q2)
    p_std = math.sqrt(np.array([0, 0, c, 1]) @ expected @ np.array([0, 0, c, 1]))
    assert p_std < 0.2 * s_o


def test_filter_steps_with_the_input_that_acted_under_delays() -> None:
    """Noise-free plant with delays: the estimate follows the true (delayed) state under a varying input;
    with the wrong input in the prediction it would drift by the whole input's effect."""
    rng = np.random.default_rng(3)
    inputs = rng.uniform(-5, 5, 50)
    for d_o, d_a in [(0, 0), (1, 2), (3, 0)]:
        env = Underactuated2REnv(observation_delay=d_o, action_delay=d_a)
        filtered = KalmanFiltered(_Recorder(inputs), K, DT, U_MAX, VMAX, 1e-3, observation_delay=d_o, action_delay=d_a)
        obs, _ = env.reset(seed=0, options={"state": [0.1, Q2, 0.3, -0.2], "goal": [0.0, Q2]})
        measured = []
        for _ in range(120):
            measured.append(obs_to_state(obs)[0])
            action, _ = filtered.predict(obs)
            obs, *_ = env.step(action)
        seen = np.array(filtered.policy.seen)
        assert np.abs(seen - np.array(measured)).max() < 1e-5, (d_o, d_a)


def test_estimate_wraps_only_when_noise_is_declared_and_bad_levels_are_refused() -> None:
    policy = _Recorder(np.zeros(1))
    assert estimate(policy, Underactuated2REnv()) is policy
    assert estimate(policy, Underactuated2REnv(actuator_noise=0.3)) is policy
    wrapped = estimate(policy, Underactuated2REnv(observation_noise=1e-3, actuator_noise=0.1, action_delay=2))
    assert isinstance(wrapped, KalmanFiltered)
    assert (wrapped.observation_noise, wrapped.actuator_noise, wrapped.delay) == (1e-3, 0.1, 2)
    for bad in [0.0, -1e-3, math.nan]:
        with pytest.raises(ValueError, match="observation_noise"):
            KalmanFiltered(policy, K, DT, U_MAX, VMAX, bad)
    with pytest.raises(ValueError, match="action_delay"):
        KalmanFiltered(policy, K, DT, U_MAX, VMAX, 1e-3, action_delay=-1)


@pytest.mark.slow
def test_reference_settles_and_holds_the_coarse_band_under_measurement_noise(
    reference_worst_error: Callable[[dict[str, Any], int], tuple[Any, float]],
) -> None:
    """Closed loop behind the filter with measurement noise 1e-3: inside 0.05 over the last 10 s of 120 s
    (without the filter and the practical band the reference never settles here)."""
    policy, worst = reference_worst_error({"observation_noise": 1e-3}, 4102)
    assert isinstance(policy, KalmanFiltered)
    assert worst < 0.05
