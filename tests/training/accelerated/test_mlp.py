"""The MLP policy files of training.accelerated: the forward pass, the file round trip, the harness's loader."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from training.accelerated.mlp import forward, init_params, read, save
from training.harness.registry import make_policy


def test_the_forward_pass_is_tanh_layers_then_the_output_rule() -> None:
    params = {
        "obs_scale": np.full(10, 0.5, np.float32),
        "W0": np.eye(10, 2, dtype=np.float32),
        "b0": np.array([0.0, 1.0], np.float32),
        "W1": np.array([[2.0], [3.0]], np.float32),
        "b1": np.array([-0.5], np.float32),
    }
    obs = np.arange(10, dtype=np.float32)[None] / 10
    hidden = np.tanh(np.array([0.0 * 0.5, 0.1 * 0.5 + 1.0]))
    linear = 2.0 * hidden[0] + 3.0 * hidden[1] - 0.5
    assert forward(params, obs)[0, 0] == pytest.approx(np.tanh(linear), rel=1e-6)
    assert forward(params, obs, output="clip")[0, 0] == pytest.approx(min(linear, 1.0), rel=1e-6)


def test_a_saved_policy_loads_through_the_registry_and_acts_in_range(tmp_path: Path) -> None:
    params = init_params((10, 16, 1), np.ones(10, np.float32), seed=3)
    params["W1"] *= 1000  # large outputs: the tanh keeps the action inside [-1, 1]
    path = save(tmp_path / "model.npz", params, {"trainer": "test", "output": "tanh"})
    again, meta = read(path)
    assert meta["trainer"] == "test" and set(again) == set(params)
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"es:{path}", env)
    obs, _ = env.reset(seed=0)
    action, state = policy.predict(obs)
    assert action.shape == (1,) and state is None and np.all(np.abs(action) <= 1.0)
    batch, _ = policy.predict(np.stack([obs, obs]))
    assert batch.shape == (2, 1)
    np.testing.assert_allclose(batch[0], action, rtol=1e-6)  # a batched matmul may round differently


def test_bad_files_are_refused_by_name(tmp_path: Path) -> None:
    env = gym.make("Underactuated2R-v0")
    with pytest.raises(ValueError, match="not an MLP policy file"):
        make_policy(f"es:{tmp_path / 'missing.npz'}", env)
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ValueError, match="not an MLP policy file"):
        make_policy(f"es:{tmp_path / 'other.npz'}", env)
    wide = save(tmp_path / "wide.npz", init_params((12, 4, 1), np.ones(12, np.float32), 0), {"output": "tanh"})
    with pytest.raises(ValueError, match="takes 12 inputs, the env gives 10"):
        make_policy(f"es:{wide}", env)


def test_the_leaderboard_finds_three_seeds_of_an_es_run_for_every_suite(tmp_path: Path) -> None:
    from training.harness.leaderboard import suite_policies
    from training.harness.suites import SUITES

    for k in range(3):
        save(tmp_path / "es" / "run" / f"seed-{k}" / "model.npz", init_params((10, 4, 1), np.ones(10), k), {})
    for suite in SUITES:
        specs = dict(suite_policies(suite, tmp_path))
        assert all(specs.get(f"es:{tmp_path}/es/run/seed-{k}/model.npz") == suite.env_id for k in range(3))


@pytest.mark.parametrize("module", ["training.accelerated.es", "training.accelerated.agents"])
def test_the_trainers_refuse_bad_flags_and_name_the_jax_extra(
    module: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import importlib
    import importlib.util

    main = importlib.import_module(module).main
    assert main(["--out", str(tmp_path / "run"), "--seed" if module.endswith("es") else "--seeds", "-1"]) == 2
    assert "must be an int between 0 and" in capsys.readouterr().err
    argv = ["--out", str(tmp_path / "run"), "--env-params", "gravity=9.81"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    if importlib.util.find_spec("jax") is None:
        assert "needs the [jax] extra: pip install 'underactuated-env[jax]'" in err
    else:
        assert "unknown parameters ['gravity']" in err
    assert not (tmp_path / "run").exists()
