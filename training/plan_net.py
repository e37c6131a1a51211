"""A learned planner: a network that maps the state to a bang-bang maneuver, trained on its own fixed points.

    python -m training.plan_net --out agents/plannet/seed-0 --seed 0 [--episodes 400] [--rounds 6]
    python -m training.evaluate --policy plannet:agents/plannet/seed-0/model.pt --episodes 50 --seed 1000 \
        --horizon 200 --out results/eval/plannet.json

The policy (:class:`PlanNetPolicy`) asks its network, at every step and from the state alone, for a
maneuver of :mod:`controllers.arcs` (a first sign and six arc durations) and applies its first
period's average input: no solver, no expert and no model at run time, only the network (a torch MLP,
``model.pt``, with ``config.yaml`` beside it).

Why a maneuver and not the action: the bang-bang expert's action jumps at every switch and depends on
which of many local solutions it is flying (two seeds of its restarts agree on the first input from only
62.5% of 200 states, ``python -m training.label_consistency``), so cloning the action fits an average of
several maneuvers. Here the network names one maneuver, and its labels are made consistent with it:

1. **Demonstrations**: the stateful :class:`~controllers.arc_expert.ArcExpert` flown on ``--episodes``
   batched episodes; each state is labelled with the maneuver the expert was flying there.
2. **Rounds** (``--rounds``): the current network flies ``--round-episodes`` episodes; each visited
   state (every ``--label-every`` steps) and each demonstration state is labelled by re-fitting the
   network's *own* maneuver from that state (:func:`controllers.arcs.polish`); where that does not land,
   a demonstration state keeps the expert's label and a fresh solve labels a subsample of the others
   (``--fresh``). The network is trained again on everything: its
   targets are the solutions nearest to what it already says, so they vary smoothly with the state.

Sign by cross-entropy, durations (of the labelled sign's head) by mean squared error [s].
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

from controllers.arc_expert import ArcExpert, flown_states, goal_frame
from controllers.arcs import ArcConfig, first_input, polish, solve
from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle
from underactuated_env.env import DEFAULT_DT, DEFAULT_U_MAX
from underactuated_env.io import atomic_path, atomic_write_text
from underactuated_env.params import DEFAULT_K

FloatArray = NDArray[np.float64]

__all__ = ["PlanNetConfig", "PlanNetPolicy", "features", "load", "main", "train"]

K_DEFAULT, DT, U_MAX = DEFAULT_K, DEFAULT_DT, DEFAULT_U_MAX  # the arm the planner is trained for


@dataclass(frozen=True)
class PlanNetConfig:
    """A training run (``config.yaml``)."""

    out: str
    seed: int = 0
    episodes: int = 400
    """Demonstration episodes (the stateful expert)."""
    horizon: float = 6.0
    """Length of demonstration and learner episodes [s]."""
    rounds: int = 6
    round_episodes: int = 256
    label_every: int = 4
    fresh: int = 400
    """Fresh solves per round for states whose own maneuver could not be re-fitted."""
    polish_iterations: int = 10
    epochs: int = 30
    """Epochs of the first fit; each round trains ``epochs // 2`` more."""
    net: tuple[int, ...] = (512, 512, 512)
    learning_rate: float = 1e-3
    batch_size: int = 1024
    near_fraction: float = 0.25


def features(state: FloatArray, goal2: FloatArray) -> FloatArray:
    """Network input ``(B, 12)`` from states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``.

    ``cos/sin e1, cos/sin e2, cos/sin q2, dq1/10, dq2/10, cos/sin goal2, e1, e2`` (errors wrapped) [rad, rad/s].
    """
    e1, e2 = wrap_angle(state[:, 0]), wrap_angle(state[:, 1] - goal2)
    q2 = state[:, 1]
    cols = [np.cos(e1), np.sin(e1), np.cos(e2), np.sin(e2), np.cos(q2), np.sin(q2)]
    cols += [state[:, 2] / 10.0, state[:, 3] / 10.0, np.cos(goal2), np.sin(goal2), e1, e2]
    return np.stack(cols, -1)


