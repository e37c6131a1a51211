"""Confidence intervals for benchmark figures (scipy's estimators, so nothing here is hand-rolled).

* :func:`wilson` - a success rate over episodes of one deterministic policy (or one trained run):
  the Wilson score interval of a binomial proportion.
* :func:`iqm_interval` - the interquartile mean of a score over independent runs (training seeds)
  with a percentile-bootstrap interval that resamples runs, as rliable (Agarwal et al., 2021) does;
  with several tasks (suites) each task's runs are resampled separately (stratified).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import stats

__all__ = ["iqm", "iqm_interval", "wilson"]


def wilson(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval ``(low, high)`` of ``successes`` out of ``n`` (``n >= 1``)."""
    ci = stats.binomtest(successes, n).proportion_ci(confidence_level=confidence, method="wilson")
    return float(ci.low), float(ci.high)


def iqm(scores: Sequence[float] | np.ndarray) -> float:
    """Interquartile mean: the mean of the middle 50% of the scores (25% trimmed from each end)."""
    return float(stats.trim_mean(np.asarray(scores, dtype=float), 0.25))


def iqm_interval(
    scores: Sequence[Sequence[float]] | np.ndarray, confidence: float = 0.95, resamples: int = 5000, seed: int = 0
) -> tuple[float, float, float]:
    """``(IQM, low, high)`` over ``scores (n_tasks, n_runs)``: the IQM of all scores, and a stratified
    percentile bootstrap (runs resampled within each task; ``seed`` fixes the resampling)."""
    x = np.atleast_2d(np.asarray(scores, dtype=float))
    point = iqm(x.ravel())
    rng = np.random.default_rng(seed)
    n_tasks, n_runs = x.shape
    picks = rng.integers(0, n_runs, size=(resamples, n_tasks, n_runs))
    resampled = np.take_along_axis(np.broadcast_to(x, (resamples, n_tasks, n_runs)), picks, axis=2)
    boots = stats.trim_mean(resampled.reshape(resamples, -1), 0.25, axis=1)
    alpha = (1.0 - confidence) / 2.0
    low, high = np.quantile(boots, [alpha, 1.0 - alpha])
    return point, float(low), float(high)
