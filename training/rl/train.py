"""Train a stable-baselines3 agent on an Underactuated2R env.

    python -m training.rl.train --algo ppo --env-id Underactuated2R-v0 --total-timesteps 1000000 \\
        --seed 0 --out agents/ppo/Underactuated2R-v0 [--n-envs 8] [--env-kwargs K=0.5 ...] \\
        [--hyperparams learning_rate=1e-4 ...]

Default hyperparameters come from ``training/rl/hyperparams/<algo>.yml`` (rl-baselines3-zoo's
format, one entry per env id); ``--hyperparams`` overrides them. Writes into ``--out``:
``model.zip``, ``config.yaml`` (the resolved configuration and the command),
``vecnormalize.pkl`` (when observations are normalized), TensorBoard logs in ``tb/``,
checkpoints in ``checkpoints/``, periodic evaluations (mean return and success rate) in
``eval/`` and, once the run has finished, ``training.json`` (env steps taken and wall time [s]).
``--vec-env subproc`` runs several envs in subprocesses (``SubprocVecEnv``); ``--vec-env native``
steps them all in one call of the native vector env (``Underactuated2R-v0``, no disturbances).
"""

from __future__ import annotations

import argparse
import json
import math
import shlex
import signal
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml
from stable_baselines3.common.callbacks import BaseCallback

import underactuated_env  # noqa: F401  (registers the envs)
from training.common import cli, progress
from training.common.cli import parse_key_values
from training.rl.algorithms import TRAINABLE, algorithm_class, saved_algorithm
from training.rl.config import TrainConfig
from training.rl.curriculum import GoalCurriculum, parse_curriculum
from training.rl.residual import parse_residual, start_as_expert
from training.rl.run_envs import training_envs
from underactuated_env.io import atomic_path, atomic_write_text
from underactuated_env.wrappers import load_wrapper

__all__ = ["ALGOS", "TrainConfig", "check_init_from", "load_defaults", "main", "start_from", "train"]

ALGOS = TRAINABLE
MAX_TIMESTEPS = 10**10
"""Most env steps (and largest step interval) a run takes."""
EVAL_SEED_OFFSET = 10_000
"""The evaluation env is seeded ``seed + EVAL_SEED_OFFSET``."""
HYPERPARAMS_DIR = Path(__file__).parent / "hyperparams"
_ZOO_KEYS = (
    "n_envs",
    "n_timesteps",
    "policy",
    "normalize",
    "env_kwargs",
    "env_wrapper",
    "noise_type",
    "noise_std",
    "goal_curriculum",
)


def load_defaults(algo: str, env_id: str) -> dict[str, Any]:
    """The zoo-format entry for ``env_id`` in ``hyperparams/<algo>.yml``."""
    path = HYPERPARAMS_DIR / f"{algo}.yml"
    with open(path) as f:
        table = yaml.safe_load(f)
    if env_id not in table:
        raise ValueError(f"no default hyperparameters for {env_id!r} in {path}; known: {sorted(table)}")
    return dict(table[env_id])


