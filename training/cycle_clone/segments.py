"""Policies that plan open-loop segments: flying a segment planner, DAgger on its decision points, the fit,
saving a run, and the SB3 ``predict`` that plays one.

A *segment planner* maps states in the goal's frame ``(B, 4)`` (e1, q2, dq1, dq2 [rad, rad/s]: the base's
error, the elbow's angle, both speeds) and elbow goals ``(B,)`` [rad] to one segment per row: an array of
actions in [-1, 1], played one per env step. The policy asks again when a row's segment has run out. The
cycle clone's network (:class:`training.cycle_clone.policy.CyclePlanner`) and its experts
(:class:`training.cycle_clone.expert.CycleExpert`) are segment planners.

A planner may keep a per-row **memory** (its ``memory`` attribute, a :class:`Memory`). Then :func:`fly` and
:class:`SegmentPolicy` tell it where each row is at every decision point (``observe``), and hand the planner
states ``(B, 5)`` whose last column is the row's memory value, which :func:`fly` records with the state.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import yaml
from numpy.typing import NDArray

from controllers.arc_expert import goal_frame
from training.common import progress
from training.cycle_clone.network import DT, U_MAX, step
from underactuated_env.dynamics import wrap_angle
from underactuated_env.io import atomic_path, atomic_write_text

FloatArray = NDArray[np.float64]
Planner = Callable[[FloatArray, FloatArray], list[NDArray[np.float32]]]

__all__ = [
    "Memory",
    "Planner",
    "SegmentPolicy",
    "SegmentRunConfig",
    "add_run_arguments",
    "check_run_arguments",
    "dagger",
    "fly",
    "minibatch_fit",
    "run_config",
    "save_run",
]


class Memory(Protocol):
    """A per-row memory of a segment planner, updated by a fixed rule at the decision points."""

    def reset(self, n: int, rows: NDArray[np.int64] | None = None) -> None:
        """Forget everything (``rows`` None, for ``n`` rows) or only ``rows`` (new episodes)."""

    def observe(self, x: FloatArray, goal2: FloatArray, rows: NDArray[np.int64]) -> FloatArray:
        """Update ``rows`` (decision points at states ``x (R, 4)``, goals ``(R,)``) and return their values ``(R,)``."""
        ...


def _planner_states(planner: Any, x: FloatArray, goal2: FloatArray, rows: NDArray[np.int64]) -> FloatArray:
    """The states the planner is called on at ``rows``: ``x[rows]``, with its memory's values beside them if any."""
    memory: Memory | None = getattr(planner, "memory", None)
    if memory is None:
        return x[rows]
    return np.column_stack([x[rows], memory.observe(x[rows], goal2[rows], rows)])


@dataclass(frozen=True)
class SegmentRunConfig:
    """A DAgger run on segments (``config.yaml``'s ``run``); each method's config adds its own fields."""

    out: str
    seed: int = 0
    episodes: int = 1500
    """Expert episodes of round 0."""
    horizon: float = 100.0
    """Length of expert and learner episodes [s]."""
    rounds: int = 6
    round_episodes: int = 200
    epochs: int = 40
    """Epochs of the first fit; each round trains ``epochs // 2`` more on everything so far."""
    net: tuple[int, ...] = (256, 256, 256)
    learning_rate: float = 1e-3
    batch_size: int = 512
    near_fraction: float = 0.25
    """Share of the episodes drawn as near goals at rest (the rest as random goals)."""


def fly(
    planner: Planner, state: FloatArray, goal2: FloatArray, steps: int
) -> tuple[FloatArray, FloatArray, list[NDArray[np.float32]], float]:
    """Play ``planner``'s segments from ``state (B, 4)`` for ``steps``: its decision points and the share in 0.05.

    Returns ``(states (M, 4), goals (M,), segments, share)``: every state where a segment was planned
    (``(M, 5)`` with the memory's value for a planner with a :class:`Memory`),
    the segment planned there (a row's decision points stop being recorded after 40 steps of holds and
    one-step segments in a row: 1 s of holding), and the share of rows ending within 0.05 of the goal at
    rest (all four errors). Speeds are clipped to the env's bound (10 rad/s) where the env would end.
    """
    x = state.copy()
    n = len(x)
    plans: list[NDArray[np.float32]] = [np.zeros(0, np.float32)] * n
    cursor, length = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
    quiet = np.zeros(n, dtype=np.int64)  # steps since the last segment neither a hold (zeros) nor one step
    seen_x, seen_g, seen_s = [], [], []
    memory: Memory | None = getattr(planner, "memory", None)
    if memory is not None:
        memory.reset(n)
    for _ in range(steps):
        due = np.flatnonzero(cursor >= length)
        if len(due):
            states = _planner_states(planner, x, goal2, due)
            new = planner(states, goal2[due])
            for k, (j, seg) in enumerate(zip(due.tolist(), new, strict=True)):
                if quiet[j] < 40:
                    seen_x.append(states[k].copy())
                    seen_g.append(goal2[j])
                    seen_s.append(seg)
                quiet[j] = quiet[j] + max(1, len(seg)) if len(seg) <= 1 or not np.any(seg) else 0
                plans[j] = seg if len(seg) else np.zeros(1, np.float32)
                cursor[j], length[j] = 0, len(plans[j])
        u = np.array([plans[j][cursor[j]] for j in range(n)], dtype=np.float64) * U_MAX
        cursor += 1
        x = step(x, u)
        x[:, 2:] = np.clip(x[:, 2:], -10.0, 10.0)  # the env would end the episode there
    e = np.abs(np.stack([x[:, 0], wrap_angle(x[:, 1] - goal2), x[:, 2], x[:, 3]], -1)).max(-1)
    return np.array(seen_x), np.array(seen_g), seen_s, float(np.mean(e < 0.05))


