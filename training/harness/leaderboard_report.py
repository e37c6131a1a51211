"""The leaderboard's report: the table (``leaderboard.md``), the tidy CSV and the success-against-tolerance figures,
made from the stored evaluations ``<out>/<suite>/<policy>.json`` (so adding one policy reruns nothing else).
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from training.harness.aggregate import aggregate_report
from training.harness.intervals import iqm_interval, wilson
from training.harness.registry import kind_of
from training.harness.scoring import LADDER
from training.harness.suites import BASELINES, SUITES, Suite
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = ["COLUMNS", "MIN_SEEDS", "entry_kind", "grouped_rows", "seed_groups", "stored_results", "write_report"]

MIN_SEEDS = 3
"""Training seeds a configuration needs to be on the leaderboard (its IQM and interval are over seeds)."""


def entry_kind(spec: str) -> str:
    """How the leaderboard marks the policy ``spec``: its registered kind (:data:`training.harness.registry.KINDS`),
    ``-`` if no registered policy has that name any more."""
    try:
        return kind_of(spec)
    except ValueError:
        return "-"


def seed_groups(names: list[str]) -> dict[str, list[str]]:
    """Runs of one configuration: ``{"ppo-curriculum": ["ppo-curriculum-seed-0", ...]}`` for names
    ending in ``-seed-<k>`` (two or more of them)."""
    groups: dict[str, list[str]] = {}
    for name in names:
        base, sep, k = name.rpartition("-seed-")
        if sep and k.isdigit():
            groups.setdefault(base, []).append(name)
    return {base: sorted(runs) for base, runs in groups.items() if len(runs) >= 2}


def training_cost(spec: str) -> str:
    """What one run of a learned ``ALGO:PATH`` cost, from what its run folder recorded: ``5.0M steps, 4.9 min``
    (``training.json`` of ``training.rl.train``, ``meta.json`` or ``history.json`` of the JAX trainers, the
    ``wall_time_s`` of a cycle clone's ``config.yaml``), ``5.0M steps`` where only the asked-for steps are known
    (``total_timesteps`` of an older SB3 run's ``config.yaml``), else ``-``."""
    _, sep, path = spec.partition(":")
    folder = Path(path).parent
    steps: float | None = None
    seconds: float | None = None
    for name in ("training.json", "meta.json", "history.json"):
        if (folder / name).is_file():
            record = json.loads((folder / name).read_text())
            record = record.get("meta", record)
            steps, seconds = record.get("env_steps"), record.get("seconds")
            break
    else:
        if sep and (folder / "config.yaml").is_file():
            config = yaml.safe_load((folder / "config.yaml").read_text()) or {}
            steps, seconds = config.get("total_timesteps"), config.get("wall_time_s")
    parts = ([f"{_count(steps)} steps"] if steps else []) + ([_duration(seconds)] if seconds else [])
    return ", ".join(parts) or "-"


def _count(n: float) -> str:
    return f"{n / 1e6:.3g}M" if n >= 1e6 else f"{n / 1e3:.3g}k" if n >= 1e3 else f"{n:.0f}"


def _duration(seconds: float) -> str:
    return (
        f"{seconds / 3600:.1f} h"
        if seconds >= 3600
        else f"{seconds / 60:.1f} min"
        if seconds >= 60
        else f"{seconds:.0f} s"
    )


def grouped_rows(
    stored: list[tuple[Suite, str, dict[str, Any], dict[str, Any]]], suites: Sequence[Suite] = SUITES
) -> list[str]:
    """Markdown rows, per suite and multi-seed configuration: at each tolerance of the ladder
    (``summary["success_rate_at"]``), the IQM over seeds of the success rate with its 95% bootstrap
    interval over seeds (``training.harness.intervals``), and what the first seed's training cost
    (:func:`training_cost`)."""
    rows = []
    for suite in suites:
        here = {name: summary for s, name, _, summary in stored if s == suite}
        specs = {name: cfg["policy"] for s, name, cfg, _ in stored if s == suite}
        for base, runs in sorted(seed_groups(list(here)).items()):
            cells = []
            for rung in sorted(LADDER, key=float, reverse=True):
                point, low, high = iqm_interval([[here[r]["success_rate_at"][rung] for r in runs]])
                cells.append(f"{point:.0%} [{low:.0%}, {high:.0%}]")
            kind = entry_kind(specs[runs[0]])
            cost = training_cost(specs[runs[0]])
            rows.append(f"| {suite.name} | `{base}` | {kind} | {len(runs)} | {cost} | " + " | ".join(cells) + " |")
    return rows


COLUMNS = (
    "suite",
    "policy",
    "spec",
    "env_id",
    "episodes",
    "seed",
    "success_rate",
    "settling_time_median",
    "settling_time_p90",
    "success_rate_coarse",
    "control_effort_median",
    "return_mean",
    "settle_over_t_star_median",
)
"""The tidy CSV's columns: one row per suite and policy; times [s], success rates in [0, 1]."""


def stored_results(
    out: Path, episodes: int, seed: int, horizon: float, suites: Sequence[Suite] = SUITES
) -> list[tuple[Suite, str, dict[str, Any], dict[str, Any]]]:
    """``(suite, policy name, config, summary)`` of every ``out/<suite>/<policy>.json`` made with these
    episodes, seed and horizon: baselines first (in :data:`BASELINES` order), then agents by name."""
    found = []
    for index, suite in enumerate(suites):
        for path in sorted((out / suite.slug).glob("*.json")):
            try:
                data = json.loads(path.read_text())
                cfg, summary = data["config"], data["summary"]
            except (OSError, ValueError, KeyError):
                continue  # not an evaluation file
            if (cfg.get("episodes"), cfg.get("seed"), cfg.get("horizon")) != (episodes, seed, horizon):
                continue
            name = path.stem
            rank = BASELINES.index(name) if name in BASELINES else len(BASELINES)
            found.append((index, rank, name, suite, cfg, summary))
    return [(suite, name, cfg, summary) for _, _, name, suite, cfg, summary in sorted(found, key=lambda f: f[:3])]


def tolerance_figures(
    stored: list[tuple[Suite, str, dict[str, Any], dict[str, Any]]], out: Path, suites: Sequence[Suite] = SUITES
) -> list[Path]:
    """One ``<suite>/success_vs_tolerance.png`` per suite: each policy's success rate at every rung of the
    ladder with its 95% Wilson interval over episodes (policies whose file predates the ladder are left
    out). Returns the figures written; none without matplotlib (the ``[plots]`` extra)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    written = []
    for suite in suites:
        lines = [(name, summary) for s, name, _, summary in stored if s == suite and summary.get("success_rate_at")]
        if not lines:
            continue
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        rungs = sorted(LADDER, key=float)
        x = [float(r) for r in rungs]
        for k, (name, summary) in enumerate(lines):
            n = int(summary["episodes"])
            rates = [float(summary["success_rate_at"][r]) for r in rungs]
            bounds = [wilson(round(rate * n), n) for rate in rates]
            shift = 1.0 + 0.04 * (k - len(lines) / 2)  # side by side, so the bars stay apart
            ax.errorbar(
                [v * shift for v in x],
                rates,
                yerr=[[r - b[0] for r, b in zip(rates, bounds, strict=True)],
                      [b[1] - r for r, b in zip(rates, bounds, strict=True)]],
                marker="o",
                capsize=3,
                label=name,
            )  # fmt: skip
        ax.set_xscale("log")
        ax.set_xticks(x, rungs)
        ax.set_xlabel("tolerance [rad, rad/s] (settled and held for the last 10 s)")
        ax.set_ylabel("success rate (95% Wilson interval)")
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(f"{suite.name}: {lines[0][1]['episodes']} episodes")
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
        fig.tight_layout()
        path = out / suite.slug / "success_vs_tolerance.png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def difficulty_figure(
    stored: list[tuple[Suite, str, dict[str, Any], dict[str, Any]]], out: Path, suites: Sequence[Suite], rung: str
) -> Path | None:
    """``out/success_vs_difficulty.png``: each policy's success rate at tolerance ``rung`` on every suite of
    ``suites`` in order (the difficulty ladder), a configuration of several seeds as its IQM over them with the
    95% bootstrap interval, a single policy with its 95% Wilson interval over episodes. None without
    matplotlib or results."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    rates: dict[str, dict[str, float]] = {}
    counts: dict[str, int] = {}
    for suite, name, _, summary in stored:
        if rung in (summary.get("success_rate_at") or {}):
            rates.setdefault(name, {})[suite.slug] = float(summary["success_rate_at"][rung])
            counts[name] = int(summary["episodes"])
    groups = seed_groups(list(rates))
    grouped = {r for runs in groups.values() for r in runs}
    lines = {name: [name] for name in rates if name not in grouped} | groups
    x = list(range(len(suites)))
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    drawn = 0
    for k, (name, runs) in enumerate(sorted(lines.items())):
        points, lows, highs, xs = [], [], [], []
        for i, suite in enumerate(suites):
            if not all(suite.slug in rates[r] for r in runs):
                continue
            if len(runs) == 1:
                point = rates[runs[0]][suite.slug]
                low, high = wilson(round(point * counts[runs[0]]), counts[runs[0]])
            else:
                point, low, high = iqm_interval([[rates[r][suite.slug] for r in runs]])
            points.append(point)
            lows.append(point - low)
            highs.append(high - point)
            xs.append(i + 0.03 * (k - len(lines) / 2))
        if points:
            label = name if len(runs) == 1 else f"{name} (IQM of {len(runs)} seeds)"
            # tab20's dark shades first, then its light ones, and a marker cycle: 20 lines apart by colour alone
            color = plt.get_cmap("tab20")((2 * k) % 20 + (2 * k // 20) % 2)
            ax.errorbar(xs, points, yerr=[lows, highs], capsize=3, label=label, color=color, marker="osD^v"[k % 5])
            drawn += 1
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xticks(x, [s.name.replace("ladder ", "") for s in suites])
    ax.set_xlabel("difficulty (steering the goal asks for, see the page)")
    ax.set_ylabel(f"success rate at {rung} (95% interval)")
    ax.set_ylim(-0.03, 1.03)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    path = out / "success_vs_difficulty.png"
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    return path


def _ladder(summary: dict[str, Any]) -> str:
    rates = summary.get("success_rate_at")
    if not rates:
        return "-"
    return " / ".join(f"{float(rates[r]):.0%}" for r in sorted(LADDER, key=float, reverse=True))


def _ratio(value: Any) -> str:
    return "-" if value is None else f"{value:.2f}"


def _fmt(value: Any, unit: str = "") -> str:
    return "-" if value is None else f"{value:.1f}{unit}"


def write_report(
    out: Path,
    episodes: int,
    seed: int,
    horizon: float,
    command: str,
    off_board: list[Path],
    suites: Sequence[Suite] = SUITES,
    difficulty: bool = False,
) -> None:
    """``out/leaderboard.md``, ``out/leaderboard.csv`` and the figures, from every stored evaluation in ``out`` made
    with these ``episodes``, ``seed`` and ``horizon`` [s]; ``command`` is quoted as what made them, ``off_board``
    listed as the runs with too few seeds; ``suites`` the table's suites (the benchmark's, or the difficulty ladder,
    with ``difficulty`` drawn as :func:`difficulty_figure`)."""
    rows: list[str] = []
    tidy = io.StringIO()
    writer = csv.writer(tidy)
    writer.writerow(COLUMNS)
    stored = stored_results(out, episodes, seed, horizon, suites)
    for suite, name, cfg_stored, summary in stored:
        writer.writerow(
            [suite.name, name, cfg_stored["policy"], cfg_stored["env_id"], episodes, seed]
            + [summary.get(k) for k in COLUMNS[6:]]
        )
        low, high = wilson(summary["successes"], summary["episodes"])
        rows.append(
            f"| {suite.name} | `{name}` | {entry_kind(cfg_stored['policy'])} "
            f"| {summary['success_rate']:.0%} [{low:.0%}, {high:.0%}] "
            f"| {_fmt(summary['settling_time_median'], ' s')} "
            f"| {_fmt(summary['settling_time_p90'], ' s')} | {_ratio(summary.get('settle_over_t_star_median'))} / "
            f"{_ratio((summary.get('settle_over_t_star_median_at') or {}).get('0.05'))} "
            f"| {summary['success_rate_coarse']:.0%} "
            f"| {_ladder(summary)} | {_fmt(summary['control_effort_median'])} | {summary['return_mean']:.0f} |"
        )
    groups = grouped_rows(stored, suites)
    table = "\n".join(
        [
            "# Leaderboard",
            "",
            f"Made by `{command}`: {episodes} episodes per suite from seed {seed}, "
            f"{horizon:.0f} s each, the same episodes for every policy. Suites: "
            + "; ".join(f"{s.name} = `{s.env_id}` {s.env_kwargs or ''}".rstrip() for s in suites)
            + ". Agents trained on the goal variant run on it with the same episodes. "
            "Kind: *model-based* (a controller built from the env's model), "
            "*end-to-end* (one network, observation to action at every step), "
            "*structured* (a network inside hand-written segments or primitives), *baseline* (trivial). "
            "settle / T*: the median, over the episodes that settle at that tolerance, of the settling time over the "
            "episode's minimum time (`training.harness.min_time`, an upper bound), where the suite has a T* file "
            "(`--t-star`). "
            "Per-policy evaluations: "
            "`<suite>/<policy>.json`; the whole table: `leaderboard.csv`.",
            "",
            "| suite | policy | kind | success (1e-3) [95% Wilson] | settling median | p90 | settle / T* (1e-3 / 0.05) "
            "| success (0.05) | ladder 0.1 / 0.05 / 0.01 / 0.001 | median int u^2 dt | mean return |",
            "|-----|--------|-----|---:|---:|---:|---:|---:|---:|---:|---:|",
            *rows,
            "",
            *(
                [
                    "Learned agents by configuration (`agents/<algo>/<run>/seed-<k>/`, at least "
                    f"{MIN_SEEDS} training seeds): what a seed's training cost (env steps, and wall time where the run "
                    "recorded it), and the IQM over seeds of the success rate at each tolerance, "
                    "with its 95% stratified-bootstrap interval over seeds.",
                    "",
                    "| suite | configuration | kind | seeds | training (a seed) | IQM at 0.1 [95% CI] | at 0.05 "
                    "| at 0.01 | at 0.001 |",
                    "|-----|--------|-----|---:|---:|---:|---:|---:|---:|",
                    *groups,
                    "",
                ]
                if groups
                else []
            ),
        ]
    )
    if off_board:
        table += (
            f"\nNot on the leaderboard (fewer than {MIN_SEEDS} training seeds; `python -m training.harness.evaluate "
            "--policy ALGO:PATH --out FILE.json` still evaluates them): "
            + ", ".join(f"`{p.as_posix()}`" for p in off_board)
            + ".\n"
        )
    aggregate = aggregate_report(stored, out)
    if aggregate:
        table += "\n" + aggregate
    figures = tolerance_figures(stored, out, suites)
    if figures:
        table += (
            "\nSuccess against tolerance, per suite: "
            + ", ".join(f"[{p.parent.name}]({p.parent.name}/{p.name})" for p in figures)
            + ".\n"
        )
    ladder = difficulty_figure(stored, out, suites, "0.05") if difficulty else None
    if ladder is not None:
        table += f"\nSuccess at 0.05 against difficulty: [{ladder.name}]({ladder.name}).\n"
    atomic_write_text(out / "leaderboard.csv", tidy.getvalue())
    atomic_write_text(out / "leaderboard.md", table)
