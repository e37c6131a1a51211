"""Intervals against cases with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from training.harness.intervals import iqm, iqm_interval, wilson


def test_wilson_matches_its_closed_form() -> None:
    for k, n in ((0, 50), (7, 20), (50, 50), (120, 200)):
        z = 1.959963984540054
        p = k / n
        centre = (p + z * z / (2 * n)) / (1 + z * z / n)
        half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
        low, high = wilson(k, n)
        assert low == pytest.approx(max(0.0, centre - half), abs=1e-12)
        assert high == pytest.approx(min(1.0, centre + half), abs=1e-12)


def test_iqm_trims_a_quarter_from_each_end() -> None:
    assert iqm([1, 2, 3, 4, 100, -100, 2.5, 3.5]) == pytest.approx(np.mean([2, 2.5, 3, 3.5]))


def test_iqm_interval_covers_the_truth_at_about_its_level_and_is_stratified() -> None:
    """Runs drawn from N(0.6, 0.1): over many experiments the 95% interval holds the true IQM (0.6) in
    roughly 95% of them (percentile bootstrap with 10 runs is a little narrow: accept 85-99%)."""
    rng = np.random.default_rng(1)
    hits = 0
    for _ in range(300):
        runs = rng.normal(0.6, 0.1, size=(1, 10))
        point, low, high = iqm_interval(runs, resamples=800, seed=int(rng.integers(1 << 30)))
        assert low <= point <= high
        hits += low <= 0.6 <= high
    assert 0.85 <= hits / 300 <= 0.99
    # two tasks with identical runs in each: resampling within a task keeps every task's mean, so a
    # constant-per-task score has a zero-width interval (pooled resampling would not)
    point, low, high = iqm_interval([[0.2] * 5, [0.8] * 5])
    assert (point, low, high) == (pytest.approx(0.5), pytest.approx(0.5), pytest.approx(0.5))