def resolve(args: argparse.Namespace) -> TrainConfig:
    if args.algo not in ALGOS:
        raise ValueError(f"--algo must be one of {ALGOS}, got {args.algo!r}")
    gym.spec(args.env_id)  # unknown ids fail here
    defaults = load_defaults(args.algo, args.env_id)
    hyper = {k: v for k, v in defaults.items() if k not in _ZOO_KEYS}
    hyper.update(parse_key_values(args.hyperparams))
    env_kwargs = dict(defaults.get("env_kwargs") or {})
    env_kwargs.update(parse_key_values(args.env_kwargs))
    cli.count("--total-timesteps", args.total_timesteps, MAX_TIMESTEPS)
    n_envs = cli.count("--n-envs", int(args.n_envs if args.n_envs is not None else defaults.get("n_envs", 1)), 1024)
    cli.seed("--seed", args.seed, span=EVAL_SEED_OFFSET + 1)
    cli.count("--eval-freq", args.eval_freq, MAX_TIMESTEPS)
    cli.count("--eval-episodes", args.eval_episodes, 100_000)
    cli.count("--checkpoint-freq", args.checkpoint_freq, MAX_TIMESTEPS)
    cli.count("--torch-threads", args.torch_threads, cli.MAX_WORKERS)
    cli.writable_folder("--out", args.out)
    _check_hyperparams(hyper)
    wrapper = args.env_wrapper if args.env_wrapper is not None else defaults.get("env_wrapper")
    wrapper = None if wrapper in (None, "", "none") else str(wrapper)
    if wrapper is not None:
        wrapper_class = load_wrapper(wrapper)  # fails early on a bad path
        if getattr(wrapper_class, "acts_per_cycle", False) and args.vec_env == "native":
            raise ValueError(f"{wrapper} turns each action into many env steps: use --vec-env dummy or subproc")
    curriculum = args.goal_curriculum if args.goal_curriculum is not None else defaults.get("goal_curriculum")
    curriculum = None if curriculum in (None, "", "none") else parse_curriculum(curriculum)
    residual = None if args.residual is None else parse_residual(args.residual)
    init_from = None if args.init_from is None else check_init_from(args.init_from, args.algo, wrapper)
    if residual is not None and (wrapper is not None or args.vec_env != "dummy"):
        raise ValueError("--residual shows the agent its own features: no --env-wrapper, and --vec-env dummy")
    if args.vec_env == "native" and (args.env_id != "Underactuated2R-v0" or args.disturbance_mix is not None):
        raise ValueError(
            "--vec-env native steps the nominal Underactuated2R-v0 in one call: "
            f"not {args.env_id!r} nor with --disturbance-mix"
        )
    return TrainConfig(
        algo=args.algo,
        env_id=args.env_id,
        total_timesteps=int(args.total_timesteps),
        seed=int(args.seed),
        out=str(args.out),
        n_envs=n_envs,
        policy=str(defaults.get("policy", "MlpPolicy")),
        # the residual features are scaled already; a model to fine-tune saw raw observations
        normalize=bool(defaults.get("normalize", False)) and residual is None and init_from is None,
        env_kwargs=env_kwargs,
        env_wrapper=wrapper,
        goal_curriculum=curriculum,
        hyperparams=hyper,
        noise_type=defaults.get("noise_type"),
        noise_std=float(defaults.get("noise_std", 0.1)),
        eval_freq=int(args.eval_freq),
        eval_episodes=int(args.eval_episodes),
        checkpoint_freq=int(args.checkpoint_freq),
        vec_env=args.vec_env,
        residual=residual,
        init_from=init_from,
        disturbance_mix=args.disturbance_mix,
        torch_threads=int(args.torch_threads),
        command=" ".join(shlex.quote(a) for a in ["python", "-m", "training.rl.train", *sys.argv[1:]]),
    )


_UNIT_INTERVAL = ("gamma", "gae_lambda", "tau")
_POSITIVE = ("learning_rate", "clip_range", "max_grad_norm", "target_policy_noise", "target_noise_clip")
_COUNTS = ("n_steps", "batch_size", "n_epochs", "buffer_size", "policy_delay")


def _check_hyperparams(hyper: dict[str, Any]) -> None:
    """Refuse out-of-range values of the common hyperparameters by name (SB3 would assert, or train on NaN)."""
    for key, value in hyper.items():
        number = isinstance(value, int | float) and not isinstance(value, bool)
        if key in _UNIT_INTERVAL and not (number and 0 < value <= 1):
            raise ValueError(f"--hyperparams {key} must be a number in (0, 1], got {value!r}")
        if key in _POSITIVE and not (number and math.isfinite(value) and value > 0):
            raise ValueError(f"--hyperparams {key} must be a finite number > 0, got {value!r}")
        if key in _COUNTS and not (isinstance(value, int) and not isinstance(value, bool) and value >= 1):
            raise ValueError(f"--hyperparams {key} must be an int >= 1, got {value!r}")


