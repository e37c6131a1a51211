"""The harness's own policies: the model-based controllers, built as a user builds them (their ``from_env``,
behind the layers for what the env declares), and the trivial baselines.

Each loader is called by the registry as ``loader(argument, env, seed)`` (see :mod:`training.harness.registry`).
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.three_phase import PAPER_CONFIG, ThreePhaseController

__all__ = ["ConstantPolicy", "RandomPolicy", "arcs", "mpc", "optimal", "paper", "random", "reference", "zero"]


class ConstantPolicy:
    """Always the same normalized action (``zero``: u = 0, the arm coasts)."""

    def __init__(self, value: float = 0.0) -> None:
        self.value = float(value)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation)
        shape = (1,) if obs.ndim == 1 else (obs.shape[0], 1)
        return np.full(shape, self.value, dtype=np.float32), state


class RandomPolicy:
    """Uniform actions in [-1, 1] from its own seeded generator."""

    def __init__(self, seed: int | None = None) -> None:
        self.rng = np.random.default_rng(seed)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation)
        shape = (1,) if obs.ndim == 1 else (obs.shape[0], 1)
        return self.rng.uniform(-1.0, 1.0, size=shape).astype(np.float32), state


def reference(argument: str, env: Any, seed: int | None = None) -> Any:
    """The three-phase controller, improved design: :meth:`ThreePhaseController.from_env` (robust)."""
    return ThreePhaseController.from_env(env)


def paper(argument: str, env: Any, seed: int | None = None) -> Any:
    """The paper's design (:data:`controllers.three_phase.PAPER_CONFIG`), behind the same layers, without
    friction identification (the paper's model is frictionless)."""
    return ThreePhaseController.from_env(env, identify_friction=False, **asdict(PAPER_CONFIG))


def optimal(argument: str, env: Any, seed: int | None = None) -> Any:
    """Minimum-time maneuvers tracked by TVLQR (:meth:`controllers.optimal.OptimalController.from_env`)."""
    try:
        from controllers.optimal import OptimalController
    except ImportError as err:
        raise ValueError(f"policy 'optimal' needs CasADi: pip install 'underactuated-env[optimal]' ({err})") from None
    return OptimalController.from_env(env)


def arcs(argument: str, env: Any, seed: int | None = None) -> Any:
    """Short bang-bang maneuvers by batched shooting (:meth:`controllers.arc_expert.ArcExpert.from_env`)."""
    from controllers.arc_expert import ArcExpert

    return ArcExpert.from_env(env)


def mpc(argument: str, env: Any, seed: int | None = None) -> Any:
    """The real-time minimum-time controller (:meth:`controllers.mpc.MPCController.from_env`)."""
    from controllers.mpc import MPCController

    return MPCController.from_env(env)


def zero(argument: str, env: Any, seed: int | None = None) -> ConstantPolicy:
    """u = 0: the arm coasts."""
    return ConstantPolicy(0.0)


def random(argument: str, env: Any, seed: int | None = None) -> RandomPolicy:
    """Uniform actions, seeded with the first episode's seed."""
    return RandomPolicy(seed)
