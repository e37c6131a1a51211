"""benchmarks.t_star_gap: two T* files of the same episodes, compared episode by episode."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from benchmarks import t_star_gap


def _file(path: Path, t_stars: list[float | None], env_kwargs: dict[str, float] | None = None) -> Path:
    episodes = [{"seed": i, "t_star": t, "seconds": 1.0 + i} for i, t in enumerate(t_stars)]
    config = {"env_id": "Underactuated2R-v0", "env_kwargs": env_kwargs or {}, "starts": {}}
    path.write_text(json.dumps({"config": config, "summary": {}, "episodes": episodes}))
    return path


def test_the_report_compares_episode_by_episode_and_against_the_best_of_both(tmp_path: Path) -> None:
    first = _file(tmp_path / "a.json", [1.0, 2.0, 4.0, None])
    second = _file(tmp_path / "b.json", [2.0, 2.0, 2.0, 3.0])
    text = t_star_gap.report(first, second)
    assert "3 episodes solved in both" in text  # the unsolved one is left out
    assert "| T* median [s] | 2.000 | 2.000 |" in text
    assert "| episodes where it is the better bound (by > 0.1%) | 1 | 1 |" in text
    # first / best = 1, 1, 2 and second / best = 2, 1, 1: median, p90, max of each
    assert "| over the best of both: median, p90, max | 1.000, 1.800, 2.000 | 1.000, 1.800, 2.000 |" in text
    assert "the best of both has median 2.000 s" in text


def test_files_of_other_envs_or_no_common_episode_are_refused(tmp_path: Path) -> None:
    first = _file(tmp_path / "a.json", [1.0])
    with pytest.raises(ValueError, match="different envs"):
        t_star_gap.report(first, _file(tmp_path / "b.json", [1.0], {"K": 2.0}))
    with pytest.raises(ValueError, match="no episode is solved in both"):
        t_star_gap.report(first, _file(tmp_path / "c.json", [None]))
    (tmp_path / "d.json").write_text("{}")
    assert t_star_gap.main([str(first), str(tmp_path / "d.json")]) == 2
