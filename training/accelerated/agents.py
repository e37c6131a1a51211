"""rejax's PPO and SAC on the JAX functional env, each seed's whole training under one ``jit`` (``vmap`` over seeds).

    python -m training.accelerated.agents --algo ppo --seeds 0 1 2 --total-timesteps 10000000 \\
        --out agents/jaxppo/random-goals

The env is :class:`underactuated_env.gymnax_env.Underactuated2RGymnax` (``Underactuated2R-v0``'s task, 60 s
episodes); the agent rejax's actor-critic with ``tanh`` hidden layers of ``--hidden`` units (PPO: a Gaussian
policy; SAC: a tanh-squashed Gaussian and twin critics). Rollouts and updates (SAC: and its replay buffer) are
one compiled program, the same on a CPU or a GPU. rejax evaluates the policy only
at the end (``eval_freq`` = the whole run): the harness does the evaluation that counts.

Writes ``--out/seed-<k>/model.npz`` per seed: the actor's deterministic policy (PPO: its mean action, clipped;
SAC: the tanh of its mean) as an MLP file of :mod:`training.accelerated.mlp` (``jaxppo:PATH`` / ``jaxsac:PATH``
in the harness), with ``meta`` (the command, the hyperparameters, env steps, wall time; also ``meta.json``).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from training.accelerated.mlp import save
from training.accelerated.options import add_env_params, checked_env_params
from training.common import cli
from underactuated_env.io import atomic_write_text

__all__ = ["actor_to_mlp", "main", "train"]


ALGOS = {"ppo": "clip", "sac": "tanh"}
"""rejax algorithm -> how its actor's mean becomes the deterministic action (``training.accelerated.mlp.OUTPUTS``)."""


def actor_to_mlp(actor_params: Any) -> dict[str, np.ndarray]:
    """The ``W{k}``, ``b{k}`` of a rejax Gaussian or squashed-Gaussian policy's parameters (hidden ``Dense_k``
    under ``features``, then ``action_mean``); ``obs_scale`` ones (rejax sees the raw observation)."""
    p = actor_params["params"]
    hidden = p["features"]
    out: dict[str, np.ndarray] = {"obs_scale": np.ones(10, np.float32)}
    k = 0
    while f"Dense_{k}" in hidden:
        out[f"W{k}"] = np.asarray(hidden[f"Dense_{k}"]["kernel"], np.float32)
        out[f"b{k}"] = np.asarray(hidden[f"Dense_{k}"]["bias"], np.float32)
        k += 1
    out[f"W{k}"] = np.asarray(p["action_mean"]["kernel"], np.float32)
    out[f"b{k}"] = np.asarray(p["action_mean"]["bias"], np.float32)
    return out


def train(
    seeds: list[int],
    total_timesteps: int,
    hidden: tuple[int, ...],
    num_envs: int = 64,
    algo: str = "ppo",
    env_params: dict[str, Any] | None = None,
    **hyper: Any,
) -> Any:
    """rejax's ``algo`` trained for ``total_timesteps`` per seed, seeds batched by ``vmap``:
    ``(algorithm, train states, seconds)`` (the seconds include the compile); ``env_params`` override the
    training task's :class:`~underactuated_env.functional.Params`."""
    import jax
    import rejax

    from underactuated_env.gymnax_env import Underactuated2RGymnax

    algorithm = {"ppo": rejax.PPO, "sac": rejax.SAC}[algo].create(
        env=Underactuated2RGymnax(**(env_params or {})),
        num_envs=num_envs,
        total_timesteps=total_timesteps,
        eval_freq=total_timesteps,
        skip_initial_evaluation=True,
        agent_kwargs={"activation": "tanh", "hidden_layer_sizes": hidden},
        **hyper,
    )
    run = jax.jit(jax.vmap(algorithm.train))
    keys = jax.vmap(jax.random.PRNGKey)(np.asarray(seeds))
    t0 = time.perf_counter()
    states, _ = run(keys)
    jax.block_until_ready(states)
    return algorithm, states, time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.accelerated.agents",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--algo", choices=sorted(ALGOS), default="ppo", help="rejax's algorithm")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2], help="trained together under vmap")
    parser.add_argument("--total-timesteps", type=int, default=10_000_000, help="env steps per seed")
    parser.add_argument("--hidden", type=int, nargs="+", default=[64, 64], help="hidden layer widths")
    parser.add_argument("--num-envs", type=int, default=64, help="parallel envs per seed")
    parser.add_argument("--num-steps", type=int, default=64, help="PPO: steps per env per rollout")
    parser.add_argument("--learning-rate", type=float, default=3e-4)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--normalize-rewards", action="store_true", help="rejax's running reward scaling")
    add_env_params(parser)
    parser.add_argument("--out", type=Path, required=True, help="folder for seed-<k>/model.npz")
    args = parser.parse_args(argv)
    try:
        for s in args.seeds:
            cli.seed("--seeds", s)
        if len(set(args.seeds)) != len(args.seeds):
            raise ValueError(f"--seeds must be distinct, got {args.seeds}")
        cli.count("--total-timesteps", args.total_timesteps, 10**12)
        cli.count("--num-envs", args.num_envs, 1_000_000)
        cli.count("--num-steps", args.num_steps, 1_000_000)
        for width in args.hidden:
            cli.count("--hidden", width, 65536)
        cli.positive("--learning-rate", args.learning_rate)
        if not 0 < args.gamma <= 1:
            raise ValueError(f"--gamma must be in (0, 1], got {args.gamma}")
        cli.writable_folder("--out", args.out)
        env_params = checked_env_params(args.env_params, "rejax", "training.accelerated.agents")
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    import jax

    command = "python -m training.accelerated.agents " + shlex.join(sys.argv[1:] if argv is None else argv)
    hyper: dict[str, Any] = {"learning_rate": args.learning_rate, "gamma": args.gamma}
    if args.algo == "ppo":
        hyper["num_steps"] = args.num_steps
    if args.normalize_rewards:
        hyper["normalize_rewards"] = True
    _, states, seconds = train(
        args.seeds, args.total_timesteps, tuple(args.hidden), args.num_envs, args.algo, env_params, **hyper
    )
    steps = args.total_timesteps * len(args.seeds)
    for i, seed in enumerate(args.seeds):
        actor = jax.tree.map(lambda x, i=i: x[i], states.actor_ts.params)
        meta = {
            "trainer": f"rejax {args.algo.upper()}",
            "output": ALGOS[args.algo],
            "command": command,
            "seed": seed,
            "hidden": args.hidden,
            "num_envs": args.num_envs,
            "env_params": env_params,
            **hyper,
            "env_steps": args.total_timesteps,
            "seconds": seconds,
            "seeds_trained_together": args.seeds,
        }
        save(args.out / f"seed-{seed}" / "model.npz", actor_to_mlp(actor), meta)
        atomic_write_text(args.out / f"seed-{seed}" / "meta.json", json.dumps(meta, indent=1) + "\n")
    print(
        f"{steps:.3g} env steps ({len(args.seeds)} seeds) in {seconds:.0f} s, compile included "
        f"({steps / seconds:.3g}/s); wrote {args.out}/seed-*/model.npz"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
