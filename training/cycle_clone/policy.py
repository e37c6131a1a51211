"""The cycle clone as a policy: the network names each coast, cycle or push where the base is aligned, and the
fixed alignment acts where it is not; loaded from a saved run (``--policy cycleclone:PATH``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.three_phase import PAPER_CONFIG
from training.cycle_clone.expert import (
    KINDS,
    MAX_COAST,
    MAX_M,
    GoalCrossings,
    aligned,
    base_alignment,
    cycle,
    expert_config,
    push,
)
from training.cycle_clone.network import FEATURES, features, load_run, mlp
from training.cycle_clone.segments import SegmentPolicy, SegmentRunConfig

FloatArray = NDArray[np.float64]

__all__ = [
    "LINE_BAND",
    "CycleCloneConfig",
    "CycleClonePolicy",
    "CyclePlanner",
    "inputs",
    "load",
    "memory_for",
    "network_for",
]


class CyclePlanner:
    """The network's segments: the fixed alignment where the base is off, else the coast, cycle or push it names."""

    def __init__(self, net: Any, memory: GoalCrossings | None = None) -> None:
        self.net = net
        self.memory = memory

    def heads(self, feats: Any) -> tuple[Any, Any, Any, Any, Any]:
        """``(kind logits (B, 3), log n, length m or k, log amplitude, sign logit)`` from features ``(B, 17)``."""
        out = self.net(feats)
        return out[:, :3], out[:, 3], out[:, 4], out[:, 5], out[:, 6]

    def __call__(self, x: FloatArray, goal2: FloatArray) -> list[NDArray[np.float32]]:
        import torch

        ok = aligned(x)
        out = [np.zeros(0, np.float32) if on else base_alignment(row) for row, on in zip(x, ok, strict=True)]
        rows = np.flatnonzero(ok)
        if len(rows):
            with torch.no_grad():
                feats = torch.as_tensor(inputs(x[rows], goal2[rows], self.memory is not None), dtype=torch.float32)
                heads = [h.numpy().astype(np.float64) for h in self.heads(feats)]
            kinds = heads[0].argmax(axis=1)
            for j, i in enumerate(rows.tolist()):
                log_n, m, log_a, sign = (h[j] for h in heads[1:])
                if kinds[j] == 0:
                    out[i] = np.zeros(int(np.clip(round(math.exp(min(log_n, 6.0))), 1, MAX_COAST)), np.float32)
                    continue
                a = min(math.exp(min(log_a, 0.0)), PAPER_CONFIG.amplitude_fraction)
                build = cycle if kinds[j] == 1 else push
                out[i] = build(int(np.clip(round(m), 1, MAX_M)), a, 1.0 if sign > 0.0 else -1.0)
        return out


class CycleClonePolicy(SegmentPolicy):
    """SB3-style ``predict`` on env observations: a :class:`~training.cycle_clone.segments.SegmentPolicy` of a
    :class:`CyclePlanner`."""

    def __init__(self, net: Any, memory: GoalCrossings | None = None) -> None:
        self.net = net
        super().__init__(CyclePlanner(net, memory))


@dataclass(frozen=True)
class CycleCloneConfig(SegmentRunConfig):
    """A training run (``config.yaml``): :class:`~training.cycle_clone.segments.SegmentRunConfig` and the expert."""

    expert: str = "paper"
    """Which expert is cloned (:data:`EXPERTS`)."""
    memory: bool = False
    """The policy keeps :class:`GoalCrossings` (a fixed rule) and the network sees its value; the expert labels
    with it. Without memory a planner repeats an approach that overshot exactly (its state is the same)."""
    brake: bool = False
    """The expert brakes an elbow too fast for its cycles with a push of the base
    (:mod:`training.cycle_clone.brake`)."""
    line_fraction: float = 0.0
    """Share of the random-goal episodes whose elbow goal is drawn within :data:`LINE_BAND` of a singular line
    ``q2 = k pi/2``, where the experts' decisions are hardest to clone (0: the suites' draw)."""


LINE_BAND = 0.15
"""Half-width [rad] of the band around the singular lines that ``line_fraction`` draws goals from."""


def network_for(cfg: CycleCloneConfig) -> Any:
    """An untrained network for the run ``cfg``: :data:`FEATURES` inputs (one more with memory), 7 outputs."""
    return mlp(FEATURES + int(cfg.memory), cfg.net, len(KINDS) + 4)


def memory_for(cfg: CycleCloneConfig) -> GoalCrossings | None:
    """The run's memory of goal crossings (None without ``--memory``)."""
    return GoalCrossings(expert_config(cfg.expert).entry_backoff) if cfg.memory else None


def inputs(x: FloatArray, goal2: FloatArray, memory: bool) -> FloatArray:
    """The network's inputs: :func:`training.cycle_clone.network.features` of ``x[:, :4]``, and with ``memory``
    the memory's value (``x[:, 4]``) beside them: ``(B, 17)`` or ``(B, 18)``."""
    feats = features(x[:, :4], goal2)
    return np.column_stack([feats, x[:, 4]]) if memory else feats


def load(path: str | Path, env: Any, seed: int | None = None) -> CycleClonePolicy:
    """The cycle clone saved in ``path`` (``model.pt``) for ``env``'s arm (refused: see
    :func:`~training.cycle_clone.network.load_run`)."""

    def build(run: dict[str, Any]) -> tuple[CycleCloneConfig, Any]:
        cfg = CycleCloneConfig(**run)
        return cfg, network_for(cfg)

    cfg, net = load_run(Path(path), env, "cycle clone", build)
    return CycleClonePolicy(net, memory_for(cfg))
