"""A learned planner with a memory: a network names a maneuver, a second network keeps it landing.

    python -m training.plan_track --out agents/plantrack/seed-0 --seed 0 [--rounds 4]
    python -m training.evaluate --policy plantrack:agents/plantrack/seed-0/model.pt --episodes 50 --seed 7000 \
        --horizon 200 --out results/eval/plantrack.json

:mod:`training.plan_net` names a new maneuver at every step and never finishes one. The bang-bang expert
(:class:`controllers.arc_expert.ArcExpert`) keeps its maneuver and re-fits the rest of it to the state
reached every step (:func:`controllers.arcs.polish`). :class:`PlanTrackPolicy` does the same with two
networks and no model at run time:

* the **planner** (a :mod:`training.plan_net` network, re-fitted on starts by :func:`fit_planner`) names
  a maneuver (a first sign and six arc durations) from the state, when no maneuver is under way;
* the **tracker** (an MLP) maps the state and the rest of the maneuver in memory to the corrected rest of
  it, and to a logit for giving it up (then the planner names another one);
* inside the expert's hold radius it holds the base with the same deadbeat on the actuated joint,
  :func:`controllers.alignment.hold_input`, a fixed linear law (not learned), and flies again, at most
  twice in a row, while the elbow keeps a momentum, as the expert does.

The tracker is trained by DAgger with the expert shadowing the learner: the learner flies its own
maneuvers and every visited state is labelled by re-fitting the learner's *own* remaining maneuver from
there (the expert's tracking step), so the labels are the nearest landing maneuvers and vary smoothly
with the state and the memory. The first round flies the expert's re-fits with the memory perturbed by
``--noise`` (relative), so the tracker sees maneuvers off their plan from the start.
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from controllers.arc_expert import ArcExpert, goal_frame
from controllers.arcs import ArcConfig, polish
from training.plan_net import DT, K_DEFAULT, U_MAX, _draw, _step, features, load_run, mlp, predict_plan
from underactuated_env.dynamics import wrap_angle
from underactuated_env.io import atomic_path, atomic_write_text

FloatArray = NDArray[np.float64]

__all__ = ["PlanTrackPolicy", "TrackConfig", "Tracker", "load", "main", "train"]

DURATION_SCALE = 0.05
"""The tracker's corrections are learned in units of 50 ms."""


@dataclass(frozen=True)
class TrackConfig:
    """A training run (``config.yaml``)."""

    out: str
    planner: str = "agents/plannet/seed-0/model.pt"
    """The :mod:`training.plan_net` model used as the planner (copied into the run's ``model.pt``)."""
    seed: int = 0
    rounds: int = 4
    episodes: int = 256
    """Episodes flown per round (the first by the expert's re-fits, the others by the learner)."""
    horizon: float = 10.0
    """Length of the training episodes [s]."""
    noise: float = 0.003
    """Relative perturbation of the remaining durations before the first round's labels."""
    polish_iterations: int = 8
    """Iterations of each label's re-fit (the expert's own tracking takes 4; a planner's fresh maneuver needs more)."""
    replan_error: float = 0.02
    """A re-fit that lands worse than this [rad, rad/s] is labelled as a maneuver to give up."""
    epochs: int = 40
    """Epochs of the first fit; each later round trains ``epochs // 2`` more on everything so far."""
    net: tuple[int, ...] = (256, 256, 256)
    learning_rate: float = 1e-3
    batch_size: int = 1024
    near_fraction: float = 0.25
    planner_states: int = 8000
    """Starts per round of the planner's re-fit (:func:`fit_planner`) before the tracker is trained."""
    planner_rounds: int = 3


def tracker_features(state: FloatArray, goal2: FloatArray, sign: FloatArray, durations: FloatArray) -> FloatArray:
    """Tracker input ``(B, 20)``: :func:`training.plan_net.features` ``(12)``, the sign, the remaining arc
    durations ``(6)`` [s] and their sum [s]."""
    return np.concatenate([features(state, goal2), sign[:, None], durations, durations.sum(-1, keepdims=True)], axis=-1)


class Tracker:
    """The tracker network and its use: corrected durations ``(B, arcs)`` and give-up flags ``(B,)``."""

    def __init__(self, net: Any, arcs: int) -> None:
        self.net, self.arcs = net, arcs

    @staticmethod
    def build(hidden: Sequence[int], arcs: int) -> Any:
        return mlp(14 + arcs, hidden, arcs + 1)

    def __call__(self, state: FloatArray, goal2: FloatArray, sign: FloatArray, d: FloatArray) -> tuple[FloatArray, ...]:
        import torch

        with torch.no_grad():
            out = self.net(torch.as_tensor(tracker_features(state, goal2, sign, d), dtype=torch.float32)).numpy()
        fixed = np.maximum(d + DURATION_SCALE * out[:, : self.arcs].astype(np.float64), 0.0)
        return fixed, out[:, self.arcs] > 0.0


