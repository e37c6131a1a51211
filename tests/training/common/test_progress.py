"""Every long command takes ``--no-progress-bar`` and draws a bar only on a terminal."""

from __future__ import annotations

import importlib
import io
import sys

import pytest

from training.common import progress

LONG_COMMANDS = (
    "training.harness.evaluate",
    "training.harness.leaderboard",
    "training.harness.robustness",
    "training.harness.stress",
    "training.harness.min_time",
    "training.imitation.collect",
    "training.imitation.bc",
    "training.rl.train",
    "training.rl.tune",
    "training.rl.residual",
    "training.cycle_clone.train",
)


@pytest.mark.parametrize("module", LONG_COMMANDS)
def test_every_long_command_takes_no_progress_bar(module: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as done:
        importlib.import_module(module).main(["--help"])
    assert done.value.code == 0
    assert "--no-progress-bar" in capsys.readouterr().out


@pytest.mark.parametrize(("tty", "wanted"), [(False, True), (True, False), (True, True)])
def test_a_bar_is_drawn_on_a_terminal_when_wanted(tty: bool, wanted: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    stderr = io.StringIO()
    monkeypatch.setattr(stderr, "isatty", lambda: tty)
    monkeypatch.setattr(sys, "stderr", stderr)
    assert progress.on_terminal(wanted) == (tty and wanted)
    with progress.bar("probe", 4, wanted, unit="round") as advance:
        advance(3, 0)
        advance(1, 2)
    shown = stderr.getvalue()
    if tty and wanted:
        assert "probe" in shown and "4/4" in shown and "failed=2" in shown and "round" in shown
    else:
        assert shown == ""
