"""Bang-bang shooting (controllers.arcs) and the expert built on it (controllers.arc_expert): maneuvers
checked on DOP853 and on the env's integrator, the zero-order-hold inputs, and the expert's closed loop."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.arc_expert import ArcExpert, ExpertConfig, goal_frame
from controllers.arcs import ArcConfig, advance, final_state, first_input, polish, sampled_inputs, solve
from underactuated_env import dynamics, integrator
from underactuated_env.dynamics import wrap_angle

K, DT = 0.5, 0.025
PAPER_START = np.array([[0.0, math.pi / 8, 0.0, 0.23]])
PAPER_GOAL2 = np.array([math.pi / 4])


def _dop853_arcs(start: np.ndarray, sign: float, durations: np.ndarray, level: float) -> np.ndarray:
    """The bang-bang maneuver integrated arc by arc by DOP853 at 1e-12 (an independent integrator)."""
    x = np.asarray(start, dtype=float)
    for k, d in enumerate(durations):
        u = sign * level * (1.0 if k % 2 == 0 else -1.0)
        if d > 0:
            sol = solve_ivp(
                lambda t, y, u=u: dynamics.reduced_rhs(y, u, K), (0.0, d), x, method="DOP853", rtol=1e-12, atol=1e-12
            )
            x = sol.y[:, -1]
    return x


@pytest.fixture(scope="module")
def random_problems() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(123)
    n = 8
    start = np.stack(
        [
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-0.5, 0.5, n),
            rng.uniform(-0.5, 0.5, n),
        ],
        -1,
    )
    return start, rng.uniform(-np.pi, np.pi, n)


@pytest.fixture(scope="module")
def solved(random_problems: tuple[np.ndarray, np.ndarray]):  # type: ignore[no-untyped-def]
    start, goal2 = random_problems
    return solve(start, goal2, K, seed=0)


def test_continuous_rollout_converges_to_dop853_at_fourth_order() -> None:
    rng = np.random.default_rng(0)
    start = np.array([0.3, -1.2, 0.4, -0.2])
    durations = rng.uniform(0.1, 0.6, 6)
    x = _dop853_arcs(start, 1.0, durations, ArcConfig().level)
    expected = np.array([wrap_angle(x[0]), wrap_angle(x[1]), x[2], x[3]])
    miss = []
    for n in (10, 20, 40):
        errors = final_state(start[None], np.array([0.0]), np.array([1.0]), durations[None], K, ArcConfig(substeps=n))
        miss.append(np.abs(errors[0] - expected).max())
    assert miss[0] < 1e-3
    assert 10 < miss[0] / miss[1] < 24 and 10 < miss[1] / miss[2] < 24  # RK4: 16x per halving


def test_solved_maneuvers_refitted_on_the_grid_land_on_dop853(solved, random_problems) -> None:  # type: ignore[no-untyped-def]
    """The planned maneuvers, re-fitted as the env applies them and replayed period by period on DOP853
    (an independent integrator), land on the goal at rest."""
    start, goal2 = random_problems
    assert solved.ok.sum() >= 6  # a local method: most random problems, not all
    assert np.all(np.isinf(solved.T[~solved.ok])) and np.all((solved.T[solved.ok] > 0.5) & (solved.T[solved.ok] < 8))
    rows = np.flatnonzero(solved.ok)
    d, err, _ = polish(start[rows], goal2[rows], solved.sign[rows], solved.durations[rows], K, ArcConfig(), 8, dt=DT)
    assert np.all(err < 1e-7)
    steps = int(np.ceil(d.sum(-1).max() / DT)) + 2
    u = sampled_inputs(solved.sign[rows], d, ArcConfig().level, DT, steps)
    for i, row in enumerate(rows):
        x = start[row].copy()
        for j in range(steps):
            sol = solve_ivp(
                lambda t, y, uj=u[i, j]: dynamics.reduced_rhs(y, uj, K),
                (0.0, DT),
                x,
                method="DOP853",
                rtol=1e-12,
                atol=1e-12,
            )
            x = sol.y[:, -1]
        miss = [wrap_angle(x[0]), wrap_angle(x[1] - goal2[row]), x[2], x[3]]
        assert np.abs(miss).max() < 1e-6


def test_paper_case_takes_about_the_minimum_time() -> None:
    """The paper's Sect. 4.3 case: the CasADi solver's minimum is 2.0 s (tests/test_optimal.py); a short
    local solution here is no shorter than that physics allows and not much longer."""
    arcs = solve(PAPER_START, PAPER_GOAL2, K, seed=0)
    assert arcs.ok[0]
    assert 1.9 < arcs.T[0] < 2.6


def test_sampled_inputs_average_the_bang_bang_profile() -> None:
    sign, durations = np.array([1.0, -1.0]), np.array([[0.03, 0.05, 0.0125, 0.0], [0.05, 0.025, 0.1, 0.02]])
    u = sampled_inputs(sign, durations, 10.0, DT, 12)
    # the total impulse of each row is the profile's, and no period exceeds the level
    impulse = (sign[:, None] * 10.0 * np.array([1.0, -1.0, 1.0, -1.0])[None] * durations).sum(-1)
    assert np.allclose(u.sum(-1) * DT, impulse, atol=1e-12)
    assert np.abs(u).max() <= 10.0 + 1e-12
    # switches on the grid give the pure levels; after the maneuver the input is zero
    assert np.allclose(u[1], [-10, -10, 10, -10, -10, -10, -10, 8, 0, 0, 0, 0], atol=1e-9)
    assert np.allclose(u[0, :4], [(0.025 * 10) / DT * 1.0, (0.005 * 10 - 0.02 * 10) / DT, -10.0, 3.0])
    assert np.allclose(first_input(sign, durations, 10.0, DT), u[:, 0])


def test_advance_shifts_the_plan_by_one_period() -> None:
    rng = np.random.default_rng(5)
    sign, durations = np.where(rng.random(6) < 0.5, 1.0, -1.0), rng.uniform(0.0, 0.08, (6, 5))
    later_sign, later = advance(sign, durations, DT)
    assert np.allclose(later.sum(-1), np.maximum(durations.sum(-1) - DT, 0.0))
    u = sampled_inputs(sign, durations, 9.8, DT, 20)
    assert np.allclose(sampled_inputs(later_sign, later, 9.8, DT, 19), u[:, 1:], atol=1e-9)


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match="finite"):
        solve(np.array([[0.0, np.nan, 0.0, 0.0]]), np.array([0.0]), K)
    with pytest.raises(ValueError, match="one entry per state"):
        solve(np.zeros((2, 4)), np.zeros(3), K)
    with pytest.raises(ValueError, match="exceeds u_max"):
        ArcExpert(K, DT, 5.0)


def test_label_is_a_function_of_the_observation() -> None:
    env = gym.make("Underactuated2R-v0")
    obs = np.stack([env.reset(seed=s)[0] for s in range(3)])
    expert = ArcExpert.from_env(env)
    first = expert.label(obs)
    expert.predict(obs[::-1], episode_start=np.ones(3, dtype=bool))  # a stateful call in between
    assert np.array_equal(expert.label(obs), first)
    # and of that row alone: the random starts are the same for every row, so the batch changes no label
    assert np.array_equal(np.concatenate([expert.label(o[None]) for o in obs]), first)
    assert np.abs(first).max() <= 1.0
    state, goal2 = goal_frame(obs[-1])
    base: Any = env.unwrapped  # last reset: seed 2
    assert state[0, 0] == pytest.approx(wrap_angle(base.state[0] - base.goal[0]), abs=1e-6)
    assert np.allclose(state[0, 1:], base.state[1:], atol=1e-5)
    assert goal2[0] == pytest.approx(base.goal[1], abs=1e-6)


@pytest.mark.slow
def test_expert_settles_and_holds_at_1e_3() -> None:
    """Closed loop on single envs: every episode settles to 1e-3 and stays there, within the speed limit."""
    envs = [gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=2000) for _ in range(4)]
    obs = np.stack([e.reset(seed=4100 + i)[0] for i, e in enumerate(envs)])
    expert = ArcExpert.from_env(envs[0], seed=1)
    start = np.ones(4, dtype=bool)
    worst_late = np.zeros(4)
    for j in range(800):  # 20 s
        action, _ = expert.predict(obs, episode_start=start)
        start[:] = False
        out = [e.step(action[i]) for i, e in enumerate(envs)]
        assert not any(o[2] for o in out)  # no velocity-limit ending (nor success: terminate_on_success off)
        obs = np.stack([o[0] for o in out])
        if j >= 480:  # from 12 s on (the 200 seeded episodes of the docs settle within 8.4 s)
            worst_late = np.maximum(worst_late, [np.abs(o[4]["errors"]).max() for o in out])
    assert np.all(worst_late < 1e-3)


def test_holds_inside_the_radius_only_without_elbow_momentum() -> None:
    expert = ArcExpert(K, DT, 10.0, ExpertConfig(hold_radius=0.01, hold_drift=1e-6))
    q2, dq1 = 1.0, 0.002
    still = np.array([[0.004, q2, dq1, -(1 + K * math.cos(q2)) * dq1]])  # momentum (1 + K cos q2) dq1 + dq2 = 0
    u = expert.inputs(still, np.array([q2]), np.array([True]))
    assert u[0] == pytest.approx(-0.4 / DT * (dq1 + 0.004 / 0.25))
    assert expert.plan is not None and expert.plan[1].sum() == 0.0  # no maneuver
    drifting = still + np.array([[0.0, 0.0, 0.0, 1e-4]])  # the hold could not stop this elbow: fly again
    expert.inputs(drifting, np.array([q2]), np.array([True]))
    assert expert.plan[1].sum() > 0.5


def test_max_refly_bounds_the_maneuvers_flown_for_momentum_alone() -> None:
    q2, dq1 = 1.0, 0.002
    drifting = np.array([[0.004, q2, dq1, -(1 + K * math.cos(q2)) * dq1 + 1e-4]])
    never = ArcExpert(K, DT, 10.0, ExpertConfig(hold_radius=0.01, hold_drift=1e-6, max_refly=0))
    u = never.inputs(drifting, np.array([q2]), np.array([True]))
    assert never.plan is not None and never.plan[1].sum() == 0.0  # holds at once
    assert u[0] == pytest.approx(-0.4 / DT * (dq1 + 0.004 / 0.25))


@pytest.mark.slow
def test_under_an_input_bias_it_stops_reflying_and_holds() -> None:
    """A small constant input error keeps the elbow moving after every landing; the expert flies at most
    max_refly maneuvers from inside the radius for that, then holds near the goal."""
    expert = ArcExpert(K, DT, 10.0, ExpertConfig(max_refly=1))
    x, g2 = np.array([[0.004, 1.0, 0.0, 1e-4]]), np.array([1.0])
    begun, flying_before, start = 0, False, np.array([True])
    for _ in range(300):  # 7.5 s
        u = expert.inputs(x, g2, start)
        start[:] = False
        assert expert.plan is not None
        flying = bool(expert.plan[1].sum() > 0)
        begun += flying and not flying_before
        flying_before = flying
        x = integrator.step(x, u + 0.005, np.array([K]), DT)
    assert 1 <= begun <= 2  # the first maneuver (for the momentum) and at most one more
    assert not flying and np.abs([x[0, 0], x[0, 1] - g2[0]]).max() < 0.01