Track = Callable[[FloatArray, FloatArray, FloatArray, FloatArray], tuple[Any, ...]]
"""``(x, g2, sign, d) -> (d_fixed, give_up)``: the tracker, or, for labels, the expert's re-fit."""


class Flight(ArcExpert):
    """The expert's flight (:meth:`ArcExpert.inputs`: the memory, the hold, flying again) with its two
    model-based parts replaced: new maneuvers come from the planner network, re-fits from a ``track``."""

    def __init__(self, planner: Any) -> None:
        super().__init__(K_DEFAULT, DT, U_MAX)
        self.planner = planner
        self.track: Track | None = None

    def _fresh(self, state: FloatArray, goal2: FloatArray) -> tuple[FloatArray, FloatArray]:
        return predict_plan(self.planner, state, goal2, self.config.arcs.arcs)

    def _track(self, state: FloatArray, goal2: FloatArray, sign: FloatArray, d: FloatArray) -> FloatArray:
        assert self.track is not None
        fixed, give_up = self.track(state, goal2, sign, d)
        return np.where(give_up[:, None], 0.0, fixed)

    def step(self, x: FloatArray, g2: FloatArray, track: Track, start: NDArray[np.bool_]) -> FloatArray:
        """This period's input ``(B,)`` [rad/s^2]; ``start`` rows forget their maneuver."""
        self.track = track
        return self.inputs(x, g2, start)


def expert_track(arcs: ArcConfig, cfg: TrackConfig) -> Callable[..., tuple[Any, ...]]:
    """The expert's tracking step as a ``track`` function: the re-fit, and give up where it lands badly."""

    def track(x: FloatArray, g2: FloatArray, sign: FloatArray, d: FloatArray) -> tuple[Any, ...]:
        fixed, err, _ = polish(x, g2, sign, d, K_DEFAULT, arcs, cfg.polish_iterations, dt=DT)
        return fixed, ~(err < cfg.replan_error)

    return track


def fly(
    flight: Flight,
    cfg: TrackConfig,
    rng: np.random.Generator,
    learner: Tracker | None,
) -> tuple[tuple[FloatArray, ...], dict[str, float]]:
    """One round of episodes; every flying state labelled by the expert's re-fit of the memory there.

    The learner's tracker flies when given, else the expert's re-fit of the perturbed memory. Returns
    ``(x, g2, sign, d, fixed, give_up)`` rows and the shares of episodes within 0.05 and 1e-3 at the end.
    """
    x, g2 = _draw(rng, cfg.episodes, cfg.near_fraction)
    start = np.ones(len(x), dtype=bool)
    expert = expert_track(flight.config.arcs, cfg)
    rows: list[tuple[Any, ...]] = []
    steps = round(cfg.horizon / DT)

    def labelled(xs: FloatArray, gs: FloatArray, s: FloatArray, d: FloatArray) -> tuple[FloatArray, ...]:
        if learner is None and cfg.noise > 0:
            d = np.maximum(d * (1.0 + cfg.noise * rng.standard_normal(d.shape)), 0.0)
        fixed, give_up = expert(xs, gs, s, d)
        rows.append((xs.copy(), gs.copy(), s.copy(), d.copy(), fixed, give_up))
        return (fixed, give_up) if learner is None else learner(xs, gs, s, d)

    for _ in range(steps):
        u = flight.step(x, g2, labelled, start)
        start[:] = False
        x = _step(x, u)
        x[:, 2:] = np.clip(x[:, 2:], -10.0, 10.0)  # the env would end the episode there
    e = np.abs(np.stack([x[:, 0], wrap_angle(x[:, 1] - g2), x[:, 2], x[:, 3]], -1)).max(-1)
    data = tuple(np.concatenate([r[i] for r in rows]) for i in range(6))
    return data, {"within_0.05": float(np.mean(e < 0.05)), "within_1e-3": float(np.mean(e < 1e-3))}


