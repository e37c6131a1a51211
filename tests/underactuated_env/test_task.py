"""The task rules: one statement evaluated on floats (single env) and arrays (vector env) alike."""

from __future__ import annotations

import math

import numpy as np
import pytest

from underactuated_env import integrator
from underactuated_env.task import Task, clip_action, encode_one, obs_to_state, state_to_obs

TASK = Task(
    max_velocity=10.0,
    angle_tolerance=1e-3,
    velocity_tolerance=1e-3,
    terminate_on_success=True,
    angle_weight=1.0,
    velocity_weight=0.1,
    action_weight=0.01,
    velocity_limit_penalty=1000.0,
    success_bonus=0.5,
)


def _errors(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    e = rng.uniform(-1, 1, (n, 4)) * 10.0 ** rng.uniform(-5, 1, (n, 4))  # inside and outside the tolerances
    e[: n // 10] = rng.uniform(-9e-4, 9e-4, (n // 10, 4))  # some successes
    return e


def test_float_and_array_rules_agree_bit_for_bit() -> None:
    e = _errors(2000, 0)
    a = clip_action(np.random.default_rng(1).uniform(-2, 2, 2000))
    limit = np.random.default_rng(2).random(2000) < 0.1
    e1s, e2s, w1s, w2s = e.T
    success = TASK.success(e1s, e2s, w1s, w2s)
    reward = TASK.reward(e1s, e2s, w1s, w2s, a, limit, success)
    terminated = TASK.terminated(limit, success)
    assert 0 < success.sum() < 2000 and 0 < terminated.sum() < 2000
    for i in range(2000):
        e1, e2, w1, w2 = e[i].tolist()
        s = TASK.success(e1, e2, w1, w2)
        assert s == success[i]
        assert TASK.reward(e1, e2, w1, w2, float(a[i]), bool(limit[i]), s) == reward[i]
        assert TASK.terminated(bool(limit[i]), s) == terminated[i]


def test_reward_terms() -> None:
    """-(|e_angle|^2 + 0.1 |e_velocity|^2 + 0.01 a^2), the penalty on the limit, the bonus on success."""
    r = TASK.reward(0.1, -0.2, 1.0, 2.0, 0.5, False, False)
    assert r == pytest.approx(-(0.05 + 0.1 * 5.0 + 0.01 * 0.25))
    assert TASK.reward(0.1, -0.2, 1.0, 2.0, 0.5, True, False) == pytest.approx(r - 1000.0)
    assert TASK.reward(0.0, 0.0, 0.0, 0.0, 0.0, False, True) == 0.5


def test_velocity_limit_on_floats_and_arrays() -> None:
    assert TASK.velocity_limit(True, 10.0, -10.0) is False
    assert TASK.velocity_limit(True, 10.5, 0.0) is True and TASK.velocity_limit(False, 0.0, 0.0) is True
    finite = np.array([True, True, False])
    np.testing.assert_array_equal(
        TASK.velocity_limit(finite, np.array([1.0, -11.0, 0.0]), np.zeros(3)), [False, True, True]
    )


def test_clip_action_float_and_array() -> None:
    values = [-3.0, -1.0, -0.25, 0.0, 0.7, 1.0, 2.5]
    np.testing.assert_array_equal(clip_action(np.array(values)), [clip_action(v) for v in values])
    assert clip_action(5.0) == 1.0 and clip_action(-5.0) == -1.0


def test_one_state_and_a_batch_encode_alike_and_decode_back() -> None:
    rng = np.random.default_rng(3)
    state = np.column_stack([rng.uniform(-math.pi, math.pi, (500, 2)), rng.uniform(-12, 12, (500, 2))])
    goal = rng.uniform(-math.pi, math.pi, (500, 2))
    batch = state_to_obs(state, goal, 10.0)
    for i in range(500):
        g1, g2 = goal[i].tolist()
        (sg1, cg1), (sg2, cg2) = integrator.sincos_scalar(g1), integrator.sincos_scalar(g2)
        q1, q2, dq1, dq2 = state[i].tolist()
        one = encode_one(q1, q2, dq1, dq2, (cg1, sg1, cg2, sg2), 10.0)
        if integrator.kernels_available():
            np.testing.assert_array_equal(one, batch[i])
        else:  # math.sin against np.sin: at most a float32 rounding apart
            np.testing.assert_allclose(one, batch[i], rtol=0, atol=1e-7)
    assert np.abs(batch[:, 4:6]).max() == 10.0  # velocities clipped to the bound
    decoded, decoded_goal = obs_to_state(batch)
    np.testing.assert_allclose(np.cos(decoded[:, :2] - state[:, :2]), 1.0, atol=1e-12)
    np.testing.assert_allclose(decoded[:, 2:], np.clip(state[:, 2:], -10, 10), atol=1e-5)
    np.testing.assert_allclose(np.cos(decoded_goal - goal), 1.0, atol=1e-12)
