"""Policy optimization through the model: analytic policy gradients on the reduced dynamics.

    python -m training.apg --out runs/apg/seed-0 --seed 0 --iterations 3000 --batch-size 256 --horizon 8
    python -m training.apg --probe ppo:runs/apg/seed-0/model.zip --horizon 10   # the first-order probe

A learner that is told its model. The reduced dynamics (:func:`underactuated_env.dynamics.passive_acceleration_with`
on torch's sin and cos, RK4 with the action held over each control period) are differentiable, so the cost of a
whole batch of episodes can be differentiated with respect to the policy's weights by backpropagation
through time, with no critic and no sampling noise. The policy is an SB3 ``PPO`` ``MlpPolicy`` actor (its
deterministic action, the Gaussian's mean, clipped to [-1, 1] as the env clips it), trained here and saved
as an ordinary SB3 model with a ``config.yaml``: ``training.evaluate --policy ppo:PATH``, the leaderboard
and ``training.train --init-from`` use it as any other agent, with no expert and no model at run time.

The clipping is differentiated as the identity (a straight-through estimator): a saturated action still
learns which way it should move, which a bang-bang optimum needs.

Each iteration draws a batch of starts and goals as the env's suites draw them (random goals; a fraction
of near goals), rolls the policy out for ``horizon`` seconds and minimizes the mean over time and batch of
a time-weighted distance to the goal at rest plus a penalty on joint speeds above ``speed_margin`` times
``max_velocity`` (the env ends an episode there).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from underactuated_env.dynamics import passive_acceleration_with
from underactuated_env.io import atomic_path, atomic_write_text

__all__ = [
    "APGConfig",
    "goal_relative_torch",
    "main",
    "make_learner",
    "rk4_step",
    "rollout_cost",
    "run",
    "sample_batch",
    "train",
]

WRAPPER = "underactuated_env.wrappers.GoalRelativeObservation"


@dataclass(frozen=True)
class APGConfig:
    """An analytic-policy-gradient run (saved as ``config.yaml`` beside the model)."""

    out: str
    env_id: str = "Underactuated2R-v0"
    seed: int = 0
    iterations: int = 1500
    batch_size: int = 1024
    horizon: float = 10.0
    """Length of each training rollout [s]."""
    learning_rate: float = 1e-3
    grad_clip: float = 1.0
    net: tuple[int, ...] = (128, 128)
    near_fraction: float = 0.25
    """Fraction of each batch with goals within ``near_range`` of the start (the rest: anywhere)."""
    near_range: float = 0.3
    velocity_weight: float = 0.5
    """Weight of the joint speeds [rad/s] against the angle errors [rad] in the distance."""
    smoothing: float = 1e-3
    """The distance is ``sqrt(d^2 + smoothing^2)``: linear (so precise) down to about this."""
    speed_margin: float = 0.8
    speed_penalty: float = 10.0
    carry_fraction: float = 0.0
    """Fraction of each batch that continues the previous batch's rollouts from where they ended."""
    action_noise: float = 0.0
    """Std of Gaussian noise added to the action in training rollouts (normalized units); 0: none."""
    init_from: str | None = None
    """A saved PPO model (same network, goal-relative observations) whose actor the run starts from."""
    checkpoint_every: int = 250
    """Iterations between checkpoints (``model.zip`` and the rest rewritten); 0: only at the end."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)


def _wrap(angle: Any) -> Any:
    """Angles [rad] wrapped to [-pi, pi] in torch (differentiable)."""
    import torch

    return torch.atan2(torch.sin(angle), torch.cos(angle))


def goal_relative_torch(state: Any, goal2: Any, max_velocity: float) -> Any:
    """:func:`underactuated_env.wrappers.goal_relative` in torch, from ``state (B, 4)`` and ``goal2 (B,)``.

    ``goal2`` is the elbow's goal; the base's error ``e1`` is ``state[:, 0]`` (the frame of the goal).
    """
    import torch

    e1, q2, dq1, dq2 = state.unbind(-1)
    e2 = q2 - goal2
    w1, w2 = _wrap(e1), _wrap(e2)
    dist = torch.sqrt(w1 * w1 + w2 * w2 + 1e-12) / math.pi
    return torch.stack(
        [
            torch.cos(e1),
            torch.sin(e1),
            torch.cos(e2),
            torch.sin(e2),
            torch.cos(q2),
            torch.sin(q2),
            dq1 / max_velocity,
            dq2 / max_velocity,
            dist,
        ],
        dim=-1,
    )


def _rhs(state: Any, u: Any, K: float) -> Any:
    """The reduced model's time derivative in torch, from the model's one statement of the elbow's equation."""
    import torch

    _, q2, dq1, dq2 = state.unbind(-1)
    ddq2 = passive_acceleration_with(q2, dq1, u, K, torch.sin, torch.cos)
    return torch.stack([dq1, dq2, u, ddq2], dim=-1)


