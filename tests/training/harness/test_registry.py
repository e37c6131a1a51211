"""The policy registry: names and prefixes to entry points, kinds, plug-ins, and the errors."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from controllers import ThreePhaseController
from controllers.estimation import KalmanFiltered
from controllers.latency import LatencyCompensated
from training.harness import registry
from training.harness.baselines import BasePD, ConstantPolicy
from training.harness.leaderboard import committed_agents

AGENTS = Path(__file__).resolve().parents[3] / "agents"


def plugin_loader(argument: str, env: gym.Env, seed: int | None = None) -> ConstantPolicy:
    """A plug-in's loader: a constant action read from the spec (``const:0.5``)."""
    return ConstantPolicy(float(argument))


def test_a_plugin_registers_a_prefix_and_the_harness_builds_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(registry, "_registry", dict(registry.registered()))
    registry.register("const:", f"{__name__}:plugin_loader", "baseline", "a constant action")
    policy = registry.make_policy("const:0.25", gym.make("Underactuated2R-v0"))
    action, _ = policy.predict(np.zeros((3, 10), dtype=np.float32))
    np.testing.assert_array_equal(action, np.full((3, 1), 0.25, dtype=np.float32))
    assert registry.kind_of("const:1") == "baseline"
    with pytest.raises(ValueError, match="already registered"):
        registry.register("const:", "somewhere.else:loader", "baseline")


def test_unknown_specs_and_bad_registrations_are_refused_by_name() -> None:
    env = gym.make("Underactuated2R-v0")
    with pytest.raises(ValueError, match=r"unknown policy 'nonsense'.*reference"):
        registry.make_policy("nonsense", env)
    with pytest.raises(ValueError, match="unknown policy 'cycleclone:'"):
        registry.make_policy("cycleclone:", env)  # a prefix needs its argument
    with pytest.raises(ValueError, match="module:function"):
        registry.register("x", "no_colon", "baseline")
    with pytest.raises(ValueError, match="kind"):
        registry.register("x", "a:b", "clever")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="word or a prefix"):
        registry.register("a:b:", "a:b", "baseline")


def test_an_entry_point_that_does_not_import_names_the_policy(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(registry, "_registry", dict(registry.registered()))
    registry.register("ghost", "no_such_module_anywhere:load", "baseline")
    with pytest.raises(ValueError, match=r"policy 'ghost'.*cannot be imported"):
        registry.make_policy("ghost", gym.make("Underactuated2R-v0"))


def test_the_reference_is_what_from_env_returns(monkeypatch: pytest.MonkeyPatch) -> None:
    sentinel = object()
    calls = []

    def from_env(env: gym.Env, **kwargs: object) -> object:
        calls.append(kwargs)
        return sentinel

    monkeypatch.setattr(ThreePhaseController, "from_env", staticmethod(from_env))
    env = gym.make("Underactuated2R-v0", action_delay=1)
    assert registry.make_policy("reference", env) is sentinel and calls == [{}]


def test_the_reference_on_a_delayed_env_is_the_delay_predictor_around_the_controller() -> None:
    policy = registry.make_policy("reference", gym.make("Underactuated2R-v0", observation_delay=2))
    assert isinstance(policy, LatencyCompensated) and policy.observation_delay == 2


def test_kinds_of_the_committed_agents() -> None:
    kinds = {registry.kind_of(f"{algo}:{path}") for algo, _, path in committed_agents(AGENTS)}
    assert kinds == {"end-to-end", "structured"}
    primitive = next(p for a, _, p in committed_agents(AGENTS) if p.parent.parent.name == "primitive-random")
    assert registry.kind_of(f"ppo:{primitive}") == "structured"  # one action is a 1 s hand-written cycle
    assert registry.kind_of("ppo:agents/td3/random-goals/seed-0/model.zip") == "end-to-end"
    assert registry.kind_of("cycleclone:anything") == "structured"
    assert {registry.kind_of(s) for s in ("reference", "paper", "optimal", "arcs")} == {"model-based"}
    assert {registry.kind_of(s) for s in ("zero", "random")} == {"baseline"}


def _fly(spec: str, steps: int = 200, **disturbances: Any) -> np.ndarray:
    """The true states (steps, 4) of one L0-like episode (seed 3) flown by ``spec`` on a disturbed env."""
    env = gym.make("Underactuated2R-v0", goal_range=0.2, init_velocity_range=0.0, **disturbances)
    policy = registry.make_policy(spec, env)
    obs, _ = env.reset(seed=3)
    states = []
    for k in range(steps):
        action, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        obs, *_ = env.step(action)
        states.append(env.unwrapped.state.copy())  # type: ignore[attr-defined]
    return np.array(states)


def test_a_layered_policy_flies_through_a_delay_as_if_there_were_none() -> None:
    """``layered:SPEC`` puts SPEC behind the declared layers: under a 2-step observation delay the predictor
    rebuilds the present state from the stale one and the inputs issued since, so the layered PD flies the
    undelayed PD's trajectory (to float32 actions), where the bare PD, acting on stale states, departs."""
    undelayed = _fly("pd")
    np.testing.assert_allclose(_fly("layered:pd", observation_delay=2), undelayed, atol=1e-7)
    assert np.abs(_fly("pd", observation_delay=2) - undelayed).max() > 1e-3


def test_layered_builds_the_declared_layers_around_the_named_policy_and_keeps_its_kind() -> None:
    plain = registry.make_policy("layered:pd", gym.make("Underactuated2R-v0"))
    assert isinstance(plain, BasePD)  # nothing declared: no layer
    noisy = registry.make_policy("layered:pd", gym.make("Underactuated2R-v0", observation_noise=1e-3, action_delay=1))
    assert isinstance(noisy, KalmanFiltered) and isinstance(noisy.policy, LatencyCompensated)
    assert isinstance(noisy.policy.policy, BasePD)
    assert registry.kind_of("layered:pd") == "baseline"
    assert registry.kind_of("layered:ppo:agents/td3/random-goals/seed-0/model.zip") == "end-to-end"
    for spec, match in (("layered:", "unknown policy .layered:."), ("layered:layered:pd", "already behind")):
        with pytest.raises(ValueError, match=match):
            registry.make_policy(spec, gym.make("Underactuated2R-v0"))
