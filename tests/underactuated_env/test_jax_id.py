"""Underactuated2RJax-v0 is registered with the core install; without JAX, making it names the extra."""

from __future__ import annotations

import importlib.util

import gymnasium as gym
import pytest

import underactuated_env


def test_the_jax_id_is_registered_and_needs_the_jax_extra_only_when_made() -> None:
    assert underactuated_env.JAX_ENV_ID in gym.registry
    assert gym.spec(underactuated_env.JAX_ENV_ID).max_episode_steps == underactuated_env.MAX_EPISODE_STEPS
    if importlib.util.find_spec("jax") is None:
        with pytest.raises(ImportError, match=r"pip install 'underactuated-env\[jax\]'"):
            gym.make(underactuated_env.JAX_ENV_ID)
    else:  # a machine with JAX: it is made (tests/functional holds it to the numpy env)
        assert gym.make(underactuated_env.JAX_ENV_ID).observation_space.shape == (10,)
