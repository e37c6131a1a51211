"""Planning cost of the minimum-time controller: seconds per plan and per episode, by reason.

    python -m benchmarks.bench_optimal [--episodes 20] [--seed 3000] [--horizon 20] [--env-kwargs KEY=VALUE ...]

Runs :class:`controllers.optimal.OptimalController` on seeded episodes of ``Underactuated2R-v0``
(one env, one process) and prints the median and 90th percentile of the wall time of every plan
(first plan of an episode, replans on deviation, finishing maneuvers) and of the planning per
episode, with the machine it ran on.
"""

from __future__ import annotations

import argparse
import platform
import time

import gymnasium as gym
import numpy as np

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.optimal import OptimalController
from training.common.cli import parse_key_values


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.bench_optimal",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=3000, help="episode i resets with seed + i")
    parser.add_argument("--horizon", type=float, default=20.0, help="episode length [s]")
    parser.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE")
    args = parser.parse_args()
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, **parse_key_values(args.env_kwargs))
    ctrl = OptimalController.from_env(env)
    steps = round(args.horizon / env.unwrapped.dt)  # type: ignore[attr-defined]
    by_reason: dict[str, list[float]] = {}
    per_episode = []
    t0 = time.perf_counter()
    for i in range(args.episodes):
        obs, _ = env.reset(seed=args.seed + i)
        ctrl.reset()
        for _ in range(steps):
            obs, *_ = env.step(ctrl.predict(obs)[0])
        for plan in ctrl.plans:
            by_reason.setdefault(plan.reason, []).append(plan.seconds)
        per_episode.append(sum(p.seconds for p in ctrl.plans))
    print(f"machine: {platform.processor() or platform.machine()}, {platform.python_version()}")
    print(f"{args.episodes} episodes of {args.horizon:.0f} s in {time.perf_counter() - t0:.0f} s\n")
    print("| plans | count | median s | p90 s |")
    print("|---|---:|---:|---:|")
    for reason, secs in sorted(by_reason.items()):
        print(f"| {reason} | {len(secs)} | {np.median(secs):.2f} | {np.percentile(secs, 90):.2f} |")
    print(f"| per episode | {len(per_episode)} | {np.median(per_episode):.2f} | {np.percentile(per_episode, 90):.2f} |")


if __name__ == "__main__":
    main()
