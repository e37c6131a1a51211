"""Compute per control period of the real-time controller (``--policy mpc``), beside ``arcs`` (numpy).

    python -m benchmarks.bench_mpc [--episodes 10] [--seed 90000] [--horizon 30] [--peer-episodes 2]
                                   [--out results/performance/bench_mpc.md]

Every ``predict`` call is timed (``time.perf_counter``), the first of each episode included (it plans from
scratch), on ``gym.make("Underactuated2R-v0")`` with each disturbance the robustness benchmark sweeps (at a
middle level), the controller behind the layers its ``from_env`` gives it for what the env declares. The
figure to hold against the control period (25 ms) is the p99 over every step of every episode; the table
also gives the median, the largest call, the first calls' median and how many calls took longer than a
period. ``arcs`` (the same scheme on the numpy planner) runs the same episodes, fewer of them, as the peer.
The controller's compiled code is loaded (or compiled) before the clock starts, as on a robot.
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
from training.harness.registry import make_policy

CONDITIONS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("nominal", {}),
    ("model_mismatch 0.2", {"plant_K_range": [0.4, 0.6]}),
    ("actuator_noise 0.3", {"actuator_noise": 0.3}),
    ("observation_noise 1e-3", {"observation_noise": 1e-3}),
    ("observation_delay 2", {"observation_delay": 2}),
    ("action_delay 2", {"action_delay": 2}),
    ("impulse 0.3", {"impulse_count": 1, "impulse_magnitude": 0.3, "impulse_window": [5.0, 20.0]}),
    ("elbow_friction 0.03", {"elbow_friction": 0.03}),
)


def step_times(spec: str, kwargs: dict[str, Any], episodes: int, seed: int, horizon: float) -> tuple[Any, Any]:
    """Seconds per ``predict`` call ``(episodes * steps,)`` and of each episode's first call ``(episodes,)``."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, **kwargs)
    base: Any = env.unwrapped
    steps = round(horizon / base.dt)
    times: list[float] = []
    first: list[float] = []
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        policy = make_policy(spec, env)
        start = np.array([True])
        for k in range(steps):
            t0 = time.perf_counter()
            action, _ = policy.predict(obs, episode_start=start)
            elapsed = time.perf_counter() - t0
            times.append(elapsed)
            if k == 0:
                first.append(elapsed)
            start = np.array([False])
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
    return np.array(times), np.array(first)


def _row(name: str, spec: str, times: Any, first: Any, dt: float) -> str:
    ms = times * 1e3
    return (
        f"| {name} | `{spec}` | {len(ms)} | {np.median(ms):.2f} | {np.percentile(ms, 99):.2f} | {ms.max():.1f} | "
        f"{np.median(first) * 1e3:.1f} | {int((times > dt).sum())} |"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=10, help="episodes per condition for mpc")
    parser.add_argument("--peer-episodes", type=int, default=2, help="episodes per condition for arcs (0: none)")
    parser.add_argument("--seed", type=int, default=90_000)
    parser.add_argument("--horizon", type=float, default=30.0, help="episode length [s]")
    parser.add_argument("--conditions", nargs="*", default=None, help="a subset of the condition names' first words")
    parser.add_argument("--out", type=Path, default=None, help="also write the report here (markdown)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.peer_episodes < 0 or not args.horizon > 0:
        parser.error("--episodes must be >= 1, --peer-episodes >= 0 and --horizon > 0")
    conditions = [c for c in CONDITIONS if args.conditions is None or c[0].split()[0] in args.conditions]
    if not conditions:
        parser.error(f"--conditions: none of {[c[0].split()[0] for c in CONDITIONS]}")
    from controllers.mpc import kernel

    kernel.warm_up()
    dt = 0.025
    lines = [
        "# Compute per control period of the real-time controller",
        "",
        f"Made by `python -m benchmarks.bench_mpc {shlex.join(sys.argv[1:] if argv is None else argv)}` on "
        f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}. Every `predict` call "
        f"timed, each episode's first included; {args.horizon:.0f} s episodes from seed {args.seed}, behind the "
        "layers `from_env` gives for the disturbance. The control period is 25 ms.",
        "",
        "| condition | policy | calls | median ms | p99 ms | max ms | first call ms (median) | calls > 25 ms |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    all_times = []
    for name, kwargs in conditions:
        times, first = step_times("mpc", kwargs, args.episodes, args.seed, args.horizon)
        all_times.append(times)
        lines.append(_row(name, "mpc", times, first, dt))
        if args.peer_episodes:
            peer, peer_first = step_times("arcs", kwargs, args.peer_episodes, args.seed, args.horizon)
            lines.append(_row(name, "arcs", peer, peer_first, dt))
        print(lines[-1] if not args.peer_episodes else "\n".join(lines[-2:]), flush=True)
    every = np.concatenate(all_times)
    lines += [
        "",
        f"`mpc` over every condition: {len(every)} calls, p99 {np.percentile(every, 99) * 1e3:.2f} ms, "
        f"max {every.max() * 1e3:.1f} ms, {int((every > dt).sum())} calls above 25 ms.",
        "",
    ]
    return emit(lines, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
