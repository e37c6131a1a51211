"""stable-baselines3 ``VecEnv`` over the native vector env (no per-env Python objects).

    from training.rl.vec_env import NativeVecEnv
    venv = NativeVecEnv(num_envs=16, seed=0)          # Underactuated2R-v0 kwargs go in **env_kwargs
    model = PPO("MlpPolicy", venv)

SB3 resets a sub-env in the same step it ends: its ``info`` carries ``terminal_observation``
and ``TimeLimit.truncated``, and the returned observation is the new episode's first.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from stable_baselines3.common.vec_env.base_vec_env import (
    VecEnv,
    VecEnvIndices,
    VecEnvObs,
    VecEnvStepReturn,
    VecEnvWrapper,
)

from underactuated_env import MAX_EPISODE_STEPS
from underactuated_env.vector import Underactuated2RVectorEnv

__all__ = ["NativeVecEnv", "TransformedVecEnv", "native_training_env"]


class NativeVecEnv(VecEnv):
    """``num_envs`` Underactuated2R envs stepped in one numpy call, behind SB3's VecEnv API."""

    def __init__(
        self,
        num_envs: int,
        seed: int | None = None,
        max_episode_steps: int | None = MAX_EPISODE_STEPS,
        **env_kwargs: Any,
    ) -> None:
        self.venv = Underactuated2RVectorEnv(num_envs=num_envs, max_episode_steps=max_episode_steps, **env_kwargs)
        super().__init__(num_envs, self.venv.single_observation_space, self.venv.single_action_space)
        self._seed = seed
        self._actions: NDArray[np.float32] | None = None

    def reset(self) -> VecEnvObs:
        obs, _ = self.venv.reset(seed=self._seed)
        self._seed = None  # seed once; later resets continue each sub-env's generator
        return obs

    def step_async(self, actions: NDArray[Any]) -> None:
        self._actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, 1)

    def step_wait(self) -> VecEnvStepReturn:
        assert self._actions is not None, "step_async must come first"
        obs, rewards, terminated, truncated, info = self.venv.step(self._actions)
        dones = terminated | truncated
        infos: list[dict[str, Any]] = [{"is_success": bool(s)} for s in info["is_success"]]
        ended = np.flatnonzero(dones)
        for i in ended:
            infos[i]["terminal_observation"] = obs[i].copy()
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        if len(ended):
            self.venv._draw(ended)  # reset now (SB3 semantics), not on the next step
            self.venv._needs_reset[dones] = False
            obs = self.venv._obs()
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.venv.close()

    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        self._seed = seed
        return [None if seed is None else seed + i for i in range(self.num_envs)]

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        # the sub-envs' settings (init_velocity_range, ...) live on the vector env's template env
        owner = self.venv if hasattr(self.venv, attr_name) else self.venv._template
        return [getattr(owner, attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        setattr(self.venv, attr_name, value)

    def env_method(
        self, method_name: str, *method_args: Any, indices: VecEnvIndices = None, **method_kwargs: Any
    ) -> list[Any]:
        method = getattr(self.venv, method_name)
        return [method(*method_args, **method_kwargs) for _ in self._indices(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: VecEnvIndices = None) -> list[bool]:
        return [False for _ in self._indices(indices)]

    def _indices(self, indices: VecEnvIndices) -> Iterable[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices


class TransformedVecEnv(VecEnvWrapper):
    """Shows the agent ``wrapper.transform(obs, template)`` of every observation of a :class:`NativeVecEnv`
    (terminal observations too): a gymnasium observation wrapper such as
    :class:`underactuated_env.wrappers.GoalRelativeObservation`, applied to the whole batch at once.

    ``template`` is a single env of the same arguments; the wrapper around it gives the observation space.
    A wrapper whose ``uses_steps`` is true (a clock) gets each sub-env's steps since its reset as well,
    counted here as the wrapper counts them on a single env.
    """

    def __init__(self, venv: VecEnv, wrapper: type[Any], template: Any) -> None:
        if not callable(getattr(wrapper, "transform", None)):
            raise ValueError(f"{wrapper.__name__} has no transform(observation, env): the native vector env needs one")
        self.wrapper, self.template = wrapper, template
        self.uses_steps = bool(getattr(wrapper, "uses_steps", False))
        self.steps = np.zeros(venv.num_envs, dtype=np.int64)
        super().__init__(venv, observation_space=wrapper(template).observation_space)

    def _show(self, obs: Any, steps: Any = None) -> NDArray[np.float32]:
        clock = (self.steps if steps is None else steps,) if self.uses_steps else ()
        return np.asarray(self.wrapper.transform(obs, self.template, *clock), dtype=np.float32)

    def reset(self) -> VecEnvObs:
        self.steps[:] = 0
        return self._show(self.venv.reset())

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        self.steps += 1
        for i, info in enumerate(infos):
            if "terminal_observation" in info:
                info["terminal_observation"] = self._show(info["terminal_observation"], self.steps[i])
        self.steps[np.asarray(dones, dtype=bool)] = 0  # SB3 hands back the next episode's first observation
        return self._show(obs), rewards, dones, infos


def native_training_env(
    n_envs: int,
    seed: int | None,
    env_kwargs: dict[str, Any],
    wrapper: type[Any] | None = None,
) -> VecEnv:
    """The training envs as one :class:`NativeVecEnv` of ``n_envs`` sub-envs, monitored (episode returns and
    lengths for SB3's logs), behind ``wrapper``'s transform when given.

    ``env_kwargs`` are ``Underactuated2R-v0``'s arguments; ``max_episode_steps`` among them sets the time
    limit (default the registered one).
    """
    from stable_baselines3.common.vec_env import VecMonitor

    from underactuated_env.env import Underactuated2REnv

    kwargs = dict(env_kwargs)
    steps = kwargs.pop("max_episode_steps", MAX_EPISODE_STEPS)
    venv: VecEnv = VecMonitor(NativeVecEnv(n_envs, seed=seed, max_episode_steps=steps, **kwargs))
    if wrapper is not None:
        venv = TransformedVecEnv(venv, wrapper, Underactuated2REnv(**kwargs))
    return venv
