"""underactuated-env: the planar 2R arm with a passive elbow as a Gymnasium benchmark.

Importing the package registers:

* ``Underactuated2R-v0``: random start and random goal every episode.
* ``Underactuated2RPaper-v0``: the paper's Sect. 4.3 setting, K = 0.5 and the fixed goal
  ``q1 = 0, q2 = pi/4`` [rad].
"""

from __future__ import annotations

import math

from gymnasium.envs.registration import register, registry

from underactuated_env.dynamics import wrap_angle
from underactuated_env.env import (
    DEFAULT_DT,
    DEFAULT_MAX_VELOCITY,
    DEFAULT_U_MAX,
    Underactuated2REnv,
    action_to_u,
)
from underactuated_env.params import DEFAULT_K, ArmParameters
from underactuated_env.rendering import ArmRenderer, save_gif
from underactuated_env.task import OBS_DIM, obs_to_state, state_to_obs

__all__ = [
    "DEFAULT_DT",
    "DEFAULT_K",
    "DEFAULT_MAX_VELOCITY",
    "DEFAULT_U_MAX",
    "ENV_IDS",
    "GOAL_ENV_ID",
    "JAX_ENV_ID",
    "MAX_EPISODE_STEPS",
    "OBS_DIM",
    "PAPER_GOAL",
    "ArmParameters",
    "ArmRenderer",
    "Underactuated2REnv",
    "action_to_u",
    "obs_to_state",
    "save_gif",
    "state_to_obs",
    "wrap_angle",
]

__version__ = "0.2.0"

MAX_EPISODE_STEPS = 2400
"""Episode length of the registered ids [steps] (60 s at the default dt = 0.025 s)."""
PAPER_GOAL = (0.0, math.pi / 4)
"""Goal (q1, q2) [rad] of the paper's Sect. 4.3 simulation."""
ENV_IDS = ("Underactuated2R-v0", "Underactuated2RPaper-v0")
GOAL_ENV_ID = "Underactuated2RGoal-v0"
"""Dict-observation variant of Underactuated2R-v0 for HER (``underactuated_env.goal_env``)."""
JAX_ENV_ID = "Underactuated2RJax-v0"
"""Underactuated2R-v0's task as a JAX functional env (``underactuated_env.functional``; the ``[jax]`` extra)."""

if "Underactuated2R-v0" not in registry:
    register(
        id="Underactuated2R-v0",
        entry_point="underactuated_env.env:Underactuated2REnv",
        vector_entry_point="underactuated_env.vector:Underactuated2RVectorEnv",
        max_episode_steps=MAX_EPISODE_STEPS,
    )
if "Underactuated2RPaper-v0" not in registry:
    register(
        id="Underactuated2RPaper-v0",
        entry_point="underactuated_env.env:Underactuated2REnv",
        vector_entry_point="underactuated_env.vector:Underactuated2RVectorEnv",
        max_episode_steps=MAX_EPISODE_STEPS,
        kwargs={"K": DEFAULT_K, "goal": PAPER_GOAL},
    )
if JAX_ENV_ID not in registry:
    register(
        id=JAX_ENV_ID,
        entry_point="underactuated_env.functional:Underactuated2RJaxEnv",
        vector_entry_point="underactuated_env.functional:Underactuated2RJaxVectorEnv",
        max_episode_steps=MAX_EPISODE_STEPS,
    )
if GOAL_ENV_ID not in registry:
    register(
        id=GOAL_ENV_ID,
        entry_point="underactuated_env.goal_env:Underactuated2RGoalEnv",
        max_episode_steps=MAX_EPISODE_STEPS,
    )
