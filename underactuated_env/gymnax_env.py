"""The functional env behind gymnax's interface, for gymnax-style libraries (rejax, evosax's examples, PureJaxRL).

:class:`Underactuated2RGymnax` has gymnax's classic methods: ``reset(key, params) -> (obs, state)`` and
``step(key, state, action, params) -> (obs, state, reward, done, info)``, restarting an episode inside
``step`` when it ends (``info["terminated"]`` and ``info["truncated"]`` tell why; ``info["final_observation"]``
is the observation before the restart), ``default_params``, and ``observation_space(params)`` /
``action_space(params)`` as gymnax spaces (which need ``gymnax`` installed). Everything else is
:class:`underactuated_env.functional.Underactuated2RFunctional`'s: the same transition, reward and
termination, so a policy trained here meets the task of ``Underactuated2R-v0``.

``GymnaxParams``: the arm and task (:class:`~underactuated_env.functional.Params`) and
``max_steps_in_episode`` (2400 steps = 60 s, as the registered ids).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp

from underactuated_env import MAX_EPISODE_STEPS
from underactuated_env.functional import Params, Underactuated2RFunctional

__all__ = ["GymnaxParams", "GymnaxState", "Underactuated2RGymnax"]


class GymnaxParams(NamedTuple):
    """gymnax-style parameters: the functional env's and the episode length [steps]."""

    arm: Params = Params()
    max_steps_in_episode: int = MAX_EPISODE_STEPS


class GymnaxState(NamedTuple):
    """The functional env's state and the steps taken this episode."""

    arm: Any
    """``(7,)``: :data:`underactuated_env.functional.STATE_SIZE`."""
    time: Any


class Underactuated2RGymnax:
    """``Underactuated2R-v0`` for gymnax-style code (see the module docstring); hashable, so it can be static."""

    def __init__(self, max_substeps: int | None = None, **params: Any) -> None:
        self.func = Underactuated2RFunctional(max_substeps=max_substeps, **params)

    @property
    def name(self) -> str:
        return "Underactuated2R-v0"

    @property
    def num_actions(self) -> int:
        return 1

    @property
    def default_params(self) -> GymnaxParams:
        return GymnaxParams(self.func.get_default_params())

    def reset_env(self, key: Any, params: GymnaxParams) -> tuple[Any, GymnaxState]:
        arm = self.func.initial(key, params.arm)
        return self.func.observation(arm, key, params.arm), GymnaxState(arm, jnp.asarray(0, jnp.int32))

    def step_env(
        self, key: Any, state: GymnaxState, action: Any, params: GymnaxParams
    ) -> tuple[Any, GymnaxState, Any, Any, dict[str, Any]]:
        p = params.arm
        arm = self.func.transition(state.arm, action, key, p)
        reward, terminated, success = self.func.outcome(action, arm, p)
        nxt = GymnaxState(arm, state.time + 1)
        truncated = nxt.time >= params.max_steps_in_episode
        info = {"terminated": terminated, "truncated": truncated & ~terminated, "is_success": success}
        return self.func.observation(arm, key, p), nxt, reward, terminated | truncated, info

    def reset(self, key: Any, params: GymnaxParams | None = None) -> tuple[Any, GymnaxState]:
        return self.reset_env(key, self.default_params if params is None else params)

    def step(
        self, key: Any, state: GymnaxState, action: Any, params: GymnaxParams | None = None
    ) -> tuple[Any, GymnaxState, Any, Any, dict[str, Any]]:
        """One step; an episode that ends restarts here (the returned observation and state are the new one's)."""
        params = self.default_params if params is None else params
        key_step, key_reset = jax.random.split(key)
        obs, nxt, reward, done, info = self.step_env(key_step, state, action, params)
        obs_re, state_re = self.reset_env(key_reset, params)
        info["final_observation"] = obs
        state = jax.tree.map(lambda a, b: jnp.where(done, a, b), state_re, nxt)
        return jnp.where(done, obs_re, obs), state, reward, done, info

    def observation_space(self, params: GymnaxParams | None = None) -> Any:
        from gymnax.environments import spaces

        v = (self.default_params if params is None else params).arm.max_velocity
        high = jnp.ones(10, jnp.float32).at[4:6].set(v)
        return spaces.Box(-high, high, (10,), jnp.float32)

    def action_space(self, params: GymnaxParams | None = None) -> Any:
        from gymnax.environments import spaces

        return spaces.Box(-1.0, 1.0, (1,), jnp.float32)
