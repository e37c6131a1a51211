"""The three-phase reference controller: interface, alignment, the paper's case, global use, robustness."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy.optimize import linprog

import underactuated_env
from controllers import ControllerConfig, ThreePhaseController, bang_bang_alignment
from controllers.alignment import continuous_minimum_time
from controllers.cases.paper_case import PAPER_START
from controllers.cases.paper_case import run as run_paper_case
from controllers.three_phase import PAPER_CONFIG, PhaseRecord
from underactuated_env.evaluation import goal_errors, rollout, settling_time
from underactuated_env.task import state_to_obs

DT = underactuated_env.DEFAULT_DT


def run_episode(
    seed: int,
    seconds: float,
    options: dict[str, Any] | None = None,
    env_kwargs: dict[str, Any] | None = None,
    controller_K: float | None = None,
    perturb: Callable[[int, np.ndarray], None] | None = None,
    **config: Any,
) -> tuple[np.ndarray, np.ndarray, ThreePhaseController]:
    """Closed loop on Underactuated2R-v0; ``perturb(step, state)`` may edit the plant state in place."""
    env = gym.make(
        "Underactuated2R-v0", terminate_on_success=False, max_episode_steps=round(seconds / DT), **(env_kwargs or {})
    )
    ctrl = ThreePhaseController.from_env(env, **config, robust=False)
    if controller_K is not None:
        ctrl = ThreePhaseController(controller_K, ctrl.dt, ctrl.u_max, ctrl.config)
    traj = rollout(env, ctrl, seed=seed, options=options, perturb=perturb)
    return traj.states, traj.goal, ctrl


def settle(states: np.ndarray, goal: np.ndarray) -> float | None:
    return settling_time(np.arange(len(states), dtype=np.float64) * DT, goal_errors(states, goal))


# --------------------------------------------------------------------------- alignment


def test_bang_bang_alignment_is_exact_and_time_optimal() -> None:
    rng = np.random.default_rng(0)
    u_max = 9.5
    for _ in range(40):
        e, w = rng.uniform(-np.pi, np.pi), rng.uniform(-2, 2)
        u = bang_bang_alignment(e, w, u_max, DT)
        q, v = e, w
        for uk in u:  # the env's exact ZOH double integrator
            q, v = q + v * DT + 0.5 * uk * DT * DT, v + uk * DT
        assert abs(q) < 1e-12 and abs(v) < 1e-12
        assert np.max(np.abs(u)) <= u_max
        # one step fewer is infeasible: an independent LP finds no input sequence
        n = len(u) - 1
        if n >= 1:
            c = n - np.arange(n) - 0.5
            A_eq = np.vstack([np.ones(n) * DT, c * DT * DT])
            b_eq = np.array([-w, -(e + n * DT * w)])
            res = linprog(np.zeros(n), A_eq=A_eq, b_eq=b_eq, bounds=[(-u_max, u_max)] * n, method="highs")
            assert res.status == 2  # infeasible
        assert len(u) * DT >= continuous_minimum_time(e, w, u_max) - 1e-9


@pytest.mark.parametrize("alignment", ["bang_bang", "paper"])
def test_alignment_lands_q1_on_goal_without_drift(alignment: str) -> None:
    """Both alignment laws end with q1 on its goal at rest, then q1 stays there between cycles."""
    states, goal, ctrl = run_episode(
        3, 12.0, options={"state": [2.0, 0.5, 0.4, 0.0], "goal": [-1.0, 0.7]}, alignment=alignment
    )
    records = [r for r in ctrl.history if r.phase != "alignment"]
    assert records, "alignment never finished"
    first = round(records[0].time / DT)
    e = goal_errors(states, goal)
    assert abs(e[first, 0]) < 1e-6 and abs(e[first, 2]) < 1e-6
    if alignment == "bang_bang":
        # a single planned segment, time-optimal for one of the candidate input bounds: no chattering
        aligned = [r for r in ctrl.history[: ctrl.history.index(records[0])] if r.phase == "alignment"]
        assert len(aligned) == 1
        lengths = [
            len(bang_bang_alignment(float(e[0, 0]), float(e[0, 2]), f * ctrl.a_max, DT)) for f in (1, 0.6, 0.35, 0.2)
        ]
        assert round(aligned[0].duration / DT) in lengths


# --------------------------------------------------------------------------- interface


def test_predict_single_and_batched_match_independent_controllers() -> None:
    envs = [gym.make("Underactuated2R-v0") for _ in range(3)]
    obs = np.stack([env.reset(seed=s)[0] for s, env in enumerate(envs)])
    batched = ThreePhaseController.from_env(envs[0], robust=False)
    singles = [ThreePhaseController.from_env(envs[0], robust=False) for _ in envs]
    for _ in range(120):
        a_batch, state = batched.predict(obs, deterministic=True)
        assert a_batch.shape == (3, 1) and a_batch.dtype == np.float32 and state is None
        a_single = np.stack([c.predict(o)[0] for c, o in zip(singles, obs, strict=True)])
        assert a_single.shape == (3, 1)
        np.testing.assert_array_equal(a_batch, a_single)
        obs = np.stack([env.step(a)[0] for env, a in zip(envs, a_batch, strict=True)])


def _records(history: list[PhaseRecord]) -> list[tuple[object, ...]]:
    return [(r.time, r.phase, r.detail, r.state.tolist(), r.goal.tolist(), r.duration) for r in history]


def test_batched_predict_with_episode_starts_matches_one_controller_per_env() -> None:
    """The native vector env with autoresets: batched predict == an independent controller per env."""
    envs = gym.make_vec(
        "Underactuated2R-v0", num_envs=4, vectorization_mode="vector_entry_point", max_episode_steps=150
    )
    obs, _ = envs.reset(seed=3)
    base = envs.unwrapped
    batched = ThreePhaseController(base.K, base.dt, base.u_max)  # type: ignore[attr-defined]
    singles = [ThreePhaseController(base.K, base.dt, base.u_max) for _ in range(4)]  # type: ignore[attr-defined]
    starts, pending = np.ones(4, dtype=bool), np.zeros(4, dtype=bool)
    replans = restarts = 0
    for _ in range(400):
        actions, _ = batched.predict(obs, episode_start=starts)
        assert actions.shape == (4, 1) and actions.dtype == np.float32
        expected = [c.predict(o, episode_start=np.array([f]))[0] for c, o, f in zip(singles, obs, starts, strict=True)]
        np.testing.assert_array_equal(actions, np.stack(expected))
        replans += sum(c._episodes[0].cursor == 1 for c in singles)  # planned anew at this step
        obs, _, terminated, truncated, _ = envs.step(actions)
        # NEXT_STEP autoreset: the step after a done returns the reset observation, a new episode
        starts, pending = pending, terminated | truncated
        restarts += int(starts.sum())
    assert replans > 25 and restarts >= 8  # plans ran out and were made anew many times, episodes restarted
    assert _records(batched.history) == _records(singles[0].history)
    assert all(ep.history == [] for ep in batched._episodes[1:])  # only env 0's history is kept


def test_switching_between_single_and_batched_observations_keeps_the_plan() -> None:
    env = gym.make("Underactuated2R-v0")
    obs, _ = env.reset(seed=4)
    plain, mixed = ThreePhaseController.from_env(env, robust=False), ThreePhaseController.from_env(env, robust=False)
    for t in range(800):
        expected, _ = plain.predict(obs)
        batched = (t // 7) % 2 == 1  # alternate runs of (10,) and (1, 10) observations
        action, _ = mixed.predict(obs[None, :]) if batched else mixed.predict(obs)
        np.testing.assert_array_equal(action.reshape(1), expected)
        obs, *_ = env.step(expected)
    assert len(plain.history) > 5 and _records(mixed.history) == _records(plain.history)


def test_predict_rejects_episode_start_of_the_wrong_length() -> None:
    ctrl = ThreePhaseController(0.5, DT, 10.0)
    obs = np.stack([underactuated_env.state_to_obs([0.0, 0.3, 0.0, 0.2], [0.0, 0.5])] * 3)
    with pytest.raises(ValueError, match="episode_start"):
        ctrl.predict(obs, episode_start=np.array([True, False]))


def test_predict_acts_on_observations_only_and_episode_start_clears_plan() -> None:
    ctrl = ThreePhaseController(0.5, DT, 10.0)  # no env at all
    obs = underactuated_env.state_to_obs([0.0, 0.3, 0.0, 0.2], [0.0, math.pi / 4])
    a1, _ = ctrl.predict(obs)
    assert a1.shape == (1,) and -1 <= a1[0] <= 1
    assert ctrl._episodes[0].cursor < len(ctrl._episodes[0].plan)  # holds its plan between calls
    ctrl.predict(obs, episode_start=np.array([True]))
    assert len(ctrl.history) == 1  # cleared, then re-planned from scratch
    ctrl.reset()
    assert ctrl.history == []


def test_predict_rejects_bad_observations() -> None:
    ctrl = ThreePhaseController(0.5, DT, 10.0)
    with pytest.raises(ValueError, match="shape"):
        ctrl.predict(np.zeros(9))
    with pytest.raises(ValueError, match="NaN"):
        ctrl.predict(np.full(10, np.nan))


@pytest.mark.parametrize(
    "bad",
    [
        {"eta": 1.0},
        {"T2_min": 3.0},
        {"planner": "lqr"},
        {"cruise_speed": -1.0},
        {"speed_margin": 0.0},
        {"patient_after": -1},
        {"patient_coast": 0.0},
        {"slide_depth": -1.0},
        {"slide_input": 0.0},
    ],
)
def test_config_validation(bad: dict[str, object]) -> None:
    with pytest.raises(ValueError, match=next(iter(bad))):
        ControllerConfig(**bad)  # type: ignore[arg-type]


def test_evaluate_policy_accepts_the_controller() -> None:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.evaluation import evaluate_policy

    venv = make_vec_env("Underactuated2RPaper-v0", n_envs=2, seed=0)
    ctrl = ThreePhaseController.from_env(venv.envs[0], robust=False)  # type: ignore[attr-defined]
    mean, std = evaluate_policy(ctrl, venv, n_eval_episodes=2, deterministic=True)
    assert isinstance(mean, float) and isinstance(std, float)  # return_episode_rewards=False
    assert math.isfinite(mean) and math.isfinite(std)


def test_actions_planned_within_bounds_and_q1_returns_every_cycle() -> None:
    states, goal, ctrl = run_episode(5, 60.0)
    e = goal_errors(states, goal)
    cycles = [r for r in ctrl.history if r.phase in ("contraction", "transition")]
    assert len(cycles) > 5
    for r in cycles:
        k = round(r.time / DT)
        assert abs(e[k, 0]) < 1e-6 and abs(e[k, 2]) < 1e-6  # q1 on goal at rest at every cycle start
    # |u| <= amplitude_fraction * u_max is planned, never clipped
    env = gym.make("Underactuated2R-v0")
    traj = rollout(env, ThreePhaseController.from_env(env, robust=False), seed=5, max_steps=800)
    assert np.max(np.abs(traj.actions)) <= ctrl.config.amplitude_fraction + 1e-6


# --------------------------------------------------------------------------- the paper's case


@pytest.fixture(scope="module")
def paper_runs() -> dict[str, object]:
    paper, paper_ctrl = run_paper_case(PAPER_CONFIG, horizon=70.0)
    improved, _ = run_paper_case(ControllerConfig(), horizon=70.0)
    return {"paper": paper, "paper_ctrl": paper_ctrl, "improved": improved}


def test_paper_case_transition_coasts_into_Q2_and_reverses_there(paper_runs: dict[str, object]) -> None:
    ctrl = paper_runs["paper_ctrl"]
    assert isinstance(ctrl, ThreePhaseController)
    first = ctrl.history[0]
    assert first.phase == "transition" and "coast" in first.detail
    np.testing.assert_allclose(first.state, PAPER_START, atol=1e-6)
    reversals = [r for r in ctrl.history if "reverse" in r.detail]
    assert reversals and all(math.pi / 2 <= r.state[1] < math.pi for r in reversals)  # in Q2
    contraction = [r for r in ctrl.history if r.phase == "contraction"]
    c0 = contraction[0].state
    # eq. (12): q2 in Q1 above the goal, dq2 < 0 when contraction takes over
    assert 0 < c0[1] < math.pi / 2 and c0[1] > math.pi / 4 and c0[3] < 0
    assert all(r.duration == pytest.approx(1.0) for r in contraction)  # constant T2 = 1 s


def test_paper_case_contracts_exponentially_and_settles(paper_runs: dict[str, object]) -> None:
    ctrl, traj = paper_runs["paper_ctrl"], paper_runs["paper"]
    assert isinstance(ctrl, ThreePhaseController)
    samples = [r for r in ctrl.history if r.phase == "contraction" and "settle" not in r.detail]
    e2 = np.array([abs(math.remainder(r.state[1] - r.goal[1], 2 * math.pi)) for r in samples])
    v = np.array([abs(r.state[3]) for r in samples])
    assert len(e2) >= 8
    assert np.all(np.diff(e2) < 0) and np.all(np.diff(v) < 0)  # (10), (11) every cycle
    late = e2[len(e2) // 2 :]
    assert np.max(late[1:] / late[:-1]) < 0.8  # geometric decay: eta1 < 1
    t = settling_time(traj.times, traj.errors)  # type: ignore[attr-defined]
    assert t is not None and t < 60.0


def test_improved_controller_settles_faster_on_the_paper_case(paper_runs: dict[str, object]) -> None:
    t_paper = settling_time(paper_runs["paper"].times, paper_runs["paper"].errors)  # type: ignore[attr-defined]
    t_improved = settling_time(paper_runs["improved"].times, paper_runs["improved"].errors)  # type: ignore[attr-defined]
    assert t_paper is not None and t_improved is not None
    assert t_improved < 0.7 * t_paper


# --------------------------------------------------------------------------- global use


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5])
def test_random_start_and_goal_settles(seed: int) -> None:
    """Settled within 80 s (these six take 23-54 s; p90 over the 1200 documented episodes is 58 s)."""
    states, goal, _ = run_episode(seed, 150.0, env_kwargs={"init_velocity_range": 0.5})
    t = settle(states, goal)
    assert t is not None and t < 80.0


@pytest.mark.slow
@pytest.mark.parametrize("q2_goal", [0.02, -0.02, math.pi - 0.02, math.pi / 2 - 0.1, -math.pi / 2 + 0.1])
def test_goals_near_singular_lines_settle(q2_goal: float) -> None:
    """Settled within 100 s (these take 25-76 s)."""
    states, goal, _ = run_episode(11, 150.0, options={"goal": [0.5, q2_goal], "state": [0.0, -2.0, 0.0, 0.1]})
    t = settle(states, goal)
    assert t is not None and t < 100.0


@pytest.mark.slow
@pytest.mark.parametrize("seed", [75, 112, 122, 183, 100239, 100534])
def test_goals_within_0_035_rad_of_singular_lines_settle_and_stay(seed: int) -> None:
    """Episodes of the 200- and 1000-episode evaluations whose goals lie within 0.035 rad of a
    singular line (they failed before the nudge, the four-segment cycles at low speed, the
    travel-speed floor and the staged braking across Qa; 100534's goal is 0.0019 rad from
    -pi/2): settled with all four errors below 1e-3, and still there 10 s later or more."""
    states, goal, _ = run_episode(seed, 200.0)
    assert min(abs(goal[1] - k * math.pi / 2) for k in range(-2, 3)) < 0.035
    t = settle(states, goal)
    # results/eval/reference_random.json and reference_random_1000.json: these six settle at 30-121 s
    assert t is not None and t <= 180.0


@pytest.mark.slow
@pytest.mark.parametrize("seed", [3037, 3049])
def test_undershoot_boost_ends_repeated_stalled_approaches(seed: int) -> None:
    """Two livelocks of the fresh-seed leaderboard: each approach's contraction stalled short of the goal,
    went out to reverse and came back exactly alike, every 5.5-7 s to the end of 200 s. With the
    undershoot boost (the default, 1.3) a stalled approach makes the next one enter faster, and both
    settle; without it (1.0) they still do not."""
    states, goal, _ = run_episode(seed, 200.0)
    t = settle(states, goal)
    assert t is not None and t <= 180.0
    states, goal, _ = run_episode(seed, 200.0, undershoot_boost=1.0)
    assert settle(states, goal) is None


@pytest.mark.slow
def test_undershoot_boost_does_not_livelock_leaderboard_seed_1029() -> None:
    """Seed 1029 (goal 0.06 rad from q2 = 0): before the patient coast, the boost's faster entries stalled
    again and again to the end of 200 s here. With both (the defaults) it settles."""
    states, goal, _ = run_episode(1029, 200.0)
    t = settle(states, goal)
    assert t is not None and t <= 180.0


@pytest.mark.slow
def test_issue_livelock_case_settles() -> None:
    """The livelock the robustness issue reports (start (0.962, 0.392, -0.051, 0.379), goal (0.199, 1.7037):
    stall at e2 = -0.015, reverse, again every ~7 s from 170 s on) settles with the default undershoot boost."""
    options = {"state": [0.962, 0.392, -0.051, 0.379], "goal": [0.199, 1.7037]}
    states, goal, _ = run_episode(0, 200.0, options=options)
    t = settle(states, goal)
    assert t is not None and t <= 100.0  # 43.9 s; without the boost it never stays settled


@pytest.mark.slow
@pytest.mark.parametrize("seed", [7201, 7206, 7209])
def test_issue_slow_coast_goal_next_to_minus_pi_2_settles_in_budget(seed: int) -> None:
    """The issue's goal q2 = -1.5736 (0.0028 rad from -pi/2) coasted at 0.0024 rad/s for 100 s and settled
    at 388 s. Now (the near-line slide) it settles within the 200 s budget from these starts."""
    env = gym.make("Underactuated2R-v0")
    env.reset(seed=seed)
    g1 = float(env.unwrapped.goal[0])  # type: ignore[attr-defined]
    states, goal, _ = run_episode(seed, 200.0, options={"goal": [g1, -1.5736]})
    t = settle(states, goal)
    assert t is not None and t <= 180.0


@pytest.mark.slow
def test_weak_arm_backoffs_keep_a_speed_that_crosses_the_region() -> None:
    """K = 0.1, seed 7045 (goal q2 = -0.79, region 0.78 rad wide): every overshoot scaled the entry speed
    by 0.6 until the arm crawled at the floor (1e-3 rad/s) and reversed at the region's edge for 600 s.
    With the entry floor (no slower than crossing the region in ``max_slow_coast``) it settles; without
    it, it does not."""
    states, goal, _ = run_episode(7045, 600.0, env_kwargs={"K": 0.1})
    t = settle(states, goal)
    assert t is not None and t <= 500.0
    states, goal, _ = run_episode(7045, 600.0, env_kwargs={"K": 0.1}, entry_floor=False)
    assert settle(states, goal) is None


@pytest.mark.slow
@pytest.mark.parametrize("q2_goal", [0.0, math.pi / 2])
def test_goal_exactly_on_singular_line_stays_bounded(q2_goal: float) -> None:
    """Exactly on q2 = k pi/2 eq. (9)'s braking vanishes at the goal (on +-pi/2 no contraction
    region exists at all): the controller is not claimed to settle there, but it must stay
    bounded and never run into the velocity limit (documented in the README)."""
    states, _, _ = run_episode(11, 100.0, options={"goal": [0.5, q2_goal], "state": [0.0, -2.0, 0.0, 0.1]})
    assert len(states) == round(100.0 / DT) + 1  # no early termination
    # the plans keep speeds below speed_margin x max_velocity = 8 rad/s; 2.5-4.1 rad/s here (4.1 with the
    # undershoot boost, whose faster re-entries find no region to brake in on these lines)
    assert np.max(np.abs(states[:, 2:])) < ControllerConfig().speed_margin * 10.0


# --------------------------------------------------------------------------- robustness (Sect. 2.3)


def test_recovers_from_an_impulse_on_dq2() -> None:
    def impulse(k: int, state: np.ndarray) -> None:
        if k == round(20.0 / DT):
            state[3] += 0.05

    states, goal, _ = run_episode(
        0, 150.0, options={"state": list(PAPER_START), "goal": [0.0, math.pi / 4]}, perturb=impulse
    )
    e = goal_errors(states, goal)
    assert np.max(np.abs(e[round(20.5 / DT) :, 3])) > 0.01  # the impulse really hit
    t = settle(states, goal)
    assert t is not None and t > 20.0


@pytest.mark.slow
@pytest.mark.parametrize("plant_K", [0.45, 0.55])
def test_converges_under_10_percent_model_mismatch(plant_K: float) -> None:
    states, goal, _ = run_episode(
        2,
        150.0,
        options={"state": list(PAPER_START), "goal": [0.0, math.pi / 4]},
        env_kwargs={"K": plant_K},
        controller_K=0.5,
    )
    t = settle(states, goal)
    assert t is not None and t < 45.0  # 27-31 s, against 29.25 s on the nominal plant


@pytest.mark.slow
def test_ultimately_bounded_under_persistent_noise() -> None:
    """Persistent kicks on dq2: the state stays bounded and keeps coming back to the goal.

    The bound is the size of the recovery manoeuvre, not of the noise: a kick that leaves
    dq2 pointing away from the goal cannot be braked near it (eq. 9 has the wrong sign
    there), so the arm goes out to the next quadrant, reverses and comes back.
    """
    rng = np.random.default_rng(0)

    def noise(k: int, state: np.ndarray) -> None:
        state[3] += rng.normal(0.0, 2e-5)

    states, goal, _ = run_episode(
        0, 160.0, options={"state": list(PAPER_START), "goal": [0.0, math.pi / 4]}, perturb=noise
    )
    assert len(states) == round(160.0 / DT) + 1  # never hit the velocity limit
    e = np.abs(goal_errors(states, goal))
    t = DT * np.arange(len(e))
    assert np.max(e[:, 2:]) < 4.5  # the recovery manoeuvres peak at 3.9 rad/s
    first, second = e[(t >= 40) & (t < 100)], e[t >= 100]
    assert np.max(second[:, 1]) <= 1.5 * np.max(first[:, 1]) + 1e-3  # the bound does not grow
    for start in range(40, 160, 40):
        window = e[(t >= start) & (t < start + 40), 1]
        assert window.min() < 1e-3  # and the arm returns to the goal in every 40 s


def test_cycle_simulation_segment_by_segment_equals_the_step_by_step_inputs() -> None:
    """The planner simulates cycles from their eight segment values; same end states as from full input rows."""
    from controllers.three_phase.cycles import CycleModel

    model = CycleModel(K=1.0, dt=0.025)
    rng = np.random.default_rng(0)
    a8, a4 = rng.uniform(-8, 8, 40), np.concatenate([np.zeros(20), rng.uniform(-2, 2, 20)])
    for T2 in (0.2, 0.6, 1.0):
        direct = model.simulate_cycles(0.7, -0.3, T2, a8, a4)
        rows = np.stack([model.inputs(T2, a, b) for a, b in zip(a8.tolist(), a4.tolist(), strict=True)])
        assert rows.shape == (40, round(T2 / 0.025))
        assert np.array_equal(direct, model.simulate(0.7, -0.3, rows))


def test_end_game_cycle_has_a_step_per_segment_at_coarse_dt() -> None:
    """dt = 0.1 s: a settle cycle of T2_min = 0.4 s would have zero steps per segment (it raised: issue
    15's empty contraction plan); the cycle is lengthened to one step per segment instead."""
    ctrl = ThreePhaseController(0.5, 0.1, 10.0)
    goal = np.array([0.3, 1.0])
    # inside the hold band, moving away from the goal on the side where a cycle brakes (sin 2 q2 dq2 < 0)
    obs = state_to_obs(np.array([0.3, 1.0 - 1e-4, 0.0, -1e-5]), goal)
    action, _ = ctrl.predict(obs)
    assert ctrl.phase == "contraction"
    assert "T2=0.800s" in ctrl.history[-1].detail
    assert ctrl.history[-1].duration == pytest.approx(0.8)
    assert np.isfinite(action).all() and abs(float(action[0])) <= 1.0
