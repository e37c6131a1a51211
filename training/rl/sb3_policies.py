"""Saved stable-baselines3 and sb3-contrib models as harness policies (``ALGO:PATH``), with what their run saved.

A model is checked (file, algorithm, spaces) before any rollout and loaded with what ``training.rl.train``
wrote beside it: ``vecnormalize.pkl`` (observation statistics), ``config.yaml``'s ``env_wrapper`` (the
observation or action wrapper it was trained behind, applied to a plain env's observations here), its
``u_max`` (actions rescaled to this env's) and ``residual`` (the expert it corrects). The registry calls
:func:`load_ppo` and its siblings as ``loader(path, env, seed)``.
"""

from __future__ import annotations

import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from training.harness.registry import make_policy, model_based
from training.rl.algorithms import ALGORITHMS, algorithm_class, saved_algorithm
from training.rl.residual import RESIDUAL_OBS_DIM, ResidualPolicy
from training.rl.zoo import zoo_config, zoo_run
from underactuated_env.wrappers import load_wrapper, primitive_coefficients, primitive_inputs, primitive_steps

__all__ = [
    "SB3_ALGOS",
    "ActionScaledPolicy",
    "ClockedPolicy",
    "NormalizedPolicy",
    "PrimitivePolicy",
    "TransformedPolicy",
    "load_sb3",
    "run_files",
    "run_kind",
    "trained_config",
    "trained_wrapper",
]

SB3_ALGOS = tuple(ALGORITHMS)
"""Algorithm names of ``ALGO:PATH`` specs (:data:`training.rl.algorithms.ALGORITHMS`)."""


def run_files(algo: str | None, path: Path) -> tuple[Path, dict[str, Any], Path]:
    """``(model file, training configuration, normalization statistics file)`` of the run at ``path``: a model
    saved by ``training.rl.train`` (``config.yaml`` and ``vecnormalize.pkl`` beside it), or an rl-baselines3-zoo
    run, its folder or a model in it (:mod:`training.rl.zoo`; its settings read into the same keys).

    Raises:
        ValueError: a zoo-shaped run with files missing, or settings the harness cannot apply.
    """
    zoo = zoo_run(path)
    if zoo is not None:
        return zoo.model, zoo_config(zoo, algo), zoo.stats / "vecnormalize.pkl"
    return path, trained_config(path), path.with_name("vecnormalize.pkl")


def load_sb3(algo: str, path: Path, env: gym.Env[Any, Any]) -> Any:
    """Load a stable-baselines3 model, checking file, algorithm and spaces before any rollout."""
    path, config, stats = run_files(algo, path)
    if not path.is_file():
        if path.is_dir():
            hint = f"; did you mean {path / 'model.zip'}?" if (path / "model.zip").is_file() else ""
            raise ValueError(f"model file {path} is a folder{hint}")
        raise ValueError(f"model file {path} does not exist")
    if not zipfile.is_zipfile(path):
        raise ValueError(f"model file {path} is not a stable-baselines3 zip archive (corrupt or wrong file)")
    saved = saved_algorithm(path)
    if saved is not None and saved != algo:
        raise ValueError(
            f"model {path} is a {saved.upper()} model (its saved hyperparameters say so), not {algo.upper()}"
        )
    cls = algorithm_class(algo)
    try:
        model = cls.load(str(path), device="cpu")
    except AssertionError as err:
        if "HerReplayBuffer" not in str(err):
            raise ValueError(f"could not load {path} as a {algo.upper()} model: {err}") from err
        # a HER model needs its (goal) env to load; SB3 checks the spaces against it
        from stable_baselines3.common.vec_env import DummyVecEnv

        try:
            model = cls.load(str(path), env=DummyVecEnv([lambda: env]), device="cpu")
        except Exception as err2:
            raise ValueError(f"model {path} (HER) does not fit this env: {err2}") from err2
    except Exception as err:  # SB3 raises many kinds on a wrong algorithm or a damaged archive
        raise ValueError(f"could not load {path} as a {algo.upper()} model: {err}") from err
    if config.get("residual"):
        return residual_policy(model, config["residual"], path, env)
    wrapper = trained_wrapper(config, path)
    seen: gym.Env[Any, Any] = env if wrapper is None else wrapper(env)
    if model.observation_space.shape != seen.observation_space.shape:
        raise ValueError(
            f"model {path} was trained on observations of shape {model.observation_space.shape}, "
            f"the env gives {seen.observation_space.shape}"
            + ("" if wrapper is None else f" through {wrapper.__name__}")
        )
    if model.action_space.shape != seen.action_space.shape:
        raise ValueError(f"model {path} acts in {model.action_space}, the env expects {seen.action_space}")
    if config.get("normalize") and not stats.is_file():
        raise ValueError(
            f"the run of {path} normalized observations (its configuration says so), but {stats} is missing"
        )
    if stats.is_file():
        from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

        try:
            norm = VecNormalize.load(str(stats), DummyVecEnv([lambda: seen]))
        except Exception as err:
            raise ValueError(f"could not load the normalization statistics {stats}: {err}") from err
        model = NormalizedPolicy(model, norm)
    if wrapper is not None and getattr(wrapper, "acts_per_cycle", False):
        primitive = wrapper.transform
        model = PrimitivePolicy(model, lambda obs: primitive(obs, env), env)
    elif wrapper is not None and getattr(wrapper, "uses_steps", False):
        clocked = wrapper.transform
        model = ClockedPolicy(model, lambda obs, steps: clocked(obs, env, steps))
    elif wrapper is not None:
        transform = wrapper.transform
        model = TransformedPolicy(model, lambda obs: transform(obs, env))
    trained_u_max = (config.get("env_kwargs") or {}).get("u_max")
    env_u_max = float(env.unwrapped.u_max)  # type: ignore[attr-defined]
    if trained_u_max is not None and float(trained_u_max) != env_u_max:
        if not 0 < float(trained_u_max) <= env_u_max:
            raise ValueError(
                f"model {path} was trained with u_max={trained_u_max} rad/s^2, beyond this env's u_max={env_u_max}"
            )
        model = ActionScaledPolicy(model, float(trained_u_max) / env_u_max)
    return model


