"""The leaderboard: every policy on the same seeded episodes of every suite.

    python -m training.leaderboard [--episodes 50] [--seed 1000] [--out results/leaderboard] \\
        [--policies optimal ...]

Runs the reference controller (improved and paper designs), the minimum-time controller
(``optimal``, when CasADi is installed), the trivial baselines and every committed agent
configuration trained with at least :data:`MIN_SEEDS` seeds (``agents/<algo>/<run>/seed-<k>/model.zip``;
a single run, ``agents/<algo>/<run>/model.zip``, can still be evaluated but is not on the
leaderboard) through ``training.evaluate`` on the suites of :data:`SUITES`
(random goals, the paper's goal, near goals) and writes into ``--out``:
``<suite>/<policy>.json`` (the evaluation: config, summary, one record per episode), one tidy
``leaderboard.csv`` (a row per suite and policy) and ``leaderboard.md`` (the same table). A policy
is named by its baseline name or ``<algo>-<run>``; an agent is evaluated on the env it was trained on.
Success = all four errors below 1e-3 (rad, rad/s) from the settling
time to the end of a 200 s episode, settled at least 10 s before the end; the "coarse"
column applies the same test at 0.05 (from the same rollouts). ``--policies`` runs only the
named policies (baseline names, ``<algo>-<run>`` names or specs); the table then shows every stored
evaluation in ``--out`` made with the same episodes, seed and horizon, so adding one policy does
not rerun the others.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import shlex
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from training import cli
from training.evaluate import LADDER, EvalConfig, evaluate, write_json
from training.intervals import iqm_interval, wilson
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = ["MIN_SEEDS", "SUITES", "Suite", "committed_agents", "main", "policy_name", "single_runs", "suite_policies"]

MIN_SEEDS = 3
"""Training seeds a configuration needs to be on the leaderboard (its IQM and interval are over seeds)."""

BASELINES = ("reference", "optimal", "arcs", "paper", "zero", "random")
ARM_AGENTS = ("cycleclone",)
"""Learned policies trained for the default arm rather than on one env (``<algo>/<run>/seed-<k>/model.pt``,
loaded as ``<algo>:PATH``): they run on every suite, as the model-based baselines do."""
GOAL_ENV_ID = "Underactuated2RGoal-v0"


@dataclass(frozen=True)
class Suite:
    """A set of seeded episodes: an env id and the kwargs that shape its starts and goals."""

    name: str
    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    @property
    def slug(self) -> str:
        """The suite's folder name: ``random-goals``, ``paper-goal``, ``near-goals``."""
        return self.name.replace(" ", "-")


SUITES = (
    Suite("random goals", "Underactuated2R-v0"),
    Suite("paper goal", "Underactuated2RPaper-v0"),
    Suite("near goals", "Underactuated2R-v0", {"goal_range": 0.3, "init_velocity_range": 0.0}),
)
"""The benchmark: random goals is the task; the paper's fixed goal; and near goals (each within 0.3 rad
of a start at rest), the easy end of the curriculum, where learned agents can show what they learned."""


def _runs(root: Path) -> list[tuple[str, str, Path]]:
    """``(algo, env_id, model path)`` of every ``<algo>/<run>/model.zip`` and ``<algo>/<run>/seed-<k>/model.zip``,
    and of every seed of an :data:`ARM_AGENTS` run (``model.pt``, env id ``Underactuated2R-v0``).

    The algorithm is the top folder's name; the env id comes from the run's ``config.yaml``
    (``training.train`` writes it), else from the run folder's name.
    """
    import yaml

    found = [
        (algo, "Underactuated2R-v0", path) for algo in ARM_AGENTS for path in root.glob(f"{algo}/*/seed-*/model.pt")
    ]
    for path in [*root.glob("*/*/model.zip"), *root.glob("*/*/seed-*/model.zip")]:
        config = path.with_name("config.yaml")
        run = path.parent.parent if path.parent.name.startswith("seed-") else path.parent
        env_id = run.name
        if config.is_file():
            env_id = str((yaml.safe_load(config.read_text()) or {}).get("env_id", env_id))
        found.append((run.parent.name, env_id, path))
    return sorted(found)


