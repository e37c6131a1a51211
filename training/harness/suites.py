"""The benchmark's suites, as data, and the one sampler of their problems that trainers draw from.

A suite is an env id and the env arguments that shape its starts and goals; its seeded episodes are what
every policy is scored on (:mod:`training.harness.leaderboard`). Trainers that draw problems themselves,
without an env (the cycle clone's DAgger loop), draw them with :func:`draw_problems`, which follows the
same distributions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from underactuated_env.dynamics import wrap_angle

__all__ = ["BASELINES", "NEAR_GOALS", "PAPER_GOAL", "RANDOM_GOALS", "SUITES", "Suite", "draw_problems", "suite_named"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Suite:
    """A set of seeded episodes: an env id and the kwargs that shape its starts and goals."""

    name: str
    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    @property
    def slug(self) -> str:
        """The suite's folder name: ``random-goals``, ``paper-goal``, ``near-goals``."""
        return self.name.replace(" ", "-")


RANDOM_GOALS = Suite("random goals", "Underactuated2R-v0")
"""The task: angles uniform on [-pi, pi), speeds uniform within the env's ``init_velocity_range`` (0.5 rad/s),
goals anywhere."""
PAPER_GOAL = Suite("paper goal", "Underactuated2RPaper-v0")
"""The paper's Sect. 4.3 arm (K = 0.5) and fixed goal q1 = 0, q2 = pi/4 rad, from random starts."""
NEAR_GOALS = Suite("near goals", "Underactuated2R-v0", {"goal_range": 0.3, "init_velocity_range": 0.0})
"""Goals within 0.3 rad of a start at rest: the easy end, where learned agents can show what they learned."""
SUITES = (RANDOM_GOALS, PAPER_GOAL, NEAR_GOALS)
"""The benchmark's suites, in table order."""

BASELINES = ("reference", "optimal", "arcs", "paper", "zero", "random")
"""The registered policies every suite runs (table order), beside the committed agents."""

_RANDOM_SPEED = 0.5
"""``init_velocity_range`` [rad/s] of the random-goals suite (the env's default)."""


def suite_named(name: str) -> Suite:
    """The suite called ``name`` (its name or slug).

    Raises:
        ValueError: naming the suites there are.
    """
    for suite in SUITES:
        if name in (suite.name, suite.slug):
            return suite
    raise ValueError(f"unknown suite {name!r}: expected one of {', '.join(s.slug for s in SUITES)}")


def draw_problems(rng: np.random.Generator, n: int, near_fraction: float = 0.0) -> tuple[FloatArray, FloatArray]:
    """``n`` problems as the suites draw them: starts in the goal's frame ``(n, 4)`` (``e1, q2, dq1, dq2``
    [rad, rad/s], ``e1`` the base's error) and elbow goals ``(n,)`` [rad].

    Each problem is from :data:`NEAR_GOALS` with probability ``near_fraction`` (both errors within its
    ``goal_range`` of a start at rest), else from :data:`RANDOM_GOALS` (angles uniform, speeds within 0.5 rad/s).
    """
    if not 0.0 <= near_fraction <= 1.0:
        raise ValueError(f"near_fraction must lie in [0, 1], got {near_fraction!r}")
    near_range = float(NEAR_GOALS.env_kwargs["goal_range"])
    near = rng.random(n) < near_fraction
    q2 = rng.uniform(-math.pi, math.pi, n)
    off = rng.uniform(-near_range, near_range, (n, 2))
    e1 = np.where(near, -off[:, 0], rng.uniform(-math.pi, math.pi, n))
    g2 = np.where(near, wrap_angle(q2 + off[:, 1]), rng.uniform(-math.pi, math.pi, n))
    v = np.where(near[:, None], 0.0, rng.uniform(-_RANDOM_SPEED, _RANDOM_SPEED, (n, 2)))
    return np.stack([e1, q2, v[:, 0], v[:, 1]], -1), g2
