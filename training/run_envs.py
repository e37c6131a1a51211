"""The vector envs a :mod:`training.train` run learns on and is evaluated on, built from its configuration."""

from __future__ import annotations

from functools import partial
from typing import TYPE_CHECKING, Any

import gymnasium as gym

from training.residual import ResidualVecEnv, robustness_mix
from underactuated_env.wrappers import load_wrapper

if TYPE_CHECKING:
    from training.train import TrainConfig

__all__ = ["training_envs"]


def training_envs(
    cfg: TrainConfig, n_envs: int, seed: int, mix: bool, vec_cls: Any = None, starts: bool = False
) -> Any:
    """The run's vector env: ``n_envs`` monitored envs (:func:`~training.residual.robustness_mix`'s
    disturbances cycled over them when ``mix``), behind the wrapper or the expert of ``cfg``; with ``starts``,
    on ``cfg``'s start curriculum if it has one."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    env_id = f"underactuated_env:{cfg.env_id}"  # subprocesses import the package, which registers the ids
    wrapper = None if cfg.env_wrapper is None else load_wrapper(cfg.env_wrapper)
    if cfg.vec_env == "native":
        from training.vec_env import NativeVecEnv, native_training_env

        make_base: Any = NativeVecEnv
        if starts and cfg.start_curriculum is not None:
            from training.reverse_curriculum import PooledStartsVecEnv, load_starts

            pool = load_starts(cfg.start_curriculum["path"])
            make_base = partial(PooledStartsVecEnv, starts=pool, lead=cfg.start_curriculum["lead"])
        return native_training_env(n_envs, seed, cfg.env_kwargs, wrapper, make_base)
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
