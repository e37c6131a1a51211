"""Behaviour cloning and DAgger on stable-baselines3 policies.

    python -m training.imitation.bc --dataset datasets/underactuated2r/optimal-v0 --out agents/bc/optimal/seed-0 \\
        [--seed 0] [--epochs 30] [--batch-size 512] [--learning-rate 1e-3] [--net 256 256] [--wrapper goal-relative]

The learner is the actor of an SB3 ``PPO`` ``MlpPolicy`` (a Gaussian whose mean is the MLP), trained by
maximum likelihood on the expert's (observation, action) pairs, so the result is an ordinary SB3 model:
``training.harness.evaluate --policy ppo:OUT/model.zip`` loads it like any trained agent, and ``PPO.load`` can
fine-tune it. ``OUT/config.yaml`` records the dataset, the wrapper and the command, as ``training.rl.train``
does. The ``imitation`` library would do this, but it pins ``gymnasium~=0.29`` and
``stable-baselines3~=2.2``; what is needed here is small, so it is written here.

:func:`dagger` is DAgger (Ross et al. 2011): roll out the current learner, have the expert label the
states it visits, add them to the data and clone again. The expert is any ``label(observations) ->
actions`` function that depends on the observation alone (no plan made earlier): see the function.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml
from numpy.typing import NDArray

import underactuated_env
from training.common import cli, progress
from training.harness.registry import make_policy, model_based
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = ["WRAPPERS", "BCConfig", "behaviour_clone", "dagger", "main", "make_learner", "stateless_expert"]

WRAPPERS = {"none": None, "goal-relative": "underactuated_env.wrappers.GoalRelativeObservation"}
"""What the learner sees: the env's observation, or :class:`~underactuated_env.wrappers.GoalRelativeObservation`."""


@dataclass(frozen=True)
class BCConfig:
    """A behaviour-cloning run (saved as ``config.yaml`` beside the model)."""

    dataset: str
    out: str
    env_id: str = "Underactuated2R-v0"
    seed: int = 0
    epochs: int = 30
    batch_size: int = 512
    learning_rate: float = 1e-3
    net: tuple[int, ...] = (256, 256)
    wrapper: str = "goal-relative"
    log_std_init: float = -2.0
    validation_fraction: float = 0.1
    """Episodes held out (by episode, not by step) to report the validation loss."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    expert: str | None = None
    """DAgger's labeller (a spec of :func:`stateless_expert`); None: behaviour cloning only."""
    dagger_rounds: int = 0
    dagger_episodes: int = 10
    """Learner episodes rolled out (and labelled) per DAgger round."""
    dagger_horizon: float = 30.0
    """Length of those episodes [s]."""


def _wrapper_class(name: str) -> Any:
    from underactuated_env.wrappers import load_wrapper

    path = WRAPPERS[name]
    return None if path is None else load_wrapper(path)


def make_learner(cfg: BCConfig) -> Any:
    """An untrained SB3 PPO model for ``cfg``'s env (behind its wrapper) and network, seeded."""
    from stable_baselines3 import PPO

    env: gym.Env[Any, Any] = gym.make(cfg.env_id, **cfg.env_kwargs)
    wrapper = _wrapper_class(cfg.wrapper)
    if wrapper is not None:
        env = wrapper(env)
    policy_kwargs = {"net_arch": {"pi": list(cfg.net), "vf": list(cfg.net)}, "log_std_init": cfg.log_std_init}
    return PPO("MlpPolicy", env, policy_kwargs=policy_kwargs, seed=cfg.seed, device="cpu", verbose=0)


def learner_observations(cfg: BCConfig, observations: NDArray[np.float32]) -> NDArray[np.float32]:
    """The env's observations ``(M, 10)`` as the learner sees them (through the wrapper)."""
    wrapper = _wrapper_class(cfg.wrapper)
    if wrapper is None:
        return np.asarray(observations, dtype=np.float32)
    env = gym.make(cfg.env_id, **cfg.env_kwargs)
    try:
        return np.asarray(wrapper.transform(observations, env), dtype=np.float32)
    finally:
        env.close()