def mlp(inputs: int, hidden: Sequence[int], outputs: int) -> Any:
    """A torch MLP ``inputs -> hidden... -> outputs`` with SiLU between layers (the learned planners' network)."""
    import torch

    layers: list[Any] = []
    width = inputs
    for w in hidden:
        layers += [torch.nn.Linear(width, w), torch.nn.SiLU()]
        width = w
    layers.append(torch.nn.Linear(width, outputs))
    return torch.nn.Sequential(*layers)


def _network(cfg: PlanNetConfig, arcs: int) -> Any:
    return mlp(12, cfg.net, 1 + 2 * arcs)  # sign logit, durations if +, durations if -


def _heads(net: Any, x: Any, arcs: int) -> tuple[Any, Any]:
    import torch

    out = net(x)
    return out[:, 0], torch.nn.functional.softplus(out[:, 1:]).reshape(-1, 2, arcs)


def predict_plan(net: Any, state: FloatArray, goal2: FloatArray, arcs: int) -> tuple[FloatArray, FloatArray]:
    """The network's maneuvers ``(sign (B,), durations (B, arcs))`` from ``state (B, 4)``."""
    import torch

    with torch.no_grad():
        logit, d = _heads(net, torch.as_tensor(features(state, goal2), dtype=torch.float32), arcs)
    plus = (logit >= 0).numpy()
    durations = np.where(plus[:, None], d[:, 0].numpy(), d[:, 1].numpy()).astype(np.float64)
    return np.where(plus, 1.0, -1.0), durations


class PlanNetPolicy:
    """SB3-style ``predict`` on env observations: the first period's input of the network's maneuver."""

    def __init__(self, net: Any, arcs: ArcConfig, dt: float, u_max: float) -> None:
        self.net, self.arcs, self.dt, self.u_max = net, arcs, dt, u_max

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, dtype=np.float64)
        x, goal2 = goal_frame(obs)
        sign, d = predict_plan(self.net, x, goal2, self.arcs.arcs)
        a = (first_input(sign, d, self.arcs.level, self.dt) / self.u_max).astype(np.float32).reshape(-1, 1)
        return (a[0] if obs.ndim == 1 else a), state


def _draw(rng: np.random.Generator, n: int, near_fraction: float) -> tuple[FloatArray, FloatArray]:
    """Starts in the goal's frame and elbow goals as the suites draw them (random goals; a share of near goals)."""
    near = rng.random(n) < near_fraction
    q2 = rng.uniform(-math.pi, math.pi, n)
    off = rng.uniform(-0.3, 0.3, (n, 2))
    e1 = np.where(near, -off[:, 0], rng.uniform(-math.pi, math.pi, n))
    g2 = np.where(near, wrap_angle(q2 + off[:, 1]), rng.uniform(-math.pi, math.pi, n))
    v = np.where(near[:, None], 0.0, rng.uniform(-0.5, 0.5, (n, 2)))
    return np.stack([e1, q2, v[:, 0], v[:, 1]], -1), g2


def _step(x: FloatArray, u: FloatArray) -> FloatArray:
    nxt = integrator.step(x, u, np.full(len(x), K_DEFAULT), DT)
    nxt[:, :2] = wrap_angle(nxt[:, :2])
    return nxt


def demonstrations(cfg: PlanNetConfig, rng: np.random.Generator) -> tuple[FloatArray, ...]:
    """States, goals, signs and durations of the maneuvers the stateful expert flew (holding rows left out)."""
    x, g2 = _draw(rng, cfg.episodes, cfg.near_fraction)
    expert = ArcExpert(K_DEFAULT, DT, U_MAX, seed=cfg.seed)
    return flown_states(expert, x, g2, round(cfg.horizon / DT))


