"""training.rl.tune: worker processes share one study on a journal file; a failing trial is recorded, not lost."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

optuna = pytest.importorskip("optuna")

TINY = ["--algo", "ppo", "--trial-timesteps", "128", "--n-eval-episodes", "1", "--horizon", "2", "--hold", "1"]
TINY += ["--n-envs", "1", "--hyperparams", "n_steps=64", "batch_size=32", "--study-name", "s"]


def _trials(journal: Path) -> list[Any]:
    from training.rl.tune import storage_for

    return optuna.load_study(study_name="s", storage=storage_for(str(journal))).get_trials(deepcopy=False)


@pytest.mark.slow
def test_worker_processes_join_one_study_on_a_journal_file(tmp_path: Path) -> None:
    journal = tmp_path / "study.log"
    cmd = [sys.executable, "-m", "training.rl.tune", *TINY, "--storage", str(journal)]
    workers = [subprocess.Popen([*cmd, "--n-trials", "4", "--seed", str(s)]) for s in (0, 1)]
    assert [w.wait(timeout=300) for w in workers] == [0, 0]
    trials = _trials(journal)
    assert 4 <= len(trials) <= 5  # the study stops at 4 finished (a trial already running may still finish)
    assert sorted(t.number for t in trials) == list(range(len(trials)))
    assert all(t.state == optuna.trial.TrialState.COMPLETE for t in trials)
    # a later worker joins the same study and adds trials up to the new total
    out = tmp_path / "best.yml"
    late = subprocess.run([*cmd, "--n-trials", "6", "--seed", "2", "--out", str(out)], check=True, timeout=300)
    assert late.returncode == 0
    again = _trials(journal)
    assert len(again) >= 6 and len({t.user_attrs["worker"] for t in again}) >= 2
    entry = yaml.safe_load(out.read_text())["Underactuated2R-v0"]
    best = max((t for t in again if t.value is not None), key=lambda t: t.value)
    assert all(entry[k] == v for k, v in best.params.items()) and entry["n_steps"] == 64 and entry["n_envs"] == 1


def test_a_trial_that_raises_is_recorded_as_failed_and_the_study_goes_on(tmp_path: Path, monkeypatch: Any) -> None:
    from training.rl import tune

    calls = []
    real_train = tune.train

    def flaky(*args: Any, **kwargs: Any) -> Any:
        calls.append(1)
        if len(calls) == 1:
            raise RuntimeError("a diverging trial")
        return real_train(*args, **kwargs)

    monkeypatch.setattr(tune, "train", flaky)
    journal = tmp_path / "study.log"
    assert tune.main([*TINY, "--storage", str(journal), "--n-trials", "2"]) == 0
    states = [t.state for t in _trials(journal)]
    assert states == [optuna.trial.TrialState.FAIL, optuna.trial.TrialState.COMPLETE]


def test_the_task_flags_reach_the_trials_and_the_best_entry(tmp_path: Path, monkeypatch: Any) -> None:
    """--env-kwargs, --env-wrapper and --vec-env set what each trial trains on (and is scored on), and the
    written entry carries the task, so that training from it reproduces the tuned setting."""
    from training.rl import tune
    from training.rl.train import TrainConfig

    seen: list[TrainConfig] = []
    real_train = tune.train

    def spy(cfg: TrainConfig, *args: Any, **kwargs: Any) -> Any:
        seen.append(cfg)
        return real_train(cfg, *args, **kwargs)

    monkeypatch.setattr(tune, "train", spy)
    out = tmp_path / "best.yml"
    task = ["--env-kwargs", "goal_range=0.2", "steering_range=0.1", "init_velocity_range=0.0"]
    task += ["terminate_on_success=false", "max_episode_steps=400"]  # training episodes; the scoring sets its own
    task += ["--env-wrapper", "underactuated_env.wrappers.GoalRelativeObservation", "--vec-env", "native"]
    argv = [*TINY, *task, "--storage", str(tmp_path / "s.log"), "--n-trials", "1", "--out", str(out)]
    assert tune.main(argv) == 0
    (cfg,) = seen
    assert cfg.env_kwargs["steering_range"] == 0.1 and cfg.env_kwargs["goal_range"] == 0.2
    assert cfg.env_wrapper == "underactuated_env.wrappers.GoalRelativeObservation" and cfg.vec_env == "native"
    entry = yaml.safe_load(out.read_text())["Underactuated2R-v0"]
    assert entry["env_kwargs"] == {
        "goal_range": 0.2,
        "steering_range": 0.1,
        "init_velocity_range": 0.0,
        "terminate_on_success": False,
        "max_episode_steps": 400,
    }
    (trial,) = _trials(tmp_path / "s.log")
    assert trial.state == optuna.trial.TrialState.COMPLETE  # scored, not failed on the episode arguments
    assert entry["env_wrapper"] == "underactuated_env.wrappers.GoalRelativeObservation"


@pytest.mark.parametrize(
    ("flags", "match"),
    [
        (["--storage", "study.db"], "RDB URL"),
        (["--storage", "{tmp}/s.log", "--n-trials", "0"], "--n-trials must be an int between 1"),
        (["--storage", "{tmp}/s.log", "--n-trials", "1", "--out", "{tmp}/best.json"], r"\.yml or \.yaml"),
    ],
)
def test_bad_storage_counts_and_outputs_are_refused(
    flags: list[str], match: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.rl.tune import main

    argv = [*TINY, *(f.format(tmp=tmp_path) for f in flags)]
    if "--n-trials" not in argv:
        argv += ["--n-trials", "1"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("error: ")
    import re

    assert re.search(match, err)
    assert list(tmp_path.iterdir()) == []
