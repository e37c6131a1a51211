"""Goals next to q2 = +-pi/2: the substitute goal and the slow slide of the base (controllers.three_phase.slide)."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from controllers import ControllerConfig, ThreePhaseController
from controllers.alignment import bang_bang_alignment
from controllers.three_phase.cycles import CycleModel
from controllers.three_phase.slide import substitute_goal
from underactuated_env import integrator
from underactuated_env.evaluation import goal_errors, rollout, settling_time


@pytest.mark.parametrize("g2", [-math.pi / 2 + 1.6e-4, math.pi / 2 - 2.3e-4, -math.pi / 2 - 8e-4, math.pi / 2 + 5e-3])
def test_the_slide_from_rest_at_the_substitute_lands_on_the_goal(g2: float) -> None:
    """Stepped on the env's integrator (not the planner's coarser simulation): the base slides back to its
    goal at rest, the elbow follows onto its goal, and what is left in dq2 is second order (below 1e-5)."""
    cfg = ControllerConfig()
    goal = np.array([0.3, g2])
    sub = substitute_goal(goal, cfg, CycleModel(0.5, 0.025))
    assert sub is not None
    assert abs(sub[1] - g2) == pytest.approx(cfg.slide_offset, rel=0.1)
    assert abs(math.remainder(sub[1], math.pi / 2)) > abs(math.remainder(g2, math.pi / 2))  # farther from the line
    s = np.array([sub[0], sub[1], 0.0, 0.0])
    for u in bang_bang_alignment(math.remainder(sub[0] - goal[0], 2 * math.pi), 0.0, cfg.slide_input, 0.025):
        s = integrator.step(s, float(u), 0.5, 0.025)
    e = goal_errors(s, goal)
    assert abs(e[0]) < 1e-9 and abs(e[2]) < 1e-9
    assert abs(e[1]) < 1e-5 and abs(e[3]) < 1e-5


@pytest.mark.parametrize("g2", [1.0, 3e-4, math.pi - 2e-4, -math.pi / 2 + 0.02, math.pi / 2])
def test_goals_with_a_wide_region_or_on_a_line_get_no_substitute(g2: float) -> None:
    assert substitute_goal(np.array([0.3, g2]), ControllerConfig(), CycleModel(0.5, 0.025)) is None
    assert substitute_goal(np.array([0.3, -1.5706]), ControllerConfig(slide_depth=0.0), CycleModel(0.5, 0.025)) is None


@pytest.mark.slow
def test_goal_1_6e_4_from_the_line_settles_through_the_slide_and_not_without_it() -> None:
    """Stress-matrix seed 7000, goal q2 = -pi/2 + 1.57e-4: without the slide the arm coasts at the 1e-3 rad/s
    entry-speed floor through the strip and never stops; with it, it holds on the goal."""
    goal = [0.4412784917493622, -1.570639028828344]

    def run(**config: Any) -> tuple[float | None, ThreePhaseController]:
        env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=8000)
        ctrl = ThreePhaseController.from_env(env, **config, robust=False)
        traj = rollout(env, ctrl, seed=7000, options={"goal": goal})
        return settling_time(traj.times, goal_errors(traj.states, traj.goal)), ctrl

    t, ctrl = run()
    assert t is not None and t < 190.0
    assert any(r.detail == "slide to the goal next to the singular line" for r in ctrl.history)
    t, _ = run(slide_depth=0.0)
    assert t is None
