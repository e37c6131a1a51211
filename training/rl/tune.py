"""Tune an algorithm's hyperparameters on a shared Optuna study.

    python -m training.rl.tune --algo ppo --env-id Underactuated2R-v0 --n-trials 40 \\
        --trial-timesteps 200000 --storage runs/ppo.log --study-name ppo-random-goals --out best.yml

``--storage`` is an RDB URL (``sqlite:///study.db``, ``postgresql://...``) or a path ending in
``.log`` (Optuna's journal file, safe for several processes on one file system). Any number of
processes, on any number of machines, join one study by running the same command; the study stops
taking new trials once ``--n-trials`` have finished in it (complete, pruned or failed; trials
already running when that happens still finish).

Each trial trains with the YAML defaults of ``training.rl.train``, the sampled hyperparameters and
the fixed ``--hyperparams`` (never searched), seed ``--seed + trial number``, in a temporary run
folder. It is scored by the harness (``training.harness.evaluate``) on ``--n-eval-episodes`` seeded
episodes (seeds from 100000, disjoint from the leaderboard's): the success rate at
``--tolerance`` (a rung of the harness's ladder), plus 1e-9 x the mean return as a tie-break.
The same score is reported every ``--eval-freq`` steps, and the pruner may stop a trial there.
A trial that raises is recorded as failed and the study goes on. ``--out`` writes the best trial
as an entry of the hyperparams YAML (``training/rl/hyperparams/<algo>.yml`` format).

``--env-kwargs`` and ``--env-wrapper`` set the task the trials train and are scored on (a rung of the
difficulty ladder, say: ``goal_range=0.2 steering_range=0.1``), and go into the ``--out`` entry with them.
"""

from __future__ import annotations

import argparse
import math
import os
import socket
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml

from training.common import cli, progress
from training.common.cli import parse_key_values
from training.harness.evaluate import LADDER, EvalConfig, evaluate
from training.rl.train import ALGOS, load_defaults, resolve, train
from underactuated_env.io import atomic_write_text

__all__ = ["SEARCH_SPACES", "main", "objective", "sample", "storage_for"]

EVAL_SEED = 100_000
"""First seed of the trials' evaluation episodes."""

_OFF_POLICY: dict[str, tuple[str, Any]] = {
    "learning_rate": ("log", (1e-5, 1e-3)),
    "batch_size": ("choice", (128, 256, 512)),
    "gamma": ("choice", (0.99, 0.995, 0.999)),
    "tau": ("choice", (0.005, 0.01, 0.02)),
    "learning_starts": ("choice", (1000, 10000)),
}
SEARCH_SPACES: dict[str, dict[str, tuple[str, Any]]] = {
    "ppo": {
        "learning_rate": ("log", (1e-5, 1e-3)),
        "n_steps": ("choice", (256, 512, 1024, 2048)),
        "batch_size": ("choice", (64, 128, 256)),
        "gamma": ("choice", (0.99, 0.995, 0.999)),
        "gae_lambda": ("float", (0.9, 0.99)),
        "ent_coef": ("log", (1e-8, 1e-2)),
        "clip_range": ("choice", (0.1, 0.2, 0.3)),
        "n_epochs": ("choice", (5, 10, 20)),
    },
    "sac": _OFF_POLICY,
    "td3": {**_OFF_POLICY, "policy_delay": ("choice", (1, 2))},
    "tqc": _OFF_POLICY,
    "crossq": {k: v for k, v in _OFF_POLICY.items() if k != "tau"},  # no target networks
}
SEARCH_SPACES["recurrentppo"] = SEARCH_SPACES["ppo"]
"""Per algorithm: hyperparameter -> (kind, range): ``log``/``float`` (low, high) or ``choice`` (values)."""


def sample(trial: Any, algo: str, fixed: dict[str, Any]) -> dict[str, Any]:
    """The trial's hyperparameters from :data:`SEARCH_SPACES`, except those fixed by the user."""
    params: dict[str, Any] = {}
    for name, (kind, values) in SEARCH_SPACES[algo].items():
        if name in fixed:
            continue
        if kind == "choice":
            params[name] = trial.suggest_categorical(name, list(values))
        else:
            params[name] = trial.suggest_float(name, *values, log=kind == "log")
    return params


