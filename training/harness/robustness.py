"""The robustness benchmark: every policy under each disturbance, over a sweep of its strength.

    python -m training.harness.robustness [--episodes 20] [--seed 2000] [--horizon 120] \\
        [--out results/robustness_benchmark] [--policies reference zero ...] [--workers 2 | --scheduler ADDRESS]

For each category (model mismatch, actuator noise, measurement noise, observation delay,
action delay, impulses on dq2, elbow friction) and each strength level, every policy runs
the same seeded episodes of ``Underactuated2R-v0`` (agents trained on the goal variant run on
``Underactuated2RGoal-v0``, which has the same episodes) with the disturbance switched on
through the env's kwargs (:class:`underactuated_env.Underactuated2REnv`). Level 0 is the
nominal env, run once per policy and shared by the categories.

Per level: the success rate at the benchmark's tolerance (1e-3 rad, rad/s) and at the
coarse one (0.05), both "settled and stayed there for the last ``hold`` seconds", and the
median settling time. Per category a 0-1 **score**: the coarse success rate averaged over
the disturbed levels (the fine tolerance cannot be held under persistent noise larger than
it, so it would score every policy 0 there). Writes ``results.json``, ``table.md`` and one
``<category>.png`` per category into ``--out``, each atomically. Each policy's results are
also kept in ``--out/policies/``; the table shows every stored policy run with the same
episodes and levels, so a new agent is added with ``--policies ALGO:PATH`` alone.
"""

from __future__ import annotations

import argparse
import json
import math
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from training.common import cli
from training.common.fanout import Pool, add_arguments, in_process, open_pool, options_from
from training.harness.evaluate import EvalConfig, episode_tasks, load_t_star, make_env, summarize
from training.harness.leaderboard import committed_agents, policy_name
from training.harness.registry import make_policy
from training.harness.scoring import against_t_star
from training.harness.suites import suite_named
from underactuated_env import DEFAULT_K
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = ["CATEGORIES", "Category", "main", "run", "score"]


@dataclass(frozen=True)
class Category:
    """A disturbance and its sweep: ``kwargs(level)`` are the env kwargs at strength ``level``."""

    name: str
    description: str
    unit: str
    levels: tuple[float, ...]
    kwargs: Callable[[float], dict[str, Any]]


def _mismatch(delta: float) -> dict[str, Any]:
    return {"plant_K_range": [DEFAULT_K * (1 - delta), DEFAULT_K * (1 + delta)]}


CATEGORIES: tuple[Category, ...] = (
    Category(
        "model_mismatch", "plant K ~ U[K(1-d), K(1+d)] per episode, policy told K", "d", (0.1, 0.2, 0.4), _mismatch
    ),
    Category(
        "actuator_noise",
        "Gaussian noise on the applied u every step",
        "rad/s^2",
        (0.1, 0.3, 1.0),
        lambda s: {"actuator_noise": s},
    ),
    Category(
        "observation_noise",
        "Gaussian noise on the observed q1, q2, dq1, dq2",
        "rad, rad/s",
        (1e-4, 1e-3, 1e-2),
        lambda s: {"observation_noise": s},
    ),
    Category(
        "observation_delay",
        "observation shows the state k steps (of 25 ms) earlier",
        "steps",
        (1, 2, 4),
        lambda k: {"observation_delay": int(k)},
    ),
    Category(
        "action_delay",
        "plant applies the action of k steps earlier",
        "steps",
        (1, 2, 4),
        lambda k: {"action_delay": int(k)},
    ),
    Category(
        "impulse",
        "one kick of +-m on dq2 at a time ~ U[5, 30] s",
        "rad/s",
        (0.1, 0.3, 1.0),
        lambda m: {"impulse_count": 1, "impulse_magnitude": m, "impulse_window": [5.0, 30.0]},
    ),
    Category(
        "elbow_friction",
        "viscous friction at the passive joint, ddq2 -= c dq2",
        "1/s",
        (0.01, 0.03, 0.1),
        lambda c: {"elbow_friction": c},
    ),
)


def score(levels: Sequence[dict[str, Any]]) -> float:
    """A category's 0-1 score: the mean coarse success rate over its disturbed levels."""
    return sum(level["success_rate_coarse"] for level in levels) / len(levels)


