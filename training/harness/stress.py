"""The stress matrix: a policy on other arms, input bounds, control periods and goals near the singular lines.

    python -m training.harness.stress --episodes 200 --seed 0 [--rows K=0.1 K=2 ...] [--policy reference] \\
        [--workers 2 | --scheduler ADDRESS] [--out results/stress]

Each row is one variation of ``Underactuated2R-v0`` (:data:`ROWS`): K in [0.1, 5], u_max in [2, 30],
dt in [0.01, 0.1], and goals within a band of distances from the singular lines q2 = k pi/2 (drawn per
episode from ``seed + i``: a line, a side and a log-uniform distance; q1's goal and the start as the
env draws them). Every episode runs its row's horizon and counts:

- **success** as in ``training.harness.evaluate``: all four errors below 1e-3 (rad, rad/s) from the settling
  time to the end, settled at least ``--hold`` s before it, without a velocity-limit stop;
- **velocity-limit** stops (the env ends the episode when a joint speed would exceed ``max_velocity``);
- **exceptions** raised by the policy (the episode counts as failed, the message is kept).

Writes ``OUT/policies/<policy>.json`` (config, one summary per row, the failed episodes with their start,
goal and reason), then ``OUT/stress.json`` and ``OUT/stress.md`` (the table) of every policy kept under
``OUT/policies`` with the same episodes, atomically: each policy is run by its own command and the table
shows them all. Episode ``i`` of every row resets with seed
``seed + i``, so rows share starts where their draws coincide.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import underactuated_env  # noqa: F401 (registers the env ids)
from training.common import cli
from training.common.fanout import Pool, Task, TaskFailures, add_arguments, in_process, open_pool, options_from
from training.harness.evaluate import EvalConfig, episode_env
from training.harness.intervals import wilson
from training.harness.registry import make_policy
from training.harness.scoring import record_episode
from underactuated_env.evaluation import rollout
from underactuated_env.io import atomic_write_text

__all__ = ["ROWS", "Row", "main", "near_line_goal", "policy_file", "run_row", "stored_runs", "table"]


@dataclass(frozen=True)
class Row:
    """One variation: env arguments, the episode length [s] and, for near-line rows, the band [rad]."""

    name: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    horizon: float = 200.0
    line_band: tuple[float, float] | None = None
    """Goals at a distance in ``[low, high)`` [rad] from a singular line (log-uniform), or None."""


ROWS = (
    Row("nominal"),
    Row("K=0.1", {"K": 0.1}, 600.0),
    Row("K=2", {"K": 2.0}),
    Row("K=5", {"K": 5.0}),
    Row("u_max=2", {"u_max": 2.0}, 600.0),
    Row("u_max=30", {"u_max": 30.0}),
    Row("dt=0.01", {"dt": 0.01}),
    Row("dt=0.1", {"dt": 0.1}),
    Row("line 1e-4..1e-3", line_band=(1e-4, 1e-3)),
    Row("line 1e-3..1e-2", line_band=(1e-3, 1e-2)),
)
"""The rows of the issue's stress matrix (K = 0.1 and u_max = 2 get 600 s)."""


def near_line_goal(seed: int, band: tuple[float, float]) -> float:
    """q2 goal [rad] at a log-uniform distance in ``band`` [rad] from a random line q2 = k pi/2, either side."""
    rng = np.random.default_rng([seed, 0x5E5])  # its own stream: the env's draws stay as they are
    line = rng.integers(4) * (math.pi / 2)
    distance = math.exp(rng.uniform(math.log(band[0]), math.log(band[1])))
    q2 = line + (distance if rng.random() < 0.5 else -distance)
    return float(math.remainder(q2, 2 * math.pi))


def _episode(policy_spec: str, row: Row, seed: int, index: int, hold: float) -> dict[str, Any]:
    cfg = EvalConfig(policy=policy_spec, seed=seed - index, horizon=row.horizon, hold=hold, env_kwargs=row.env_kwargs)
    env = episode_env("Underactuated2R-v0", row.horizon, row.env_kwargs)
    try:
        options = None
        if row.line_band is not None:
            _, drawn_goal = env.unwrapped.sample_start_and_goal(np.random.default_rng(seed))  # type: ignore[attr-defined]
            options = {"goal": [float(drawn_goal[0]), near_line_goal(seed, row.line_band)]}
        policy = make_policy(policy_spec, env, seed=seed)
        try:
            traj = rollout(env, policy, seed=seed, options=options)
        except Exception as err:  # counted, not raised: the matrix reports exceptions per row
            return {
                "seed": seed,
                "success": False,
                "velocity_limit": False,
                "exception": f"{type(err).__name__}: {err}",
            }
        record = record_episode(cfg, index, seed, traj)
        return {
            "seed": seed,
            "success": record.success,
            "velocity_limit": record.velocity_limit_exceeded,
            "exception": None,
            "settling_time": record.settling_time,
            "start": record.start,
            "goal": record.goal,
            "final_errors": record.final_errors,
            "max_speed": float(np.max(np.abs(traj.states[:, 2:]))),
        }
    finally:
        env.close()


