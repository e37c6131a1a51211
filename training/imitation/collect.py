"""Demonstrations as a Minari dataset: an expert's seeded episodes, written on demand.

    python -m training.imitation.collect --policy optimal --episodes 100 --seed 20000 --out datasets \\
        [--env-id Underactuated2R-v0] [--horizon 30] [--settled-for 1] [--env-kwargs actuator_noise=0.1] \\
        [--dataset-id underactuated2r/optimal-v0] [--workers 2 | --scheduler ADDRESS]

Episode ``i`` resets with seed ``seed + i`` and runs the policy (any spec of
:func:`training.harness.registry.make_policy`) until its errors have stayed below 1e-3 (rad, rad/s) for
``--settled-for`` seconds (the episode is then truncated: the demonstration ends once the expert holds
the goal) or the horizon ends. Each step records the observation the policy saw, its action
(normalized, as the env takes it), the reward and the episode-end flags; ``infos["state"]`` holds the
true state (q1, q2, dq1, dq2) behind every observation, so an imitation learner can tell noise from
the expert's intent.

Disturbances go through ``--env-kwargs``: with ``actuator_noise`` the expert's recorded action is the
one it chose, while the plant received it plus noise, so the dataset shows the expert correcting
from states off its own path (DART, Laskey et al. 2017) -- what behaviour cloning needs to recover
from its own errors.

The dataset lands in ``--out/<dataset-id>/`` (Minari's layout: ``data/`` with its metadata and episodes); load
it with ``minari.load_dataset(id)`` after ``MINARI_DATASETS_PATH=--out`` or with
:func:`load_demonstrations`. It is written into a temporary folder beside it and renamed when
complete, so a failed run leaves nothing. Needs the ``[rl]`` extra (``minari[hdf5]``).
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import sys
import tempfile
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

import underactuated_env
from training.common import cli
from training.common.cli import parse_key_values
from training.common.fanout import Pool, Task, TaskFailures, add_arguments, in_process, open_pool, options_from
from training.harness.evaluate import episode_env
from training.harness.registry import make_policy
from underactuated_env.evaluation import goal_errors

__all__ = ["CollectConfig", "Demonstrations", "collect", "load_demonstrations", "main", "write_dataset"]

SETTLE_TOLERANCE = 1e-3
"""Errors below this (rad, rad/s) count as settled for ``settled_for``."""


@dataclass(frozen=True)
class CollectConfig:
    """What to collect: ``episodes`` seeded episodes of ``env_id`` under ``policy``."""

    policy: str
    env_id: str = "Underactuated2R-v0"
    episodes: int = 100
    seed: int = 20000
    horizon: float = 30.0
    """Longest episode [s]."""
    settled_for: float = 1.0
    """End an episode once its errors stayed below 1e-3 this long [s]."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    def make_env(self) -> gym.Env[Any, Any]:
        return episode_env(self.env_id, self.horizon, self.env_kwargs)


@dataclass
class Episode:
    """One demonstration: ``observations (N+1, 10)``, ``actions (N, 1)``, ``rewards (N,)``, the end flags
    ``(N,)`` and ``states (N+1, 4)`` (the true q1, q2, dq1, dq2 [rad, rad/s])."""

    seed: int
    observations: NDArray[np.float32]
    actions: NDArray[np.float32]
    rewards: NDArray[np.float64]
    terminations: NDArray[np.bool_]
    truncations: NDArray[np.bool_]
    states: NDArray[np.float64]


