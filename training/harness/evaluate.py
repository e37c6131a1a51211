"""One evaluation harness for every policy, on the same seeded episodes.

    python -m training.harness.evaluate --policy reference --env-id Underactuated2R-v0 \\
        --episodes 200 --seed 0 --out results/eval/reference.json

Episode ``i`` resets the env with ``seed + i``, so every policy meets the same starts and
goals. Episodes run in blocks of ``batch_size`` consecutive indices, stepped together with one
batched ``predict`` per step; each block is one task of :mod:`training.common.fanout`, run here, on
``--workers N`` local processes or on a Dask cluster (``--scheduler ADDRESS``). The blocks do not depend
on where they run, so neither do the results.
Episodes run for ``--horizon`` seconds without stopping at the first success
(``terminate_on_success=False``) so that "staying there" can be checked: an episode
succeeds when all four errors are inside the tolerances (default 1e-3 rad, 1e-3 rad/s)
from its settling time to its end, and it settled at least ``--hold`` seconds before the
end. Writes ``FILE.json`` (``summary`` and one record per episode) and ``FILE.csv``,
atomically.

With ``--t-star FILE`` (written by ``python -m training.harness.min_time`` for the same suite, seed and
episodes) every record carries the episode's minimum time ``T*`` and ``settle / T*``, and the
summary their median and 90th percentile over successful episodes.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import gymnasium as gym

import underactuated_env
from training.common import cli
from training.common.cli import parse_key_values
from training.common.fanout import Pool, Task, TaskFailures, add_arguments, in_process, open_pool, options_from
from training.harness.registry import make_policy
from training.harness.scoring import LADDER, EpisodeRecord, against_t_star, record_episode, summarize
from underactuated_env.evaluation import rollout_batch
from underactuated_env.io import atomic_write_text

__all__ = [
    "LADDER",
    "EpisodeRecord",
    "EvalConfig",
    "check",
    "episode_env",
    "episode_tasks",
    "episodes_of",
    "evaluate",
    "finish",
    "main",
    "make_env",
    "parse_key_values",
    "read_json",
    "run_episodes",
    "summarize",
    "with_t_star",
    "write_json",
    "write_results",
]


@dataclass
class EvalConfig:
    """What :func:`evaluate` runs; stored with the results."""

    policy: str
    env_id: str = "Underactuated2R-v0"
    episodes: int = 200
    seed: int = 0
    horizon: float = 150.0
    hold: float = 10.0
    angle_tolerance: float = 1e-3
    velocity_tolerance: float = 1e-3
    coarse_tolerance: float = 0.05
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    batch_size: int = 25
    """Episodes stepped together, one batched ``predict`` per step (blocks of consecutive indices)."""
    t_star_file: str | None = None
    """``training.harness.min_time`` results for these episodes (``settle / T*`` per episode)."""


def episode_env(env_id: str, horizon: float, env_kwargs: dict[str, Any]) -> gym.Env[Any, Any]:
    """``env_id`` with ``env_kwargs``, running ``horizon`` seconds [s] without stopping at success: the
    harness's episodes are its own, so a training run's ``terminate_on_success`` or ``max_episode_steps`` in
    ``env_kwargs`` gives way to them."""
    dt = float(env_kwargs.get("dt", underactuated_env.DEFAULT_DT))
    episode = {"terminate_on_success": False, "max_episode_steps": round(horizon / dt)}
    return gym.make(env_id, **{**env_kwargs, **episode})


def make_env(cfg: EvalConfig) -> gym.Env[Any, Any]:
    """One env of ``cfg``'s suite and horizon (:func:`episode_env`)."""
    return episode_env(cfg.env_id, cfg.horizon, cfg.env_kwargs)


