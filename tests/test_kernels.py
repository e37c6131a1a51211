"""The compiled kernels compute exactly what the numpy / Python implementation computes.

Every test runs the same inputs twice, once through ``underactuated_env._kernels`` and once with
``dynamics._kernels`` set to None (the pure numpy / Python fallback), and asserts identical bits.
"""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401  (registers the ids)
from underactuated_env import dynamics
from underactuated_env.env import Underactuated2REnv

KERNELS = dynamics._kernels


@pytest.fixture
def no_kernels(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(dynamics, "_kernels", None)


def _states(n: int, seed: int, speed: float = 9.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    s = np.column_stack(
        [rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-speed, speed, n), rng.uniform(-speed, speed, n)]
    )
    return s, rng.uniform(-10, 10, n), rng.uniform(0.1, 5.0, n)


def test_the_kernels_are_built() -> None:
    """CI installs with a C compiler: the fast path must be the one under test, not silently the fallback."""
    if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):
        pytest.skip("kernels turned off on purpose by UNDERACTUATED_ENV_NO_KERNELS")
    assert dynamics.kernels_available()


@pytest.mark.parametrize(
    ("dt", "substeps"),
    [(0.025, None), (0.025, 1), (0.025, "random"), (0.3, 1), (0.3, None)],
)
def test_kernel_step_equals_numpy_step_bit_for_bit(
    dt: float, substeps: object, monkeypatch: pytest.MonkeyPatch
) -> None:
    s, u, K = _states(5000, 1)
    n = np.random.default_rng(2).integers(1, 4, len(u)) if substeps == "random" else substeps
    # dt = 0.3 with one substep puts stage offsets beyond ROT_MAX: the libm branch of both paths
    fast = dynamics.step(s, u, K, dt, substeps=n)  # type: ignore[arg-type]
    monkeypatch.setattr(dynamics, "_kernels", None)
    slow = dynamics.step(s, u, K, dt, substeps=n)  # type: ignore[arg-type]
    assert KERNELS is not None
    assert np.array_equal(fast, slow)


def test_kernel_step_handles_huge_angles_and_non_finite_states_like_numpy(monkeypatch: pytest.MonkeyPatch) -> None:
    s, u, K = _states(64, 3)
    s[:8, 1] += 3e5  # beyond SINCOS_MAX_ARG: libm
    s[8, 1] = np.nan
    s[9, 3] = np.inf
    s[10, 2] = -np.inf
    fast = dynamics.step(s, u, K, 0.025)
    scalar = [
        dynamics.step_scalar(q1, q2, w1, w2, ui, ki, 0.025)
        for (q1, q2, w1, w2), ui, ki in zip(s.tolist(), u.tolist(), K.tolist(), strict=True)
    ]
    monkeypatch.setattr(dynamics, "_kernels", None)
    with np.errstate(invalid="ignore"):
        slow = dynamics.step(s, u, K, 0.025)
    assert np.array_equal(fast, slow, equal_nan=True)
    assert np.array_equal(fast, np.array(scalar), equal_nan=True)
    assert not np.all(np.isfinite(fast[8:11]), axis=1).any()


def test_scalar_paths_agree(monkeypatch: pytest.MonkeyPatch) -> None:
    """Kernel scalar step, Python scalar step and the batched step: one result."""
    s, u, K = _states(300, 4)
    batch = dynamics.step(s, u, K, 0.025)
    kernel = [
        dynamics.step_scalar(q1, q2, w1, w2, ui, ki, 0.025)
        for (q1, q2, w1, w2), ui, ki in zip(s.tolist(), u.tolist(), K.tolist(), strict=True)
    ]
    monkeypatch.setattr(dynamics, "_kernels", None)
    python = [
        dynamics.step_scalar(q1, q2, w1, w2, ui, ki, 0.025)
        for (q1, q2, w1, w2), ui, ki in zip(s.tolist(), u.tolist(), K.tolist(), strict=True)
    ]
    assert np.array_equal(np.array(kernel), batch)
    assert np.array_equal(np.array(python), batch)


