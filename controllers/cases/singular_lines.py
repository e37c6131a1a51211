"""Goals exactly on the singular lines q2 = k pi/2, where the controller is not claimed to settle.

    python -m controllers.cases.singular_lines [--starts 4] [--seconds 200]

For each line (q2_goal = 0, pi/2, pi, -pi/2, with q1_goal = 0.5 rad) runs the reference
controller from ``--starts`` seeded random starts (angles in [-3, 3] rad, velocities in
[-0.5, 0.5] rad/s) and prints the settling time (1e-3 rad, rad/s; "-" if none), the largest final
error and the largest joint speed of each run.
"""

from __future__ import annotations

import argparse
import math

import gymnasium as gym
import numpy as np

import underactuated_env  # noqa: F401
from controllers.three_phase import ThreePhaseController
from underactuated_env.evaluation import rollout, settling_time


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m controllers.cases.singular_lines",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--starts", type=int, default=4)
    parser.add_argument("--seconds", type=float, default=200.0)
    args = parser.parse_args(argv)
    print("| q2_goal [rad] | start seed | settling time | max final |error| | max joint speed [rad/s] |")
    print("|---|---:|---:|---:|---:|")
    for q2_goal in (0.0, math.pi / 2, math.pi, -math.pi / 2):
        for seed in range(args.starts):
            env = gym.make(
                "Underactuated2R-v0", terminate_on_success=False, max_episode_steps=round(args.seconds / 0.025)
            )
            rng = np.random.default_rng(seed)
            start = [*rng.uniform(-3, 3, 2), *rng.uniform(-0.5, 0.5, 2)]
            traj = rollout(
                env,
                ThreePhaseController.from_env(env, robust=False),
                seed=seed,
                options={"goal": [0.5, q2_goal], "state": start},
            )
            t = settling_time(traj.times, traj.errors, 1e-3, 1e-3)
            print(
                f"| {q2_goal:+.4f} | {seed} | {'-' if t is None else f'{t:.1f} s'} | "
                f"{np.abs(traj.errors[-1]).max():.2e} | {np.abs(traj.states[:, 2:]).max():.2f} |"
            )
            env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