def rk4_step(state: Any, u: Any, K: float, dt: float, substeps: int = 2) -> Any:
    """One control period of the reduced model in torch: RK4, ``u (B,)`` held, ``substeps`` steps."""
    h = dt / substeps
    for _ in range(substeps):
        k1 = _rhs(state, u, K)
        k2 = _rhs(state + 0.5 * h * k1, u, K)
        k3 = _rhs(state + 0.5 * h * k2, u, K)
        k4 = _rhs(state + h * k3, u, K)
        state = state + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return state


def _straight_through_clip(z: Any) -> Any:
    import torch

    return z + (torch.clamp(z, -1.0, 1.0) - z).detach()


def rollout_cost(
    actor: Callable[[Any], Any],
    state: Any,
    goal2: Any,
    steps: int,
    K: float,
    dt: float,
    u_max: float,
    max_velocity: float,
    cfg: APGConfig,
    noise: Any = None,
) -> tuple[Any, Any]:
    """Roll ``actor`` (features ``(B, 9)`` -> action ``(B, 1)``) out from ``state (B, 4)`` in the goal's frame.

    Returns ``(cost, final_errors (B, 4))``: the time-weighted mean distance plus the speed penalty, and
    the wrapped errors (e1, e2, dq1, dq2) at the end. ``noise``: the torch generator of the action noise.
    """
    import torch

    total = state.new_zeros(())
    weights = 0.0
    bound = cfg.speed_margin * max_velocity
    for k in range(steps):
        z = actor(goal_relative_torch(state, goal2, max_velocity))[:, 0]
        if cfg.action_noise > 0:  # dither: the expected second-order effect of small loops has a gradient
            z = z + cfg.action_noise * torch.randn(z.shape, generator=noise, dtype=z.dtype)
        a = _straight_through_clip(z)
        state = rk4_step(state, u_max * a, K, dt)
        e1, e2 = _wrap(state[:, 0]), _wrap(state[:, 1] - goal2)
        v = cfg.velocity_weight
        d2 = e1 * e1 + e2 * e2 + v * v * (state[:, 2] ** 2 + state[:, 3] ** 2)
        dist = torch.sqrt(d2 + cfg.smoothing**2)
        over = torch.relu(state[:, 2:].abs() - bound)
        w = (k + 1) / steps
        total = total + w * dist.mean() + cfg.speed_penalty * (over * over).sum(-1).mean()
        weights += w
    e = torch.stack([e1, e2, state[:, 2], state[:, 3]], dim=-1)
    return total / weights, e.detach()


