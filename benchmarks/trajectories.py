"""Trajectories of the model-based policies under each declared disturbance, to compare two revisions bit for bit.

    python -m benchmarks.trajectories --out /tmp/new.json
    git worktree add /tmp/old REV && cp underactuated_env/_integrator*.so /tmp/old/underactuated_env/
    (cd /tmp && PYTHONPATH=/tmp/old python "$OLDPWD/benchmarks/trajectories.py" --out /tmp/old.json)
    python -m benchmarks.trajectories --compare /tmp/new.json /tmp/old.json

Each case is a policy (built as the harness builds it) on three seeded episodes of ``Underactuated2R-v0`` with one
disturbance declared; the file holds every state of every episode. Before the harness's registry existed the
policies were built by ``training.policies.load_policy``, which this script uses where it exists.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

CASES: tuple[dict[str, Any], ...] = (
    {},
    {"observation_delay": 2},
    {"action_delay": 1},
    {"observation_noise": 1e-3},
    {"actuator_noise": 0.3},
    {"plant_K_range": [0.3, 0.7]},
    {"elbow_friction": 0.03},
)


def trajectories(policies: list[str], steps: int) -> dict[str, list[float]]:
    """``{"policy|case": all states of its three episodes, flattened}``."""
    import gymnasium as gym
    import numpy as np

    import underactuated_env  # noqa: F401
    from underactuated_env.evaluation import rollout_batch

    try:  # revisions before the registry (tried first: an editable install may lend them its new modules)
        from training.policies import load_policy as load
    except ImportError:
        from training.harness.registry import make_policy as load

    out = {}
    for spec in policies:
        for kwargs in CASES:
            envs = [
                gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=steps, **kwargs)
                for _ in range(3)
            ]
            trajs = rollout_batch(envs, load(spec, envs[0], seed=0), [5, 6, 7])
            out[f"{spec}|{json.dumps(kwargs)}"] = np.concatenate([t.states.ravel() for t in trajs]).tolist()
    return out


def main() -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.trajectories", description=__doc__)
    parser.add_argument("--out", type=Path, help="write the trajectories of this checkout here")
    parser.add_argument("--policies", nargs="+", default=["reference", "paper", "arcs"])
    parser.add_argument("--steps", type=int, default=800)
    parser.add_argument("--compare", nargs=2, type=Path, metavar=("A", "B"), help="compare two files, case by case")
    args = parser.parse_args()
    if args.compare:
        a, b = (json.loads(p.read_text()) for p in args.compare)
        same = [key for key in a if a[key] == b.get(key)]
        for key in a:
            print(f"{'identical' if key in same else 'DIFFERENT'}  {key}")
        print(f"{len(same)} of {len(a)} cases bit-identical")
        return 0 if len(same) == len(a) == len(b) else 1
    if args.out is None:
        parser.error("give --out or --compare")
    args.out.write_text(json.dumps(trajectories(args.policies, args.steps)))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