class SegmentPolicy:
    """SB3-style ``predict`` on env observations: the planner's segment, played out, then the next.

    The recurrent ``state`` SB3 passes is not used: the policy keeps one segment and cursor per row itself
    (as the reference does), and the planner's :class:`Memory` if it has one, dropped where ``episode_start``
    is True or when the batch size changes.
    """

    def __init__(self, planner: Planner) -> None:
        self.planner = planner
        self._plans: list[NDArray[np.float32]] = []
        self._cursor = np.zeros(0, dtype=np.int64)
        self._length = np.zeros(0, dtype=np.int64)  # len(self._plans[j])

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` for observations ``(10,)`` or ``(n_envs, 10)``; ``state`` passes through.

        Raises:
            ValueError: a non-finite observation or one of another shape (nothing changes).
        """
        obs = np.asarray(observation, dtype=np.float64)
        if obs.shape[-1:] != (10,) or obs.ndim not in (1, 2) or not np.isfinite(obs).all():
            raise ValueError(f"observation must be finite, of shape (10,) or (n_envs, 10), got {obs.shape}")
        x, goal2 = goal_frame(obs)
        n = len(x)
        memory: Memory | None = getattr(self.planner, "memory", None)
        if len(self._plans) != n:
            self._plans = [np.zeros(0, np.float32)] * n
            self._cursor, self._length = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
            if memory is not None:
                memory.reset(n)
        if episode_start is not None:
            starting = np.flatnonzero(np.asarray(episode_start, dtype=bool).reshape(-1)[:n])
            for i in starting.tolist():
                self._plans[i] = np.zeros(0, np.float32)
                self._cursor[i] = self._length[i] = 0
            if memory is not None:
                memory.reset(n, starting)
        due = np.flatnonzero(self._cursor >= self._length)
        if len(due):
            segments = self.planner(_planner_states(self.planner, x, goal2, due), goal2[due])
            for j, seg in zip(due.tolist(), segments, strict=True):
                self._plans[j] = seg if len(seg) else np.zeros(1, np.float32)
                self._cursor[j], self._length[j] = 0, len(self._plans[j])
        a = np.array([self._plans[j][self._cursor[j]] for j in range(n)], dtype=np.float32).reshape(n, 1)
        self._cursor += 1
        return (a[0] if obs.ndim == 1 else a), state


def save_run(out: Path, net: Any, cfg: Any, command: str, history: list[dict[str, float]], t0: float) -> None:
    """Write ``out/model.pt`` (the network's weights) and ``out/config.yaml`` (the run's dataclass ``cfg`` as
    ``run``, the command, the rounds done, the wall time since ``perf_counter`` read ``t0`` and ``history``),
    each atomically: called after every round, so a stopped run is usable."""
    import torch

    out.mkdir(parents=True, exist_ok=True)
    with atomic_path(out / "model.pt") as tmp:
        torch.save(net.state_dict(), tmp)
    record = {
        "run": dataclasses.asdict(cfg) | {"net": list(cfg.net)},
        "command": command,
        "rounds_done": len(history) - 1,
        "wall_time_s": round(time.perf_counter() - t0, 1),
        "history": history,
    }
    atomic_write_text(out / "config.yaml", yaml.safe_dump(record, sort_keys=False))


def minibatch_fit(
    parameters: Any,
    rows: int,
    batch_loss: Callable[[Any], Any],
    learning_rate: float,
    batch_size: int,
    epochs: int,
    seed: int,
) -> float:
    """Adam on ``parameters`` for ``epochs`` passes over ``rows`` rows in shuffled minibatches (torch generator
    seeded with ``seed``), the learning rate decayed on a cosine over the fit; ``batch_loss(indices)`` is a
    minibatch's loss tensor. Returns the last epoch's mean loss per row."""
    import torch

    opt = torch.optim.Adam(parameters, lr=learning_rate)
    gen = torch.Generator().manual_seed(seed)
    mean = 0.0
    for epoch in range(epochs):
        for group in opt.param_groups:
            group["lr"] = learning_rate * 0.5 * (1.0 + math.cos(math.pi * epoch / epochs))
        order = torch.randperm(rows, generator=gen)
        total = 0.0
        for k in range(0, rows, batch_size):
            i = order[k : k + batch_size]
            loss = batch_loss(i)
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(i)
        mean = total / rows
    return mean


Labels = tuple[FloatArray, FloatArray, Any]
"""Labelled decision points: states ``(M, 4)``, goals ``(M,)`` and their targets (a list or an array of ``M``)."""


def dagger(
    expert: Planner,
    learner: Callable[[], Planner],
    label: Callable[[FloatArray, FloatArray, list[NDArray[np.float32]]], Labels],
    fit: Callable[[Labels, int, int], float],
    draw: Callable[[int], tuple[FloatArray, FloatArray]],
    cfg: Any,
    log: Callable[[str], None] | None = print,
    after_round: Callable[[list[dict[str, float]]], None] | None = None,
) -> list[dict[str, float]]:
    """DAgger on segments: the expert flies ``cfg.episodes`` episodes of ``cfg.horizon`` s, a first fit of
    ``cfg.epochs`` epochs; then ``cfg.rounds`` rounds in which ``learner()`` flies ``cfg.round_episodes``, the
    expert labels the decision points it reached, and ``cfg.epochs // 2`` epochs are fitted on every label so
    far. ``label(states, goals, segments)`` turns decision points and their segments into labels;
    ``fit(labels, epochs, seed)`` fits the network (seed ``cfg.seed + round``); ``draw(n)`` gives starts in the
    goal's frame and goals. ``after_round(history)`` runs after every fit. Returns the history, a row a round.
    """
    steps = round(cfg.horizon / DT)
    t0 = time.perf_counter()
    x0, g0 = draw(cfg.episodes)
    seen, goals, segments, share = fly(expert, x0, g0, steps)
    data = label(seen, goals, segments)
    history: list[dict[str, float]] = []
    for r in range(cfg.rounds + 1):
        if r > 0:
            x0, g0 = draw(cfg.round_episodes)
            seen, goals, _, share = fly(learner(), x0, g0, steps)
            new = label(seen, goals, expert(seen, goals))
            joined = data[2] + new[2] if isinstance(data[2], list) else np.concatenate([data[2], new[2]])
            data = (np.concatenate([data[0], new[0]]), np.concatenate([data[1], new[1]]), joined)
        loss = fit(data, cfg.epochs if r == 0 else max(1, cfg.epochs // 2), cfg.seed + r)
        row = {"round": float(r), "labels": float(len(data[0])), "loss": loss, "seconds": time.perf_counter() - t0}
        row["within_0.05_after_flight" if r else "expert_within_0.05"] = share
        history.append(row)
        if log is not None:
            log("  ".join(f"{k} {v:.4g}" for k, v in row.items()))
        if after_round is not None:
            after_round(history)
    return history


def add_run_arguments(parser: argparse.ArgumentParser, defaults: Any) -> None:
    """The flags of a DAgger run on segments, with the defaults of the run's config class ``defaults``:
    ``--out --seed --episodes --rounds --round-episodes --epochs --horizon --net --threads``."""
    parser.add_argument("--out", type=Path, required=True, help="run folder (model.pt, config.yaml)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--episodes", type=int, default=defaults.episodes)
    parser.add_argument("--rounds", type=int, default=defaults.rounds)
    parser.add_argument("--round-episodes", type=int, default=defaults.round_episodes)
    parser.add_argument("--epochs", type=int, default=defaults.epochs)
    parser.add_argument("--horizon", type=float, default=defaults.horizon, help="episode length [s]")
    parser.add_argument("--net", type=int, nargs="+", default=list(defaults.net), help="hidden layer widths")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    progress.add_flag(parser)


def check_run_arguments(args: argparse.Namespace) -> None:
    """Check the flags of :func:`add_run_arguments`, writing nothing.

    Raises:
        ValueError: naming the first bad flag.
    """
    from training.common import cli

    cli.seed("--seed", args.seed)
    cli.count("--episodes", args.episodes, 10**6)
    cli.count("--round-episodes", args.round_episodes, 10**6)
    cli.count("--epochs", args.epochs, 10**5)
    cli.positive("--horizon", args.horizon)
    cli.count("--threads", args.threads, 256)
    for width in args.net:
        cli.count("--net", width, 65536)
    if not 0 <= args.rounds <= 1000:
        raise ValueError(f"--rounds must be an int in [0, 1000], got {args.rounds}")
    cli.writable_folder("--out", args.out)


def run_config(cls: Any, args: argparse.Namespace, **extra: Any) -> Any:
    """The run's config ``cls`` from the flags of :func:`add_run_arguments` and ``extra`` fields."""
    return cls(
        out=str(args.out),
        seed=args.seed,
        episodes=args.episodes,
        rounds=args.rounds,
        round_episodes=args.round_episodes,
        epochs=args.epochs,
        horizon=args.horizon,
        net=tuple(args.net),
        **extra,
    )
