"""The cycle clone (training.cycle_clone): its segments, the experts' labels, the fit and a saved run."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.alignment import bang_bang_alignment
from controllers.arc_expert import goal_frame
from controllers.nilpotent import delta_dq2_eq9
from training.cycle_clone import expert as clone_expert
from training.cycle_clone import policy as clone_policy
from training.cycle_clone import train as clone_train
from training.cycle_clone.network import DT, K_DEFAULT, U_MAX, step
from training.cycle_clone.segments import fly
from training.harness.registry import make_policy
from training.harness.suites import draw_problems
from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import state_to_obs


def test_a_cycle_brings_the_base_back_and_moves_the_elbow_by_eq9() -> None:
    for q2, m, amp, sign in ((math.pi / 4, 5, 0.05, 1.0), (2.4, 3, 0.02, -1.0), (-0.6, 8, 0.01, 1.0)):
        seg = clone_expert.cycle(m, amp, sign)
        assert len(seg) == 8 * m and seg[0] == np.float32(sign * amp)
        x = np.array([[0.0, q2, 0.0, 0.0]])
        for a in seg:
            x = step(x, np.array([float(a) * U_MAX]))
        # the base is a double integrator and the cycle's first three moments vanish: back at rest, where it was
        assert abs(x[0, 0]) < 1e-12 and abs(x[0, 2]) < 1e-12
        want = delta_dq2_eq9(K_DEFAULT, q2, amp * U_MAX, 8 * m * DT)
        assert x[0, 3] == pytest.approx(want, rel=0.05)  # eq. (9) is the small-amplitude limit


def test_next_to_a_singular_line_a_moving_elbow_breaks_eq9_which_the_simulated_expert_does_not_use() -> None:
    # the simulated expert plans on the true model because eq. (9), read at the cycle's start, is wrong there
    def change(q2: float, v: float, m: int, amp: float) -> float:
        x = np.array([[0.0, q2, 0.0, v]])
        for a in clone_expert.cycle(m, amp, 1.0):
            x = step(x, np.array([float(a) * U_MAX]))
        return float(x[0, 3] - v)

    amp, T2 = 0.2, 1.0  # 2 rad/s^2, segments of 5 steps
    eq9 = delta_dq2_eq9(K_DEFAULT, 0.02, amp * U_MAX, T2)
    assert eq9 > 0.0 and change(0.02, 0.0, 5, amp) == pytest.approx(eq9, rel=0.05)  # at rest eq. 9 holds
    assert change(0.02, -0.05, 5, amp) < 0.0  # moving onto the line q2 = 0: the other sign
    near_half_pi = delta_dq2_eq9(K_DEFAULT, 1.55, amp * U_MAX, T2)
    assert change(1.55, -0.05, 5, amp) > 1.5 * near_half_pi  # moving away from q2 = pi/2: twice as much
    cfg = clone_expert.expert_config("simulated")
    assert cfg.planner == "model" and (cfg.T2_min, cfg.T2_max) == clone_expert.SIMULATED_T2


def test_segments_parse_into_coasts_cycles_and_pushes_and_nothing_else() -> None:
    assert clone_expert.parse_segment(np.zeros(17, np.float32)) == (0.0, 17.0, 0.0, 1.0)
    kind, m, amp, sign = clone_expert.parse_segment(clone_expert.cycle(4, 0.3, -1.0))  # type: ignore[misc]
    assert (kind, m, sign) == (1.0, 4.0, -1.0) and amp == pytest.approx(0.3)
    kind, k, amp, sign = clone_expert.parse_segment(clone_expert.push(3, 0.8, 1.0))  # type: ignore[misc]
    assert (kind, k, sign) == (2.0, 3.0, 1.0) and amp == pytest.approx(0.8)
    x = np.array([[0.0, 1.0, 0.0, 0.0]])
    for a in clone_expert.push(3, 0.8, 1.0):
        x = step(x, np.array([float(a) * U_MAX]))
    assert abs(x[0, 2]) < 1e-12 and x[0, 0] > 0.0  # a push ends with the base at rest, moved
    alignment = (bang_bang_alignment(0.4, 0.1, U_MAX, DT) / U_MAX).astype(np.float32)
    assert clone_expert.parse_segment(alignment) is None
    broken = clone_expert.cycle(2, 0.5, 1.0)
    broken[5] = 0.0
    assert clone_expert.parse_segment(broken) is None


@pytest.mark.parametrize("name", clone_expert.EXPERTS)
def test_the_expert_settles_from_the_state_alone_in_the_kinds_the_policy_names(name: str) -> None:
    x, g2 = draw_problems(np.random.default_rng(2), 12, 1.0)  # near goals at rest
    expert = clone_expert.CycleExpert(name)
    seen, goals, segments, share = fly(expert, x, g2, round(90.0 / DT))
    assert share >= 0.6  # the paper's design is slow: 87.5% of the README's random-goal episodes in 200 s
    rows, targets = clone_train.labels(seen, goals, segments)
    on = clone_expert.aligned(seen)
    assert len(rows) >= 0.95 * on.sum() > 20  # with the base aligned, the expert plans coasts, cycles, pushes
    assert {0.0, 1.0} <= set(np.unique(targets[:, 0])) <= {0.0, 1.0, 2.0}
    # off the aligned set the label is the fixed alignment, landing the base exactly
    off = np.flatnonzero(~on)[:5]
    for i in off:
        want = (bang_bang_alignment(float(seen[i, 0]), float(seen[i, 2]), U_MAX, DT) / U_MAX).astype(np.float32)
        assert np.array_equal(segments[i], want)


def test_the_line_fraction_moves_random_goals_next_to_the_singular_lines_and_only_them(tmp_path: Path) -> None:
    suites = draw_problems(np.random.default_rng(5), 400, 0.25)
    plain = clone_train.draw(np.random.default_rng(5), 400, clone_policy.CycleCloneConfig(out="unused"))
    assert all(np.array_equal(a, b) for a, b in zip(suites, plain, strict=True))  # 0: the suites' own draw
    cfg = clone_policy.CycleCloneConfig(out="unused", line_fraction=1.0)
    x, g2 = clone_train.draw(np.random.default_rng(5), 400, cfg)
    near = (x[:, 2] == 0.0) & (x[:, 3] == 0.0)
    assert 50 < near.sum() < 150 and np.array_equal(g2[near], suites[1][near])  # near goals at rest stay
    to_line = np.abs(wrap_angle(g2[~near] - np.round(g2[~near] / (math.pi / 2)) * (math.pi / 2)))
    assert to_line.max() <= clone_policy.LINE_BAND + 1e-12 and to_line.std() > 0.03
    lines = np.round(g2[~near] / (math.pi / 2)).astype(int) % 4
    assert set(lines.tolist()) == {0, 1, 2, 3}  # all four lines
    assert clone_train.main(["--out", str(tmp_path / "run"), "--line-fraction", "1.5"]) == 2
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_the_fit_recovers_a_known_coast_or_cycle_planner() -> None:
    import torch

    torch.manual_seed(0)
    cfg = clone_policy.CycleCloneConfig(out="unused", net=(64, 64))
    x, g2 = draw_problems(np.random.default_rng(0), 3000, 1.0)
    x[:, 0] = x[:, 2] = 0.0

    # cycles where the elbow is ahead of its goal, of 2 + |dq2| * 20 steps a segment and amplitude 0.2 |e2|;
    # else coasts of 5 + 100 |e2| steps
    def targets(x: np.ndarray, g2: np.ndarray) -> np.ndarray:
        e2, v = np.angle(np.exp(1j * (x[:, 1] - g2))), x[:, 3]
        ahead = e2 > 0
        length = np.where(ahead, 2.0 + np.round(np.abs(v) * 20.0), 5.0 + np.round(100.0 * np.abs(e2)))
        return np.stack([ahead.astype(float), length, 0.2 * np.abs(e2), np.sign(v + 1e-9)], -1)

    net = clone_policy.network_for(cfg)
    clone_train.fit(net, x, g2, targets(x, g2), cfg, 300, seed=0)
    xt, gt = draw_problems(np.random.default_rng(1), 300, 1.0)
    xt[:, 0] = xt[:, 2] = 0.0
    want = targets(xt, gt)
    got = [clone_expert.parse_segment(s) for s in clone_policy.CyclePlanner(net)(xt, gt)]
    clear = np.abs(np.angle(np.exp(1j * (xt[:, 1] - gt)))) > 0.03  # away from the kind's jump at e2 = 0
    kinds = np.array([g[0] for g in got])  # type: ignore[index]
    assert np.mean(kinds[clear] == want[clear, 0]) > 0.95
    both = clear & (kinds == want[:, 0]) & (want[:, 0] == 1.0)
    amps = np.array([g[2] for g in got])  # type: ignore[index]
    assert np.median(np.abs(amps[both] / want[both, 2] - 1.0)) < 0.1


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("cycleclone") / "run"
    args = ["--out", str(out), "--episodes", "3", "--rounds", "1", "--round-episodes", "2", "--epochs", "1"]
    assert clone_train.main([*args, "--horizon", "3", "--net", "32"]) == 0
    return out / "model.pt"


def test_a_saved_run_aligns_then_plays_its_segments_through_the_harness(saved: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"cycleclone:{saved}", env)
    obs = np.stack([env.reset(seed=s)[0] for s in range(3)])
    x, goal2 = goal_frame(obs)
    assert not clone_expert.aligned(x).any()  # random starts: the base is off, so the fixed alignment comes first
    segs = clone_policy.CyclePlanner(policy.net)(x, goal2)
    first, _ = policy.predict(obs, episode_start=np.ones(3, dtype=bool))
    assert np.array_equal(first[:, 0], [s[0] for s in segs])
    for j in range(3):
        want = bang_bang_alignment(float(x[j, 0]), float(x[j, 2]), U_MAX, DT) / U_MAX
        assert first[j, 0] == np.float32(np.clip(want[0], -1.0, 1.0))
    later, _ = policy.predict(obs * 0.5)  # within a segment the observation is not read
    for j, s in enumerate(segs):
        if len(s) > 1:
            assert later[j, 0] == s[1]
    # with the base aligned the network names a coast or a cycle, never anything else
    aligned_x = x.copy()
    aligned_x[:, 0] = aligned_x[:, 2] = 0.0
    named = clone_policy.CyclePlanner(policy.net)(aligned_x, goal2)
    assert all(clone_expert.parse_segment(s) is not None for s in named)


def test_bad_input_and_foreign_files_are_refused(saved: Path, tmp_path: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"cycleclone:{saved}", env)
    obs, _ = env.reset(seed=0)
    policy.predict(obs)
    cursor = policy._cursor.copy()
    with pytest.raises(ValueError, match="finite"):
        policy.predict(np.full(10, np.nan))
    assert np.array_equal(policy._cursor, cursor)
    with pytest.raises(ValueError, match="no cycle clone model"):
        make_policy(f"cycleclone:{tmp_path / 'missing.pt'}", env)
    (tmp_path / "model.pt").write_bytes(b"not a model")
    (tmp_path / "config.yaml").write_text(saved.with_name("config.yaml").read_text())
    with pytest.raises(ValueError, match="cannot load"):
        make_policy(f"cycleclone:{tmp_path / 'model.pt'}", env)
    with pytest.raises(ValueError, match="trained for K"):
        make_policy(f"cycleclone:{saved}", gym.make("Underactuated2R-v0", K=1.0))
    assert clone_train.main(["--out", str(tmp_path / "x"), "--epochs", "0"]) == 2
    with pytest.raises(SystemExit):
        clone_train.main(["--out", str(tmp_path / "x"), "--expert", "oracle"])
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="expert must be one of"):
        clone_expert.expert_config("oracle")
    with pytest.raises(ValueError, match="expert must be one of"):
        make_policy("cycleexpert:oracle", env)
    with pytest.raises(ValueError, match="plan for K"):
        make_policy("cycleexpert:simulated", gym.make("Underactuated2R-v0", K=1.0))


def test_the_expert_as_a_policy_plays_the_segments_it_labels() -> None:
    env = gym.make("Underactuated2R-v0")
    policy = make_policy("cycleexpert:simulated", env)
    goal = np.array([0.4, -0.9])
    obs = state_to_obs([0.4, -0.3, 0.0, 0.05], goal)  # the base aligned on its goal, the elbow moving
    want = clone_expert.CycleExpert("simulated")(*goal_frame(obs[None]))[0]
    got = [policy.predict(obs, episode_start=np.array([k == 0]))[0][0] for k in range(len(want))]
    assert clone_expert.parse_segment(want) is not None and np.array_equal(np.array(got, np.float32), want)


def test_goal_crossings_count_only_slow_approaches_with_the_base_aligned_and_forget_on_reset() -> None:
    memory = clone_expert.GoalCrossings(0.6)
    memory.reset(3)
    rows = np.arange(3)
    goal2 = np.array([1.0, 1.0, -3.1])

    def at(e2: list[float], dq2: list[float], base_off: bool = False) -> np.ndarray:
        x = np.zeros((3, 4))
        x[:, 1] = wrap_angle(goal2 + np.array(e2))
        x[:, 3] = dq2
        x[:, 0] = 0.3 if base_off else 0.0
        return memory.observe(x, goal2, rows)

    assert np.array_equal(at([0.1, 0.1, 0.1], [0.0, 0.0, 0.0]), np.ones(3))  # first sighting: nothing crossed
    at([-0.1, -0.1, -0.1], [0.01, 0.2, 0.01], base_off=False)  # row 1 too fast: not an approach
    assert np.array_equal(memory.count, [1, 0, 1])  # row 2 crosses its goal across q2 = +-pi
    at([0.1, 0.1, 0.1], [0.0, 0.0, 0.0], base_off=True)  # the base off: not counted
    values = at([0.8, 0.1, 0.1], [0.0, 0.0, 0.0])  # row 0 far from the goal: not counted either
    # row 1 was last seen slow on the + side, so it has not crossed; row 2 is back on the + side: twice
    assert np.array_equal(memory.count, [1, 0, 2]) and values == pytest.approx([0.6, 1.0, 0.36])
    memory.reset(3, np.array([2]))
    assert np.array_equal(memory.count, [1, 0, 0])


def test_a_memory_run_carries_its_memory_through_flights_and_the_harness(tmp_path: Path) -> None:
    out = tmp_path / "run"
    args = ["--out", str(out), "--episodes", "3", "--rounds", "1", "--round-episodes", "2", "--epochs", "1"]
    assert clone_train.main([*args, "--horizon", "3", "--net", "32", "--memory", "--expert", "simulated"]) == 0
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"cycleclone:{out / 'model.pt'}", env)
    planner = policy.planner
    assert isinstance(planner.memory, clone_expert.GoalCrossings) and planner.net[0].in_features == 18
    x, g2 = draw_problems(np.random.default_rng(4), 4, 1.0)
    seen, _, _, _ = fly(clone_expert.CycleExpert("simulated", memory=True), x, g2, 200)
    assert seen.shape[1] == 5 and set(np.unique(seen[:, 4])) <= {0.6**k for k in range(10)}
    obs = np.stack([env.reset(seed=s)[0] for s in range(2)])
    policy.predict(obs, episode_start=np.ones(2, dtype=bool))
    planner.memory.count[:] = 3
    policy.predict(obs, episode_start=np.array([True, False]))  # a new episode forgets its row only
    assert list(planner.memory.count) == [0, 3]
    expert = make_policy("cycleexpert:simulated+memory", env)
    assert isinstance(expert.planner.memory, clone_expert.GoalCrossings)
