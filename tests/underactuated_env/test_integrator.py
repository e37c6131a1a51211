"""The integrator, on each backend, against DOP853 and against the other backend.

``backend`` runs a test once on the compiled integrator and once on the numpy one (the compiled
run is skipped only when ``UNDERACTUATED_ENV_NO_KERNELS`` turns it off on purpose; otherwise
``test_the_compiled_integrator_is_built`` fails if it is missing).
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from underactuated_env import dynamics, integrator

K = 0.5
DT = 0.025
COMPILED = integrator._compiled


@pytest.fixture(params=["compiled", "numpy"])
def backend(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> str:
    if request.param == "numpy":
        monkeypatch.setattr(integrator, "_compiled", None)
    elif COMPILED is None:
        pytest.skip("the compiled integrator is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    return str(request.param)


def _reference_step(state: np.ndarray, u: float, K: float, dt: float, friction: float = 0.0) -> np.ndarray:
    """One ZOH period integrated by DOP853 at tight tolerance: the independent reference."""

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        d = dynamics.reduced_rhs(y, u, K)
        d[3] -= friction * y[3]
        return d

    return solve_ivp(rhs, (0.0, dt), state, method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]


def _random_states(rng: np.random.Generator, n: int, vmax: float) -> np.ndarray:
    return rng.uniform(-1, 1, (n, 4)) * np.array([np.pi, np.pi, vmax, vmax])


def test_the_compiled_integrator_is_built() -> None:
    """CI installs with a C compiler: the fast path must be the one under test, not silently the fallback."""
    if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):
        assert not integrator.kernels_available() and integrator.backend() == "numpy"
        return
    assert integrator.kernels_available()
    assert integrator.backend().startswith("compiled (")


@pytest.mark.parametrize("vmax", [0.5, 3.0, 10.0])
def test_step_error_below_1e9_against_dop853(vmax: float, backend: str) -> None:
    rng = np.random.default_rng(int(vmax * 10))
    states = _random_states(rng, 150, vmax)
    inputs = rng.uniform(-10, 10, 150)
    ours = integrator.step(states, inputs, K, DT)
    ref = np.array([_reference_step(s, u, K, DT) for s, u in zip(states, inputs, strict=True)])
    assert np.max(np.abs(ours - ref)) <= 1e-9


@pytest.mark.parametrize("k", [0.1, 2.0, 10.0])
def test_step_error_below_1e9_for_any_K(k: float, backend: str) -> None:
    """The substep rule scales with K (fast and slow states, full input)."""
    rng = np.random.default_rng(int(k * 100))
    states = _random_states(rng, 80, 10.0)
    states[40:, 2:] = rng.uniform(-1, 1, (40, 2))
    inputs = np.sign(rng.uniform(-1, 1, 80)) * rng.uniform(5, 10, 80)
    ours = integrator.step(states, inputs, k, DT)
    ref = np.array([_reference_step(s, u, k, DT) for s, u in zip(states, inputs, strict=True)])
    assert np.max(np.abs(ours - ref)) <= 1e-9


def test_friction_step_error_below_1e9_against_dop853(backend: str) -> None:
    rng = np.random.default_rng(9)
    states, inputs = _random_states(rng, 30, 8.0), rng.uniform(-10, 10, 30)
    for s, u in zip(states, inputs, strict=True):
        ref = _reference_step(s, float(u), K, DT, friction=0.5)
        assert np.max(np.abs(integrator.step(s, u, K, DT, friction=0.5) - ref)) <= 1e-9
        q1, q2, w1, w2 = s.tolist()
        one = integrator.step_scalar(q1, q2, w1, w2, float(u), K, DT, friction=0.5)
        assert max(abs(a - b) for a, b in zip(one, ref.tolist(), strict=True)) <= 1e-9


@pytest.mark.slow
def test_thousand_step_trajectory_error_below_1e7(backend: str) -> None:
    rng = np.random.default_rng(3)
    state = np.array([0.1, 0.4, 0.3, -0.2])
    ref = state.copy()
    worst = 0.0
    for _ in range(1000):
        u = float(rng.uniform(-10, 10))
        if abs(state[2] + u * DT) > 5.0:  # keep the base speed in the operating range
            u = -u
        state = integrator.step(state, u, K, DT)
        ref = _reference_step(ref, u, K, DT)
        worst = max(worst, float(np.max(np.abs(state - ref))))
    assert worst < 1e-7


@pytest.mark.parametrize(("dt", "substeps"), [(0.025, None), (0.025, 1), (0.3, None), (0.1, "random")])
def test_backends_agree_to_1e12(dt: float, substeps: object, monkeypatch: pytest.MonkeyPatch) -> None:
    if COMPILED is None:
        pytest.skip("the compiled integrator is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    rng = np.random.default_rng(1)
    s = _random_states(rng, 4000, 9.0)
    u, Ks = rng.uniform(-10, 10, 4000), rng.uniform(0.1, 5.0, 4000)
    n = rng.integers(1, 4, 4000) if substeps == "random" else substeps
    compiled = integrator.step(s, u, Ks, dt, substeps=n)  # type: ignore[arg-type]
    monkeypatch.setattr(integrator, "_compiled", None)
    numpy_result = integrator.step(s, u, Ks, dt, substeps=n)  # type: ignore[arg-type]
    assert not np.array_equal(compiled, numpy_result) or dt == 0.025  # different libm calls, same scheme
    np.testing.assert_allclose(compiled, numpy_result, rtol=0, atol=1e-12)


def test_one_state_alone_and_inside_a_batch(backend: str) -> None:
    """``step_scalar`` (single env) against ``step`` (vector env): bit for bit compiled, to 1e-12 in numpy."""
    rng = np.random.default_rng(8)
    states, inputs = _random_states(rng, 300, 10.0), rng.uniform(-10, 10, 300)
    batched = integrator.step(states, inputs, K, DT)
    scalar = np.array(
        [
            integrator.step_scalar(q1, q2, w1, w2, u, K, DT)
            for (q1, q2, w1, w2), u in zip(states.tolist(), inputs.tolist(), strict=True)
        ]
    )
    if backend == "compiled":
        np.testing.assert_array_equal(batched, scalar)
    else:
        np.testing.assert_allclose(batched, scalar, rtol=0, atol=1e-12)


def test_fixed_substeps_batch_equals_rows(backend: str) -> None:
    rng = np.random.default_rng(2)
    states, inputs = _random_states(rng, 64, 5.0), rng.uniform(-10, 10, 64)
    batched = integrator.step(states, inputs, K, DT, substeps=3)
    rows = np.stack([integrator.step(s, u, K, DT, substeps=3) for s, u in zip(states, inputs, strict=True)])
    np.testing.assert_allclose(batched, rows, rtol=0, atol=1e-15)


def test_non_finite_and_huge_states_give_nan_not_errors(backend: str) -> None:
    s = np.array([[0.0, np.inf, 1.0, 0.0], [0.0, np.nan, 0.0, 0.0], [0.0, 1e300, 1e300, 1e300], [0.0, 1e7, 0.1, 0.0]])
    out = integrator.step(s, np.array([1.0, 1.0, 10.0, 1.0]), K, DT)
    assert np.isnan(out[0, 1]) and np.isnan(out[1, 1])
    assert not np.all(np.isfinite(out[2]))
    assert np.all(np.isfinite(out[3]))  # a huge but finite angle steps normally
    _, q2, dq1, _ = integrator.step_scalar(0.0, math.inf, 1.0, 0.0, 1.0, K, DT)
    assert math.isnan(q2) and dq1 == 1.0 + DT


_PORTABLE_RUN = """
import sys
import numpy as np
from underactuated_env import integrator
rng = np.random.default_rng(11)
s = rng.uniform(-1, 1, (3000, 4)) * np.array([np.pi, np.pi, 9.0, 9.0])
u, K = rng.uniform(-10, 10, 3000), rng.uniform(0.1, 5.0, 3000)
batch = integrator.step(s, u, K, 0.025)
alone = np.array([integrator.step_scalar(*row, float(a), float(k), 0.025) for row, a, k in zip(s.tolist(), u, K)])
assert np.array_equal(batch, alone), "one state alone differs from the same state in a batch"
x = rng.uniform(-50.0, 50.0, 1001)
sn, cs = integrator.sincos(x)
assert np.max(np.abs(sn - np.sin(x))) <= 1e-15 and np.max(np.abs(cs - np.cos(x))) <= 1e-15, "sincos is off"
assert integrator.sincos_scalar(float(x[7])) == (sn[7], cs[7]), "one value alone differs from inside an array"
np.save(sys.argv[1], batch)
print(integrator.backend())
"""


def test_portable_copy_of_the_compiled_scheme(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """The compiled scheme's second copy (scalar libm trig: no AVX2, or ``UNDERACTUATED_ENV_SCALAR_TRIG``)
    agrees with the numpy scheme to 1e-12, gives one state the same bits alone as in a batch, and its sines and
    cosines agree with numpy's to 1e-15."""
    if COMPILED is None:
        pytest.skip("the compiled integrator is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    import subprocess
    import sys

    out = tmp_path / "portable.npy"
    env = {**os.environ, "UNDERACTUATED_ENV_SCALAR_TRIG": "1"}
    done = subprocess.run(
        [sys.executable, "-c", _PORTABLE_RUN, str(out)], env=env, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "compiled (libm)"
    rng = np.random.default_rng(11)
    s = rng.uniform(-1, 1, (3000, 4)) * np.array([np.pi, np.pi, 9.0, 9.0])
    u, Ks = rng.uniform(-10, 10, 3000), rng.uniform(0.1, 5.0, 3000)
    portable = np.load(out)
    np.testing.assert_allclose(portable, integrator.step(s, u, Ks, DT), rtol=0, atol=1e-12)
    monkeypatch.setattr(integrator, "_compiled", None)
    np.testing.assert_allclose(portable, integrator.step(s, u, Ks, DT), rtol=0, atol=1e-12)


def test_result_does_not_depend_on_threads() -> None:
    if COMPILED is None:
        pytest.skip("the compiled integrator is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    rng = np.random.default_rng(4)
    s, u = _random_states(rng, 20000, 9.0), rng.uniform(-10, 10, 20000)
    before = integrator.get_num_threads()
    try:
        integrator.set_num_threads(1)
        one = integrator.step(s, u, K, DT)
        integrator.set_num_threads(2)
        assert integrator.get_num_threads() == 2
        two = integrator.step(s, u, K, DT)
        Ks, three = np.full(len(u), K), np.empty_like(s)
        integrator.step_rows(s, u, Ks, DT, three, threads=3)  # this call only
        assert integrator.get_num_threads() == 2
        integrator.set_num_threads(3)
        alone = integrator.step_rows(s, u, Ks, DT, np.empty_like(s), threads=1)
    finally:
        integrator.set_num_threads(before)
    np.testing.assert_array_equal(one, two)
    np.testing.assert_array_equal(one, three)
    np.testing.assert_array_equal(one, alone)


@pytest.mark.parametrize("bad", [0, 65, -1, 2.0, True, "2"])
def test_set_num_threads_rejects_bad_values(bad: object) -> None:
    with pytest.raises(ValueError, match="threads"):
        integrator.set_num_threads(bad)  # type: ignore[arg-type]
    s = np.zeros((3, 4))
    with pytest.raises(ValueError, match="threads"):
        integrator.step_rows(s, np.ones(3), np.full(3, K), DT, np.empty((3, 4)), threads=bad)  # type: ignore[arg-type]
    assert integrator.get_num_threads() >= 1


def test_compiled_entry_points_reject_wrong_buffers() -> None:
    if COMPILED is None:
        pytest.skip("the compiled integrator is turned off by UNDERACTUATED_ENV_NO_KERNELS")
    s = np.zeros((10, 4))
    args = (np.zeros((10, 1)), np.array([0.025]), np.full(10, 0.5), None, 0.125)
    with pytest.raises(ValueError, match="state"):
        COMPILED.step_runs(s[:5], *args, np.empty((10, 4)))
    with pytest.raises(ValueError, match="K"):
        COMPILED.step_runs(s, args[0], args[1], np.full(10, 0.5, dtype=np.float32), None, 0.125, np.empty((10, 4)))
    with pytest.raises(ValueError, match="phase_step"):
        COMPILED.step_runs(s, *args[:4], 0.0, np.empty((10, 4)))
    for threads in (-1, 65):
        with pytest.raises(ValueError, match="threads"):
            COMPILED.step_runs(s, *args, np.empty((10, 4)), threads)
    with pytest.raises(TypeError):
        COMPILED.step_one(1.0, 2.0)


def test_phase_step_argument_is_the_substep_rule(backend: str) -> None:
    rng = np.random.default_rng(8)
    s, u = _random_states(rng, 2000, 9.0), rng.uniform(-10, 10, 2000)
    speed = np.maximum(np.abs(s[:, 2]) + np.abs(u) * 0.1, np.abs(s[:, 3]))
    n = integrator.substeps_for(speed, np.abs(u), 0.1, 0.7, phase_step=0.4)
    assert n.min() >= 1 and n.max() > 1
    coarse = integrator.step(s, u, 0.7, 0.1, phase_step=0.4)
    np.testing.assert_array_equal(coarse, integrator.step(s, u, 0.7, 0.1, substeps=n))
    assert not np.array_equal(coarse, integrator.step(s, u, 0.7, 0.1))  # the default rule takes more substeps


def test_step_runs_is_successive_steps(backend: str) -> None:
    rng = np.random.default_rng(9)
    s = _random_states(rng, 300, 3.0)
    values, durations = rng.uniform(-8, 8, (300, 5)), np.array([0.1, 0.025, 0.3, 0.05, 0.2])
    expected = s
    for r in range(5):
        expected = integrator.step(expected, values[:, r], 0.8, float(durations[r]), phase_step=0.4)
    np.testing.assert_array_equal(integrator.step_runs(s, values, durations, 0.8, phase_step=0.4), expected)
    with pytest.raises(ValueError, match="values"):
        integrator.step_runs(s, values[:, :3], durations, 0.8)
    with pytest.raises(ValueError, match="durations"):
        integrator.step_runs(s, values, -durations, 0.8)


def test_step_runs_with_friction_is_successive_frictional_steps() -> None:
    """The planners' runs with elbow friction: the same as stepping each run with ``step(friction=c)``, and
    not the frictionless result."""
    rng = np.random.default_rng(10)
    s = _random_states(rng, 50, 3.0)
    values, durations = rng.uniform(-8, 8, (50, 3)), np.array([0.2, 0.05, 0.4])
    expected = s
    for r in range(3):
        expected = integrator.step(expected, values[:, r], 0.5, float(durations[r]), friction=0.05)
    got = integrator.step_runs(s, values, durations, 0.5, friction=0.05)
    np.testing.assert_array_equal(got, expected)
    assert np.max(np.abs(got[:, 3] - integrator.step_runs(s, values, durations, 0.5)[:, 3])) > 1e-4
    with pytest.raises(ValueError, match="friction"):
        integrator.step_runs(s, values, durations, 0.5, friction=-0.1)


def test_step_substeps_and_friction_validation() -> None:
    with pytest.raises(ValueError, match="substeps"):
        integrator.step(np.zeros(4), 0.0, K, DT, substeps=0)
    with pytest.raises(ValueError, match="friction"):
        integrator.step(np.zeros(4), 0.0, K, DT, friction=-1.0)
    with pytest.raises(ValueError, match="friction"):
        integrator.step_scalar(0.0, 0.0, 0.0, 0.0, 0.0, K, DT, math.nan)


def test_step_rows_is_step_on_arrays_as_they_lie(backend: str) -> None:
    """``step_rows`` gives ``step``'s bits (per-row K, on one thread and on the default ones) and refuses,
    writing nothing, every array that ``step`` would have had to convert or broadcast."""
    rng = np.random.default_rng(12)
    states, inputs = _random_states(rng, 9000, 9.0), rng.uniform(-10, 10, 9000)
    Ks = rng.uniform(0.1, 5.0, 9000)
    expected = integrator.step(states, inputs, Ks, DT)
    for threads in (None, 1):
        out = np.full((9000, 4), 7.0)
        assert integrator.step_rows(states, inputs, Ks, DT, out, threads) is out
        np.testing.assert_array_equal(out, expected)
    out = np.full((9000, 4), 7.0)
    bad: list[tuple[Any, Any, Any, Any]] = [
        (states[:, :3], inputs, Ks, out),  # state not (M, 4)
        (states, inputs[:10], Ks, out),  # u of another length
        (states, inputs, 0.5, out),  # K a float: step would broadcast it
        (states, inputs, Ks.astype(np.float32), out),
        (np.asfortranarray(states), inputs, Ks, out),
        (states, inputs, Ks, out[:100]),
        (states.tolist(), inputs, Ks, out),
    ]
    for state, u, Ks_bad, out_bad in bad:
        with pytest.raises(ValueError, match="step_rows needs C-contiguous float64 arrays"):
            integrator.step_rows(state, u, Ks_bad, DT, out_bad)
    with pytest.raises(ValueError, match="share memory"):
        integrator.step_rows(states, inputs, Ks, DT, states)
    with pytest.raises(ValueError, match="threads"):
        integrator.step_rows(states, inputs, Ks, DT, out, 0)
    assert np.all(out == 7.0)


def test_out_arguments_write_in_place_and_refuse_bad_buffers(backend: str) -> None:
    """``step(..., out=)`` and ``sincos(..., out=)`` give what they return without ``out``, written into the
    buffers given; a buffer of the wrong shape, dtype or layout, or one that is the state, is refused and
    left as it was."""
    rng = np.random.default_rng(4)
    states, inputs = _random_states(rng, 50, 5.0), rng.uniform(-10, 10, 50)
    out = np.full((50, 4), 7.0)
    result = integrator.step(states, inputs, K, DT, out=out)
    assert result is out
    np.testing.assert_array_equal(out, integrator.step(states, inputs, K, DT))
    x = rng.uniform(-4, 4, 30)
    sin, cos = np.empty(30), np.empty(30)
    got = integrator.sincos(x, out=(sin, cos))
    assert got[0] is sin and got[1] is cos
    expected = integrator.sincos(x)
    np.testing.assert_array_equal(sin, expected[0])
    np.testing.assert_array_equal(cos, expected[1])
    bad_buffers: list[Any] = [np.zeros((50, 3)), np.zeros((50, 4), dtype=np.float32), np.zeros((4, 50)).T]
    for bad in bad_buffers:
        before = bad.copy()
        with pytest.raises(ValueError, match="out must be a C-contiguous float64 array of shape"):
            integrator.step(states, inputs, K, DT, out=bad)
        np.testing.assert_array_equal(bad, before)
    with pytest.raises(ValueError, match="share memory"):
        integrator.step(states, inputs, K, DT, out=states)
    with pytest.raises(ValueError, match="out must be"):
        integrator.sincos(x, out=(sin, np.empty(29)))