def _fit(net: Any, data: tuple[FloatArray, ...], cfg: TrackConfig, epochs: int, seed: int) -> float:
    import torch

    x, g2, sign, d, fixed, give_up = data
    arcs = d.shape[1]
    f = torch.as_tensor(tracker_features(x, g2, sign, d), dtype=torch.float32)
    target = torch.as_tensor(np.clip((fixed - d) / DURATION_SCALE, -20.0, 20.0), dtype=torch.float32)
    stop = torch.as_tensor(give_up, dtype=torch.float32)
    keep = 1.0 - stop
    opt = torch.optim.Adam(net.parameters(), lr=cfg.learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, max(1, epochs))
    gen = torch.Generator().manual_seed(seed)
    loss_value = math.nan
    for _ in range(epochs):
        order = torch.randperm(len(f), generator=gen)
        total = 0.0
        for k in range(0, len(f), cfg.batch_size):
            i = order[k : k + cfg.batch_size]
            out = net(f[i])
            fit = torch.nn.functional.smooth_l1_loss(out[:, :arcs], target[i], reduction="none", beta=0.1).mean(-1)
            bce = torch.nn.functional.binary_cross_entropy_with_logits(out[:, arcs], stop[i])
            loss = (fit * keep[i]).sum() / keep[i].sum().clamp(min=1.0) + bce
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(i)
        sched.step()
        loss_value = total / len(f)
    return loss_value