def run_row(
    policy_spec: str, row: Row, episodes: int, seed: int, hold: float = 10.0, pool: Pool | None = None
) -> dict[str, Any]:
    """Run one row, an episode a task (here if ``pool`` is None); returns its summary and its failed episodes.

    Raises:
        training.common.fanout.TaskFailures: if episodes were lost (a policy's exception is counted, not raised).
    """
    seeds = [seed + i for i in range(episodes)]
    t0 = time.perf_counter()
    tasks = [Task(_episode, (policy_spec, row, s, s - seed, hold), f"seed {s}") for s in seeds]
    results = (pool or in_process()).run(tasks, desc=row.name)
    successes = sum(r["success"] for r in results)
    low, high = wilson(successes, episodes)
    times = [r["settling_time"] for r in results if r["success"]]
    return {
        "row": asdict(row),
        "episodes": episodes,
        "successes": successes,
        "success_rate": successes / episodes,
        "wilson_95": [low, high],
        "velocity_limit_stops": sum(r["velocity_limit"] for r in results),
        "exceptions": sum(r["exception"] is not None for r in results),
        "settling_time_median": float(np.median(times)) if times else None,
        "max_speed": max((r.get("max_speed", 0.0) for r in results), default=0.0),
        "seconds": time.perf_counter() - t0,
        "failures": [r for r in results if not r["success"]],
    }


def table(runs: Sequence[dict[str, Any]], commands: Sequence[str]) -> str:
    """The stress matrix as Markdown: per row, every policy run (``{"policy", "rows"}`` payloads) that has it."""
    made = " and ".join(f"`{c}`" for c in commands)
    lines = [
        "# Stress matrix",
        "",
        f"Made by {made}. Success: all four errors below 1e-3 (rad, rad/s), settled and held to the end; "
        "95% Wilson interval in brackets.",
        "",
        "| row | policy | horizon [s] | success | velocity-limit stops | exceptions | median settling [s] | "
        "max speed [rad/s] |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name in [r.name for r in ROWS]:
        for run in runs:
            for s in (s for s in run["rows"] if s["row"]["name"] == name):
                low, high = s["wilson_95"]
                t = s["settling_time_median"]
                lines.append(
                    f"| {name} | `{run['policy']}` | {s['row']['horizon']:g} | {s['successes']}/{s['episodes']} "
                    f"({s['success_rate']:.1%}) [{low:.1%}, {high:.1%}] | {s['velocity_limit_stops']} | "
                    f"{s['exceptions']} | {'-' if t is None else f'{t:.1f}'} | {s['max_speed']:.2f} |"
                )
    return "\n".join(lines) + "\n"


def policy_file(out: Path, spec: str) -> Path:
    """Where a policy's run is kept under ``out``: ``policies/<spec, with / and : made _>.json``."""
    return out / "policies" / (spec.replace("/", "_").replace(":", "_") + ".json")


def stored_runs(out: Path, seed: int, episodes: int, hold: float) -> list[dict[str, Any]]:
    """The policy runs kept under ``out/policies`` with these episodes (the reference first, then by name)."""
    runs = []
    for path in sorted((out / "policies").glob("*.json")):
        run = json.loads(path.read_text())
        if (run.get("seed"), run.get("episodes"), run.get("hold")) == (seed, episodes, hold):
            runs.append(run)
    return sorted(runs, key=lambda r: (r["policy"] != "reference", r["policy"]))


def main(argv: Sequence[str] | None = None) -> int:
    names = [r.name for r in ROWS]
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.stress",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--policy", default="reference", help="a policy spec of training.harness.evaluate")
    parser.add_argument("--episodes", type=int, default=200, help="episodes per row")
    parser.add_argument("--seed", type=int, default=0, help="episode i resets with seed + i")
    parser.add_argument("--rows", nargs="*", default=names, choices=names, metavar="ROW", help=f"rows: {names}")
    parser.add_argument("--hold", type=float, default=10.0, help="a success must have settled this long [s]")
    parser.add_argument("--out", type=Path, default=None, help="folder for stress.json and stress.md")
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        if not (math.isfinite(args.hold) and args.hold >= 0):
            raise ValueError(f"--hold must be a finite number >= 0, got {args.hold}")
        if args.out is not None:
            cli.writable_folder("--out", args.out)
        make_policy(args.policy, episode_env("Underactuated2R-v0", 1.0, {}))  # fail fast on a bad spec
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    command = "python -m training.harness.stress " + " ".join(sys.argv[1:] if argv is None else argv)
    summaries, lost = [], []
    try:
        with open_pool(options) as pool:
            for row in (r for r in ROWS if r.name in args.rows):
                try:
                    summary = run_row(args.policy, row, args.episodes, args.seed, args.hold, pool)
                except TaskFailures as err:  # the row is left out of the table; the others still run
                    print(f"error: row {row.name} left out ({err})", file=sys.stderr)
                    lost.append(row.name)
                    continue
                summaries.append(summary)
                print(
                    f"{row.name}: {summary['successes']}/{args.episodes} settled, {summary['velocity_limit_stops']} "
                    f"velocity-limit stops, {summary['exceptions']} exceptions ({summary['seconds']:.0f} s)",
                    flush=True,
                )
    except ValueError as err:  # no Dask, or no scheduler at --scheduler
        print(f"error: {err}", file=sys.stderr)
        return 2
    payload = {
        "command": command,
        "policy": args.policy,
        "seed": args.seed,
        "episodes": args.episodes,
        "hold": args.hold,
        "rows": summaries,
    }
    print(table([payload], [command]))
    if args.out is not None:
        atomic_write_text(policy_file(args.out, args.policy), json.dumps(payload, indent=1) + "\n")
        runs = stored_runs(args.out, args.seed, args.episodes, args.hold)
        combined = {"seed": args.seed, "episodes": args.episodes, "hold": args.hold, "runs": runs}
        atomic_write_text(args.out / "stress.json", json.dumps(combined, indent=1) + "\n")
        atomic_write_text(args.out / "stress.md", table(runs, list(dict.fromkeys(r["command"] for r in runs))))
    return 1 if lost else 0


if __name__ == "__main__":
    raise SystemExit(main())
