"""Action chunking (training.chunking): the expert's segments, the features, the fit, and a saved run."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.arc_expert import goal_frame
from training import chunking
from training.plan_net import _draw
from training.policies import load_policy


def test_the_expert_reaches_the_goal_planning_from_the_state_alone() -> None:
    # a fresh memory at every decision point: if the reference needed what it remembers, this would fail
    cfg = chunking.ChunkConfig(out="unused")
    x, g2 = _draw(np.random.default_rng(3), 8, 0.25)
    expert = chunking.SegmentExpert(cfg)
    seen, goals, segments, share = chunking.fly(expert, x, g2, round(60.0 / 0.025))
    assert share >= 0.75
    assert seen.shape[1] == 4 and len(goals) == len(seen) == len(segments) > 8
    # the label of a decision point is the segment that was flown from it
    again = expert(seen[:50], goals[:50])
    assert all(np.array_equal(a, b) for a, b in zip(again, segments[:50], strict=True))


def test_the_scaled_features_do_not_change_under_the_dilation() -> None:
    state = np.array([[0.02, 1.0 + 3e-4, -0.01, 2e-4]])
    goal2 = np.array([1.0])
    lam = 0.1
    small = np.array([[0.02 * lam, 1.0 + 3e-4 * lam**2, -0.01 * lam, 2e-4 * lam**2]])
    f, g = chunking.features(state, goal2), chunking.features(small, goal2)
    assert f.shape == (1, 17)
    assert np.allclose(f[0, 12:16], g[0, 12:16], rtol=1e-6)
    assert math.isclose(f[0, 16] - g[0, 16], -math.log10(lam), rel_tol=1e-9)
    assert not np.allclose(f[0, :12], g[0, :12])  # the raw part does see the scale


def test_runs_rebuild_the_segments() -> None:
    segs = [np.array([0.5, 0.5, -0.25], np.float32), np.zeros(3, np.float32), np.array([-1e-3], np.float32)]
    log_amp, dur, val, mask = chunking._targets(segs)
    assert dur[0, :3].tolist() == [2.0, 1.0, 0.0] and mask[0].sum() == 2
    assert dur[1, 0] == 3.0 and np.exp(log_amp[1]) == pytest.approx(chunking._FLOOR)
    for j, s in enumerate(segs):
        rebuilt = chunking.expand(dur[j], np.exp(log_amp[j]) * val[j], 160)
        assert np.allclose(rebuilt, s, atol=chunking._FLOOR)


def test_a_run_boundary_inside_a_step_keeps_the_integral() -> None:
    durations, values = np.array([2.25, 1.5, 0.0]), np.array([0.8, -0.4, 1.0])
    actions = chunking.expand(durations, values, 160)
    assert len(actions) == 4  # 3.75 steps: the last, three quarters covered, is kept
    assert actions[2] == pytest.approx(0.25 * 0.8 + 0.75 * -0.4)
    assert actions.sum() == pytest.approx(float(durations @ values), abs=1e-6)
    assert len(chunking.expand(np.array([500.0]), np.array([0.1]), 160)) == 160
    assert len(chunking.expand(np.zeros(3), np.zeros(3), 160)) == 1


@pytest.mark.slow
def test_the_fit_recovers_a_known_segment_planner() -> None:
    import torch

    torch.manual_seed(0)
    cfg = chunking.ChunkConfig(out="unused", net=(64, 64), epochs=200, batch_size=256)
    x, g2 = _draw(np.random.default_rng(0), 2000, 0.0)

    # a planner of the state: a bang of 3 steps then a coast of 1 + 4 |e1| steps; amplitude exp(-|e1|) / 2,
    # the bang's sign that of e1
    def planner(x: np.ndarray) -> list[np.ndarray]:
        out = []
        for a in x[:, 0]:
            seg = np.zeros(3 + 1 + round(4 * abs(a)))
            seg[:3] = 0.5 * math.exp(-abs(a)) * np.sign(a)
            out.append(seg.astype(np.float32))
        return out

    net = chunking._network(cfg)
    chunking._fit(net, x, g2, planner(x), cfg, cfg.epochs, seed=0)
    xt, gt = _draw(np.random.default_rng(1), 200, 0.0)
    pred, want = chunking.predict_segments(net, xt, gt, cfg.max_len), planner(xt)
    assert np.mean([abs(len(p) - len(w)) <= 1 for p, w in zip(pred, want, strict=True)]) > 0.9
    first, clear = np.array([p[0] for p in pred]), np.abs(xt[:, 0]) > 0.3  # clear of the sign's jump at e1 = 0
    assert np.median(np.abs(first / np.array([w[0] for w in want]) - 1)[clear]) < 0.1


def test_the_expert_labels_agree_with_themselves_and_not_nearby() -> None:
    cfg = chunking.ChunkConfig(out="unused")
    x, g2 = _draw(np.random.default_rng(4), 6, 0.25)
    seen, goals, _, _ = chunking.fly(chunking.SegmentExpert(cfg), x, g2, round(20.0 / 0.025))
    figures = chunking.consistency(chunking.SegmentExpert(cfg), seen[:60], goals[:60], (1e-12, 0.1), seed=0)
    assert figures[1e-12].mean() >= 0.95  # a label is a function of the state
    assert figures[0.1].mean() < figures[1e-12].mean()  # and a 10% change of the state changes it


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("chunk") / "run"
    args = ["--out", str(out), "--episodes", "3", "--rounds", "1", "--round-episodes", "2", "--epochs", "1"]
    assert chunking.main([*args, "--horizon", "2", "--net", "32"]) == 0
    return out / "model.pt"


def test_a_saved_run_plays_its_segments_through_the_harness(saved: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    policy = load_policy(f"chunk:{saved}", env)
    obs = np.stack([env.reset(seed=s)[0] for s in range(3)])
    x, goal2 = goal_frame(obs)
    segs = chunking.predict_segments(policy.net, x, goal2, 160)
    first, _ = policy.predict(obs, episode_start=np.ones(3, dtype=bool))
    assert np.array_equal(first[:, 0], [s[0] for s in segs])
    # within a segment the observation is not read: later steps follow the plan made at its start
    later, _ = policy.predict(np.zeros_like(obs) + obs[:, :] * 0.5)
    for j, s in enumerate(segs):
        if len(s) > 1:
            assert later[j, 0] == s[1]


def test_bad_input_is_refused(saved: Path, tmp_path: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    policy = load_policy(f"chunk:{saved}", env)
    obs, _ = env.reset(seed=0)
    policy.predict(obs)
    cursor = policy._cursor.copy()
    with pytest.raises(ValueError, match="finite"):
        policy.predict(np.full(10, np.nan))
    assert np.array_equal(policy._cursor, cursor)
    with pytest.raises(ValueError, match="no chunking model"):
        load_policy(f"chunk:{tmp_path / 'missing.pt'}", env)
    (tmp_path / "model.pt").write_bytes(b"not a model")
    (tmp_path / "config.yaml").write_text(saved.with_name("config.yaml").read_text())
    with pytest.raises(ValueError, match="cannot load"):
        load_policy(f"chunk:{tmp_path / 'model.pt'}", env)
    with pytest.raises(ValueError, match="trained for K"):
        load_policy(f"chunk:{saved}", gym.make("Underactuated2R-v0", K=1.0))
    assert chunking.main(["--out", str(tmp_path / "x"), "--epochs", "0"]) == 2
