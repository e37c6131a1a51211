"""Action chunking: a network that names the reference's next open-loop segment from the state.

    python -m training.chunking --out agents/chunk/seed-0 --seed 0 [--episodes 1500] [--rounds 3] [--threads 2]
    python -m training.evaluate --policy chunk:agents/chunk/seed-0/model.pt --episodes 50 --seed 7000 --horizon 200 \
        --out results/eval/chunk.json
    python -m training.chunking --out unused --consistency 600 --episodes 400 --horizon 100 --expert-noise 0

The reference plans one open-loop segment at every decision point and plays it out. Its memory between
segments (:class:`~controllers.three_phase.transition.EpisodeMemory`) can be wiped at every decision
point (:class:`SegmentExpert`) and it still settles, so **its next segment is a function of the state
where the segment starts**, though its next action is not a function of the current state. That is what
a chunking policy needs (:class:`ChunkPolicy`): at a decision point the network names the whole segment,
the policy plays it out and asks again when it has run out; no expert, solver or model at run time, only
the network (``model.pt``, with ``config.yaml`` beside it).

The reference's segments are piecewise constant (coasts, bang-bang alignments, the eight-segment cycles of
Fig. 2), so the network names a segment as up to ``RUNS`` runs of equal actions: their durations [steps,
fractional] and their values over the segment's amplitude (its largest ``|action|``), that amplitude by
regression on its logarithm (an error relative at every scale: near the goal the cycles are small), and
whether the segment is a hold (all zeros) by a logit.

Training is DAgger on segments: the expert flies ``--episodes`` episodes (round 0), then in each of
``--rounds`` rounds the network flies ``--round-episodes`` and the expert labels every decision point it
reached with the segment it would plan from there; the network is fitted again on all labels so far.
``--expert-noise`` gives the expert the tolerances of its noise settings for that actuator-noise level
(:func:`controllers.three_phase.policy.noise_settings`; 0: the exact end game).

``--consistency STATES`` measures why this does not work (the docs' time-varying feedback page has the
figures): the segment is a function of the state, but not one a network can fit, since a change of the
state by 0.1% of its own scale already changes the segment beyond 10% at most decision points
(:func:`consistency`).
"""

from __future__ import annotations

import argparse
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

from controllers.three_phase import ControllerConfig, ThreePhaseController
from controllers.three_phase.policy import noise_settings
from controllers.three_phase.transition import EpisodeMemory
from training.plan_net import DT, K_DEFAULT, U_MAX, _draw, load_run, mlp
from training.plan_net import features as plan_features
from training.segments import (
    Planner,
    SegmentPolicy,
    SegmentRunConfig,
    add_run_arguments,
    check_run_arguments,
    dagger,
    fly,
    minibatch_fit,
    run_config,
    save_run,
)
from underactuated_env.dynamics import wrap_angle

FloatArray = NDArray[np.float64]

__all__ = ["ChunkConfig", "ChunkPolicy", "features", "load", "main", "train"]

_FLOOR = 1e-7
"""Amplitude [action units] below which a segment counts as all zeros (a hold)."""
RUNS = 8
"""Runs of equal actions the network names per segment (the reference's segments have at most 8)."""


@dataclass(frozen=True)
class ChunkConfig(SegmentRunConfig):
    """A training run (``config.yaml``): :class:`~training.segments.SegmentRunConfig` with these defaults."""

    rounds: int = 3
    epochs: int = 60
    net: tuple[int, ...] = (512, 512, 512)
    batch_size: int = 1024
    max_len: int = 160
    """Longest segment [steps]; longer expert segments are cut (the policy then plans again earlier)."""
    expert_noise: float = 0.0
    """Actuator-noise level [rad/s^2] whose tolerances the expert uses (see the module docstring)."""


def homogeneous_norm(state: FloatArray, goal2: FloatArray) -> FloatArray:
    """``rho = sqrt(e1^2 + dq1^2 + |e2| + |dq2|)`` ``(B,)`` of states in the goal's frame ``(B, 4)``: the norm of
    degree 1 under the dilation that leaves the nilpotent approximation unchanged (base by ``lambda``, elbow
    by ``lambda^2``)."""
    e2 = wrap_angle(state[:, 1] - goal2)
    return np.sqrt(wrap_angle(state[:, 0]) ** 2 + state[:, 2] ** 2 + np.abs(e2) + np.abs(state[:, 3]))


