"""Bad arguments are refused at once, by name, and a refused call changes nothing."""

from __future__ import annotations

import math
import time
import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

from training.common.cli import parse_key_values
from underactuated_env import Underactuated2REnv
from underactuated_env.vector import Underactuated2RVectorEnv


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"terminate_on_success": "False"}, "terminate_on_success"),
        ({"terminate_on_success": 0}, "terminate_on_success"),
        ({"K": "0.5"}, "K"),
        ({"K": True}, "K"),
        ({"dt": True}, "dt"),
        ({"u_max": 1 + 2j}, "u_max"),
        ({"goal": [True, False]}, "goal"),
        ({"goal": ["0.1", "0.2"]}, "goal"),
        ({"observation_delay": 10**12}, "observation_delay"),
        ({"action_delay": 2.0}, "action_delay"),
        ({"goal_range": 0.2, "steering_range": -0.1}, "steering_range"),
        ({"goal_range": 0.2, "steering_range": math.nan}, "steering_range"),
        ({"steering_range": 0.1}, "steering_range needs goal_range"),
    ],
)
def test_constructor_refuses_coercible_values_by_name(kwargs: dict[str, object], name: str) -> None:
    with pytest.raises(ValueError, match=name):
        Underactuated2REnv(**kwargs)  # type: ignore[arg-type]


def test_numpy_scalars_are_accepted() -> None:
    numpy_kwargs: dict[str, Any] = {
        "K": np.float64(0.7),
        "observation_delay": np.int64(1),
        "terminate_on_success": np.bool_(False),
    }
    env = Underactuated2REnv(**numpy_kwargs)
    assert env.K == pytest.approx(0.7) and env.disturbances.observation_delay == 1 and not env.terminate_on_success


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"K": 1e12}, "K must be at most"),
        ({"dt": 1e5}, "substeps"),
        ({"u_max": 1e12}, "substeps"),
        ({"max_velocity": 1e39}, "substeps"),
        ({"elbow_friction": 1e9}, "substeps"),
        ({"K": 1e5}, "substeps"),
        ({"actuator_noise": 1e12}, "substeps"),
    ],
)
def test_settings_whose_step_would_hang_are_refused_promptly(kwargs: dict[str, Any], match: str) -> None:
    start = time.perf_counter()
    with pytest.raises(ValueError, match=match):
        Underactuated2REnv(**kwargs)
    assert time.perf_counter() - start < 1.0


def test_reward_weights_that_overflow_are_refused() -> None:
    with pytest.raises(ValueError, match="overflow"):
        Underactuated2REnv(angle_weight=1e308)
    with pytest.raises(ValueError, match="overflow"):
        Underactuated2REnv(velocity_limit_penalty=1e308, success_bonus=1e308)


def test_documented_extreme_arms_are_accepted_and_step_from_the_velocity_bound() -> None:
    for kwargs in ({"K": 10.0, "u_max": 30.0}, {"dt": 0.1}, {"K": 0.1, "u_max": 2.0}, {"elbow_friction": 0.1}):
        env = Underactuated2REnv(**kwargs)  # type: ignore[arg-type]
        vmax = env.max_velocity
        env.reset(seed=0, options={"state": [0.0, 1.0, vmax, -vmax]})
        obs, reward, *_ = env.step(np.array([1.0], dtype=np.float32))
        assert np.all(np.isfinite(obs)) and math.isfinite(float(reward)), kwargs
        assert env.observation_space.contains(obs), kwargs


def test_a_refused_single_env_reset_leaves_the_generator_alone() -> None:
    env = Underactuated2REnv()
    env.reset(seed=3)
    state = env.state.copy()
    with pytest.raises(ValueError, match="options"):
        env.reset(seed=99, options={"state": [0.0, 0.0, 50.0, 0.0]})
    np.testing.assert_array_equal(env.state, state)
    reference = Underactuated2REnv()
    reference.reset(seed=3)
    assert env.np_random.random() == reference.np_random.random()  # same stream: the seed 99 was not applied