def committed_agents(root: Path, min_seeds: int = MIN_SEEDS) -> list[tuple[str, str, Path]]:
    """``(algo, env_id, model path)`` of every seed of every configuration ``root/<algo>/<run>/`` trained
    with at least ``min_seeds`` seeds (``seed-<k>/model.zip``): the leaderboard's agents."""
    seeded = [r for r in _runs(root) if r[2].parent.name.startswith("seed-")]
    count: dict[Path, int] = {}
    for _, _, path in seeded:
        count[path.parent.parent] = count.get(path.parent.parent, 0) + 1
    return [r for r in seeded if count[r[2].parent.parent] >= min_seeds]


def single_runs(root: Path, min_seeds: int = MIN_SEEDS) -> list[Path]:
    """Run folders under ``root`` with a model but fewer than ``min_seeds`` seeds (not on the leaderboard)."""
    on_board = {path.parent.parent for _, _, path in committed_agents(root, min_seeds)}
    runs = {path.parent.parent if path.parent.name.startswith("seed-") else path.parent for _, _, path in _runs(root)}
    return sorted(runs - on_board)


def suite_policies(suite: Suite, agents: Path) -> list[tuple[str, str]]:
    """``(spec, env_id)`` to run on a suite: the baselines, and every agent trained on its env id.

    Agents trained on the goal variant run on it with the suite's kwargs (same episodes as
    ``Underactuated2R-v0``), so they join the suites of that env id.
    """
    out = [(spec, suite.env_id) for spec in BASELINES if spec != "optimal" or _has_casadi()]
    for algo, env_id, path in committed_agents(agents):
        if env_id == suite.env_id or algo in ARM_AGENTS:
            out.append((f"{algo}:{path}", suite.env_id if algo in ARM_AGENTS else env_id))
        elif env_id == GOAL_ENV_ID and suite.env_id == "Underactuated2R-v0":
            out.append((f"{algo}:{path}", GOAL_ENV_ID))
    return out


def _has_casadi() -> bool:
    import importlib.util

    return importlib.util.find_spec("casadi") is not None


def policy_name(spec: str) -> str:
    """``reference`` -> ``reference``; ``ppo:agents/ppo/curriculum/model.zip`` -> ``ppo-curriculum``;
    one seed of a multi-seed run, ``ppo:agents/ppo/curriculum/seed-1/model.zip`` -> ``ppo-curriculum-seed-1``."""
    algo, sep, path = spec.partition(":")
    if not sep:
        return spec
    folder = Path(path).parent
    if folder.name.startswith("seed-"):
        return f"{algo}-{folder.parent.name}-{folder.name}"
    return f"{algo}-{folder.name}"


def seed_groups(names: list[str]) -> dict[str, list[str]]:
    """Runs of one configuration: ``{"ppo-curriculum": ["ppo-curriculum-seed-0", ...]}`` for names
    ending in ``-seed-<k>`` (two or more of them)."""
    groups: dict[str, list[str]] = {}
    for name in names:
        base, sep, k = name.rpartition("-seed-")
        if sep and k.isdigit():
            groups.setdefault(base, []).append(name)
    return {base: sorted(runs) for base, runs in groups.items() if len(runs) >= 2}


def grouped_rows(stored: list[tuple[Suite, str, dict[str, Any], dict[str, Any]]]) -> list[str]:
    """Markdown rows, per suite and multi-seed configuration: at each tolerance of the ladder
    (``summary["success_rate_at"]``), the IQM over seeds of the success rate with its 95% bootstrap
    interval over seeds (``training.intervals``)."""
    rows = []
    for suite in SUITES:
        here = {name: summary for s, name, _, summary in stored if s == suite}
        for base, runs in sorted(seed_groups(list(here)).items()):
            cells = []
            for rung in sorted(LADDER, key=float, reverse=True):
                point, low, high = iqm_interval([[here[r]["success_rate_at"][rung] for r in runs]])
                cells.append(f"{point:.0%} [{low:.0%}, {high:.0%}]")
            rows.append(f"| {suite.name} | `{base}` | {len(runs)} | " + " | ".join(cells) + " |")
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
)
"""The tidy CSV's columns: one row per suite and policy; times [s], success rates in [0, 1]."""


