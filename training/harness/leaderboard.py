"""The leaderboard: every policy on the same seeded episodes of every suite.

    python -m training.harness.leaderboard [--episodes 50] [--seed 1000] [--out results/leaderboard] \\
        [--policies optimal ...]

Runs the reference controller (improved and paper designs), the minimum-time controller
(``optimal``, when CasADi is installed), the trivial baselines and every committed agent
configuration trained with at least :data:`MIN_SEEDS` seeds (``agents/<algo>/<run>/seed-<k>/model.zip``;
a single run, ``agents/<algo>/<run>/model.zip``, can still be evaluated but is not on the
leaderboard) through ``training.harness.evaluate`` on the suites of :data:`SUITES`
(random goals, the paper's goal, near goals), or with ``--suites ladder`` on the difficulty ladder
(:data:`training.harness.suites.DIFFICULTY_LADDER`, rungs L0-L4, with ``success_vs_difficulty.png``), and
writes into ``--out``:
``<suite>/<policy>.json`` (the evaluation: config, summary, one record per episode), one tidy
``leaderboard.csv`` (a row per suite and policy) and ``leaderboard.md`` (the same table). A policy
is named by its baseline name or ``<algo>-<run>``; an agent is evaluated on the env it was trained on.
Success = all four errors below 1e-3 (rad, rad/s) from the settling
time to the end of a 200 s episode, settled at least 10 s before the end; the "coarse"
column applies the same test at 0.05 (from the same rollouts). ``--policies`` runs only the
named policies (baseline names, ``<algo>-<run>`` names or specs); the table then shows every stored
evaluation in ``--out`` made with the same episodes, seed and horizon, so adding one policy does
not rerun the others. ``--t-star FOLDER`` adds ``settle / T*`` to every evaluation of a suite whose
``FOLDER/<suite>.json`` (``training.harness.min_time`` on the suite's env, arguments, seed and episodes) exists,
stored evaluations included (their records re-scored, not re-run).
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from training.common import cli
from training.common.fanout import Options, add_arguments, open_pool, options_from
from training.harness.evaluate import (
    EvalConfig,
    check,
    episode_tasks,
    finish,
    load_t_star,
    read_json,
    with_t_star,
    write_json,
)
from training.harness.leaderboard_report import MIN_SEEDS, write_report
from training.harness.scoring import summarize
from training.harness.suites import BASELINES, SUITE_GROUPS, SUITES, Suite

__all__ = [
    "MIN_SEEDS",
    "SUITES",
    "Suite",
    "attach_t_star",
    "committed_agents",
    "main",
    "policy_name",
    "single_runs",
    "suite_policies",
    "t_star_files",
]

ARM_AGENTS = {"cycleclone": "model.pt", "es": "model.npz", "jaxppo": "model.npz", "jaxsac": "model.npz"}
"""Learned policies trained for the default arm rather than on one env id (``<algo>/<run>/seed-<k>/<file>``,
loaded as ``<algo>:PATH``): they run on every suite, as the model-based baselines do."""
GOAL_ENV_ID = "Underactuated2RGoal-v0"


def _runs(root: Path) -> list[tuple[str, str, Path]]:
    """``(algo, env_id, model path)`` of every ``<algo>/<run>/model.zip`` and ``<algo>/<run>/seed-<k>/model.zip``,
    and of every seed of an :data:`ARM_AGENTS` run (its model file, env id ``Underactuated2R-v0``).

    The algorithm is the top folder's name; the env id comes from the run's ``config.yaml``
    (``training.rl.train`` writes it), else from the run folder's name.
    """
    import yaml

    found = [
        (algo, "Underactuated2R-v0", path)
        for algo, name in ARM_AGENTS.items()
        for path in root.glob(f"{algo}/*/seed-*/{name}")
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
    one seed of a multi-seed run, ``ppo:agents/ppo/curriculum/seed-1/model.zip`` -> ``ppo-curriculum-seed-1``;
    ``layered:SPEC`` -> ``layered-`` and ``SPEC``'s name."""
    algo, sep, path = spec.partition(":")
    if not sep:
        return spec
    if algo == "layered":
        return f"layered-{policy_name(path)}"
    folder = Path(path).parent
    if folder.name.startswith("seed-"):
        return f"{algo}-{folder.parent.name}-{folder.name}"
    return f"{algo}-{folder.name}"


def _run_all(
    configs: list[tuple[Suite, str, EvalConfig]], out: Path, options: Options, parser: argparse.ArgumentParser
) -> list[str]:
    """Evaluate every config on one pool (all their episode blocks at once) and write each evaluation whose
    episodes all finished; returns the names of those that did not (each reported on stderr)."""
    if not configs:
        return []
    try:
        for _, _, cfg in configs:
            check(cfg)
        with open_pool(options) as pool:
            groups = pool.run_groups([episode_tasks(cfg) for _, _, cfg in configs], desc="leaderboard")
    except (ValueError, TypeError, FileNotFoundError) as err:
        parser.error(str(err))
    failed = []
    for (suite, spec, cfg), group in zip(configs, groups, strict=True):
        name = f"{suite.name}: {policy_name(spec)}"
        if group.failures:
            print(f"error: {name} not written ({group.errors})", file=sys.stderr)
            failed.append(name)
            continue
        summary, records = finish(cfg, group.results)
        write_json(out / suite.slug / f"{policy_name(spec)}.json", cfg, summary, records)
        print(f"{name} {summary['success_rate']:.0%}", flush=True)
    return failed


