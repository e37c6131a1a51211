"""The flags the JAX trainers share: the training task's ``--env-params`` and the check that the extra is there."""

from __future__ import annotations

import argparse
import importlib
from typing import Any

from training.common import cli

__all__ = ["add_env_params", "checked_env_params"]


def add_env_params(parser: argparse.ArgumentParser) -> None:
    """``--env-params KEY=VALUE ...`` (read back with :func:`checked_env_params`)."""
    parser.add_argument(
        "--env-params",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="training task's Params (e.g. velocity_limit_penalty=1e5 terminate_on_success=false)",
    )


def checked_env_params(items: list[str], library: str, command: str) -> dict[str, Any]:
    """The ``--env-params`` as :class:`underactuated_env.functional.Params` overrides, checked by building the
    functional env with them, once ``library`` (the trainer's, e.g. ``evosax``) imports.

    Raises:
        ValueError: naming the missing extra, or the unknown or bad parameter.
    """
    env_params = cli.parse_key_values(items)
    try:
        importlib.import_module(library)
        from underactuated_env.functional import Underactuated2RFunctional
    except ImportError as err:
        raise ValueError(f"{command} needs the [jax] extra: pip install 'underactuated-env[jax]' ({err})") from None
    Underactuated2RFunctional(**env_params)
    return env_params
