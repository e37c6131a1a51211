"""The native vector env: same trajectories as N single envs, Gymnasium VectorEnv contract, errors."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from underactuated_env import integrator, vector, vector_kernel
from underactuated_env.task import state_to_obs
from underactuated_env.vector import Underactuated2RVectorEnv


def make_vec(n: int, **kwargs: Any) -> Any:
    """The native vector env, typed Any so that tests can read ``unwrapped``'s own attributes."""
    return gym.make_vec("Underactuated2R-v0", num_envs=n, vectorization_mode="vector_entry_point", **kwargs)


@pytest.mark.parametrize(
    "env_kwargs",
    [
        {},
        {"angle_tolerance": 0.3, "velocity_tolerance": 0.5},
        {"max_velocity": 1.0},
        {"goal_range": 0.2, "steering_range": 0.1, "K": 0.7, "angle_tolerance": 0.3, "velocity_tolerance": 0.5},
    ],
)
def test_identical_to_single_envs_with_autoreset(env_kwargs: dict[str, Any]) -> None:
    """Sub-env i with seed + i follows the single env bit for bit, through terminations, truncations
    and NEXT_STEP autoresets, over more resets than the vector env draws ahead."""
    n, seed = 8, 11
    venv = make_vec(n, max_episode_steps=30, **env_kwargs)
    singles = [gym.make("Underactuated2R-v0", max_episode_steps=30, **env_kwargs) for _ in range(n)]
    obs_v, _ = venv.reset(seed=seed)
    obs_s = np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(singles)])
    np.testing.assert_array_equal(obs_v, obs_s)
    rng = np.random.default_rng(0)
    pending = [False] * n
    ends = 0
    rew: SupportsFloat
    for _ in range(400):
        actions = rng.uniform(-1.3, 1.3, (n, 1)).astype(np.float32)
        obs_v, rew_v, term_v, trunc_v, info_v = venv.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:
                (obs, info), rew, term, trunc = env.reset(), 0.0, False, False
                pending[i] = False
            else:
                obs, rew, term, trunc, info = env.step(actions[i])
                pending[i] = term or trunc
                ends += int(term or trunc)
            np.testing.assert_array_equal(obs_v[i], obs)
            assert rew_v[i] == rew and term_v[i] == term and trunc_v[i] == trunc
            np.testing.assert_array_equal(info_v["errors"][i], info["errors"])  # a reset row: its new start's
            assert info_v["is_success"][i] == info["is_success"]
    assert ends > n * (venv.unwrapped._pooled + 1)  # the comparison went through refills of the pool


def test_reseeding_drops_the_draws_made_ahead() -> None:
    """``reset(seed=...)`` mid-pool starts each sub-env's draws afresh, as reseeding the single env does;
    ``reset()`` without a seed continues each sub-env's own stream."""
    n = 4
    venv = make_vec(n)
    singles = [gym.make("Underactuated2R-v0") for _ in range(n)]
    venv.reset(seed=1)
    venv.reset()  # a second reset from the draws made ahead
    for seed in (1, 7):
        obs_v, _ = venv.reset(seed=seed)
        np.testing.assert_array_equal(obs_v, np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(singles)]))
        for _ in range(3):
            obs_v, _ = venv.reset()
            np.testing.assert_array_equal(obs_v, np.stack([env.reset()[0] for env in singles]))


def test_vector_env_contract() -> None:
    venv = make_vec(5)
    assert isinstance(venv.unwrapped, Underactuated2RVectorEnv)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    obs, info = venv.reset(seed=0)
    assert obs.shape == (5, 10) and obs.dtype == np.float32 and venv.observation_space.contains(obs)
    assert venv.action_space.shape == (5, 1)
    obs, rew, term, trunc, info = venv.step(venv.action_space.sample())
    assert rew.shape == (5,) and term.dtype == bool and trunc.dtype == bool
    assert set(info) >= {"is_success", "errors", "velocity_limit_exceeded"}
    assert venv.unwrapped.spec is not None and venv.unwrapped.spec.max_episode_steps == 2400


