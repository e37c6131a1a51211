"""The stable-baselines3 VecEnv adapter over the native vector env."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env  # noqa: F401  (SB3 is installed)
from stable_baselines3.common.vec_env import DummyVecEnv

import underactuated_env  # noqa: F401
from training.rl.vec_env import NativeVecEnv


def test_matches_dummy_vec_env_of_single_envs_through_resets() -> None:
    n = 4
    native = NativeVecEnv(num_envs=n, seed=5, max_episode_steps=30)
    dummy = DummyVecEnv([lambda: gym.make("Underactuated2R-v0", max_episode_steps=30) for _ in range(n)])
    dummy.seed(5)
    np.testing.assert_array_equal(native.reset(), dummy.reset())
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(100):
        actions = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        o1, r1, d1, i1 = native.step(actions)
        o2, r2, d2, i2 = dummy.step(actions)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(d1, d2)
        for a, b in zip(i1, i2, strict=True):
            if "terminal_observation" in b:
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
                assert a["TimeLimit.truncated"] == b["TimeLimit.truncated"]
                ends += 1
    assert ends >= n


def test_ppo_trains_on_it_and_a_seeded_run_repeats_exactly() -> None:
    """PPO's updates move the policy, and two runs from the same seed end with the same parameters."""

    def trained() -> list[np.ndarray]:
        model = PPO(
            "MlpPolicy", NativeVecEnv(num_envs=4, seed=0), n_steps=32, batch_size=64, n_epochs=1, seed=0, device="cpu"
        )
        before = [p.detach().clone().numpy() for p in model.policy.parameters()]
        model.learn(total_timesteps=256)
        after = [p.detach().numpy() for p in model.policy.parameters()]
        assert model.num_timesteps == 256
        assert any(not np.array_equal(a, b) for a, b in zip(after, before, strict=True))
        return after

    for a, b in zip(trained(), trained(), strict=True):
        np.testing.assert_array_equal(a, b)