def relabel(
    net: Any,
    data: tuple[FloatArray, ...],
    cfg: PlanNetConfig,
    arcs: ArcConfig,
    fresh: int,
    rng: np.random.Generator,
) -> tuple[FloatArray, ...]:
    """Labels for the states of ``data = (x, g2, sign, durations, labelled)``: the network's own maneuver
    re-fitted where that lands (within 1e-4 on the planning model); else the label the state had (a
    demonstration's, ``labelled`` True), else a fresh solve for up to ``fresh`` of the rest (others dropped).
    Returns ``(x, g2, sign, durations)`` of the labelled states."""
    x, g2, sign0, d0 = data[:4]
    labelled = np.asarray(data[4], dtype=bool)
    sign, d = predict_plan(net, x, g2, arcs.arcs)
    d_fit, err, peak = polish(x, g2, sign, d, K_DEFAULT, arcs, cfg.polish_iterations)
    ok = (err < 1e-4) & (peak < arcs.speed_limit)
    keep = ~ok & labelled
    out = [(x[ok], g2[ok], sign[ok], d_fit[ok]), (x[keep], g2[keep], sign0[keep], d0[keep])]
    failed = np.flatnonzero(~ok & ~labelled)
    if len(failed) and fresh:
        pick = rng.choice(failed, size=min(fresh, len(failed)), replace=False)
        new = solve(x[pick], g2[pick], K_DEFAULT, arcs, seed=cfg.seed)
        out.append((x[pick][new.ok], g2[pick][new.ok], new.sign[new.ok], new.durations[new.ok]))
    return tuple(np.concatenate([o[i] for o in out]) for i in range(4))