def check_init_from(path: Path, algo: str, wrapper: str | None) -> str:
    """``--init-from``: a saved model of ``algo`` trained without observation normalization, seen through
    the same wrapper as this run (its ``config.yaml`` says which)."""
    from training.rl.sb3_policies import trained_config

    if not path.is_file():
        raise ValueError(f"--init-from {path} is not a model file")
    saved = saved_algorithm(path)
    if saved != algo:
        raise ValueError(f"--init-from {path} is a {saved} model, this run trains {algo}")
    if path.with_name("vecnormalize.pkl").is_file():
        raise ValueError(f"--init-from {path} was trained on normalized observations; fine-tuning needs raw ones")
    source = trained_config(path).get("env_wrapper")
    if (source or None) != wrapper:
        raise ValueError(f"--init-from {path} saw observations through {source!r}, this run through {wrapper!r}")
    return str(path)


def start_from(model: Any, path: str) -> None:
    """Load the saved model ``path``'s parameters into ``model`` (fine-tuning starts from them).

    Raises:
        ValueError: if its network does not fit ``model``'s.
    """
    try:
        model.set_parameters(path, exact_match=True, device="cpu")
    except Exception as err:  # a network of another shape: RuntimeError or ValueError from torch/SB3
        raise ValueError(f"--init-from {path} does not fit this run's network: {err}") from None


def check_buildable(cfg: TrainConfig) -> None:
    """Build the env and the model once (one env, nothing trained or written), so that an unknown env
    argument or hyperparameter fails before the run starts.

    Raises:
        ValueError: naming what SB3 or the env refused.
    """
    cls = algorithm_class(cfg.algo)
    try:
        venv = training_envs(cfg, n_envs=1, seed=cfg.seed, mix=False)
    except (TypeError, ValueError) as err:
        raise ValueError(f"--env-kwargs {cfg.env_kwargs}: {err}") from None
    try:
        try:
            model = cls(
                cfg.policy,
                venv,
                device="cpu",
                verbose=0,
                **_constructor_kwargs(cfg, int(np.prod(venv.action_space.shape or (1,)))),
            )
        except Exception as err:  # SB3 raises TypeError, ValueError or AssertionError; a bad expression anything
            raise ValueError(f"--hyperparams {cfg.hyperparams}: {type(err).__name__}: {err}") from None
        if cfg.init_from is not None:
            start_from(model, cfg.init_from)
    finally:
        venv.close()


def _constructor_kwargs(cfg: TrainConfig, action_dim: int) -> dict[str, Any]:
    kwargs = dict(cfg.hyperparams)
    import torch

    for key in ("policy_kwargs", "replay_buffer_kwargs"):  # zoo style: a Python expression in a string
        if isinstance(kwargs.get(key), str):
            kwargs[key] = eval(kwargs[key], {"__builtins__": {}, "dict": dict, "nn": torch.nn})
    if isinstance(kwargs.get("replay_buffer_class"), str):
        import stable_baselines3

        kwargs["replay_buffer_class"] = getattr(stable_baselines3, kwargs["replay_buffer_class"])
    if cfg.noise_type is not None:
        from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

        noise_cls = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}[cfg.noise_type]
        kwargs["action_noise"] = noise_cls(mean=np.zeros(action_dim), sigma=cfg.noise_std * np.ones(action_dim))
    return kwargs