def sample_batch(rng: Any, cfg: APGConfig, init_velocity_range: float = 0.5) -> tuple[Any, Any]:
    """Starts ``(B, 4)`` in the goal's frame (q1 is the base's error) and elbow goals ``(B,)``, as the suites draw them.

    Random goals: angles uniform on [-pi, pi), speeds uniform within ``init_velocity_range``; near goals
    (``cfg.near_fraction`` of the batch): goals within ``cfg.near_range`` of a start at rest.
    """
    import torch

    b = cfg.batch_size
    near = torch.rand(b, generator=rng) < cfg.near_fraction
    q2 = (torch.rand(b, generator=rng) * 2 - 1) * math.pi
    offset = (torch.rand(b, 2, generator=rng) * 2 - 1) * cfg.near_range
    far_e1 = (torch.rand(b, generator=rng) * 2 - 1) * math.pi
    far_g2 = (torch.rand(b, generator=rng) * 2 - 1) * math.pi
    e1 = torch.where(near, -offset[:, 0], far_e1)
    g2 = torch.where(near, q2 + offset[:, 1], far_g2)
    speeds = (torch.rand(b, 2, generator=rng) * 2 - 1) * init_velocity_range
    speeds = torch.where(near[:, None], torch.zeros_like(speeds), speeds)
    state = torch.stack([e1, q2, speeds[:, 0], speeds[:, 1]], dim=-1).double()
    return state, g2.double()


def _carry_over(state: Any, g2: Any, last: Any, last_g2: Any, fraction: float, max_velocity: float) -> tuple[Any, Any]:
    """The first ``fraction`` of the batch continues the last rollouts where they ended (same goals).

    So the policy also learns what to do after ``horizon`` seconds: an evaluation runs far longer than a
    training rollout. Rows that ended at or beyond ``max_velocity`` start afresh.
    """
    import torch

    m = int(fraction * state.shape[0])
    keep = torch.zeros(state.shape[0], dtype=torch.bool)
    keep[:m] = (last[:m, 2:].abs() < max_velocity).all(-1) & torch.isfinite(last[:m]).all(-1)
    return torch.where(keep[:, None], last, state), torch.where(keep, last_g2, g2)


def make_learner(cfg: APGConfig) -> Any:
    """An SB3 PPO model behind the goal-relative wrapper, ``cfg.net`` for actor and critic, seeded.

    Untrained, or with the parameters of ``cfg.init_from``.
    """
    import gymnasium as gym
    from stable_baselines3 import PPO

    from underactuated_env.wrappers import GoalRelativeObservation

    env = GoalRelativeObservation(gym.make(cfg.env_id, **cfg.env_kwargs))
    policy_kwargs = {"net_arch": {"pi": list(cfg.net), "vf": list(cfg.net)}, "log_std_init": -2.0}
    model = PPO("MlpPolicy", env, policy_kwargs=policy_kwargs, seed=cfg.seed, device="cpu", verbose=0)
    if cfg.init_from is not None:
        from training.train import start_from

        start_from(model, cfg.init_from)
    return model


