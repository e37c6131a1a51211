"""Shared fixtures. Rendering runs headless."""

import os
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

# tests/functional needs the [jax] extra, which pins gymnasium < 1.4 (gymnax) and so lives in its own
# environment: CI runs it there (.ci/run); the default suite does not collect it
try:
    import jax  # noqa: F401
except ImportError:
    collect_ignore = ["functional"]


@pytest.fixture
def reference_worst_error() -> Callable[[dict[str, Any], int], tuple[Any, float]]:
    """``run(env_kwargs, seed) -> (policy, worst)``: the reference (as the harness loads it) for
    120 s of ``Underactuated2R-v0`` with ``env_kwargs``; ``worst`` is the largest of the four errors
    [rad, rad/s] over the last 10 s. Fails if the episode terminates (velocity limit)."""
    from training.harness.evaluate import episode_env
    from training.harness.registry import make_policy

    def run(env_kwargs: dict[str, Any], seed: int) -> tuple[Any, float]:
        env = episode_env("Underactuated2R-v0", 120.0, env_kwargs)
        policy = make_policy("reference", env)
        obs, _ = env.reset(seed=seed)
        base: Any = env.unwrapped
        worst = 0.0
        for k in range(4800):
            action, _ = policy.predict(obs, deterministic=True)
            obs, _, terminated, _, _ = env.step(action)
            assert not terminated
            if k >= 4400:
                worst = max(worst, float(np.abs(base.errors()).max()))
        return policy, worst

    return run


@pytest.fixture(scope="session")
def dask_cluster() -> Iterator[Any]:
    """A two-worker Dask ``LocalCluster``, for the tests to reach by its address as a remote one would be.
    Dask retries a task once after its worker dies, then gives up on it (``KilledWorker``)."""
    import dask
    import distributed

    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0", silence_logs=50)
    try:
        yield cluster
    finally:
        cluster.close()
