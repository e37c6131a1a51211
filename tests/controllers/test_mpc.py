"""The compiled planner (controllers.mpc.kernel) against the numpy planner and the env's integrator, and the
real-time controller (controllers.mpc) in closed loop on the env, bare and behind the declared layers."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import underactuated_env  # noqa: F401  (registers the envs)
from controllers import MPCController
from controllers.arcs import ArcConfig, final_state, sampled_inputs, solve
from controllers.layers import PolicyLayer
from controllers.mpc import kernel, mpc_config
from training.harness.registry import make_policy
from underactuated_env import dynamics, integrator
from underactuated_env.dynamics import wrap_angle

K, DT = 0.7, 0.025


@pytest.fixture(scope="module")
def problems() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Random starts (goal's frame), elbow goals, first signs and arc durations."""
    rng = np.random.default_rng(5)
    n = 12
    x = np.stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)], -1)
    return x, rng.uniform(-3, 3, n), np.where(rng.random(n) < 0.5, 1.0, -1.0), rng.uniform(0.05, 1.0, (n, 6))


@pytest.mark.parametrize("friction", [0.0, 0.05, 40.0])
def test_period_is_the_env_integrator(friction: float) -> None:
    rng = np.random.default_rng(1)
    for _ in range(300):
        q1, q2, dq1, dq2 = rng.uniform(-8, 8, 4)
        u, k, dt = rng.uniform(-20, 20), rng.uniform(0.1, 5), rng.choice([0.01, 0.025, 0.1])
        expected = integrator.step_scalar(q1, q2, dq1, dq2, u, k, dt, friction=friction)
        got = kernel.period(q1, q2, dq1, dq2, u, k, dt, friction)
        assert np.allclose(got, expected, rtol=0, atol=1e-12), (got, expected)


def test_continuous_rollout_is_the_numpy_planners(problems: tuple[np.ndarray, ...]) -> None:
    x, g, s, d = problems
    cfg = ArcConfig(substeps=6)
    expected = final_state(x, g, s, d, K, cfg)
    for i in range(len(x)):
        errors, peak, _ = kernel.rollout_continuous(
            x[i], g[i], s[i], d[i], K, cfg.level, cfg.substeps, cfg.speed_bound, 0.0
        )
        assert np.allclose(errors, expected[i], rtol=0, atol=1e-12)
        assert peak >= max(abs(x[i, 2]), abs(x[i, 3]))


def test_continuous_rollout_converges_to_dop853(problems: tuple[np.ndarray, ...]) -> None:
    """The planning model is RK4: halving its step cuts the error against DOP853 about 16-fold."""
    x, g, s, d = problems
    level = 9.8
    start, sign, durations = x[0], s[0], 0.3 * d[0]
    y = start.copy()
    for k, length in enumerate(durations):
        u = sign * level * (1.0 if k % 2 == 0 else -1.0)
        sol = solve_ivp(
            lambda t, z, u=u: dynamics.reduced_rhs(z, u, K), (0, length), y, "DOP853", rtol=1e-12, atol=1e-12
        )
        y = sol.y[:, -1]
    exact = np.array([wrap_angle(y[0]), wrap_angle(y[1] - g[0]), y[2], y[3]])
    err = [
        np.abs(kernel.rollout_continuous(start, g[0], sign, durations, K, level, n, 100.0, 0.0)[0] - exact).max()
        for n in (4, 8)
    ]
    assert err[1] < 1e-5
    assert 8.0 < err[0] / err[1] < 32.0


@pytest.mark.parametrize("friction", [0.0, 0.1])
def test_sampled_rollout_is_the_env_applying_the_maneuver(problems: tuple[np.ndarray, ...], friction: float) -> None:
    x, g, s, d = problems
    steps = int(np.ceil(d.sum(-1).max() / DT)) + 2
    u = sampled_inputs(s, d, 9.8, DT, steps)
    y = x.copy()
    elbow = np.zeros(len(x))  # the elbow's largest speed at the periods' ends
    for p in range(steps):
        y = integrator.step(y, u[:, p], K, DT, friction=friction)
        elbow = np.maximum(elbow, np.abs(y[:, 3]))
    for i in range(len(x)):
        errors, peak, _ = kernel.rollout_sampled(x[i], g[i], s[i], d[i], K, 9.8, DT, steps, 8.5, friction)
        expected = [wrap_angle(y[i, 0]), wrap_angle(y[i, 1] - g[i]), y[i, 2], y[i, 3]]
        assert np.allclose(errors, expected, rtol=0, atol=1e-9)
        base = np.abs(x[i, 2] + np.cumsum(u[i]) * DT)
        assert peak == pytest.approx(max(base.max(), elbow[i]), abs=1e-9)


def test_compiled_fit_finds_the_numpy_planners_maneuvers(problems: tuple[np.ndarray, ...]) -> None:
    """The same starts, the same method: the same shortest maneuvers (durations to 1e-6 s)."""
    x, g, _, _ = problems
    controller = MPCController(K, DT, 10.0).with_arcs(restarts=24)
    cfg = controller.config.arcs
    numpy_plan = solve(x[:4], g[:4], K, cfg, seed=3)
    compiled = solve(x[:4], g[:4], K, cfg, seed=3, fit=controller._fit)
    assert numpy_plan.ok.sum() >= 2
    assert np.array_equal(numpy_plan.ok, compiled.ok)
    assert np.allclose(numpy_plan.T[numpy_plan.ok], compiled.T[compiled.ok], atol=1e-6)
    assert np.array_equal(numpy_plan.sign, compiled.sign)


