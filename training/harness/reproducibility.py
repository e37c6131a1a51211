"""Do the leaderboard's numbers hold on fresh episodes? Two leaderboard runs on disjoint seed sets, side by side.

    python -m training.harness.leaderboard --episodes 50 --seed 3000 --out results/leaderboard_seed3000
    python -m training.harness.reproducibility --first results/leaderboard --second results/leaderboard_seed3000 \\
        --out results/leaderboard_seed3000/reproducibility.md

For every suite and policy evaluated in both folders (``<suite>/<policy>.json``) and every rung of the
tolerance ladder: the first run's success rate with its 95% Wilson interval over episodes, the second
run's rate, and whether the second falls inside the first's interval. A rate outside is not proof of a
change (about 1 in 20 comparisons is expected outside by chance), but it names where to look.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from training.common import cli
from training.harness.evaluate import LADDER
from training.harness.intervals import wilson
from underactuated_env.io import atomic_write_text

__all__ = ["Comparison", "compare", "format_table", "main"]


@dataclass(frozen=True)
class Comparison:
    """One suite, policy and tolerance in both runs: successes out of episodes, and the first's interval."""

    suite: str
    policy: str
    tolerance: str
    first: tuple[int, int]
    second: tuple[int, int]
    interval: tuple[float, float]

    @property
    def inside(self) -> bool:
        rate = self.second[0] / self.second[1]
        return self.interval[0] <= rate <= self.interval[1]


def _load(folder: Path) -> dict[tuple[str, str], dict[str, Any]]:
    found = {}
    for path in sorted(folder.glob("*/*.json")):
        try:
            data = json.loads(path.read_text())
            found[(path.parent.name, path.stem)] = data
        except (OSError, ValueError):
            continue
    return found


def compare(first: Path, second: Path) -> list[Comparison]:
    """Every (suite, policy, rung) evaluated on the ladder in both leaderboard folders, in the first's order.

    Raises:
        ValueError: if the two runs share a seed (the point is fresh episodes) or have nothing in common.
    """
    a, b = _load(first), _load(second)
    out = []
    for key in a:
        if key not in b:
            continue
        sa, sb = a[key]["summary"], b[key]["summary"]
        ca, cb = a[key]["config"], b[key]["config"]
        if not (sa.get("success_rate_at") and sb.get("success_rate_at")):
            continue  # a file from before the ladder
        seeds_a = range(ca["seed"], ca["seed"] + ca["episodes"])
        seeds_b = range(cb["seed"], cb["seed"] + cb["episodes"])
        if set(seeds_a) & set(seeds_b):
            raise ValueError(f"{key[0]}/{key[1]}: the two runs share seeds; compare disjoint seed sets")
        na, nb = int(sa["episodes"]), int(sb["episodes"])
        for rung in sorted(LADDER, key=float, reverse=True):
            ka, kb = round(float(sa["success_rate_at"][rung]) * na), round(float(sb["success_rate_at"][rung]) * nb)
            out.append(Comparison(key[0], key[1], rung, (ka, na), (kb, nb), wilson(ka, na)))
    if not out:
        raise ValueError(f"{first} and {second} have no suite and policy evaluated on the ladder in common")
    return out


def format_table(rows: list[Comparison], first: Path, second: Path, command: str) -> str:
    """The comparison as markdown: one row per suite and policy, one column per rung."""
    rungs = sorted(LADDER, key=float, reverse=True)
    by_key: dict[tuple[str, str], dict[str, Comparison]] = {}
    for r in rows:
        by_key.setdefault((r.suite, r.policy), {})[r.tolerance] = r
    outside = [r for r in rows if not r.inside]
    lines = [
        "# Reproducibility on fresh seeds",
        "",
        f"Made by `{command}`. Each cell: success on `{first}` [its 95% Wilson interval] -> on `{second}`; "
        "**bold** where the second lies outside the first's interval.",
        "",
        "| suite | policy | " + " | ".join(f"tol {r}" for r in rungs) + " |",
        "|---|---|" + "---:|" * len(rungs),
    ]
    for (suite, policy), cells in by_key.items():
        parts = []
        for rung in rungs:
            c = cells[rung]
            text = (
                f"{c.first[0] / c.first[1]:.0%} [{c.interval[0]:.0%}, {c.interval[1]:.0%}] -> "
                f"{c.second[0] / c.second[1]:.0%}"
            )
            parts.append(text if c.inside else f"**{text}**")
        lines.append(f"| {suite} | `{policy}` | " + " | ".join(parts) + " |")
    lines += [
        "",
        f"{len(rows) - len(outside)} of {len(rows)} comparisons inside"
        + (
            "; outside: " + ", ".join(f"{r.suite} `{r.policy}` at {r.tolerance}" for r in outside) + "."
            if outside
            else "."
        ),
        "",
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.reproducibility",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.harness.reproducibility --first results/leaderboard"
        " --second results/leaderboard_seed3000 --out results/leaderboard_seed3000/reproducibility.md",
    )
    parser.add_argument("--first", type=Path, required=True, help="a leaderboard folder (the reference run)")
    parser.add_argument("--second", type=Path, required=True, help="a leaderboard folder on other seeds")
    parser.add_argument("--out", type=Path, required=True, help="markdown file to write")
    args = parser.parse_args(argv)
    try:
        cli.existing_folder("--first", args.first)
        cli.existing_folder("--second", args.second)
        cli.writable_file("--out", args.out, (".md",))
        rows = compare(args.first, args.second)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    command = "python -m training.harness.reproducibility " + " ".join(sys.argv[1:] if argv is None else argv)
    text = format_table(rows, args.first, args.second, command)
    atomic_write_text(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
