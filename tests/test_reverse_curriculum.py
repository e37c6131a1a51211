"""The reverse curriculum: starts on the expert's maneuvers that really land, the pooled env, widening, training."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest
import yaml
from stable_baselines3 import PPO

from controllers.arc_expert import ExpertConfig
from controllers.arcs import sampled_inputs
from training.reverse_curriculum import (
    HOLD_STEPS,
    PooledStartsVecEnv,
    StartCurriculum,
    collect_starts,
    load_starts,
    main,
)
from training.train import main as train_main
from training.vec_env import NativeVecEnv
from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle
from underactuated_env.env import DEFAULT_DT
from underactuated_env.params import DEFAULT_K


@pytest.fixture(scope="module")
def start_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("starts") / "starts.npz"
    assert main(["--episodes", "3", "--seed", "3", "--horizon", "1.5", "--out", str(out)]) == 0
    return out


def test_every_start_is_its_remaining_time_of_bang_bang_from_the_goal_at_rest(start_file: Path) -> None:
    """Replaying each stored maneuver from its state, as the env applies it, lands on the goal at rest: to
    rounding for most, within the expert's re-plan threshold (a plan it keeps flying) for every one."""
    data = load_starts(start_file)
    rng = np.random.default_rng(0)
    rows = rng.choice(len(data["state"]), size=40, replace=False)
    x, g2 = data["state"][rows].copy(), data["goal2"][rows]
    np.testing.assert_allclose(data["remaining"][rows], data["durations"][rows].sum(-1))
    steps = int(np.ceil(data["remaining"][rows].max() / DEFAULT_DT)) + 1
    u = sampled_inputs(data["sign"][rows], data["durations"][rows], 9.8, DEFAULT_DT, steps)
    for k in range(steps):
        x = integrator.step(x, u[:, k], np.full(len(x), DEFAULT_K), DEFAULT_DT)
    errors = np.stack([wrap_angle(x[:, 0]), wrap_angle(x[:, 1] - g2), x[:, 2], x[:, 3]], -1)
    worst = np.abs(errors).max(-1)
    assert np.median(worst) < 1e-9 and worst.max() < ExpertConfig().replan_error


def test_starts_are_deterministic_and_bad_files_are_refused(start_file: Path, tmp_path: Path) -> None:
    again = collect_starts(3, 3, 1.5)
    first = load_starts(start_file)
    for key, value in again.items():
        np.testing.assert_array_equal(value, first[key])
    with pytest.raises(ValueError, match="no start file"):
        load_starts(tmp_path / "missing.npz")
    (tmp_path / "bad.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="cannot read"):
        load_starts(tmp_path / "bad.npz")
    assert main(["--episodes", "2", "--out", str(tmp_path / "starts.txt")]) == 2
    assert not (tmp_path / "starts.txt").exists()


def test_pooled_env_starts_on_the_file_within_the_lead_and_keeps_its_own_draws_at_full_share(
    start_file: Path,
) -> None:
    pool = load_starts(start_file)
    lead = float(np.quantile(pool["remaining"], 0.3))
    env = PooledStartsVecEnv(32, starts=pool, lead=lead, seed=4, max_episode_steps=400)
    env.reset()
    state, goal = env.venv.state, env.venv.goal
    assert env.venv.max_episode_steps == int(np.ceil(lead / DEFAULT_DT)) + HOLD_STEPS
    frame = np.column_stack([wrap_angle(state[:, 0] - goal[:, 0]), state[:, 1:]])
    for row, g2 in zip(frame, goal[:, 1], strict=True):  # each start is a stored state, base turned
        match = np.flatnonzero(np.all(np.isclose(pool["state"], row, atol=1e-12), -1) & (pool["goal2"] == g2))
        assert len(match) and pool["remaining"][match].min() <= lead
    # widening: lead x1.3 until it covers the file, then own draws, then the configured time limit
    while env.lead < env.longest:
        before = env.lead
        env.widen()
        assert env.lead == pytest.approx(1.3 * before)
    for _ in range(10):
        env.widen()
    assert env.own_share == 1.0 and env.venv.max_episode_steps == 400
    own = PooledStartsVecEnv(32, starts=pool, lead=lead, seed=4, max_episode_steps=400)
    own.own_share = 1.0  # every start is the vector env's own draw, as without the pool
    plain = NativeVecEnv(32, seed=4, max_episode_steps=400)
    np.testing.assert_array_equal(own.reset(), plain.reset())


def test_curriculum_widens_only_past_the_threshold(start_file: Path) -> None:
    pool = load_starts(start_file)

    env = PooledStartsVecEnv(4, starts=pool, lead=0.25, seed=0)

    class Model:  # what the callback reads of an SB3 model
        ep_success_buffer: ClassVar[list[bool]] = []
        logger = type("Logger", (), {"record": lambda *args: None})()

        def get_env(self) -> PooledStartsVecEnv:
            return env

    cb = StartCurriculum(threshold=0.6)
    cb.model = Model()  # type: ignore[assignment]
    Model.ep_success_buffer = [True] * 50 + [False] * 50
    cb._on_rollout_end()
    assert env.lead == 0.25
    Model.ep_success_buffer = [True] * 70 + [False] * 30
    cb._on_rollout_end()
    assert env.lead == pytest.approx(0.325) and Model.ep_success_buffer == []


def test_training_with_the_start_curriculum_records_it_and_reloads(start_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "rc"
    args = ["--algo", "ppo", "--total-timesteps", "1024", "--n-envs", "16", "--vec-env", "native"]
    args += ["--start-curriculum", f"{start_file}:0.5:0.6", "--out", str(out), "--no-progress-bar"]
    args += ["--env-wrapper", "underactuated_env.wrappers.GoalRelativeObservation", "--eval-freq", "512"]
    args += ["--eval-episodes", "1", "--env-kwargs", "max_episode_steps=40"]
    args += ["--hyperparams", "n_steps=64", "batch_size=64", "n_epochs=1"]
    assert train_main(args) == 0
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["start_curriculum"] == {"path": str(start_file), "lead": 0.5, "threshold": 0.6}
    assert PPO.load(out / "model.zip", device="cpu").num_timesteps == 1024
    bad = [*args[:7], "dummy", *args[8:]]  # --vec-env dummy
    bad[bad.index("--out") + 1] = str(tmp_path / "bad")
    assert train_main(bad) == 2
    assert not (tmp_path / "bad").exists()