def features(state: FloatArray, goal2: FloatArray) -> FloatArray:
    """Network input ``(B, 17)`` from states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``.

    :func:`training.plan_net.features` (12) and the state under the dilation that leaves the nilpotent
    approximation unchanged: with ``rho`` of :func:`homogeneous_norm`, the values
    ``e1 / rho, dq1 / rho, e2 / rho^2, dq2 / rho^2`` and ``log10 rho`` [rad, rad/s].
    """
    e1, e2 = wrap_angle(state[:, 0]), wrap_angle(state[:, 1] - goal2)
    w, v = state[:, 2], state[:, 3]
    rho = np.maximum(homogeneous_norm(state, goal2), 1e-9)
    extra = np.stack([e1 / rho, w / rho, e2 / rho**2, v / rho**2, np.log10(rho)], -1)
    return np.concatenate([plan_features(state, goal2), extra], -1)


def _network(cfg: ChunkConfig) -> Any:
    return mlp(17, cfg.net, 2 * RUNS + 2)  # hold logit, log amplitude, run durations, run values


def _heads(net: Any, x: Any) -> tuple[Any, Any, Any, Any]:
    """``(hold logit (B,), log amplitude (B,), run durations (B, RUNS) [steps], run values (B, RUNS))``."""
    import torch

    out = net(x)
    return out[:, 0], out[:, 1], 10.0 * torch.nn.functional.softplus(out[:, 2 : 2 + RUNS]), out[:, 2 + RUNS :]


def expand(durations: FloatArray, values: FloatArray, max_len: int) -> NDArray[np.float32]:
    """The actions of runs ``durations (R,)`` [steps, fractional] of ``values (R,)``, at most ``max_len`` steps.

    A step that a run boundary cuts gets the mean of the runs' values over it (the same integral, so the
    same change of dq1, as switching inside the step), and the last step is kept when more than half of it
    is covered; at least one step.
    """
    edges = np.concatenate([[0.0], np.cumsum(np.maximum(durations, 0.0))])
    n = int(np.clip(round(edges[-1]), 1, max_len))
    lo = np.arange(n, dtype=np.float64)
    overlap = np.clip(np.minimum(edges[1:], lo[:, None] + 1.0) - np.maximum(edges[:-1], lo[:, None]), 0.0, 1.0)
    return np.clip(overlap @ values, -1.0, 1.0).astype(np.float32)


def predict_segments(net: Any, state: FloatArray, goal2: FloatArray, max_len: int) -> list[NDArray[np.float32]]:
    """The network's segments (actions in [-1, 1], one array per row) from ``state (B, 4)``, ``goal2 (B,)``."""
    import torch

    with torch.no_grad():
        hold, log_amp, dur, val = _heads(net, torch.as_tensor(features(state, goal2), dtype=torch.float32))
    amp = np.minimum(np.exp(log_amp.numpy().astype(np.float64)), 1.0)
    amp[hold.numpy() > 0.0] = 0.0
    values = amp[:, None] * val.numpy().astype(np.float64)
    return [expand(d, v, max_len) for d, v in zip(dur.numpy().astype(np.float64), values, strict=True)]


class SegmentExpert:
    """The reference's segment from a state with a fresh memory: the label of a decision point."""

    def __init__(self, cfg: ChunkConfig) -> None:
        settings: dict[str, Any] = dict(noise_settings(cfg.expert_noise, 0.0, DT))
        config = ControllerConfig(**settings)
        self.controller = ThreePhaseController(K_DEFAULT, DT, U_MAX, config)
        self.max_len = cfg.max_len
        self.phases: list[str] = []
        """The phase of each segment of the last call (``alignment``, ``transition``, ``contraction``, ``hold``)."""

    def __call__(self, state: FloatArray, goal2: FloatArray) -> list[NDArray[np.float32]]:
        """Segments (actions, one array per row) from ``state (B, 4)`` in the goal's frame and ``goal2 (B,)``."""
        out, self.phases = [], []
        for x, g in zip(state, goal2, strict=True):
            phase, _, inputs = self.controller.steering.plan(x.copy(), np.array([0.0, g]), EpisodeMemory())
            out.append(np.clip(inputs[: self.max_len] / U_MAX, -1.0, 1.0).astype(np.float32))
            self.phases.append(phase)
        return out