def _episode(cfg: CollectConfig, env: gym.Env[Any, Any], policy: Any, seed: int) -> Episode:
    dt = float(env.unwrapped.dt)  # type: ignore[attr-defined]
    hold_steps = max(1, math.ceil(cfg.settled_for / dt))
    obs, info = env.reset(seed=seed)
    if hasattr(policy, "reset"):
        policy.reset()
    goal = np.asarray(info["goal"], dtype=np.float64)
    observations, actions, rewards, terms, truncs = [obs], [], [], [], []
    states = [np.asarray(info["state"], dtype=np.float64)]
    settled = 0
    start = True
    while True:
        action, _ = policy.predict(obs, episode_start=np.array([start]), deterministic=True)
        start = False
        action = np.asarray(action, dtype=np.float32).reshape(1)
        obs, reward, terminated, truncated, info = env.step(action)
        state = np.asarray(info["state"], dtype=np.float64)
        inside = bool(np.all(np.abs(goal_errors(state, goal)) < SETTLE_TOLERANCE))
        settled = settled + 1 if inside else 0
        truncated = bool(truncated) or settled >= hold_steps
        observations.append(obs)
        actions.append(action)
        rewards.append(float(reward))
        terms.append(bool(terminated))
        truncs.append(truncated and not terminated)
        states.append(state)
        if terminated or truncated:
            break
    return Episode(
        seed=seed,
        observations=np.asarray(observations, dtype=np.float32),
        actions=np.asarray(actions, dtype=np.float32),
        rewards=np.asarray(rewards, dtype=np.float64),
        terminations=np.asarray(terms, dtype=bool),
        truncations=np.asarray(truncs, dtype=bool),
        states=np.asarray(states, dtype=np.float64),
    )


def _collect_block(cfg: CollectConfig, indices: Sequence[int]) -> list[Episode]:
    if ":" in cfg.policy:
        import torch

        torch.set_num_threads(1)
    env = cfg.make_env()
    policy = make_policy(cfg.policy, env, seed=cfg.seed + indices[0])
    try:
        return [_episode(cfg, env, policy, cfg.seed + i) for i in indices]
    finally:
        env.close()


def collect(cfg: CollectConfig, pool: Pool | None = None, block: int = 5) -> list[Episode]:
    """Every episode of ``cfg`` in seed order, in tasks of ``block`` episodes (one policy each), here or on
    ``pool``.

    Raises:
        training.common.fanout.TaskFailures: naming the blocks of episodes that failed.
    """
    blocks = [list(range(i, min(i + block, cfg.episodes))) for i in range(0, cfg.episodes, block)]
    tasks = [Task(_collect_block, (cfg, b), f"seeds {cfg.seed + b[0]}-{cfg.seed + b[-1]}", len(b)) for b in blocks]
    parts = (pool or in_process()).run(tasks, desc=f"collect {cfg.policy}")
    return [episode for part in parts for episode in part]


def write_dataset(cfg: CollectConfig, episodes: Sequence[Episode], out: Path, dataset_id: str) -> Path:
    """Write ``episodes`` as the Minari dataset ``dataset_id`` under ``out``; returns its folder.

    Raises:
        FileExistsError: if ``out/dataset_id`` exists (nothing is written).
    """
    import minari
    from minari.data_collector import EpisodeBuffer

    target = out / dataset_id
    if target.exists():
        raise FileExistsError(f"{target} exists: remove it or choose another --dataset-id")
    out.mkdir(parents=True, exist_ok=True)
    buffers = [
        EpisodeBuffer(
            id=k,
            seed=ep.seed,
            observations=ep.observations,
            actions=ep.actions,
            rewards=ep.rewards.tolist(),
            terminations=ep.terminations.tolist(),
            truncations=ep.truncations.tolist(),
            infos={"state": ep.states},
        )
        for k, ep in enumerate(episodes)
    ]
    env = cfg.make_env()
    staging = Path(tempfile.mkdtemp(prefix=".collect-", dir=out))
    previous = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(staging)
    try:
        with warnings.catch_warnings():
            # Minari asks for a contact e-mail on every dataset; these are generated locally, not published
            warnings.filterwarnings("ignore", message="`author_email` is set to None")
            minari.create_dataset_from_buffers(
                dataset_id=dataset_id,
                buffer=buffers,
                env=env,
                eval_env=env.spec,
                algorithm_name=cfg.policy,
                author="underactuated-env (training.imitation.collect)",
                code_permalink="training/collect.py",
                description=(
                    f"{len(episodes)} episodes of {cfg.env_id} from seed {cfg.seed} under the policy {cfg.policy!r}, "
                    f"ended {cfg.settled_for:g} s after settling at 1e-3 or at {cfg.horizon:g} s; "
                    f"env kwargs {cfg.env_kwargs}; infos['state'] is the true state."
                ),
                ref_min_score=None,
                ref_max_score=None,
            )
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(staging / dataset_id, target)
    finally:
        env.close()
        if previous is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = previous
        shutil.rmtree(staging, ignore_errors=True)
    return target


