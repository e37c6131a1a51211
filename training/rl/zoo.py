"""Runs of rl-baselines3-zoo (``python -m rl_zoo3.train``) as harness policies.

The zoo saves a run as ``logs/<algo>/<env-id>_<n>/``: the model ``<env-id>.zip`` (and ``best_model.zip`` with
evaluations on), and beside it the folder ``<env-id>/`` with ``config.yml`` (the hyperparameters, ``normalize``
and ``env_wrapper`` among them), ``args.yml`` (the command's arguments: ``algo``, ``env``, ``env_kwargs``) and
``vecnormalize.pkl`` when it normalized. :func:`zoo_run` finds that layout from the run folder or a model in
it, and :func:`zoo_config` reads it into the keys ``training.rl.train``'s ``config.yaml`` uses, so the harness
applies the same statistics, wrapper and ``u_max`` either way. A model that looks like a zoo run but whose
files are missing is refused, never evaluated on raw observations.

The zoo writes both YAML files with Python tags (an ``OrderedDict``); they are read here with a safe loader
that builds only that, not with PyYAML's unsafe loader (which the zoo's own ``enjoy`` uses, and which would run
whatever a file names).
"""

from __future__ import annotations

import ast
import re
from collections import OrderedDict
from pathlib import Path
from typing import Any

import gymnasium as gym
import yaml

__all__ = ["ZooRun", "zoo_config", "zoo_run"]

_RUN_FOLDER = re.compile(r"^(?P<env>.+)_\d+$")


class _ZooLoader(yaml.SafeLoader):
    """PyYAML's safe loader, plus the zoo's ``!!python/object/apply:collections.OrderedDict``."""


def _ordered_dict(loader: yaml.SafeLoader, node: yaml.Node) -> OrderedDict[Any, Any]:
    (pairs,) = loader.construct_sequence(node, deep=True)  # type: ignore[arg-type]
    return OrderedDict((key, value) for key, value in pairs)


_ZooLoader.add_constructor("tag:yaml.org,2002:python/object/apply:collections.OrderedDict", _ordered_dict)


class ZooRun:
    """A zoo run: ``model`` (a ``.zip``) and ``stats``, the folder of its ``config.yml``, ``args.yml`` and
    ``vecnormalize.pkl``."""

    def __init__(self, model: Path, stats: Path) -> None:
        self.model, self.stats = model, stats


def _registered(env_id: str) -> bool:
    return env_id in gym.registry


def zoo_run(path: Path) -> ZooRun | None:
    """The zoo run ``path`` is (its folder) or belongs to (a model in it); None if it is not shaped like one.

    Raises:
        ValueError: a zoo-shaped run whose ``<env-id>/config.yml`` or ``args.yml`` is missing, or a run folder
            without its model.
    """
    folder = path if path.is_dir() else path.parent
    match = _RUN_FOLDER.match(folder.name)
    env_id = match.group("env") if match else (path.stem if path.suffix == ".zip" else "")
    if not _registered(env_id):
        return None
    stats = folder / env_id
    missing = [name for name in ("config.yml", "args.yml") if not (stats / name).is_file()]
    if missing:
        if path.is_file() and not match and not stats.exists():
            return None  # a model file named after an env id, outside any zoo run
        raise ValueError(
            f"{path} looks like an rl-baselines3-zoo run of {env_id}, but {', '.join(str(stats / m) for m in missing)} "
            "is missing: without them its normalization and wrappers are unknown"
        )
    model = path if path.is_file() else folder / f"{env_id}.zip"
    if not model.is_file():
        raise ValueError(f"zoo run {folder} has no model {model.name}")
    return ZooRun(model, stats)


def _read(path: Path) -> dict[str, Any]:
    try:
        loaded = yaml.load(path.read_text(), Loader=_ZooLoader)
    except yaml.YAMLError as err:
        raise ValueError(f"could not read {path}: {err}") from None
    if not isinstance(loaded, dict):
        raise ValueError(f"{path} is not an rl-baselines3-zoo configuration")
    return dict(loaded)


def _normalizes(value: Any, where: Path) -> bool:
    """Whether the zoo's ``normalize`` entry (a bool, a dict or its string) normalizes observations."""
    if isinstance(value, str):
        try:
            value = ast.literal_eval(value)
        except (ValueError, SyntaxError):
            raise ValueError(f"{where}: cannot read normalize={value!r}") from None
    if isinstance(value, dict):
        return bool(value.get("norm_obs", True))
    return bool(value)


def zoo_config(run: ZooRun, algo: str | None = None) -> dict[str, Any]:
    """``{"normalize", "env_wrapper", "env_kwargs", "env_id"}`` of a zoo run (checked to be trained with ``algo``).

    Raises:
        ValueError: another algorithm, or a setting the harness cannot apply to a plain env (frame stacking,
            a wrapper with arguments or a chain of wrappers).
    """
    config, args = _read(run.stats / "config.yml"), _read(run.stats / "args.yml")
    trained = str(args.get("algo", algo)).lower()
    if algo is not None and trained != algo:
        raise ValueError(f"zoo run {run.stats.parent} was trained with {trained.upper()}, not {algo.upper()}")
    if config.get("frame_stack"):
        raise ValueError(f"{run.stats / 'config.yml'}: frame_stack={config['frame_stack']} is not supported")
    wrapper = config.get("env_wrapper")
    if wrapper is not None and not isinstance(wrapper, str):
        raise ValueError(
            f"{run.stats / 'config.yml'}: env_wrapper={wrapper!r}: only one wrapper, named by its path, can be "
            "applied to a plain env's observations"
        )
    env_kwargs = args.get("env_kwargs") or config.get("env_kwargs") or {}
    if isinstance(env_kwargs, str):
        env_kwargs = ast.literal_eval(env_kwargs)
    return {
        "normalize": _normalizes(config.get("normalize", False), run.stats / "config.yml"),
        "env_wrapper": wrapper,
        "env_kwargs": dict(env_kwargs),
        "env_id": args.get("env"),
    }