def test_vector_reset_options_and_paper_variant() -> None:
    venv = make_vec(3)
    venv.reset(seed=0, options={"state": [0.1, 0.2, 0.0, 0.0], "goal": [[0.0, 1.0]] * 3})
    np.testing.assert_allclose(venv.unwrapped.state[:, 1], 0.2)
    np.testing.assert_allclose(venv.unwrapped.goal[:, 1], 1.0)
    paper: Any = gym.make_vec("Underactuated2RPaper-v0", num_envs=2, vectorization_mode="vector_entry_point")
    paper.reset(seed=0)
    np.testing.assert_allclose(paper.unwrapped.goal, [[0.0, np.pi / 4]] * 2)


def test_vector_bad_input() -> None:
    venv = make_vec(3)
    venv.reset(seed=0)
    before = venv.unwrapped.state.copy()
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((2, 1)))
    with pytest.raises(ValueError, match="NaN or inf at envs \\[1\\]"):
        venv.step(np.array([[0.0], [np.nan], [0.0]]))
    np.testing.assert_array_equal(venv.unwrapped.state, before)
    with pytest.raises(ValueError, match="num_envs"):
        Underactuated2RVectorEnv(num_envs=0)
    with pytest.raises(ValueError, match="K"):
        Underactuated2RVectorEnv(num_envs=2, K=-1.0)
    with pytest.raises(ValueError, match="unknown reset options"):
        venv.reset(options={"start": [0, 0, 0, 0]})


def test_vector_never_emits_nan() -> None:
    venv = make_vec(64, max_velocity=2.0)
    venv.reset(seed=1)
    for _ in range(300):
        obs, rew, *_ = venv.step(np.ones((64, 1), dtype=np.float32))
        assert np.all(np.isfinite(obs)) and np.all(np.isfinite(rew))
        assert venv.observation_space.contains(obs)


