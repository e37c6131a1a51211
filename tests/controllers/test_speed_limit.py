"""The reference keeps both joint speeds below ``speed_margin * max_velocity`` on stiff and strong arms."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from controllers import ControllerConfig, ThreePhaseController
from controllers.three_phase.cycles import CycleModel
from controllers.three_phase.planners import ModelPlanner
from controllers.three_phase.search import peak_base_speed
from underactuated_env import integrator
from underactuated_env.evaluation import goal_errors, rollout, settling_time


def test_peak_base_speed_is_the_largest_dq1_of_the_simulated_cycle() -> None:
    """dq1 is the integral of u: the peak predicted from the segment values equals the stepped one."""
    model = CycleModel(K=2.0, dt=0.025)
    rng = np.random.default_rng(3)
    for T2 in (0.4, 1.0, 2.0):
        for a8, a4 in zip(rng.uniform(-9, 9, 6).tolist(), rng.uniform(-4, 4, 6).tolist(), strict=True):
            s = np.array([0.0, 0.8, 0.0, 0.2])
            peak = 0.0
            for u in model.inputs(T2, a8, a4):
                s = integrator.step(s, float(u), 2.0, 0.025)
                peak = max(peak, abs(float(s[2])))
            assert peak_base_speed(a8, a4)[0] * T2 == pytest.approx(peak, rel=1e-9)


@pytest.mark.parametrize(("K", "e1", "w"), [(5.0, 2.9, 0.4), (2.0, -3.1, -0.5), (0.5, 3.0, 0.5)])
def test_alignment_lands_on_the_goal_below_the_speed_limit(K: float, e1: float, w: float) -> None:
    """A time-optimal alignment over ~3 rad at 9.5 rad/s^2 peaks near 5.4 rad/s in q1, and the elbow follows
    at up to (1 + K) times that; the chosen plan keeps both below the limit and still lands q1 at rest."""
    limit = 8.0
    planner = ModelPlanner(ControllerConfig(), CycleModel(K, 0.025), 9.5, speed_limit=limit)
    plan = planner.alignment(e1, w, 1.0, -0.3)
    s = np.array([e1, 1.0, w, -0.3])
    peak = 0.0
    for u in plan:
        s = integrator.step(s, float(u), K, 0.025)
        peak = max(peak, float(np.max(np.abs(s[2:]))))
    assert peak <= limit
    assert abs(s[0]) < 1e-9 and abs(s[2]) < 1e-9


def test_unlimited_planner_keeps_the_fastest_alignment() -> None:
    """Without a limit nothing changes: at K = 5 the plain choice exceeds 8 rad/s (the limit above matters)."""
    planner = ModelPlanner(ControllerConfig(), CycleModel(5.0, 0.025), 9.5)
    plan = planner.alignment(2.9, 0.4, 1.0, -0.3)
    peak = CycleModel(5.0, 0.025).peak_speeds(np.array([2.9, 1.0, 0.4, -0.3]), plan[None, :])[0]
    assert peak > 8.0


@pytest.mark.slow
@pytest.mark.parametrize(("kwargs", "seed"), [({"K": 5.0}, 7001), ({"K": 5.0}, 7004), ({"u_max": 30.0}, 7001)])
def test_reference_never_reaches_the_velocity_limit_on_strong_arms(kwargs: dict[str, Any], seed: int) -> None:
    """Episodes that ended on the velocity limit before the limit was planned for (alignment at K = 5, a
    30 rad/s^2 input): the speeds stay below 0.8 max_velocity and the arm settles."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=8000, **kwargs)
    ctrl = ThreePhaseController.from_env(env, robust=False)
    traj = rollout(env, ctrl, seed=seed)
    assert not traj.velocity_limit_exceeded
    assert float(np.max(np.abs(traj.states[:, 2:]))) <= ctrl.config.speed_margin * ctrl.max_velocity
    final = goal_errors(traj.states[-1], traj.goal)
    assert np.all(np.abs(final) < 1e-3)


@pytest.mark.slow
def test_weak_coupling_stalls_end_in_a_patient_coast_not_a_livelock() -> None:
    """K = 0.1 (eq. 9's braking is 25x weaker than at K = 0.5), seed 7004: approaches stalled inside the
    contraction region and went out and back in for the whole of 600 s. After ``patient_after`` such
    reversals a later stall coasts in (about 30 s) and the arm settles (146 s); with the patience off it
    has not settled at 200 s (nor at 600 s). The undershoot boost and the entry floor, the defaults that
    came later, are off here so that the patient coast alone is tested; with them it settles too."""

    def run(**config: Any) -> tuple[np.ndarray, np.ndarray, ThreePhaseController]:
        env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=8000, K=0.1)
        ctrl = ThreePhaseController.from_env(env, **config, robust=False)
        traj = rollout(env, ctrl, seed=7004)
        errors = np.abs(goal_errors(traj.states, traj.goal))
        return errors, traj.times, ctrl

    alone = {"undershoot_boost": 1.0, "entry_floor": False}
    errors, times, patient = run(**alone)
    assert any("slow coast" in r.detail for r in patient.history)
    t = settling_time(times, errors)
    assert t is not None and t < 190.0
    errors, times, _ = run(patient_coast=1e-6, **alone)
    assert settling_time(times, errors) is None
    errors, times, _ = run()
    t = settling_time(times, errors)
    assert t is not None and t < 190.0