def consistency(
    expert: Planner,
    state: FloatArray,
    goal2: FloatArray,
    scales: Sequence[float],
    seed: int = 0,
    base: list[NDArray[np.float32]] | None = None,
) -> dict[float, NDArray[np.bool_]]:
    """Where the expert's segment survives a small change of the state: ``{scale: kept (M,)}``.

    Each state ``(M, 4)`` in the goal's frame is moved by ``scale`` times a standard normal draw in the
    homogeneous scale of the state (:func:`homogeneous_norm` on the base's error and speed, its square on
    the elbow's) and labelled again; a state keeps its segment if the new one has the same length and lies
    within 10% of the old one's amplitude at every step. ``base``: the expert's segments of the states, if
    already made. A learner's segment is always off by some
    such amount: where the share is small, the label is not a function it can fit.
    """
    rng = np.random.default_rng(seed)
    base = expert(state, goal2) if base is None else base
    rho = homogeneous_norm(state, goal2)
    spread = np.stack([rho, rho**2, rho, rho**2], -1)
    out = {}
    for scale in scales:
        moved = expert(state + scale * spread * rng.standard_normal(state.shape), goal2)
        same = [
            len(a) == len(b)
            and float(np.abs(a - b).max(initial=0.0)) <= 0.1 * max(float(np.abs(b).max(initial=0.0)), 1e-9)
            for a, b in zip(moved, base, strict=True)
        ]
        out[float(scale)] = np.array(same, dtype=bool)
    return out


def runs_of(segment: NDArray[np.float32]) -> tuple[FloatArray, FloatArray]:
    """The segment as runs of equal actions: ``(durations (r,) [steps], values (r,))``."""
    if len(segment) == 0:
        return np.ones(1), np.zeros(1)
    cuts = np.flatnonzero(segment[1:] != segment[:-1]) + 1
    bounds = np.concatenate([[0], cuts, [len(segment)]])
    return np.diff(bounds).astype(np.float64), segment[bounds[:-1]].astype(np.float64)


def _targets(segments: list[NDArray[np.float32]]) -> tuple[FloatArray, ...]:
    """Log amplitudes ``(M,)`` (the floor's for a hold), run durations and values over the amplitude
    ``(M, RUNS)`` (zero-length runs after the last) and which runs exist ``(M, RUNS)``."""
    m = len(segments)
    amp, dur, val, mask = np.full(m, _FLOOR), np.zeros((m, RUNS)), np.zeros((m, RUNS)), np.zeros((m, RUNS))
    for j, s in enumerate(segments):
        d, v = runs_of(s)
        if len(d) > RUNS:  # more runs than the network names: the segment is cut after the last it can
            d, v = d[:RUNS], v[:RUNS]
        a = float(np.max(np.abs(v)))
        dur[j, : len(d)] = d
        mask[j, : len(d)] = 1.0
        if a > _FLOOR:
            amp[j] = a
            val[j, : len(d)] = v / a
    return np.log(amp), dur, val, mask


def _fit(
    net: Any, x: FloatArray, g: FloatArray, segs: list[NDArray[np.float32]], cfg: ChunkConfig, epochs: int, seed: int
) -> float:
    """Fit ``net`` to the segments of the states ``x (M, 4)``, goals ``g (M,)``: the last epoch's mean loss."""
    import torch

    log_amp, dur, val, mask = (torch.as_tensor(a, dtype=torch.float32) for a in _targets(segs))
    feats = torch.as_tensor(features(x, g), dtype=torch.float32)
    moving = (log_amp > math.log(_FLOOR) + 1e-3).float()  # not a hold: amplitude and values are fitted

    def batch_loss(i: Any) -> Any:
        hold, la, d, v = _heads(net, feats[i])
        # every decision point counts once: whether it holds, its runs' durations, amplitude and values
        mv = moving[i]
        loss = torch.nn.functional.binary_cross_entropy_with_logits(hold, 1.0 - mv)
        loss = loss + torch.nn.functional.smooth_l1_loss(d, dur[i]) * RUNS  # [steps], per segment
        per_run = (((v - val[i]) ** 2) * mask[i]).sum(-1) / mask[i].sum(-1)
        return loss + (((la - log_amp[i]) ** 2 + per_run) * mv).sum() / mv.sum().clamp(min=1.0)

    return minibatch_fit(net.parameters(), len(feats), batch_loss, cfg.learning_rate, cfg.batch_size, epochs, seed)