def test_refit_lands_the_rest_of_a_maneuver_as_the_env_applies_it() -> None:
    controller = MPCController(K, DT, 10.0)
    x, g2 = np.array([[1.0, 2.0, 0.3, -0.2]]), np.array([-1.0])
    sign, d = controller._fresh(x, g2)
    assert d.sum() > 0
    fitted = controller._track(x, g2, sign, d)
    assert fitted.sum() > 0
    steps = int(np.ceil(fitted.sum() / DT)) + 2
    u = sampled_inputs(sign, fitted, controller.config.arcs.level, DT, steps)
    y = x.copy()
    for p in range(steps):
        y = integrator.step(y, u[:, p], K, DT)
    landing = np.abs([wrap_angle(y[0, 0]), wrap_angle(y[0, 1] - g2[0]), y[0, 2], y[0, 3]]).max()
    assert landing < 1e-7


def _fly(env: gym.Env, policy: Any, seed: int, seconds: float) -> tuple[float, int]:
    """Largest error over the last second of a ``seconds`` episode, and the steps taken."""
    obs, _ = env.reset(seed=seed)
    start = True
    dt = float(env.unwrapped.dt)  # type: ignore[attr-defined]
    worst, steps = math.inf, int(seconds / dt)
    tail: list[float] = []
    for k in range(steps):
        action, _ = policy.predict(obs, episode_start=np.array([start]))
        start = False
        obs, _, terminated, truncated, info = env.step(action)
        assert not info["velocity_limit_exceeded"]
        if k >= steps - int(1.0 / dt):
            tail.append(float(np.abs(info["errors"]).max()))
        if terminated or truncated:
            break
    worst = max(tail) if tail else math.inf
    return worst, k + 1


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_mpc_reaches_random_goals_at_rest_on_the_env(seed: int) -> None:
    env = gym.make("Underactuated2R-v0", terminate_on_success=False)
    policy = make_policy("mpc", env)
    worst, _ = _fly(env, policy, seed, 15.0)
    assert worst < 1e-3


@pytest.mark.parametrize(
    ("disturbance", "seed"),
    [({"observation_noise": 1e-3}, 21), ({"elbow_friction": 0.03}, 21), ({"action_delay": 2}, 22)],
)
def test_mpc_behind_the_layers_holds_under_a_declared_disturbance(disturbance: dict, seed: int) -> None:
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, **disturbance)
    policy = MPCController.from_env(env)
    assert isinstance(policy, PolicyLayer)
    worst, _ = _fly(env, policy, seed, 30.0)
    assert worst < 0.05


def test_predict_batches_rows_and_forgets_plans_at_episode_start() -> None:
    env = gym.make("Underactuated2R-v0")
    policy = MPCController.from_env(env, robust=False)
    obs = np.stack([env.reset(seed=s)[0] for s in (1, 2)])
    batch, _ = policy.predict(obs, episode_start=np.array([True, True]))
    assert batch.shape == (2, 1) and batch.dtype == np.float32 and np.all(np.abs(batch) <= 1)
    single = MPCController.from_env(env, robust=False)
    one, _ = single.predict(obs[1])
    assert one.shape == (1,)
    assert one[0] == pytest.approx(batch[1, 0], abs=1e-6)  # a row's plan does not depend on the other rows
    for _ in range(3):
        policy.predict(obs)
    again, _ = policy.predict(obs, episode_start=np.array([True, True]))  # plans forgotten: planned afresh
    assert np.array_equal(again, batch)


def test_bad_settings_are_refused() -> None:
    with pytest.raises(ValueError, match="friction"):
        MPCController(K, DT, 10.0, friction=-1.0)
    with pytest.raises(ValueError, match="exceeds u_max"):
        MPCController(K, DT, 5.0, mpc_config(10.0, 10.0))


@pytest.mark.parametrize("balanced", [False, True])
def test_the_hold_under_declared_actuator_noise_shares_the_elbows_drift_with_the_base(balanced: bool) -> None:
    """A landing with elbow momentum ``p`` drifts ``z = e2 + c e1`` at ``p`` whatever the base does. Held on its
    goal the base leaves the whole drift to the elbow; the noisy config's balanced hold takes the base to where
    both errors are equal, ``z / (1 + c)`` each (``c = 1 + K cos q2``), so the drift leaves the radius later."""
    from dataclasses import replace

    from underactuated_env.task import state_to_obs

    config = replace(mpc_config(10.0, 10.0, actuator_noise=True), hold_drift=1.0)  # hold whatever the momentum
    assert config.balanced_hold
    ctrl = MPCController(K, DT, 10.0, replace(config, balanced_hold=balanced))
    goal, p = np.array([0.3, 1.2]), 4e-4
    state = np.array([0.3, 1.2, 0.0, p])  # on the goal, the elbow drifting
    for k in range(1200):  # 30 s
        a, _ = ctrl.predict(state_to_obs(state, goal), episode_start=np.array([k == 0]))
        q1, q2, dq1, dq2 = (float(x) for x in state)
        state = np.array(integrator.step_scalar(q1, q2, dq1, dq2, float(a[0]) * 10.0, K, DT), dtype=float)
    e1, e2 = state[0] - goal[0], state[1] - goal[1]
    c = 1.0 + K * math.cos(state[1])
    z = e2 + c * e1
    assert z == pytest.approx(p * 30.0, rel=0.05)  # the drift itself: not something a hold can change
    if balanced:
        assert e1 == pytest.approx(z / (1.0 + c), rel=0.05) and e2 == pytest.approx(e1, rel=0.05)
    else:
        assert abs(e1) < 1e-4 and e2 == pytest.approx(z, rel=0.01)