def storage_for(value: str) -> Any:
    """An Optuna storage: a journal file for a path ending in ``.log``, else the RDB URL itself."""
    if value.endswith(".log"):
        from optuna.storages import JournalStorage
        from optuna.storages.journal import JournalFileBackend

        cli.writable_file("--storage", Path(value), (".log",))
        Path(value).parent.mkdir(parents=True, exist_ok=True)
        return JournalStorage(JournalFileBackend(value))
    if "://" not in value:
        raise ValueError(f"--storage must be an RDB URL (sqlite:///study.db) or a path ending in .log, got {value!r}")
    return value


def _score(summary: dict[str, Any], tolerance: str) -> float:
    return float(summary["success_rate_at"][tolerance]) + 1e-9 * float(summary["return_mean"] or 0.0)


def objective(trial: Any, args: argparse.Namespace, fixed: dict[str, Any]) -> float:
    """Train one trial and return its score (see the module docstring)."""
    import optuna
    from stable_baselines3.common.callbacks import BaseCallback

    trial.set_user_attr("worker", f"{socket.gethostname()}:{os.getpid()}")
    with tempfile.TemporaryDirectory(prefix=f"tune-{trial.number}-") as tmp:
        run = Path(tmp)
        cfg = resolve(
            argparse.Namespace(
                algo=args.algo,
                env_id=args.env_id,
                total_timesteps=args.trial_timesteps,
                seed=args.seed + trial.number,
                out=run,
                n_envs=args.n_envs,
                env_kwargs=args.env_kwargs,
                hyperparams=args.hyperparams,
                env_wrapper=args.env_wrapper,
                goal_curriculum=None,
                eval_freq=10**10,  # the tuner's own evaluations replace the run's
                eval_episodes=1,
                checkpoint_freq=10**10,
                vec_env=args.vec_env,
                residual=None,
                init_from=None,
                disturbance_mix=None,
                torch_threads=1,
            )
        )
        cfg.hyperparams.update(sample(trial, args.algo, fixed))
        eval_cfg = EvalConfig(
            policy=f"{args.algo}:{run / 'model.zip'}",
            env_id=args.env_id,
            episodes=args.n_eval_episodes,
            seed=EVAL_SEED,
            horizon=args.horizon,
            hold=args.hold,
            env_kwargs=cfg.env_kwargs,
        )

        def score_now(model: Any) -> float:
            model.save(run / "model.zip")
            norm = model.get_vec_normalize_env()
            if norm is not None:
                norm.save(run / "vecnormalize.pkl")
            return _score(evaluate(eval_cfg)[0], args.tolerance)

        class Prune(BaseCallback):
            def __init__(self) -> None:
                super().__init__()
                self.next = args.eval_freq

            def _on_step(self) -> bool:
                if self.num_timesteps >= self.next:
                    self.next += args.eval_freq
                    trial.report(score_now(self.model), self.num_timesteps)
                    if trial.should_prune():
                        raise optuna.TrialPruned()
                return True

        train(cfg, progress_bar=False, callbacks=[Prune()])  # saves the model (and statistics) at the end
        return _score(evaluate(eval_cfg)[0], args.tolerance)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.rl.tune",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example:\n  python -m training.rl.tune --algo ppo --n-trials 10"
        " --trial-timesteps 100000 --storage runs/ppo.log --study-name ppo-try",
    )
    parser.add_argument("--algo", required=True, choices=ALGOS, help="stable-baselines3 or sb3-contrib algorithm")
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the env (its YAML entry gives the defaults)")
    parser.add_argument("--n-trials", type=int, required=True, help="finished trials after which the study stops")
    parser.add_argument("--trial-timesteps", type=int, required=True, help="env steps each trial trains for")
    parser.add_argument(
        "--storage", required=True, help="RDB URL (sqlite:///study.db) or a journal path ending in .log"
    )
    parser.add_argument("--study-name", required=True, help="the study to create or join")
    parser.add_argument("--sampler", choices=("tpe", "random"), default="tpe", help="Optuna sampler")
    parser.add_argument("--pruner", choices=("median", "halving", "none"), default="median", help="Optuna pruner")
    parser.add_argument("--seed", type=int, default=0, help="seeds the sampler; trial n trains with seed + n")
    parser.add_argument("--n-eval-episodes", type=int, default=20, help="harness episodes scoring a trial")
    parser.add_argument("--eval-freq", type=int, default=None, help="env steps between reports (default: T / 5)")
    parser.add_argument("--tolerance", choices=LADDER, default="0.05", help="the ladder rung a trial is scored at")
    parser.add_argument("--horizon", type=float, default=200.0, help="evaluation episode length [s]")
    parser.add_argument("--hold", type=float, default=10.0, help="a success holds this long before the end [s]")
    parser.add_argument("--n-envs", type=int, default=None, help="parallel training envs (default from the YAML)")
    parser.add_argument("--hyperparams", nargs="*", default=[], metavar="KEY=VALUE", help="fixed values (not searched)")
    parser.add_argument(
        "--env-kwargs",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="the task (over the YAML's): trained and scored on",
    )
    parser.add_argument(
        "--env-wrapper", default=None, help="module.Class of an observation wrapper (as training.rl.train's flag)"
    )
    parser.add_argument(
        "--vec-env", choices=("dummy", "native"), default="dummy", help="the trials' vector env (as training.rl.train)"
    )
    parser.add_argument("--out", type=Path, default=None, help="write the best trial as a hyperparams YAML entry")
    progress.add_flag(parser)
    args = parser.parse_args(argv)
    try:
        import optuna
    except ImportError as err:
        print(f"error: training.rl.tune needs Optuna: pip install 'underactuated-env[tune]' ({err})", file=sys.stderr)
        return 2
    try:
        cli.count("--n-trials", args.n_trials, 100_000)
        cli.count("--trial-timesteps", args.trial_timesteps, 10**10)
        cli.count("--n-eval-episodes", args.n_eval_episodes, cli.MAX_EPISODES)
        cli.seed("--seed", args.seed, span=args.n_trials)
        args.eval_freq = cli.count("--eval-freq", args.eval_freq or max(1, args.trial_timesteps // 5), 10**10)
        if args.n_envs is not None:
            cli.count("--n-envs", args.n_envs, 1024)
        if not (math.isfinite(args.horizon) and args.horizon > args.hold >= 0):
            raise ValueError(f"need a finite --horizon > --hold >= 0, got {args.horizon} and {args.hold}")
        if args.out is not None:
            cli.writable_file("--out", args.out, (".yml", ".yaml"))
        defaults = load_defaults(args.algo, args.env_id)
        fixed = parse_key_values(args.hyperparams)
        storage = storage_for(args.storage)
        sampler = (
            optuna.samplers.TPESampler(seed=args.seed)
            if args.sampler == "tpe"
            else optuna.samplers.RandomSampler(seed=args.seed)
        )
        pruner = {
            "median": optuna.pruners.MedianPruner(n_warmup_steps=1),
            "halving": optuna.pruners.SuccessiveHalvingPruner(),
            "none": optuna.pruners.NopPruner(),
        }[args.pruner]
        study = optuna.create_study(
            storage=storage,
            study_name=args.study_name,
            sampler=sampler,
            pruner=pruner,
            direction="maximize",
            load_if_exists=True,
        )
    except (ValueError, TypeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    from optuna.trial import TrialState

    finished = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
    study.optimize(
        lambda trial: objective(trial, args, fixed),
        n_trials=args.n_trials,
        catch=(Exception,),  # a failing trial is recorded as failed; the study goes on
        callbacks=[optuna.study.MaxTrialsCallback(args.n_trials, states=finished)],
        show_progress_bar=progress.on_terminal(not args.no_progress_bar),
    )
    complete = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    print(f"study {args.study_name}: {len(study.trials)} trials, {len(complete)} complete")
    if not complete:
        return 1
    best = study.best_trial
    print(f"best: trial {best.number}, score {best.value:.4f}, {best.params}")
    if args.out is not None:
        entry = {**defaults, **({"n_envs": args.n_envs} if args.n_envs else {}), **fixed, **best.params}
        task = parse_key_values(args.env_kwargs)
        if task:
            entry["env_kwargs"] = {**entry.get("env_kwargs", {}), **task}
        if args.env_wrapper is not None:
            entry["env_wrapper"] = args.env_wrapper
        head = f"# study {args.study_name}: trial {best.number}, score {best.value:.6g} at tolerance {args.tolerance}\n"
        atomic_write_text(args.out, head + yaml.safe_dump({args.env_id: entry}, sort_keys=False))
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
