"""PPO training throughput on the native vector env against DummyVecEnv of single envs.

    python -m benchmarks.bench_sb3 [--repeats 3] [--n-envs 16 256] [--rollouts 8]

Same PPO hyperparameters on both; medians of alternating runs of ``model.learn``.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium as gym
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

import underactuated_env  # noqa: F401
from benchmarks.bench_env import machine
from training.rl.vec_env import NativeVecEnv


def rate(venv: VecEnv, timesteps: int) -> float:
    model = PPO("MlpPolicy", venv, n_steps=128, batch_size=256, n_epochs=4, seed=0, device="cpu", verbose=0)
    start = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    return model.num_timesteps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.bench_sb3", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--n-envs", type=int, nargs="+", default=[16, 256])
    parser.add_argument("--rollouts", type=int, default=8, help="PPO rollouts (of 128 steps per env) per run")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"machine: {machine()}, torch {torch.__version__} (1 thread)")
    for n in args.n_envs:
        timesteps = args.rollouts * 128 * n
        native, dummy = [], []
        for _ in range(args.repeats):
            native.append(rate(NativeVecEnv(num_envs=n, seed=0), timesteps))
            dummy.append(rate(DummyVecEnv([lambda: gym.make("Underactuated2R-v0")] * n), timesteps))
        a, b = statistics.median(native), statistics.median(dummy)
        print(f"| PPO env-steps/s, {n} envs | NativeVecEnv {a:,.0f} | DummyVecEnv {b:,.0f} | ratio {a / b:.2f} |")


if __name__ == "__main__":
    main()
