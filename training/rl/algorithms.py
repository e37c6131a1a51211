"""The learning algorithms by name: stable-baselines3's and sb3-contrib's, in one table.

``training.rl.train`` trains any of :data:`TRAINABLE`; the harness (``--policy ALGO:PATH``) loads any
of :data:`ALGORITHMS`. sb3-contrib (TQC, CrossQ, RecurrentPPO) comes with the ``[rl]`` extra.
"""

from __future__ import annotations

import importlib
import json
import zipfile
from pathlib import Path
from typing import Any

__all__ = ["ALGORITHMS", "RECURRENT", "TRAINABLE", "algorithm_class", "saved_algorithm"]

ALGORITHMS: dict[str, tuple[str, str]] = {
    "ppo": ("stable_baselines3", "PPO"),
    "sac": ("stable_baselines3", "SAC"),
    "td3": ("stable_baselines3", "TD3"),
    "a2c": ("stable_baselines3", "A2C"),
    "ddpg": ("stable_baselines3", "DDPG"),
    "tqc": ("sb3_contrib", "TQC"),
    "crossq": ("sb3_contrib", "CrossQ"),
    "recurrentppo": ("sb3_contrib", "RecurrentPPO"),
}
"""Name -> (module, class) of every algorithm a saved model may come from."""

TRAINABLE = ("ppo", "sac", "td3", "tqc", "crossq", "recurrentppo")
"""The algorithms ``training.rl.train`` has defaults for (``training/rl/hyperparams/<name>.yml``)."""

RECURRENT = frozenset({"recurrentppo"})
"""Algorithms whose policy carries a hidden state between ``predict`` calls."""

_CONTRIB_POLICY_MODULES = {
    "sb3_contrib.tqc.": "tqc",
    "sb3_contrib.crossq.": "crossq",
    "sb3_contrib.common.recurrent.": "recurrentppo",
}


def algorithm_class(name: str) -> Any:
    """The class of algorithm ``name`` (a key of :data:`ALGORITHMS`).

    Raises:
        ValueError: an unknown name, or sb3-contrib missing for one of its algorithms.
    """
    if name not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {name!r}; known: {sorted(ALGORITHMS)}")
    module, cls = ALGORITHMS[name]
    try:
        return getattr(importlib.import_module(module), cls)
    except ImportError as err:
        raise ValueError(f"algorithm {name!r} needs {module}: pip install 'underactuated-env[rl]' ({err})") from None


def saved_algorithm(path: Path) -> str | None:
    """The algorithm a saved zip came from, from what only it keeps; None if unsure.

    sb3-contrib's policies live in their own modules (the saved ``policy_class`` names it). Of
    stable-baselines3's: PPO keeps ``clip_range``; SAC ``target_entropy``; TD3 and DDPG ``policy_delay``
    (DDPG is TD3 with ``policy_delay=1`` and ``target_noise_clip=0``); A2C ``vf_coef`` without a replay buffer.

    Raises:
        ValueError: the archive has no readable ``data`` record.
    """
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (KeyError, ValueError, OSError) as err:
        raise ValueError(f"model file {path} has no readable stable-baselines3 data: {err}") from err
    if not isinstance(data, dict):
        return None
    policy = data.get("policy_class")
    module = str(policy.get("__module__", "")) if isinstance(policy, dict) else ""
    for prefix, name in _CONTRIB_POLICY_MODULES.items():
        if module.startswith(prefix):
            return name
    if "clip_range" in data:
        return "ppo"
    if "target_entropy" in data:
        return "sac"
    if "policy_delay" in data:
        return "ddpg" if data.get("policy_delay") == 1 and data.get("target_noise_clip") == 0.0 else "td3"
    if "vf_coef" in data and "buffer_size" not in data:
        return "a2c"
    return None
