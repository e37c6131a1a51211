"""Where the planner finds no maneuver, the reference steers: the real-time controller's fallback.

The bang-bang planner (:mod:`controllers.arcs`, a few arcs within the speed bound) finds no maneuver from
some states of some arms: on a weakly coupled arm (K = 0.1) the elbow moves so little per cycle that no
short maneuver reaches a distant goal, and on a strongly coupled one (K = 5) the elbow runs into the speed
bound within a fraction of a second. Holding the base there does not help (it never reaches the goal, and on
a strongly coupled arm the hold's full input drives the elbow through the velocity limit). So a row whose
fresh plan failed outside the hold radius is handed to the paper's three-phase controller (a
:class:`~controllers.three_phase.ThreePhaseController` built for the same arm), which steers it closer; the
planner tries again every :data:`RETRY_TIME` and takes the row back as soon as it finds a maneuver. A plan that fails
for a moment (a few periods of a nominal episode, at low speed) is not handed over: the planner holds and
tries again each period for up to :data:`GRACE_TIME`, unless a joint moves faster than :data:`GUIDE_SPEED` or
the arm is stiff (:data:`GUIDE_GAIN`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from controllers.three_phase import ThreePhaseController

__all__ = ["GRACE_TIME", "GUIDE_GAIN", "GUIDE_SPEED", "RETRY_TIME", "Guide"]

RETRY_TIME = 0.5
"""[s]: how long a row stays with the reference after a failed fresh plan before the planner tries again."""
GRACE_TIME = 0.5
"""[s]: how long the planner holds and re-plans every period before a row is handed over (on the random-goal
suite's 50 episodes from seed 1000, the longest run of failed plans was 0.4 s)."""
GUIDE_SPEED = 0.4
"""Fraction of ``max_velocity``: above it a row whose plan failed is handed over at once (those 50 episodes'
failed plans came at joint speeds up to 0.3 of it)."""
GUIDE_GAIN = 2.0
"""On an arm whose elbow gain ``|1 + K cos q2|`` (the elbow's acceleration per unit base input) can exceed this
(``1 + K > GUIDE_GAIN``) a failed plan is handed over at once, without the grace: holding with the full input
there builds the elbow's momentum past what braking can take (K = 5: the velocity limit within 0.5 s). The
nominal arm (K = 0.5) never reaches it."""


class Guide:
    """Per row of a batch: whether the reference steers it, for how many more periods before the planner tries
    again, and the row's reference controller (built by ``make`` when the row is handed over, dropped when
    the planner takes it back). ``retry``: periods between the planner's attempts while guided; ``grace``:
    failed plans in a row before a slow row is handed over (both >= 1)."""

    def __init__(self, make: Callable[[], ThreePhaseController], retry: int, grace: int) -> None:
        self.make = make
        self.retry = max(1, int(retry))
        self.grace = max(1, int(grace))
        self._failures = np.zeros(0, dtype=np.int64)
        self.guided = np.zeros(0, dtype=bool)
        self._wait = np.zeros(0, dtype=np.int64)
        self._controllers: list[ThreePhaseController | None] = []

    def begin(self, n: int, start: NDArray[np.bool_]) -> NDArray[np.bool_]:
        """Start a period of ``n`` rows (``start``: rows beginning an episode, handed back to the planner);
        returns the rows the planner must leave alone this period (guided and not yet due to try)."""
        if len(self.guided) != n:
            self.guided = np.zeros(n, dtype=bool)
            self._wait = np.zeros(n, dtype=np.int64)
            self._failures = np.zeros(n, dtype=np.int64)
            self._controllers = [None] * n
        for j in np.flatnonzero(start & self.guided):
            self._release(int(j))
        self._failures[start] = 0
        waiting = self.guided & (self._wait > 0)
        self._wait[waiting] -= 1
        return waiting

    def settle(
        self, tried: NDArray[np.bool_], flying: NDArray[np.bool_], failed: NDArray[np.bool_], fast: NDArray[np.bool_]
    ) -> None:
        """After the planner's period: guided rows it ``tried`` and is now ``flying`` a maneuver for go back to
        it. A row the planner holds because its fresh plan ``failed`` is handed to the reference once that has
        happened :attr:`grace` periods in a row, or at once where it moves ``fast`` (the hold's full input would
        drive a stiff arm's elbow through the velocity limit). Guided rows it tried without a maneuver (inside
        its hold radius, say: the reference finishes its steering) stay with the reference. Either way the
        planner tries again in :attr:`retry` periods."""
        for j in np.flatnonzero(tried & flying & self.guided):
            self._release(int(j))
        self._failures = np.where(failed & ~self.guided, self._failures + 1, 0)
        handed = failed & ~self.guided & ((self._failures >= self.grace) | fast)
        again = handed | (tried & self.guided)
        self.guided |= handed
        self._wait[again] = self.retry - 1

    def actions(self, observations: NDArray[np.float64], actions: NDArray[np.float32]) -> NDArray[np.float32]:
        """``actions (B, 1)`` with the guided rows' replaced by their reference's action at ``observations (B,
        10)``; a row's reference starts its episode at the period the row was handed over."""
        for j in map(int, np.flatnonzero(self.guided)):
            controller = self._controllers[j]
            first = controller is None
            if controller is None:
                controller = self._controllers[j] = self.make()
            action, _ = controller.predict(observations[j], episode_start=np.array([first]) if first else None)
            actions[j] = action
        return actions

    def _release(self, j: int) -> None:
        self.guided[j] = False
        self._wait[j] = 0
        self._controllers[j] = None
