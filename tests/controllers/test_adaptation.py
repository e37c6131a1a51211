"""Online identification of K (model mismatch) and of the elbow's friction: the estimators against the
integrator, the wrapper's rebuilds."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from numpy.typing import NDArray

import underactuated_env  # noqa: F401 (registers the env ids)
from controllers import ThreePhaseController
from controllers.adaptation import AdaptiveCoupling, CouplingEstimator, FrictionEstimator, adapt
from training.harness.registry import make_policy
from underactuated_env import integrator
from underactuated_env.evaluation import goal_errors, rollout, settling_time

DT = 0.025


def _transitions(
    K: float, steps: int, seed: int, friction: float = 0.0
) -> list[tuple[NDArray[np.float64], float, NDArray[np.float64]]]:
    """A random-input trajectory on the env's integrator: (state, u, next state) per period."""
    rng = np.random.default_rng(seed)
    x = np.array([0.0, 0.7, 0.0, 0.0])
    out = []
    for _ in range(steps):
        u = float(rng.uniform(-5.0, 5.0)) - 2.0 * x[2]  # a little damping keeps the speeds moderate
        nxt = integrator.step(x, u, K, DT, friction=friction)
        out.append((x, u, nxt))
        x = nxt
    return out


@pytest.mark.parametrize("K", [0.1, 0.35, 0.7, 2.0])
def test_estimator_recovers_the_plants_K_from_its_transitions(K: float) -> None:
    est = CouplingEstimator(DT, (0.01, 10.0))
    for before, u, after in _transitions(K, 400, seed=1):
        est.add(before, u, after)
    K_hat = est.estimate()
    assert K_hat is not None
    assert K_hat == pytest.approx(K, rel=2e-3)  # the trapezoidal rule's error, O(dt^2) relative


@pytest.mark.parametrize("plant", [0.1, 0.45, 0.55, 2.0])
def test_the_integrators_regressor_has_no_trapezoidal_bias(plant: float) -> None:
    """Linearized at K0 = 0.5, the integrator's own regressor leaves an error second order in K - K0 (one
    period's); the trapezoidal regressor's O(dt^2) bias stays whatever K0. Within 10% of K0 the first is
    over 20x closer."""

    def error(K0: float | None) -> float:
        est = CouplingEstimator(DT, (0.01, 10.0), K0=K0)
        for before, u, after in _transitions(plant, 400, seed=1):
            est.add(before, u, after)
        K_hat = est.estimate()
        assert K_hat is not None
        return abs(K_hat - plant) / plant

    exact, trapezoid = error(0.5), error(None)
    assert exact < 2e-5
    if abs(plant - 0.5) <= 0.05:
        assert exact < 1e-6 and exact * 20 < trapezoid


def test_estimator_clips_into_the_declared_range_and_waits_for_motion() -> None:
    est = CouplingEstimator(DT, (0.4, 0.6))
    assert est.estimate() is None  # no data
    rest = np.array([0.0, 0.5, 0.0, 0.0])
    est.add(rest, 0.0, rest)  # at rest with u = 0 nothing depends on K
    assert est.estimate() is None and est.excitation == 0.0
    for before, u, after in _transitions(0.2, 200, seed=2):
        est.add(before, u, after)
    assert est.estimate() == 0.4


@pytest.mark.parametrize("K_range", [(0.6, 0.4), (0.0, 0.5), (0.3, float("nan"))])
def test_bad_K_range_is_refused(K_range: tuple[float, float]) -> None:
    with pytest.raises(ValueError, match="K_range"):
        CouplingEstimator(DT, K_range)
    with pytest.raises(ValueError, match="K_range"):
        AdaptiveCoupling(lambda K, c: None, 0.5, DT, 10.0, 10.0, K_range)


