"""training.harness.reproducibility: a second seed set against the first's Wilson intervals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from training.harness.intervals import wilson
from training.harness.reproducibility import compare, main


def _write(folder: Path, suite: str, policy: str, seed: int, n: int, successes: dict[str, int]) -> None:
    path = folder / suite / f"{policy}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    summary = {"episodes": n, "success_rate_at": {k: v / n for k, v in successes.items()}}
    path.write_text(json.dumps({"config": {"seed": seed, "episodes": n}, "summary": summary}))


def test_rates_are_judged_against_the_first_runs_interval(tmp_path: Path) -> None:
    a, b = tmp_path / "a", tmp_path / "b"
    _write(a, "near-goals", "zero", 1000, 50, {"0.1": 9, "0.05": 2, "0.01": 0, "0.001": 0})
    _write(b, "near-goals", "zero", 3000, 50, {"0.1": 25, "0.05": 3, "0.01": 0, "0.001": 1})
    _write(a, "near-goals", "only-in-a", 1000, 50, {"0.1": 1, "0.05": 1, "0.01": 1, "0.001": 1})
    rows = {r.tolerance: r for r in compare(a, b)}
    assert set(rows) == {"0.1", "0.05", "0.01", "0.001"}  # the policy only in one run is left out
    assert rows["0.1"].interval == wilson(9, 50)
    # 9/50 -> [0.098, 0.31]: 25/50 is outside; 2/50 -> [0.011, 0.135]: 3/50 inside; 0/50 -> [0, 0.071]: 1/50 inside
    assert [rows[k].inside for k in ("0.1", "0.05", "0.01", "0.001")] == [False, True, True, True]
    out = tmp_path / "r.md"
    assert main(["--first", str(a), "--second", str(b), "--out", str(out)]) == 0
    text = out.read_text()
    assert "**18% [" in text and "3 of 4 comparisons inside; outside: near-goals `zero` at 0.1." in text


def test_overlapping_seeds_and_nothing_in_common_are_refused(tmp_path: Path) -> None:
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    _write(a, "s", "p", 1000, 50, {"0.1": 1, "0.05": 1, "0.01": 1, "0.001": 1})
    _write(b, "s", "p", 1049, 50, {"0.1": 1, "0.05": 1, "0.01": 1, "0.001": 1})
    _write(c, "s", "q", 5000, 50, {"0.1": 1, "0.05": 1, "0.01": 1, "0.001": 1})
    with pytest.raises(ValueError, match="share seeds"):
        compare(a, b)
    with pytest.raises(ValueError, match="in common"):
        compare(a, c)
    assert main(["--first", str(a), "--second", str(tmp_path / "missing"), "--out", str(tmp_path / "r.md")]) == 2
    assert not (tmp_path / "r.md").exists()
