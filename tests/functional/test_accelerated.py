"""The trainers under jit (training.accelerated): ES and rejax's PPO write the policy they trained."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from training.accelerated import agents, es
from training.accelerated.mlp import MLPPolicy, forward, init_params, read


def test_episode_returns_sum_the_rewards_until_the_episode_ends() -> None:
    from underactuated_env.functional import Underactuated2RFunctional

    f = Underactuated2RFunctional()
    policy = {k: jnp.asarray(v) for k, v in init_params((10, 8, 1), es.OBS_SCALE, 4).items()}
    policy["W1"] = policy["W1"] * 400.0  # a bang-bang policy: some episodes hit the velocity limit
    keys = jax.random.split(jax.random.PRNGKey(0), 6)
    got = np.asarray(es.episode_returns(f, f.get_default_params(), policy, keys, 300))
    step = jax.jit(lambda s, a: f.transition(s, a, None))
    outcome, observe = jax.jit(f.outcome), jax.jit(lambda s: f.observation(s, None))
    ended = 0
    for key, total in zip(keys, got, strict=True):
        s, want = f.initial(key), 0.0
        for _ in range(300):
            a = forward(policy, observe(s), jnp)
            s = step(s, a)
            r, terminated, _ = outcome(a, s)
            want += float(r)
            if bool(terminated):
                ended += 1
                break
        np.testing.assert_allclose(total, want, rtol=1e-5)
    assert 0 < ended < 6


def test_es_writes_the_mean_policy_it_trained_and_counts_its_steps(tmp_path: Path) -> None:
    params, history, steps = es.train(seed=1, generations=3, population=8, episodes=2, horizon=1.0, log=None)
    assert steps == 3 * (8 * 2 * 40 + 2 * 40) == history[-1]["env_steps"]
    again, _, _ = es.train(seed=1, generations=3, population=8, episodes=2, horizon=1.0, log=None)
    other, _, _ = es.train(seed=2, generations=3, population=8, episodes=2, horizon=1.0, log=None)
    assert all(np.array_equal(params[k], again[k]) for k in params)
    assert not np.array_equal(params["W0"], other["W0"])
    assert not np.array_equal(params["W0"], init_params(es.SIZES, es.OBS_SCALE, 1)["W0"])  # it moved
    assert (
        es.main(
            ["--generations", "2", "--population", "8", "--episodes", "1", "--horizon", "1", "--out", str(tmp_path)]
        )
        == 0
    )
    saved, meta = read(tmp_path / "model.npz")
    obs = np.random.default_rng(0).uniform(-1, 1, (5, 10)).astype(np.float32)
    np.testing.assert_allclose(MLPPolicy(saved, meta).predict(obs)[0], np.asarray(forward(saved, obs, jnp)), atol=1e-6)
    assert meta["env_steps"] == 2 * (8 * 40 + 40) and meta["output"] == "tanh"


def test_rejax_ppo_trains_and_its_actor_becomes_the_same_mlp(tmp_path: Path) -> None:
    algo, states, _ = agents.train([0, 1], 4096, (16, 16), num_envs=16, num_steps=16, num_minibatches=4)
    actor: Any = jax.tree.map(lambda x: x[1], states.actor_ts.params)
    mlp = agents.actor_to_mlp(actor)
    obs = np.random.default_rng(1).uniform(-3, 3, (7, 10)).astype(np.float32)
    mean = algo.actor.apply(actor, jnp.asarray(obs), method="_action_dist").mean()
    np.testing.assert_allclose(forward(mlp, obs, np, "clip"), np.clip(np.asarray(mean), -1, 1), atol=1e-5)
    first = jax.tree.map(lambda x: x[0], states.actor_ts.params)
    assert not np.allclose(agents.actor_to_mlp(first)["W0"], mlp["W0"])  # the seeds trained apart
    assert (
        agents.main(
            [
                "--seeds",
                "3",
                "--total-timesteps",
                "4096",
                "--hidden",
                "8",
                "--num-envs",
                "16",
                "--num-steps",
                "16",
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    _, meta = read(tmp_path / "seed-3" / "model.npz")
    assert meta["output"] == "clip" and meta["env_steps"] == 4096


def test_rejax_sac_trains_and_its_actor_becomes_the_tanh_of_its_mean() -> None:
    algo, states, _ = agents.train([0], 2048, (16, 16), num_envs=8, algo="sac", fill_buffer=256, batch_size=64)
    actor: Any = jax.tree.map(lambda x: x[0], states.actor_ts.params)
    obs = np.random.default_rng(2).uniform(-3, 3, (7, 10)).astype(np.float32)
    mean = algo.actor.apply(actor, jnp.asarray(obs), method="_action_dist").mean()
    np.testing.assert_allclose(forward(agents.actor_to_mlp(actor), obs), np.tanh(np.asarray(mean)), atol=1e-5)
