"""The learned planner with a memory (training.plan_track): labels, the flight, a saved run, bad input."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.arc_expert import goal_frame
from controllers.arcs import ArcConfig, final_state, sampled_inputs
from training import plan_track
from training.plan_net import DT, K_DEFAULT, PlanNetConfig, _draw, _network, predict_plan
from training.policies import load_policy

ARCS = ArcConfig()


def _planner(seed: int = 0) -> object:
    import torch

    torch.manual_seed(seed)
    return _network(PlanNetConfig(out=""), ARCS.arcs).eval()


def _still_tracker() -> plan_track.Tracker:
    """A tracker whose network says: no correction, never give up."""
    import torch

    net = plan_track.Tracker.build((8,), ARCS.arcs)
    with torch.no_grad():
        net[-1].weight.zero_()
        net[-1].bias.zero_()
    return plan_track.Tracker(net, ARCS.arcs)


def test_nearest_solutions_land() -> None:
    x, g2 = _draw(np.random.default_rng(4), 12, 0.25)
    sign, d, ok = plan_track.nearest_solutions(_planner(), x, g2, ARCS, restarts=4, seed=0)
    assert ok.mean() >= 0.5
    err = np.abs(final_state(x[ok], g2[ok], sign[ok], d[ok], K_DEFAULT, ARCS)).max(-1)
    assert err.max() < 1e-7
    assert set(np.unique(sign)) <= {-1.0, 1.0}


def test_with_no_correction_the_flight_plays_the_planners_maneuver_open_loop() -> None:
    planner = _planner(1)
    x, g2 = _draw(np.random.default_rng(5), 6, 0.0)
    sign, d = predict_plan(planner, x, g2, ARCS.arcs)
    steps = 30
    expected = sampled_inputs(sign, d, ARCS.level, DT, steps)
    flight = plan_track.Flight(planner)
    tracker = _still_tracker()
    state = x.copy()
    got = []
    for k in range(steps):
        got.append(flight.step(state, g2, tracker, np.full(len(x), k == 0)))
        state = plan_track._step(state, got[-1])
    flown = np.stack(got, -1)
    # the memory keeps the maneuver: each period applies the plan's average input over that period
    # (until a maneuver ends and the next is planned from where the arm is then)
    within = np.arange(steps)[None] * DT < d.sum(-1)[:, None] - DT
    assert within.sum() > 20
    assert np.allclose(flown[within], expected[within], atol=1e-9)


def test_a_tracker_that_gives_up_makes_the_planner_plan_again() -> None:
    import torch

    planner = _planner(2)
    tracker = _still_tracker()
    with torch.no_grad():
        tracker.net[-1].bias[-1] = 5.0  # the give-up logit
    x, g2 = _draw(np.random.default_rng(6), 4, 0.0)
    flight = plan_track.Flight(planner)
    later = np.zeros(len(x), dtype=bool)
    flight.step(x, g2, tracker, ~later)
    moved = plan_track._step(x, flight.step(x, g2, tracker, later))
    u = flight.step(moved, g2, tracker, later)
    sign, d = predict_plan(planner, moved, g2, ARCS.arcs)
    assert np.allclose(u, sampled_inputs(sign, d, ARCS.level, DT, 1)[:, 0])


def test_the_first_rounds_labels_are_the_experts_refits_of_the_memory() -> None:
    cfg = plan_track.TrackConfig(out="unused", episodes=3, horizon=0.5, noise=0.0)
    flight = plan_track.Flight(_planner(3))
    data, shares = plan_track.fly(flight, cfg, np.random.default_rng(0), None)
    x, g2, sign, d, fixed, give_up = data
    assert len(x) == len(g2) == len(fixed) == len(give_up) > 20
    again, _ = plan_track.expert_track(ARCS, cfg)(x[:10], g2[:10], sign[:10], d[:10])
    assert np.array_equal(again, fixed[:10])
    assert set(shares) == {"within_0.05", "within_1e-3"}


@pytest.mark.slow
def test_a_saved_run_acts_through_the_harness_as_its_networks_say(tmp_path: Path) -> None:
    cfg = plan_track.TrackConfig(out=str(tmp_path), rounds=0, episodes=4, horizon=0.5, epochs=1)
    planner = _planner(4)
    tracker = plan_track.Tracker.build(cfg.net, ARCS.arcs)
    plan_track.save(tmp_path, cfg, planner, tracker, [], "test")
    env = gym.make("Underactuated2R-v0")
    policy = load_policy(f"plantrack:{tmp_path / 'model.pt'}", env)
    same = plan_track.PlanTrackPolicy(planner, tracker)
    obs, _ = env.reset(seed=11)
    for k in range(40):
        a, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        b, _ = same.predict(obs, episode_start=np.array([k == 0]))
        assert np.array_equal(a, b)
        obs, *_ = env.step(a)
    x, _ = goal_frame(obs)
    assert np.isfinite(x).all()


def test_bad_files_and_flags_are_refused(tmp_path: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    with pytest.raises(ValueError, match="no plan-track model"):
        load_policy(f"plantrack:{tmp_path / 'model.pt'}", env)
    (tmp_path / "model.pt").write_bytes(b"not a model")
    (tmp_path / "config.yaml").write_text("run: {out: x}\n")
    with pytest.raises(ValueError, match="cannot load the plan-track model"):
        load_policy(f"plantrack:{tmp_path / 'model.pt'}", env)
    other = gym.make("Underactuated2R-v0", K=1.0)
    with pytest.raises(ValueError, match=r"trained for K=0\.5"):
        load_policy(f"plantrack:{tmp_path / 'model.pt'}", other)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert plan_track.main(["--out", str(tmp_path / "run"), "--noise", "2"]) == 2
    assert plan_track.main(["--out", str(tmp_path / "run"), "--rounds", "-1"]) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written


def test_precision_of_a_tracker_that_corrects_nothing_is_the_labels_own_correction() -> None:
    rng = np.random.default_rng(8)
    x, g2 = _draw(rng, 40, 0.25)
    sign = np.where(rng.random(40) < 0.5, 1.0, -1.0)
    d = rng.uniform(0.0, 0.5, (40, ARCS.arcs))
    fixed = d + rng.normal(0.0, 2e-3, d.shape)
    give_up = rng.random(40) < 0.3
    p = plan_track.precision(_still_tracker(), (x, g2, sign, d, fixed, give_up))
    keep = ~give_up
    assert p["tracker_error_ms"] == pytest.approx(p["label_correction_ms"])
    assert p["label_correction_ms"] == pytest.approx(np.median(np.abs(fixed - d)[keep].max(-1)) * 1e3)
    assert p["give_up_agreement"] == pytest.approx(1.0 - give_up.mean())  # it never gives up
