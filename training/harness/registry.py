"""The policy registry: names and prefixes mapped to ``"module:function"`` entry points.

The harness builds every policy through :func:`make_policy`, and imports no method: a method registers its
name (``reference``) or prefix (``cycleclone:``, for ``cycleclone:PATH``) with the string of its loader, the
way Gymnasium's registry names envs, and the loader is imported only when a spec asks for it. The project's
own policies are registered in :mod:`training` (its ``__init__``); another package registers its own on
import, or through the ``underactuated_env.policies`` entry-point group of its metadata (each entry point
names a function that calls :func:`register`).

A loader is called as ``loader(argument, env, seed)``: ``argument`` is what follows the prefix (``""`` for a
plain name), ``env`` the env the policy will act in (for its arm and declared disturbances), ``seed`` the
first episode's seed (for policies with their own randomness). It returns an object with SB3's
``predict(observation, state=None, episode_start=None, deterministic=False) -> (action, state)``.
"""

from __future__ import annotations

import importlib
import importlib.metadata
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

__all__ = [
    "KINDS",
    "PolicySpec",
    "kind_of",
    "loader",
    "make_policy",
    "model_based",
    "register",
    "registered",
    "spec_of",
]

Kind = Literal["baseline", "model-based", "end-to-end", "structured"]
KINDS: tuple[Kind, ...] = ("baseline", "model-based", "end-to-end", "structured")
"""What a policy is, as the leaderboard marks it: a trivial ``baseline``; ``model-based`` (a controller built
from the env's model); ``end-to-end`` (one network, observation to action at every step); ``structured`` (a
network inside hand-written segments, primitives or rules)."""

ENTRY_POINT_GROUP = "underactuated_env.policies"


@dataclass(frozen=True)
class PolicySpec:
    """One registered policy: its name (with a trailing ``:`` for a prefix), entry point, kind and summary."""

    name: str
    entry_point: str
    kind: Kind
    summary: str = ""
    kind_entry_point: str = ""
    """Optional ``"module:function"``: ``function(argument) -> Kind`` where the argument decides the kind (an SB3
    model trained behind a primitive that acts for many steps is structured, not end-to-end)."""

    @property
    def is_prefix(self) -> bool:
        """Whether specs are ``NAME:ARGUMENT`` (a model path, an expert's name)."""
        return self.name.endswith(":")


_registry: dict[str, PolicySpec] = {}
_plugins_loaded = False


def register(
    name: str, entry_point: str, kind: Kind, summary: str = "", *, kind_entry_point: str = "", override: bool = False
) -> None:
    """Register ``name`` (``"reference"``, or a prefix ``"cycleclone:"``) as ``entry_point`` (``"module:function"``).

    Raises:
        ValueError: a malformed name or entry point, an unknown kind, or a name taken (unless ``override``).
    """
    module, sep, attr = entry_point.partition(":")
    if not (module and sep and attr):
        raise ValueError(f"entry_point must be 'module:function', got {entry_point!r}")
    if not name or name == ":" or ":" in name[:-1] or name != name.strip():
        raise ValueError(f"a policy name is a word or a prefix ending in ':', got {name!r}")
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    if name in _registry and not override and _registry[name].entry_point != entry_point:
        raise ValueError(f"policy {name!r} is already registered (as {_registry[name].entry_point})")
    if kind_entry_point and ":" not in kind_entry_point:
        raise ValueError(f"kind_entry_point must be 'module:function', got {kind_entry_point!r}")
    _registry[name] = PolicySpec(name, entry_point, kind, summary, kind_entry_point)


def _load_plugins() -> None:
    global _plugins_loaded
    if _plugins_loaded:
        return
    _plugins_loaded = True
    for entry in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        entry.load()()


def registered() -> dict[str, PolicySpec]:
    """Every registered policy by name (prefixes end in ``:``), the project's and the plug-ins'."""
    _load_plugins()
    return dict(_registry)


def spec_of(spec: str) -> tuple[PolicySpec, str]:
    """The registered policy a spec string names, and its argument (what follows the prefix, else ``""``).

    Raises:
        ValueError: no policy of that name or prefix, naming those there are.
    """
    table = registered()
    if spec in table and not table[spec].is_prefix:
        return table[spec], ""
    prefix, sep, argument = spec.partition(":")
    entry = table.get(prefix.lower() + ":") if sep else None
    if entry is None or not argument:
        names = ", ".join(n + ("NAME" if n.endswith(":") else "") for n in sorted(table))
        raise ValueError(f"unknown policy {spec!r}: expected one of {names}")
    return entry, argument


def model_based() -> tuple[str, ...]:
    """The names of the registered model-based policies (the experts other methods may build on)."""
    return tuple(name for name, entry in registered().items() if entry.kind == "model-based")


def kind_of(spec: str) -> Kind:
    """The kind of the policy ``spec`` names (see :data:`KINDS`)."""
    entry, argument = spec_of(spec)
    if not entry.kind_entry_point:
        return entry.kind
    return _imported(entry, entry.kind_entry_point)(argument)


def loader(entry: PolicySpec) -> Callable[..., Any]:
    """The function behind ``entry`` (imported now).

    Raises:
        ValueError: an entry point that does not import (e.g. a missing optional dependency).
    """
    return _imported(entry, entry.entry_point)


def _imported(entry: PolicySpec, entry_point: str) -> Callable[..., Any]:
    module, _, attr = entry_point.partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except ImportError as err:
        raise ValueError(f"policy {entry.name!r} ({entry.entry_point}) cannot be imported: {err}") from None
    except AttributeError:
        raise ValueError(f"policy {entry.name!r}: {module} has no {attr}") from None


def make_policy(spec: str, env: Any, seed: int | None = None) -> Any:
    """A policy object for ``spec`` (a registered name, or ``PREFIX:ARGUMENT``), built for ``env``.

    Raises:
        ValueError: an unknown spec, or whatever the loader refuses (a missing or foreign model file).
    """
    entry, argument = spec_of(spec)
    return loader(entry)(argument, env, seed)
