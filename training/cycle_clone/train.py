"""Cloning a cycle-based expert segment by segment: a fixed alignment, and a network that names each coast,
cycle or push (``python -m training.cycle_clone``).

    python -m training.cycle_clone --out agents/cycleclone/simulated/seed-0 --seed 0 --expert simulated \
        --rounds 12 [--memory] [--brake]
    python -m training.harness.evaluate --policy cycleclone:agents/cycleclone/simulated/seed-0/model.pt --episodes 50 \
        --seed 7000 --horizon 200 --out runs/cycleclone.json

Cloning the reference's whole open-loop segments fails because they jump with the state (the research log).
Its decision points lie on the base's alignment tolerance (1e-6 rad), where the smallest change of the base
turns a cycle into an alignment. With the base aligned, the paper's design (eqs. 7 and 9 in closed form,
:data:`controllers.three_phase.PAPER_CONFIG`) plans only two kinds of segment, and the reference's model
planner without four-segment cycles and speed shaping only three (:func:`expert_config`):

* a **coast**: ``u = 0`` for ``n`` steps;
* one **Fig. 2 cycle**: the eight segments ``+ - - + - + + -`` of ``m`` steps each, amplitude ``A``;
* a **push** of the base (the model planner's only): ``k`` steps of ``+A`` then ``k`` of ``-A``.

So this policy (:class:`~training.cycle_clone.policy.CycleClonePolicy`, ``--policy cycleclone:PATH``) splits
the work:

* It aligns the base itself whenever ``|e1|`` or ``|dq1|`` exceeds that tolerance. It uses the fewest-steps
  exact input of the double integrator ``ddq1 = u`` (:func:`controllers.alignment.bang_bang_alignment`): a
  fixed primitive, not learned.
* Otherwise it asks the network for the segment. The network is an MLP on
  :func:`training.cycle_clone.network.features` (17 numbers) and outputs the kind's logits, ``log n``, the
  length ``m`` or ``k``, ``log A`` and the sign.
* The segment is built exactly from them, so whatever the network's error, the base ends at rest (where it
  was, after a cycle) and only the elbow's change is off.

No solver, model or expert at run time. The expert (:class:`~training.cycle_clone.expert.CycleExpert`) plans
from the state with a fresh memory and the same alignment, and labels every decision point where the base is
aligned. Training is DAgger:

* the expert flies ``episodes`` episodes;
* then, for ``rounds`` rounds, the network flies ``round_episodes`` and the expert labels the decision points
  it reached;
* the network is fitted again on all labels so far.

The clone can be no better than its expert. A memoryless planner repeats an approach that overshot exactly,
since its state is the same; with ``--memory`` the policy keeps
:class:`~training.cycle_clone.expert.GoalCrossings` (a fixed rule that
counts them) and the network and the expert see its value.
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from training.common import progress
from training.cycle_clone.expert import EXPERTS, CycleExpert, aligned, parse_segment
from training.cycle_clone.policy import LINE_BAND, CycleCloneConfig, CyclePlanner, inputs, memory_for, network_for
from training.cycle_clone.segments import (
    Labels,
    add_run_arguments,
    check_run_arguments,
    dagger,
    minibatch_fit,
    run_config,
    save_run,
)
from training.harness.suites import draw_problems
from underactuated_env.dynamics import wrap_angle

FloatArray = NDArray[np.float64]

__all__ = ["draw", "fit", "labels", "main", "train"]


def draw(rng: np.random.Generator, n: int, cfg: CycleCloneConfig) -> tuple[FloatArray, FloatArray]:
    """Starts in the goal's frame ``(n, 4)`` and elbow goals ``(n,)`` [rad] for a run: the suites' draw
    (:func:`training.harness.suites.draw_problems`), with ``cfg.line_fraction`` of the random goals moved next to
    a singular line (the same draw as the suites' when it is 0)."""
    x, g2 = draw_problems(rng, n, cfg.near_fraction)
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
    """The expert's episodes, a first fit, then ``cfg.rounds`` rounds of DAgger
    (:func:`~training.cycle_clone.segments.dagger`): ``(network, history)``. ``after_round(network, history)``
    is called after every fit (``main`` saves the run there).
    """
    import torch

    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    net = network_for(cfg)

    def label(x: FloatArray, goal2: FloatArray, segments: list[NDArray[np.float32]]) -> Labels:
        rows, targets = labels(x, goal2, segments)
        return x[rows], goal2[rows], targets

    history = dagger(
        CycleExpert(cfg.expert, cfg.memory, cfg.brake),
        lambda: CyclePlanner(net, memory_for(cfg)),
        label,
        lambda data, epochs, seed: fit(net, *data, cfg, epochs, seed),
        lambda n: draw(rng, n, cfg),
        cfg,
        log,
        None if after_round is None else lambda history: after_round(net, history),
    )
    return net, history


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
    with progress.bar("DAgger", cfg.rounds + 1, not args.no_progress_bar, unit="fit") as advance:

        def after_round(net: Any, history: list[dict[str, float]]) -> None:
            save_run(args.out, net, cfg, command, history, t0)
            advance(1, 0)

        train(cfg, after_round=after_round)
    print(f"wrote {args.out / 'model.pt'} and config.yaml")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