@dataclass
class Demonstrations:
    """A dataset flattened into transitions: ``observations (M, 10)`` float32 and the actions taken there
    ``(M, 1)``, with ``episode (M,)`` (the index of each transition's episode) and ``states (M, 4)``."""

    observations: NDArray[np.float32]
    actions: NDArray[np.float32]
    episode: NDArray[np.int64]
    states: NDArray[np.float64]


def load_demonstrations(path: Path) -> Demonstrations:
    """The transitions of the Minari dataset in folder ``path`` (``out/<dataset-id>``)."""
    from minari.dataset.minari_dataset import MinariDataset

    data = Path(path) / "data"
    if not data.is_dir():
        raise FileNotFoundError(f"{path} is not a Minari dataset (no {data})")
    dataset = MinariDataset(data)
    obs, act, ep_index, states = [], [], [], []
    for k, ep in enumerate(dataset.iterate_episodes()):
        n = len(ep.actions)
        obs.append(np.asarray(ep.observations[:n], dtype=np.float32))
        act.append(np.asarray(ep.actions, dtype=np.float32).reshape(n, -1))
        ep_index.append(np.full(n, k, dtype=np.int64))
        states.append(np.asarray(ep.infos["state"][:n], dtype=np.float64))
    return Demonstrations(np.concatenate(obs), np.concatenate(act), np.concatenate(ep_index), np.concatenate(states))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.imitation.collect",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.imitation.collect --policy reference --episodes 20 --seed 20000"
        " --out datasets",
    )
    parser.add_argument("--policy", required=True, help="the expert: reference, paper, optimal or ALGO:PATH")
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the suite")
    parser.add_argument("--episodes", type=int, default=100, help="episodes (seeds seed .. seed + episodes - 1)")
    parser.add_argument("--seed", type=int, default=20000, help="episode i resets with seed + i")
    parser.add_argument("--horizon", type=float, default=30.0, help="longest episode [s]")
    parser.add_argument(
        "--settled-for", type=float, default=1.0, help="end an episode once settled at 1e-3 this long [s]"
    )
    parser.add_argument(
        "--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="the env's arguments (true/false are booleans)"
    )
    parser.add_argument("--out", type=Path, required=True, help="datasets folder (the dataset goes in OUT/ID)")
    parser.add_argument(
        "--dataset-id", default=None, help="Minari id (default: underactuated2r/<policy>-v0, ':' and '/' made '-')"
    )
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        cli.positive("--horizon", args.horizon)
        cli.positive("--settled-for", args.settled_for)
        known = underactuated_env.ENV_IDS
        if args.env_id not in known:
            raise ValueError(f"--env-id must be one of {', '.join(known)}, got {args.env_id!r}")
        cli.writable_folder("--out", args.out)
        name = args.policy.replace(":", "-").replace("/", "-").replace(".", "-")
        dataset_id = args.dataset_id or f"underactuated2r/{name}-v0"
        if (args.out / dataset_id).exists():
            raise ValueError(f"--dataset-id {dataset_id}: {args.out / dataset_id} exists")
        cfg = CollectConfig(
            policy=args.policy,
            env_id=args.env_id,
            episodes=args.episodes,
            seed=args.seed,
            horizon=args.horizon,
            settled_for=args.settled_for,
            env_kwargs=parse_key_values(args.env_kwargs),
        )
        env = cfg.make_env()  # bad env kwargs fail here, before any episode
        try:
            make_policy(cfg.policy, env, seed=cfg.seed)  # and a bad policy spec
        finally:
            env.close()
        t0 = time.perf_counter()
        with open_pool(options) as pool:
            episodes = collect(cfg, pool)
        target = write_dataset(cfg, episodes, args.out, dataset_id)
    except TaskFailures as err:
        print(f"error: {err}; nothing written", file=sys.stderr)
        return 1
    except (ValueError, TypeError, FileNotFoundError, FileExistsError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    steps = sum(len(ep.actions) for ep in episodes)
    size = sum(f.stat().st_size for f in target.rglob("*") if f.is_file())
    print(
        f"{len(episodes)} episodes, {steps} steps in {time.perf_counter() - t0:.0f} s; "
        f"wrote {target} ({size / 1e6:.1f} MB)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
