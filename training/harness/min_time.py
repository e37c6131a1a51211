"""The minimum time ``T*`` of every seeded episode of a suite: the benchmark's physical yardstick.

    python -m training.harness.min_time --env-id Underactuated2R-v0 --episodes 200 --seed 0 \\
        --out results/min_time/Underactuated2R-v0.json [--workers 2 | --scheduler ADDRESS]

Episode ``i`` is the start and goal that ``env.reset(seed=seed + i)`` draws (the harness's
episodes). For each, :class:`controllers.optimal.MinTimeSolver` (the ``[optimal]`` extra) returns
the shortest free-time optimum over its multi-start (``T*``), the length of the maneuver on the
env's grid, the replayed landing error and every local optimum found. A local solver gives an
**upper bound** on the true minimum; the spread of the local optima says how much the start
matters. ``training.harness.evaluate --t-star FILE`` reports ``settle / T*`` against this file.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import underactuated_env
from training.common import cli
from training.common.cli import parse_key_values
from training.common.fanout import Pool, Task, TaskFailures, add_arguments, in_process, open_pool, options_from
from underactuated_env.io import atomic_write_text

__all__ = ["main", "min_times", "summarize"]


PRESETS: dict[str, dict[str, Any]] = {
    "fast": {
        "arcs_starts": 6,
        "arcs_restarts": 64,
        "durations": (),
        "profiles": (),
        "turns": ((0, 0),),
        "fallback_above": 6.0,
    },
    "full": {},
}
"""The multi-starts of ``--starts``, as :class:`controllers.optimal.MinTimeConfig` fields (``full``: its defaults)."""

_SOLVERS: dict[str, tuple[Any, Any]] = {}
"""This process's env and solver per (env id, env arguments, starts): built once, reused by every episode."""


def _env_and_solver(env_id: str, env_kwargs: dict[str, Any], starts: dict[str, Any]) -> tuple[Any, Any]:
    key = json.dumps([env_id, env_kwargs, starts], sort_keys=True)
    if key not in _SOLVERS:
        from controllers.optimal import MinTimeConfig, MinTimeSolver

        env = gym.make(env_id, **env_kwargs)
        _SOLVERS[key] = env, MinTimeSolver.from_env(env, MinTimeConfig(**starts))
    return _SOLVERS[key]


def _solve_episode(env_id: str, env_kwargs: dict[str, Any], seed: int, starts: dict[str, Any]) -> dict[str, Any]:
    """The record of the episode ``seed`` (its ``seconds`` is the solve's wall time)."""
    env, solver = _env_and_solver(env_id, env_kwargs, starts)
    env.reset(seed=seed)
    base: Any = env.unwrapped
    state, goal = base.state.copy(), base.goal.copy()
    t0 = time.perf_counter()
    try:
        m = solver.solve(state, goal)
    except RuntimeError as err:
        return {"seed": seed, "t_star": None, "error": str(err), "seconds": time.perf_counter() - t0}
    optima = np.array(m.local_optima)
    return {
        "seed": seed,
        "start": state.tolist(),
        "goal": goal.tolist(),
        "t_star": m.T_free,
        "t_grid": m.T,
        "landing_error": m.landing_error,
        "goal_turns": np.round((m.goal_angles - goal) / (2 * np.pi)).astype(int).tolist(),
        "local_optima": optima.tolist(),
        "starts_within_1pct": int(np.sum(optima <= 1.01 * m.T_free)),
        "seconds": time.perf_counter() - t0,
    }


