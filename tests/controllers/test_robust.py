"""``from_env`` builds the controller behind the layers for what the env declares (``controllers.robust``):
the right layers, the bare law on request, and a closed loop that reaches the goal where the bare law fails."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import pytest

import underactuated_env  # noqa: F401
from controllers import ThreePhaseController
from controllers.adaptation import AdaptiveCoupling
from controllers.arc_expert import ArcExpert
from controllers.estimation import KalmanFiltered
from controllers.latency import LatencyCompensated
from underactuated_env.evaluation import rollout, settling_time


def test_each_declaration_gets_its_layer_in_order() -> None:
    env = gym.make("Underactuated2R-v0", observation_noise=1e-3, observation_delay=1, plant_K_range=[0.4, 0.6])
    filtered = ThreePhaseController.from_env(env)
    assert isinstance(filtered, KalmanFiltered) and filtered.observation_delay == 1
    predicted = filtered.policy
    assert isinstance(predicted, LatencyCompensated) and predicted.observation_delay == 1
    identified = predicted.policy
    assert isinstance(identified, AdaptiveCoupling) and identified.K_range == (0.4, 0.6)
    assert not identified.identify_friction  # not under declared noise
    bare = ThreePhaseController.from_env(env, robust=False)
    assert isinstance(bare, ThreePhaseController)
    assert bare.config.practical_band > 0.0  # the declared noise still sets the bare law's tuning


def test_a_plain_env_gets_friction_identification_for_the_reference_and_nothing_for_arcs() -> None:
    env = gym.make("Underactuated2R-v0")
    reference = ThreePhaseController.from_env(env)
    assert isinstance(reference, AdaptiveCoupling) and reference.identify_friction and reference.K_range is None
    assert isinstance(ThreePhaseController.from_env(env, identify_friction=False), ThreePhaseController)
    assert isinstance(ArcExpert.from_env(env), ArcExpert)


@pytest.mark.parametrize(
    "declared",
    [{"observation_delay": 1}, {"action_delay": 2}, {"observation_noise": 1e-3}, {"plant_K_range": [0.3, 0.7]}],
)
def test_from_env_settles_where_the_bare_law_does_not(declared: dict[str, Any]) -> None:
    """Seed 11 (its goal and start), 120 s: settled inside 0.05 (rad, rad/s) and still there at the end."""

    def settles(robust: bool) -> bool:
        env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=4800, **declared)
        traj = rollout(env, ThreePhaseController.from_env(env, robust=robust), seed=11)
        t = settling_time(traj.times, traj.errors, 0.05, 0.05)
        return t is not None and t <= traj.times[-1] - 10.0

    assert settles(robust=True)
    assert not settles(robust=False)
