"""Throughput of the env and the vector env, side by side with Gymnasium's own.

    python -m benchmarks.bench_env [--repeats 5] [--steps 20000] [--predict-envs 16 256 1024] [--memory-envs 256]
                                   [--split-sizes 1024 2048 4096 8192 16384]

Each row runs the project's case and its peer alternately in the same process, ``repeats``
times, and reports medians and the ratio. Single envs use ``gym.make`` with its default
wrappers and pre-sampled actions; vector envs use ``gym.make_vec(...,
vectorization_mode="vector_entry_point")``, timed from the reset and, in one row, after 200 steps
(among autoresets, as in training); with ``--split-sizes``, the native vector env split over
threads against itself on one slice of rows (how ``vector.PARALLEL_ROWS`` was chosen). Also
reported: the reference controller's ``predict`` cost per step against an env step, and
tracemalloc's peak of one vector step.
"""

from __future__ import annotations

import argparse
import os
import platform
import shlex
import statistics
import sys
import time
import tracemalloc
from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import underactuated_env  # noqa: F401
from controllers import ThreePhaseController
from training.common.cli import writable_file
from underactuated_env import integrator, vector, vector_kernel
from underactuated_env.io import atomic_write_text


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    versions = f"Python {platform.python_version()}, numpy {np.__version__}, gymnasium {gym.__version__}"
    return f"{cpu}, {os.cpu_count()} cores, {versions}"


def single_env_rate(env_id: str, steps: int) -> float:
    env = gym.make(env_id)
    env.reset(seed=0)
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(1000)]
    start = time.perf_counter()
    for i in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[i % 1000])
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def vector_env_rate(env_id: str, num_envs: int, steps: int, warmup: int = 0, split: bool = True) -> float:
    """Env-steps/s of ``steps`` steps of random actions, after ``warmup`` untimed ones from the reset (with
    a warm-up the timed steps run among the autoresets and the spread of speeds training sees).

    ``split=False`` runs the native vector env's steps as one slice of rows (only its integrator on
    several threads), as before :mod:`underactuated_env.parallel`.
    """
    rows = vector.PARALLEL_ROWS
    if not split:
        vector.PARALLEL_ROWS = num_envs + 1
    try:
        return _vector_env_rate(env_id, num_envs, steps, warmup)
    finally:
        vector.PARALLEL_ROWS = rows


def _vector_env_rate(env_id: str, num_envs: int, steps: int, warmup: int) -> float:
    envs = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point")
    envs.reset(seed=0)
    envs.action_space.seed(0)
    actions = [envs.action_space.sample() for _ in range(16)]
    for i in range(warmup):
        envs.step(actions[i % 16])
    start = time.perf_counter()
    for i in range(steps):
        envs.step(actions[i % 16])
    return steps * num_envs / (time.perf_counter() - start)


def vector_step_parts(num_envs: int, steps: int) -> tuple[float, float, float]:
    """Seconds per step of the native vector env, of its integrator call alone (same states and actions),
    and of CartPole's vector step, run in turn on the same schedule."""
    envs = gym.make_vec("Underactuated2R-v0", num_envs=num_envs, vectorization_mode="vector_entry_point")
    peer = gym.make_vec("CartPole-v1", num_envs=num_envs, vectorization_mode="vector_entry_point")
    envs.reset(seed=0)
    peer.reset(seed=0)
    envs.action_space.seed(0)
    peer.action_space.seed(0)
    actions = [envs.action_space.sample() for _ in range(16)]
    peer_actions = [peer.action_space.sample() for _ in range(16)]
    vec: Any = envs.unwrapped
    total = integrate = cartpole = 0.0
    for i in range(steps):
        u = np.clip(actions[i % 16][:, 0].astype(np.float64), -1.0, 1.0) * vec.u_max
        state = vec.state.copy()
        t0 = time.perf_counter()
        integrator.step(state, u, vec.K, vec.dt)
        t1 = time.perf_counter()
        envs.step(actions[i % 16])
        t2 = time.perf_counter()
        peer.step(peer_actions[i % 16])
        t3 = time.perf_counter()
        integrate, total, cartpole = integrate + t1 - t0, total + t2 - t1, cartpole + t3 - t2
    return total / steps, integrate / steps, cartpole / steps