def behaviour_clone(
    model: Any,
    observations: NDArray[np.float32],
    actions: NDArray[np.float32],
    epochs: int,
    batch_size: int,
    learning_rate: float,
    seed: int,
    validation: tuple[NDArray[np.float32], NDArray[np.float32]] | None = None,
    log: Callable[[str], None] | None = None,
    progress_bar: bool = False,
) -> list[dict[str, float]]:
    """Fit ``model.policy`` (an SB3 actor-critic) to ``actions (M, 1)`` at ``observations (M, d)``.

    Minimizes the negative log-likelihood of the expert's actions under the policy's Gaussian (mean and
    log-std), with Adam, over ``epochs`` shuffled passes. Returns one record per epoch: the training
    loss, the mean squared error of the deterministic action (clipped to [-1, 1]) and, with ``validation``,
    the same on it.
    """
    import torch

    policy = model.policy
    gen = torch.Generator().manual_seed(seed)
    obs_t = torch.as_tensor(observations, dtype=torch.float32)
    act_t = torch.as_tensor(actions, dtype=torch.float32).reshape(len(actions), -1)
    params = [p for name, p in policy.named_parameters() if not name.startswith(("value_net", "mlp_extractor.value"))]
    opt = torch.optim.Adam(params, lr=learning_rate)
    history = []

    def mse(o: Any, a: Any) -> float:
        with torch.no_grad():
            mean = policy.get_distribution(o).distribution.mean
            return float(((mean.clamp(-1, 1) - a) ** 2).mean())

    policy.set_training_mode(True)
    with progress.bar("behaviour cloning", epochs, progress_bar, unit="epoch") as advance:
        for epoch in range(epochs):
            order = torch.randperm(len(obs_t), generator=gen)
            total = 0.0
            for k in range(0, len(order), batch_size):
                idx = order[k : k + batch_size]
                _, log_prob, _ = policy.evaluate_actions(obs_t[idx], act_t[idx])
                loss = -log_prob.mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
                total += float(loss.detach()) * len(idx)
            record = {"epoch": float(epoch + 1), "loss": total / len(order), "mse": mse(obs_t, act_t)}
            if validation is not None:
                vo = torch.as_tensor(validation[0], dtype=torch.float32)
                va = torch.as_tensor(validation[1], dtype=torch.float32).reshape(len(vo), -1)
                record["val_mse"] = mse(vo, va)
            history.append(record)
            advance(1, 0)
            if log is not None:
                log("  ".join(f"{k} {v:.4g}" for k, v in record.items()))
    policy.set_training_mode(False)
    return history


def dagger(
    model: Any,
    env: gym.Env[Any, Any],
    label: Callable[[NDArray[np.float32]], NDArray[np.float32]],
    observations: NDArray[np.float32],
    actions: NDArray[np.float32],
    rounds: int,
    episodes_per_round: int,
    seed: int,
    transform: Callable[[NDArray[np.float32]], NDArray[np.float32]] = lambda o: o,
    beta: float = 0.0,
    after_round: Callable[[], None] | None = None,
    **bc: Any,
) -> tuple[NDArray[np.float32], NDArray[np.float32], list[int]]:
    """DAgger: ``rounds`` times, roll out ``episodes_per_round`` episodes of ``env`` (seeds from ``seed``),
    acting with the expert with probability ``beta`` and with the learner otherwise, label every visited
    observation with ``label`` and clone ``model`` on everything so far (``bc``: :func:`behaviour_clone`'s
    ``epochs, batch_size, learning_rate``).

    ``observations``/``actions`` are the env's observations and the expert's actions to start from (a
    dataset); ``transform`` maps the env's observations to the learner's. ``label`` must answer from
    the observation alone, in batches. Returns the grown data and its size after each round.
    """
    obs_all, act_all = np.asarray(observations, np.float32), np.asarray(actions, np.float32).reshape(-1, 1)
    rng = np.random.default_rng(seed)
    sizes = []
    for r in range(rounds):
        visited = []
        for e in range(episodes_per_round):
            obs, _ = env.reset(seed=seed + r * episodes_per_round + e)
            done = False
            while not done:
                visited.append(obs)
                if rng.random() < beta:
                    action = label(np.asarray(obs, np.float32)[None])[0]
                else:
                    action, _ = model.predict(transform(np.asarray(obs, np.float32)[None])[0], deterministic=True)
                obs, _, terminated, truncated, _ = env.step(np.asarray(action, np.float32).reshape(1))
                done = bool(terminated or truncated)
        new_obs = np.asarray(visited, dtype=np.float32)
        obs_all = np.concatenate([obs_all, new_obs])
        act_all = np.concatenate([act_all, np.asarray(label(new_obs), np.float32).reshape(-1, 1)])
        sizes.append(len(obs_all))
        behaviour_clone(model, transform(obs_all), act_all, seed=seed + r, **bc)
        if after_round is not None:
            after_round()
    return obs_all, act_all, sizes


