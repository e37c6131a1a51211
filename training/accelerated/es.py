"""Evolution strategies over the MLP policy, rollouts and updates under one ``jit`` (evosax's OpenAI-ES).

    python -m training.accelerated.es --seed 0 --generations 300 --out agents/es/random-goals/seed-0

Each generation draws ``--population`` perturbations of the policy's weights (antithetic pairs), runs every
one for ``--episodes`` episodes of ``--horizon`` seconds on the functional env (``Underactuated2R-v0``'s task:
random starts and goals, its reward, its termination), all members on the same starts, and moves the mean
along the centered-rank-weighted perturbations (Salimans et al. 2017) with Adam. The fitness is the episode
return of the env's own reward. No backward pass: the CPU's cost is the rollouts, batched over members and
episodes by ``vmap`` and over time by ``lax.scan``.

``--env-params`` change the training task's reward or termination (:class:`underactuated_env.functional.Params`);
with the defaults, a velocity-limit stop (-1000) costs less than 60 s of large errors, and ES finds that out.
The harness evaluates on the benchmark's task whatever was trained on.

Writes ``--out/model.npz`` (the mean policy, :mod:`training.accelerated.mlp`; ``es:PATH`` in the harness) with
``meta`` (the command, seed, generations, env steps simulated, wall time) and ``--out/history.json`` (per
generation: mean and best return of the population, the return of the mean policy's episodes, env steps, wall
time since the start).
Env steps count every step simulated, including those after an episode ended (masked, as ``vmap`` runs them).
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

from training.accelerated.mlp import forward, init_params, save
from training.accelerated.options import add_env_params, checked_env_params
from training.common import cli, progress
from underactuated_env.io import atomic_write_text

__all__ = ["episode_returns", "main", "train"]

SIZES = (10, 64, 64, 1)
"""The policy's layer widths (observation, two hidden layers, action)."""
OBS_SCALE = np.array([1, 1, 1, 1, 0.1, 0.1, 1, 1, 1, 1], np.float32)
"""Velocities enter divided by 10 (the default ``max_velocity``), the rest as they are."""


def episode_returns(func: Any, env_params: Any, policy: dict[str, Any], keys: Any, steps: int) -> Any:
    """The undiscounted return of one episode per key ``(E,)`` of ``policy`` on ``func``: ``steps`` steps, rewards
    after the episode ends (termination) masked."""
    import jax
    import jax.numpy as jnp

    def one(key: Any) -> Any:
        def body(carry: Any, _: Any) -> tuple[Any, None]:
            s, done, total = carry
            action = forward(policy, func.observation(s, None, env_params), jnp)
            nxt = func.transition(s, action, None, env_params)
            reward, terminated, _ = func.outcome(action, nxt, env_params)
            return (nxt, done | terminated, total + jnp.where(done, 0.0, reward)), None

        start = (func.initial(key, env_params), jnp.asarray(False), jnp.zeros((), jnp.result_type(float)))
        (_, _, total), _ = jax.lax.scan(body, start, None, length=steps)
        return total

    return jax.vmap(one)(keys)