@pytest.mark.parametrize(
    "options",
    [
        {"state": [[0.0, 0.1, 0.0, 50.0]] * 3},  # a velocity beyond the bound
        {"state": [0.7]},  # wrong length
        {"goal": [0.0]},
        {"goal": [[0.0, 0.1]] * 2},  # wrong number of rows
        {"state": [0.0, 0.1, 0.0, 0.0], "goal": ["a", "b"]},
        {"nope": 1},
        [],
    ],
)
def test_a_refused_vector_reset_changes_nothing(options: object) -> None:
    envs = gym.make_vec("Underactuated2R-v0", num_envs=3, vectorization_mode="vector_entry_point")
    envs.reset(seed=5)
    base = envs.unwrapped
    state, goal = base.state.copy(), base.goal.copy()  # type: ignore[attr-defined]
    draws = [rng.bit_generator.state for rng in base._rngs]  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match="options"):
        envs.reset(seed=7, options=options)  # type: ignore[arg-type]
    np.testing.assert_array_equal(base.state, state)  # type: ignore[attr-defined]
    np.testing.assert_array_equal(base.goal, goal)  # type: ignore[attr-defined]
    assert [rng.bit_generator.state for rng in base._rngs] == draws  # type: ignore[attr-defined]


def test_vector_env_counts() -> None:
    envs = Underactuated2RVectorEnv(num_envs=np.int64(2))  # type: ignore[arg-type]
    assert envs.num_envs == 2
    for bad in (True, 0, 2.0, "2"):
        with pytest.raises(ValueError, match="num_envs"):
            Underactuated2RVectorEnv(num_envs=bad)  # type: ignore[arg-type]


def test_cli_key_values_parse_booleans_explicitly() -> None:
    parsed = parse_key_values(["terminate_on_success=False", "a=true", "K=0.5", "goal=[0, 1]", "name=abc"])
    assert parsed == {"terminate_on_success": False, "a": True, "K": 0.5, "goal": [0, 1], "name": "abc"}
    env = Underactuated2REnv(**{k: v for k, v in parsed.items() if k in ("terminate_on_success", "K", "goal")})
    assert env.terminate_on_success is False


def test_unrealizable_K_is_refused_by_name() -> None:
    with pytest.raises(ValueError, match="K must be at most"):
        Underactuated2REnv(K=1e300)


def test_controller_refuses_bad_arguments_and_observations_promptly() -> None:
    from controllers import ThreePhaseController

    for kwargs in ({"K": True}, {"K": "0.5"}, {"dt": 0.0}, {"u_max": float("nan")}, {"max_velocity": -1.0}):
        with pytest.raises(ValueError, match=next(iter(kwargs))):
            ThreePhaseController(**{"K": 0.5, "dt": 0.025, "u_max": 10.0, **kwargs})  # type: ignore[arg-type]
    env = Underactuated2REnv()
    obs, _ = env.reset(seed=0)
    ctrl = ThreePhaseController.from_env(env, robust=False)
    fast = obs.copy()
    fast[4] = 1e6  # a velocity no env observation can hold (the env clips to max_velocity)
    start = time.perf_counter()
    for bad in (fast, obs.astype(np.complex128), np.where(np.arange(10) == 0, 1.5, obs)):
        with pytest.raises(ValueError, match="observation"):
            ctrl.predict(bad)
        with pytest.raises(ValueError, match="observation"):
            ctrl.predict(np.stack([obs, bad]))
    with pytest.raises(ValueError, match="observation"):
        ctrl.predict(obs.astype(bool))
    assert time.perf_counter() - start < 1.0
    action, _ = ctrl.predict(obs)  # and a good observation still works
    assert action.shape == (1,) and np.all(np.abs(action) <= 1.0)