LABEL_CHUNK = 256
"""Rows a stateless expert labels per call (its per-row records grow with the batch)."""


def stateless_expert(spec: str, env: gym.Env[Any, Any]) -> Callable[[NDArray[np.float32]], NDArray[np.float32]]:
    """``label(observations (n, 10)) -> actions (n, 1)``: what expert ``spec`` does first from each state.

    Every call starts the expert afresh on every row (``episode_start`` all True: no plan or filter
    state from an earlier call survives), so the label is a function of the observation alone -- what
    DAgger needs. The stateful policy differs: it keeps flying the cycle or maneuver it planned from
    where the episode began, and a state met mid-cycle gets that plan's action, not a new plan's first
    one. For ``optimal`` each label is a minimum-time solve (seconds); for ``reference`` a plan (~ms).
    """
    policy = make_policy(spec, env)

    def label(observations: NDArray[np.float32]) -> NDArray[np.float32]:
        obs = np.asarray(observations, dtype=np.float32).reshape(-1, 10)
        out = np.empty((len(obs), 1), dtype=np.float32)
        for i in range(0, len(obs), LABEL_CHUNK):  # the batched policies keep a record per row
            rows = obs[i : i + LABEL_CHUNK]
            actions, _ = policy.predict(rows, episode_start=np.ones(len(rows), dtype=bool), deterministic=True)
            out[i : i + len(rows)] = np.asarray(actions, dtype=np.float32).reshape(-1, 1)
        return out

    return label


def split_episodes(episode: NDArray[np.int64], fraction: float, seed: int) -> NDArray[np.bool_]:
    """A mask of the transitions whose episode is held out (``fraction`` of the episodes, at least one
    when there are two or more; none with one episode)."""
    ids = np.unique(episode)
    n_val = 0 if len(ids) < 2 else max(1, round(fraction * len(ids)))
    held = np.random.default_rng(seed).choice(ids, size=n_val, replace=False)
    return np.isin(episode, held)


DAGGER_SEED_OFFSET = 500_000
"""DAgger's learner episodes reset with seeds from ``seed + DAGGER_SEED_OFFSET`` (not the leaderboard's)."""


def _transform(cfg: BCConfig, env: gym.Env[Any, Any]) -> Callable[[NDArray[np.float32]], NDArray[np.float32]]:
    """What the learner sees of ``env``'s observations (its wrapper's transform, built once)."""
    wrapper = _wrapper_class(cfg.wrapper)
    if wrapper is None:
        return lambda o: np.asarray(o, dtype=np.float32)
    return lambda o: np.asarray(wrapper.transform(o, env), dtype=np.float32)


def _steps(cfg: BCConfig) -> int:
    dt = float(cfg.env_kwargs.get("dt", 0.025))
    return max(1, round(cfg.dagger_horizon / dt))