def min_times(
    env_id: str,
    episodes: int,
    seed: int,
    env_kwargs: dict[str, Any] | None = None,
    pool: Pool | None = None,
    starts: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The per-episode records (an episode a task, here if ``pool`` is None) and a summary (median, p90 of
    ``T*`` and of the solve time).

    ``starts`` overrides :class:`controllers.optimal.MinTimeConfig` fields (``durations``, ``profiles``).

    Raises:
        training.common.fanout.TaskFailures: naming the episodes that were lost.
    """
    kwargs, starts = env_kwargs or {}, starts or {}
    tasks = [Task(_solve_episode, (env_id, kwargs, seed + i, starts), f"seed {seed + i}") for i in range(episodes)]
    records = (pool or in_process()).run(tasks, desc=f"T* {env_id}")
    config = {"env_id": env_id, "episodes": episodes, "seed": seed, "env_kwargs": kwargs, "starts": starts}
    return {"config": config, "summary": summarize(records), "episodes": records}


def summarize(records: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Medians and 90th percentiles of ``T*`` [s] and of the solve time [s], and the multi-start spread:
    the fraction of converged starts that land within 1% of the best, and the median local optimum
    over the best (1.0 if every start finds the same optimum)."""
    solved = [r for r in records if r["t_star"] is not None]
    t = np.array([r["t_star"] for r in solved])
    secs = np.array([r["seconds"] for r in records])

    def stat(values: Any, q: float) -> float | None:
        return float(np.percentile(values, q)) if len(values) else None

    within = [r["starts_within_1pct"] / len(r["local_optima"]) for r in solved]
    spread = [float(np.median(r["local_optima"])) / r["t_star"] for r in solved]
    return {
        "episodes": len(records),
        "solved": len(solved),
        "t_star_median": stat(t, 50),
        "t_star_p90": stat(t, 90),
        "t_star_min": float(t.min()) if len(t) else None,
        "t_star_max": float(t.max()) if len(t) else None,
        "landing_error_max": max((r["landing_error"] for r in solved), default=None),
        "starts_within_1pct_fraction_median": stat(within, 50),
        "median_optimum_over_best_median": stat(spread, 50),
        "median_optimum_over_best_p90": stat(spread, 90),
        "seconds_per_episode_median": stat(secs, 50),
        "seconds_per_episode_p90": stat(secs, 90),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.harness.min_time",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.harness.min_time --env-id Underactuated2R-v0"
        " --episodes 5 --seed 0 --out runs/t_star_5.json",
    )
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the suite whose episodes to solve")
    parser.add_argument("--episodes", type=int, default=200, help="episodes (seeds seed .. seed + episodes - 1)")
    parser.add_argument("--seed", type=int, default=0, help="episode i resets with seed + i")
    parser.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="the env's arguments")
    parser.add_argument("--out", type=Path, required=True, help="results file (.json)")
    parser.add_argument(
        "--starts",
        choices=sorted(PRESETS),
        default="fast",
        help="the multi-start: fast (six bang-bang warm starts from the compiled planner, the full one only where "
        "they find nothing under 6 s; ~1.5 s an episode) or full (24 profile starts, ~20 s an episode); the flags "
        "below override its fields",
    )
    parser.add_argument("--arcs-starts", type=int, default=None, help="bang-bang warm starts (0: none)")
    parser.add_argument("--durations", type=float, nargs="*", default=None, help="initial-guess durations [s]")
    parser.add_argument(
        "--profiles", nargs="*", default=None, help="initial-guess input shapes: sinJ or bangJ, negated as neg-sinJ"
    )
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, cli.MAX_EPISODES)
        options = options_from(args)
        cli.seed("--seed", args.seed, span=args.episodes)
        if args.env_id not in underactuated_env.ENV_IDS:
            raise ValueError(f"--env-id must be one of {', '.join(underactuated_env.ENV_IDS)}, got {args.env_id!r}")
        cli.writable_file("--out", args.out, (".json",))
        kwargs = parse_key_values(args.env_kwargs)
        gym.make(args.env_id, **kwargs).close()  # the arguments, checked before any solve
        try:
            from controllers.optimal import MinTimeConfig
            from controllers.optimal.min_time import check_profile
        except ImportError as err:
            raise ValueError(f"T* needs CasADi: pip install 'underactuated-env[optimal]' ({err})") from None
        starts: dict[str, Any] = dict(PRESETS[args.starts])
        if args.arcs_starts is not None:
            if not 0 <= args.arcs_starts <= 100:
                raise ValueError(f"--arcs-starts must be in [0, 100], got {args.arcs_starts}")
            starts["arcs_starts"] = args.arcs_starts
        if args.durations is not None:
            T_max = MinTimeConfig().T_max
            if not all(math.isfinite(d) and 0 < d <= T_max for d in args.durations):  # an empty list: no profile
                raise ValueError(f"--durations must be finite numbers in (0, {T_max:g}] s, got {args.durations}")
            starts["durations"] = tuple(args.durations)
        if args.profiles is not None:
            for name in args.profiles:
                check_profile(name)
            starts["profiles"] = tuple(args.profiles)
        MinTimeConfig(**starts).check()
        if starts.get("arcs_starts", 0) > 0:
            try:
                import controllers.mpc.kernel  # noqa: F401
            except ImportError as err:
                raise ValueError(
                    f"bang-bang warm starts need numba: pip install 'underactuated-env[fast]' ({err})"
                ) from None
        t0 = time.perf_counter()
        with open_pool(options) as pool:
            result = min_times(args.env_id, args.episodes, args.seed, kwargs, pool, starts)
    except TaskFailures as err:
        print(f"error: {err}; nothing written", file=sys.stderr)
        return 1
    except (ValueError, TypeError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    atomic_write_text(args.out, json.dumps(result, indent=1) + "\n")
    print(json.dumps(result["summary"], indent=1))
    print(f"{args.episodes} episodes in {time.perf_counter() - t0:.0f} s; wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
