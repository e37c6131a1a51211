"""Disturbances (issue 6): each has the effect it claims, is seeded, and is off by default."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import underactuated_env  # noqa: F401
from underactuated_env import ArmParameters, Underactuated2REnv, dynamics, obs_to_state

DT = 0.025


def _env(**kwargs: Any) -> Underactuated2REnv:
    return Underactuated2REnv(**kwargs)


def _run(env: Underactuated2REnv, actions: np.ndarray, seed: int, options: dict[str, Any] | None = None) -> tuple:
    obs, info = env.reset(seed=seed, options=options)
    observations, states, us = [obs], [info["state"]], []
    for a in actions:
        obs, _, terminated, truncated, info = env.step(np.array([a], dtype=np.float32))
        observations.append(obs)
        states.append(info["state"])
        us.append(info["u"])
        assert not (terminated or truncated)
    return np.array(observations), np.array(states), np.array(us)


def test_all_off_by_default() -> None:
    env = _env()
    assert not env.disturbed
    assert env.plant_K == env.K


@pytest.mark.parametrize(
    "kwargs",
    [
        {"plant_K_range": (0.4, 0.6)},
        {"actuator_noise": 0.1},
        {"observation_noise": 0.01},
        {"observation_delay": 1},
        {"action_delay": 2},
        {"impulse_count": 1, "impulse_magnitude": 0.2},
        {"elbow_friction": 0.1},
    ],
)
def test_each_kwarg_turns_disturbances_on_and_is_reproducible(kwargs: dict[str, Any]) -> None:
    env = _env(**kwargs)
    assert env.disturbed
    actions = np.random.default_rng(0).uniform(-0.3, 0.3, 1300)
    a = _run(env, actions, seed=5)
    b = _run(_env(**kwargs), actions, seed=5)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)
    c = _run(_env(**kwargs), actions, seed=6)
    assert not np.array_equal(a[1], c[1])


def test_actuator_noise_has_the_stated_std() -> None:
    sigma = 0.5
    env = _env(actuator_noise=sigma, init_velocity_range=0.0)
    commanded = 0.02 * np.sin(np.arange(4000) * 0.01)
    _, _, u = _run(env, commanded, seed=1)
    noise = u - commanded * env.u_max
    assert abs(noise.mean()) < 4 * sigma / np.sqrt(len(noise))
    assert noise.std() == pytest.approx(sigma, rel=0.05)


def test_observation_noise_has_the_stated_std_and_spares_the_true_state() -> None:
    sigma = 0.01
    noisy, clean = _env(observation_noise=sigma), _env()
    actions = np.zeros(3000)
    obs, states, _ = _run(noisy, actions, seed=2, options={"state": [0.5, 1.0, 0.2, -0.1]})
    _, states_clean, _ = _run(clean, actions, seed=2, options={"state": [0.5, 1.0, 0.2, -0.1]})
    np.testing.assert_array_equal(states, states_clean)  # the plant does not see the sensor
    measured, goal = obs_to_state(obs)
    err = measured - states
    err[:, :2] = dynamics.wrap_angle(err[:, :2])
    for j in range(4):
        assert err[:, j].std() == pytest.approx(sigma, rel=0.06)
        assert abs(err[:, j].mean()) < 4 * sigma / np.sqrt(len(err))
    np.testing.assert_allclose(goal, np.broadcast_to(noisy.goal, goal.shape), atol=1e-6)  # known exactly


@pytest.mark.parametrize("k", [1, 3, 7])
def test_observation_delay_shifts_by_exactly_k_steps(k: int) -> None:
    actions = np.random.default_rng(3).uniform(-1, 1, 200)
    delayed, _, _ = _run(_env(observation_delay=k), actions, seed=4)
    plain, _, _ = _run(_env(), actions, seed=4)
    np.testing.assert_array_equal(delayed[k:], plain[:-k])
    np.testing.assert_array_equal(delayed[:k], np.repeat(plain[:1], k, axis=0))


@pytest.mark.parametrize("k", [1, 4])
def test_action_delay_shifts_by_exactly_k_steps(k: int) -> None:
    actions = np.random.default_rng(5).uniform(-1, 1, 200)
    _, delayed, u = _run(_env(action_delay=k), actions, seed=6)
    _, plain, u_plain = _run(_env(), np.concatenate([np.zeros(k), actions[:-k]]), seed=6)
    np.testing.assert_array_equal(delayed, plain)
    np.testing.assert_array_equal(u, u_plain)
    np.testing.assert_array_equal(u[:k], 0.0)


def test_model_mismatch_draws_the_plant_K_per_episode_and_tells_the_nominal() -> None:
    env = _env(plant_K_range=(0.45, 0.55))
    ks = []
    for seed in range(400):
        env.reset(seed=seed)
        ks.append(env.plant_K)
        assert env.K == 0.5  # what a policy built with from_env is told
    ks_arr = np.array(ks)
    assert ks_arr.min() >= 0.45 and ks_arr.max() <= 0.55
    assert ks_arr.mean() == pytest.approx(0.5, abs=0.003)  # uniform: std of the mean ~0.0014
    assert ks_arr.std() == pytest.approx(0.1 / np.sqrt(12), rel=0.1)
    # the trajectory is the nominal env's with K = plant_K
    env.reset(seed=11)
    plant_k = env.plant_K
    actions = np.random.default_rng(7).uniform(-1, 1, 100)
    start = {"state": [0.1, 0.7, 0.3, -0.2], "goal": [0.0, 0.0]}
    _, states, _ = _run(env, actions, seed=11, options=start)
    _, states_true, _ = _run(_env(K=plant_k), actions, seed=11, options=start)
    np.testing.assert_array_equal(states, states_true)


def test_impulses_kick_dq2_at_drawn_times_by_the_stated_magnitude() -> None:
    env = _env(impulse_count=3, impulse_magnitude=0.25, impulse_window=(1.0, 4.0))
    _, states, _ = _run(env, np.zeros(200), seed=8, options={"state": [0.0, 0.3, 0.0, 0.1]})
    jumps = np.diff(states[:, 3])  # dq1 = 0 and u = 0: dq2 is constant but for the kicks
    kicked = np.flatnonzero(np.abs(jumps) > 1e-12)
    assert 1 <= len(kicked) <= 3
    assert np.all((kicked + 1) * DT >= 1.0 - DT) and np.all((kicked + 1) * DT <= 4.0 + DT)
    assert sorted(env.impulse_schedule) == (kicked + 1).tolist()
    total = sum(abs(v) for v in env.impulse_schedule.values())
    assert total == pytest.approx(np.abs(jumps[kicked]).sum(), abs=1e-12)
    for k in kicked:
        assert jumps[k] == pytest.approx(env.impulse_schedule[int(k) + 1], abs=1e-12)
        assert abs(jumps[k]) / 0.25 == pytest.approx(round(abs(jumps[k]) / 0.25), abs=1e-9)


def test_friction_exact_solution_and_energy_decay_rate() -> None:
    """dq1 = 0, u = 0: ddq2 = -c dq2, so dq2 = dq2(0) e^{-ct} and the energy decays as e^{-2ct}."""
    c, w0, q0 = 0.4, 0.8, 0.2
    env = _env(elbow_friction=c)
    n = 400
    _, states, _ = _run(env, np.zeros(n), seed=0, options={"state": [0.0, q0, 0.0, w0]})
    t = np.arange(n + 1) * DT
    np.testing.assert_allclose(states[:, 3], w0 * np.exp(-c * t), atol=1e-10)
    q2 = q0 + w0 * (1 - np.exp(-c * t)) / c
    np.testing.assert_allclose(states[:, 1], dynamics.wrap_angle(q2), atol=1e-10)
    energy = dynamics.kinetic_energy(states, env.params)
    np.testing.assert_allclose(energy, energy[0] * np.exp(-2 * c * t), rtol=1e-9)


def test_friction_full_model_dissipates_b_dq2_squared_and_torque_realizes_u() -> None:
    """Full model with tau = 0: E(t) + int b dq2^2 dt = E(0); with the torque: ddq1 = u under friction."""
    params, c = ArmParameters.from_K(0.5), 0.3
    b = c * dynamics.inertia_matrix(0.0, params)[1, 1]

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        d = dynamics.full_rhs(y[:4], 0.0, params, friction=c)
        return np.append(d, b * y[3] ** 2)

    y0 = np.array([0.0, 0.4, 1.5, -0.7, 0.0])
    sol = solve_ivp(rhs, (0, 5.0), y0, method="DOP853", rtol=1e-11, atol=1e-12, dense_output=True)
    for t in np.linspace(0, 5, 11):
        y = sol.sol(t)
        assert dynamics.kinetic_energy(y[:4], params) + y[4] == pytest.approx(
            dynamics.kinetic_energy(y0[:4], params), rel=1e-9
        )
    assert sol.y[4, -1] > 0.01  # it did dissipate
    s = np.array([0.3, 1.1, 0.8, -1.2])
    tau = dynamics.linearizing_torque(s, 2.0, params, friction=c)
    d = dynamics.full_rhs(s, tau, params, friction=c)
    assert d[2] == pytest.approx(2.0, abs=1e-12)
    assert d[3] == pytest.approx(dynamics.passive_acceleration(1.1, 0.8, 2.0, 0.5) - c * s[3], abs=1e-12)


def test_disturbed_env_passes_the_checker_and_never_leaks_nan() -> None:
    from gymnasium.utils.env_checker import check_env

    kwargs: dict[str, Any] = {
        "plant_K_range": (0.3, 0.7),
        "actuator_noise": 2.0,
        "observation_noise": 0.05,
        "observation_delay": 2,
        "action_delay": 1,
        "impulse_count": 5,
        "impulse_magnitude": 2.0,
        "impulse_window": (0.0, 2.0),
        "elbow_friction": 1.0,
    }
    check_env(_env(**kwargs), skip_render_check=True)
    env = gym.make("Underactuated2R-v0", **kwargs)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(3000):
        obs, reward, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 1).astype(np.float32))
        assert np.all(np.isfinite(obs)) and np.isfinite(float(reward))
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            env.reset()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"actuator_noise": -1.0}, "actuator_noise"),
        ({"observation_noise": float("nan")}, "observation_noise"),
        ({"observation_delay": 1.5}, "observation_delay"),
        ({"action_delay": -1}, "action_delay"),
        ({"impulse_count": True}, "impulse_count"),
        ({"impulse_window": (3.0, 1.0)}, "impulse_window"),
        ({"plant_K_range": (0.6, 0.4)}, "plant_K_range"),
        ({"plant_K_range": (0.5,)}, "plant_K_range"),
        ({"elbow_friction": -0.1}, "elbow_friction"),
    ],
)
def test_bad_disturbance_arguments_raise(kwargs: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        _env(**kwargs)


def test_native_vector_env_refuses_disturbances_clearly() -> None:
    with pytest.raises(ValueError, match="nominal plant only"):
        gym.make_vec("Underactuated2R-v0", num_envs=2, vectorization_mode="vector_entry_point", actuator_noise=0.1)
    envs = gym.make_vec("Underactuated2R-v0", num_envs=2, vectorization_mode="sync", actuator_noise=0.1)
    envs.reset(seed=0)
    envs.step(np.zeros((2, 1), dtype=np.float32))
    envs.close()
