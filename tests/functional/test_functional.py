"""The JAX functional env (underactuated_env.functional, .gymnax_env) against the numpy backend, in float64:
the same transition, reward, termination and episodes; jit, vmap and grad; Gymnasium's checks."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import jax
import jax.numpy as jnp
import numpy as np
import pytest

import underactuated_env
from underactuated_env import integrator
from underactuated_env.functional import Params, Underactuated2RFunctional, jax_step
from underactuated_env.gymnax_env import Underactuated2RGymnax
from underactuated_env.task import state_to_obs


@pytest.fixture(autouse=True, scope="module")
def float64() -> Any:
    """These tests compare with the numpy env in float64; the switch is process-wide, so it is undone after."""
    jax.config.update("jax_enable_x64", True)
    yield
    jax.config.update("jax_enable_x64", False)


def _numpy_env(seed: int, **kwargs: Any) -> gym.Env[Any, Any]:
    env = gym.make("Underactuated2R-v0", **kwargs)
    env.reset(seed=seed)
    return env


def test_one_step_equals_the_numpy_backend_on_random_states_arms_and_periods() -> None:
    rng = np.random.default_rng(0)
    n = 2000
    states = np.column_stack([rng.uniform(-np.pi, np.pi, (n, 2)), rng.uniform(-8, 8, (n, 2))])
    u = rng.uniform(-10, 10, n)
    K = rng.uniform(0.1, 5.0, n)
    dt = rng.choice([0.01, 0.025, 0.05, 0.1], n)
    speed = integrator.step_speed(states[:, 2], states[:, 3], u, dt)
    bound = int(np.max(integrator.substeps_for(speed, abs(u), dt, K)))  # type: ignore[arg-type]
    ours = np.asarray(
        jax.jit(jax.vmap(jax_step, in_axes=(0, 0, 0, 0, None)), static_argnums=4)(states, u, K, dt, bound)
    )
    theirs = np.array([integrator.step(s, ui, Ki, float(d)) for s, ui, Ki, d in zip(states, u, K, dt, strict=True)])
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-12)


def test_a_thousand_steps_from_the_same_seed_match_the_numpy_env() -> None:
    """gym.make of both ids, the same seed and actions: states, observations, rewards and flags agree."""
    for seed in (3, 11):
        ours: Any = gym.make("Underactuated2RJax-v0").unwrapped
        theirs: Any = _numpy_env(seed).unwrapped
        ours.reset(seed=seed)
        np.testing.assert_allclose(np.asarray(ours.state[:4]), theirs.state, rtol=0, atol=1e-15)  # XLA may fuse
        ours.state = ours.state.at[:4].set(theirs.state)  # the transitions alone from here
        actions = np.random.default_rng(seed).uniform(-0.6, 0.6, (1000, 1)).astype(np.float32)
        worst = 0.0
        for a in actions:
            o1, r1, term1, _, info1 = ours.step(a)
            o2, r2, term2, _, info2 = theirs.step(a)  # floats
            worst = max(worst, float(np.max(np.abs(np.asarray(ours.state[:4]) - theirs.state))))
            np.testing.assert_allclose(np.asarray(o1), o2, rtol=0, atol=2e-7)  # float32 rounding of the same value
            assert abs(r1 - r2) < 1e-9 and term1 == term2 and bool(info1["is_success"]) == info2["is_success"]
            if term2:
                break
        # each step agrees to rounding (the test above); the chaotic elbow grows those last bits over 1000 steps
        # (measured: 1.7e-12 for seed 3, 1e-13 for others)
        assert worst < 1e-11, worst


def test_the_velocity_limit_ends_both_envs_on_the_same_step() -> None:
    ours: Any = gym.make("Underactuated2RJax-v0").unwrapped
    theirs: Any = _numpy_env(5).unwrapped
    ours.reset(seed=5)
    steps = 0
    while steps < 400:  # full acceleration: the base passes 10 rad/s after 40 steps
        steps += 1
        r1, t1 = ours.step(np.ones(1, np.float32))[1:3]
        r2, t2 = theirs.step(np.ones(1, np.float32))[1:3]
        assert t1 == t2 and abs(r1 - r2) < 1e-6
        if t2:
            break
    assert t2 and 35 < steps < 45 and r2 < -1000 + 1


def test_initial_states_and_observations_follow_the_numpy_rules() -> None:
    f = Underactuated2RFunctional(goal_range=0.3)
    draws = np.random.default_rng(1).random((50, 6))
    arm = jax.vmap(f.initial_from_draws)(draws)
    env: Any = gym.make("Underactuated2R-v0", goal_range=0.3).unwrapped
    for r, s, g in zip(draws, np.asarray(arm[:, :4]), np.asarray(arm[:, 4:6]), strict=True):
        q1, q2, dq1, dq2, g1, g2 = env.scale_draws(*r.tolist())
        np.testing.assert_allclose(s, [q1, q2, dq1, dq2], atol=1e-15)
        np.testing.assert_allclose(g, underactuated_env.wrap_angle([g1, g2]), atol=1e-15)
    obs = jax.vmap(f.observation, in_axes=(0, None))(arm, None)
    np.testing.assert_allclose(np.asarray(obs), state_to_obs(arm[:, :4], arm[:, 4:6], 10.0), atol=2e-7)


def test_vmap_of_the_transition_equals_it_state_by_state() -> None:
    f = Underactuated2RFunctional()
    keys = jax.random.split(jax.random.PRNGKey(0), 64)
    arm = jax.vmap(f.initial)(keys)
    actions = jax.random.uniform(jax.random.PRNGKey(1), (64, 1), minval=-1, maxval=1)
    batched = jax.jit(jax.vmap(f.transition))(arm, actions, keys)
    for i in (0, 17, 63):
        np.testing.assert_array_equal(np.asarray(f.transition(arm[i], actions[i], keys[i])), np.asarray(batched[i]))


def test_the_gradient_of_a_rollout_matches_finite_differences() -> None:
    f = Underactuated2RFunctional()
    arm = f.initial(jax.random.PRNGKey(2))

    def final_q2(actions: Any) -> Any:
        def body(state: Any, a: Any) -> tuple[Any, None]:
            return f.transition(state, a, None), None

        end, _ = jax.lax.scan(body, arm, actions[:, None])
        return end[1]

    actions = jnp.asarray(np.random.default_rng(3).uniform(-0.5, 0.5, 40))
    grad = np.asarray(jax.jit(jax.grad(final_q2))(actions))
    h = 1e-6
    for k in (0, 13, 39):
        e = np.zeros(40)
        e[k] = h
        fd = (float(final_q2(actions + e)) - float(final_q2(actions - e))) / (2 * h)
        assert abs(grad[k] - fd) < 1e-6 * max(1.0, abs(fd)), (k, grad[k], fd)
    assert np.abs(grad).max() > 1e-3  # the elbow does depend on the base's inputs


def test_params_are_traced_not_baked_in() -> None:
    """One jitted transition serves arms with other K and dt (params are a pytree)."""
    f = Underactuated2RFunctional()
    step = jax.jit(f.transition)
    arm = f.initial(jax.random.PRNGKey(4))
    for K, dt in ((0.2, 0.02), (0.9, 0.025)):
        got = step(arm, jnp.ones(1) * 0.3, None, Params(K=K, dt=dt))
        want = integrator.step(np.asarray(arm[:4]), 3.0, K, dt)
        np.testing.assert_allclose(np.asarray(got[:4]), want, atol=1e-12)


def test_gymnasium_checks_pass_through_the_wrappers() -> None:
    from gymnasium.utils.env_checker import check_env
    from gymnasium.wrappers import JaxToNumpy

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings("ignore", message=".*is different from the unwrapped version")  # JaxToNumpy itself
        check_env(JaxToNumpy(gym.make("Underactuated2RJax-v0").unwrapped), skip_render_check=True)
    vec = gym.make_vec("Underactuated2RJax-v0", num_envs=8, vectorization_mode="vector_entry_point")
    obs, _ = vec.reset(seed=0)
    assert obs.shape == (8, 10) and vec.action_space.shape == (8, 1)
    for _ in range(60):  # full acceleration ends every episode; next-step autoreset restarts them
        obs, reward, *_ = vec.step(np.ones((8, 1), np.float32))
        assert bool(jnp.all(jnp.isfinite(obs))) and reward.shape == (8,)
    assert bool(jnp.all(jnp.abs(obs[:, 4]) <= 10.0))


def test_the_vector_env_steps_each_sub_env_as_the_functional_env_and_restarts_the_ended_next_step() -> None:
    vec: Any = gym.make_vec("Underactuated2RJax-v0", num_envs=4, vectorization_mode="vector_entry_point")
    vec.reset(seed=1)
    f = Underactuated2RFunctional()
    transition, reward_of = jax.jit(f.transition), jax.jit(f.reward)
    observe = jax.jit(jax.vmap(f.observation, (0, None)))
    actions = np.array([[1.0], [1.0], [0.0], [-0.2]], np.float32)  # the first two reach the velocity limit
    done = np.zeros(4, bool)
    restarted = 0
    for _ in range(80):
        before = np.asarray(vec.state)
        obs, reward, terminated, truncated, _ = vec.step(actions)
        for i in range(4):
            if done[i]:  # the step after the end: a new episode, reward 0, flags false
                assert float(reward[i]) == 0.0 and not bool(terminated[i]) and int(vec.steps[i]) == 0
                restarted += 1
                continue
            want = transition(jnp.asarray(before[i]), jnp.asarray(actions[i]), None)
            np.testing.assert_allclose(np.asarray(vec.state)[i], np.asarray(want), rtol=0, atol=1e-14)  # XLA fusion
            np.testing.assert_allclose(float(reward[i]), float(reward_of(None, actions[i], want, None)), rtol=1e-12)
        want_obs = observe(vec.state, None)
        np.testing.assert_allclose(np.asarray(obs), np.asarray(want_obs), rtol=0, atol=1e-7)
        done = np.asarray(terminated) | np.asarray(truncated)
        assert not done[2:].any()
    assert restarted >= 2


def test_the_gymnax_adapter_restarts_ended_episodes_and_truncates_at_its_length() -> None:
    from underactuated_env.gymnax_env import GymnaxParams

    env = Underactuated2RGymnax()
    params = GymnaxParams(max_steps_in_episode=5)
    _, state = env.reset(jax.random.PRNGKey(0), params)
    step = jax.jit(env.step)
    dones = []
    for k in range(12):
        _, state, _, done, info = step(jax.random.PRNGKey(k + 1), state, jnp.zeros(1), params)
        dones.append(bool(done))
        assert int(state.time) == (k + 1) % 5
    assert dones == [k % 5 == 4 for k in range(12)] and bool(info["truncated"]) is False
    assert env.observation_space(params).shape == (10,) and env.action_space(params).shape == (1,)


def test_bad_arguments_are_refused_by_name() -> None:
    with pytest.raises(ValueError, match="unknown parameters"):
        Underactuated2RFunctional(gravity=9.81)
    with pytest.raises(ValueError, match="dt must be a finite number > 0"):
        Underactuated2RFunctional(dt=0.0)
    with pytest.raises(ValueError, match="takes no reset options"):
        gym.make("Underactuated2RJax-v0").reset(seed=0, options={"goal": [0, 0]})
