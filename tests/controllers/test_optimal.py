"""Minimum-time steering: every maneuver replayed on the env's integrator and on DOP853, physical
lower bounds, the Gramian along a trajectory, TVLQR, and the controller's API and closed loop."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import underactuated_env  # noqa: F401  (registers the envs)
from controllers.optimal import MinTimeConfig, MinTimeSolver, OptimalConfig, OptimalController
from controllers.optimal.tracking import gramian, linearize, tvlqr
from underactuated_env import dynamics, integrator

K, U_MAX, DT, V_MAX = 0.5, 10.0, 0.025, 10.0
PAPER_START = np.array([0.0, math.pi / 8, 0.0, 0.23])
PAPER_GOAL = np.array([0.0, math.pi / 4])
FAST = MinTimeConfig(durations=(2.0,), profiles=("sin2", "neg-sin2"), turns=((0, 0),))
"""Two starts on one goal representative: enough for these cases, and quick."""


@pytest.fixture(scope="module")
def solver() -> MinTimeSolver:
    return MinTimeSolver(K, U_MAX, DT, V_MAX, FAST)


@pytest.fixture(scope="module")
def paper_maneuver(solver: MinTimeSolver):  # type: ignore[no-untyped-def]
    return solver.solve(PAPER_START, PAPER_GOAL)


def _replay_env(start: np.ndarray, u: np.ndarray) -> np.ndarray:
    xs = [start]
    for uk in u:
        xs.append(integrator.step(xs[-1], uk, K, DT))
    return np.array(xs)


def _replay_dop853(start: np.ndarray, u: np.ndarray, k: float = K) -> np.ndarray:
    x = start.copy()
    for uk in u:
        x = solve_ivp(
            lambda _t, y, uk=uk: dynamics.reduced_rhs(y, uk, k), (0.0, DT), x, method="DOP853", rtol=1e-12, atol=1e-12
        ).y[:, -1]
    return x


def test_paper_case_maneuver_lands_on_the_goal_on_both_integrators(paper_maneuver) -> None:  # type: ignore[no-untyped-def]
    m = paper_maneuver
    goal = np.array([*m.goal_angles, 0.0, 0.0])
    assert np.allclose(m.goal_angles, PAPER_GOAL)  # the nearest turn here
    assert np.max(np.abs(_replay_env(PAPER_START, m.u)[-1] - goal)) < 1e-8
    assert np.max(np.abs(_replay_dop853(PAPER_START, m.u) - goal)) < 1e-6
    assert m.landing_error < 1e-8


def test_paper_case_maneuver_respects_the_bounds_and_is_short(paper_maneuver, solver) -> None:  # type: ignore[no-untyped-def]
    m = paper_maneuver
    assert np.max(np.abs(m.u)) <= solver.u_bound + 1e-9
    states = _replay_env(PAPER_START, m.u)
    assert np.max(np.abs(states[:, 2:])) <= solver.v_bound + 1e-6
    # 51.3 s for the paper's design and 29.25 s for the reference; the solve found 2.0 s
    assert 1.9 < m.T_free < 2.3
    assert m.T_free <= m.T < m.T_free + 5 * DT  # the grid adds at most a few periods
    assert m.periods == round(m.T / DT)


def test_minimum_time_is_never_below_the_base_joints_own_bound(solver: MinTimeSolver) -> None:
    """q1 is a double integrator: rest to rest over d needs at least 2 sqrt(d / u) whatever the elbow does."""
    start = np.array([0.0, 0.3, 0.0, 0.0])
    for d in (0.5, 1.5):
        m = solver.solve(start, [d, 0.3 - d])
        assert m.T_free >= 2.0 * math.sqrt(d / solver.u_bound) - 1e-6


def test_goal_representatives_are_the_nearest_whole_turns(solver: MinTimeSolver) -> None:
    full = MinTimeSolver(K, U_MAX, DT, V_MAX, MinTimeConfig(turns=((0, 0), (0, 1), (1, 0), (1, 1))))
    reps = full.goal_representatives([3.0, -3.0, 0.0, 0.0], [-3.0, 3.0])
    assert np.allclose(reps[0], [-3.0 + 2 * math.pi, 3.0 - 2 * math.pi])  # nearest: across the cut
    assert np.allclose(reps[3], [-3.0, 3.0])
    for rep in reps:
        assert np.allclose(dynamics.wrap_angle(rep - np.array([-3.0, 3.0])), 0.0, atol=1e-12)


def test_linearization_along_a_maneuver_is_controllable_but_not_at_rest(paper_maneuver, solver) -> None:  # type: ignore[no-untyped-def]
    m = paper_maneuver
    A, B = linearize(K, DT, solver.grid_substeps, m.states, m.u)
    s_moving = np.linalg.svd(gramian(A, B), compute_uv=False)
    assert s_moving[-1] / s_moving[0] > 1e-9  # full rank: every direction reachable to first order
    rest = np.tile([0.0, 0.7, 0.0, 0.0], (m.periods + 1, 1))
    A0, B0 = linearize(K, DT, solver.grid_substeps, rest, np.zeros(m.periods))
    s_rest = np.linalg.svd(gramian(A0, B0), compute_uv=False)
    assert s_rest[1] / s_rest[0] > 1e-6 and s_rest[2] / s_rest[0] < 1e-12  # rank 2 at an equilibrium


def test_jacobians_match_finite_differences_of_the_env_integrator(paper_maneuver, solver) -> None:  # type: ignore[no-untyped-def]
    m = paper_maneuver
    k = m.periods // 2
    A, _ = linearize(K, DT, solver.grid_substeps, m.states[k : k + 1], m.u[k : k + 1])
    eps = 1e-6
    for i in range(4):
        e = np.zeros(4)
        e[i] = eps
        fd = (integrator.step(m.states[k] + e, m.u[k], K, DT) - integrator.step(m.states[k] - e, m.u[k], K, DT)) / (
            2 * eps
        )
        assert np.allclose(A[0][:, i], fd, atol=1e-6)


def test_tvlqr_corrects_a_perturbed_start_better_than_open_loop(paper_maneuver, solver) -> None:  # type: ignore[no-untyped-def]
    m = paper_maneuver
    A, B = linearize(K, DT, solver.grid_substeps, m.states, m.u)
    gains = tvlqr(A, B, np.diag([100.0, 100.0, 1.0, 1.0]), 0.01, 1e4 * np.eye(4)).gains
    goal = np.array([*m.goal_angles, 0.0, 0.0])
    start = PAPER_START + np.array([0.0, 2e-3, 0.0, -2e-3])
    open_loop = _replay_env(start, m.u)[-1]
    x = start.copy()
    for k in range(m.periods):
        x = integrator.step(x, np.clip(m.u[k] - gains[k] @ (x - m.states[k]), -U_MAX, U_MAX), K, DT)
    # saturation (the plan uses 98% of u_max) and second-order effects leave part of the error
    assert np.max(np.abs(x - goal)) < 0.5 * np.max(np.abs(open_loop - goal))


def _run(env: gym.Env, ctrl: OptimalController, seconds: float) -> tuple[float | None, np.ndarray]:
    settle, obs = None, env.reset(options={"state": PAPER_START, "goal": PAPER_GOAL})[0]
    ctrl.reset()
    for k in range(round(seconds / DT)):
        obs, _, terminated, _, info = env.step(ctrl.predict(obs)[0])
        assert not info["velocity_limit_exceeded"]
        settle = settle if info["is_success"] and settle is not None else ((k + 1) * DT if info["is_success"] else None)
        assert not terminated
    return settle, info["errors"]


@pytest.mark.slow
def test_controller_settles_the_paper_case_within_twice_t_star() -> None:
    env = gym.make("Underactuated2R-v0", terminate_on_success=False)
    ctrl = OptimalController.from_env(env, OptimalConfig(solver=FAST))
    settle, errors = _run(env, ctrl, 8.0)
    t_star = ctrl.plans[0].T_free
    assert settle is not None and settle <= 2.0 * t_star
    assert np.max(np.abs(errors)) < 1e-6  # and stays there (held at the goal at rest)


def test_batched_predict_equals_single_predicts(solver: MinTimeSolver) -> None:
    env = gym.make("Underactuated2R-v0")
    obs = np.stack([env.reset(seed=s)[0] for s in (3, 4)])
    batched = OptimalController.from_env(env, solver=solver)
    actions, _ = batched.predict(obs)
    for j in range(2):
        single = OptimalController.from_env(env, solver=solver)
        assert np.array_equal(single.predict(obs[j])[0], actions[j])
    assert actions.shape == (2, 1) and actions.dtype == np.float32 and np.all(np.abs(actions) <= 1)
    batched.predict(obs, episode_start=np.array([False, True]))  # env 1 starts afresh, env 0 plays on
    first, second = batched._tracks
    assert first is not None and second is not None
    assert first.steps == 2 and second.steps == 1 and len(second.plans) == 1


def test_controller_rejects_bad_input_and_keeps_its_plans(solver: MinTimeSolver) -> None:
    env = gym.make("Underactuated2R-v0")
    ctrl = OptimalController.from_env(env, solver=solver)
    obs = env.reset(seed=1)[0]
    ctrl.predict(obs)
    before = (list(ctrl.plans), ctrl._tracks[0].cursor)
    bads = [np.zeros(9), np.full(10, np.nan), np.array(["a"] * 10), np.r_[1, 0, 1, 0, 50.0, 0, 1, 0, 1, 0]]
    for bad in bads:
        with pytest.raises(ValueError, match="observation"):
            ctrl.predict(bad)
    with pytest.raises(ValueError, match="episode_start"):
        ctrl.predict(obs, episode_start=np.array([True, False]))
    assert (ctrl.plans, ctrl._tracks[0].cursor) == before
    with pytest.raises(ValueError, match="another arm"):
        OptimalController(1.0, DT, U_MAX, V_MAX, solver=solver)


def test_min_time_command_and_settle_over_t_star(tmp_path: Path) -> None:
    from training.harness import evaluate, min_time

    out = tmp_path / "t_star.json"
    kwargs = ["max_velocity=10.0"]
    fast = ["--durations", "2.0", "--profiles", "sin2", "neg-sin2"]
    assert min_time.main(["--episodes", "1", "--seed", "7", "--out", str(out), "--env-kwargs", *kwargs, *fast]) == 0
    data = json.loads(out.read_text())
    record = data["episodes"][0]
    assert record["seed"] == 7 and record["landing_error"] < 1e-8
    assert record["t_star"] == min(record["local_optima"]) and record["t_grid"] >= record["t_star"]
    cfg = evaluate.EvalConfig(policy="zero", episodes=1, seed=7, horizon=20.0, env_kwargs={"max_velocity": 10.0})
    assert evaluate.load_t_star(out, cfg) == {7: record["t_star"]}
    with pytest.raises(ValueError, match="made for"):
        evaluate.load_t_star(out, evaluate.EvalConfig(policy="zero", episodes=1, seed=7))
    with pytest.raises(ValueError, match="no episode"):
        evaluate.load_t_star(out, evaluate.EvalConfig(policy="zero", episodes=2, seed=7, env_kwargs=cfg.env_kwargs))


def test_core_imports_do_not_need_casadi() -> None:
    """controllers and the harness import without CasADi; OptimalController loads on first use."""
    import subprocess
    import sys

    code = (
        "import sys, controllers, training.harness.registry, training.harness.leaderboard, underactuated_env\n"
        "assert 'casadi' not in sys.modules, 'casadi imported eagerly'\n"
        "from controllers import OptimalController\n"
        "assert 'casadi' in sys.modules and OptimalController.__name__ == 'OptimalController'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_min_time_summary_states_the_multi_start_spread() -> None:
    from training.harness.min_time import summarize

    def record(optima: list[float], seconds: float) -> dict[str, object]:
        best = min(optima)
        within = sum(t <= 1.01 * best for t in optima)
        return {
            "t_star": best,
            "local_optima": optima,
            "starts_within_1pct": within,
            "landing_error": 1e-9,
            "seconds": seconds,
        }

    failed = {"t_star": None, "seconds": 5.0}
    s = summarize([record([2.0, 2.01, 4.0], 10.0), record([3.0, 3.0, 3.0], 20.0), failed])
    assert (s["episodes"], s["solved"]) == (3, 2)
    assert s["t_star_median"] == 2.5 and (s["t_star_min"], s["t_star_max"]) == (2.0, 3.0)
    assert s["starts_within_1pct_fraction_median"] == pytest.approx((2 / 3 + 1.0) / 2)
    assert s["median_optimum_over_best_median"] == pytest.approx((2.01 / 2.0 + 1.0) / 2)
    assert s["seconds_per_episode_median"] == 10.0


class _FailingSolver:
    """A planner that never finds a maneuver (the worst case of the end game), counting its calls."""

    def __init__(self) -> None:
        self.K, self.dt, self.u_max, self.max_velocity, self.config = K, DT, U_MAX, V_MAX, FAST
        self.grid_substeps = 1
        self.calls = 0

    def initial_guesses(self) -> list[tuple[float, np.ndarray]]:
        return [(2.0, np.zeros(FAST.intervals))] * 2

    nearest_representative = staticmethod(MinTimeSolver.nearest_representative)

    def solve(self, *args: object, **kwargs: object) -> None:
        self.calls += 1
        raise RuntimeError("no maneuver")


def test_the_end_game_is_rationed_and_holds_the_base_when_no_plan_is_found() -> None:
    """With every solve failing, plans are tried at most ``plan_budget`` times, at least
    ``min_replan_interval`` apart, and meanwhile the base-joint PD law brings q1 to its goal."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False)
    fake = _FailingSolver()
    cfg = OptimalConfig()
    ctrl = OptimalController.from_env(env, cfg, solver=fake)  # type: ignore[arg-type]
    goal = np.array([0.4, 1.0])
    obs = env.reset(options={"state": [0.45, 1.03, 0.0, 0.0], "goal": goal})[0]  # e1 = 0.05, e2 = 0.03
    attempts = []
    for k in range(round(30.0 / DT)):
        before = fake.calls
        action = ctrl.predict(obs)[0]
        if fake.calls > before:
            attempts.append(k)
        x = env.unwrapped.state  # type: ignore[attr-defined]
        e1 = float(dynamics.wrap_angle(x[0] - goal[0]))
        hold = -cfg.hold_gains[0] * e1 - cfg.hold_gains[1] * x[2]
        assert action[0] == pytest.approx(np.clip(hold / U_MAX, -1, 1), abs=1e-6)
        obs, _, _, _, info = env.step(action)
    assert 1 < len(attempts) <= cfg.plan_budget
    assert min(np.diff(attempts)) * DT >= cfg.min_replan_interval - 1e-9
    assert abs(info["errors"][0]) < 1e-6 and abs(info["errors"][2]) < 1e-6  # the base at its goal, at rest


