"""The reference policy: stable-baselines3's ``predict`` over the three-phase steering.

At every decision point the controller reads the state from the observation
(:func:`underactuated_env.obs_to_state`'s arithmetic) and plans one open-loop segment
(:class:`.steering.Steering`), which it then plays out step by step: sampled feedback across
segments, open loop within one. Batched ``predict`` keeps one plan per env index.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.observations import checked_arm, checked_observation, episode_starts, observation_limit
from controllers.robust import declared_layers
from controllers.three_phase.config import ControllerConfig
from controllers.three_phase.steering import Steering
from controllers.three_phase.transition import EpisodeMemory
from underactuated_env.env import DEFAULT_MAX_VELOCITY
from underactuated_env.task import OBS_DIM
from underactuated_env.validation import nonnegative_finite

__all__ = ["PhaseRecord", "ThreePhaseController", "noise_settings"]

_OBS_SHAPE = (OBS_DIM,)


@dataclass
class PhaseRecord:
    """One planned segment: when it started [s from episode start], its phase and the state then."""

    time: float
    phase: str
    detail: str
    state: NDArray[np.float64]
    goal: NDArray[np.float64]
    duration: float


@dataclass
class _Episode:
    plan: NDArray[np.float32] = field(default_factory=lambda: np.zeros((0, 1), dtype=np.float32))
    """The planned actions ``(k, 1)`` float32; ``plan[cursor]`` is the next."""
    cursor: int = 0
    steps: int = 0
    phase: str = "start"
    history: list[PhaseRecord] = field(default_factory=list)
    keeps_history: bool = True
    """False for envs 1.. of a batch: only env 0's history is kept (memory would grow with N otherwise)."""
    memory: EpisodeMemory = field(default_factory=EpisodeMemory)
    """What the planning remembers between replans."""


@dataclass
class _Batch:
    """Plans of n envs for batched ``predict``: row j of ``table`` holds env j's plan, ``length[j]`` long.

    While a controller is in batched mode these arrays, not the episodes' ``plan``, ``cursor``
    and ``steps``, are current; ``ThreePhaseController._unbatch`` writes them back.
    """

    episodes: list[_Episode]
    table: NDArray[np.float32]
    """``(n, L)`` planned actions."""
    length: NDArray[np.int64]
    cursor: NDArray[np.int64]
    steps: NDArray[np.int64]
    rows: NDArray[np.int64]
    """``arange(n)``, to look up every env's next action at once."""

    @classmethod
    def of(cls, episodes: list[_Episode]) -> _Batch:
        """The batched form of the episodes' current plans (nothing is lost on entering batched mode)."""
        n = len(episodes)
        width = max([8, *(len(ep.plan) for ep in episodes)])
        batch = cls(
            episodes,
            np.zeros((n, width), dtype=np.float32),
            np.zeros(n, dtype=np.int64),
            np.zeros(n, dtype=np.int64),
            np.array([ep.steps for ep in episodes], dtype=np.int64),
            np.arange(n),
        )
        for j, ep in enumerate(episodes):
            batch.store(j, ep.plan, ep.cursor)
        return batch

    def store(self, j: int, plan: NDArray[np.float32], cursor: int = 0) -> None:
        """Put env j's plan ``(k, 1)`` in its row (widening the table if needed), its cursor at ``cursor``."""
        k = len(plan)
        if k > self.table.shape[1]:
            wider = np.zeros((len(self.table), max(k, 2 * self.table.shape[1])), dtype=np.float32)
            wider[:, : self.table.shape[1]] = self.table
            self.table = wider
        self.table[j, :k] = plan[:, 0]
        self.length[j] = k
        self.cursor[j] = cursor


def noise_settings(actuator_noise: float, observation_noise: float, dt: float) -> dict[str, float]:
    """The config changes for the noise an env declares (its levels, not their realizations).

    ``actuator_noise`` [rad/s^2] and ``observation_noise`` [rad, rad/s] are per-step standard
    deviations. Their velocity scale ``s = observation_noise + actuator_noise dt`` [rad/s] is what one
    step leaves unexplained: alignment counts as done below ``4 s`` (not 1e-6, which noise never
    meets), and the practical band is ``4 s``, at least 2.5e-4 and at most 0.02 [rad], or 0.01 where the
    measurement noise is the larger part of ``s`` (the filter then knows the elbow's momentum only
    roughly, and a hold in a wide band drifted out of it unseen). The hold removes the base's whole speed
    each step (``hold_gain`` 1) where the input noise is the larger part, 0.4 of it where the measurement
    noise is (it would be fed back in full), with a settle time of 0.25 s there (the critically damped
    8 rad/s PD this hold replaced, which tuning found better under measurement noise). Without noise: ``{}``
    (the exact end game).
    """
    s = observation_noise + actuator_noise * dt
    if s <= 0.0:
        return {}
    measured = observation_noise >= actuator_noise * dt
    band = min(0.01 if measured else 0.02, max(2.5e-4, 4.0 * s))
    hold = {"hold_gain": 0.4, "hold_settle_time": 0.25} if measured else {"hold_gain": 1.0, "hold_settle_time": 2.0}
    return {"align_tolerance": max(1e-6, 4.0 * s), "practical_band": band, **hold}