@pytest.mark.parametrize("flags", [["a", "b", "c", "d"], [np.nan] * 4, np.zeros((2, 2), dtype=bool), [2, 0, 0, 0]])
def test_controller_refuses_bad_episode_starts(flags: object) -> None:
    from controllers import ThreePhaseController

    envs = Underactuated2RVectorEnv(num_envs=4)
    obs, _ = envs.reset(seed=0)
    ctrl = ThreePhaseController(envs.K, envs.dt, envs.u_max)
    with pytest.raises(ValueError, match="episode_start"):
        ctrl.predict(obs, episode_start=flags)  # type: ignore[arg-type]
    actions, _ = ctrl.predict(obs, episode_start=np.array([True, False, True, False]))
    assert actions.shape == (4, 1)


@pytest.mark.parametrize(
    "flags",
    [
        ["--angle-tolerance", "nan"],
        ["--velocity-tolerance", "-1"],
        ["--env-id", "CartPole-v1"],
        ["--env-kwargs", "foo=1"],
        ["--episodes", "0"],
        ["--workers", "0"],
        ["--policy", "ppo:/nonexistent/model.zip"],
    ],
)
def test_evaluate_refuses_bad_flags_in_one_line_and_writes_nothing(
    flags: list[str], tmp_path: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.harness.evaluate import main

    out = tmp_path / "eval.json"
    argv = ["--policy", "zero", "--episodes", "1", "--horizon", "12", "--hold", "1", "--out", str(out), *flags]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and len(err.splitlines()) == 1
    assert not out.exists() and not out.with_suffix(".csv").exists()


def test_a_model_is_refused_under_another_algorithm_and_without_its_statistics(tmp_path: Any) -> None:
    import shutil

    from training.harness.registry import make_policy
    from training.rl.algorithms import saved_algorithm

    env = gym.make("Underactuated2R-v0")
    ppo, td3 = "agents/ppo/curriculum/model.zip", "agents/td3/curriculum/model.zip"
    assert saved_algorithm(Path(ppo)) == "ppo" and saved_algorithm(Path(td3)) == "td3"
    with pytest.raises(ValueError, match="is a PPO model"):
        make_policy(f"a2c:{ppo}", env)
    with pytest.raises(ValueError, match="is a TD3 model"):
        make_policy(f"ddpg:{td3}", env)
    run = tmp_path / "run"
    shutil.copytree("agents/ppo/random-goals", run)  # a normalized run (config.yaml: normalize: true)
    make_policy(f"ppo:{run / 'model.zip'}", env)
    (run / "vecnormalize.pkl").unlink()
    with pytest.raises(ValueError, match=r"vecnormalize\.pkl is missing"):
        make_policy(f"ppo:{run / 'model.zip'}", env)


def test_robustness_refuses_bad_flags_and_two_policies_sharing_an_output(
    tmp_path: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.harness.robustness import main as robustness

    base = [
        "--episodes",
        "1",
        "--horizon",
        "12",
        "--hold",
        "1",
        "--out",
        str(tmp_path / "rb"),
        "--categories",
        "impulse",
    ]
    assert robustness([*base, "--workers", "0", "--policies", "zero"]) == 2
    assert robustness([*base[:3], "nan", *base[4:], "--policies", "zero"]) == 2
    ppo = "agents/ppo/curriculum/model.zip"
    assert robustness([*base, "--policies", f"ppo:{ppo}", f"ppo:./{ppo}"]) == 2
    assert "share an output file" in capsys.readouterr().err
    assert not (tmp_path / "rb").exists()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"dt": 1e-320}, "dt must be at least"),
        ({"dt": 1e300}, "substeps"),
        ({"impulse_magnitude": 1e300, "impulse_count": 1}, "substeps"),
    ],
)
def test_periods_and_impulses_out_of_reach_are_refused_by_name(kwargs: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        Underactuated2REnv(**kwargs)


@pytest.mark.parametrize(
    "action", [np.array([True]), np.array([1 + 0j]), ["0.5"], np.array([0.5 + 0.5j], dtype=np.complex64)]
)
def test_bool_complex_and_string_actions_are_refused_and_change_nothing(action: object) -> None:
    env = Underactuated2REnv(actuator_noise=0.1, action_delay=1)
    env.reset(seed=3)
    state, rng = env.state.copy(), env.np_random.bit_generator.state
    with pytest.raises(ValueError, match="action"):
        env.step(action)  # type: ignore[arg-type]
    assert np.array_equal(env.state, state) and env.np_random.bit_generator.state == rng
    venv = Underactuated2RVectorEnv(num_envs=2)
    venv.reset(seed=3)
    vstate = venv.state.copy()
    with pytest.raises(ValueError, match="actions"):
        venv.step(np.repeat(np.asarray(action).reshape(1, 1), 2, axis=0))
    assert np.array_equal(venv.state, vstate)


@pytest.mark.parametrize("seed", [-1, 1.5, "0", True, np.float64(2.0)])
def test_bad_reset_seeds_are_refused_before_the_generator_changes(seed: object) -> None:
    env = Underactuated2REnv()
    env.reset(seed=5)
    state, rng = env.state.copy(), env.np_random.bit_generator.state
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=seed)  # type: ignore[arg-type]
    assert np.array_equal(env.state, state) and env.np_random.bit_generator.state == rng
    venv = Underactuated2RVectorEnv(num_envs=3)
    venv.reset(seed=5)
    states = [r.bit_generator.state for r in venv._rngs]
    for bad in (seed, [0, 1, seed], [0, 1]):
        with pytest.raises(ValueError, match="seed"):
            venv.reset(seed=bad)  # type: ignore[arg-type]
    assert [r.bit_generator.state for r in venv._rngs] == states
    env.reset(seed=np.int64(7))  # type: ignore[arg-type]  # numpy integers are seeds
    venv.reset(seed=[np.int64(1), None, 2])  # type: ignore[list-item]


