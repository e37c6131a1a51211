"""The learned planner (training.plan_net): its features, labels that land, and a saved run through the harness."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.arc_expert import goal_frame
from controllers.arcs import ArcConfig, final_state, first_input
from training import plan_net
from training.policies import load_policy


def test_features_are_the_wrapped_errors_and_speeds() -> None:
    state = np.array([[0.3 + 2 * math.pi, 1.0, 2.0, -3.0]])
    f = plan_net.features(state, np.array([1.2]))
    assert f.shape == (1, 12)
    e2 = 1.0 - 1.2
    expected = [math.cos(0.3), math.sin(0.3), math.cos(e2), math.sin(e2), math.cos(1.0), math.sin(1.0)]
    expected += [0.2, -0.3, math.cos(1.2), math.sin(1.2), 0.3, e2]
    assert np.allclose(f[0], expected)


def test_relabelled_maneuvers_land() -> None:
    import torch

    torch.manual_seed(0)
    cfg = plan_net.PlanNetConfig(out="unused", net=(32,), fresh=6)
    net = plan_net._network(cfg, ArcConfig().arcs)
    rng = np.random.default_rng(0)
    x, g2 = plan_net._draw(rng, 12, 0.5)
    pool = (x, g2, np.ones(12), np.zeros((12, 6)), np.zeros(12, dtype=bool))  # no labels yet
    xs, gs, sign, d = plan_net.relabel(net, pool, cfg, ArcConfig(), cfg.fresh, rng)
    assert 3 <= len(xs) <= 12
    miss = np.abs(final_state(xs, gs, sign, d, 0.5)).max(-1)
    assert np.all(miss < 1e-4)
    assert {tuple(r) for r in xs.round(12)} <= {tuple(r) for r in x.round(12)}


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("plannet") / "run"
    args = ["--out", str(out), "--episodes", "4", "--rounds", "1", "--round-episodes", "4", "--epochs", "1"]
    assert plan_net.main([*args, "--horizon", "1", "--fresh", "4"]) == 0
    return out


def test_a_saved_run_acts_through_the_harness(saved: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    policy = load_policy(f"plannet:{saved / 'model.pt'}", env)
    obs = np.stack([env.reset(seed=s)[0] for s in range(3)])
    actions, _ = policy.predict(obs)
    x, goal2 = goal_frame(obs)
    sign, d = plan_net.predict_plan(policy.net, x, goal2, ArcConfig().arcs)
    assert np.allclose(actions[:, 0], first_input(sign, d, ArcConfig().level, 0.025) / 10.0, atol=1e-6)
    single, _ = policy.predict(obs[0])
    assert single.shape == (1,) and np.isclose(single[0], actions[0, 0])
    history = yaml.safe_load((saved / "config.yaml").read_text())["history"]
    assert [h["round"] for h in history] == [0.0, 1.0]


def test_loading_refuses_what_it_cannot_fly(saved: Path, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="no plan-net model"):
        load_policy(f"plannet:{tmp_path / 'missing.pt'}", gym.make("Underactuated2R-v0"))
    with pytest.raises(ValueError, match=r"trained for K=0\.5"):
        load_policy(f"plannet:{saved / 'model.pt'}", gym.make("Underactuated2R-v0", K=1.0))
    (tmp_path / "model.pt").write_bytes(b"not a model")
    (tmp_path / "config.yaml").write_text((saved / "config.yaml").read_text())
    with pytest.raises(ValueError, match="cannot load"):
        load_policy(f"plannet:{tmp_path / 'model.pt'}", gym.make("Underactuated2R-v0"))


def test_bad_flags_write_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert plan_net.main(["--out", str(tmp_path / "x"), "--rounds", "-1"]) == 2
    assert "--rounds" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_relabel_keeps_a_demonstration_label_it_cannot_improve() -> None:
    import torch

    from controllers.arcs import solve

    torch.manual_seed(1)
    cfg = plan_net.PlanNetConfig(out="unused", net=(32,), fresh=0)
    rng = np.random.default_rng(3)
    x, g2 = plan_net._draw(rng, 10, 0.0)
    expert = solve(x, g2, 0.5, seed=0)
    x, g2 = x[expert.ok], g2[expert.ok]
    pool = (x, g2, expert.sign[expert.ok], expert.durations[expert.ok], np.ones(len(x), dtype=bool))
    net = plan_net._network(cfg, ArcConfig().arcs)  # untrained: its own maneuvers seldom land
    xs, gs, sign, d = plan_net.relabel(net, pool, cfg, ArcConfig(), 0, rng)
    assert len(xs) == len(x)  # every demonstration state keeps a label
    assert np.all(np.abs(final_state(xs, gs, sign, d, 0.5)).max(-1) < 1e-4)