def train(
    seed: int,
    generations: int,
    population: int,
    episodes: int,
    horizon: float,
    sigma: float = 0.05,
    learning_rate: float = 0.01,
    log: Any = print,
    progress_bar: bool = False,
    env_params: dict[str, Any] | None = None,
) -> tuple[dict[str, Any], list[dict[str, float]], int]:
    """``(mean policy params, history, env steps simulated)`` of an OpenAI-ES run; ``env_params`` override the
    functional env's :class:`~underactuated_env.functional.Params` (e.g. the reward's weights) for training."""
    import jax
    import jax.numpy as jnp
    import optax
    from evosax.algorithms import Open_ES

    from underactuated_env.functional import Underactuated2RFunctional

    func = Underactuated2RFunctional(**(env_params or {}))
    task = func.get_default_params()
    steps = round(horizon / task.dt)
    start = {k: jnp.asarray(v) for k, v in init_params(SIZES, OBS_SCALE, seed).items()}
    frozen = start.pop("obs_scale")  # not searched
    es = Open_ES(
        population_size=population,
        solution=start,
        optimizer=optax.adam(learning_rate),
        std_schedule=optax.constant_schedule(sigma),
    )
    es_params = es.default_params
    key = jax.random.PRNGKey(seed)
    key, init_key = jax.random.split(key)
    state = es.init(init_key, start, es_params)

    def fitness(members: dict[str, Any], keys: Any) -> Any:
        def member(weights: dict[str, Any]) -> Any:
            return jnp.mean(episode_returns(func, task, {**weights, "obs_scale": frozen}, keys, steps))

        return jax.vmap(member)(members)

    @jax.jit
    def generation(state: Any, key: Any) -> tuple[Any, Any, Any]:
        ask_key, episode_key, tell_key = jax.random.split(key, 3)
        members, state = es.ask(ask_key, state, es_params)
        keys = jax.random.split(episode_key, episodes)
        returns = fitness(members, keys)
        state, _ = es.tell(tell_key, members, -returns, state, es_params)  # evosax minimizes
        mean_return = jnp.mean(episode_returns(func, task, {**es.get_mean(state), "obs_scale": frozen}, keys, steps))
        return state, returns, mean_return

    history = []
    per_generation = population * episodes * steps + episodes * steps
    started = time.perf_counter()
    with progress.bar("ES", generations, progress_bar, unit="gen") as advance:
        for g in range(generations):
            key, sub = jax.random.split(key)
            state, returns, mean_return = generation(state, sub)
            row = {
                "generation": g + 1,
                "population_mean_return": float(jnp.mean(returns)),
                "population_best_return": float(jnp.max(returns)),
                "mean_policy_return": float(mean_return),
                "env_steps": (g + 1) * per_generation,
                "seconds": time.perf_counter() - started,
            }
            history.append(row)
            advance(1, 0)
            if log is not None and (g % 25 == 0 or g == generations - 1):
                log(
                    f"gen {g + 1}: population mean {row['population_mean_return']:.1f}, best "
                    f"{row['population_best_return']:.1f}, mean policy {row['mean_policy_return']:.1f}"
                )
    weights = {k: np.asarray(v) for k, v in es.get_mean(state).items()}
    return {**weights, "obs_scale": np.asarray(frozen)}, history, generations * per_generation


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.accelerated.es",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--seed", type=int, default=0, help="the weights' start, the perturbations and the episodes")
    parser.add_argument("--generations", type=int, default=300)
    parser.add_argument("--population", type=int, default=512, help="members a generation (even: antithetic pairs)")
    parser.add_argument("--episodes", type=int, default=2, help="episodes each member runs a generation")
    parser.add_argument("--horizon", type=float, default=60.0, help="episode length [s]")
    parser.add_argument("--sigma", type=float, default=0.05, help="perturbation scale")
    parser.add_argument("--learning-rate", type=float, default=0.01, help="Adam's step on the mean")
    add_env_params(parser)
    parser.add_argument("--out", type=Path, required=True, help="run folder (model.npz, history.json)")
    progress.add_flag(parser)
    args = parser.parse_args(argv)
    try:
        cli.seed("--seed", args.seed)
        cli.count("--generations", args.generations, 1_000_000)
        cli.count("--population", args.population, 1_000_000)
        if args.population % 2:
            raise ValueError(f"--population must be even (antithetic pairs), got {args.population}")
        cli.count("--episodes", args.episodes, 10_000)
        cli.positive("--horizon", args.horizon)
        cli.positive("--sigma", args.sigma)
        cli.positive("--learning-rate", args.learning_rate)
        cli.writable_folder("--out", args.out)
        env_params = checked_env_params(args.env_params, "evosax", "training.accelerated.es")
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    command = "python -m training.accelerated.es " + shlex.join(sys.argv[1:] if argv is None else argv)
    t0 = time.perf_counter()
    params, history, env_steps = train(
        args.seed,
        args.generations,
        args.population,
        args.episodes,
        args.horizon,
        args.sigma,
        args.learning_rate,
        progress_bar=progress.on_terminal(not args.no_progress_bar),
        env_params=env_params,
    )
    seconds = time.perf_counter() - t0
    meta = {
        "trainer": "evosax Open_ES",
        "output": "tanh",
        "command": command,
        "seed": args.seed,
        "generations": args.generations,
        "population": args.population,
        "episodes": args.episodes,
        "horizon": args.horizon,
        "env_params": env_params,
        "env_steps": env_steps,
        "seconds": seconds,
        "sizes": list(SIZES),
    }
    save(args.out / "model.npz", params, meta)
    atomic_write_text(args.out / "history.json", json.dumps({"meta": meta, "history": history}, indent=1) + "\n")
    print(f"{env_steps:.3g} env steps in {seconds:.0f} s ({env_steps / seconds:.3g}/s); wrote {args.out / 'model.npz'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
