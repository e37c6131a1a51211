"""How tight a T* file is: its episodes against another multi-start's on the same episodes, side by side.

    python -m benchmarks.t_star_gap FAST.json FULL.json [--out results/performance/t_star_gap.md]

Both files are ``training.harness.min_time`` results of the same env and seeds. T* is an upper bound on
each episode's minimum time (a local solver's best over its starts), so the smaller of the two per episode
is the better bound; the report gives each file's median, the per-episode ratio of the first to the second,
the gap of each to the best of both, and the solve time per episode (as each file recorded it).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from underactuated_env.io import atomic_write_text


def _load(path: Path) -> dict[str, Any]:
    data = json.loads(path.read_text())
    if "episodes" not in data or "config" not in data:
        raise ValueError(f"{path}: not a training.harness.min_time results file")
    return data


def report(first: Path, second: Path) -> str:
    """The comparison as Markdown (raises ValueError when the files are of other envs or seeds)."""
    a, b = _load(first), _load(second)
    if a["config"]["env_id"] != b["config"]["env_id"] or a["config"].get("env_kwargs") != b["config"].get("env_kwargs"):
        raise ValueError("the two files are of different envs")
    ta = {e["seed"]: e["t_star"] for e in a["episodes"]}
    tb = {e["seed"]: e["t_star"] for e in b["episodes"]}
    seeds = sorted(s for s in ta if s in tb and ta[s] is not None and tb[s] is not None)
    if not seeds:
        raise ValueError("no episode is solved in both files")
    x, y = np.array([ta[s] for s in seeds]), np.array([tb[s] for s in seeds])
    best = np.minimum(x, y)
    ratio = x / y

    def secs(data: dict[str, Any]) -> str:
        s = np.array([e["seconds"] for e in data["episodes"]])
        return f"{np.median(s):.2f} s median, {np.percentile(s, 90):.2f} s p90"

    q = np.percentile
    lines = [
        f"# T*: `{first}` against `{second}`",
        "",
        f"Made by `python -m benchmarks.t_star_gap {first} {second}`: {len(seeds)} episodes solved in both "
        f"({a['config']['env_id']}, seeds {seeds[0]}-{seeds[-1]}).",
        "",
        "| | first | second |",
        "|---|---:|---:|",
        f"| starts | {json.dumps(a['config'].get('starts', {}))} | {json.dumps(b['config'].get('starts', {}))} |",
        f"| T* median [s] | {np.median(x):.3f} | {np.median(y):.3f} |",
        f"| over the best of both: median, p90, max | {q(x / best, 50):.3f}, {q(x / best, 90):.3f}, "
        f"{(x / best).max():.3f} | {q(y / best, 50):.3f}, {q(y / best, 90):.3f}, {(y / best).max():.3f} |",
        f"| episodes where it is the better bound (by > 0.1%) | {int((ratio < 0.999).sum())} | "
        f"{int((ratio > 1.001).sum())} |",
        f"| solve time per episode | {secs(a)} | {secs(b)} |",
        "",
        f"Per episode, first / second: median {np.median(ratio):.3f}, p10 {q(ratio, 10):.3f}, p90 {q(ratio, 90):.3f}; "
        f"the best of both has median {np.median(best):.3f} s.",
        "",
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("first", type=Path)
    parser.add_argument("second", type=Path)
    parser.add_argument("--out", type=Path, default=None, help="also write the report here (markdown)")
    args = parser.parse_args(argv)
    try:
        text = report(args.first, args.second)
    except (OSError, ValueError, KeyError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(text)
    if args.out is not None:
        atomic_write_text(args.out, text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