def nearest_solutions(
    planner: Any, x: FloatArray, g2: FloatArray, arcs: ArcConfig, restarts: int, seed: int
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Maneuvers from ``x (B, 4)`` that land, each the one nearest the planner's own: ``(sign, durations, ok)``.

    Levenberg-Marquardt (as :func:`controllers.arcs.solve`) from the planner's maneuver of each sign and
    ``restarts`` random starts of each sign; of the converged ones, the nearest (in durations [s], plus a
    tenth of its length) to the planner's maneuver of the same sign, so that the labels follow what the
    network already says wherever a landing maneuver is near it.
    """
    import torch

    from controllers.arcs import _continuous, _levenberg_marquardt
    from training.plan_net import _heads

    b, m = len(x), arcs.arcs
    with torch.no_grad():
        _, heads = _heads(planner, torch.as_tensor(features(x, g2), dtype=torch.float32), m)
    own = heads.numpy().astype(np.float64)  # (B, 2, m): the maneuver if the first sign is +, and if -
    rng = np.random.default_rng(seed)
    r = 2 + 2 * restarts
    signs = np.tile(np.where(np.arange(r) % 2 == 0, 1.0, -1.0), b)
    d0 = rng.uniform(0.05, arcs.max_initial, (b, r, m))
    d0[:, 0], d0[:, 1] = own[:, 0], own[:, 1]
    residual = _continuous(np.repeat(x, r, 0), np.repeat(g2, r), signs, K_DEFAULT, arcs)
    d, err, peak = _levenberg_marquardt(residual, d0.reshape(-1, m), arcs.iterations, arcs.polish, arcs.time_weight)
    ok = ((err < arcs.tolerance) & (peak < arcs.speed_limit)).reshape(b, r)
    d = d.reshape(b, r, m)
    ref = np.where((np.arange(r) % 2 == 0)[None, :, None], own[:, :1], own[:, 1:])
    score = np.where(ok, np.abs(d - ref).sum(-1) + 0.1 * d.sum(-1), np.inf)
    best = score.argmin(1)
    rows = np.arange(b)
    return signs.reshape(b, r)[rows, best], d[rows, best], ok[rows, best]


def fit_planner(
    planner: Any, states: int, rounds: int, seed: int, log: Callable[[str], None] | None = print
) -> list[dict[str, float]]:
    """``rounds`` rounds of: ``states`` fresh starts (as the suites draw them, a quarter near goals at rest),
    labelled by :func:`nearest_solutions`, and 10 epochs of the planner on every label so far (in place).

    Each round's history gives, on its fresh starts before the fit, the share where the planner's own
    maneuver lands after 10 re-fit iterations (``own_lands``) and where a label was found (``landed``)."""
    from training import plan_net

    arcs = ArcConfig()
    rng = np.random.default_rng(seed + 7919)
    pcfg = plan_net.PlanNetConfig(out="")
    pool: list[tuple[Any, ...]] = []
    history = []
    t0 = time.perf_counter()
    for r in range(rounds):
        x, g2 = _draw(rng, states, 0.25)
        own_sign, own_d = predict_plan(planner, x, g2, arcs.arcs)  # held out: does its own maneuver land?
        _, own_err, own_peak = polish(x, g2, own_sign, own_d, K_DEFAULT, arcs, 10)
        got = [
            nearest_solutions(planner, x[k : k + 256], g2[k : k + 256], arcs, 6, seed + r)
            for k in range(0, states, 256)
        ]
        sign, d, ok = (np.concatenate([g[i] for g in got]) for i in range(3))
        pool.append((x[ok], g2[ok], sign[ok], d[ok]))
        data = tuple(np.concatenate([p[i] for p in pool]) for i in range(4))
        planner.train()
        loss = plan_net._fit(planner, data, pcfg, 10, arcs.arcs, seed + r)
        planner.eval()
        lands = float(np.mean((own_err < 1e-4) & (own_peak < arcs.speed_limit)))
        entry = {"planner_round": float(r), "own_lands": lands, "landed": float(ok.mean()), "rows": float(len(data[0]))}
        history.append(entry | {"loss": loss, "seconds": time.perf_counter() - t0})
        if log is not None:
            log("  ".join(f"{k} {v:.4g}" for k, v in history[-1].items()))
    return history


def _planner(path: str) -> Any:
    """The plan-net network in ``path`` (checked against the arm it was trained for, the one here)."""
    from types import SimpleNamespace

    from training.plan_net import load_network

    return load_network(Path(path), SimpleNamespace(unwrapped=SimpleNamespace(K=K_DEFAULT, dt=DT, u_max=U_MAX)))


def precision(tracker: Tracker, data: tuple[NDArray[Any], ...]) -> dict[str, float]:
    """How well ``tracker`` does on labelled rows it was not fitted on: the median correction the labels make
    [ms], the median error of the tracker's corrected durations [ms] (largest over the arcs; both where the
    label keeps the maneuver) and the share of rows where it agrees with the label on giving up."""
    x, g2, sign, d, fixed = data[:5]
    give_up = np.asarray(data[5], dtype=bool)
    pred, stop = tracker(x, g2, sign, d)
    keep = ~give_up
    if not keep.any():
        return {"give_up_agreement": float(np.mean(stop == give_up))}
    return {
        "label_correction_ms": float(np.median(np.abs(fixed - d)[keep].max(-1)) * 1e3),
        "tracker_error_ms": float(np.median(np.abs(pred - fixed)[keep].max(-1)) * 1e3),
        "give_up_agreement": float(np.mean(stop == give_up)),
    }


def train(cfg: TrackConfig, log: Callable[[str], None] | None = print) -> tuple[Any, Any, list[dict[str, float]]]:
    """The planner re-fitted on starts (:func:`fit_planner`), then the tracker: the first round (expert re-fits of
    perturbed memories), a fit, then DAgger rounds. Returns ``(planner, tracker, history)``; each DAgger round's
    history gives the tracker's :func:`precision` on that round's rows before it is fitted on them."""
    import torch

    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    arcs = ArcConfig()
    planner = _planner(cfg.planner)
    t0 = time.perf_counter()
    history = fit_planner(planner, cfg.planner_states, cfg.planner_rounds, cfg.seed, log) if cfg.planner_rounds else []
    net = Tracker.build(cfg.net, arcs.arcs)
    flight = Flight(planner)
    pool: tuple[FloatArray, ...] | None = None
    for r in range(cfg.rounds + 1):
        tracker = Tracker(net.eval(), arcs.arcs)
        data, shares = fly(flight, cfg, rng, None if r == 0 else tracker)
        held_out = precision(tracker, data) if r > 0 else {}
        pool = data if pool is None else tuple(np.concatenate([a, b]) for a, b in zip(pool, data, strict=True))
        net.train()
        loss = _fit(net, pool, cfg, cfg.epochs if r == 0 else max(1, cfg.epochs // 2), cfg.seed + r)
        history.append(
            {"round": float(r), "rows": float(len(pool[0])), "loss": loss, "give_up": float(pool[5].mean())}
            | {f"{k}_in_flight": v for k, v in shares.items()}
            | held_out
            | {"seconds": time.perf_counter() - t0}
        )
        if log is not None:
            log("  ".join(f"{k} {v:.4g}" for k, v in history[-1].items()))
    net.eval()
    return planner, net, history


class PlanTrackPolicy:
    """SB3-style ``predict`` on env observations ``(10,)`` or ``(B, 10)``: planner, tracker and hold, with the
    maneuver in memory per row (dropped where ``episode_start`` is True)."""

    def __init__(self, planner: Any, tracker: Any) -> None:
        self.tracker = Tracker(tracker, ArcConfig().arcs)
        self.flight = Flight(planner)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, dtype=np.float64)
        x, g2 = goal_frame(obs)
        start = np.zeros(len(x), dtype=bool) if episode_start is None else np.asarray(episode_start, bool).reshape(-1)
        u = self.flight.step(x, g2, self.tracker, start)
        a = (u / U_MAX).astype(np.float32).reshape(-1, 1)
        return (a[0] if obs.ndim == 1 else a), state


def save(
    out: Path, cfg: TrackConfig, planner: Any, tracker: Any, history: list[dict[str, float]], command: str
) -> None:
    """``model.pt`` (both networks' weights) and ``config.yaml`` (the run, its command and history), atomically."""
    import torch

    out.mkdir(parents=True, exist_ok=True)
    with atomic_path(out / "model.pt") as tmp:
        flat = {
            f"{name}.{k}": v
            for name, net in (("planner", planner), ("tracker", tracker))
            for k, v in net.state_dict().items()
        }
        torch.save(flat, tmp)
    record = {"run": asdict(cfg) | {"net": list(cfg.net)}, "command": command, "history": history}
    atomic_write_text(out / "config.yaml", yaml.safe_dump(record, sort_keys=False))


def load(path: Path, env: Any) -> PlanTrackPolicy:
    """The policy saved in ``path`` (``model.pt`` with ``config.yaml`` beside it), for ``env``'s arm.

    Raises:
        ValueError: a missing or unreadable file, or an env other than the one it was trained for.
    """
    import torch

    from training import plan_net

    planner_net = plan_net._network(plan_net.PlanNetConfig(out=""), ArcConfig().arcs)

    class _Both(torch.nn.Module):
        def __init__(self, tracker: Any) -> None:
            super().__init__()
            self.planner, self.tracker = planner_net, tracker

    def build(run: dict[str, Any]) -> tuple[TrackConfig, Any]:
        cfg = TrackConfig(**run)
        return cfg, _Both(Tracker.build(cfg.net, ArcConfig().arcs))

    _, both = load_run(path, env, "plan-track", build)
    return PlanTrackPolicy(both.planner, both.tracker)


def main(argv: Sequence[str] | None = None) -> int:
    from training import cli

    parser = argparse.ArgumentParser(
        prog="python -m training.plan_track", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--out", type=Path, required=True, help="run folder (model.pt, config.yaml)")
    parser.add_argument("--planner", default=TrackConfig.planner, help="a training.plan_net model.pt")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--rounds", type=int, default=TrackConfig.rounds)
    parser.add_argument("--episodes", type=int, default=TrackConfig.episodes, help="episodes per round")
    parser.add_argument("--horizon", type=float, default=TrackConfig.horizon, help="episode length [s]")
    parser.add_argument("--noise", type=float, default=TrackConfig.noise, help="first round's memory noise")
    parser.add_argument("--epochs", type=int, default=TrackConfig.epochs)
    parser.add_argument("--planner-states", type=int, default=TrackConfig.planner_states, help="starts per round")
    parser.add_argument("--planner-rounds", type=int, default=TrackConfig.planner_rounds, help="0: keep the planner")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args(argv)
    try:
        import torch

        cli.seed("--seed", args.seed)
        cli.count("--episodes", args.episodes, 10**6)
        cli.count("--epochs", args.epochs, 10**5)
        cli.positive("--horizon", args.horizon)
        cli.count("--threads", args.threads, 256)
        if not 0 <= args.rounds <= 1000:
            raise ValueError(f"--rounds must be an int in [0, 1000], got {args.rounds}")
        cli.count("--planner-states", args.planner_states, 10**7)
        if not 0 <= args.planner_rounds <= 100:
            raise ValueError(f"--planner-rounds must be an int in [0, 100], got {args.planner_rounds}")
        if not (math.isfinite(args.noise) and 0.0 <= args.noise <= 1.0):
            raise ValueError(f"--noise must be in [0, 1], got {args.noise}")
        cli.writable_folder("--out", args.out)
        torch.set_num_threads(args.threads)
        cfg = TrackConfig(
            out=str(args.out),
            planner=str(args.planner),
            seed=args.seed,
            rounds=args.rounds,
            episodes=args.episodes,
            horizon=args.horizon,
            noise=args.noise,
            epochs=args.epochs,
            planner_states=args.planner_states,
            planner_rounds=args.planner_rounds,
        )
        planner, tracker, history = train(cfg)
        command = "python -m training.plan_track " + shlex.join(sys.argv[1:] if argv is None else argv)
        save(args.out, cfg, planner, tracker, history, command)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {args.out / 'model.pt'} in {history[-1]['seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