def test_the_grid_transcriptions_kept_are_bounded_and_least_recently_used_go_first() -> None:
    small = MinTimeSolver(K, U_MAX, DT, V_MAX, MinTimeConfig(grid_cache=2))
    first = small._grid_nlp(4)
    small._grid_nlp(5)
    assert small._grid_nlp(4) is first  # a hit is reused (and becomes the most recent)
    small._grid_nlp(6)  # evicts 5, the least recently used
    assert list(small._grid) == [4, 6]
    with pytest.raises(ValueError, match="grid_cache"):
        MinTimeSolver(K, U_MAX, DT, V_MAX, MinTimeConfig(grid_cache=0))


def test_bang_bang_warm_starts_end_on_the_goal_and_seed_a_shorter_or_equal_optimum() -> None:
    """Each warm start's input, replayed by the env's integrator on the free-time stage's intervals, ends near its
    goal representative (whole turns from the goal) near rest; the optimum found from it is no longer."""
    pytest.importorskip("numba")
    arcs_only = MinTimeSolver(K, U_MAX, DT, V_MAX, MinTimeConfig(arcs_starts=3, durations=(), profiles=()))
    env = gym.make("Underactuated2R-v0")
    env.reset(seed=5003)
    base: Any = env.unwrapped
    state, goal = base.state.copy(), base.goal.copy()
    starts = arcs_only.arcs_starts(state, goal)
    assert 1 <= len(starts) <= 3
    assert [T for _, T, _ in starts] == sorted(T for _, T, _ in starts)
    for rep, T, u in starts:
        turns = (rep - goal) / (2 * math.pi)
        assert np.allclose(turns, np.round(turns), atol=1e-12)
        assert np.all(np.abs(u) <= arcs_only.u_bound + 1e-12)
        end = arcs_only._rollout(state, u, T / arcs_only.config.intervals)[-1]
        # a guess: its switches averaged over intervals of T / 50 miss the goal by tenths, well inside a turn
        assert np.abs(end[:2] - rep).max() < 1.0 and np.abs(end[2:]).max() < 0.5
    m = arcs_only.solve(state, goal)
    assert m.landing_error < 1e-8
    assert m.T_free <= starts[0][1] + 1e-9


def test_min_time_refuses_a_multi_start_without_starts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from training.harness.min_time import main

    out = tmp_path / "t.json"
    assert main(["--episodes", "1", "--out", str(out), "--arcs-starts", "0", "--durations"]) == 2
    assert "must hold an entry each" in capsys.readouterr().err
    assert main(["--episodes", "1", "--out", str(out), "--arcs-starts", "101"]) == 2
    assert "--arcs-starts must be in [0, 100]" in capsys.readouterr().err
    assert not out.exists()