def run(
    policies: Sequence[tuple[str, str]],
    categories: Sequence[Category] = CATEGORIES,
    episodes: int = 20,
    seed: int = 2000,
    horizon: float = 120.0,
    hold: float = 10.0,
    pool: Pool | None = None,
    suite_kwargs: dict[str, Any] | None = None,
    t_star: dict[int, float] | None = None,
) -> tuple[dict[str, Any], dict[str, str]]:
    """Results ``{"nominal": {policy: summary}, "categories": {name: {policy: [summary per level]}}}`` and
    ``{policy: error}`` for the policies left out because some of their episodes failed.

    ``policies`` are ``(spec, env_id)`` pairs; the episode blocks of every (policy, level) go to ``pool``
    together (this process if None). ``suite_kwargs`` (a suite's env kwargs, e.g. a rung of the difficulty
    ladder) shape every level's starts and goals; the disturbance's kwargs go on top. ``t_star`` (seed -> T* [s]
    of the suite's episodes, which every level shares: the disturbances are drawn after the start and goal)
    adds ``settle / T*`` to every summary.
    """
    base = dict(suite_kwargs or {})
    jobs: list[tuple[str, str, int, EvalConfig]] = []
    for spec, env_id in policies:

        def cfg(kwargs: dict[str, Any], spec: str = spec, env_id: str = env_id) -> EvalConfig:
            return EvalConfig(spec, env_id, episodes, seed, horizon, hold, env_kwargs=kwargs)

        jobs.append((spec, "nominal", 0, cfg(base)))
        for cat in categories:
            jobs.extend((spec, cat.name, i, cfg(base | cat.kwargs(level))) for i, level in enumerate(cat.levels))
    groups = (pool or in_process()).run_groups([episode_tasks(j[3]) for j in jobs], "robustness")
    out: dict[str, Any] = {"nominal": {}, "categories": {c.name: {} for c in categories}}
    errors: dict[str, list[str]] = {}
    for (spec, name, i, _), group in zip(jobs, groups, strict=True):
        if group.failures:
            errors.setdefault(spec, []).append(f"{name} level {i}, {group.errors}")
            continue
        records = [r for part in group.results for r in part]
        if t_star is not None:
            records = [against_t_star(r, t_star.get(r.seed)) for r in records]
        summary = summarize(records)
        if name == "nominal":
            out["nominal"][spec] = summary
        else:
            out["categories"][name].setdefault(spec, [None] * len(next(c for c in categories if c.name == name).levels))
            out["categories"][name][spec][i] = summary
    failed = {spec: "; ".join(lines) for spec, lines in errors.items()}
    for spec in failed:
        out["nominal"].pop(spec, None)
        for by_policy in out["categories"].values():
            by_policy.pop(spec, None)
    return out, failed


def _rank(name: str) -> int:
    """Table order: the baselines as in training.harness.leaderboard, then the agents."""
    order = ("reference", "paper", "zero", "random")
    return order.index(name) if name in order else len(order)


def collect(out: Path, meta: dict[str, Any], categories: Sequence[Category]) -> tuple[dict[str, Any], list[str]]:
    """Every policy run stored under ``out/policies`` with this ``meta`` and these categories' levels.

    Policies are run (and re-run) separately, e.g. a newly trained agent, and the table always
    shows all of them on the same episodes. Returns the combined results and the commands.
    """
    combined: dict[str, Any] = {"nominal": {}, "categories": {c.name: {} for c in categories}}
    commands: list[str] = []
    paths = sorted((out / "policies").glob("*.json"), key=lambda p: (_rank(p.stem), p.stem))
    for path in paths:
        record = json.loads(path.read_text())
        levels = record.get("levels", {})
        same = record.get("meta") == meta and all(levels.get(c.name) == list(c.levels) for c in categories)
        if not same:
            continue
        spec = record["spec"]
        combined["nominal"][spec] = record["nominal"]
        for c in categories:
            combined["categories"][c.name][spec] = record["categories"][c.name]
        if record["command"] not in commands:
            commands.append(record["command"])
    return combined, commands


def _fmt_rate(summary: dict[str, Any]) -> str:
    t, ratio = summary["settling_time_median"], summary.get("settle_over_t_star_median")
    time_part = "" if t is None else f", {t:.0f} s"
    ratio_part = "" if ratio is None else f" ({ratio:.1f} T*)"
    return f"{summary['success_rate']:.0%} / {summary['success_rate_coarse']:.0%}{time_part}{ratio_part}"