def t_star_files(folder: Path, suites: Sequence[Suite], episodes: int, seed: int) -> dict[str, Path]:
    """``suite slug -> FOLDER/<slug>.json`` for the suites that have one, each checked to be
    ``training.harness.min_time``'s results for that suite's env, arguments and these episodes.

    Raises:
        ValueError: naming the first file that is not (nothing is run or written then).
    """
    found = {}
    for suite in suites:
        path = folder / f"{suite.slug}.json"
        if path.is_file():
            probe = EvalConfig("zero", suite.env_id, episodes, seed, env_kwargs=dict(suite.env_kwargs))
            load_t_star(path, probe)
            found[suite.slug] = path
    return found


def attach_t_star(
    out: Path, suites: Sequence[Suite], files: dict[str, Path], episodes: int, seed: int, horizon: float
) -> int:
    """Re-score every stored evaluation ``out/<suite>/<policy>.json`` of these episodes, seed and horizon of a
    suite in ``files``: its records get the suite's ``T*`` and ``settle / T*``, its summary is made again from
    them (no episode is re-run). Returns how many files were rewritten."""
    rewritten = 0
    for suite in suites:
        path_t = files.get(suite.slug)
        if path_t is None:
            continue
        for path in sorted((out / suite.slug).glob("*.json")):
            try:
                cfg, records = read_json(path)
            except ValueError:
                continue  # not an evaluation file
            if (cfg.episodes, cfg.seed, cfg.horizon) != (episodes, seed, horizon):
                continue
            cfg, records = with_t_star(cfg, records, path_t)
            write_json(path, cfg, summarize(records), records)
            rewritten += 1
    return rewritten


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.leaderboard",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.harness.leaderboard --episodes 50 --seed 1000 --policies reference zero",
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
    parser.add_argument(
        "--policies", nargs="+", default=None, help="run only these (names or specs); the table keeps the others"
    )
    parser.add_argument(
        "--no-run", action="store_true", help="evaluate nothing: rebuild the table from the stored evaluations"
    )
    parser.add_argument(
        "--suites",
        choices=sorted(SUITE_GROUPS),
        default="benchmark",
        help="the table: the benchmark's suites (random, paper and near goals) or the difficulty ladder (L0-L4)",
    )
    parser.add_argument(
        "--t-star",
        type=Path,
        default=None,
        metavar="FOLDER",
        help="T* per suite, FOLDER/<suite>.json (training.harness.min_time): settle / T* for every evaluation",
    )
    add_arguments(parser, workers=2)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        if not (math.isfinite(args.horizon) and args.horizon > 10.0):
            raise ValueError(f"--horizon must be a finite number of seconds > 10 (the hold), got {args.horizon}")
        if args.agents is not None:  # given: it must exist (the default may be absent, e.g. outside the repo)
            cli.existing_folder("--agents", args.agents)
        args.agents = Path("agents") if args.agents is None else args.agents
        cli.writable_folder("--out", args.out)
    except ValueError as err:
        parser.error(str(err))
    suites = SUITE_GROUPS[args.suites]
    try:
        if args.t_star is not None:
            cli.existing_folder("--t-star", args.t_star)
        t_star = {} if args.t_star is None else t_star_files(args.t_star, suites, args.episodes, args.seed)
    except ValueError as err:
        parser.error(str(err))
    runs = [(suite, spec, env_id) for suite in suites for spec, env_id in suite_policies(suite, args.agents)]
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
    configs = [
        (
            suite,
            spec,
            EvalConfig(
                spec,
                env_id,
                args.episodes,
                args.seed,
                args.horizon,
                env_kwargs=dict(suite.env_kwargs),
            ),
        )
        for suite, spec, env_id in ([] if args.no_run else runs)
    ]
    failed = _run_all(configs, args.out, options, parser)  # the others are written and on the table
    if t_star:  # one path for all: what this run wrote and what was stored get T* from their records
        rescored = attach_t_star(args.out, suites, t_star, args.episodes, args.seed, args.horizon)
        print(f"settle / T* from {args.t_star}: {len(t_star)} suites, {rescored} evaluations re-scored")
    # the command that makes every stored evaluation of the table again (a --policies or --no-run run makes part)
    command = shlex.join(
        ["python", "-m", "training.harness.leaderboard", "--episodes", str(args.episodes), "--seed", str(args.seed)]
        + ([] if args.horizon == 200.0 else ["--horizon", f"{args.horizon:g}"])
        + ([] if args.out == Path("results/leaderboard") else ["--out", str(args.out)])
        + ([] if args.suites == "benchmark" else ["--suites", args.suites])
        + ([] if args.t_star is None else ["--t-star", str(args.t_star)])
    )
    off_board = single_runs(args.agents) if args.agents.is_dir() else []
    write_report(
        args.out, args.episodes, args.seed, args.horizon, command, off_board, suites, difficulty=args.suites == "ladder"
    )
    print(f"wrote {args.out / 'leaderboard.md'} and {args.out / 'leaderboard.csv'}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