def train(
    cfg: APGConfig,
    log: Callable[[str], None] | None = print,
    checkpoint: Callable[[Any, list[dict[str, float]]], None] | None = None,
) -> tuple[Any, list[dict[str, float]]]:
    """Optimize the actor of :func:`make_learner` ``cfg.iterations`` times; returns the model and the history.

    ``checkpoint(model, history)`` is called every ``cfg.checkpoint_every`` iterations.
    """
    import gymnasium as gym
    import torch

    torch.manual_seed(cfg.seed)
    model = make_learner(cfg)
    policy = model.policy
    unwrapped: Any = gym.make(cfg.env_id, **cfg.env_kwargs).unwrapped
    K, dt, u_max, v_max = unwrapped.K, unwrapped.dt, unwrapped.u_max, unwrapped.max_velocity
    actor_params = list(policy.mlp_extractor.policy_net.parameters()) + list(policy.action_net.parameters())

    def actor(x: Any) -> Any:
        return policy.action_net(policy.mlp_extractor.forward_actor(x))

    opt = torch.optim.Adam(actor_params, lr=cfg.learning_rate)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, cfg.iterations)
    rng = torch.Generator().manual_seed(cfg.seed)
    steps = max(1, round(cfg.horizon / dt))
    history: list[dict[str, float]] = []
    start = time.perf_counter()
    carried: tuple[Any, Any] | None = None
    for it in range(cfg.iterations):
        state, g2 = (x.float() for x in sample_batch(rng, cfg, unwrapped.init_velocity_range))
        if carried is not None:
            state, g2 = _carry_over(state, g2, *carried, cfg.carry_fraction, v_max)
        cost, e = rollout_cost(actor, state, g2, steps, K, dt, u_max, v_max, cfg, noise=rng)
        carried = (torch.stack([e[:, 0], g2 + e[:, 1], e[:, 2], e[:, 3]], dim=-1), g2)
        opt.zero_grad()
        cost.backward()
        norm = float(torch.nn.utils.clip_grad_norm_(actor_params, cfg.grad_clip))
        opt.step()
        sched.step()
        worst = e.abs().amax(-1)
        record = {
            "iteration": it,
            "cost": float(cost.detach()),
            "grad_norm": norm,
            "final_below_0.05": float((worst < 0.05).double().mean()),
            "final_below_0.001": float((worst < 1e-3).double().mean()),
            "seconds": time.perf_counter() - start,
        }
        history.append(record)
        if checkpoint is not None and cfg.checkpoint_every and (it + 1) % cfg.checkpoint_every == 0:
            checkpoint(model, history)
        if log is not None and (it % 10 == 0 or it == cfg.iterations - 1):
            log(
                f"it {it:5d}  cost {record['cost']:.4f}  |grad| {norm:8.3g}"
                f"  final<0.05 {record['final_below_0.05']:.3f}  final<1e-3 {record['final_below_0.001']:.3f}"
                f"  {record['seconds']:.0f} s"
            )
    return model, history


def run(cfg: APGConfig, command: str = "", log: Callable[[str], None] | None = print) -> Path:
    """Train as :func:`train` and write ``cfg.out``: ``model.zip``, ``config.yaml`` and ``history.yaml``.

    The three are (re)written atomically at every checkpoint too, so a long run cut short leaves its latest one.
    """
    out = Path(cfg.out)

    def save(model: Any, history: list[dict[str, float]]) -> None:
        out.mkdir(parents=True, exist_ok=True)
        with atomic_path(out / "model.zip") as tmp:
            model.save(str(tmp))
        config = asdict(cfg) | {
            "algo": "ppo",
            "method": "analytic policy gradient (backpropagation through the reduced model)",
            "normalize": False,
            "env_wrapper": WRAPPER,
            "net": list(cfg.net),
            "iterations_done": len(history),
            "train_seconds": round(history[-1]["seconds"], 1) if history else 0.0,
            "sample_steps": len(history) * cfg.batch_size * _steps(cfg),
            "command": command,
        }
        atomic_write_text(out / "config.yaml", yaml.safe_dump(config, sort_keys=False))
        atomic_write_text(out / "history.yaml", yaml.safe_dump(history, sort_keys=False))

    model, history = train(cfg, log=log, checkpoint=save)
    save(model, history)
    return out / "model.zip"


def _steps(cfg: APGConfig) -> int:
    from underactuated_env.env import DEFAULT_DT

    return max(1, round(cfg.horizon / float(cfg.env_kwargs.get("dt", DEFAULT_DT))))