def _decode(obs: list[float]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`obs_to_state` of one observation's 10 values, on floats: ``(state (4,), goal (2,))``."""
    c1, s1, c2, s2, dq1, dq2, gc1, gs1, gc2, gs2 = obs
    state = np.array([math.atan2(s1, c1), math.atan2(s2, c2), dq1, dq2])
    return state, np.array([math.atan2(gs1, gc1), math.atan2(gs2, gc2)])


class ThreePhaseController:
    """Reference policy: alignment, transition, contraction (iterative steering).

    Implements stable-baselines3's ``predict`` on observations alone, single ``(10,)`` or
    batched ``(n_envs, 10)``; one plan is kept per env index. Actions are ``u / u_max`` and
    every planned ``|u|`` is at most ``amplitude_fraction * u_max``.

    Args:
        K: coupling constant the controller assumes [-].
        dt: control period of the env [s].
        u_max: input bound of the env [rad/s^2] (action 1.0).
        config: tuning, :class:`ControllerConfig`.
        max_velocity: the env's velocity bound [rad/s]: observations never exceed it (the env clips
            them), so ``predict`` refuses one that does, as outside the observation space.
        friction: the elbow's viscous friction [1/s] the planning's cycle model simulates (``ddq2``
            gains ``-friction dq2``; 0, the paper's frictionless model). The env does not declare it:
            :class:`controllers.adaptation.AdaptiveCoupling` identifies it and rebuilds the controller.
    """

    def __init__(
        self,
        K: float,
        dt: float,
        u_max: float,
        config: ControllerConfig | None = None,
        max_velocity: float = DEFAULT_MAX_VELOCITY,
        friction: float = 0.0,
    ) -> None:
        self.K, self.dt, self.u_max, self.max_velocity = checked_arm(K, dt, u_max, max_velocity)
        self.friction = nonnegative_finite("friction", friction)
        if config is not None and not isinstance(config, ControllerConfig):
            raise ValueError(f"config must be a ControllerConfig or None, got {config!r}")
        self.config = config or ControllerConfig()
        self.a_max = self.config.amplitude_fraction * self.u_max
        self._episodes: list[_Episode] = []
        self._batch: _Batch | None = None
        """Batched mode: the episodes' plans, cursors and step counts as arrays (see :class:`_Batch`)."""
        self.steering = Steering(
            self.K,
            self.dt,
            self.a_max,
            self.config,
            speed_limit=self.config.speed_margin * self.max_velocity,
            friction=self.friction,
        )
        """The planning (phases, planner, cycle model); the rest of this class is the policy interface."""

    @classmethod
    def from_env(
        cls, env: gym.Env[Any, Any], *, robust: bool = True, identify_friction: bool = True, **config: Any
    ) -> Any:
        """The controller for an env's arm (``K``, ``dt``, ``u_max``, ``max_velocity`` of ``env.unwrapped``),
        behind the layers for what the env declares (:func:`controllers.robust.declared_layers`).

        ``config`` sets :class:`ControllerConfig` fields (over the settings for the declared noise levels,
        :func:`noise_settings`). With ``robust`` (the default) the controller is identified and rebuilt on
        a declared K range, the elbow's friction is identified (``identify_friction``; not under declared
        noise), delays are predicted and noise filtered: the policy the harness evaluates as ``reference``.
        ``robust=False`` returns the bare law, a :class:`ThreePhaseController`.
        """
        base: Any = env.unwrapped
        for name in ("K", "dt", "u_max"):
            if not hasattr(base, name):
                raise ValueError(f"env has no attribute {name!r}; expected an Underactuated2R env")
        vmax = getattr(base, "max_velocity", DEFAULT_MAX_VELOCITY)
        declared = getattr(base, "disturbances", None)
        if declared is not None:
            config = {**noise_settings(declared.actuator_noise, declared.observation_noise, base.dt), **config}
        bare = cls(base.K, base.dt, base.u_max, ControllerConfig(**config), max_velocity=vmax)
        if not robust:
            return bare

        def build(K: float, friction: float) -> ThreePhaseController:
            return cls(K, bare.dt, bare.u_max, bare.config, max_velocity=vmax, friction=friction)

        return declared_layers(build, env, identify_friction=identify_friction)

    def with_config(self, **changes: Any) -> ThreePhaseController:
        """A new controller with some config fields changed."""
        return ThreePhaseController(
            self.K, self.dt, self.u_max, replace(self.config, **changes), self.max_velocity, self.friction
        )

    # ------------------------------------------------------------------ policy API
    def reset(self) -> None:
        """Forget every plan (start of new episodes)."""
        self._episodes = []
        self._batch = None

    @property
    def history(self) -> list[PhaseRecord]:
        """Planned segments of env 0's current episode (one record per replan).

        Only env 0's history is kept: batched over many envs and long episodes, every env's
        records would take memory in proportion to N times the episode length.
        """
        return self._episodes[0].history if self._episodes else []

    @property
    def phase(self) -> str:
        """Phase of env 0's current segment."""
        return self._episodes[0].phase if self._episodes else "start"

    def predict(
        self,
        observation: NDArray[Any],
        state: tuple[NDArray[Any], ...] | None = None,
        episode_start: NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], tuple[NDArray[Any], ...] | None]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` float32 in [-1, 1] for observations ``(10,)`` or ``(n_envs, 10)``.

        ``state`` is passed through (the controller keeps its plans itself); ``episode_start``
        ``(n_envs,)`` clears the plan of each env where it is True. ``deterministic`` is ignored:
        the controller is deterministic.
        """
        episodes = self._episodes
        if (
            episode_start is None
            and len(episodes) == 1
            and type(observation) is np.ndarray
            and observation.shape == _OBS_SHAPE
            and observation.dtype.kind == "f"
            and self._batch is None
        ):
            # one env (the common case): between replans the next planned action, the state unread;
            # a finite sum proves every entry finite (cheaper than np.isfinite(...).all())
            values = observation.tolist()
            if not math.isfinite(sum(values)) and not np.isfinite(observation).all():
                raise ValueError("observation contains NaN or inf")
            limit = self._obs_limit
            if not (-limit <= values[4] <= limit and -limit <= values[5] <= limit):
                raise ValueError(f"observation velocities {values[4:6]} exceed max_velocity={self.max_velocity}")
            return self._next_action(episodes[0], values), state
        obs = checked_observation(observation, self.max_velocity)
        n = 1 if obs.ndim == 1 else obs.shape[0]
        starts: list[int] = []
        if episode_start is not None:
            starts = episode_starts(episode_start, n)
        if obs.ndim == 1:
            self._unbatch()
            if len(self._episodes) != 1 or starts:
                self._episodes = [_Episode()]
            return self._next_action(self._episodes[0], obs.tolist()), state
        return self._batched_actions(obs, starts), state

    @property
    def _obs_limit(self) -> float:
        return observation_limit(self.max_velocity)

    def _next_action(self, ep: _Episode, values: list[float]) -> NDArray[np.float32]:
        """The next planned action ``(1,)`` of one env, planning anew from ``values`` (its observation) if due."""
        k = ep.cursor
        if k >= len(ep.plan):  # sampled feedback: the state is read only when a new plan is made
            self._replan(ep, *_decode(values))
            k = 0
        ep.steps += 1
        ep.cursor = k + 1
        return ep.plan[k]

    def _batched_actions(self, obs: NDArray[np.float64], starts: list[int]) -> NDArray[np.float32]:
        """Actions ``(n, 1)`` for observations ``(n, 10)``: one array lookup for all, a replan only where due."""
        n = obs.shape[0]
        batch = self._batch
        if batch is None or len(batch.episodes) != n:
            if len(self._episodes) != n:
                self._episodes = [_Episode(keeps_history=j == 0) for j in range(n)]
            batch = self._batch = _Batch.of(self._episodes)
        for j in starts:
            batch.episodes[j] = _Episode(keeps_history=j == 0)  # the same list as self._episodes
            batch.length[j] = batch.cursor[j] = batch.steps[j] = 0
        due = np.flatnonzero(batch.cursor >= batch.length)
        if len(due):
            for j, values in zip(due.tolist(), obs[due].tolist(), strict=True):
                ep = batch.episodes[j]
                ep.steps = int(batch.steps[j])
                self._replan(ep, *_decode(values))
                batch.store(j, ep.plan)
        actions = batch.table[batch.rows, batch.cursor].reshape(n, 1)
        batch.cursor += 1
        batch.steps += 1
        return actions

    def _unbatch(self) -> None:
        """Leave batched mode: the plans, cursors and step counts go back to the episodes."""
        batch = self._batch
        if batch is None:
            return
        for j, ep in enumerate(batch.episodes):
            ep.plan = batch.table[j, : batch.length[j]].reshape(-1, 1).copy()
            ep.cursor, ep.steps = int(batch.cursor[j]), int(batch.steps[j])
        self._batch = None

    def _replan(self, ep: _Episode, state: NDArray[np.float64], goal: NDArray[np.float64]) -> None:
        """Plan from ``state (4,)`` and ``goal (2,)`` (fresh arrays, kept in the history)."""
        phase, detail, inputs = self.steering.plan(state, goal, ep.memory)
        if len(inputs) == 0:
            raise RuntimeError(f"the {phase} planner ({detail}) returned an empty plan")
        actions = inputs / self.u_max
        np.minimum(np.maximum(actions, -1.0, out=actions), 1.0, out=actions)  # np.clip's bits, faster
        ep.plan = actions.astype(np.float32).reshape(-1, 1)
        ep.cursor = 0
        ep.phase = phase
        if ep.keeps_history:
            ep.history.append(PhaseRecord(ep.steps * self.dt, phase, detail, state, goal, len(inputs) * self.dt))