def predict_cost_single(episodes: int, seconds: float) -> tuple[float, ...]:
    """Closed-loop episodes of one env: seconds per step of ``predict`` and of ``env.step``, seconds per
    ``predict`` call between replans and per replanning call, and replans per step."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=round(seconds / 0.025))
    ctrl = ThreePhaseController.from_env(env, robust=False)
    t_step = t_fast = t_replan = 0.0
    steps = replans = 0
    for seed in range(episodes):
        obs, _ = env.reset(seed=seed)
        ctrl.reset()
        done = False
        while not done:
            records = len(ctrl.history)
            t0 = time.perf_counter()
            action, _ = ctrl.predict(obs)
            t1 = time.perf_counter()
            obs, _, terminated, truncated, _ = env.step(action)
            t_step += time.perf_counter() - t1
            if len(ctrl.history) > records:  # this call made a new plan
                t_replan += t1 - t0
                replans += 1
            else:
                t_fast += t1 - t0
            steps += 1
            done = terminated or truncated
    return (t_fast + t_replan) / steps, t_step / steps, t_fast / (steps - replans), t_replan / replans, replans / steps


def predict_cost(num_envs: int, steps: int) -> tuple[float, float]:
    """Seconds per call of batched ``predict`` (one action per env) and of the vector env step, same run.

    Episodes restart as the vector env autoresets (``episode_start`` flags them, as SB3 does).
    """
    envs = gym.make_vec("Underactuated2R-v0", num_envs=num_envs, vectorization_mode="vector_entry_point")
    obs, _ = envs.reset(seed=0)
    base: Any = envs.unwrapped
    ctrl = ThreePhaseController(base.K, base.dt, base.u_max)
    starts, pending = np.ones(num_envs, dtype=bool), np.zeros(num_envs, dtype=bool)
    t_predict = t_step = 0.0
    for _ in range(steps):
        t0 = time.perf_counter()
        action, _ = ctrl.predict(obs, episode_start=starts)
        t1 = time.perf_counter()
        obs, _, terminated, truncated, _ = envs.step(action)
        t_step += time.perf_counter() - t1
        t_predict += t1 - t0
        starts, pending = pending, terminated | truncated  # NEXT_STEP autoreset: the reset comes one step later
    return t_predict / steps, t_step / steps


def paired(a: Callable[[], float], b: Callable[[], float], repeats: int) -> tuple[float, float]:
    xs, ys = [], []
    for _ in range(repeats):
        xs.append(a())
        ys.append(b())
    return statistics.median(xs), statistics.median(ys)


def predict_memory(num_envs: int, steps: int) -> float:
    """Bytes the batched reference controller holds after ``steps`` closed-loop steps (tracemalloc)."""
    envs = gym.make_vec(
        "Underactuated2R-v0",
        num_envs=num_envs,
        vectorization_mode="vector_entry_point",
        terminate_on_success=False,
        max_episode_steps=steps + 1,
    )
    obs, _ = envs.reset(seed=0)
    base: Any = envs.unwrapped
    tracemalloc.start()
    ctrl = ThreePhaseController(base.K, base.dt, base.u_max)
    for _ in range(steps):
        action, _ = ctrl.predict(obs)
        obs, *_ = envs.step(action)
    held, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return float(held)


def medians(run: Callable[[], tuple[float, ...]], repeats: int) -> tuple[float, ...]:
    """Medians, figure by figure, over ``repeats`` runs of a case that times several things side by side."""
    runs = [run() for _ in range(repeats)]
    return tuple(statistics.median(figures) for figures in zip(*runs, strict=True))


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.bench_env", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=20000, help="single-env steps per run")
    parser.add_argument(
        "--predict-envs", type=int, nargs="+", default=[16, 256, 1024], help="batch sizes for batched predict"
    )
    parser.add_argument(
        "--memory-envs", type=int, default=256, help="batch size of the controller-memory check (0: skip it)"
    )
    parser.add_argument(
        "--split-sizes",
        type=int,
        nargs="*",
        default=[],
        help="also time the vector env at these N split over threads against one slice (PARALLEL_ROWS)",
    )
    parser.add_argument(
        "--out", type=Path, default=None, help="also write the report (Markdown) to this file, atomically"
    )
    args = parser.parse_args()
    if args.out is not None:
        writable_file("--out", args.out, (".md",))
    lines: list[str] = []

    def report(line: str = "") -> None:
        print(line, flush=True)
        lines.append(line)

    report(f"machine: {machine()}; integrator: {integrator.backend()}")
    report(f"medians of {args.repeats} alternating runs\n")
    report("| case | underactuated-env | peer | peer | ratio |")
    report("|------|------------------:|------|-----:|------:|")
    ours, peer = paired(
        lambda: single_env_rate("Underactuated2R-v0", args.steps),
        lambda: single_env_rate("Acrobot-v1", args.steps),
        args.repeats,
    )
    report(f"| single env, steps/s | {ours:,.0f} | Acrobot-v1 | {peer:,.0f} | {ours / peer:.2f} |")
    for n, steps in ((1024, 200), (16384, 40)):
        ours, peer = paired(
            partial(vector_env_rate, "Underactuated2R-v0", n, steps),
            partial(vector_env_rate, "CartPole-v1", n, steps),
            args.repeats,
        )
        report(f"| vector env N={n}, env-steps/s | {ours:,.0f} | CartPoleVectorEnv | {peer:,.0f} | {ours / peer:.2f} |")
    ours, peer = paired(
        partial(vector_env_rate, "Underactuated2R-v0", 16384, 40, warmup=200),
        partial(vector_env_rate, "CartPole-v1", 16384, 40, warmup=200),
        args.repeats,
    )
    report(
        f"| vector env N=16384 after 200 steps, env-steps/s | {ours:,.0f} | CartPoleVectorEnv | {peer:,.0f} "
        f"| {ours / peer:.2f} |"
    )
    for n in args.split_sizes:
        steps = max(40, 200_000 // n)
        ours, peer = paired(
            partial(vector_env_rate, "Underactuated2R-v0", n, steps, warmup=200),
            partial(vector_env_rate, "Underactuated2R-v0", n, steps, warmup=200, split=False),
            args.repeats,
        )
        report(
            f"| vector env N={n} after 200 steps, env-steps/s | {ours:,.0f} | the same, one slice of rows "
            f"| {peer:,.0f} | {ours / peer:.2f} |"
        )
    step_s, integrate_s, cartpole_s = medians(partial(vector_step_parts, 16384, 40), args.repeats)

    t_predict, t_step, t_fast, t_replan, replan_rate = medians(partial(predict_cost_single, 3, 60.0), args.repeats)
    report(
        f"| reference predict (3 closed-loop 60 s episodes), us per step | {t_predict * 1e6:,.2f} | single env step "
        f"| {t_step * 1e6:,.2f} | {t_predict / t_step:.2f} |"
    )
    for n in args.predict_envs:
        t_predict, t_step = medians(partial(predict_cost, n, 2400), args.repeats)
        report(
            f"| reference predict, N={n}, us per env per step (60 s) | {t_predict / n * 1e6:,.2f} | vector env step "
            f"per env | {t_step / n * 1e6:,.2f} | {t_predict / t_step:.1f} |"
        )

    report(
        f"\nvector env N=16384, per step: {step_s * 1e3:.2f} ms, of which the integrator "
        f"{integrate_s * 1e3:.2f} ms ({'compiled loop' if vector_kernel.AVAILABLE else 'numpy'} after it); "
        f"CartPoleVectorEnv {cartpole_s * 1e3:.2f} ms"
    )
    report(
        f"reference predict, single env: {t_fast * 1e6:.2f} us per call between replans, {t_replan * 1e6:.1f} us "
        f"per replanning call, one replan per {1 / replan_rate:.1f} steps"
    )
    if args.memory_envs:
        held = predict_memory(args.memory_envs, 4000)
        report(
            f"reference predict, N={args.memory_envs}: {held / 2**20:.1f} MiB held after 100 s of closed loop "
            "(plans, history, caches)"
        )
    envs = gym.make_vec("Underactuated2R-v0", num_envs=16384, vectorization_mode="vector_entry_point")
    envs.reset(seed=0)
    action = envs.action_space.sample()
    tracemalloc.start()
    envs.step(action)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    vec: Any = envs.unwrapped
    state_bytes = vec.state.nbytes + vec.goal.nbytes
    report(
        f"vector env N=16384: state + goal arrays {state_bytes / 2**20:.2f} MiB; peak allocation in one step "
        f"{peak / 2**20:.1f} MiB (tracemalloc)"
    )

    if args.out is not None:
        switches = [
            f"{k}={os.environ[k]}"
            for k in ("UNDERACTUATED_ENV_NO_KERNELS", "UNDERACTUATED_ENV_THREADS")
            if k in os.environ
        ]
        command = " ".join([*switches, shlex.join(["python", "-m", "benchmarks.bench_env", *sys.argv[1:]])])
        atomic_write_text(args.out, f"Made by `{command}`.\n\n" + "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
