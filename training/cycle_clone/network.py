"""The cycle clone's network: its inputs (the state in the goal's frame, and the same under the nilpotent
approximation's dilation), the MLP, and loading a saved run for an env's arm.

States here are in the goal's frame: ``(B, 4)`` = ``e1, q2, dq1, dq2`` [rad, rad/s], with ``e1`` the base's
error, and elbow goals ``(B,)`` [rad]. The network is trained for the default arm (:data:`K_DEFAULT`, :data:`DT`,
:data:`U_MAX`); :func:`load_run` refuses any other.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle
from underactuated_env.env import DEFAULT_DT, DEFAULT_U_MAX
from underactuated_env.params import DEFAULT_K

FloatArray = NDArray[np.float64]

__all__ = ["DT", "FEATURES", "K_DEFAULT", "U_MAX", "features", "homogeneous_norm", "load_run", "mlp", "step"]

K_DEFAULT, DT, U_MAX = DEFAULT_K, DEFAULT_DT, DEFAULT_U_MAX  # the arm the clone is trained for
FEATURES = 17
"""Width of :func:`features`."""


def homogeneous_norm(state: FloatArray, goal2: FloatArray) -> FloatArray:
    """``rho = sqrt(e1^2 + dq1^2 + |e2| + |dq2|)`` ``(B,)``: the norm of degree 1 under the dilation that leaves
    the nilpotent approximation unchanged (base by ``lambda``, elbow by ``lambda^2``)."""
    e2 = wrap_angle(state[:, 1] - goal2)
    return np.sqrt(wrap_angle(state[:, 0]) ** 2 + state[:, 2] ** 2 + np.abs(e2) + np.abs(state[:, 3]))


def features(state: FloatArray, goal2: FloatArray) -> FloatArray:
    """Network input ``(B, 17)`` from states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``.

    ``cos/sin e1, cos/sin e2, cos/sin q2, dq1/10, dq2/10, cos/sin goal2, e1, e2`` (errors wrapped), then, with
    ``rho`` of :func:`homogeneous_norm`, ``e1 / rho, dq1 / rho, e2 / rho^2, dq2 / rho^2, log10 rho``
    [rad, rad/s].
    """
    e1, e2 = wrap_angle(state[:, 0]), wrap_angle(state[:, 1] - goal2)
    q2, w, v = state[:, 1], state[:, 2], state[:, 3]
    cols = [np.cos(e1), np.sin(e1), np.cos(e2), np.sin(e2), np.cos(q2), np.sin(q2)]
    cols += [w / 10.0, v / 10.0, np.cos(goal2), np.sin(goal2), e1, e2]
    rho = np.maximum(homogeneous_norm(state, goal2), 1e-9)
    cols += [e1 / rho, w / rho, e2 / rho**2, v / rho**2, np.log10(rho)]
    return np.stack(cols, -1)


def mlp(inputs: int, hidden: Sequence[int], outputs: int) -> Any:
    """A torch MLP ``inputs -> hidden... -> outputs`` with SiLU between layers."""
    import torch

    layers: list[Any] = []
    width = inputs
    for w in hidden:
        layers += [torch.nn.Linear(width, w), torch.nn.SiLU()]
        width = w
    layers.append(torch.nn.Linear(width, outputs))
    return torch.nn.Sequential(*layers)


def step(x: FloatArray, u: FloatArray) -> FloatArray:
    """One env step of states ``(B, 4)`` under inputs ``u (B,)`` [rad/s^2] on the default arm, angles wrapped."""
    nxt = integrator.step(x, u, np.full(len(x), K_DEFAULT), DT)
    nxt[:, :2] = wrap_angle(nxt[:, :2])
    return nxt


def load_run(path: Path, env: Any, what: str, build: Callable[[dict[str, Any]], tuple[Any, Any]]) -> tuple[Any, Any]:
    """``(config, network)`` of a run saved in ``path`` (``model.pt``, ``config.yaml`` beside it).

    ``build(run)`` makes the config and an untrained network from the ``run`` entry of ``config.yaml``;
    ``what`` names the kind of model in the errors.

    Raises:
        ValueError: a missing or unreadable file, or an env other than the arm the network is trained for.
    """
    import torch

    config_path = path.parent / "config.yaml"
    if not path.is_file() or not config_path.is_file():
        raise ValueError(f"no {what} model at {path} (needs model.pt and config.yaml beside it)")
    base = env.unwrapped
    if (base.K, base.dt, base.u_max) != (K_DEFAULT, DT, U_MAX):
        raise ValueError(
            f"a {what} model is trained for K={K_DEFAULT}, dt={DT}, u_max={U_MAX}; "
            f"the env has {base.K}, {base.dt}, {base.u_max}"
        )
    try:
        run: dict[str, Any] = dict(yaml.safe_load(config_path.read_text())["run"])
        cfg, net = build(run | {"net": tuple(run["net"])})
        net.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    except Exception as err:  # a corrupt or foreign file
        raise ValueError(f"cannot load the {what} model {path}: {err}") from None
    net.eval()
    return cfg, net
