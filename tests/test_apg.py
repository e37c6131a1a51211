"""Policy optimization through the model (training.apg): the torch model, its gradient, the saved agent."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import yaml

torch = pytest.importorskip("torch")

from training import apg, first_order  # noqa: E402
from training.policies import load_policy  # noqa: E402
from underactuated_env import integrator  # noqa: E402
from underactuated_env.task import state_to_obs  # noqa: E402
from underactuated_env.wrappers import goal_relative  # noqa: E402


def _states(n: int, seed: int, speed: float = 8.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-np.pi, np.pi, (n, 2)), rng.uniform(-speed, speed, (n, 2))])


def test_torch_model_follows_the_env_integrator_at_fourth_order() -> None:
    state = _states(64, 0)
    u = np.random.default_rng(1).uniform(-10, 10, 64)
    for K in (0.5, 2.0):
        theirs = integrator.step(state, u, K, 0.025)
        assert np.max(np.abs(theirs - state)) > 0.1  # a step moves the state far more than the bounds below
        errors = [
            np.max(np.abs(apg.rk4_step(torch.as_tensor(state), torch.as_tensor(u), K, 0.025, n).numpy() - theirs))
            for n in (1, 2, 4)
        ]
        assert errors[2] < 1e-6, (K, errors)
        # RK4: halving the step divides the error by about 16, so the torch model is the env's dynamics
        assert 10 < errors[0] / errors[1] < 24 and 10 < errors[1] / errors[2] < 24, (K, errors)


def test_torch_features_equal_the_goal_relative_wrapper() -> None:
    state = _states(50, 2)
    goal = np.random.default_rng(3).uniform(-np.pi, np.pi, (50, 2))
    framed = state.copy()
    framed[:, 0] = state[:, 0] - goal[:, 0]  # the base's error: the torch rollout works in the goal's frame
    ours = apg.goal_relative_torch(torch.as_tensor(framed), torch.as_tensor(goal[:, 1]), 10.0).numpy()
    theirs = goal_relative(state_to_obs(state, goal), 10.0)
    np.testing.assert_allclose(ours, theirs, atol=2e-6)


def test_clip_is_clamped_forward_and_straight_through_backward() -> None:
    z = torch.tensor([-3.0, -0.5, 0.2, 1.7], dtype=torch.float64, requires_grad=True)
    a = apg._straight_through_clip(z)
    np.testing.assert_array_equal(a.detach().numpy(), [-1.0, -0.5, 0.2, 1.0])
    (a * torch.tensor([1.0, 2.0, 3.0, 4.0], dtype=torch.float64)).sum().backward()
    assert z.grad is not None
    np.testing.assert_array_equal(z.grad.numpy(), [1.0, 2.0, 3.0, 4.0])  # saturated entries still learn


def test_rollout_gradient_agrees_with_finite_differences() -> None:
    cfg = apg.APGConfig(out="unused", batch_size=16, net=(16,))
    model = apg.make_learner(cfg)
    policy = model.policy.double()
    state, g2 = apg.sample_batch(torch.Generator().manual_seed(0), cfg)

    def cost() -> Any:
        def actor(x: Any) -> Any:
            return policy.action_net(policy.mlp_extractor.forward_actor(x))

        return apg.rollout_cost(actor, state, g2, 12, 0.5, 0.025, 10.0, 10.0, cfg)[0]

    weight = policy.action_net.weight
    with torch.no_grad():  # actions well inside [-1, 1], where the straight-through gradient is the true one
        weight.mul_(0.1)
    cost().backward()
    assert weight.grad is not None
    analytic = weight.grad[0, :4].clone()
    numeric = []
    for j in range(4):
        with torch.no_grad():
            weight[0, j] += 1e-6
            plus = float(cost())
            weight[0, j] -= 2e-6
            minus = float(cost())
            weight[0, j] += 1e-6
        numeric.append((plus - minus) / 2e-6)
    np.testing.assert_allclose(analytic.numpy(), numeric, rtol=1e-4, atol=1e-8)
    assert np.max(np.abs(numeric)) > 1e-4


def test_training_lowers_the_cost_and_saves_an_agent_the_harness_loads(tmp_path: Path) -> None:
    out = tmp_path / "apg"
    flags = ["--out", str(out), "--iterations", "8", "--batch-size", "32", "--horizon", "1", "--net", "16"]
    assert apg.main([*flags, "--learning-rate", "0.01"]) == 0
    history = yaml.safe_load((out / "history.yaml").read_text())
    assert len(history) == 8 and history[-1]["cost"] < history[0]["cost"]
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["env_wrapper"] == apg.WRAPPER and config["algo"] == "ppo"
    assert config["command"].startswith("python -m training.apg --out")

    env = gym.make("Underactuated2R-v0")
    policy = load_policy(f"ppo:{out / 'model.zip'}", env)
    from stable_baselines3 import PPO

    raw = PPO.load(out / "model.zip", device="cpu").policy
    state, goal = _states(10, 4, speed=2.0), np.random.default_rng(5).uniform(-np.pi, np.pi, (10, 2))
    obs = state_to_obs(state, goal, 10.0)
    with torch.no_grad():
        features = torch.as_tensor(goal_relative(obs, 10.0))
        mean = raw.action_net(raw.mlp_extractor.forward_actor(features)).numpy()
    np.testing.assert_allclose(policy.predict(obs, deterministic=True)[0], np.clip(mean, -1, 1), atol=1e-6)


@pytest.mark.parametrize(
    ("flag", "value"),
    [("--batch-size", "0"), ("--horizon", "nan"), ("--iterations", "-1"), ("--env-id", "Underactuated2RGoal-v0")],
)
def test_cli_refuses_bad_flags_before_any_work(tmp_path: Path, flag: str, value: str) -> None:
    out = tmp_path / "run"
    assert apg.main(["--out", str(out), flag, value]) == 2
    assert not out.exists()


def test_sampled_batch_matches_the_suites() -> None:
    cfg = apg.APGConfig(out="unused", batch_size=4000, near_fraction=0.25, near_range=0.3)
    state, g2 = apg.sample_batch(torch.Generator().manual_seed(7), cfg)
    s, g = state.numpy(), g2.numpy()
    at_rest = (s[:, 2] == 0) & (s[:, 3] == 0)
    assert abs(at_rest.mean() - 0.25) < 0.03  # the near goals start at rest
    assert np.all(np.abs(s[at_rest, 0]) <= 0.3) and np.all(np.abs(g[at_rest] - s[at_rest, 1]) <= 0.3)
    assert np.all(np.abs(s[:, 2:]) <= 0.5) and np.all(np.abs(s[:, :2]) <= math.pi)
    assert np.abs(s[~at_rest, 0]).max() > 3.0  # the random goals lie anywhere


def test_init_from_starts_at_the_source_actor_and_refuses_another_network(tmp_path: Path) -> None:
    source = tmp_path / "source"
    small = ["--batch-size", "8", "--horizon", "0.25", "--net", "16"]
    assert apg.main(["--out", str(source), "--iterations", "3", "--learning-rate", "0.05", *small]) == 0
    tuned = tmp_path / "tuned"
    init = ["--init-from", str(source / "model.zip")]
    assert (
        apg.main(["--out", str(tuned), "--iterations", "1", "--learning-rate", "1e-12", "--seed", "3", *small, *init])
        == 0
    )
    from stable_baselines3 import PPO

    def weights(model: Any) -> np.ndarray:
        return np.asarray(model.policy.action_net.weight.detach().numpy())

    before = weights(PPO.load(source / "model.zip", device="cpu"))
    after = weights(PPO.load(tuned / "model.zip", device="cpu"))
    fresh = weights(apg.make_learner(apg.APGConfig(out="unused", net=(16,), seed=3)))
    np.testing.assert_allclose(after, before, atol=1e-9)
    assert np.max(np.abs(fresh - before)) > 1e-3  # the seed alone would have given other weights
    other = tmp_path / "other"
    assert apg.main(["--out", str(other), "--iterations", "1", "--batch-size", "8", "--net", "32", *init]) == 2
    assert not other.exists()


def test_first_order_invariant_is_what_the_linearization_cannot_move() -> None:
    from controllers.nilpotent import linearization

    for K, q2 in ((0.5, 0.3), (2.0, -2.5)):
        A, B = linearization(np.array([0.0, q2, 0.0, 0.0]), K)
        reach = np.column_stack([B, A @ B, A @ A @ B, A @ A @ A @ B])
        w = np.array([first_order.invariant(1.0, 0.0, q2, K), first_order.invariant(0.0, 1.0, q2, K), 0, 0])
        np.testing.assert_allclose(w @ reach, 0.0, atol=1e-12)
        assert np.linalg.matrix_rank(reach) == 2 and np.linalg.norm(w) > 1


def test_first_order_probe_sees_a_policy_that_does_nothing() -> None:
    figures = first_order.probe("zero", episodes=20, seed=5, horizon=1.0)
    assert figures["median_abs_c_change"] == 0.0 and figures["median_abs_e1_end"] == figures["median_abs_e1_start"]
    assert 0.05 < figures["median_abs_c_start"] < 0.5  # near goals: within 0.3 rad of the start


def test_carry_over_continues_the_first_rows_unless_they_ended_too_fast() -> None:
    fresh, fresh_g2 = torch.zeros(8, 4), torch.zeros(8)
    last = torch.arange(32, dtype=torch.float32).reshape(8, 4) / 100
    last[1, 3] = 10.0  # ended at the velocity bound: starts afresh
    last[2, 0] = float("nan")
    last_g2 = torch.full((8,), 0.7)
    state, g2 = apg._carry_over(fresh, fresh_g2, last, last_g2, 0.5, 10.0)
    kept = [0, 3]
    np.testing.assert_array_equal(state[kept].numpy(), last[kept].numpy())
    np.testing.assert_array_equal(g2[kept].numpy(), last_g2[kept].numpy())
    others = [1, 2, 4, 5, 6, 7]
    np.testing.assert_array_equal(state[others].numpy(), 0.0)
    np.testing.assert_array_equal(g2[others].numpy(), 0.0)
