"""The vector envs a :mod:`training.rl.train` run learns on and is evaluated on, built from its configuration."""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from training.rl.config import TrainConfig
from training.rl.residual import ResidualVecEnv, robustness_mix
from underactuated_env.wrappers import load_wrapper

__all__ = ["training_envs"]


def training_envs(cfg: TrainConfig, n_envs: int, seed: int, mix: bool, vec_cls: Any = None) -> Any:
    """The run's vector env: ``n_envs`` monitored envs (:func:`~training.rl.residual.robustness_mix`'s
    disturbances cycled over them when ``mix``), behind the wrapper or the expert of ``cfg``."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    env_id = f"underactuated_env:{cfg.env_id}"  # subprocesses import the package, which registers the ids
    wrapper = None if cfg.env_wrapper is None else load_wrapper(cfg.env_wrapper)
    if cfg.vec_env == "native":
        from training.rl.vec_env import native_training_env

        return native_training_env(n_envs, seed, cfg.env_kwargs, wrapper)
    if not mix:
        venv = make_vec_env(
            env_id, n_envs=n_envs, seed=seed, env_kwargs=cfg.env_kwargs, vec_env_cls=vec_cls, wrapper_class=wrapper
        )
    else:
        extras = robustness_mix()

        def maker(i: int) -> Any:
            kwargs = {**cfg.env_kwargs, **extras[i % len(extras)]}

            def make() -> Any:
                env = gym.make(env_id, **kwargs)
                return Monitor(env if wrapper is None else wrapper(env))

            return make

        venv = (vec_cls or DummyVecEnv)([maker(i) for i in range(n_envs)])
        venv.seed(seed)
    if cfg.residual is not None:
        venv = ResidualVecEnv(venv, cfg.residual["expert"], cfg.residual["scale"], cfg.residual["penalty"])
    return venv
