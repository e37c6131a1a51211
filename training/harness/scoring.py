"""The benchmark's scoring rule: one record per episode, scored on the tolerance ladder, and their summary.

Every command that scores episodes (evaluate, leaderboard, robustness, stress, and the trainers that report
success) uses :func:`record_episode` and :func:`summarize`, so a success means the same thing everywhere.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import numpy as np

from underactuated_env.evaluation import Trajectory, settling_time

__all__ = ["LADDER", "EpisodeRecord", "ScoringRule", "against_t_star", "record_episode", "summarize"]

LADDER = ("0.1", "0.05", "0.01", "0.001")
"""The tolerance ladder every episode is scored at (rad and rad/s alike), from one rollout."""


@dataclass
class EpisodeRecord:
    """Outcome of one episode. Angles in rad, velocities in rad/s, times in s, u in rad/s^2."""

    episode: int
    seed: int
    start: list[float]
    goal: list[float]
    success: bool
    settling_time: float | None
    success_coarse: bool
    """The same test at ``coarse_tolerance`` (rad, rad/s)."""
    final_errors: list[float]
    control_effort: float
    """Integral of u^2 over the episode [rad^2/s^3]."""
    max_abs_u: float
    episode_return: float
    steps: int
    velocity_limit_exceeded: bool
    t_star: float | None = None
    """The episode's minimum time [s] from ``--t-star`` (an upper bound on the true minimum)."""
    settle_over_t_star: float | None = None
    settling_time_at: dict[str, float | None] = field(default_factory=dict)
    """Per rung of :data:`LADDER` (keys ``"0.1"`` ... ``"0.001"``): the settling time [s] at that tolerance
    (angles in rad and velocities in rad/s alike), or None where the episode did not settle and hold there."""
    closest_approach: float | None = None
    """The smallest, over the episode, of the largest of the four absolute errors (rad, rad/s)."""


def against_t_star(record: EpisodeRecord, t_star: float | None) -> EpisodeRecord:
    """``record`` with its episode's minimum time ``t_star`` [s] and ``settle / T*`` (None where either is)."""
    ratio = None if t_star is None or record.settling_time is None else record.settling_time / t_star
    return replace(record, t_star=t_star, settle_over_t_star=ratio)


class ScoringRule(Protocol):
    """What scoring reads from a configuration (:class:`training.harness.evaluate.EvalConfig` has it all)."""

    angle_tolerance: float
    """[rad]"""
    velocity_tolerance: float
    """[rad/s]"""
    coarse_tolerance: float
    """[rad and rad/s]"""
    hold: float
    """A success must have settled this long before the episode's end [s]."""


def record_episode(cfg: ScoringRule, i: int, seed: int, traj: Trajectory) -> EpisodeRecord:
    """The benchmark's scoring of episode ``i`` (reset with ``seed``): settling times at the success tolerances
    of ``cfg``, at its coarse tolerance and at every rung of :data:`LADDER`; an episode succeeds at a tolerance
    when it settled there (all four errors inside from then on) at least ``cfg.hold`` [s] before its end and
    never hit the velocity limit."""
    errors = traj.errors
    t_settle = settling_time(traj.times, errors, cfg.angle_tolerance, cfg.velocity_tolerance)
    t_coarse = settling_time(traj.times, errors, cfg.coarse_tolerance, cfg.coarse_tolerance)
    end = float(traj.times[-1])
    limit = traj.velocity_limit_exceeded
    dt = float(traj.times[1] - traj.times[0]) if len(traj.times) > 1 else 0.0
    ladder: dict[str, float | None] = {}
    for rung in LADDER:
        t = settling_time(traj.times, errors, float(rung), float(rung))
        ladder[rung] = t if t is not None and t <= end - cfg.hold and not limit else None
    worst = np.max(np.abs(errors), axis=1) if len(errors) else np.zeros(0)
    return EpisodeRecord(
        episode=i,
        seed=seed,
        start=traj.states[0].tolist(),
        goal=traj.goal.tolist(),
        success=t_settle is not None and t_settle <= end - cfg.hold and not limit,
        settling_time=t_settle,
        success_coarse=t_coarse is not None and t_coarse <= end - cfg.hold and not limit,
        final_errors=errors[-1].tolist(),
        control_effort=float(np.sum(traj.u**2) * dt),
        max_abs_u=float(np.max(np.abs(traj.u), initial=0.0)),
        episode_return=float(np.sum(traj.rewards)),
        steps=len(traj.u),
        velocity_limit_exceeded=traj.velocity_limit_exceeded,
        settling_time_at=ladder,
        closest_approach=float(worst.min()) if len(worst) else None,
    )


def summarize(records: Sequence[EpisodeRecord]) -> dict[str, Any]:
    """Aggregate figures; settling-time statistics over successful episodes only."""
    n = len(records)
    ok = [r for r in records if r.success]
    times = np.array([r.settling_time for r in ok], dtype=float)

    def stat(values: np.ndarray, q: float) -> float | None:
        return float(np.percentile(values, q)) if len(values) else None

    finals = np.abs(np.array([r.final_errors for r in records])) if n else np.zeros((0, 4))
    ratios = np.array([r.settle_over_t_star for r in ok if r.settle_over_t_star is not None], dtype=float)
    return {
        "episodes": n,
        "successes": len(ok),
        "success_rate": len(ok) / n if n else 0.0,
        "success_rate_coarse": sum(r.success_coarse for r in records) / n if n else 0.0,
        "settling_time_median": stat(times, 50),
        "settling_time_p90": stat(times, 90),
        "settling_time_max": float(times.max()) if len(times) else None,
        "final_abs_error_median": dict(zip(("e1", "e2", "dq1", "dq2"), np.median(finals, axis=0).tolist(), strict=True))
        if n
        else None,
        "control_effort_median": float(np.median([r.control_effort for r in records])) if n else None,
        "max_abs_u": float(max(r.max_abs_u for r in records)) if n else None,
        "return_mean": float(np.mean([r.episode_return for r in records])) if n else None,
        "velocity_limit_episodes": sum(r.velocity_limit_exceeded for r in records),
        "settle_over_t_star_median": stat(ratios, 50),
        "settle_over_t_star_p90": stat(ratios, 90),
        "success_rate_at": {
            k: sum(r.settling_time_at.get(k) is not None for r in records) / n if n else 0.0 for k in LADDER
        },
        "settling_time_median_at": {
            k: stat(np.array([t for r in records if (t := r.settling_time_at.get(k)) is not None], dtype=float), 50)
            for k in LADDER
        },
        "settle_over_t_star_median_at": {
            k: stat(
                np.array(
                    [t / r.t_star for r in records if (t := r.settling_time_at.get(k)) is not None and r.t_star],
                    dtype=float,
                ),
                50,
            )
            for k in LADDER
        },
        "closest_approach_median": stat(
            np.array([r.closest_approach for r in records if r.closest_approach is not None], dtype=float), 50
        ),
    }
