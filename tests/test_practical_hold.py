"""The reference under noise: the PD hold of the base, the elbow's momentum, the noise-aware settings."""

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


def test_hold_input_decays_at_the_rate_of_the_sampled_closed_loop() -> None:
    """ZOH double integrator under the PD: the error shrinks like the spectral radius of the sampled loop."""
    w = 8.0
    closed = np.array([[1 - (w * DT) ** 2 / 2, DT - w * DT**2], [-(w**2) * DT, 1 - 2 * w * DT]])
    rho = max(abs(np.linalg.eigvals(closed)))
    assert rho < 1
    q1, q2, dq1, dq2 = 0.01, 0.3, 0.02, 0.0
    n = 200
    for _ in range(n):
        u = hold_input(q1, dq1, w, U_MAX)
        q1, q2, dq1, dq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, K, DT)
    # a repeated eigenvalue: the error is bounded by (n + 1) rho^n times the start's, not rho^n alone
    assert math.hypot(q1, dq1) <= 10 * (n + 1) * rho**n * math.hypot(0.01, 0.02)
    assert math.hypot(q1, dq1) > 0  # it did not jump to zero: the bound above is what was tested
    assert hold_input(1.0, 0.0, w, U_MAX) == -U_MAX  # clipped
    assert hold_input(-1.0, 0.0, w, U_MAX) == U_MAX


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
    assert noise_settings(0.1, 0.0, DT) == pytest.approx({"align_tolerance": 0.01, "practical_band": 0.01})
    assert noise_settings(0.0, 1e-4, DT) == pytest.approx({"align_tolerance": 4e-4, "practical_band": 4e-4})
    assert noise_settings(0.0, 1e-5, DT)["practical_band"] == 2.5e-4  # floor
    assert noise_settings(1.0, 0.0, DT)["practical_band"] == 0.02  # capped
    # mostly measurement noise: the elbow's momentum is known only roughly, so the band is narrower
    assert noise_settings(0.0, 1e-2, DT)["practical_band"] == 0.01
    assert noise_settings(0.1, 1e-2, DT)["practical_band"] == 0.01


def test_from_env_reads_the_declared_noise_and_explicit_settings_win() -> None:
    quiet = ThreePhaseController.from_env(gym.make("Underactuated2R-v0"))
    assert quiet.config == ControllerConfig()  # nominal: the exact end game, unchanged
    noisy = ThreePhaseController.from_env(gym.make("Underactuated2R-v0", actuator_noise=0.3))
    assert noisy.config.practical_band == pytest.approx(0.02)
    assert noisy.config.align_tolerance == pytest.approx(0.03)
    chosen = ThreePhaseController.from_env(gym.make("Underactuated2R-v0", actuator_noise=0.3), practical_band=0.005)
    assert chosen.config.practical_band == 0.005


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("practical_band", -0.1),
        ("practical_band", math.nan),
        ("band_exit", 0.5),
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

    # inside the band, momentum small: one PD step on the base
    a, phase = act([0.2 + 0.002, 1.0 + 0.003, 0.0, 0.0], start=True)
    assert phase == "hold"
    assert a * U_MAX == pytest.approx(hold_input(0.002, 0.0, 8.0, 0.95 * U_MAX), rel=1e-5)  # float32 observation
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


@pytest.mark.slow
@pytest.mark.parametrize(("noise", "seed"), [(0.1, 4100), (0.3, 4101)])
def test_reference_settles_and_holds_the_coarse_band_under_actuator_noise(
    noise: float, seed: int, reference_worst_error: Callable[[dict[str, Any], int], tuple[Any, float]]
) -> None:
    """Closed loop with persistent actuator noise: every error inside 0.05 (rad, rad/s) over the last 10 s
    of 120 s. Before the practical band the reference never left its alignment phase here."""
    _, worst = reference_worst_error({"actuator_noise": noise}, seed)
    assert worst < 0.05