def train(
    cfg: ChunkConfig,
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
    history = dagger(
        SegmentExpert(cfg),
        lambda: lambda s, g: predict_segments(net, s, g, cfg.max_len),
        lambda x, g, segs: (x, g, segs),
        lambda data, epochs, seed: _fit(net, *data, cfg, epochs, seed),
        lambda n: _draw(rng, n, cfg.near_fraction),
        cfg,
        log,
        None if after_round is None else lambda history: after_round(net, history),
    )
    return net, history


class ChunkPolicy(SegmentPolicy):
    """SB3-style ``predict`` on env observations: the network's segment, played out, then the next
    (:class:`~training.segments.SegmentPolicy` over :func:`predict_segments`)."""

    def __init__(self, net: Any, max_len: int) -> None:
        self.net, self.max_len = net, max_len
        super().__init__(lambda x, goal2: predict_segments(net, x, goal2, max_len))


def load(path: Path, env: Any) -> ChunkPolicy:
    """The chunking policy saved in ``path`` for ``env``'s arm (refused: see :func:`~training.plan_net.load_run`)."""

    def build(run: dict[str, Any]) -> tuple[ChunkConfig, Any]:
        cfg = ChunkConfig(**run)
        return cfg, _network(cfg)

    cfg, net = load_run(path, env, "chunking", build)
    return ChunkPolicy(net, cfg.max_len)


def _print_consistency(states: int, episodes: int, horizon: float, seed: int, expert_noise: float) -> int:
    expert = SegmentExpert(ChunkConfig(out="", expert_noise=expert_noise))
    rng = np.random.default_rng(seed)
    x0, g0 = _draw(rng, episodes, ChunkConfig.near_fraction)
    xs, gs, _, share = fly(expert, x0, g0, round(horizon / DT))
    print(f"the expert, planning every segment with a fresh memory: {share:.1%} of {episodes} episodes end")
    print(f"within 0.05 of the goal at rest after {horizon:g} s (expert noise level {expert_noise})")
    rows = rng.choice(len(xs), size=min(states, len(xs)), replace=False)
    base = expert(xs[rows], gs[rows])
    phases = np.array(expert.phases)
    figures = consistency(expert, xs[rows], gs[rows], (1e-3, 1e-2, 1e-1), seed=seed, base=base)
    print(f"{len(rows)} of its decision points labelled again after a change of the state:")
    for scale, kept in figures.items():
        by_phase = ", ".join(f"{p} {kept[phases == p].mean():.0%} of {np.sum(phases == p)}" for p in np.unique(phases))
        print(f"  relative change {scale:g}: the same segment (within 10%) at {kept.mean():.1%} ({by_phase})")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m training.chunking", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_run_arguments(parser, ChunkConfig)
    parser.add_argument(
        "--expert-noise", type=float, default=ChunkConfig.expert_noise, help="the expert's tolerances [rad/s^2]"
    )
    parser.add_argument(
        "--consistency",
        type=int,
        default=0,
        metavar="STATES",
        help="instead of training: label STATES decision points of --episodes expert episodes again after "
        "relative changes of 1e-3, 1e-2 and 0.1 (consistency()) and print the shares; --out is not written",
    )
    args = parser.parse_args(argv)
    try:
        check_run_arguments(args)
        if not 0 <= args.consistency <= 10**6:
            raise ValueError(f"--consistency must be an int in [0, 1000000], got {args.consistency}")
        if not (math.isfinite(args.expert_noise) and 0.0 <= args.expert_noise <= 1.0):
            raise ValueError(f"--expert-noise must be in [0, 1] rad/s^2, got {args.expert_noise}")
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    import torch

    torch.set_num_threads(args.threads)
    if args.consistency:
        return _print_consistency(args.consistency, args.episodes, args.horizon, args.seed, args.expert_noise)
    cfg = run_config(ChunkConfig, args, expert_noise=args.expert_noise)
    t0 = time.perf_counter()
    command = "python -m training.chunking " + shlex.join(sys.argv[1:] if argv is None else list(argv))
    train(cfg, after_round=lambda net, history: save_run(args.out, net, cfg, command, history, t0))
    print(f"wrote {args.out / 'model.pt'} and config.yaml")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