def _blocks(episodes: Sequence[int], size: int) -> list[list[int]]:
    """Episode indices grouped in fixed blocks of ``size`` by index (the same whatever the worker count)."""
    by_block: dict[int, list[int]] = {}
    for i in episodes:
        by_block.setdefault(i // size, []).append(i)
    return [by_block[k] for k in sorted(by_block)]


def run_episodes(cfg: EvalConfig, episodes: Sequence[int]) -> list[EpisodeRecord]:
    """The records of episodes ``episodes`` (indices) of ``cfg``, in this process, block by block."""
    if ":" in cfg.policy:  # a torch model: one thread per worker (threads oversubscribe 2 cores badly)
        import torch

        torch.set_num_threads(1)
    records = []
    for block in _blocks(episodes, cfg.batch_size):
        envs = [make_env(cfg) for _ in block]
        seeds = [cfg.seed + i for i in block]
        policy = make_policy(cfg.policy, envs[0], seed=seeds[0])
        for i, seed, traj in zip(block, seeds, rollout_batch(envs, policy, seeds), strict=True):
            records.append(record_episode(cfg, i, seed, traj))
        for env in envs:
            env.close()
    return records


def episode_tasks(cfg: EvalConfig) -> list[Task[list[EpisodeRecord]]]:
    """``cfg``'s episodes as :func:`run_episodes` tasks, one per block of ``cfg.batch_size`` indices."""
    blocks = _blocks(range(cfg.episodes), cfg.batch_size)
    return [Task(run_episodes, (cfg, b), _label(cfg.seed, b[0], b[-1]), len(b)) for b in blocks]


def _label(seed: int, first: int, last: int) -> str:
    return f"episodes {first}-{last} (seeds {seed + first}-{seed + last})"


def check(cfg: EvalConfig) -> None:
    """Fail fast, before any rollout, on a bad policy spec, model file, env id or env argument."""
    env = make_env(cfg)
    make_policy(cfg.policy, env, seed=cfg.seed)
    env.close()


def finish(cfg: EvalConfig, parts: Sequence[list[EpisodeRecord]]) -> tuple[dict[str, Any], list[EpisodeRecord]]:
    """The summary and records of :func:`episode_tasks`' results ``parts`` (with ``T*`` if ``cfg`` names a file)."""
    records = [r for part in parts for r in part]
    if cfg.t_star_file is not None:
        _, records = with_t_star(cfg, records, Path(cfg.t_star_file))
    return summarize(records), records


def evaluate(cfg: EvalConfig, pool: Pool | None = None) -> tuple[dict[str, Any], list[EpisodeRecord]]:
    """Run ``cfg.episodes`` seeded episodes, here or on ``pool``; the summary and the records in episode order.

    Raises:
        training.common.fanout.TaskFailures: naming the blocks of episodes that raised or were lost.
    """
    check(cfg)
    return finish(cfg, (pool or in_process()).run(episode_tasks(cfg), desc=cfg.policy))


def episodes_of(env_id: Any) -> Any:
    """The env id whose seeded episodes ``env_id`` runs: ``Underactuated2RGoal-v0`` (HER's dict observations)
    resets to the same starts and goals as ``Underactuated2R-v0``; every other id is its own."""
    return "Underactuated2R-v0" if env_id == underactuated_env.GOAL_ENV_ID else env_id


def with_t_star(
    cfg: EvalConfig, records: Sequence[EpisodeRecord], path: Path
) -> tuple[EvalConfig, list[EpisodeRecord]]:
    """``cfg`` naming the T* file ``path`` and its ``records`` each with the episode's ``T*`` and ``settle / T*``.

    Raises:
        ValueError: as :func:`load_t_star` (nothing is changed then).
    """
    cfg = replace(cfg, t_star_file=str(path))
    t_star = load_t_star(path, cfg)
    return cfg, [against_t_star(r, t_star.get(r.seed)) for r in records]


def load_t_star(path: Path, cfg: EvalConfig) -> dict[int, float]:
    """``seed -> T*`` [s] from a ``training.harness.min_time`` file made for ``cfg``'s env id and env arguments.

    Raises:
        ValueError: if the file is missing, unreadable, for another suite or arm, or lacks an episode.
    """
    try:
        data = json.loads(path.read_text())
        config, episodes = data["config"], data["episodes"]
        table = {int(e["seed"]): e["t_star"] for e in episodes}
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise ValueError(f"--t-star {path}: not a training.harness.min_time results file ({err})") from None
    if episodes_of(config.get("env_id")) != episodes_of(cfg.env_id) or config.get("env_kwargs", {}) != cfg.env_kwargs:
        raise ValueError(
            f"--t-star {path} was made for {config.get('env_id')} {config.get('env_kwargs')}, "
            f"not {cfg.env_id} {cfg.env_kwargs}"
        )
    missing = [cfg.seed + i for i in range(cfg.episodes) if cfg.seed + i not in table]
    if missing:
        raise ValueError(f"--t-star {path} has no episode for seeds {missing[:5]}{' ...' if len(missing) > 5 else ''}")
    return {seed: float(t) for seed, t in table.items() if t is not None}


def read_json(path: Path) -> tuple[EvalConfig, list[EpisodeRecord]]:
    """The config and records of an evaluation file written by :func:`write_json` (fields a newer version added
    take their defaults; fields this version does not know are dropped).

    Raises:
        ValueError: if ``path`` is not such a file.
    """
    try:
        data = json.loads(path.read_text())
        known_cfg = {f.name for f in fields(EvalConfig)}
        known_rec = {f.name for f in fields(EpisodeRecord)}
        cfg = EvalConfig(**{k: v for k, v in data["config"].items() if k in known_cfg})
        records = [EpisodeRecord(**{k: v for k, v in e.items() if k in known_rec}) for e in data["episodes"]]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise ValueError(f"{path}: not an evaluation file ({err})") from None
    return cfg, records


def write_json(path: Path, cfg: EvalConfig, summary: dict[str, Any], records: Sequence[EpisodeRecord]) -> None:
    """``path`` (.json): the config, the summary and one record per episode, written atomically."""
    payload = {"config": asdict(cfg), "summary": summary, "episodes": [asdict(r) for r in records]}
    atomic_write_text(path, json.dumps(payload, indent=1) + "\n")


def write_results(path: Path, cfg: EvalConfig, summary: dict[str, Any], records: Sequence[EpisodeRecord]) -> None:
    """``path`` (.json, :func:`write_json`) and the same name with .csv (a row per episode), each atomically."""
    write_json(path, cfg, summary, records)
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(
        ["episode", "seed", "success", "settling_time", "control_effort", "max_abs_u", "return", "steps"]
        + [f"goal_{k}" for k in ("q1", "q2")]
        + [f"final_{k}" for k in ("e1", "e2", "dq1", "dq2")]
        + [f"settling_time_at_{k}" for k in LADDER]
        + ["closest_approach"]
    )

    def opt(value: float | None, fmt: str) -> str:
        return "" if value is None else format(value, fmt)

    for r in records:
        writer.writerow(
            [r.episode, r.seed, int(r.success), opt(r.settling_time, ".3f")]
            + [f"{r.control_effort:.6g}", f"{r.max_abs_u:.6g}", f"{r.episode_return:.6g}", r.steps]
            + [f"{g:.6f}" for g in r.goal]
            + [f"{e:.3e}" for e in r.final_errors]
            + [opt(r.settling_time_at.get(k), ".3f") for k in LADDER]
            + [opt(r.closest_approach, ".3e")]
        )
    atomic_write_text(path.with_suffix(".csv"), buf.getvalue())


def format_summary(cfg: EvalConfig, summary: dict[str, Any]) -> str:
    """The summary as labelled lines, with units (the JSON file holds the same figures)."""

    def num(value: float | None, fmt: str = ".3g") -> str:
        return "-" if value is None else format(value, fmt)

    n = summary["episodes"]
    ladder = ", ".join(f"{k}: {v:.0%}" for k, v in summary.get("success_rate_at", {}).items())
    finals = summary["final_abs_error_median"] or {}
    lines = [
        f"{cfg.policy} on {cfg.env_id} {cfg.env_kwargs or ''}".rstrip()
        + f": {n} episodes from seed {cfg.seed}, {cfg.horizon:g} s each",
        f"  success at {cfg.angle_tolerance:g} rad / {cfg.velocity_tolerance:g} rad/s (held {cfg.hold:g} s): "
        f"{summary['successes']}/{n} ({summary['success_rate']:.1%})",
        f"  settling time [s]: median {num(summary['settling_time_median'])}, "
        f"p90 {num(summary['settling_time_p90'])}, max {num(summary['settling_time_max'])}",
        f"  success on the tolerance ladder [rad, rad/s]: {ladder}",
        f"  closest approach (largest |error|) median: {num(summary.get('closest_approach_median'))}",
        "  final |error| median: " + ", ".join(f"{k} {num(v)}" for k, v in finals.items()) + " [rad, rad/s]",
        f"  effort int u^2 dt median: {num(summary['control_effort_median'])} [rad^2/s^3], "
        f"max |u|: {num(summary['max_abs_u'])} [rad/s^2]",
        f"  mean return: {num(summary['return_mean'], '.1f')}, "
        f"velocity-limit episodes: {summary['velocity_limit_episodes']}",
    ]
    if summary.get("settle_over_t_star_median") is not None:
        lines.append(
            f"  settle / T*: median {num(summary['settle_over_t_star_median'])}, "
            f"p90 {num(summary['settle_over_t_star_p90'])}"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.evaluate",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.harness.evaluate --policy reference --episodes 20"
        " --seed 0 --horizon 200 --out results/eval/reference_20.json",
    )
    parser.add_argument(
        "--policy",
        required=True,
        help="a registered policy: reference, paper, optimal, arcs, zero, random, ALGO:PATH, ...",
    )
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the suite")
    parser.add_argument("--episodes", type=int, default=200, help="episodes (seeds seed .. seed + episodes - 1)")
    parser.add_argument("--seed", type=int, default=0, help="episode i resets with seed + i")
    parser.add_argument("--out", type=Path, required=True, help="results file (.json; a .csv is written beside it)")
    parser.add_argument("--horizon", type=float, default=150.0, help="episode length [s]")
    parser.add_argument(
        "--hold", type=float, default=10.0, help="a success must have settled this long before the end [s]"
    )
    parser.add_argument("--angle-tolerance", type=float, default=1e-3, help="[rad]")
    parser.add_argument("--velocity-tolerance", type=float, default=1e-3, help="[rad/s]")
    parser.add_argument(
        "--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="the env's arguments (true/false are booleans)"
    )
    parser.add_argument("--batch-size", type=int, default=25, help="episodes stepped together (one predict per step)")
    parser.add_argument(
        "--t-star", default=None, help="training.harness.min_time results for these episodes (settle / T*)"
    )
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        cli.count("--batch-size", args.batch_size, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        if not (math.isfinite(args.horizon) and args.horizon > args.hold >= 0):
            raise ValueError(f"need horizon > hold >= 0, got horizon={args.horizon}, hold={args.hold}")
        cli.positive("--angle-tolerance", args.angle_tolerance)
        cli.positive("--velocity-tolerance", args.velocity_tolerance)
        known = (*underactuated_env.ENV_IDS, underactuated_env.GOAL_ENV_ID)
        if args.env_id not in known:
            raise ValueError(f"--env-id must be one of {', '.join(known)}, got {args.env_id!r}")
        cli.writable_file("--out", args.out, (".json",))
        cli.writable_file("--out", args.out.with_suffix(".csv"))
        cfg = EvalConfig(
            policy=args.policy,
            env_id=args.env_id,
            episodes=args.episodes,
            seed=args.seed,
            horizon=args.horizon,
            hold=args.hold,
            angle_tolerance=args.angle_tolerance,
            velocity_tolerance=args.velocity_tolerance,
            env_kwargs=parse_key_values(args.env_kwargs),
            batch_size=args.batch_size,
            t_star_file=args.t_star,
        )
        if cfg.t_star_file is not None:
            load_t_star(Path(cfg.t_star_file), cfg)  # checked before any rollout
        t0 = time.perf_counter()
        with open_pool(options) as pool:
            summary, records = evaluate(cfg, pool)
    except TaskFailures as err:
        print(f"error: {err}; nothing written", file=sys.stderr)
        return 1
    except (ValueError, TypeError, FileNotFoundError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)  # a user's mistake: one line, no traceback
        return 2
    write_results(args.out, cfg, summary, records)
    print(format_summary(cfg, summary))
    elapsed = time.perf_counter() - t0
    print(f"{len(records)} episodes in {elapsed:.0f} s; wrote {args.out} and {args.out.with_suffix('.csv')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