def table(
    results: dict[str, Any], categories: Sequence[Category], commands: Sequence[str], meta: dict[str, Any]
) -> str:
    """The markdown report: a score table, then one table per category."""
    specs = list(results["nominal"])
    made_by = " and ".join(f"`{c}`" for c in commands)
    lines = [
        "# Robustness benchmark",
        "",
        f"Made by {made_by}: {meta['episodes']} episodes per level from seed {meta['seed']}, "
        f"{meta['horizon']:.0f} s each, the same episodes for every policy and level, on "
        f"{meta.get('suite', 'random goals')}.",
        "",
        "Score: mean success rate at the coarse tolerance (0.05 rad, rad/s, settled and held for the last "
        f"{meta['hold']:.0f} s) over the disturbed levels of a category; 1 is best. Cells below: success at "
        "1e-3 / success at 0.05, median settling time (1e-3) of the successes and, where the run had a T* file "
        "(`--t-star`), the median of settle / T* (the episode's minimum time, `training.harness.min_time`).",
        "",
        "Information: the model-based controllers run behind the layers for what the env declares (K identified "
        "in a declared range, the delay predictor, the Kalman filter); a learned agent (`ALGO:PATH`) runs bare, "
        "as trained, on undisturbed episodes; `layered:SPEC` runs SPEC behind the delay predictor and the filter "
        "(no identification: a network has nothing to retune on a K estimate).",
        "",
        "| policy | nominal | " + " | ".join(c.name for c in categories) + " |",
        "|---|---:|" + "---:|" * len(categories),
    ]
    for spec in specs:
        scores = [f"{score(results['categories'][c.name][spec]):.2f}" for c in categories]
        lines.append(f"| `{spec}` | {_fmt_rate(results['nominal'][spec])} | " + " | ".join(scores) + " |")
    for c in categories:
        levels = [0.0, *c.levels]
        lines += [
            "",
            f"## {c.name}: {c.description} [{c.unit}] ([plot]({c.name}.png))",
            "",
            "| policy | " + " | ".join(f"{v:g}" for v in levels) + " |",
            "|---|" + "---:|" * len(levels),
        ]
        for spec in specs:
            cells = [results["nominal"][spec], *results["categories"][c.name][spec]]
            lines.append(f"| `{spec}` | " + " | ".join(_fmt_rate(s) for s in cells) + " |")
    return "\n".join([*lines, ""])


