"""rl-baselines3-zoo runs through the harness: a tiny ``rl_zoo3.train`` on the project's ``ppo.yml``, evaluated with
the zoo's normalization statistics, to the same actions as the zoo's own test env gives; refused when they are
missing, never evaluated on raw observations."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from training.harness.evaluate import main as evaluate
from training.harness.registry import make_policy

HYPERPARAMS = Path(__file__).resolve().parents[3] / "training" / "rl" / "hyperparams" / "ppo.yml"
ENV_ID = "Underactuated2R-v0"


@pytest.fixture(scope="module")
def zoo_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``logs/ppo/Underactuated2R-v0_1``: 256 steps of PPO by the zoo's own command, normalize on (ppo.yml)."""
    cwd = tmp_path_factory.mktemp("zoo")
    command = [sys.executable, "-m", "rl_zoo3.train", "--algo", "ppo", "--env", ENV_ID]
    command += ["--gym-packages", "underactuated_env", "--conf-file", str(HYPERPARAMS), "-n", "256"]
    command += ["--log-folder", "logs", "--seed", "3", "--eval-freq", "-1", "--verbose", "0"]
    command += ["--hyperparams", "n_steps:64", "n_envs:2", "batch_size:64", "n_epochs:1"]
    subprocess.run(command, cwd=cwd, check=True, capture_output=True, timeout=600)
    run = cwd / "logs" / "ppo" / f"{ENV_ID}_1"
    assert (run / ENV_ID / "vecnormalize.pkl").is_file()
    return run


_ZOO_ACTIONS = """
import sys
import numpy as np
import underactuated_env
from rl_zoo3.utils import ALGOS, create_test_env, get_saved_hyperparams

run, env_id, observations, out = sys.argv[1:]
hyperparams, stats_path = get_saved_hyperparams(f"{run}/{env_id}", norm_reward=False, test_mode=True)
venv = create_test_env(env_id, n_envs=1, stats_path=stats_path, seed=0, hyperparams=hyperparams)
while not hasattr(venv, "normalize_obs"):
    venv = venv.venv
model = ALGOS["ppo"].load(f"{run}/{env_id}.zip", device="cpu")
actions, _ = model.predict(venv.normalize_obs(np.load(observations)), deterministic=True)
np.save(out, actions)
"""


def _zoo_actions(run: Path, observations: np.ndarray, tmp_path: Path) -> np.ndarray:
    """The actions the zoo's own machinery gives: its test env's VecNormalize, then the model. In a subprocess:
    importing rl_zoo3 replaces gymnasium's TimeLimit for the whole process (``rl_zoo3.gym_patches``)."""
    np.save(tmp_path / "obs.npy", observations)
    argv = [str(run), ENV_ID, str(tmp_path / "obs.npy"), str(tmp_path / "actions.npy")]
    subprocess.run([sys.executable, "-c", _ZOO_ACTIONS, *argv], check=True, capture_output=True, timeout=300)
    return np.asarray(np.load(tmp_path / "actions.npy"))


def test_the_harness_gives_the_zoos_actions_from_the_model_or_the_run_folder(zoo_run: Path, tmp_path: Path) -> None:
    env = gym.make(ENV_ID)
    observations = np.stack([env.reset(seed=s)[0] for s in range(8)])
    expected = _zoo_actions(zoo_run, observations, tmp_path)
    for spec in (f"ppo:{zoo_run / f'{ENV_ID}.zip'}", f"ppo:{zoo_run}"):
        actions, _ = make_policy(spec, env).predict(observations, deterministic=True)
        np.testing.assert_array_equal(actions, expected)
    raw, _ = make_policy(f"ppo:{zoo_run / f'{ENV_ID}.zip'}", env).model.predict(observations, deterministic=True)
    assert not np.array_equal(raw, expected)  # the statistics matter: raw observations give other actions
    assert "rl_zoo3" not in sys.modules  # the harness reads a zoo run without importing the zoo (which patches gym)


def test_a_zoo_run_without_its_statistics_or_config_is_refused(zoo_run: Path, tmp_path: Path) -> None:
    env = gym.make(ENV_ID)
    broken = tmp_path / "logs" / "ppo" / f"{ENV_ID}_1"
    shutil.copytree(zoo_run, broken)
    (broken / ENV_ID / "vecnormalize.pkl").unlink()
    with pytest.raises(ValueError, match=r"vecnormalize\.pkl is missing"):
        make_policy(f"ppo:{broken / f'{ENV_ID}.zip'}", env)
    (broken / ENV_ID / "config.yml").unlink()
    with pytest.raises(ValueError, match=r"looks like an rl-baselines3-zoo run.*config.yml"):
        make_policy(f"ppo:{broken}", env)
    with pytest.raises(ValueError, match="trained with PPO, not SAC"):
        make_policy(f"sac:{zoo_run}", env)


def test_the_evaluate_command_runs_a_zoo_run(zoo_run: Path, tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    argv = ["--policy", f"ppo:{zoo_run}", "--episodes", "2", "--horizon", "5", "--hold", "1", "--out", str(out)]
    assert evaluate(argv) == 0 and out.stat().st_size > 0
