"""Is an expert's stateless label a function a learner can fit? Two labellings of the same states compared.

    python -m training.label_consistency --dataset datasets/underactuated2r/arcs-v0 --states 200 --seed 0

Draws ``--states`` transitions of a dataset (:mod:`training.collect`) and labels their observations
with :meth:`controllers.arc_expert.ArcExpert.label` (a fresh bang-bang solve from each state) under two
seeds of its random starts, then prints how often the two labels agree (within ``--within`` in
normalized action units) and how often each agrees with the action the stateful expert took there. A
learner that sees the state alone can only fit what is a function of the state: labels that change
with the solver's seed are not.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml

import underactuated_env
from training import cli

__all__ = ["agreement", "main"]


def agreement(dataset: Path, states: int, seed: int, seeds: tuple[int, int], within: float) -> dict[str, float]:
    """The figures printed by the command (see the module docstring)."""
    from controllers.arc_expert import ArcExpert
    from training.collect import load_demonstrations

    demos = load_demonstrations(dataset)
    rng = np.random.default_rng(seed)
    rows = rng.choice(len(demos.actions), size=min(states, len(demos.actions)), replace=False)
    obs, taken = demos.observations[rows], np.asarray(demos.actions[rows], dtype=np.float64).reshape(-1)
    env = gym.make(underactuated_env.ENV_IDS[0])
    t0 = time.perf_counter()
    first, second = (ArcExpert.from_env(env, seed=s).label(obs).reshape(-1).astype(np.float64) for s in seeds)
    seconds = time.perf_counter() - t0
    return {
        "states": len(rows),
        "labels_agree": float(np.mean(np.abs(first - second) < within)),
        "first_agrees_with_taken": float(np.mean(np.abs(first - taken) < within)),
        "second_agrees_with_taken": float(np.mean(np.abs(second - taken) < within)),
        "ms_per_label": 1e3 * seconds / (2 * len(rows)),
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.label_consistency",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--dataset", type=Path, required=True, help="a dataset folder of training.collect")
    parser.add_argument("--states", type=int, default=200, help="transitions drawn")
    parser.add_argument("--seed", type=int, default=0, help="which transitions")
    parser.add_argument("--expert-seeds", type=int, nargs=2, default=[0, 1], help="the two labellings' seeds")
    parser.add_argument("--within", type=float, default=0.1, help="agreement threshold (normalized actions)")
    args = parser.parse_args(argv)
    try:
        cli.count("--states", args.states, 10**6)
        cli.seed("--seed", args.seed)
        cli.positive("--within", args.within)
        for s in args.expert_seeds:
            cli.seed("--expert-seeds", s)
        if not (args.dataset / "data").is_dir():
            raise ValueError(f"--dataset {args.dataset} is not a dataset folder (no data/ inside)")
        figures = agreement(args.dataset, args.states, args.seed, tuple(args.expert_seeds), args.within)
    except (ValueError, FileNotFoundError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(yaml.safe_dump(figures, sort_keys=False), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