def plot(results: dict[str, Any], category: Category, path: Path) -> None:
    """Success rates (1e-3 and 0.05) against strength, one line per policy."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    levels = [0.0, *category.levels]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for spec in results["nominal"]:
        cells = [results["nominal"][spec], *results["categories"][category.name][spec]]
        for ax, key in zip(axes, ("success_rate", "success_rate_coarse"), strict=True):
            ax.plot(range(len(levels)), [s[key] for s in cells], marker="o", label=policy_name(spec))
    for ax, title in zip(axes, ("success, tolerance 1e-3", "success, tolerance 0.05"), strict=True):
        ax.set_xticks(range(len(levels)), [f"{v:g}" for v in levels])
        ax.set_xlabel(f"{category.name} [{category.unit}]")
        ax.set_title(title)
        ax.set_ylim(-0.05, 1.05)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("success rate")
    axes[1].legend(fontsize=7, loc="best")
    fig.suptitle(category.description, fontsize=9)
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


def default_policies(agents: Path) -> list[tuple[str, str]]:
    """The baselines on Underactuated2R-v0 and every committed agent on the env it was trained on."""
    out = [(spec, "Underactuated2R-v0") for spec in ("reference", "paper", "zero", "random")]
    agents_found = committed_agents(agents)
    out += [(f"{algo}:{path}", env_id) for algo, env_id, path in agents_found if env_id != "Underactuated2RPaper-v0"]
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.robustness",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.harness.robustness --episodes 5"
        " --policies reference --categories impulse --out runs/robustness-try",
    )
    parser.add_argument("--episodes", type=int, default=20, help="episodes per (policy, level)")
    parser.add_argument("--seed", type=int, default=2000, help="episode i of every level resets with seed + i")
    parser.add_argument("--horizon", type=float, default=120.0, help="episode length [s]")
    parser.add_argument("--hold", type=float, default=10.0, help="a success holds the tolerance this long [s]")
    parser.add_argument(
        "--agents", type=Path, default=None, help="folder of committed agents (default: agents, if it exists)"
    )
    parser.add_argument(
        "--policies",
        nargs="*",
        default=None,
        help="specs as in training.harness.evaluate (default: baselines + agents)",
    )
    parser.add_argument(
        "--categories",
        nargs="*",
        default=None,
        choices=[c.name for c in CATEGORIES],
        help="run only these (default: all)",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=Path("results/robustness_benchmark"),
        help="output folder (results.json, table.md, plots)",
    )
    parser.add_argument(
        "--suite",
        default="random-goals",
        help="the suite whose starts and goals every level draws (a slug of training.harness.suites, e.g. "
        "ladder-L0 to measure learned policies where they succeed undisturbed)",
    )
    parser.add_argument(
        "--t-star",
        type=Path,
        default=None,
        metavar="FILE",
        help="training.harness.min_time results for the suite's episodes (every level shares them): settle / T*",
    )
    add_arguments(parser, workers=2)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        if not (math.isfinite(args.horizon) and args.horizon > args.hold >= 0):
            raise ValueError(f"need a finite --horizon > --hold >= 0, got {args.horizon} and {args.hold}")
        if args.agents is not None:  # given: it must exist (the default may be absent, e.g. outside the repo)
            cli.existing_folder("--agents", args.agents)
        args.agents = Path("agents") if args.agents is None else args.agents
        if args.categories == []:
            raise ValueError("--categories needs at least one name when given")
        suite = suite_named(args.suite)
        if suite.env_id != "Underactuated2R-v0":
            raise ValueError(
                f"--suite must be a suite of Underactuated2R-v0 (its kwargs shape the levels), got {args.suite}"
            )
        cli.writable_folder("--out", args.out)
        probe = EvalConfig("zero", suite.env_id, args.episodes, args.seed, env_kwargs=dict(suite.env_kwargs))
        t_star = None if args.t_star is None else load_t_star(args.t_star, probe)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.policies is None:
        policies = default_policies(args.agents)
    else:
        policies = [(p, "Underactuated2RGoal-v0" if "Goal-v0" in p else "Underactuated2R-v0") for p in args.policies]
    names = [policy_name(spec) for spec, _ in policies]
    shared = sorted({n for n in names if names.count(n) > 1})
    if shared:
        print(f"error: policies {shared} would share an output file under {args.out / 'policies'}", file=sys.stderr)
        return 2
    categories = [c for c in CATEGORIES if args.categories is None or c.name in args.categories]
    # fail fast on a bad spec or model file, before the long run

    try:
        for spec, env_id in policies:
            env = make_env(EvalConfig(spec, env_id))
            make_policy(spec, env)
            env.close()
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    try:
        with open_pool(options) as pool:
            results, failed = run(
                policies, categories, args.episodes, args.seed, args.horizon, args.hold, pool, suite.env_kwargs, t_star
            )
    except ValueError as err:  # no Dask, or no scheduler at --scheduler
        print(f"error: {err}", file=sys.stderr)
        return 2
    for spec, error in failed.items():
        print(f"error: {policy_name(spec)} not written ({error})", file=sys.stderr)
    meta: dict[str, Any] = {"episodes": args.episodes, "seed": args.seed, "horizon": args.horizon, "hold": args.hold}
    if suite.slug != "random-goals":  # (files made before the option have no suite: random goals)
        meta["suite"] = suite.slug
    command = " ".join(shlex.quote(a) for a in ["python", "-m", "training.harness.robustness", *sys.argv[1:]])
    for spec, env_id in [p for p in policies if p[0] not in failed]:
        record = {
            "spec": spec,
            "env_id": env_id,
            "command": command,
            "meta": meta,
            "levels": {c.name: list(c.levels) for c in categories},
            "nominal": results["nominal"][spec],
            "categories": {c.name: results["categories"][c.name][spec] for c in categories},
        }
        atomic_write_text(args.out / "policies" / f"{policy_name(spec)}.json", json.dumps(record, indent=1) + "\n")
    combined, commands = collect(args.out, meta, categories)
    payload = {
        **meta,
        "commands": commands,
        "categories": [{**asdict(c), "kwargs": [c.kwargs(v) for v in c.levels]} for c in categories],
        "results": combined,
        "scores": {
            spec: {c.name: score(combined["categories"][c.name][spec]) for c in categories}
            for spec in combined["nominal"]
        },
    }
    report = table(combined, categories, commands, meta)
    atomic_write_text(args.out / "results.json", json.dumps(payload, indent=1) + "\n")
    atomic_write_text(args.out / "table.md", report)
    for c in categories:
        plot(combined, c, args.out / f"{c.name}.png")
    print(report)
    print(
        f"{len(policies)} policies x {1 + sum(len(c.levels) for c in categories)} levels in "
        f"{time.perf_counter() - t0:.0f} s; wrote {args.out}/table.md, results.json and the plots "
        f"({len(combined['nominal'])} policies in the table)"
    )
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
