"""Residual RL: an agent that corrects an expert at run time, ``a = clip(a_expert + scale a_agent, -1, 1)``.

    python -m training.rl.train --algo ppo --residual reference:0.1 --disturbance-mix robustness \\
        --total-timesteps 1000000 --seed 0 --out agents/ppo/residual-reference/seed-0

The expert (any model-based spec of :func:`training.harness.registry.make_policy`, built per env from that
env's declared settings, as the harness builds it) acts first; the agent sees
:func:`residual_features` -- the goal-relative observation and the expert's action -- and adds
``scale`` times its own action in [-1, 1]. An agent whose output is 0 is the expert, so training
starts from the expert's score and the question is whether RL improves on it. This is its own
leaderboard track ("expert at run time"): the expert runs with the agent.

``--disturbance-mix robustness`` gives the training envs the robustness benchmark's disturbances, one
category per sub-env at its middle level (:data:`robustness_mix`), so the agent learns where the
expert is weak. Choose an expert that tolerates an input it did not plan: ``python -m training.rl.residual``
(:func:`bias_probe`) measures that, and the reference, told of no disturbance, does not (see
docs/training.md). ``config.yaml`` records the expert, the scale and the penalty;
``training.harness.evaluate --policy ppo:PATH`` rebuilds :class:`ResidualPolicy` from it.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import ArrayLike, NDArray
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from training.common import progress
from training.harness.registry import make_policy, model_based
from underactuated_env.wrappers import RELATIVE_OBS_DIM, goal_relative

__all__ = [
    "RESIDUAL_OBS_DIM",
    "ResidualPolicy",
    "ResidualVecEnv",
    "parse_residual",
    "residual_features",
    "residual_space",
    "robustness_mix",
    "start_as_expert",
]

RESIDUAL_OBS_DIM = RELATIVE_OBS_DIM + 1
"""The agent's observation: :func:`~underactuated_env.wrappers.goal_relative` (9) and the expert's action."""


def residual_features(observations: ArrayLike, expert_actions: ArrayLike, max_velocity: float) -> NDArray[np.float32]:
    """``(n, 10)`` env observations and ``(n, 1)`` expert actions -> ``(n, 10)`` float32 agent observations."""
    obs = np.asarray(observations, dtype=np.float32).reshape(-1, 10)
    a = np.asarray(expert_actions, dtype=np.float32).reshape(-1, 1)
    return np.concatenate([goal_relative(obs, max_velocity), a], axis=1)


def residual_space() -> spaces.Box:
    """The observation space of :func:`residual_features`."""
    high = np.ones(RESIDUAL_OBS_DIM, dtype=np.float32)
    high[RELATIVE_OBS_DIM - 1] = np.sqrt(2.0)
    low = -high
    low[RELATIVE_OBS_DIM - 1] = 0.0
    return spaces.Box(low, high, dtype=np.float32)


def parse_residual(value: str) -> dict[str, Any]:
    """``EXPERT[:SCALE[:PENALTY]]`` (e.g. ``reference:0.05:1``) -> ``{"expert", "scale", "penalty"}``.

    ``scale`` in (0, 1] (default 0.1) bounds the correction; ``penalty`` >= 0 (default 1) is subtracted
    from the agent's reward times its squared correction (in [-1, 1]) every step: the expert's plans
    assume their own actions, so a correction with a mean acts on them as an unmodelled bias, and the
    agent should pay for every one it makes.
    """
    expert, *numbers = value.split(":")
    if expert not in model_based():
        raise ValueError(f"--residual expert must be reference, paper, optimal or arcs, got {expert!r}")
    if len(numbers) > 2:
        raise ValueError(f"--residual must be EXPERT[:SCALE[:PENALTY]], got {value!r}")
    try:
        given = [float(x) for x in numbers]
    except ValueError:
        raise ValueError(f"--residual scale and penalty must be numbers, got {value!r}") from None
    scale, penalty = given + [0.1, 1.0][len(given) :]
    if not 0 < scale <= 1:
        raise ValueError(f"--residual scale must be in (0, 1], got {scale}")
    if not 0 <= penalty < float("inf"):
        raise ValueError(f"--residual penalty must be a finite number >= 0, got {penalty}")
    return {"expert": expert, "scale": scale, "penalty": penalty}


def start_as_expert(model: Any) -> None:
    """Zero the last layer of ``model``'s action mean, so the untrained agent corrects nothing.

    Raises:
        TypeError: a model without a recognised actor (on-policy ``action_net``, off-policy ``actor.mu``).
    """
    import torch

    head = getattr(model.policy, "action_net", None)
    if head is None:
        mu = getattr(getattr(model, "actor", None), "mu", None)
        layers = [m for m in mu.modules() if isinstance(m, torch.nn.Linear)] if mu is not None else []
        head = layers[-1] if layers else None
    if not isinstance(head, torch.nn.Linear):
        raise TypeError(f"cannot find the action layer of a {type(model).__name__}")
    with torch.no_grad():
        head.weight.zero_()
        head.bias.zero_()


def robustness_mix() -> list[dict[str, Any]]:
    """Env kwargs per training sub-env: no disturbance, then each robustness category at its middle level."""
    from training.harness.robustness import CATEGORIES

    return [{}, *(cat.kwargs(cat.levels[len(cat.levels) // 2]) for cat in CATEGORIES)]


def _combine(expert: NDArray[np.float32], agent: ArrayLike, scale: float) -> NDArray[np.float32]:
    correction = np.clip(np.asarray(agent, dtype=np.float32).reshape(expert.shape), -1.0, 1.0)
    return np.clip(expert + np.float32(scale) * correction, -1.0, 1.0).astype(np.float32)


class ResidualPolicy:
    """The expert plus a trained agent's correction, behind SB3's ``predict`` (the state is the expert's)."""

    def __init__(self, expert: Any, agent: Any, scale: float, max_velocity: float) -> None:
        self.expert = expert
        self.agent = agent
        self.scale = float(scale)
        self.max_velocity = float(max_velocity)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        action, state = self.expert.predict(observation, state=state, episode_start=episode_start, deterministic=True)
        expert = np.asarray(action, dtype=np.float32)
        features = residual_features(observation, expert, self.max_velocity)
        correction, _ = self.agent.predict(features, deterministic=deterministic)
        out = _combine(expert.reshape(-1, 1), correction, self.scale)
        return out.reshape(expert.shape), state


class ResidualVecEnv(VecEnvWrapper):
    """A ``DummyVecEnv`` of plain envs seen through an expert: the agent acts with corrections.

    Each sub-env has its own expert, built from that env by :func:`training.harness.registry.make_policy`
    (so it is told that env's declared noise, delays and uncertainty, never their realizations). The
    expert's action for the observation the agent is shown is computed when that observation arrives
    and applied with the agent's correction at the next ``step``. A terminal observation (in
    ``infos``) gets an expert action of 0: the episode is over and its expert must not see it.
    """

    def __init__(self, venv: Any, expert: str, scale: float, penalty: float = 0.0) -> None:
        if not isinstance(venv, DummyVecEnv):
            raise TypeError(f"ResidualVecEnv needs a DummyVecEnv (its experts live in this process), got {type(venv)}")
        super().__init__(venv, observation_space=residual_space())
        self.experts = [make_policy(expert, env) for env in venv.envs]
        self.scale = float(scale)
        self.penalty = float(penalty)
        self.max_velocity = float(venv.envs[0].unwrapped.max_velocity)  # type: ignore[attr-defined]
        self._states: list[Any] = [None] * self.num_envs
        self._expert_actions = np.zeros((self.num_envs, 1), dtype=np.float32)
        self._corrections = np.zeros((self.num_envs, 1), dtype=np.float32)

    def _expert(self, obs: NDArray[np.float32], starts: Sequence[bool] | NDArray[np.bool_]) -> NDArray[np.float32]:
        for i, expert in enumerate(self.experts):
            start = np.array([bool(starts[i])])
            action, self._states[i] = expert.predict(
                obs[i], state=self._states[i], episode_start=start, deterministic=True
            )
            self._expert_actions[i] = np.asarray(action, dtype=np.float32).reshape(1)
        return residual_features(obs, self._expert_actions, self.max_velocity)

    def reset(self) -> VecEnvObs:
        obs = np.asarray(self.venv.reset(), dtype=np.float32)
        return self._expert(obs, [True] * self.num_envs)

    def step_async(self, actions: NDArray[Any]) -> None:
        self._corrections = np.clip(np.asarray(actions, dtype=np.float32).reshape(-1, 1), -1.0, 1.0)
        self.venv.step_async(_combine(self._expert_actions, self._corrections, self.scale))

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        rewards = rewards - self.penalty * np.square(self._corrections[:, 0])
        for i, done in enumerate(dones):
            if done and "terminal_observation" in infos[i]:
                last = np.asarray(infos[i]["terminal_observation"], dtype=np.float32)
                infos[i]["terminal_observation"] = residual_features(last, np.zeros(1), self.max_velocity)[0]
        return self._expert(np.asarray(obs, dtype=np.float32), dones), rewards, dones, infos


class _Constant:
    """An agent that always answers 1: at scale ``b`` the expert's actions get a bias of ``b``."""

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> Any:
        return np.ones((len(np.atleast_2d(observation)), 1), dtype=np.float32), state


def bias_probe(
    expert: str, biases: Sequence[float], episodes: int, seed: int, horizon: float, progress_bar: bool = False
) -> dict[float, float]:
    """``{bias: success rate}``: the expert with a constant correction ``bias`` (normalized; u gains
    ``bias * u_max``) on seeded random-goal episodes, success at 0.05 held for the last 10 s. What a
    residual agent's mean correction does to the expert before any learning."""
    from training.harness.evaluate import EvalConfig, episode_env
    from training.harness.scoring import record_episode
    from underactuated_env.evaluation import rollout

    scoring = EvalConfig(policy=expert, episodes=episodes, seed=seed, horizon=horizon, hold=10.0)
    rates = {}
    with progress.bar(f"{expert} + bias", len(biases) * episodes, progress_bar) as advance:
        for bias in biases:
            wins = 0
            for i in range(episodes):
                env = episode_env("Underactuated2R-v0", horizon, {})
                policy = make_policy(expert, env)
                if bias:
                    policy = ResidualPolicy(policy, _Constant(), bias, float(env.unwrapped.max_velocity))  # type: ignore[attr-defined]
                wins += record_episode(scoring, i, seed + i, rollout(env, policy, seed=seed + i)).success_coarse
                advance(1, 0)
            rates[float(bias)] = wins / episodes
    return rates


def main(argv: Sequence[str] | None = None) -> int:
    import argparse

    from training.common import cli

    parser = argparse.ArgumentParser(
        prog="python -m training.rl.residual",
        description="How an expert fares under a constant correction (a residual agent's bias)."
        " Training a residual agent: python -m training.rl.train --residual EXPERT[:SCALE[:PENALTY]] ...",
    )
    parser.add_argument("--expert", default="reference", choices=model_based())
    parser.add_argument("--bias", type=float, nargs="+", default=[0.0, 0.001, 0.002, 0.005], help="normalized")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=10010)
    parser.add_argument("--horizon", type=float, default=120.0, help="[s]")
    progress.add_flag(parser)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, 100_000)
        cli.seed("--seed", args.seed, span=args.episodes)
        cli.positive("--horizon", args.horizon)
        if args.horizon <= 10.0:
            raise ValueError(f"--horizon must exceed the 10 s hold, got {args.horizon}")
        for b in args.bias:
            if not -1 <= b <= 1:
                raise ValueError(f"--bias values must lie in [-1, 1], got {b}")
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    shown = progress.on_terminal(not args.no_progress_bar)
    rates = bias_probe(args.expert, args.bias, args.episodes, args.seed, args.horizon, shown)
    head = f"{args.expert}, {args.episodes} random-goal episodes from seed {args.seed}, {args.horizon:g} s"
    print(f"{head}, success at 0.05:")
    for bias, rate in rates.items():
        print(f"  bias {bias:g} (u + {bias * 10:g} rad/s^2 at u_max = 10): {rate:.0%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