def main(argv: Sequence[str] | None = None) -> int:
    import shlex

    import gymnasium as gym
    import torch

    import underactuated_env
    from training import cli, first_order
    from training.train import check_init_from

    parser = argparse.ArgumentParser(
        prog="python -m training.apg",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--out", type=Path, help="run folder (model.zip, config.yaml, history.yaml)")
    parser.add_argument(
        "--probe", metavar="SPEC", help="instead of training: the first-order probe of a policy (ALGO:PATH or a name)"
    )
    parser.add_argument("--probe-episodes", type=int, default=200, help="near-goal episodes of the probe")
    parser.add_argument("--env-id", default="Underactuated2R-v0", help="the env whose model and task are learned")
    parser.add_argument("--seed", type=int, default=0, help="network initialization and the training batches")
    parser.add_argument("--iterations", type=int, default=APGConfig.iterations, help="gradient steps")
    parser.add_argument("--batch-size", type=int, default=APGConfig.batch_size, help="episodes per gradient step")
    parser.add_argument("--horizon", type=float, default=APGConfig.horizon, help="length of each rollout [s]")
    parser.add_argument("--learning-rate", type=float, default=APGConfig.learning_rate, help="Adam's initial step")
    parser.add_argument("--net", type=int, nargs="+", default=list(APGConfig.net), help="hidden layer widths")
    parser.add_argument(
        "--checkpoint-every", type=int, default=APGConfig.checkpoint_every, help="iterations between checkpoints"
    )
    parser.add_argument(
        "--action-noise", type=float, default=0.0, help="std of the training rollouts' action noise (normalized)"
    )
    parser.add_argument(
        "--carry-fraction", type=float, default=0.0, help="fraction of each batch continuing the last rollouts"
    )
    parser.add_argument("--init-from", type=Path, help="start from this saved PPO model's actor (e.g. a clone)")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args(argv)
    if args.probe is not None:
        try:
            if args.out is not None:
                raise ValueError("--probe runs no training: drop --out")
            cli.seed("--seed", args.seed, args.probe_episodes)
            cli.count("--probe-episodes", args.probe_episodes, 100_000)
            figures = first_order.probe(args.probe, args.probe_episodes, args.seed, args.horizon)
        except (ValueError, gym.error.Error) as err:
            print(f"error: {err}", file=sys.stderr)
            return 2
        print(
            yaml.safe_dump(
                {"policy": args.probe, "seed": args.seed, "horizon": args.horizon, **figures}, sort_keys=False
            )
        )
        return 0
    try:
        if args.out is None:
            raise ValueError("--out is required to train (or give --probe SPEC)")
        cli.seed("--seed", args.seed)
        cli.count("--iterations", args.iterations, 10**7)
        cli.count("--batch-size", args.batch_size, 10**6)
        cli.positive("--horizon", args.horizon)
        cli.positive("--learning-rate", args.learning_rate)
        cli.count("--threads", args.threads, 256)
        if not 0 <= args.carry_fraction <= 1:
            raise ValueError(f"--carry-fraction must be a number in [0, 1], got {args.carry_fraction}")
        if not (math.isfinite(args.action_noise) and args.action_noise >= 0):
            raise ValueError(f"--action-noise must be a finite number >= 0, got {args.action_noise}")
        if args.checkpoint_every < 0:
            raise ValueError(f"--checkpoint-every must be an int >= 0, got {args.checkpoint_every}")
        for width in args.net:
            cli.count("--net", width, 65_536)
        if args.env_id not in underactuated_env.ENV_IDS or args.env_id.endswith("Goal-v0"):
            raise ValueError(f"--env-id must be Underactuated2R-v0 or Underactuated2RPaper-v0, got {args.env_id!r}")
        cli.writable_folder("--out", args.out)
        init_from = None if args.init_from is None else check_init_from(args.init_from, "ppo", WRAPPER)
        cfg = APGConfig(
            out=str(args.out),
            env_id=args.env_id,
            seed=args.seed,
            iterations=args.iterations,
            batch_size=args.batch_size,
            horizon=args.horizon,
            learning_rate=args.learning_rate,
            net=tuple(args.net),
            checkpoint_every=args.checkpoint_every,
            init_from=init_from,
            action_noise=args.action_noise,
            carry_fraction=args.carry_fraction,
        )
        torch.set_num_threads(args.threads)
        t0 = time.perf_counter()
        path = run(cfg, command="python -m training.apg " + shlex.join(sys.argv[1:] if argv is None else argv))
    except (ValueError, gym.error.Error) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {path} in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
