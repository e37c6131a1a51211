"""The command-line tools check every flag and output path before any work, in one line, writing nothing."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from training.common import cli


def test_counts_and_seeds_are_bounded_by_name() -> None:
    assert cli.count("--episodes", 3, 10) == 3
    for bad in (0, -1, 11, 10**22):
        with pytest.raises(ValueError, match="--episodes must be an int between 1 and 10"):
            cli.count("--episodes", bad, 10)
    assert cli.seed("--seed", cli.MAX_SEED - 9, span=10) == cli.MAX_SEED - 9
    for bad, span in ((-1, 1), (cli.MAX_SEED - 8, 10), (2**70, 1)):
        with pytest.raises(ValueError, match="--seed must be an int between 0 and"):
            cli.seed("--seed", bad, span=span)
    for bad_value in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="--hold must be a finite number > 0"):
            cli.positive("--hold", bad_value)


def test_output_paths_are_checked_without_creating_anything(tmp_path: Path) -> None:
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    assert cli.writable_file("--out", tmp_path / "new" / "deeper" / "r.json", (".json",)).name == "r.json"
    assert cli.writable_folder("--out", tmp_path / "new" / "run") == tmp_path / "new" / "run"
    assert not (tmp_path / "new").exists()  # checking creates nothing
    with pytest.raises(ValueError, match=r"must name a \.json file"):
        cli.writable_file("--out", tmp_path / "r.csv", (".json",))
    with pytest.raises(ValueError, match="is a folder"):
        cli.writable_file("--out", tmp_path)
    with pytest.raises(ValueError, match="is a file, not a folder"):
        cli.writable_file("--out", a_file / "r.json")
    with pytest.raises(ValueError, match="is a file; name a folder"):
        cli.writable_folder("--out", a_file)
    with pytest.raises(ValueError, match="does not exist"):
        cli.existing_folder("--agents", tmp_path / "missing")
    with pytest.raises(ValueError, match="share the file"):
        cli.distinct_outputs([tmp_path / "a.json", tmp_path / "x" / ".." / "a.json"])


def _one_line_error(err: str) -> str:
    lines = [line for line in err.strip().splitlines() if line.strip()]
    assert "Traceback" not in err and lines, err
    return lines[-1]


@pytest.mark.parametrize(
    ("flags", "match"),
    [
        (["--episodes", str(10**22)], "--episodes must be an int between 1 and"),
        (["--workers", str(10**6)], "--workers must be an int between 1 and"),
        (["--seed", "-1"], "--seed must be an int between 0"),
        (["--out", "{tmp}/file.txt/r.json"], "is a file, not a folder"),
        (["--out", "{tmp}/folder.json"], "is a folder"),
    ],
)
def test_evaluate_refuses_bad_counts_seeds_and_paths(
    flags: list[str], match: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.harness.evaluate import main

    (tmp_path / "file.txt").write_text("x")
    (tmp_path / "folder.json").mkdir()
    base = ["--policy", "zero", "--episodes", "1", "--horizon", "2", "--hold", "1", "--out", str(tmp_path / "r.json")]
    assert main([*base, *(f.format(tmp=tmp_path) for f in flags)]) == 2
    assert match in _one_line_error(capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["file.txt", "folder.json"]


@pytest.mark.parametrize(
    ("flags", "match"),
    [
        (["--agents", "{tmp}/missing"], "does not exist"),
        (["--seed", "-1"], "--seed must be an int between 0"),
        (["--out", "{tmp}/file.txt"], "is a file; name a folder"),
    ],
)
def test_leaderboard_refuses_a_missing_agents_folder_bad_seeds_and_outputs(
    flags: list[str], match: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.harness.leaderboard import main

    (tmp_path / "file.txt").write_text("x")
    base = ["--episodes", "1", "--horizon", "11", "--policies", "zero", "--out", str(tmp_path / "lb")]
    with pytest.raises(SystemExit) as stop:
        main([*base, *(f.format(tmp=tmp_path) for f in flags)])
    assert stop.value.code == 2
    assert match in _one_line_error(capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"]


@pytest.mark.parametrize(
    ("flags", "match"),
    [
        (["--hyperparams", "gamma=2"], "gamma must be a number in (0, 1]"),
        (["--hyperparams", "n_steps=-1"], "n_steps must be an int >= 1"),
        (["--hyperparams", "learning_rate=abc"], "learning_rate must be a finite number > 0"),
        (["--hyperparams", "no_such_option=1"], "no_such_option"),
        (["--env-kwargs", "no_such_argument=1"], "no_such_argument"),
        (["--eval-episodes", "0"], "--eval-episodes must be an int between 1"),
        (["--checkpoint-freq", "-1"], "--checkpoint-freq must be an int between 1"),
        (["--torch-threads", "0"], "--torch-threads must be an int between 1"),
        (["--seed", "-1"], "--seed must be an int between 0"),
        (["--out", "{tmp}/file.txt"], "is a file; name a folder"),
    ],
)
def test_train_refuses_bad_flags_and_hyperparameters_before_training(
    flags: list[str], match: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: Any
) -> None:
    from training.rl import train

    monkeypatch.setattr(train, "train", lambda *a, **k: pytest.fail("training started"))
    (tmp_path / "file.txt").write_text("x")
    base = ["--algo", "ppo", "--total-timesteps", "64", "--n-envs", "1", "--out", str(tmp_path / "run")]
    assert train.main([*base, *(f.format(tmp=tmp_path) for f in flags)]) == 2
    assert match in _one_line_error(capsys.readouterr().err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"]


def test_min_time_refuses_bad_counts_and_durations(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("casadi")
    from training.harness.min_time import main

    out = tmp_path / "t.json"
    for flags, match in (
        (["--episodes", str(10**22)], "--episodes must be an int between 1 and"),
        (["--durations", "1e9"], "--durations must be finite numbers in (0, 30]"),
        (["--seed", "-3"], "--seed must be an int between 0"),
    ):
        assert main(["--episodes", "1", "--out", str(out), *flags]) == 2
        assert match in _one_line_error(capsys.readouterr().err)
    assert not out.exists()


def test_a_model_path_that_is_a_folder_is_named_as_such(tmp_path: Path) -> None:
    import gymnasium as gym

    from training.harness.registry import make_policy

    env = gym.make("Underactuated2R-v0")
    run = tmp_path / "run"
    run.mkdir()
    with pytest.raises(ValueError, match=r"is a folder$"):
        make_policy(f"ppo:{run}", env)
    (run / "model.zip").write_bytes(b"")
    with pytest.raises(ValueError, match=r"is a folder; did you mean .*model\.zip\?"):
        make_policy(f"ppo:{run}", env)
    with pytest.raises(ValueError, match="does not exist"):
        make_policy(f"ppo:{tmp_path / 'missing.zip'}", env)
