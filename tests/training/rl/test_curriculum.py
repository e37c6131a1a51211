"""The RL aids: goal-distance curriculum, goal-relative observations, and agents trained behind them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_util import make_vec_env

import underactuated_env  # noqa: F401
from training.harness.registry import make_policy
from training.rl.curriculum import curriculum_goal_range, parse_curriculum
from training.rl.sb3_policies import ActionScaledPolicy, TransformedPolicy
from training.rl.train import main
from underactuated_env import Underactuated2REnv, dynamics, state_to_obs
from underactuated_env.wrappers import GoalRelativeObservation, goal_relative, load_wrapper


def test_goal_range_draws_goals_near_the_start() -> None:
    env = Underactuated2REnv(goal_range=0.2)
    for seed in range(200):
        _, info = env.reset(seed=seed)
        err = dynamics.wrap_angle(info["state"][:2] - info["goal"])
        assert np.all(np.abs(err) <= 0.2 + 1e-12)
    env.reset(seed=0, options={"state": [3.1, -3.1, 0.0, 0.0]})  # relative to a given start too
    assert np.all(np.abs(dynamics.wrap_angle(env.state[:2] - env.goal)) <= 0.2 + 1e-12)
    env.set_goal_range(None)
    far = [np.abs(dynamics.wrap_angle(env.reset(seed=s)[1]["state"][:2] - env.goal)).max() for s in range(50)]
    assert max(far) > 1.0


def test_goal_range_is_the_same_in_the_vector_env_and_through_sb3() -> None:
    venv = gym.make_vec("Underactuated2R-v0", num_envs=3, vectorization_mode="vector_entry_point", goal_range=0.3)
    obs, _ = venv.reset(seed=10)
    for i in range(3):
        single = gym.make("Underactuated2R-v0", goal_range=0.3)
        np.testing.assert_array_equal(obs[i], single.reset(seed=10 + i)[0])
    sb3_env = make_vec_env("Underactuated2R-v0", n_envs=2, seed=0)
    sb3_env.env_method("set_goal_range", 0.05)
    assert sb3_env.get_attr("goal_range") == [0.05, 0.05]
    with pytest.raises(ValueError, match="goal_range"):
        Underactuated2REnv(goal_range=-1.0)


def test_success_bonus_is_paid_on_every_step_inside_the_tolerances() -> None:
    kwargs: dict[str, Any] = {"angle_tolerance": 0.05, "velocity_tolerance": 0.05, "terminate_on_success": False}
    plain = Underactuated2REnv(**kwargs)
    bonus = Underactuated2REnv(success_bonus=2.5, **kwargs)
    start = {"state": [0.0, 0.3, 0.0, 0.0], "goal": [0.0, 0.3]}
    venv = gym.make_vec(
        "Underactuated2R-v0", num_envs=1, vectorization_mode="vector_entry_point", success_bonus=2.5, **kwargs
    )
    venv.reset(seed=0, options=start)
    for env in (plain, bonus):
        env.reset(seed=0, options=start)
    inside = 0
    for k in range(60):
        a = np.array([0.0 if k < 10 else 0.3], dtype=np.float32)  # at rest on the goal, then away
        _, r0, *_ = plain.step(a)
        _, r1, _, _, info = bonus.step(a)
        _, rv, *_ = venv.step(a[None, :])
        assert r1 == pytest.approx(float(r0) + (2.5 if info["is_success"] else 0.0), abs=1e-12)
        assert rv[0] == pytest.approx(r1, abs=1e-9)
        inside += info["is_success"]
    assert inside == 10


def test_init_velocity_range_setter() -> None:
    env = Underactuated2REnv()
    env.set_init_velocity_range(0.0)
    assert np.all(env.reset(seed=1)[1]["state"][2:] == 0.0)
    with pytest.raises(ValueError, match="init_velocity_range"):
        env.set_init_velocity_range(100.0)


def test_curriculum_schedule() -> None:
    cur = parse_curriculum("0.1:3.2:0.5")
    assert curriculum_goal_range(cur, 0.0) == pytest.approx(0.1)
    assert curriculum_goal_range(cur, 0.25) == pytest.approx(1.65)
    assert curriculum_goal_range(cur, 0.5) is None  # reached pi: goals anywhere
    assert curriculum_goal_range(parse_curriculum([0.1, 1.0, 0.5]), 0.9) == pytest.approx(1.0)
    assert parse_curriculum("success:0.05:3.2:0.5") == {"mode": "success", "start": 0.05, "end": 3.2, "threshold": 0.5}
    assert parse_curriculum(parse_curriculum("success:0.05:3.2:0.5")) == parse_curriculum("success:0.05:3.2:0.5")
    for bad in ("1:2", "a:b:c", "2:1:0.5", "0.1:1:0", "success:0.1:1"):
        with pytest.raises(ValueError, match="curriculum"):
            parse_curriculum(bad)


def test_success_gated_curriculum_grows_only_on_success() -> None:
    from training.rl.curriculum import GoalCurriculum

    cb = GoalCurriculum(parse_curriculum("success:0.1:1.0:0.5"), 1000)
    from stable_baselines3.common.logger import Logger

    cb.model = type("Model", (), {"logger": Logger(folder=None, output_formats=[])})()
    cb.outcomes = [False] * 64
    assert cb._target() == pytest.approx(0.1)
    cb.outcomes = [True] * 40 + [False] * 24
    assert cb._target() == pytest.approx(0.125) and cb.outcomes == []
    cb.outcomes = [True] * 10  # too few episodes at the new range
    assert cb._target() == pytest.approx(0.125)
    cb.level = 0.9
    cb.outcomes = [True] * 64
    assert cb._target() == pytest.approx(1.0)  # capped at END


def test_goal_relative_observation_is_invariant_to_rotating_the_arm() -> None:
    rng = np.random.default_rng(0)
    state = rng.uniform(-3, 3, (50, 4))
    goal = rng.uniform(-3, 3, (50, 2))
    rel = goal_relative(state_to_obs(state, goal))
    turn = rng.uniform(-3, 3, (50, 1))
    state2, goal2 = state.copy(), goal.copy()
    state2[:, :1] += turn
    goal2[:, :1] += turn
    np.testing.assert_allclose(goal_relative(state_to_obs(state2, goal2)), rel, atol=2e-6)
    e = dynamics.wrap_angle(state[:, :2] - goal)
    np.testing.assert_allclose(rel[:, 0], np.cos(e[:, 0]), atol=2e-6)
    np.testing.assert_allclose(rel[:, 3], np.sin(e[:, 1]), atol=2e-6)
    np.testing.assert_allclose(rel[:, 8], np.hypot(e[:, 0], e[:, 1]) / np.pi, atol=2e-6)
    env = GoalRelativeObservation(gym.make("Underactuated2R-v0"))
    obs, _ = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    base: Any = env.unwrapped
    np.testing.assert_array_equal(obs, GoalRelativeObservation.transform(base._obs(), env))


def test_load_wrapper_errors() -> None:
    assert load_wrapper("underactuated_env.wrappers.GoalRelativeObservation") is GoalRelativeObservation
    with pytest.raises(ValueError, match="importable"):
        load_wrapper("underactuated_env.wrappers.Nope")
    with pytest.raises(ValueError, match=r"not a gymnasium\.Wrapper"):
        load_wrapper("underactuated_env.wrappers.goal_relative")


def test_agent_trained_behind_wrapper_and_curriculum_is_evaluated_on_the_plain_env(tmp_path: Path) -> None:
    out = tmp_path / "ppo"
    args = ["--algo", "ppo", "--total-timesteps", "256", "--seed", "1", "--out", str(out), "--n-envs", "2"]
    args += ["--env-wrapper", "underactuated_env.wrappers.GoalRelativeObservation"]
    args += ["--goal-curriculum", "success:0.1:1.0:0.5", "--eval-freq", "128", "--eval-episodes", "1"]
    args += ["--no-progress-bar"]
    args += ["--env-kwargs", "max_episode_steps=40", "u_max=4.0"]
    args += ["--hyperparams", "n_steps=64", "batch_size=64", "n_epochs=1"]
    assert main(args) == 0
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"ppo:{out / 'model.zip'}", env)
    assert isinstance(policy, ActionScaledPolicy) and policy.scale == pytest.approx(0.4)  # trained at u_max = 4
    assert isinstance(policy.policy, TransformedPolicy)
    obs = np.stack([env.reset(seed=s)[0] for s in range(4)])
    # the same as the bare model on the wrapped, normalized observations
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    model = PPO.load(str(out / "model.zip"), device="cpu")
    wrapped = GoalRelativeObservation(gym.make("Underactuated2R-v0"))
    norm = VecNormalize.load(str(out / "vecnormalize.pkl"), DummyVecEnv([lambda: wrapped]))
    expected, _ = model.predict(norm.normalize_obs(goal_relative(obs)), deterministic=True)
    np.testing.assert_allclose(policy.predict(obs, deterministic=True)[0], 0.4 * expected, rtol=1e-6)
    with pytest.raises(ValueError, match="u_max"):  # an env with less authority than the agent learned with
        make_policy(f"ppo:{out / 'model.zip'}", gym.make("Underactuated2R-v0", u_max=2.0))
    assert main([*args[:7], str(tmp_path / "bad"), "--env-wrapper", "no.such.Wrapper"]) == 2
    assert main([*args[:7], str(tmp_path / "bad"), "--goal-curriculum", "1:2"]) == 2
    assert not (tmp_path / "bad").exists()