def residual_policy(model: Any, residual: Any, path: Path, env: gym.Env[Any, Any]) -> Any:
    """A residual agent (``config.yaml`` names its expert and scale) with its expert, built for ``env``."""
    if not (isinstance(residual, dict) and residual.get("expert") in model_based()):
        raise ValueError(f"{path.with_name('config.yaml')} has a residual entry without a known expert: {residual!r}")
    if model.observation_space.shape != (RESIDUAL_OBS_DIM,):
        raise ValueError(
            f"model {path} is a residual agent but sees observations of shape {model.observation_space.shape}, "
            f"not ({RESIDUAL_OBS_DIM},)"
        )
    expert = make_policy(str(residual["expert"]), env)
    return ResidualPolicy(expert, model, float(residual["scale"]), float(env.unwrapped.max_velocity))  # type: ignore[attr-defined]


def trained_config(path: Path) -> dict[str, Any]:
    """``config.yaml`` beside the model (written by ``training.rl.train``), or {} without one."""
    config = path.with_name("config.yaml")
    if not config.is_file():
        return {}
    import yaml

    try:
        loaded = yaml.safe_load(config.read_text()) or {}
    except yaml.YAMLError as err:
        raise ValueError(f"could not read {config}: {err}") from err
    if not isinstance(loaded, dict):
        raise ValueError(f"{config} is not a training configuration")
    return loaded


def trained_wrapper(config: dict[str, Any], path: Path) -> Any:
    """The observation wrapper the model was trained behind (``config.yaml``'s ``env_wrapper``)."""
    name = config.get("env_wrapper")
    if not name:
        return None
    wrapper = load_wrapper(str(name))
    if not callable(getattr(wrapper, "transform", None)):
        raise ValueError(
            f"{path.with_name('config.yaml')} names env_wrapper {name!r}, which has no transform(obs, env) to "
            "apply it to a plain env's observations"
        )
    return wrapper


class ActionScaledPolicy:
    """A policy trained with a smaller ``u_max``: its normalized actions rescaled to this env's.

    ``u = a u_max_trained = (a scale) u_max_env`` with ``scale = u_max_trained / u_max_env <= 1``,
    so the agent commands the same accelerations it learned with.
    """

    def __init__(self, policy: Any, scale: float) -> None:
        self.policy = policy
        self.scale = scale

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        action, state = self.policy.predict(
            observation, state=state, episode_start=episode_start, deterministic=deterministic
        )
        scaled = np.clip(np.asarray(action, dtype=np.float32), -1.0, 1.0) * np.float32(self.scale)
        return scaled, state


class TransformedPolicy:
    """A policy trained behind an observation wrapper, fed the plain env's observations."""

    def __init__(self, policy: Any, transform: Callable[[Any], NDArray[np.float32]]) -> None:
        self.policy = policy
        self.transform = transform

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        return self.policy.predict(
            self.transform(observation), state=state, episode_start=episode_start, deterministic=deterministic
        )


