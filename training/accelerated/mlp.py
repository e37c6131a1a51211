"""The MLP policy the JAX trainers write: one forward pass for numpy and ``jax.numpy``, saved as ``.npz``.

``forward(params, obs, xp, output)``: ``obs (..., 10)`` (the env's observation) scaled by ``obs_scale (10,)``,
through ``tanh`` hidden layers and a linear output layer, then ``tanh`` (the ES policy) or a clip (``"clip"``,
rejax's Gaussian policy's deterministic action): the normalized action ``(..., 1)`` in [-1, 1]. The same
function runs inside the trainers (``xp = jax.numpy``, under ``jit``/``vmap``) and in :class:`MLPPolicy`
(numpy), so the policy evaluated is the one trained. A file holds ``W0, b0, W1, b1, ...`` (float32),
``obs_scale`` and a ``meta`` JSON string (trainer, output, seed, env steps, wall time, the command).
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from underactuated_env.io import atomic_path

__all__ = ["OUTPUTS", "MLPPolicy", "forward", "init_params", "load", "read", "save"]


OUTPUTS = ("tanh", "clip")


def forward(params: dict[str, Any], obs: Any, xp: Any = np, output: str = "tanh") -> Any:
    """The normalized action ``(..., 1)`` of ``obs (..., 10)`` under ``params`` (``W{k}``, ``b{k}``, ``obs_scale``)."""
    x = obs * params["obs_scale"]
    layers = sum(1 for k in params if k.startswith("W"))
    for k in range(layers - 1):
        x = xp.tanh(x @ params[f"W{k}"] + params[f"b{k}"])
    x = x @ params[f"W{layers - 1}"] + params[f"b{layers - 1}"]
    return xp.tanh(x) if output == "tanh" else xp.clip(x, -1.0, 1.0)


def init_params(sizes: tuple[int, ...], obs_scale: Any, seed: int) -> dict[str, NDArray[np.float32]]:
    """Glorot-uniform weights for layer widths ``sizes`` (input 10 ... output 1), zero biases; the last
    layer is scaled by 0.1 so the first actions are small."""
    rng = np.random.default_rng(seed)
    params: dict[str, NDArray[np.float32]] = {"obs_scale": np.asarray(obs_scale, np.float32)}
    for k, (n_in, n_out) in enumerate(itertools.pairwise(sizes)):
        limit = np.sqrt(6.0 / (n_in + n_out)) * (0.1 if k == len(sizes) - 2 else 1.0)
        params[f"W{k}"] = rng.uniform(-limit, limit, (n_in, n_out)).astype(np.float32)
        params[f"b{k}"] = np.zeros(n_out, np.float32)
    return params


def save(path: Path, params: dict[str, Any], meta: dict[str, Any]) -> Path:
    """``params`` and ``meta`` (JSON-able) as ``path`` (.npz), written atomically."""
    arrays: dict[str, Any] = {k: np.asarray(v, np.float32) for k, v in params.items()}
    arrays["meta"] = np.array(json.dumps(meta))
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        np.savez(f, **arrays)
    return path


def read(path: Path) -> tuple[dict[str, NDArray[np.float32]], dict[str, Any]]:
    """``(params, meta)`` of a file :func:`save` wrote.

    Raises:
        ValueError: if it is missing or not such a file.
    """
    try:
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
            params = {k: np.asarray(data[k], np.float32) for k in data.files if k != "meta"}
    except (OSError, KeyError, ValueError) as err:
        raise ValueError(f"{path}: not an MLP policy file of training.accelerated ({err})") from None
    if "obs_scale" not in params or "W0" not in params or meta.get("output", "tanh") not in OUTPUTS:
        raise ValueError(f"{path}: not an MLP policy file of training.accelerated (no obs_scale, W0 or output)")
    return params, meta


class MLPPolicy:
    """A saved MLP behind the harness's ``predict`` (numpy only; stateless, so ``deterministic`` changes nothing)."""

    def __init__(self, params: dict[str, NDArray[np.float32]], meta: dict[str, Any]) -> None:
        self.params, self.meta = params, meta

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, np.float32)
        action = forward(self.params, obs, np, self.meta.get("output", "tanh"))
        return np.asarray(action, np.float32).reshape(*obs.shape[:-1], 1), state


def load(argument: str, env: Any, seed: int | None = None) -> MLPPolicy:
    """The registry's loader: ``es:PATH`` / ``jaxppo:PATH`` -> the policy in ``PATH`` (.npz)."""
    params, meta = read(Path(argument))
    if params["W0"].shape[0] != env.observation_space.shape[-1]:
        raise ValueError(
            f"{argument}: the network takes {params['W0'].shape[0]} inputs, the env gives "
            f"{env.observation_space.shape[-1]}"
        )
    return MLPPolicy(params, meta)
