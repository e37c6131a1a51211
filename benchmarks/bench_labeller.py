"""Is the real-time controller's plan a stateless labeller? Labels per second, consistency and closed loop.

    python -m benchmarks.bench_labeller [--episodes 20] [--seed 7000] [--horizon 20] [--batch 256]
                                        [--out results/performance/bench_labeller.md]

A stateless labeller answers from the state (and goal) alone: :meth:`controllers.arc_expert.ArcExpert.label`
plans afresh at every observation (the compiled planner of ``mpc``: 12 random starts, the same for every row,
then a re-fit as the env applies it) and returns the plan's first input. Three measurements on random goals:

* **labels per second**, one observation at a time and in batches of ``--batch`` (the planner runs the
  batch's starts in parallel over the cores), beside ``arcs`` (the same scheme on the numpy planner);
* **consistency**: along ``mpc``'s own episodes (it plans once and re-fits the plan every period), the label
  of every fifth state it flies through against the action it played there, and the fresh plan's length
  against the flown plan's remaining length (the principle of optimality: a minimum-time labeller's plan from
  the next state is the rest of its plan from this one);
* **closed loop**: the label flown as a policy (it replans at every step) for ``--horizon`` seconds:
  settled at 0.05 (all four errors, rad and rad/s, inside from some time on, for the last 5 s) and the
  smallest largest error reached.
"""

from __future__ import annotations

import argparse
import os
import platform
import shlex
import sys
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import underactuated_env  # noqa: F401  (registers the envs)
from benchmarks.report import emit
from controllers.arc_expert import ArcExpert, goal_frame
from controllers.mpc import MPCController

DIFFERS = 0.1
"""A label differs from the action played when they are farther apart than this (normalized action)."""
PROBE_EVERY = 5
"""Probe every fifth state of a flown maneuver."""


def labels_per_second(labeller: ArcExpert, obs: np.ndarray, batch: int) -> tuple[float, float]:
    """``(one at a time, in batches of batch)`` labels per second on ``obs (M, 10)``."""
    singles = obs[: min(len(obs), 40)]
    t0 = time.perf_counter()
    for o in singles:
        labeller.label(o[None])
    one = len(singles) / (time.perf_counter() - t0)
    rows = obs[:batch]
    t0 = time.perf_counter()
    labeller.label(rows)
    return one, len(rows) / (time.perf_counter() - t0)


def consistency(mpc: MPCController, episodes: int, seed: int, horizon: float) -> dict[str, Any]:
    """Probe ``mpc``'s own episodes: label vs action played, fresh plan length vs the flown plan's rest."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False)
    steps = round(horizon / mpc.dt)
    gaps, lengths, probes = [], [], []
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        mpc_i = MPCController.from_env(env, robust=False)
        start = np.array([True])
        for k in range(steps):
            action, _ = mpc_i.predict(obs, episode_start=start)
            start[:] = False
            assert mpc_i.plan is not None
            flown = float(mpc_i.plan[1].sum())  # the rest of the plan once this period is flown
            if flown > 0 and k % PROBE_EVERY == 0:
                gaps.append(abs(float(mpc.label(obs[None])[0, 0]) - float(action[0])))
                state, goal2 = goal_frame(obs[None])
                _, d = mpc._fresh(state, goal2)
                fresh = float(d.sum())
                if fresh > 0:
                    lengths.append(fresh - (flown + mpc.dt))
                probes.append(obs)
            obs, _, _, _, _ = env.step(action)
    gap = np.array(gaps)
    excess = np.array(lengths)
    return {
        "probes": len(gap),
        "differ": int((gap > DIFFERS).sum()),
        "plan_excess_median": float(np.median(np.abs(excess))) if len(excess) else None,
        "plan_excess_p90": float(np.quantile(np.abs(excess), 0.9)) if len(excess) else None,
        "observations": np.array(probes),
    }


def closed_loop(mpc: MPCController, episodes: int, seed: int, horizon: float) -> dict[str, Any]:
    """Fly the stateless label as a policy on ``episodes`` random-goal episodes."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False)
    steps = round(horizon / mpc.dt)
    hold = round(5.0 / mpc.dt)
    settled, closest = 0, []
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        worst = np.empty(steps)
        for k in range(steps):
            obs, _, terminated, _, info = env.step(mpc.label(obs[None])[0])
            worst[k] = np.abs(info["errors"]).max()
            if terminated:  # the velocity limit
                worst[k + 1 :] = np.inf
                break
        settled += int(worst[-hold:].max() < 0.05)
        closest.append(float(worst.min()))
    return {"episodes": episodes, "settled_005": settled, "closest_median": float(np.median(closest))}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.bench_labeller",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--episodes", type=int, default=20, help="episodes of each measurement")
    parser.add_argument("--seed", type=int, default=7000, help="seed of the first episode")
    parser.add_argument("--horizon", type=float, default=20.0, help="episode length [s]")
    parser.add_argument("--batch", type=int, default=256, help="observations labelled in one call")
    parser.add_argument("--out", type=Path, default=None, help="write the report here (Markdown)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.batch < 1 or not (0 < args.horizon <= 600):
        parser.error("--episodes and --batch must be >= 1 and --horizon in (0, 600] s")
    env = gym.make("Underactuated2R-v0")
    mpc = MPCController.from_env(env, robust=False)
    arcs = ArcExpert.from_env(env, robust=False)
    t0 = time.perf_counter()
    probe = consistency(mpc, args.episodes, args.seed, args.horizon)
    obs = np.resize(probe["observations"], (max(args.batch, 40), 10))
    rate = labels_per_second(mpc, obs, args.batch)
    peer = labels_per_second(arcs, obs[:8], 8)
    loop = closed_loop(mpc, args.episodes, args.seed, args.horizon)
    wall = time.perf_counter() - t0
    command = "python -m benchmarks.bench_labeller " + shlex.join(sys.argv[1:] if argv is None else argv)
    lines = [
        "# The planner as a stateless labeller",
        "",
        f"`{command}` on {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}; "
        f"{wall:.0f} s. Random goals from seed {args.seed}.",
        "",
        "| labeller | labels/s one at a time | labels/s in a batch |",
        "|---|---:|---:|",
        f"| `mpc`'s compiled planner | {rate[0]:.0f} | {rate[1]:.0f} (batches of {args.batch}) |",
        f"| `arcs` (numpy planner) | {peer[0]:.1f} | {peer[1]:.1f} (batches of 8) |",
        "",
        f"Consistency along `mpc`'s own episodes ({args.episodes} episodes, every {PROBE_EVERY}th state of a "
        f"flown maneuver, {probe['probes']} probes): the fresh label differs from the action played by more "
        f"than {DIFFERS} in **{probe['differ']} of {probe['probes']}**; the fresh plan's length differs from "
        f"the flown plan's rest by {probe['plan_excess_median']:.2f} s (median; p90 "
        f"{probe['plan_excess_p90']:.2f} s).",
        "",
        f"Closed loop (the label flown as a policy, {args.horizon:g} s): **{loop['settled_005']} of "
        f"{loop['episodes']}** episodes settle at 0.05; median closest approach {loop['closest_median']:.2f} "
        "(largest of the four errors, rad and rad/s).",
        "",
    ]
    return emit(lines, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