class ClockedPolicy:
    """A policy trained behind a wrapper with a clock (``uses_steps``), fed the plain env's observations.

    It counts each env's steps since its episode started in the SB3 ``state`` it returns (``(n_envs,)`` int64,
    zeroed where ``episode_start`` is true, or on the first call), so the harness's usual loop, which hands
    the state back and flags episode starts, gives it the time the wrapper counted in training.
    """

    def __init__(self, policy: Any, transform: Callable[[Any, Any], NDArray[np.float32]]) -> None:
        self.policy = policy
        self.transform = transform

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, dtype=np.float32)
        n = 1 if obs.ndim == 1 else obs.shape[0]
        steps = np.zeros(n, dtype=np.int64) if state is None else np.array(state, dtype=np.int64).reshape(n)
        if episode_start is not None:
            steps[np.asarray(episode_start, dtype=bool).reshape(n)] = 0
        seen = self.transform(obs, steps[0] if obs.ndim == 1 else steps)
        action, _ = self.policy.predict(seen, deterministic=deterministic)
        return action, steps + 1


class PrimitivePolicy:
    """A policy trained behind :class:`underactuated_env.wrappers.CyclePrimitive`, run step by step on the plain env.

    At each primitive's start (every ``steps`` env steps from the episode's start) it asks the model for a
    primitive from the wrapper's view of the observation, then plays that primitive's inputs
    (:func:`~underactuated_env.wrappers.primitive_inputs`), as the wrapper did in training. Its SB3
    ``state`` is ``(k (n_envs,) int64, coefficients (n_envs, 4))``: the step within the episode and the
    profile being played (:func:`~underactuated_env.wrappers.primitive_coefficients`), reset where
    ``episode_start`` is true (or on the first call).
    """

    def __init__(self, policy: Any, transform: Callable[[Any], NDArray[np.float32]], env: gym.Env[Any, Any]) -> None:
        self.policy = policy
        self.transform = transform
        self.env = env
        self.steps = primitive_steps(env)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, dtype=np.float32)
        batch = obs.reshape(-1, obs.shape[-1])
        n = len(batch)
        if state is None:
            k, coefficients = np.zeros(n, dtype=np.int64), np.zeros((n, 4))
        else:
            k = np.array(state[0], dtype=np.int64).reshape(n)
            coefficients = np.array(state[1], dtype=np.float64).reshape(n, 4)
        if episode_start is not None:
            k[np.asarray(episode_start, dtype=bool).reshape(n)] = 0
        new = k % self.steps == 0
        if np.any(new):
            chosen, _ = self.policy.predict(self.transform(batch[new]), deterministic=deterministic)
            params = np.asarray(chosen, dtype=np.float64).reshape(-1, 3)
            coefficients[new] = primitive_coefficients(params, batch[new], self.env)
        action = primitive_inputs(coefficients, k % self.steps, self.steps)
        return (action[0] if obs.ndim == 1 else action), (k + 1, coefficients)


class NormalizedPolicy:
    """A model trained under ``VecNormalize``: observations are normalized with its saved statistics."""

    def __init__(self, model: Any, norm: Any) -> None:
        self.model = model
        self.norm = norm
        self.norm.training = False

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = self.norm.normalize_obs(np.asarray(observation, dtype=np.float32))
        action, state = self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)
        return np.asarray(action, dtype=np.float32), state


def run_kind(path: str) -> str:
    """``structured`` for a model trained behind a wrapper whose one action is many env steps of a hand-written
    primitive (``config.yaml``'s ``env_wrapper`` with ``acts_per_cycle``), else ``end-to-end``."""
    try:
        name = run_files(None, Path(path))[1].get("env_wrapper")
    except ValueError:
        name = None
    wrapper = load_wrapper(str(name)) if name else None
    return "structured" if getattr(wrapper, "acts_per_cycle", False) else "end-to-end"


def load_ppo(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``ppo:PATH``: a saved PPO model (:func:`load_sb3`)."""
    return load_sb3("ppo", Path(path), env)


def load_sac(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``sac:PATH``: a saved SAC model (:func:`load_sb3`)."""
    return load_sb3("sac", Path(path), env)


def load_td3(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``td3:PATH``: a saved TD3 model (:func:`load_sb3`)."""
    return load_sb3("td3", Path(path), env)


def load_a2c(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``a2c:PATH``: a saved A2C model (:func:`load_sb3`)."""
    return load_sb3("a2c", Path(path), env)


def load_ddpg(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``ddpg:PATH``: a saved DDPG model (:func:`load_sb3`)."""
    return load_sb3("ddpg", Path(path), env)


def load_tqc(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``tqc:PATH``: a saved sb3-contrib TQC model (:func:`load_sb3`)."""
    return load_sb3("tqc", Path(path), env)


def load_crossq(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``crossq:PATH``: a saved sb3-contrib CrossQ model (:func:`load_sb3`)."""
    return load_sb3("crossq", Path(path), env)


def load_recurrentppo(path: str, env: gym.Env[Any, Any], seed: int | None = None) -> Any:
    """``recurrentppo:PATH``: a saved sb3-contrib RecurrentPPO model (:func:`load_sb3`)."""
    return load_sb3("recurrentppo", Path(path), env)