def test_wrapper_rebuilds_the_policy_on_the_plants_K() -> None:
    env = gym.make("Underactuated2R-v0", plant_K_range=[0.3, 0.7], terminate_on_success=False)
    built: list[float] = []

    def make(K: float, friction: float) -> Any:
        assert friction == 0.0  # not identified unless asked for
        built.append(K)
        return ThreePhaseController(K, DT, 10.0)

    policy = AdaptiveCoupling(make, 0.5, DT, 10.0, 10.0, (0.3, 0.7))
    obs, _ = env.reset(seed=7102)
    plant_K = env.unwrapped.plant_K  # type: ignore[attr-defined]
    assert abs(plant_K - 0.5) > 0.05  # a real mismatch
    for _ in range(200):
        action, _ = policy.predict(obs)
        obs, *_ = env.step(action)
    assert built[0] == 0.5 and len(built) >= 2  # started on the nominal K, then rebuilt
    assert policy.planning_K() == pytest.approx(plant_K, rel=0.02)


def test_adapt_wraps_only_when_the_env_declares_a_K_range() -> None:
    plain = adapt(lambda K, c: ("policy", K, c), gym.make("Underactuated2R-v0"))
    assert plain == ("policy", 0.5, 0.0)
    wrapped = adapt(lambda K, c: ("policy", K, c), gym.make("Underactuated2R-v0", plant_K_range=[0.4, 0.6]))
    assert isinstance(wrapped, AdaptiveCoupling) and wrapped.K_range == (0.4, 0.6)
    assert not wrapped.identify_friction
    frictional = adapt(lambda K, c: ("policy", K, c), gym.make("Underactuated2R-v0"), identify_friction=True)
    assert isinstance(frictional, AdaptiveCoupling) and frictional.K_range is None
    noisy_envs = [
        gym.make("Underactuated2R-v0", actuator_noise=0.1),
        gym.make("Underactuated2R-v0", observation_noise=1e-3),
    ]
    for noisy_env in noisy_envs:  # declared noise: friction is not identified
        noisy = adapt(lambda K, c: ("policy", K, c), noisy_env, identify_friction=True)
        assert noisy == ("policy", 0.5, 0.0)


@pytest.mark.slow
def test_mismatched_episode_settles_with_adaptation() -> None:
    """Seed 7102 with the plant's K drawn from [0.3, 0.7]: without identification the reference did not
    settle within 0.05 in 120 s; with it, it settles at 1e-3 and stays."""
    env = gym.make("Underactuated2R-v0", plant_K_range=[0.3, 0.7], terminate_on_success=False, max_episode_steps=4800)
    traj = rollout(env, make_policy("reference", env), seed=7102)
    t = settling_time(np.arange(len(traj.states), dtype=np.float64) * DT, goal_errors(traj.states, traj.goal))
    assert t is not None and t < 100.0


def test_every_model_based_policy_is_loaded_behind_the_identification() -> None:
    """reference, paper and optimal are rebuilt on the identified K; the optimal controllers of one K share
    one planner (its transcriptions are costly to build), those of another K get their own."""
    env = gym.make("Underactuated2R-v0", plant_K_range=[0.3, 0.7])
    for spec in ("reference", "paper", "optimal"):
        policy = make_policy(spec, env)
        assert isinstance(policy, AdaptiveCoupling), spec
        a, b, c = policy.make_policy(0.5, 0.0), policy.make_policy(0.5, 0.0), policy.make_policy(0.4, 0.0)
        assert policy.identify_friction == (spec == "reference")  # the paper's design and optimal: not
        assert a is not b and (a.K, b.K, c.K) == (0.5, 0.5, 0.4)
        if spec == "optimal":
            assert a.solver is b.solver and c.solver is not a.solver and c.solver.K == 0.4


@pytest.mark.parametrize("friction", [0.01, 0.03, 0.1])
def test_friction_estimator_recovers_the_elbows_friction_from_its_transitions(friction: float) -> None:
    """The residual against one frictionless period is ``-c`` times the period's change of q2, to O(c^2 dt^2)."""
    est = FrictionEstimator(DT, 0.5)
    for before, u, after in _transitions(0.5, 400, seed=1, friction=friction):
        est.add(before, u, after)
    found = est.estimate()
    assert found is not None
    assert found[0] == pytest.approx(friction, rel=0.01)
    assert found[1] < 0.01 * friction  # the fit leaves a small standard error
    assert est.significant() == found[0]