def train(cfg: TrainConfig, progress_bar: bool = True, callbacks: Sequence[BaseCallback] = ()) -> Path:
    """Train and save; returns the model path. ``callbacks`` run after the run's own (e.g. a tuner's pruning)."""
    from stable_baselines3.common.callbacks import CallbackList, CheckpointCallback, EvalCallback
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    import torch

    torch.set_num_threads(cfg.torch_threads)
    vec_cls = SubprocVecEnv if cfg.vec_env == "subproc" and cfg.n_envs > 1 else DummyVecEnv
    venv = training_envs(cfg, cfg.n_envs, cfg.seed, mix=cfg.disturbance_mix is not None, vec_cls=vec_cls)
    # the evaluations use the benchmark's goal distribution, whatever the curriculum, undisturbed
    eval_env = training_envs(cfg, 1, cfg.seed + EVAL_SEED_OFFSET, mix=False)
    if cfg.normalize:
        gamma = float(cfg.hyperparams.get("gamma", 0.99))
        venv = VecNormalize(venv, gamma=gamma)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False, gamma=gamma)
    model = algorithm_class(cfg.algo)(
        cfg.policy,
        venv,
        seed=cfg.seed,
        device="cpu",
        verbose=0,
        tensorboard_log=str(out / "tb"),
        **_constructor_kwargs(cfg, int(np.prod(venv.action_space.shape or (1,)))),
    )
    if cfg.residual is not None:
        start_as_expert(model)  # the untrained agent is the expert
    if cfg.init_from is not None:
        start_from(model, cfg.init_from)  # fine-tuning: start from it
    per_env = max(1, cfg.n_envs)
    extra: list[BaseCallback] = []
    if cfg.goal_curriculum is not None:
        extra.append(GoalCurriculum(cfg.goal_curriculum, cfg.total_timesteps))
    everything = CallbackList(
        [
            *extra,
            CheckpointCallback(
                save_freq=max(1, cfg.checkpoint_freq // per_env),
                save_path=str(out / "checkpoints"),
                name_prefix="model",
                save_vecnormalize=cfg.normalize,
            ),
            EvalCallback(
                eval_env,
                n_eval_episodes=cfg.eval_episodes,
                eval_freq=max(1, cfg.eval_freq // per_env),
                log_path=str(out / "eval"),
                deterministic=True,
                verbose=1,  # prints each evaluation's mean return and success rate while training runs
            ),
            *callbacks,
        ]
    )
    atomic_write_text(out / "config.yaml", yaml.safe_dump(asdict(cfg), sort_keys=False))
    try:  # the envs (subprocesses with --vec-env subproc) are closed however training ends
        # SB3 stops at the first whole rollout (n_steps x n_envs, or n_envs) past the total: ask for exactly
        # that many, so that the progress bar's total is the number of steps taken
        rollout = cfg.n_envs * int(getattr(model, "n_steps", 1))
        steps = -(-cfg.total_timesteps // rollout) * rollout
        started = time.perf_counter()
        model.learn(total_timesteps=steps, callback=everything, progress_bar=progress_bar)
        cost = {"env_steps": int(model.num_timesteps), "seconds": time.perf_counter() - started}
        with atomic_path(out / "model.zip", suffix=".zip") as tmp:
            model.save(tmp)
        if cfg.normalize:
            assert isinstance(venv, VecNormalize)
            with atomic_path(out / "vecnormalize.pkl", suffix=".pkl") as tmp:
                venv.save(tmp)
        # what the run cost (wall time of learn(), evaluations and checkpoints included), for the leaderboard
        atomic_write_text(out / "training.json", json.dumps(cost, indent=1) + "\n")
    finally:
        venv.close()
        eval_env.close()
    return out / "model.zip"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.rl.train",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.rl.train --algo ppo --total-timesteps 200000 --seed 0"
        " --out runs/ppo-try",
    )
    parser.add_argument("--algo", required=True, choices=ALGOS, help="stable-baselines3 or sb3-contrib algorithm")
    parser.add_argument(
        "--env-id", default="Underactuated2R-v0", help="the env to train on (its YAML entry gives the defaults)"
    )
    parser.add_argument("--total-timesteps", type=int, required=True, help="env steps to train for")
    parser.add_argument("--seed", type=int, default=0, help="seed of the model and the training envs")
    parser.add_argument(
        "--seeds",
        type=int,
        nargs="+",
        default=None,
        help="train the configuration once per seed, into --out/seed-<k>/ (the leaderboard groups them)",
    )
    parser.add_argument("--out", type=Path, required=True, help="run folder")
    parser.add_argument("--n-envs", type=int, default=None, help="parallel envs (default from the YAML)")
    parser.add_argument(
        "--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="the env's arguments (over the YAML's)"
    )
    parser.add_argument(
        "--hyperparams", nargs="*", default=[], metavar="KEY=VALUE", help="algorithm arguments (over the YAML's)"
    )
    parser.add_argument(
        "--env-wrapper",
        default=None,
        help="module.Class of a gymnasium wrapper, e.g. "
        "underactuated_env.wrappers.GoalRelativeObservation (default from the YAML; 'none' for none)",
    )
    parser.add_argument(
        "--goal-curriculum",
        default=None,
        metavar="START:END:FRACTION",
        help="draw training goals within a range [rad] of the start that grows linearly from START to END "
        "over FRACTION of the run, or (success:START:END:THRESHOLD) by 1.25x whenever the last 64 episodes "
        "succeeded at a rate >= THRESHOLD; goals anywhere once it reaches pi. Default from the YAML, 'none'",
    )
    parser.add_argument("--eval-freq", type=int, default=20000, help="env steps between evaluations")
    parser.add_argument("--eval-episodes", type=int, default=10, help="episodes per evaluation")
    parser.add_argument("--checkpoint-freq", type=int, default=100000, help="env steps between checkpoints")
    parser.add_argument(
        "--vec-env",
        choices=("dummy", "subproc", "native"),
        default="dummy",
        help="subproc runs the envs in subprocesses (SubprocVecEnv); the env steps in ~12 us, so "
        "in-process (DummyVecEnv) is usually faster; native steps all of them in one numpy call "
        "(training.rl.vec_env.NativeVecEnv, Underactuated2R-v0 only): for hundreds of envs",
    )
    parser.add_argument(
        "--residual",
        default=None,
        metavar="EXPERT[:SCALE[:PENALTY]]",
        help="residual RL: the agent adds SCALE (default 0.1) times its action to the expert's "
        "(reference, paper, optimal or arcs), which runs with it, paying PENALTY (default 1) times its squared "
        "action per step (training.rl.residual); EXPERT[:SCALE[:PENALTY]]",
    )
    parser.add_argument(
        "--init-from",
        type=Path,
        default=None,
        help="start from this saved model's parameters (same algorithm, network and observation wrapper; "
        "e.g. a behaviour-cloned policy from training.imitation.bc): fine-tuning",
    )
    parser.add_argument(
        "--disturbance-mix",
        choices=("robustness",),
        default=None,
        help="train under the robustness benchmark's disturbances, one category per sub-env at its middle level",
    )
    parser.add_argument("--torch-threads", type=int, default=1, help="torch CPU threads")
    progress.add_flag(parser)
    args = parser.parse_args(argv)
    try:
        if args.seeds is not None and len(set(args.seeds)) != len(args.seeds):
            raise ValueError(f"--seeds must be distinct, got {args.seeds}")
        runs = []
        for seed in [args.seed] if args.seeds is None else args.seeds:  # every run checked before the first starts
            one = argparse.Namespace(**vars(args))
            one.seed = seed
            one.out = args.out if args.seeds is None else args.out / f"seed-{seed}"
            runs.append(resolve(one))
        check_buildable(runs[0])
    except (ValueError, gym.error.Error, yaml.YAMLError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    previous = signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))  # unwinds: envs close
    try:
        for cfg in runs:
            path = train(cfg, progress_bar=progress.on_terminal(not args.no_progress_bar))
            print(f"wrote {path} and {Path(cfg.out) / 'config.yaml'}")
    finally:
        signal.signal(signal.SIGTERM, previous)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