def _compiled_or_skip() -> None:
    """The compiled step is off only on purpose (``UNDERACTUATED_ENV_NO_KERNELS``); a dev install has numba."""
    if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):
        pytest.skip("the compiled vector step is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    assert vector_kernel.AVAILABLE, "numba is missing: install the dev extras"


@pytest.mark.parametrize(
    "env_kwargs",
    [{}, {"terminate_on_success": False, "success_bonus": 5.0, "angle_tolerance": 0.2, "velocity_tolerance": 0.4}],
)
def test_compiled_step_equals_numpy_step(env_kwargs: dict[str, Any], monkeypatch: pytest.MonkeyPatch) -> None:
    """The compiled loop (here on three threads) and the numpy path take the same integrator output to the
    same state, observation, errors, reward and flags, bit for bit: ordinary rows, angles many turns out,
    non-finite rows, rows over the velocity limit, rows due for their autoreset and rows on the tolerance
    boundaries."""
    _compiled_or_skip()
    n = 96
    venv = make_vec(n, **env_kwargs).unwrapped
    venv.reset(seed=3)
    rng = np.random.default_rng(5)
    nxt = venv.state + rng.normal(0.0, 0.3, (n, 4))
    nxt[0:8, 0] += np.array([7.0, -7.0, 40.0, -40.0, 1e6, -1e6, np.pi, -np.pi])
    nxt[8:12, 1] = np.array([3 * np.pi, -3 * np.pi, 1e9, np.pi])
    nxt[12, 0], nxt[13, 1], nxt[14, 2], nxt[15, 3] = np.inf, np.nan, -np.inf, np.nan
    nxt[16:20, 2] = np.array([10.0, -10.0, 10.5, -30.0])
    tol = venv.task.angle_tolerance
    offsets = [[1.001 * tol, 0.0], [0.0, -1.001 * tol], [0.5 * tol, 0.0], [0.0, 0.999 * tol]]
    nxt[20:24, :2] = venv.goal[20:24] + np.array(offsets)
    nxt[20:24, 2:] = 0.0
    venv._needs_reset[rng.random(n) < 0.2] = True
    venv._needs_reset[24] = False
    a = rng.uniform(-1.0, 1.0, n)
    venv._u[:] = np.arange(n)  # the stand-in integrator's key to each row's prepared next state

    def prepared_step(state: Any, u: Any, K: Any, dt: float, out: Any, threads: int | None = None) -> Any:
        out[:] = nxt[u.astype(int)]
        return out

    monkeypatch.setattr(integrator, "step", prepared_step)
    monkeypatch.setattr(integrator, "step_rows", prepared_step)
    monkeypatch.setattr(vector, "PARALLEL_ROWS", 16)  # the compiled path on several threads
    monkeypatch.setattr(integrator, "get_num_threads", lambda: 3)
    start = venv.state.copy()
    numpy_out = venv._advance_numpy(a)
    numpy_state = venv.state.copy()
    venv.state[:] = start
    compiled_out = venv._advance_compiled(a)
    np.testing.assert_array_equal(venv.state, numpy_state)
    names = ("obs", "errors", "reward", "limit", "success", "terminated")
    for name, x, y in zip(names, compiled_out, numpy_out, strict=True):
        assert x.dtype == y.dtype, name
        np.testing.assert_array_equal(x, y, err_msg=name)
    numpy_out = numpy_out[1:]
    limit, success = numpy_out[2], numpy_out[3]
    assert limit[12:16].all() and limit[18:20].all()  # non-finite rows and speeds over the bound
    assert not limit[16:18].any() and not limit[20:24].any()  # a speed of exactly max_velocity is allowed
    assert success[22] and success[23] and not success[20] and not success[21]  # either side of the tolerance


def test_a_step_split_over_threads_changes_no_bit(monkeypatch: pytest.MonkeyPatch) -> None:
    """A step split over three threads (the caller's and two workers) returns what the one-thread step
    returns, bit for bit, through terminations, truncations and autoresets."""
    _compiled_or_skip()
    monkeypatch.setattr(vector, "PARALLEL_ROWS", 8)
    n = 50
    split, serial = make_vec(n, max_episode_steps=25), make_vec(n, max_episode_steps=25)
    seen: set[int] = set()
    rows_of = Underactuated2RVectorEnv._advance_rows

    def spy(self: Any, *args: Any) -> None:
        if self is split.unwrapped:
            seen.add(threading.get_ident())
        rows_of(self, *args)

    monkeypatch.setattr(Underactuated2RVectorEnv, "_advance_rows", spy)
    np.testing.assert_array_equal(split.reset(seed=4)[0], serial.reset(seed=4)[0])
    rng = np.random.default_rng(1)
    threads = integrator.get_num_threads()
    ends = 0
    try:
        for _ in range(120):
            actions = rng.uniform(-1.2, 1.2, (n, 1))
            integrator.set_num_threads(3)
            out_split = split.step(actions)
            integrator.set_num_threads(1)
            out_serial = serial.step(actions)
            for x, y in zip(out_split[:4], out_serial[:4], strict=True):
                np.testing.assert_array_equal(x, y)
            for key in ("is_success", "errors", "velocity_limit_exceeded"):
                np.testing.assert_array_equal(out_split[4][key], out_serial[4][key])
            ends += int(np.sum(out_split[2] | out_split[3]))
    finally:
        integrator.set_num_threads(threads)
    assert ends >= n  # every sub-env ended and restarted at least once on average
    assert threading.get_ident() in seen and len(seen) >= 2


_THREADS_SEEN = """
import threading, gymnasium as gym, numpy as np
import underactuated_env
from underactuated_env.vector import PARALLEL_ROWS, Underactuated2RVectorEnv
seen, rows_of = set(), Underactuated2RVectorEnv._advance_rows
def spy(self, *args):
    seen.add(threading.get_ident())
    rows_of(self, *args)
Underactuated2RVectorEnv._advance_rows = spy
envs = gym.make_vec("Underactuated2R-v0", num_envs=4 * PARALLEL_ROWS, vectorization_mode="vector_entry_point")
envs.reset(seed=0)
envs.step(np.zeros((4 * PARALLEL_ROWS, 1)))
print(len(seen))
"""


@pytest.mark.parametrize("threads", [1, 2])
def test_the_threads_setting_decides_how_many_threads_a_step_uses(threads: int) -> None:
    """``UNDERACTUATED_ENV_THREADS`` (the documented way to keep a large vector env on one thread)."""
    _compiled_or_skip()
    env = {**os.environ, "UNDERACTUATED_ENV_THREADS": str(threads)}
    run = subprocess.run(
        [sys.executable, "-c", _THREADS_SEEN], env=env, capture_output=True, text=True, timeout=120, check=False
    )
    assert run.returncode == 0, run.stderr
    assert int(run.stdout.strip()) == threads


def test_goals_set_by_hand_show_in_the_next_observation() -> None:
    venv = make_vec(20).unwrapped
    venv.reset(seed=3)
    zero = np.zeros((20, 1), dtype=np.float32)
    venv.goal[5] = [1.0, -2.0]  # in place
    obs, *_ = venv.step(zero)
    np.testing.assert_array_equal(obs, state_to_obs(venv.state, venv.goal, venv.max_velocity))
    assert obs[5, 6] == np.float32(np.cos(1.0))
    venv.goal = np.full((20, 2), 0.5)  # a new array
    obs, *_ = venv.step(zero)
    np.testing.assert_array_equal(obs, state_to_obs(venv.state, venv.goal, venv.max_velocity))


def test_compiled_observation_equals_state_to_obs() -> None:
    """The compiled encoding is :func:`state_to_obs`'s, velocities clipped, after resets that change goals."""
    _compiled_or_skip()
    venv = make_vec(50, max_velocity=1.0).unwrapped
    venv.reset(seed=8)
    rng = np.random.default_rng(2)
    venv.state[:] = rng.uniform(-3.0, 3.0, (50, 4))  # velocities beyond the bound of 1
    venv._draw(np.arange(0, 50, 7))  # new goals for some rows
    np.testing.assert_array_equal(venv._obs(), state_to_obs(venv.state, venv.goal, 1.0))


def test_a_cached_loop_is_dropped_when_a_rule_file_changes(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """numba checks a cache against the loop's own file; ``drop_stale_cache`` also against the rules' files."""
    numba = pytest.importorskip("numba")  # part of the dev extra; only the kernels' use of it can be turned off
    (tmp_path / "loopmod.py").write_text("def loop(x):\n    return x + 1.0\n")
    rule = tmp_path / "rule.py"
    rule.write_text("# a rule the loop inlines\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    import loopmod

    dispatcher = numba.njit(cache=True)(loopmod.loop)
    assert not vector_kernel.drop_stale_cache(dispatcher, (str(rule),))  # nothing cached yet
    assert dispatcher(1.0) == 2.0  # compiles and writes the cache
    index = dispatcher._cache._cache_file._index_path
    written = os.stat(index).st_mtime
    os.utime(rule, (written - 10, written - 10))
    assert not vector_kernel.drop_stale_cache(dispatcher, (str(rule),))  # the rule is older: kept
    os.utime(rule, (written + 10, written + 10))
    assert vector_kernel.drop_stale_cache(dispatcher, (str(rule),))  # the rule changed since: dropped
    fresh = numba.njit(cache=True)(loopmod.loop)
    assert fresh(1.0) == 2.0 and fresh.stats.cache_misses  # compiled anew, not loaded
    # a cache it may read but not rewrite (a read-only install): the loop compiles without any cache
    again = numba.njit(cache=True)(loopmod.loop)
    assert again(1.0) == 2.0

    def refuse() -> None:
        raise PermissionError("read-only cache")

    os.utime(rule, (written + 20, written + 20))
    monkeypatch.setattr(again._cache, "flush", refuse)
    assert vector_kernel.drop_stale_cache(again, (str(rule),))
    assert type(again._cache).__name__ == "NullCache"
