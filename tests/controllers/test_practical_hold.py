"""The reference under noise: the hold of the base, the elbow's momentum, the noise-aware settings."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401  (registers the envs)
from controllers import ThreePhaseController
from controllers.alignment import hold_input
from controllers.three_phase.config import ControllerConfig
from controllers.three_phase.policy import noise_settings
from underactuated_env import integrator
from underactuated_env.task import state_to_obs

K, DT, U_MAX = 0.5, 0.025, 10.0


@pytest.mark.parametrize("gain", [1.0, 0.4])
def test_hold_input_sets_the_next_speed_and_decays_at_the_sampled_loop_rate(gain: float) -> None:
    """ZOH double integrator under the hold: the speed after one step is ``(1 - g) dq1 - g e / tau``
    exactly, and the error shrinks like the spectral radius of the sampled closed loop."""
    tau = 2.0
    e, v = 0.01, 0.02
    _, _, v_next, _ = integrator.step_scalar(e, 0.3, v, 0.0, hold_input(e, v, DT, U_MAX, gain, tau), K, DT)
    assert v_next == pytest.approx((1 - gain) * v - gain * e / tau, abs=1e-15)
    closed = np.array([[1 - gain * DT / (2 * tau), DT - gain * DT / 2], [-gain / tau, 1 - gain]])
    rho = max(abs(np.linalg.eigvals(closed)))
    assert rho < 1
    q1, q2, dq1, dq2 = e, 0.3, v, 0.0
    n = 400
    for _ in range(n):
        u = hold_input(q1, dq1, DT, U_MAX, gain, tau)
        q1, q2, dq1, dq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, K, DT)
    assert math.hypot(q1, dq1) <= 10 * (n + 1) * rho**n * math.hypot(e, v)
    assert math.hypot(q1, dq1) > 1e-3 * rho**n * math.hypot(e, v)  # it did not jump to zero
    assert hold_input(5.0, 0.0, DT, U_MAX, gain, tau) == -U_MAX  # clipped
    assert hold_input(-5.0, 0.0, DT, U_MAX, gain, tau) == U_MAX


def test_full_gain_hold_leaves_the_base_only_one_step_of_input_noise() -> None:
    """Under input noise ``n ~ N(0, s^2)`` held over each step, the speed after a full-gain step is
    ``-e / tau + n dt``: its spread is ``s dt``, the least any law allows."""
    s, tau = 0.3, 2.0
    rng = np.random.default_rng(3)
    q1, q2, dq1, dq2 = 0.0, 1.0, 0.0, 0.0
    speeds = []
    for _ in range(4000):
        u = hold_input(q1, dq1, DT, U_MAX, 1.0, tau) + s * float(rng.standard_normal())
        q1, q2, dq1, dq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, K, DT)
        speeds.append(dq1)
    assert np.std(speeds) == pytest.approx(s * DT, rel=0.05)


@pytest.mark.parametrize("q2", [0.4, 1.9, -2.7])
def test_input_moves_the_elbow_momentum_only_at_second_order(q2: float) -> None:
    """p = (1 + K cos q2) dq1 + dq2 from rest under a zero-mean input of amplitude a changes like a^2."""
    rng = np.random.default_rng(0)
    shape = rng.standard_normal(40)
    shape -= shape.mean()

    def momentum_change(a: float) -> float:
        s = (0.0, q2, 0.0, 0.0)
        for u in a * shape:
            s = integrator.step_scalar(*s, float(u), K, DT)
        return (1 + K * math.cos(s[1])) * s[2] + s[3]

    small, large = momentum_change(0.05), momentum_change(0.1)
    assert abs(small) < 1e-3 * 0.05  # first order would be about dt * a: it is far below
    assert large / small == pytest.approx(4.0, rel=0.05)


def test_noise_settings_follow_the_declared_levels() -> None:
    assert noise_settings(0.0, 0.0, DT) == {}
    assert noise_settings(0.1, 0.0, DT) == pytest.approx(
        {"align_tolerance": 0.01, "practical_band": 0.01, "hold_gain": 1.0, "hold_settle_time": 2.0}
    )
    assert noise_settings(0.0, 1e-4, DT) == pytest.approx(
        {"align_tolerance": 4e-4, "practical_band": 4e-4, "hold_gain": 0.4, "hold_settle_time": 0.25}
    )
    assert noise_settings(0.0, 1e-5, DT)["practical_band"] == 2.5e-4  # floor
    assert noise_settings(1.0, 0.0, DT)["practical_band"] == 0.02  # capped
    # mostly measurement noise: the elbow's momentum is known only roughly, so the band is narrower
    assert noise_settings(0.0, 1e-2, DT)["practical_band"] == 0.01
    assert noise_settings(0.1, 1e-2, DT)["practical_band"] == 0.01


def test_from_env_reads_the_declared_noise_and_explicit_settings_win() -> None:
    quiet = ThreePhaseController.from_env(gym.make("Underactuated2R-v0"), robust=False)
    assert quiet.config == ControllerConfig()  # nominal: the exact end game, unchanged
    noisy = ThreePhaseController.from_env(gym.make("Underactuated2R-v0", actuator_noise=0.3), robust=False)
    assert noisy.config.practical_band == pytest.approx(0.02)
    assert noisy.config.align_tolerance == pytest.approx(0.03)
    chosen = ThreePhaseController.from_env(
        gym.make("Underactuated2R-v0", actuator_noise=0.3), practical_band=0.005, robust=False
    )
    assert chosen.config.practical_band == 0.005


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("practical_band", -0.1),
        ("practical_band", math.nan),
        ("band_exit", 0.5),
        ("hold_gain", 0.0),
        ("hold_gain", 1.5),
        ("hold_settle_time", -1.0),
        ("undershoot_boost", 0.9),
        ("entry_floor", "yes"),
        ("shape_speed", 1),
    ],
)
def test_config_rejects_bad_band_settings(name: str, value: float) -> None:
    with pytest.raises(ValueError, match=name):
        ControllerConfig(**{name: value})  # type: ignore[arg-type]


def test_band_is_entered_with_a_small_momentum_and_left_only_outside_the_wider_band() -> None:
    ctrl = ThreePhaseController(K, DT, U_MAX, ControllerConfig(practical_band=0.01, align_tolerance=0.01))
    goal = np.array([0.2, 1.0])

    def act(state: list[float], start: bool = False) -> tuple[float, str]:
        obs = state_to_obs(np.array(state), goal)
        a, _ = ctrl.predict(obs[None], episode_start=np.array([start]))
        return float(a[0, 0]), ctrl.phase

    # inside the band, momentum small: one hold step on the base, towards where both joints' errors are equal
    a, phase = act([0.2 + 0.002, 1.0 + 0.003, 0.0, 0.0], start=True)
    assert phase == "hold"
    c = 1 + K * math.cos(1.003)
    z = 0.003 + c * 0.002
    expected = hold_input(0.002 - z / (1 + c), 0.0, DT, 0.95 * U_MAX, 1.0, 2.0)
    assert a * U_MAX == pytest.approx(expected, rel=1e-4)  # float32 observation
    # held: an elbow error between the band and band_exit times it keeps the hold
    _, phase = act([0.2, 1.0 + 0.03, 0.0, 0.0])
    assert phase == "hold"
    # out of the wider band: steering resumes
    _, phase = act([0.2, 1.0 + 0.05, 0.0, 0.0])
    assert phase != "hold"
    # entering again needs the narrow band: 0.03 is not enough now
    _, phase = act([0.2, 1.0 + 0.03, 0.0, 0.0], start=True)
    assert phase != "hold"
    # a momentum that would carry the elbow out within hold_drift_time keeps it steering
    _, phase = act([0.2, 1.0 + 0.003, 0.0, 0.01], start=True)
    assert phase != "hold"


def test_hold_moves_the_base_to_where_both_joints_errors_are_equal() -> None:
    """Only ``z = e2 + c e1`` stays while the base moves slowly: the hold takes the base to
    ``e1 = z / (1 + c)`` and the elbow to the same error, without steering."""
    ctrl = ThreePhaseController(K, DT, U_MAX, ControllerConfig(practical_band=0.02, align_tolerance=0.01))
    goal = np.array([0.2, 1.0])
    state = (0.2, 1.015, 0.0, 0.0)
    c = 1 + K * math.cos(1.015)
    z0 = 0.015
    for k in range(400):  # 10 s, five settle times
        a, _ = ctrl.predict(state_to_obs(np.array(state), goal)[None], episode_start=np.array([k == 0]))
        assert ctrl.phase == "hold"
        state = integrator.step_scalar(*state, float(a[0, 0]) * U_MAX, K, DT)
    e1, e2 = state[0] - goal[0], state[1] - goal[1]
    assert e1 == pytest.approx(z0 / (1 + c), rel=0.02)
    assert e2 == pytest.approx(e1, rel=0.05)
    assert e2 + c * e1 == pytest.approx(z0, abs=2e-4)


@pytest.mark.slow
@pytest.mark.parametrize(("noise", "seed"), [(0.1, 4100), (0.3, 4101)])
def test_reference_settles_and_holds_the_coarse_band_under_actuator_noise(
    noise: float, seed: int, reference_worst_error: Callable[[dict[str, Any], int], tuple[Any, float]]
) -> None:
    """Closed loop with persistent actuator noise: every error inside 0.05 (rad, rad/s) over the last 10 s
    of 120 s. Before the practical band the reference never left its alignment phase here."""
    _, worst = reference_worst_error({"actuator_noise": noise}, seed)
    assert worst < 0.05
