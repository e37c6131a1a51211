"""The integrator's candidate backends side by side: the compiled C kernel, numba and numpy.

    python -m benchmarks.bench_backends [--states 16384] [--repeats 20]

Each backend integrates the same random states (speeds up to 2 rad/s, |u| <= 10 rad/s^2) for one
control period of 0.025 s on one thread (the compiled kernel also on the threads it takes by default),
and the single-state call (the single env's path) is timed too. The numba variant (run only if numba
is installed: ``pip install numba``) is the same Richardson-extrapolated RKN substep as
``integrator.elbow_substep``, compiled with ``@njit`` on libm's ``sin``/``cos``; it exists here only to
compare, the package does not use it.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from underactuated_env import integrator

DT, K = 0.025, 0.5


def _numba_kernels() -> tuple[Callable[..., Any], Callable[..., Any]] | None:
    try:
        import numba
    except ImportError:
        return None
    # the package's own substep, compiled: its one global (the elbow equation) is swapped for a compiled copy
    original = integrator.passive_acceleration_with
    integrator.passive_acceleration_with = numba.njit(original)
    substep = numba.njit(integrator.elbow_substep)
    sin, cos = numba.njit(lambda x: math.sin(x)), numba.njit(lambda x: math.cos(x))

    @numba.njit
    def one(q1: float, q2: float, dq1: float, dq2: float, u: float, k: float, dt: float) -> tuple[float, ...]:
        speed = max(abs(dq1) + abs(u) * dt, abs(dq2))
        n = dt * (max(1.0, k) * speed + 2.0 * math.sqrt(k * abs(u))) / integrator.PHASE_STEP
        n = math.ceil(n) if 1.0 < n < 1e9 else 1
        h = dt / n
        for i in range(n):
            q2, dq2 = substep(q2, dq2, dq1 + (i * h) * u, u, k, h, sin, cos)
        return q1 + dq1 * dt + 0.5 * u * dt * dt, q2, dq1 + u * dt, dq2

    @numba.njit
    def batch(s: Any, u: Any, k: float, dt: float, out: Any) -> None:
        for i in range(s.shape[0]):
            r = one(s[i, 0], s[i, 1], s[i, 2], s[i, 3], u[i], k, dt)
            for j in range(4):
                out[i, j] = r[j]

    try:  # compile now, then give the module its function back
        batch(np.zeros((1, 4)), np.zeros(1), K, DT, np.empty((1, 4)))
    finally:
        integrator.passive_acceleration_with = original
    return one, batch


def rate(fn: Callable[[], Any], repeats: int) -> float:
    fn()  # warm up (and compile)
    start = time.perf_counter()
    for _ in range(repeats):
        fn()
    return (time.perf_counter() - start) / repeats


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.bench_backends", description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=16384)
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    n = args.states
    s = np.column_stack([rng.uniform(-3, 3, (n, 2)), rng.uniform(-2, 2, (n, 2))])
    u = rng.uniform(-10, 10, n)
    compiled = integrator._compiled
    rows: list[tuple[str, float, float]] = []
    if compiled is not None:
        integrator.set_num_threads(1)
        t_batch = rate(lambda: integrator.step(s, u, K, DT), args.repeats)
        t_one = rate(lambda: integrator.step_scalar(0.1, 0.2, 0.3, 0.4, 1.0, K, DT), 20000 * args.repeats // 20)
        rows.append((integrator.backend(), n / t_batch, t_one))
        threads = integrator._default_threads()
        if threads > 1:  # what the env gets by default on this machine, against the one thread above
            integrator.set_num_threads(threads)
            t_threads = rate(lambda: integrator.step(s, u, K, DT), args.repeats)
            integrator.set_num_threads(1)
            rows.append(
                (f"{integrator.backend()}, {threads} threads ({t_batch / t_threads:.2f}x one)", n / t_threads, t_one)
            )
    kernels = _numba_kernels()
    if kernels is not None:
        one, batch = kernels
        out = np.empty_like(s)
        t_batch = rate(lambda: batch(s, u, K, DT, out), args.repeats)
        t_one = rate(lambda: one(0.1, 0.2, 0.3, 0.4, 1.0, K, DT), 20000 * args.repeats // 20)
        reference = integrator.step(s, u, K, DT)
        rows.append((f"numba (max diff to ours {np.max(np.abs(out - reference)):.1e})", n / t_batch, t_one))
    saved, integrator._compiled = integrator._compiled, None
    try:
        t_batch = rate(lambda: integrator.step(s, u, K, DT), max(1, args.repeats // 4))
        t_one = rate(lambda: integrator.step_scalar(0.1, 0.2, 0.3, 0.4, 1.0, K, DT), 2000)
        rows.append(("numpy", n / t_batch, t_one))
    finally:
        integrator._compiled = saved
    print(f"one thread, {n} states, dt = {DT} s, K = {K}")
    print("| backend | states/s (batch) | us per single-state call |")
    print("|---|---:|---:|")
    for name, states_per_s, one_call in rows:
        print(f"| {name} | {states_per_s:,.0f} | {one_call * 1e6:.2f} |")


if __name__ == "__main__":
    main()