def stored_results(
    out: Path, episodes: int, seed: int, horizon: float
) -> list[tuple[Suite, str, dict[str, Any], dict[str, Any]]]:
    """``(suite, policy name, config, summary)`` of every ``out/<suite>/<policy>.json`` made with these
    episodes, seed and horizon: baselines first (in :data:`BASELINES` order), then agents by name."""
    found = []
    for suite in SUITES:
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
            found.append((SUITES.index(suite), rank, name, suite, cfg, summary))
    return [(suite, name, cfg, summary) for _, _, name, suite, cfg, summary in sorted(found, key=lambda f: f[:3])]


def tolerance_figures(stored: list[tuple[Suite, str, dict[str, Any], dict[str, Any]]], out: Path) -> list[Path]:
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
    for suite in SUITES:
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


def _ladder(summary: dict[str, Any]) -> str:
    rates = summary.get("success_rate_at")
    if not rates:
        return "-"
    return " / ".join(f"{float(rates[r]):.0%}" for r in sorted(LADDER, key=float, reverse=True))


def _fmt(value: Any, unit: str = "") -> str:
    return "-" if value is None else f"{value:.1f}{unit}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.leaderboard",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.leaderboard --episodes 50 --seed 1000 --policies reference zero",
    )
    parser.add_argument("--episodes", type=int, default=50, help="episodes per suite (seeds seed .. seed + N - 1)")
    parser.add_argument("--seed", type=int, default=1000, help="seed of the first episode")
    parser.add_argument("--horizon", type=float, default=200.0, help="episode length [s]")
    parser.add_argument(
        "--agents",
        type=Path,
        default=None,
        help="folder of agents/<algo>/<run>/model.zip (default: agents, if it exists)",
    )
    parser.add_argument("--out", type=Path, default=Path("results/leaderboard"), help="output folder")
    parser.add_argument("--workers", type=int, default=2, help="processes per evaluation")
    parser.add_argument(
        "--policies", nargs="+", default=None, help="run only these (names or specs); the table keeps the others"
    )
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        cli.count("--workers", args.workers, cli.MAX_WORKERS)
        cli.seed("--seed", args.seed, span=args.episodes)
        if not (math.isfinite(args.horizon) and args.horizon > 10.0):
            raise ValueError(f"--horizon must be a finite number of seconds > 10 (the hold), got {args.horizon}")
        if args.agents is not None:  # given: it must exist (the default may be absent, e.g. outside the repo)
            cli.existing_folder("--agents", args.agents)
        args.agents = Path("agents") if args.agents is None else args.agents
        cli.writable_folder("--out", args.out)
    except ValueError as err:
        parser.error(str(err))
    runs = [(suite, spec, env_id) for suite in SUITES for spec, env_id in suite_policies(suite, args.agents)]
    if args.policies is not None:
        wanted = set(args.policies)
        runs = [r for r in runs if r[1] in wanted or policy_name(r[1]) in wanted]
        unknown = wanted - {r[1] for r in runs} - {policy_name(r[1]) for r in runs}
        if unknown:
            parser.error(f"--policies: no baseline or committed agent named {sorted(unknown)}")
    try:  # e.g. ppo:a/model.zip and ppo:./a/model.zip would both write <suite>/a.json
        cli.distinct_outputs([args.out / suite.slug / f"{policy_name(spec)}.json" for suite, spec, _ in runs])
    except ValueError as err:
        parser.error(str(err))
    for suite, spec, env_id in runs:
        cfg = EvalConfig(
            policy=spec,
            env_id=env_id,
            episodes=args.episodes,
            seed=args.seed,
            horizon=args.horizon,
            env_kwargs=dict(suite.env_kwargs),
        )
        summary, records = evaluate(cfg, workers=args.workers)
        write_json(args.out / suite.slug / f"{policy_name(spec)}.json", cfg, summary, records)
        print(f"{suite.name}: {policy_name(spec)} {summary['success_rate']:.0%}", flush=True)
    rows: list[str] = []
    tidy = io.StringIO()
    writer = csv.writer(tidy)
    writer.writerow(COLUMNS)
    stored = stored_results(args.out, args.episodes, args.seed, args.horizon)
    for suite, name, cfg_stored, summary in stored:
        writer.writerow(
            [suite.name, name, cfg_stored["policy"], cfg_stored["env_id"], args.episodes, args.seed]
            + [summary[k] for k in COLUMNS[6:]]
        )
        low, high = wilson(summary["successes"], summary["episodes"])
        rows.append(
            f"| {suite.name} | `{name}` | {summary['success_rate']:.0%} [{low:.0%}, {high:.0%}] "
            f"| {_fmt(summary['settling_time_median'], ' s')} "
            f"| {_fmt(summary['settling_time_p90'], ' s')} | {summary['success_rate_coarse']:.0%} "
            f"| {_ladder(summary)} | {_fmt(summary['control_effort_median'])} | {summary['return_mean']:.0f} |"
        )
    groups = grouped_rows(stored)
    command = " ".join(shlex.quote(a) for a in ["python", "-m", "training.leaderboard", *(argv or sys.argv[1:])])
    table = "\n".join(
        [
            "# Leaderboard",
            "",
            f"Made by `{command}`: {args.episodes} episodes per suite from seed {args.seed}, "
            f"{args.horizon:.0f} s each, the same episodes for every policy. Suites: "
            + "; ".join(f"{s.name} = `{s.env_id}` {s.env_kwargs or ''}".rstrip() for s in SUITES)
            + ". Agents trained on the goal variant run on it with the same episodes. Per-policy evaluations: "
            "`<suite>/<policy>.json`; the whole table: `leaderboard.csv`.",
            "",
            "| suite | policy | success (1e-3) [95% Wilson] | settling median | p90 | success (0.05) "
            "| ladder 0.1 / 0.05 / 0.01 / 0.001 | median int u^2 dt | mean return |",
            "|-----|--------|---:|---:|---:|---:|---:|---:|---:|",
            *rows,
            "",
            *(
                [
                    "Learned agents by configuration (`agents/<algo>/<run>/seed-<k>/`, at least "
                    f"{MIN_SEEDS} training seeds): the IQM over seeds of the success rate at each tolerance, "
                    "with its 95% stratified-bootstrap interval over seeds.",
                    "",
                    "| suite | configuration | seeds | IQM at 0.1 [95% CI] | at 0.05 | at 0.01 | at 0.001 |",
                    "|-----|--------|---:|---:|---:|---:|---:|",
                    *groups,
                    "",
                ]
                if groups
                else []
            ),
        ]
    )
    off_board = single_runs(args.agents) if args.agents.is_dir() else []
    if off_board:
        table += (
            f"\nNot on the leaderboard (fewer than {MIN_SEEDS} training seeds; `python -m training.evaluate "
            "--policy ALGO:PATH --out FILE.json` still evaluates them): "
            + ", ".join(f"`{p.as_posix()}`" for p in off_board)
            + ".\n"
        )
    figures = tolerance_figures(stored, args.out)
    if figures:
        table += (
            "\nSuccess against tolerance, per suite: "
            + ", ".join(f"[{p.parent.name}]({p.parent.name}/{p.name})" for p in figures)
            + ".\n"
        )
    atomic_write_text(args.out / "leaderboard.csv", tidy.getvalue())
    atomic_write_text(args.out / "leaderboard.md", table)
    print(f"wrote {args.out / 'leaderboard.md'} and {args.out / 'leaderboard.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
