"""The leaderboard: every policy on the same seeded episodes of both envs.

    python -m training.benchmark [--episodes 50] [--seed 1000] [--out results/leaderboard.md]

Runs the reference controller (improved and paper designs), the trivial baselines and
every committed agent (``agents/<algo>/<env id>/model.zip``) through
``training.evaluate`` on ``Underactuated2R-v0`` and ``Underactuated2RPaper-v0``, and writes
a markdown table (and the per-policy JSON files beside it). An agent is evaluated on the
env it was trained on. Success = all four errors below 1e-3 (rad, rad/s) from the settling
time to the end of a 200 s episode, settled at least 10 s before the end; the "coarse"
column applies the same test at 0.05 (from the same rollouts).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path
from typing import Any

from training.evaluate import EvalConfig, evaluate, write_results
from underactuated_env.io import atomic_write_text

ENV_IDS = ("Underactuated2R-v0", "Underactuated2RPaper-v0", "Underactuated2RGoal-v0")
"""The goal variant has the same episodes as Underactuated2R-v0 (only observation and reward differ)."""
BASELINES = ("reference", "paper", "zero", "random")


def committed_agents(root: Path) -> list[tuple[str, str, Path]]:
    """``(algo, env_id, model path)`` of every ``agents/<algo>/<env_id>/model.zip``."""
    return sorted((p.parent.parent.name, p.parent.name, p) for p in root.glob("*/*/model.zip"))


def _fmt(value: Any, unit: str = "") -> str:
    return "-" if value is None else f"{value:.1f}{unit}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--horizon", type=float, default=200.0)
    parser.add_argument("--agents", type=Path, default=Path("agents"))
    parser.add_argument("--out", type=Path, default=Path("results/leaderboard.md"))
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    rows: list[str] = []
    for env_id in ENV_IDS:
        agents = [f"{a}:{p}" for a, e, p in committed_agents(args.agents) if e == env_id]
        specs = (list(BASELINES) if env_id in ENV_IDS[:2] else []) + agents
        for spec in specs:
            cfg = EvalConfig(policy=spec, env_id=env_id, episodes=args.episodes, seed=args.seed, horizon=args.horizon)
            summary, records = evaluate(cfg, workers=args.workers)
            name = spec.replace(":", "_").replace("/", "_")
            write_results(args.out.parent / "leaderboard" / f"{env_id}_{name}.json", cfg, summary, records)
            rows.append(
                f"| {env_id} | `{spec}` | {summary['success_rate']:.0%} "
                f"| {_fmt(summary['settling_time_median'], ' s')} "
                f"| {_fmt(summary['settling_time_p90'], ' s')} | {summary['success_rate_coarse']:.0%} "
                f"| {_fmt(summary['control_effort_median'])} | {summary['return_mean']:.0f} |"
            )
            print(rows[-1], flush=True)
    command = " ".join(shlex.quote(a) for a in ["python", "-m", "training.benchmark", *sys.argv[1:]])
    table = "\n".join(
        [
            "# Leaderboard",
            "",
            f"Made by `{command}`: {args.episodes} episodes per env from seed {args.seed}, "
            f"{args.horizon:.0f} s each, the same episodes for every policy.",
            "",
            "| env | policy | success (1e-3) | settling median | p90 | success (0.05) | median int u^2 dt "
            "| mean return |",
            "|-----|--------|---:|---:|---:|---:|---:|---:|",
            *rows,
            "",
        ]
    )
    atomic_write_text(args.out, table)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