def run(
    cfg: BCConfig, command: str = "", log: Callable[[str], None] | None = print, progress_bar: bool = False
) -> Path:
    """Clone the dataset ``cfg.dataset`` into ``cfg.out``: ``model.zip``, ``config.yaml`` and ``history.yaml``."""
    from training.imitation.collect import load_demonstrations

    demos = load_demonstrations(Path(cfg.dataset))
    held = split_episodes(demos.episode, cfg.validation_fraction, cfg.seed)
    obs = learner_observations(cfg, demos.observations)
    model = make_learner(cfg)
    validation = (obs[held], demos.actions[held]) if held.any() else None
    history = behaviour_clone(
        model,
        obs[~held],
        demos.actions[~held],
        epochs=cfg.epochs,
        batch_size=cfg.batch_size,
        learning_rate=cfg.learning_rate,
        seed=cfg.seed,
        validation=validation,
        log=log,
        progress_bar=progress_bar,
    )
    sizes: list[int] = []
    if cfg.dagger_rounds:
        assert cfg.expert is not None
        env = gym.make(cfg.env_id, max_episode_steps=_steps(cfg), **cfg.env_kwargs)
        with progress.bar("DAgger", cfg.dagger_rounds, progress_bar, unit="round") as advance:
            _, _, sizes = dagger(
                model,
                env,
                stateless_expert(cfg.expert, env),
                demos.observations[~held],
                demos.actions[~held],
                rounds=cfg.dagger_rounds,
                episodes_per_round=cfg.dagger_episodes,
                seed=cfg.seed + DAGGER_SEED_OFFSET,
                transform=_transform(cfg, env),
                epochs=cfg.epochs,
                batch_size=cfg.batch_size,
                learning_rate=cfg.learning_rate,
                after_round=lambda: advance(1, 0),
            )
        if log is not None:
            log(f"DAgger: {sizes} transitions after each round")
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    with atomic_path(out / "model.zip") as tmp:
        model.save(str(tmp))
    config = asdict(cfg) | {
        "algo": "ppo",
        "method": "DAgger" if cfg.dagger_rounds else "behaviour cloning",
        "dagger_sizes": sizes,
        "normalize": False,
        "env_wrapper": WRAPPERS[cfg.wrapper],
        "net": list(cfg.net),
        "transitions": int((~held).sum()),
        "command": command,
    }
    atomic_write_text(out / "config.yaml", yaml.safe_dump(config, sort_keys=False))
    atomic_write_text(out / "history.yaml", yaml.safe_dump(history, sort_keys=False))
    return out / "model.zip"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.imitation.bc",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.imitation.bc --dataset datasets/underactuated2r/reference-v0"
        " --out agents/bc/reference/seed-0 --epochs 10",
    )
    parser.add_argument(
        "--dataset", type=Path, required=True, help="a Minari dataset folder (training.imitation.collect)"
    )
    parser.add_argument("--out", type=Path, required=True, help="run folder (model.zip, config.yaml, history.yaml)")
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the env the model is built for")
    parser.add_argument("--seed", type=int, default=0, help="network initialization, shuffling and held-out split")
    parser.add_argument("--epochs", type=int, default=30, help="passes over the data")
    parser.add_argument("--batch-size", type=int, default=512, help="transitions per gradient step")
    parser.add_argument("--learning-rate", type=float, default=1e-3, help="Adam's step size")
    parser.add_argument("--net", type=int, nargs="+", default=[256, 256], help="hidden layer widths")
    parser.add_argument("--wrapper", choices=sorted(WRAPPERS), default="goal-relative", help="what the learner sees")
    parser.add_argument("--log-std-init", type=float, default=-2.0, help="initial log-std of the Gaussian policy")
    parser.add_argument(
        "--dagger-rounds", type=int, default=0, help="DAgger rounds after cloning (needs --expert); 0: none"
    )
    parser.add_argument(
        "--expert",
        default=None,
        help="DAgger's labeller: reference, paper, optimal or arcs, asked afresh at every state",
    )
    parser.add_argument("--dagger-episodes", type=int, default=10, help="learner episodes labelled per round")
    parser.add_argument("--dagger-horizon", type=float, default=30.0, help="their length [s]")
    progress.add_flag(parser)
    args = parser.parse_args(argv)
    try:
        cli.seed("--seed", args.seed)
        cli.count("--epochs", args.epochs, 100_000)
        cli.count("--batch-size", args.batch_size, 10**7)
        cli.positive("--learning-rate", args.learning_rate)
        for width in args.net:
            cli.count("--net", width, 65_536)
        if args.env_id not in underactuated_env.ENV_IDS:
            raise ValueError(f"--env-id must be one of {', '.join(underactuated_env.ENV_IDS)}, got {args.env_id!r}")
        if not (args.dataset / "data").is_dir():
            raise ValueError(f"--dataset {args.dataset} is not a Minari dataset folder (no data/ inside)")
        cli.writable_folder("--out", args.out)
        if args.dagger_rounds < 0 or args.dagger_rounds > 1000:
            raise ValueError(f"--dagger-rounds must be an int in [0, 1000], got {args.dagger_rounds}")
        if args.dagger_rounds and args.expert not in model_based():
            raise ValueError(f"--dagger-rounds needs --expert reference, paper, optimal or arcs, got {args.expert!r}")
        cli.count("--dagger-episodes", args.dagger_episodes, 100_000)
        cli.positive("--dagger-horizon", args.dagger_horizon)
        cfg = BCConfig(
            dataset=str(args.dataset),
            out=str(args.out),
            env_id=args.env_id,
            seed=args.seed,
            epochs=args.epochs,
            batch_size=args.batch_size,
            learning_rate=args.learning_rate,
            net=tuple(args.net),
            wrapper=args.wrapper,
            log_std_init=args.log_std_init,
            expert=args.expert,
            dagger_rounds=args.dagger_rounds,
            dagger_episodes=args.dagger_episodes,
            dagger_horizon=args.dagger_horizon,
        )
        t0 = time.perf_counter()
        command = "python -m training.imitation.bc " + shlex.join(sys.argv[1:] if argv is None else argv)
        path = run(cfg, command=command, progress_bar=progress.on_terminal(not args.no_progress_bar))
    except (ValueError, FileNotFoundError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {path} in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