def _fit(net: Any, data: tuple[FloatArray, ...], cfg: PlanNetConfig, epochs: int, arcs: int, seed: int) -> float:
    import torch

    x, g2, sign, d = data
    f = torch.as_tensor(features(x, g2), dtype=torch.float32)
    plus = torch.as_tensor(sign > 0)
    target = torch.as_tensor(d, dtype=torch.float32)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, max(1, epochs))
    gen = torch.Generator().manual_seed(seed)
    loss_value = math.nan
    for _ in range(epochs):
        order = torch.randperm(len(f), generator=gen)
        total = 0.0
        for k in range(0, len(f), cfg.batch_size):
            i = order[k : k + cfg.batch_size]
            logit, heads = _heads(net, f[i], arcs)
            chosen = torch.where(plus[i][:, None], heads[:, 0], heads[:, 1])
            bce = torch.nn.functional.binary_cross_entropy_with_logits(logit, plus[i].float())
            loss = bce + ((chosen - target[i]) ** 2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(i)
        sched.step()
        loss_value = total / len(f)
    return loss_value


def _fly(net: Any, cfg: PlanNetConfig, arcs: ArcConfig, rng: np.random.Generator) -> tuple[FloatArray, ...]:
    """The network flies ``round_episodes`` episodes: every ``label_every``-th state, the share ending within 0.05."""
    x, g2 = _draw(rng, cfg.round_episodes, cfg.near_fraction)
    seen_x, seen_g = [], []
    steps = round(cfg.horizon / DT)
    for j in range(steps):
        sign, d = predict_plan(net, x, g2, arcs.arcs)
        u = first_input(sign, d, arcs.level, DT)
        if j % cfg.label_every == 0:
            seen_x.append(x.copy())
            seen_g.append(g2.copy())
        x = _step(x, u)
        x[:, 2:] = np.clip(x[:, 2:], -10.0, 10.0)  # the env would end the episode there
    e = np.abs(np.stack([x[:, 0], wrap_angle(x[:, 1] - g2), x[:, 2], x[:, 3]], -1)).max(-1)
    return np.concatenate(seen_x), np.concatenate(seen_g), np.array([np.mean(e < 0.05)])


def train(cfg: PlanNetConfig, log: Callable[[str], None] | None = print) -> tuple[Any, list[dict[str, float]]]:
    """Demonstrations, a first fit, then ``cfg.rounds`` rounds of flying and relabelling: ``(network, history)``."""
    import torch

    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    arcs = ArcConfig()
    t0 = time.perf_counter()
    demo = demonstrations(cfg, rng)
    net = _network(cfg, arcs.arcs)
    loss = _fit(net, demo, cfg, cfg.epochs, arcs.arcs, cfg.seed)
    history = [{"round": 0.0, "rows": float(len(demo[0])), "loss": loss, "seconds": time.perf_counter() - t0}]
    pool = (*demo, np.ones(len(demo[0]), dtype=bool))  # every state so far, with its label where it has one
    for r in range(1, cfg.rounds + 1):
        fx, fg, landed = _fly(net, cfg, arcs, rng)
        unlabelled = (fx, fg, np.ones(len(fx)), np.zeros((len(fx), arcs.arcs)), np.zeros(len(fx), dtype=bool))
        pool = tuple(np.concatenate([a, b]) for a, b in zip(pool, unlabelled, strict=True))
        data = relabel(net, pool, cfg, arcs, cfg.fresh, rng)
        loss = _fit(net, data, cfg, max(1, cfg.epochs // 2), arcs.arcs, cfg.seed + r)
        history.append(
            {
                "round": float(r),
                "rows": float(len(data[0])),
                "states": float(len(pool[0])),
                "loss": loss,
                "within_0.05_after_flight": float(landed[0]),
                "seconds": time.perf_counter() - t0,
            }
        )
        if log is not None:
            log("  ".join(f"{k} {v:.4g}" for k, v in history[-1].items()))
    return net, history


def load_run(path: Path, env: Any, what: str, build: Callable[[dict[str, Any]], tuple[Any, Any]]) -> tuple[Any, Any]:
    """``(config, network)`` of a learned planner saved in ``path`` (``model.pt``, ``config.yaml`` beside it).

    ``build(run)`` makes the config and an untrained network from the ``run`` entry of ``config.yaml``;
    ``what`` names the kind of model in the errors.

    Raises:
        ValueError: a missing or unreadable file, or an env other than the arm the planners are trained for.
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


def load_network(path: Path, env: Any) -> Any:
    """The network saved in ``path`` (``model.pt`` with ``config.yaml`` beside it), for ``env``'s arm.

    Raises:
        ValueError: a missing or unreadable file, or an env other than the one it was trained for.
    """

    def build(run: dict[str, Any]) -> tuple[PlanNetConfig, Any]:
        cfg = PlanNetConfig(**run)
        return cfg, _network(cfg, ArcConfig().arcs)

    return load_run(path, env, "plan-net", build)[1]


def load(path: Path, env: Any) -> PlanNetPolicy:
    """The policy saved in ``path``, for ``env``'s arm (raises as :func:`load_network`)."""
    return PlanNetPolicy(load_network(path, env), ArcConfig(), DT, U_MAX)


def main(argv: Sequence[str] | None = None) -> int:
    from training import cli

    parser = argparse.ArgumentParser(
        prog="python -m training.plan_net", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--out", type=Path, required=True, help="run folder (model.pt, config.yaml)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--episodes", type=int, default=PlanNetConfig.episodes)
    parser.add_argument("--rounds", type=int, default=PlanNetConfig.rounds)
    parser.add_argument("--round-episodes", type=int, default=PlanNetConfig.round_episodes)
    parser.add_argument("--epochs", type=int, default=PlanNetConfig.epochs)
    parser.add_argument("--horizon", type=float, default=PlanNetConfig.horizon, help="episode length [s]")
    parser.add_argument("--fresh", type=int, default=PlanNetConfig.fresh, help="fresh solves per round")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args(argv)
    try:
        import torch

        cli.seed("--seed", args.seed)
        cli.count("--episodes", args.episodes, 10**6)
        cli.count("--round-episodes", args.round_episodes, 10**6)
        cli.count("--epochs", args.epochs, 10**5)
        cli.positive("--horizon", args.horizon)
        if not 0 <= args.fresh <= 10**6:
            raise ValueError(f"--fresh must be an int in [0, 1000000], got {args.fresh}")
        cli.count("--threads", args.threads, 256)
        if not 0 <= args.rounds <= 1000:
            raise ValueError(f"--rounds must be an int in [0, 1000], got {args.rounds}")
        cli.writable_folder("--out", args.out)
        torch.set_num_threads(args.threads)
        cfg = PlanNetConfig(
            out=str(args.out),
            seed=args.seed,
            episodes=args.episodes,
            rounds=args.rounds,
            round_episodes=args.round_episodes,
            epochs=args.epochs,
            horizon=args.horizon,
            fresh=args.fresh,
        )
        net, history = train(cfg)
        args.out.mkdir(parents=True, exist_ok=True)
        with atomic_path(args.out / "model.pt") as tmp:
            torch.save(net.state_dict(), tmp)
        command = "python -m training.plan_net " + shlex.join(sys.argv[1:] if argv is None else argv)
        record = {"run": asdict(cfg) | {"net": list(cfg.net)}, "command": command, "history": history}
        atomic_write_text(args.out / "config.yaml", yaml.safe_dump(record, sort_keys=False))
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {args.out / 'model.pt'} in {history[-1]['seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