def test_huge_observation_noise_keeps_the_observation_in_its_space_without_overflow() -> None:
    env = Underactuated2REnv(observation_noise=1e300)
    obs, _ = env.reset(seed=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no float32 overflow on the way
        for _ in range(3):
            obs, *_ = env.step(np.array([0.5], dtype=np.float32))
            assert env.observation_space.contains(obs)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [({"K": True}, "K"), ({"K": 1e300}, "K must be at most"), ({"dt": 0.0}, "dt"), ({"u_max": "10"}, "u_max")],
)
def test_controllers_refuse_arms_the_env_refuses(kwargs: dict[str, Any], name: str) -> None:
    from controllers import ThreePhaseController

    args = {"K": 0.5, "dt": 0.025, "u_max": 10.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        ThreePhaseController(**args)
    pytest.importorskip("casadi")
    from controllers import OptimalController

    with pytest.raises(ValueError, match=name):
        OptimalController(max_velocity=10.0, **args)


def test_goal_env_compute_reward_refuses_bad_goals_and_infos_by_name() -> None:
    from underactuated_env.goal_env import Underactuated2RGoalEnv

    env = Underactuated2RGoalEnv()
    obs, _ = env.reset(seed=0)
    ag, dg = obs["achieved_goal"], obs["desired_goal"]
    assert env.compute_reward(np.stack([ag, dg]), np.stack([dg, dg]), [{}, {}]).tolist() == [-1.0, 0.0]
    for a, d, info, match in (
        (ag[:3], dg, {}, "achieved_goal must have shape"),
        (ag, np.full(6, np.nan), {}, "desired_goal contains NaN"),
        (np.array(["a"] * 6), dg, {}, "achieved_goal must hold real numbers"),
        (np.zeros((2, 6)), np.zeros((3, 6)), None, "one shape"),
        (np.zeros((2, 6)), np.zeros((2, 6)), [{}], "one dict per goal"),
    ):
        with pytest.raises(ValueError, match=match):
            env.compute_reward(a, d, info)


def test_arm_parameters_and_the_goal_relative_transform_refuse_bools_and_bad_speeds() -> None:
    from underactuated_env.params import ArmParameters
    from underactuated_env.wrappers import goal_relative

    with pytest.raises(ValueError, match="m2"):
        ArmParameters(m2=True)
    for bad in (0.0, -1.0, float("inf"), True):
        with pytest.raises(ValueError, match="max_velocity"):
            goal_relative(np.zeros(10), bad)
