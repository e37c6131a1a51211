"""The configuration of a :mod:`training.rl.train` run, saved as ``config.yaml`` beside its model."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["TrainConfig"]


@dataclass
class TrainConfig:
    """Everything a run used; saved as ``config.yaml`` beside the model."""

    algo: str
    env_id: str
    total_timesteps: int
    seed: int
    out: str
    n_envs: int = 1
    policy: str = "MlpPolicy"
    normalize: bool = False
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    env_wrapper: str | None = None
    goal_curriculum: dict[str, Any] | None = None
    hyperparams: dict[str, Any] = field(default_factory=dict)
    noise_type: str | None = None
    noise_std: float = 0.1
    eval_freq: int = 20000
    eval_episodes: int = 10
    checkpoint_freq: int = 100000
    vec_env: str = "dummy"
    residual: dict[str, Any] | None = None
    """``{"expert": spec, "scale": s}``: the agent corrects the expert (:mod:`training.rl.residual`)."""
    init_from: str | None = None
    """A saved model of the same algorithm whose parameters the run starts from (fine-tuning)."""
    disturbance_mix: str | None = None
    """``"robustness"``: the training envs get :func:`training.rl.residual.robustness_mix`'s disturbances."""
    torch_threads: int = 1
    command: str = ""
