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
from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import OBS_DIM, obs_to_state

__all__ = [
    "BasePD",
    "ConstantPolicy",
    "RandomPolicy",
    "arcs",
    "layered",
    "layered_kind",
    "mpc",
    "optimal",
    "paper",
    "pd",
    "random",
    "reference",
    "zero",
]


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


class BasePD:
    """A smooth static feedback on the base alone: ``u = -(wn^2 e1 + 2 wn dq1)`` [rad/s^2], clipped to ``u_max``.

    ``e1`` the base's wrapped error [rad], ``wn`` [rad/s] the natural frequency (critically damped). It
    moves the arm along the line the linearization at rest can move along (the elbow follows passively)
    and never steers: the difficulty ladder's first-order yardstick (:data:`training.harness.suites.DIFFICULTY_LADDER`).
    """

    def __init__(self, u_max: float, wn: float = 1.0) -> None:
        if not (np.isfinite(u_max) and u_max > 0 and np.isfinite(wn) and wn > 0):
            raise ValueError(f"u_max and wn must be finite numbers > 0, got {u_max!r} and {wn!r}")
        self.u_max, self.wn = float(u_max), float(wn)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        state_rows, goal_rows = obs_to_state(np.reshape(observation, (-1, OBS_DIM)))
        e1 = wrap_angle(state_rows[:, 0] - goal_rows[:, 0])
        u = -(self.wn**2 * e1 + 2.0 * self.wn * state_rows[:, 2])
        a = np.clip(u / self.u_max, -1.0, 1.0).astype(np.float32).reshape(-1, 1)
        return (a[0] if np.ndim(observation) == 1 else a), state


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


def pd(argument: str, env: Any, seed: int | None = None) -> BasePD:
    """The base's PD law (:class:`BasePD`, ``wn`` = 1 rad/s) for the env's ``u_max``."""
    return BasePD(env.unwrapped.u_max)


def layered(argument: str, env: Any, seed: int | None = None) -> Any:
    """``layered:SPEC``: the policy ``SPEC`` names (a learned agent, say) behind the delay predictor and the
    Kalman filter the env declares a reason for (:func:`controllers.latency.compensate`,
    :func:`controllers.estimation.estimate`), the layers of the model-based controllers but the identification
    of K, which retunes a controller on its estimate and has nothing to retune in a network.

    Raises:
        ValueError: no ``SPEC``, a ``SPEC`` that is itself layered, or whatever ``SPEC``'s loader refuses.
    """
    from controllers.estimation import estimate
    from controllers.latency import compensate
    from training.harness.registry import make_policy

    _check_layered(argument)
    return estimate(compensate(make_policy(argument, env, seed), env), env)


def layered_kind(argument: str) -> str:
    """The kind of ``layered:SPEC`` is ``SPEC``'s: the layers are the harness's, not the method's."""
    from training.harness.registry import kind_of

    _check_layered(argument)
    return kind_of(argument)


def _check_layered(argument: str) -> None:
    if not argument:
        raise ValueError("layered: needs the policy to put behind the layers, e.g. layered:ppo:PATH/model.zip")
    if argument.lower().startswith("layered:"):
        raise ValueError(f"layered:{argument}: the policy is already behind the layers")
