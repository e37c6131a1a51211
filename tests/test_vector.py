"""The native vector env: same trajectories as N single envs, Gymnasium VectorEnv contract, errors."""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from underactuated_env.vector import Underactuated2RVectorEnv


def make_vec(n: int, **kwargs: Any) -> Any:
    """The native vector env, typed Any so that tests can read ``unwrapped``'s own attributes."""
    return gym.make_vec("Underactuated2R-v0", num_envs=n, vectorization_mode="vector_entry_point", **kwargs)


@pytest.mark.parametrize("env_kwargs", [{}, {"angle_tolerance": 0.3, "velocity_tolerance": 0.5}, {"max_velocity": 1.0}])
def test_identical_to_single_envs_with_autoreset(env_kwargs: dict[str, Any]) -> None:
    """Sub-env i with seed + i follows the single env bit for bit, through terminations, truncations
    and NEXT_STEP autoresets."""
    n, seed = 8, 11
    venv = make_vec(n, max_episode_steps=60, **env_kwargs)
    singles = [gym.make("Underactuated2R-v0", max_episode_steps=60, **env_kwargs) for _ in range(n)]
    obs_v, _ = venv.reset(seed=seed)
    obs_s = np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(singles)])
    np.testing.assert_array_equal(obs_v, obs_s)
    rng = np.random.default_rng(0)
    pending = [False] * n
    ends = 0
    rew: SupportsFloat
    for _ in range(400):
        actions = rng.uniform(-1.3, 1.3, (n, 1)).astype(np.float32)
        obs_v, rew_v, term_v, trunc_v, _ = venv.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:
                obs, rew, term, trunc = env.reset()[0], 0.0, False, False
                pending[i] = False
            else:
                obs, rew, term, trunc, _ = env.step(actions[i])
                pending[i] = term or trunc
                ends += int(term or trunc)
            np.testing.assert_array_equal(obs_v[i], obs)
            assert rew_v[i] == rew and term_v[i] == term and trunc_v[i] == trunc
    assert ends > n  # the comparison went through episode ends


def test_vector_env_contract() -> None:
    venv = make_vec(5)
    assert isinstance(venv.unwrapped, Underactuated2RVectorEnv)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    obs, info = venv.reset(seed=0)
    assert obs.shape == (5, 10) and obs.dtype == np.float32 and venv.observation_space.contains(obs)
    assert venv.action_space.shape == (5, 1)
    obs, rew, term, trunc, info = venv.step(venv.action_space.sample())
    assert rew.shape == (5,) and term.dtype == bool and trunc.dtype == bool
    assert set(info) >= {"is_success", "errors", "velocity_limit_exceeded"}
    assert venv.unwrapped.spec is not None and venv.unwrapped.spec.max_episode_steps == 2400


def test_vector_reset_options_and_paper_variant() -> None:
    venv = make_vec(3)
    venv.reset(seed=0, options={"state": [0.1, 0.2, 0.0, 0.0], "goal": [[0.0, 1.0]] * 3})
    np.testing.assert_allclose(venv.unwrapped.state[:, 1], 0.2)
    np.testing.assert_allclose(venv.unwrapped.goal[:, 1], 1.0)
    paper: Any = gym.make_vec("Underactuated2RPaper-v0", num_envs=2, vectorization_mode="vector_entry_point")
    paper.reset(seed=0)
    np.testing.assert_allclose(paper.unwrapped.goal, [[0.0, np.pi / 4]] * 2)


def test_vector_bad_input() -> None:
    venv = make_vec(3)
    venv.reset(seed=0)
    before = venv.unwrapped.state.copy()
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((2, 1)))
    with pytest.raises(ValueError, match="NaN or inf at envs \\[1\\]"):
        venv.step(np.array([[0.0], [np.nan], [0.0]]))
    np.testing.assert_array_equal(venv.unwrapped.state, before)
    with pytest.raises(ValueError, match="num_envs"):
        Underactuated2RVectorEnv(num_envs=0)
    with pytest.raises(ValueError, match="K"):
        Underactuated2RVectorEnv(num_envs=2, K=-1.0)
    with pytest.raises(ValueError, match="unknown reset options"):
        venv.reset(options={"start": [0, 0, 0, 0]})


def test_vector_never_emits_nan() -> None:
    venv = make_vec(64, max_velocity=2.0)
    venv.reset(seed=1)
    for _ in range(300):
        obs, rew, *_ = venv.step(np.ones((64, 1), dtype=np.float32))
        assert np.all(np.isfinite(obs)) and np.all(np.isfinite(rew))
        assert venv.observation_space.contains(obs)
