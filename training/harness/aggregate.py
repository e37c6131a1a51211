"""The leaderboard's aggregate report with rliable: across the suites, per learned configuration and baseline.

Scores are success rates at one rung of the tolerance ladder (default 0.05), one per training seed (run) and
suite (task): a configuration with three seeds is a ``(3, 3)`` matrix, a controller or a trivial baseline a
``(1, 3)`` one. From them rliable (Agarwal et al. 2021) gives, with 95% stratified-bootstrap intervals:

* the aggregate interquartile mean, mean and optimality gap (to a success rate of 1) over runs and suites;
* the performance profile: the share of (run, suite) scores above each threshold (rliable's score
  distribution, bootstrapped with a seeded generator);
* the probability of improvement of the best learned configuration (by IQM) over each other one.

``python -m training.harness.leaderboard`` writes ``aggregate.md`` (the figures as a table), ``aggregate.json``
and the figures ``aggregate_intervals.png``, ``performance_profile.png`` and ``probability_of_improvement.png``
into its ``--out`` folder. rliable needs the ``[plots]`` extra (it pins ``arch<8``, whose 7.x releases import
only beside pandas 2.x); without it the report says so and the leaderboard's own intervals stand alone.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from training.harness.suites import Suite
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = ["REPS", "aggregate_report", "score_matrices"]

REPS = 1000
"""Bootstrap resamples (rliable's examples use 2,000 and more; 1,000 keep the report under a minute)."""
_SEED = 0
"""The bootstrap's seed: the report is the same every time it is made from the same files."""

Stored = Sequence[tuple[Suite, str, dict[str, Any], dict[str, Any]]]


def score_matrices(
    stored: Stored, rung: str = "0.05", min_runs: int = 3
) -> tuple[list[str], dict[str, NDArray[np.float64]]]:
    """``(suites, {name: (runs, suites)})``: success rates at ``rung`` on the suites that every policy ran, for
    configurations with ``min_runs`` seeds or more (``<name>-seed-<k>``) and single policies (the model-based
    and trivial baselines). Agents trained on one env id run on its suites only, so the suites kept are those
    all of them share."""
    by_name: dict[str, dict[str, float]] = {}
    for suite, name, _, summary in stored:
        rates = summary.get("success_rate_at") or {}
        if rung in rates:
            by_name.setdefault(name, {})[suite.slug] = float(rates[rung])
    groups: dict[str, list[str]] = {}
    for name in by_name:
        base, sep, k = name.rpartition("-seed-")
        groups.setdefault(base if sep and k.isdigit() else name, []).append(name)
    kept = {base: sorted(runs) for base, runs in groups.items() if runs == [base] or len(runs) >= min_runs}
    shared = set.intersection(*(set(by_name[r]) for runs in kept.values() for r in runs)) if kept else set()
    slugs = [slug for slug in dict.fromkeys(suite.slug for suite, *_ in stored) if slug in shared]  # table order
    if not slugs:
        return [], {}
    return slugs, {
        base: np.array([[by_name[r][s] for s in slugs] for r in runs]) for base, runs in sorted(kept.items())
    }


def _aggregates(x: NDArray[np.float64]) -> NDArray[np.float64]:
    from rliable import metrics

    return np.array([metrics.aggregate_iqm(x), metrics.aggregate_mean(x), metrics.aggregate_optimality_gap(x)])


def aggregate_report(stored: Stored, out: Path, rung: str = "0.05") -> str:
    """Write the aggregate report of ``stored`` into ``out`` (see the module docstring); return its Markdown."""
    try:
        from rliable import library as rly
        from rliable import metrics
    except Exception as err:  # ImportError, or arch failing to import beside an incompatible pandas
        return f"Aggregate report not made: rliable cannot be imported here ({type(err).__name__}: {err}).\n"
    slugs, scores = score_matrices(stored, rung)
    if not scores:
        return ""

    def estimates(data: dict[str, Any], fn: Any) -> tuple[dict[str, Any], dict[str, Any]]:
        rs = np.random.RandomState(_SEED)  # arch's bootstrap takes a legacy generator
        with warnings.catch_warnings():  # arch 7 calls random_state deprecated, and rliable 1.2 passes it
            warnings.simplefilter("ignore", FutureWarning)
            return rly.get_interval_estimates(data, fn, reps=REPS, random_state=rs)

    points, intervals = estimates(scores, _aggregates)
    thresholds = np.linspace(0.0, 1.0, 21)
    # rliable's score-distribution profile (the share of runs x suites above each threshold), bootstrapped here
    # with a seeded generator (create_performance_profile takes none)
    profiles, profile_cis = estimates(scores, lambda x: np.array([np.mean(x > tau) for tau in thresholds]))
    # the probability that the best learned configuration (by IQM) improves on each other one: a bootstrap of
    # P(X > Y) costs seconds a pair, so pairs with the best only
    learned = sorted((n for n, x in scores.items() if x.shape[0] > 1), key=lambda n: -points[n][0])
    pairs = {f"{learned[0]},{other}": (scores[learned[0]], scores[other]) for other in learned[1:]}
    poi, poi_cis = estimates(pairs, metrics.probability_of_improvement) if pairs else ({}, {})
    data: dict[str, Any] = {
        "rung": rung,
        "suites": slugs,
        "reps": REPS,
        "aggregates": {
            name: {
                stat: {
                    "point": float(points[name][i]),
                    "low": float(intervals[name][0][i]),
                    "high": float(intervals[name][1][i]),
                }
                for i, stat in enumerate(("iqm", "mean", "optimality_gap"))
            }
            for name in scores
        },
        "probability_of_improvement": {
            pair: {"point": float(poi[pair]), "low": float(poi_cis[pair][0][0]), "high": float(poi_cis[pair][1][0])}
            for pair in pairs
        },
    }
    atomic_write_text(out / "aggregate.json", json.dumps(data, indent=1) + "\n")
    _figures(scores, points, intervals, thresholds, profiles, profile_cis, pairs, poi, poi_cis, out)
    lines = [
        f"Across the suites every policy ran ({', '.join(slugs)}), success at {rung} (runs = training seeds; "
        f"rliable, {REPS} stratified-bootstrap resamples, 95% intervals):",
        "",
        "| policy | runs | IQM [95% CI] | mean | optimality gap |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, x in scores.items():
        cells = [
            f"{a['point']:.2f} [{a['low']:.2f}, {a['high']:.2f}]"
            for a in (data["aggregates"][name][k] for k in ("iqm", "mean", "optimality_gap"))
        ]
        lines.append(f"| `{name}` | {x.shape[0]} | " + " | ".join(cells) + " |")
    if pairs:
        lines += [
            "",
            f"Probability of improvement of `{learned[0]}` over each other learned configuration [95% CI]:",
            "",
        ]
        lines += ["| configuration | P(" + learned[0] + " > it) |", "|---|---:|"]
        for pair, p in data["probability_of_improvement"].items():
            lines.append(f"| `{pair.split(',')[1]}` | {p['point']:.2f} [{p['low']:.2f}, {p['high']:.2f}] |")
    return "\n".join(lines) + "\n"


def _figures(
    scores: dict[str, NDArray[np.float64]],
    points: dict[str, Any],
    intervals: dict[str, Any],
    thresholds: NDArray[np.float64],
    profiles: dict[str, Any],
    profile_cis: dict[str, Any],
    pairs: dict[str, Any],
    poi: dict[str, Any],
    poi_cis: dict[str, Any],
    out: Path,
) -> None:
    """The three figures; none without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    names = list(scores)
    fig, axes = plt.subplots(1, 3, figsize=(12, 0.35 * len(names) + 1.5), sharey=True)
    for i, (ax, title) in enumerate(zip(axes, ("IQM", "mean", "optimality gap"), strict=True)):
        for y, name in enumerate(names):
            low, high = intervals[name][0][i], intervals[name][1][i]
            ax.barh(y, high - low, left=low, height=0.6, alpha=0.6)
            ax.plot([points[name][i]] * 2, [y - 0.3, y + 0.3], color="k")
        ax.set_title(title)
        ax.set_xlim(-0.02, 1.02)
    axes[0].set_yticks(range(len(names)), names, fontsize=7)
    fig.tight_layout()
    _save(fig, out / "aggregate_intervals.png", plt)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for name in names:
        ax.plot(thresholds, profiles[name], label=name)
        ax.fill_between(thresholds, profile_cis[name][0], profile_cis[name][1], alpha=0.2)
    ax.set_xlabel("success rate threshold tau (per run and suite)")
    ax.set_ylabel("share of runs x suites above tau")
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    _save(fig, out / "performance_profile.png", plt)
    if pairs:
        fig, ax = plt.subplots(figsize=(6.4, 0.3 * len(pairs) + 1.0))
        for y, pair in enumerate(pairs):
            ax.barh(y, poi_cis[pair][1][0] - poi_cis[pair][0][0], left=poi_cis[pair][0][0], height=0.6, alpha=0.6)
            ax.plot([poi[pair]] * 2, [y - 0.3, y + 0.3], color="k")
        ax.axvline(0.5, color="grey", linestyle="--")
        ax.set_yticks(range(len(pairs)), [p.replace(",", " > ") for p in pairs], fontsize=6)
        ax.set_xlabel("P(X > Y)")
        ax.set_xlim(0.0, 1.0)
        fig.tight_layout()
        _save(fig, out / "probability_of_improvement.png", plt)


def _save(fig: Any, path: Path, plt: Any) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