def test_friction_estimator_finds_none_on_the_frictionless_model() -> None:
    est = FrictionEstimator(DT, 0.5)
    assert est.estimate() is None
    for before, u, after in _transitions(0.5, 400, seed=2):
        est.add(before, u, after)
    found = est.estimate()
    assert found is not None and found[0] < 1e-9
    assert est.significant() is None


def test_friction_estimator_is_not_fooled_by_noise() -> None:
    """Measurement noise on the frictionless model: the estimate stays within its five standard errors."""
    rng = np.random.default_rng(5)
    est = FrictionEstimator(DT, 0.5)
    for before, u, after in _transitions(0.5, 800, seed=3):
        est.add(before + 1e-3 * rng.standard_normal(4), u, after + 1e-3 * rng.standard_normal(4))
    assert est.significant() is None


@pytest.mark.parametrize(("K", "friction"), [(0.35, 0.0), (0.7, 0.0), (0.35, 0.03), (0.7, 0.1)])
def test_joint_fit_separates_an_error_in_K_from_friction(K: float, friction: float) -> None:
    """The plant's K differs from the nominal 0.5: with the coupling's regressor beside the friction's, the
    fit finds the friction (or none); alone, the error in K stays in its residual and blurs the estimate."""
    joint, alone = FrictionEstimator(DT, 0.5, with_coupling=True), FrictionEstimator(DT, 0.5)
    for before, u, after in _transitions(K, 400, seed=4, friction=friction):
        joint.add(before, u, after)
        alone.add(before, u, after)
    found, blurred = joint.estimate(), alone.estimate()
    assert found is not None and blurred is not None
    assert found[0] == pytest.approx(friction, abs=0.02 * friction + 1e-3)
    assert (joint.significant() is None) == (friction == 0.0)
    assert blurred[1] > 100 * found[1]


def test_controller_refuses_a_bad_friction_and_keeps_it_across_config_changes() -> None:
    for bad in (-0.1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="friction"):
            ThreePhaseController(0.5, DT, 10.0, friction=bad)
    ctrl = ThreePhaseController(0.5, DT, 10.0, friction=0.04)
    assert ctrl.with_config(eta=0.5).friction == 0.04
    assert ctrl.steering.model.friction == 0.04  # what its cycles are simulated with


def test_the_reference_identifies_the_plants_friction_and_plans_with_it() -> None:
    env = gym.make("Underactuated2R-v0", elbow_friction=0.05, terminate_on_success=False)
    policy = make_policy("reference", env)
    assert isinstance(policy, AdaptiveCoupling)
    obs, _ = env.reset(seed=7204)
    for _ in range(400):
        action, _ = policy.predict(obs)
        obs, *_ = env.step(action)
    assert policy.planning_friction() == pytest.approx(0.05, rel=0.2)
    assert policy._envs[0].policy.friction == policy.planning_friction()  # the controller plans with it
    assert policy.planning_K() == 0.5  # K is not identified without a declared range


@pytest.mark.slow
def test_frictional_livelock_settles_with_the_identification() -> None:
    """Seed 7204 with elbow friction 0.03 1/s: planned on the frictionless model, the contraction ended
    4e-4 rad past the goal every time and went round again from 85 s to the end of 120 s (a livelock);
    with the friction identified it settles within 0.05 and stays."""
    env = gym.make("Underactuated2R-v0", elbow_friction=0.03, terminate_on_success=False, max_episode_steps=4800)
    traj = rollout(env, make_policy("reference", env), seed=7204)
    times = np.arange(len(traj.states), dtype=np.float64) * DT
    t = settling_time(times, goal_errors(traj.states, traj.goal), 0.05, 0.05)
    assert t is not None and t < 110.0
