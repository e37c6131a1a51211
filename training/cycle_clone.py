"""Cloning a cycle-based expert segment by segment: a fixed alignment, and a network that names each coast,
cycle or push.

    python -m training.cycle_clone --out agents/cycleclone/simulated/seed-0 --seed 0 --expert simulated \
        --rounds 12 [--memory] [--brake]
    python -m training.evaluate --policy cycleclone:agents/cycleclone/simulated/seed-0/model.pt --episodes 50 \
        --seed 7000 --horizon 200 --out results/eval/cycleclone.json

Action chunking of the reference (:mod:`training.chunking`) fails because its segments jump with the state.
Its decision points lie on the base's alignment tolerance (1e-6 rad), where the smallest change of the base
turns a cycle into an alignment. With the base aligned, the paper's design (eqs. 7 and 9 in closed form,
:data:`controllers.paper_case.PAPER_CONFIG`) plans only two kinds of segment, and the reference's model
planner without four-segment cycles and speed shaping only three (:func:`expert_config`):

* a **coast**: ``u = 0`` for ``n`` steps;
* one **Fig. 2 cycle**: the eight segments ``+ - - + - + + -`` of ``m`` steps each, amplitude ``A``;
* a **push** of the base (the model planner's only): ``k`` steps of ``+A`` then ``k`` of ``-A``.

So this policy (:class:`CycleClonePolicy`, ``--policy cycleclone:PATH``) splits the work:

* It aligns the base itself whenever ``|e1|`` or ``|dq1|`` exceeds that tolerance. It uses the fewest-steps
  exact input of the double integrator ``ddq1 = u`` (:func:`controllers.alignment.bang_bang_alignment`): a
  fixed primitive like the hold of :mod:`training.plan_track`, not learned.
* Otherwise it asks the network for the segment. The network is an MLP on :func:`training.chunking.features`
  (17 numbers) and outputs the kind's logits, ``log n``, the length ``m`` or ``k``, ``log A`` and the sign.
* The segment is built exactly from them, so whatever the network's error, the base ends at rest (where it
  was, after a cycle) and only the elbow's change is off.

No solver, model or expert at run time. The expert (:class:`CycleExpert`) plans from the state with a fresh
memory and the same alignment, and labels every decision point where the base is aligned. Training is
DAgger:

* the expert flies ``episodes`` episodes;
* then, for ``rounds`` rounds, the network flies ``round_episodes`` and the expert labels the decision points
  it reached;
* the network is fitted again on all labels so far.

The clone can be no better than its expert. A memoryless planner repeats an approach that overshot exactly,
since its state is the same; with ``--memory`` the policy keeps :class:`GoalCrossings` (a fixed rule that
counts them) and the network and the expert see its value.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.paper_case import PAPER_CONFIG
from controllers.three_phase import ControllerConfig, ThreePhaseController
from controllers.three_phase.transition import EpisodeMemory
from training.chunking import features
from training.elbow_brake import alignment, brake_push, push
from training.plan_net import DT, K_DEFAULT, U_MAX, _draw, load_run, mlp
from training.segments import (
    Labels,
    SegmentPolicy,
    SegmentRunConfig,
    add_run_arguments,
    check_run_arguments,
    dagger,
    minibatch_fit,
    run_config,
    save_run,
)
from underactuated_env.dynamics import wrap_angle

FloatArray = NDArray[np.float64]

__all__ = [
    "CROSS_RANGE",
    "CROSS_SPEED",
    "EXPERTS",
    "KINDS",
    "LINE_BAND",
    "SIMULATED_T2",
    "CycleCloneConfig",
    "CycleClonePolicy",
    "CycleExpert",
    "CyclePlanner",
    "GoalCrossings",
    "aligned",
    "draw",
    "expert_config",
    "expert_policy",
    "inputs",
    "load",
    "main",
    "parse_segment",
    "push",
    "train",
]

FIG2_SIGNS = np.array([1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0])
"""Signs of the eight equal segments of a Fig. 2 cycle (:data:`controllers.nilpotent.EIGHT_SEGMENT_SIGNS`)."""
MAX_COAST = 160
"""Longest coast [steps] (the paper design's 4 s ``max_coast``); longer ones are cut and planned again."""
MAX_M = 20
"""Longest cycle segment [steps] (a cycle of 8 m steps fits in ``MAX_COAST``)."""


EXPERTS = ("paper", "simulated", "model")
"""The experts a run can clone (:func:`expert_config`)."""
SIMULATED_T2 = (2.0, 2.0)
"""``(T2_min, T2_max)`` [s] of the ``simulated`` expert: a constant 2 s (the paper's is 1 s, the reference's
0.4 to 2 s). Constant, so that every cycle has segments of the same length (10 steps)."""


def expert_config(expert: str = "paper") -> ControllerConfig:
    """The expert's tuning, with the exact bang-bang alignment that the policy itself uses.

    * ``paper``: the paper's design (:data:`~controllers.paper_case.PAPER_CONFIG`).
    * ``simulated``: the paper's design with each cycle's amplitude met on the true reduced model instead of
      eq. (9) (``planner="model"``) and contraction cycles of 2 s (:data:`SIMULATED_T2`) instead of 1 s.
      Eq. (9) reads the elbow's angle at the cycle's start; next to a singular line, the elbow moving during
      the cycle changes ``sin 2 q2`` enough that the true change of ``dq2`` differs from eq. (9) in size and
      can even have the other sign. A longer cycle brakes more (as T2^3) where braking is weak.
    * ``model``: the reference's model planner without the segments this policy cannot name (four-segment
      cycles, the transition's speed shaping).

    With the base aligned, each plans only coasts, Fig. 2 cycles and pushes (only ``paper`` no pushes).

    Raises:
        ValueError: an unknown expert.
    """
    if expert == "paper":
        return dataclasses.replace(PAPER_CONFIG, alignment="bang_bang")
    if expert == "simulated":
        low, high = SIMULATED_T2
        return dataclasses.replace(PAPER_CONFIG, alignment="bang_bang", planner="model", T2_min=low, T2_max=high)
    if expert == "model":
        return ControllerConfig(use_four_segment=False, shape_speed=False)
    raise ValueError(f"expert must be one of {EXPERTS}, got {expert!r}")


def aligned(x: FloatArray) -> NDArray[np.bool_]:
    """Rows of ``x (B, 4)`` (goal frame) with ``|e1|`` and ``|dq1|`` below the paper design's alignment tolerance."""
    tol = PAPER_CONFIG.align_tolerance
    return (np.abs(wrap_angle(x[:, 0])) < tol) & (np.abs(x[:, 2]) < tol)


def _alignment(row: FloatArray) -> NDArray[np.float32]:
    return alignment(row, U_MAX, DT)


def cycle(m: int, amplitude: float, sign: float) -> NDArray[np.float32]:
    """A Fig. 2 cycle of ``m`` steps a segment, ``8 m`` actions of magnitude ``amplitude``, first segment ``sign``."""
    return np.repeat(FIG2_SIGNS * (sign * amplitude), m).astype(np.float32)


KINDS = ("coast", "cycle", "push")
"""The segments the network names, by index (:func:`parse_segment`)."""


def parse_segment(seg: NDArray[np.float32]) -> tuple[float, float, float, float] | None:
    """``(kind, length [steps], amplitude, sign)`` of a segment, or None for one of no kind in :data:`KINDS`.

    The length is ``n`` of a coast, ``m`` of a cycle (steps a segment) and ``k`` of a push (steps a half).
    """
    if not np.any(seg):
        return 0.0, float(max(len(seg), 1)), 0.0, 1.0
    a = float(seg[0])
    amp, sign = abs(a), math.copysign(1.0, a)
    for kind, build, parts in ((1.0, cycle, 8), (2.0, push, 2)):
        if len(seg) % parts == 0 and np.array_equal(build(len(seg) // parts, amp, sign), seg):
            return kind, float(len(seg) // parts), amp, sign
    return None


CROSS_SPEED = 0.05
"""A decision point counts for :class:`GoalCrossings` only with ``|dq2|`` below this [rad/s] ..."""
CROSS_RANGE = 0.5
"""... and the elbow within this of its goal [rad] (an approach, not a transit past the goal)."""


class GoalCrossings:
    """The memory of a ``--memory`` run, a fixed rule, not learned: per row, how often the elbow has been found on
    the other side of its goal at a decision point with the base aligned, slower than :data:`CROSS_SPEED` and
    within :data:`CROSS_RANGE` of it (the approaches that overshot). Its value is ``backoff ** count``, the scale
    of the next approach's entry speed, as the reference's memory shrinks it after every overshoot.
    """

    def __init__(self, backoff: float) -> None:
        self.backoff = backoff
        self.count = np.zeros(0, dtype=np.int64)
        self.side = np.zeros(0)

    def reset(self, n: int, rows: NDArray[np.int64] | None = None) -> None:
        """Forget every row (``rows`` None, ``n`` rows) or only ``rows``."""
        if rows is None or len(self.count) != n:
            self.count, self.side = np.zeros(n, dtype=np.int64), np.zeros(n)
        else:
            self.count[rows], self.side[rows] = 0, 0.0

    def observe(self, x: FloatArray, goal2: FloatArray, rows: NDArray[np.int64]) -> FloatArray:
        """Count the crossings seen at decision points ``x (R, 4)`` of ``rows``: their values ``(R,)``."""
        e2 = wrap_angle(x[:, 1] - goal2)
        near = aligned(x) & (np.abs(x[:, 3]) < CROSS_SPEED) & (np.abs(e2) < CROSS_RANGE) & (e2 != 0.0)
        r, side = rows[near], np.sign(e2[near])
        flipped = (self.side[r] != 0.0) & (self.side[r] != side)
        self.count[r[flipped]] += 1
        self.side[r] = side
        return np.asarray(self.backoff ** self.count[rows].astype(np.float64))


class CycleExpert:
    """The expert (:func:`expert_config`) planning from a fresh memory, or the fixed alignment where the base is off.

    Called on states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``: one segment (actions) per row.

    With ``memory`` it keeps :class:`GoalCrossings` and plans from states ``(B, 5)``: the last column is the
    entry-speed scale its approach gets (``EpisodeMemory.entry_scale``), and backoffs keep the entry speed
    above the region's crawl (``entry_floor``, which a scale of 1 never reaches). With ``brake`` an elbow faster
    than :data:`training.elbow_brake.BRAKE_SPEED` is first braked by a push (:func:`training.elbow_brake.brake_push`).
    """

    def __init__(self, expert: str = "paper", memory: bool = False, brake: bool = False) -> None:
        config = expert_config(expert)
        if memory:
            config = dataclasses.replace(config, entry_floor=True)
        self.controller = ThreePhaseController(K_DEFAULT, DT, U_MAX, config)
        self.memory = GoalCrossings(config.entry_backoff) if memory else None
        self.brake = brake

    def __call__(self, x: FloatArray, goal2: FloatArray) -> list[NDArray[np.float32]]:
        out = []
        for row, g, ok in zip(x, goal2, aligned(x), strict=True):
            if not ok:
                out.append(_alignment(row))
                continue
            braking = brake_push(row[:4], K_DEFAULT, DT, U_MAX, MAX_M) if self.brake else None
            if braking is not None:
                out.append(braking[0])
                continue
            memory = EpisodeMemory(entry_scale=float(row[4]) if self.memory is not None else 1.0)
            _, _, inputs = self.controller.steering.plan(row[:4].copy(), np.array([0.0, g]), memory)
            out.append(np.clip(inputs[:MAX_COAST] / U_MAX, -1.0, 1.0).astype(np.float32))
        return out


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
        out = [np.zeros(0, np.float32) if on else _alignment(row) for row, on in zip(x, ok, strict=True)]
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
    """SB3-style ``predict`` on env observations: a :class:`~training.segments.SegmentPolicy` of a
    :class:`CyclePlanner`."""

    def __init__(self, net: Any, memory: GoalCrossings | None = None) -> None:
        self.net = net
        super().__init__(CyclePlanner(net, memory))


@dataclass(frozen=True)
class CycleCloneConfig(SegmentRunConfig):
    """A training run (``config.yaml``): :class:`~training.segments.SegmentRunConfig` and the expert."""

    expert: str = "paper"
    """Which expert is cloned (:data:`EXPERTS`)."""
    memory: bool = False
    """The policy keeps :class:`GoalCrossings` (a fixed rule) and the network sees its value; the expert labels
    with it. Without memory a planner repeats an approach that overshot exactly (its state is the same)."""
    brake: bool = False
    """The expert brakes an elbow too fast for its cycles with a push of the base (:mod:`training.elbow_brake`)."""
    line_fraction: float = 0.0
    """Share of the random-goal episodes whose elbow goal is drawn within :data:`LINE_BAND` of a singular line
    ``q2 = k pi/2``, where the experts' decisions are hardest to clone (0: the suites' draw)."""


LINE_BAND = 0.15
"""Half-width [rad] of the band around the singular lines that ``line_fraction`` draws goals from."""


def draw(rng: np.random.Generator, n: int, cfg: CycleCloneConfig) -> tuple[FloatArray, FloatArray]:
    """Starts in the goal's frame ``(n, 4)`` and elbow goals ``(n,)`` [rad] for a run: the suites' draw
    (:func:`training.plan_net._draw`), with ``cfg.line_fraction`` of the random goals moved next to a singular
    line (the same draw as the suites' when it is 0)."""
    x, g2 = _draw(rng, n, cfg.near_fraction)
    if cfg.line_fraction > 0.0:
        at_rest = (x[:, 2] == 0.0) & (x[:, 3] == 0.0)  # the near goals: keep them
        moved = (rng.random(n) < cfg.line_fraction) & ~at_rest
        lines = rng.integers(-2, 2, n) * (0.5 * math.pi) + rng.uniform(-LINE_BAND, LINE_BAND, n)
        g2 = np.where(moved, wrap_angle(lines), g2)
    return x, g2


def labels(
    x: FloatArray, goal2: FloatArray, segments: list[NDArray[np.float32]]
) -> tuple[NDArray[np.int64], FloatArray]:
    """The decision points with the base aligned and a label of a kind in :data:`KINDS`: ``(rows (M,), targets (M, 4))``
    as :func:`parse_segment` gives them."""
    rows, targets = [], []
    for i, (ok, seg) in enumerate(zip(aligned(x), segments, strict=True)):
        parsed = parse_segment(seg) if ok else None
        if parsed is not None:
            rows.append(i)
            targets.append(parsed)
    return np.array(rows, dtype=np.int64), np.array(targets, dtype=np.float64).reshape(-1, 4)


def _network(cfg: CycleCloneConfig) -> Any:
    return mlp(17 + int(cfg.memory), cfg.net, len(KINDS) + 4)


def _memory(cfg: CycleCloneConfig) -> GoalCrossings | None:
    return GoalCrossings(expert_config(cfg.expert).entry_backoff) if cfg.memory else None


def inputs(x: FloatArray, goal2: FloatArray, memory: bool) -> FloatArray:
    """The network's inputs: :func:`training.chunking.features` of ``x[:, :4]``, and with ``memory`` the memory's
    value (``x[:, 4]``) beside them: ``(B, 17)`` or ``(B, 18)``."""
    feats = features(x[:, :4], goal2)
    return np.column_stack([feats, x[:, 4]]) if memory else feats


def fit(
    net: Any, x: FloatArray, goal2: FloatArray, targets: FloatArray, cfg: CycleCloneConfig, epochs: int, seed: int
) -> float:
    """Fit ``net`` to the labels ``targets (M, 4)`` of states ``x (M, 4)`` and goals ``(M,)``: the last epoch's
    mean loss."""
    import torch
    from torch.nn.functional import binary_cross_entropy_with_logits as bce
    from torch.nn.functional import cross_entropy

    heads = CyclePlanner(net).heads
    feats = torch.as_tensor(inputs(x, goal2, cfg.memory), dtype=torch.float32)
    kind, length, amp, sign = (torch.as_tensor(targets[:, k], dtype=torch.float32) for k in range(4))
    log_amp = torch.log(amp.clamp(min=1e-12))

    def batch_loss(i: Any) -> Any:
        logits, log_n, m, la, sg = heads(feats[i])
        moving = (kind[i] > 0).float()  # a cycle or a push: its length, amplitude and sign are fitted
        coast = ((log_n - torch.log(length[i])) ** 2 * (1.0 - moving)).sum() / (1.0 - moving).sum().clamp(min=1.0)
        per_move = (m - length[i]) ** 2 + (la - log_amp[i]) ** 2 + bce(sg, (sign[i] > 0).float(), reduction="none")
        return cross_entropy(logits, kind[i].long()) + coast + (per_move * moving).sum() / moving.sum().clamp(min=1.0)

    return minibatch_fit(net.parameters(), len(feats), batch_loss, cfg.learning_rate, cfg.batch_size, epochs, seed)


def train(
    cfg: CycleCloneConfig,
    log: Callable[[str], None] | None = print,
    after_round: Callable[[Any, list[dict[str, float]]], None] | None = None,
) -> tuple[Any, list[dict[str, float]]]:
    """The expert's episodes, a first fit, then ``cfg.rounds`` rounds of DAgger (:func:`~training.segments.dagger`):
    ``(network, history)``. ``after_round(network, history)`` is called after every fit (``main`` saves the run there).
    """
    import torch

    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    net = _network(cfg)

    def label(x: FloatArray, goal2: FloatArray, segments: list[NDArray[np.float32]]) -> Labels:
        rows, targets = labels(x, goal2, segments)
        return x[rows], goal2[rows], targets

    history = dagger(
        CycleExpert(cfg.expert, cfg.memory, cfg.brake),
        lambda: CyclePlanner(net, _memory(cfg)),
        label,
        lambda data, epochs, seed: fit(net, *data, cfg, epochs, seed),
        lambda n: draw(rng, n, cfg),
        cfg,
        log,
        None if after_round is None else lambda history: after_round(net, history),
    )
    return net, history


def expert_policy(expert: str, env: Any) -> SegmentPolicy:
    """The expert ``expert`` as a policy (``--policy cycleexpert:NAME``; ``NAME+memory`` with :class:`GoalCrossings`,
    ``NAME+brake`` braking a fast elbow first, or both): it plans from the state (and that memory), with the fixed
    alignment, as it labels the clone's states. This is the clone's ceiling.

    Raises:
        ValueError: an unknown expert or option, or an env other than the arm the clones are trained for.
    """
    base = env.unwrapped
    if (base.K, base.dt, base.u_max) != (K_DEFAULT, DT, U_MAX):
        raise ValueError(
            f"the cycle experts plan for K={K_DEFAULT}, dt={DT}, u_max={U_MAX}; the env has {base.K}, {base.dt}, "
            f"{base.u_max}"
        )
    name, *options = expert.split("+")
    if name not in EXPERTS or not set(options) <= {"brake", "memory"} or len(set(options)) < len(options):
        raise ValueError(f"expert must be one of {EXPERTS} with options +brake, +memory, got {expert!r}")
    return SegmentPolicy(CycleExpert(name, "memory" in options, "brake" in options))


def load(path: Path, env: Any) -> CycleClonePolicy:
    """The cycle clone saved in ``path`` for ``env``'s arm (refused: see :func:`~training.plan_net.load_run`)."""

    def build(run: dict[str, Any]) -> tuple[CycleCloneConfig, Any]:
        cfg = CycleCloneConfig(**run)
        return cfg, _network(cfg)

    cfg, net = load_run(path, env, "cycle clone", build)
    return CycleClonePolicy(net, _memory(cfg))


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.cycle_clone", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_run_arguments(parser, CycleCloneConfig)
    parser.add_argument("--expert", choices=EXPERTS, default=CycleCloneConfig.expert, help="the expert cloned")
    parser.add_argument("--memory", action="store_true", help="keep the goal crossings (GoalCrossings)")
    parser.add_argument("--brake", action="store_true", help="the expert brakes a fast elbow with a push first")
    parser.add_argument(
        "--line-fraction",
        type=float,
        default=CycleCloneConfig.line_fraction,
        help=f"share of random goals drawn within {LINE_BAND} rad of a singular line",
    )
    args = parser.parse_args(argv)
    try:
        check_run_arguments(args)
        if not 0.0 <= args.line_fraction <= 1.0:
            raise ValueError(f"--line-fraction must be in [0, 1], got {args.line_fraction}")
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    import torch

    torch.set_num_threads(args.threads)
    extra = {"expert": args.expert, "memory": args.memory, "brake": args.brake, "line_fraction": args.line_fraction}
    cfg = run_config(CycleCloneConfig, args, **extra)
    command = "python -m training.cycle_clone " + shlex.join(sys.argv[1:] if argv is None else list(argv))
    t0 = time.perf_counter()
    train(cfg, after_round=lambda net, history: save_run(args.out, net, cfg, command, history, t0))
    print(f"wrote {args.out / 'model.pt'} and config.yaml")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