def test_result_does_not_depend_on_threads() -> None:
    s, u, K = _states(5 * getattr(KERNELS, "PARALLEL_MIN", 8192), 5)  # large enough to be split across threads
    before = dynamics.get_num_threads()
    try:
        results = []
        for threads in (1, 2, 3, 7):
            dynamics.set_num_threads(threads)
            assert dynamics.get_num_threads() == (threads if dynamics.kernels_available() else 1)
            results.append(dynamics.step(s, u, K, 0.025))
    finally:
        dynamics.set_num_threads(before)
    for r in results[1:]:
        assert np.array_equal(r, results[0])


@pytest.mark.parametrize("bad", [0, 65, -1, 2.0, True, "2"])
def test_set_num_threads_rejects_bad_values(bad: object) -> None:
    with pytest.raises(ValueError, match="threads"):
        dynamics.set_num_threads(bad)  # type: ignore[arg-type]


def test_sincos_is_within_two_ulp_of_libm_and_the_same_everywhere(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(6)
    x = np.concatenate([rng.uniform(-100, 100, 50000), np.linspace(-7, 7, 20001), [0.0, -0.0, 1e5, -1e5, 3e5]])
    sn, cs = dynamics.sincos(x)
    for ours, ref in ((sn, np.sin(x)), (cs, np.cos(x))):
        assert np.all(np.abs(ours - ref) <= 2 * np.spacing(np.abs(ref)) + 1e-300)
    assert np.array_equal(sn[-1:], np.sin(x[-1:]))  # beyond SINCOS_MAX_ARG: libm itself
    scalars = np.array([dynamics.sincos_scalar(v) for v in x[:2000].tolist()])
    monkeypatch.setattr(dynamics, "_kernels", None)
    sn2, cs2 = dynamics.sincos(x)
    scalars2 = np.array([dynamics.sincos_scalar(v) for v in x[:2000].tolist()])
    assert np.array_equal(sn, sn2) and np.array_equal(cs, cs2)
    assert np.array_equal(scalars, np.column_stack([sn[:2000], cs[:2000]]))
    assert np.array_equal(scalars2, scalars)


def _vector_rollout(**kwargs: Any) -> list[tuple[Any, ...]]:
    envs = gym.make_vec("Underactuated2R-v0", num_envs=700, vectorization_mode="vector_entry_point", **kwargs)
    envs.reset(seed=5)
    rng = np.random.default_rng(3)
    out = []
    for _ in range(400):  # random actions past the bounds: velocity-limit ends and autoresets on the way
        obs, reward, terminated, truncated, info = envs.step(rng.uniform(-1.5, 1.5, (700, 1)))
        out.append((obs, reward, terminated, truncated, info["errors"], info["is_success"]))
    return out


@pytest.mark.parametrize(
    "kwargs",
    [{}, {"success_bonus": 1.0, "angle_tolerance": 0.5, "velocity_tolerance": 0.5, "terminate_on_success": False}],
)
def test_compiled_vector_step_equals_the_numpy_vector_step(
    kwargs: dict[str, object], monkeypatch: pytest.MonkeyPatch
) -> None:
    fast = _vector_rollout(**kwargs)
    monkeypatch.setattr(dynamics, "_kernels", None)
    slow = _vector_rollout(**kwargs)
    assert sum(int(step[2].sum()) for step in fast) > 10  # episodes did end (and reset) along the way
    for a, b in zip(fast, slow, strict=True):
        for x, y in zip(a, b, strict=True):
            assert np.array_equal(x, y)


@pytest.mark.parametrize(
    "kwargs",
    [{}, {"goal_range": 0.3}, {"goal_range": 0.3, "init_velocity_range": 0.0}, {"goal": (0.0, 0.7)}],
)
def test_start_and_goal_draws_are_the_generators_uniform_draws(kwargs: dict[str, object]) -> None:
    """One ``rng.random`` call scaled by hand gives exactly ``Generator.uniform``'s numbers."""
    env = Underactuated2REnv(**kwargs)  # type: ignore[arg-type]
    v = env.init_velocity_range
    for seed in range(200):
        state, goal = env.sample_start_and_goal(np.random.default_rng(seed))
        ref = np.random.default_rng(seed)
        expected = np.concatenate([ref.uniform(-np.pi, np.pi, size=2), ref.uniform(-v, v, size=2)])
        if "goal" in kwargs:
            expected_goal = np.asarray(kwargs["goal"], dtype=float)
        elif "goal_range" in kwargs:
            r = float(kwargs["goal_range"])  # type: ignore[arg-type]
            expected_goal = expected[:2] + ref.uniform(-r, r, size=2)
        else:
            expected_goal = ref.uniform(-np.pi, np.pi, size=2)
        assert np.array_equal(state, expected) and np.array_equal(goal, expected_goal)


def test_kernels_reject_wrong_buffers() -> None:
    if KERNELS is None:
        pytest.skip("needs the kernels")
    s, u, K = _states(10, 7)
    with pytest.raises(ValueError, match="state"):
        KERNELS.step_batch(s[:5], u, K, None, 0.025, np.empty((10, 4)))
    with pytest.raises(ValueError, match="K"):
        KERNELS.step_batch(s, u, K.astype(np.float32), None, 0.025, np.empty((10, 4)))
    with pytest.raises(TypeError):
        KERNELS.step_scalar(1.0, 2.0)


@pytest.mark.parametrize("K_kind", ["float", "array"])
def test_phase_step_argument_is_the_substep_rule(K_kind: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """``phase_step`` picks the substeps exactly as ``substeps_for(..., phase_step)`` does, on either path."""
    s, u, K = _states(2000, 8)
    Kx: float | np.ndarray = 0.7 if K_kind == "float" else K
    speed = np.maximum(np.abs(s[:, 2]) + np.abs(u) * 0.1, np.abs(s[:, 3]))
    n = dynamics.substeps_for(speed, np.abs(u), 0.1, Kx, phase_step=0.4)
    assert n.min() >= 1 and n.max() > 1
    fast = dynamics.step(s, u, Kx, 0.1, phase_step=0.4)
    assert np.array_equal(fast, dynamics.step(s, u, Kx, 0.1, substeps=n))
    assert not np.array_equal(fast, dynamics.step(s, u, Kx, 0.1))  # the default rule differs
    monkeypatch.setattr(dynamics, "_kernels", None)
    assert np.array_equal(fast, dynamics.step(s, u, Kx, 0.1, phase_step=0.4))


def test_step_runs_is_successive_steps(monkeypatch: pytest.MonkeyPatch) -> None:
    s, _, _ = _states(300, 9, speed=3.0)
    rng = np.random.default_rng(10)
    values, durations = rng.uniform(-8, 8, (300, 5)), np.array([0.1, 0.025, 0.3, 0.05, 0.2])
    expected = s
    for r in range(5):
        expected = dynamics.step(expected, values[:, r], 0.8, float(durations[r]), phase_step=0.4)
    fast = dynamics.step_runs(s, values, durations, 0.8, phase_step=0.4)
    assert np.array_equal(fast, expected)
    monkeypatch.setattr(dynamics, "_kernels", None)
    assert np.array_equal(dynamics.step_runs(s, values, durations, 0.8, phase_step=0.4), expected)
    with pytest.raises(ValueError, match="values"):
        dynamics.step_runs(s, values[:, :3], durations, 0.8)
    with pytest.raises(ValueError, match="durations"):
        dynamics.step_runs(s, values, -durations, 0.8)


def _search_cases(n: int, seed: int) -> list[tuple[float, float, float, object]]:
    """Random start states, cycle durations and costs of both kinds for the planner's search."""
    from controllers.three_phase import _CycleCost

    rng = np.random.default_rng(seed)
    cases: list[tuple[float, float, float, object]] = []
    for i in range(n):
        q2 = float(rng.uniform(-4.0, 4.0))
        v = float(rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-6.0, 0.3))
        T2 = 0.2 * int(rng.integers(1, 11))  # multiples of 8 dt
        d = 1 if rng.random() < 0.5 else -1
        goal = q2 + d * float(rng.uniform(0.001, 1.0))
        if i % 2 == 0:
            target = v * float(rng.uniform(-0.5, 1.5))
            cost = _CycleCost(0, v, (target, float(i % 4 == 0), float(i % 3 == 0), goal, float(-d)))
        else:
            cost = _CycleCost(1, v, (goal, float(-d), abs(v), float(rng.uniform(1.0, 6.0)), 0.0))
        cases.append((q2, v, T2, cost))
    return cases


def test_planner_search_kernel_equals_the_numpy_search(monkeypatch: pytest.MonkeyPatch) -> None:
    """``_kernels.cycle_search`` picks the same cycle, with the same cost, as the numpy search."""
    from controllers import ThreePhaseController

    ctrl = ThreePhaseController(K=0.6, dt=0.025, u_max=10.0)
    eight_only = ctrl.with_config(use_four_segment=False)  # the other candidate set
    cases = _search_cases(60, 11)
    fast = [c._best_cycle(*case) for case in cases for c in (ctrl, eight_only)]  # type: ignore[arg-type]
    monkeypatch.setattr(dynamics, "_kernels", None)
    slow = [c._best_cycle(*case) for case in cases for c in (ctrl, eight_only)]  # type: ignore[arg-type]
    assert KERNELS is not None
    labels = [label for _, label, _ in fast]
    assert any("A4=" in label for label in labels) and any(label.startswith("A=") for label in labels)
    assert any(np.isinf(value) for *_, value in fast) and any(np.isfinite(value) for *_, value in fast)
    for (fi, fl, fv), (si, sl, sv) in zip(fast, slow, strict=True):
        assert np.array_equal(fi, si) and fl == sl and fv == sv


def test_reference_controller_acts_the_same_without_kernels(monkeypatch: pytest.MonkeyPatch) -> None:
    """Whole closed-loop episodes: the same actions with the compiled kernels and with numpy."""
    from controllers import ThreePhaseController

    def actions() -> list[np.ndarray]:
        env = gym.make("Underactuated2R-v0", max_episode_steps=500)
        ctrl = ThreePhaseController.from_env(env)
        out = []
        for seed in (0, 1):
            obs, _ = env.reset(seed=seed)
            ctrl.reset()
            done = False
            while not done:
                action, _ = ctrl.predict(obs)
                out.append(action.copy())
                obs, _, terminated, truncated, _ = env.step(action)
                done = terminated or truncated
        return out

    fast = actions()
    monkeypatch.setattr(dynamics, "_kernels", None)
    slow = actions()
    assert KERNELS is not None
    assert len(fast) == len(slow) == 1000
    assert np.array_equal(np.array(fast), np.array(slow))


def test_planner_search_kernel_rejects_bad_arguments() -> None:
    if KERNELS is None:
        pytest.skip("needs the kernels")
    vals, dur, amps, ref = np.zeros((3, 2)), np.full(2, 0.1), np.zeros((3, 2)), np.ones((3, 4))
    KERNELS.cycle_search(0.3, 0.1, 0.6, 0.4, 9.5, vals, dur, amps, ref, 0, 0.0, 1.0, 0.0, 0.0, -1.0)
    with pytest.raises(ValueError, match="kind"):
        KERNELS.cycle_search(0.3, 0.1, 0.6, 0.4, 9.5, vals, dur, amps, ref, 2, 0.0, 1.0, 0.0, 0.0, -1.0)
    with pytest.raises(ValueError, match="values"):
        KERNELS.cycle_search(0.3, 0.1, 0.6, 0.4, 9.5, vals[:2], dur, amps, ref, 0, 0.0, 1.0, 0.0, 0.0, -1.0)
    with pytest.raises(ValueError, match="refine"):
        KERNELS.cycle_search(
            0.3, 0.1, 0.6, 0.4, 9.5, vals, dur, amps, ref.reshape(-1)[:10].copy(), 0, 0.0, 1.0, 0.0, 0.0, -1.0
        )
