"""The JAX functional env beside its peers, in one run (needs the ``[jax]`` extra).

    python -m benchmarks.bench_jax [--out results/performance/bench_jax.md]

Prints (and with ``--out`` writes) a Markdown report:

- env-steps/s under ``jit(vmap)`` + ``lax.scan`` at 1,024, 16,384 and 65,536 envs, random actions, through the
  gymnax adapter, beside gymnax's ``Acrobot-v1`` the same way, and our compiled native vector env
  (``gym.make_vec``) at 16,384;
- env-steps/s through ``gym.make`` (one env) and ``gym.make_vec(..., vectorization_mode="vector_entry_point")``
  (one jitted step a call, arrays crossing to the device and back) at 1,024, 16,384 and 65,536 envs, beside
  ``phys2d/CartPole-v1`` the same way;
- the float32 drift: the largest state difference of JAX's default float32 from the float64 numpy env after
  1, 10, 100 and 1,000 steps of the same actions from the same states (5 seeds);
- training env-steps/s: rejax's PPO under one ``jit`` against SB3's PPO on our native vector env (the same
  64 envs x 64 steps a rollout, 8 epochs of 8 minibatches) at 2x64 and 2x256 ``tanh`` networks, and the
  evolution strategies' rollouts (``training.accelerated.es``, 512 members x 2 episodes of 60 s) against the
  same SB3 PPO (2x64).

Timings are the best of three runs after a compile; the machine and ``jax.devices()`` head the report.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import jax
import jax.numpy as jnp
import numpy as np

import underactuated_env
from benchmarks.report import emit
from underactuated_env.gymnax_env import Underactuated2RGymnax

T_SCAN = 200
SIZES = (1024, 16_384, 65_536)


def _best(run: Callable[[int], Any], repeats: int = 3) -> float:
    run(0)
    best = float("inf")
    for k in range(repeats):
        t0 = time.perf_counter()
        run(k + 1)
        best = min(best, time.perf_counter() - t0)
    return best


def _scan_rate(env: Any, params: Any, sample: Callable[[Any, int], Any], n: int) -> float:
    @jax.jit
    def rollout(key: Any) -> Any:
        _, state = jax.vmap(env.reset, in_axes=(0, None))(jax.random.split(key, n), params)

        def body(carry: Any, k: Any) -> tuple[Any, None]:
            state, total = carry
            out = jax.vmap(env.step, in_axes=(0, 0, 0, None))(jax.random.split(k, n), state, sample(k, n), params)
            return (out[1], total + out[2]), None

        (_, total), _ = jax.lax.scan(body, (state, jnp.zeros(n)), jax.random.split(key, T_SCAN))
        return total

    return n * T_SCAN / _best(lambda s: rollout(jax.random.PRNGKey(s)).block_until_ready())


def _single_rate(env_id: str, steps: int = 300) -> float:
    env = gym.make(env_id)
    env.reset(seed=0)
    space = env.action_space
    action = np.zeros(space.shape, space.dtype) if isinstance(space, gym.spaces.Box) else 0

    def run(_: int) -> None:
        for _ in range(steps):
            if env.step(action)[2]:
                env.reset()

    rate = steps / _best(run)
    env.close()
    return rate


def _make_vec_rate(env_id: str, n: int, steps: int, **kwargs: Any) -> float:
    env = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    env.reset(seed=0)
    space = env.action_space
    rng = np.random.default_rng(0)
    actions = [
        np.asarray(rng.uniform(-1, 1, space.shape), space.dtype)
        if np.dtype(space.dtype).kind == "f"
        else rng.integers(0, 2, space.shape)
        for _ in range(4)
    ]

    def run(_: int) -> None:
        for k in range(steps):
            out = env.step(actions[k % 4])
        np.asarray(out[0])

    rate = n * steps / _best(run)
    env.close()
    return rate


def _float32_drift() -> dict[int, float]:
    worst: dict[int, float] = {}
    for seed in range(5):
        ours, theirs = gym.make(underactuated_env.JAX_ENV_ID).unwrapped, gym.make("Underactuated2R-v0").unwrapped
        ours.reset(seed=seed)
        theirs.reset(seed=seed)
        ours.state = ours.state.at[:4].set(jnp.asarray(theirs.state, jnp.float32))  # type: ignore[attr-defined]
        for k, a in enumerate(np.random.default_rng(seed).uniform(-0.6, 0.6, (1000, 1)).astype(np.float32)):
            ours.step(a)
            terminated = theirs.step(a)[2]
            if k + 1 in (1, 10, 100, 1000):
                d = float(np.max(np.abs(np.asarray(ours.state[:4], np.float64) - theirs.state)))  # type: ignore[attr-defined]
                worst[k + 1] = max(worst.get(k + 1, 0.0), d)
            if terminated:
                break
    return worst


def _rejax_ppo_rate(hidden: tuple[int, ...], steps: int) -> float:
    from training.accelerated.agents import train

    hyper: dict[str, Any] = {"num_steps": 64, "num_epochs": 8, "num_minibatches": 8}
    train([0], steps, hidden, 64, **hyper)  # compiles
    return steps / train([1], steps, hidden, 64, **hyper)[2]


def _sb3_ppo_rate(hidden: tuple[int, ...], steps: int) -> float:
    import torch
    from stable_baselines3 import PPO

    from training.rl.vec_env import NativeVecEnv

    torch.set_num_threads(2)
    venv = NativeVecEnv(num_envs=64, seed=0)
    kwargs = {"net_arch": list(hidden), "activation_fn": torch.nn.Tanh}
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=512, n_epochs=8, policy_kwargs=kwargs, device="cpu", seed=0)
    model.learn(total_timesteps=4096)  # warm
    t0 = time.perf_counter()
    model.learn(total_timesteps=steps, reset_num_timesteps=False)
    return steps / (time.perf_counter() - t0)


def _es_rate(generations: int = 6) -> float:
    from training.accelerated.es import train

    _, history, _ = train(1, generations, 512, 2, 60.0, log=None)
    first, last = history[0], history[-1]  # the first generation holds the compile
    return (last["env_steps"] - first["env_steps"]) / (last["seconds"] - first["seconds"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.bench_jax", description=__doc__)
    parser.add_argument("--out", type=Path, default=None, help="write the report here (.md)")
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    if jax.config.jax_enable_x64:
        raise SystemExit("run without JAX_ENABLE_X64: the benchmark measures JAX's default float32")
    import gymnax

    ours = Underactuated2RGymnax()
    acrobot, acrobot_params = gymnax.make("Acrobot-v1")
    native = _make_vec_rate("Underactuated2R-v0", 16_384, 100)
    rows = []
    for n in SIZES:
        mine = _scan_rate(ours, ours.default_params, lambda k, n: jax.random.uniform(k, (n, 1), minval=-1, maxval=1), n)
        peer = _scan_rate(acrobot, acrobot_params, lambda k, n: jax.random.randint(k, (n,), 0, 3), n)
        rows.append(
            f"| `jit(vmap)` + `lax.scan`, {n:,} envs | {mine / 1e6:.2f}M | gymnax `Acrobot-v1` {peer / 1e6:.2f}M "
            f"| {mine / peer:.2f}x |"
        )
        if n == 16_384:
            rows.append(
                f"| the same | {mine / 1e6:.2f}M | our compiled vector env {native / 1e6:.2f}M | {mine / native:.2f}x |"
            )
    mine, peer = _single_rate(underactuated_env.JAX_ENV_ID), _single_rate("phys2d/CartPole-v1")
    rows.append(
        f"| `gym.make`, 1 env | {mine / 1e3:.1f}k | `phys2d/CartPole-v1` {peer / 1e3:.1f}k | {mine / peer:.2f}x |"
    )
    for n in SIZES:
        mine = _make_vec_rate(underactuated_env.JAX_ENV_ID, n, 20)
        peer = _make_vec_rate("phys2d/CartPole-v1", n, 20)
        rows.append(
            f"| `gym.make_vec(vector_entry_point)`, {n:,} envs | {mine / 1e6:.3f}M | `phys2d/CartPole-v1` "
            f"{peer / 1e6:.3f}M | {mine / peer:.2f}x |"
        )
        if n == 16_384:
            rows.append(
                f"| the same | {mine / 1e6:.3f}M | our compiled vector env {native / 1e6:.2f}M | {mine / native:.3f}x |"
            )
    drift = _float32_drift()
    training_rows = []
    sb3_small = 0.0
    for hidden, steps in (((64, 64), 2**20), ((256, 256), 2**18)):
        jax_rate, sb3_rate = _rejax_ppo_rate(hidden, steps), _sb3_ppo_rate(hidden, steps)
        sb3_small = sb3_small or sb3_rate
        training_rows.append(
            f"| PPO {hidden[0]}x{hidden[1]}, 64 envs | rejax {jax_rate / 1e3:.1f}k | SB3 on the native vector env "
            f"{sb3_rate / 1e3:.1f}k | {jax_rate / sb3_rate:.2f}x |"
        )
    es = _es_rate()
    training_rows.append(
        f"| ES rollouts (512 members x 2 episodes) | {es / 1e6:.2f}M | SB3 PPO 64x64 {sb3_small / 1e3:.1f}k "
        f"| {es / sb3_small:.0f}x |"
    )
    lines = [
        "# The JAX functional env beside its peers",
        "",
        f"Made by `python -m benchmarks.bench_jax`; {platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores, "
        f"jax {jax.__version__}, devices {[str(d) for d in jax.devices()]}"
        + ("" if any(d.platform == "gpu" for d in jax.devices()) else " (no GPU on this machine: CPU only)")
        + ". Env-steps/s, best of three runs after the compile.",
        "",
        "| path | `Underactuated2RJax-v0` | peer | ratio |",
        "|---|---:|---|---:|",
        *rows,
        "",
        "float32 (JAX's default) against the float64 numpy env, the same actions from the same states (5 seeds):",
        "",
        "| steps | largest state difference [rad, rad/s] |",
        "|---:|---:|",
        *(f"| {k} | {v:.1e} |" for k, v in drift.items()),
        "",
        "Training, env-steps/s (a steady run after the compile; the PPO update is compute-bound on 2 cores, ES has no",
        "backward pass):",
        "",
        "| trainer | JAX | peer | ratio |",
        "|---|---:|---|---:|",
        *training_rows,
        "",
    ]
    return emit(lines, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
