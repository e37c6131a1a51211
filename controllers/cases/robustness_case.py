"""Robustness of iterative steering (paper Sect. 2.3): figures for three claims.

    python -m controllers.cases.robustness_case --out results/robustness

From the paper's Sect. 4.3 start (q2 = pi/8 rad, dq2 = 0.23 rad/s, goal q2 = pi/4 rad),
the reference controller is run

* with an impulse of +0.05 rad/s on dq2 at t = 20 s (a non-persistent perturbation: the
  paper claims it is rejected);
* on plants whose K is 10% off the controller's K = 0.5 (model mismatch);
* with persistent process noise on dq2 (per-step Gaussian kicks of standard deviation
  1e-6, 1e-5 and 1e-4 rad/s: the paper claims ultimate boundedness).

It prints settling times (all four errors below 1e-3 from then on) and the largest errors
over the last 30 s, and writes ``impulse.png``, ``mismatch.png``, ``noise.png`` and
``summary.json``.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

import underactuated_env
from controllers.cases.paper_case import PAPER_START, save_figure
from controllers.three_phase import ThreePhaseController
from underactuated_env.evaluation import Trajectory, rollout, settling_time
from underactuated_env.io import atomic_write_text

HORIZON = 120.0
"""Simulated time [s] of each run."""
IMPULSE_TIME = 20.0
IMPULSE = 0.05
NOISE_LEVELS = (1e-6, 1e-5, 1e-4)


def run(
    plant_K: float = 0.5, perturb: Callable[[int, NDArray[np.float64]], None] | None = None, horizon: float = HORIZON
) -> Trajectory:
    """The paper case on a plant with ``plant_K``, controller told K = 0.5."""
    steps = round(horizon / underactuated_env.DEFAULT_DT)
    env = gym.make("Underactuated2RPaper-v0", K=plant_K, terminate_on_success=False, max_episode_steps=steps)
    base = env.unwrapped
    controller = ThreePhaseController(0.5, base.dt, base.u_max)  # type: ignore[attr-defined]
    traj = rollout(env, controller, seed=0, options={"state": list(PAPER_START)}, perturb=perturb)
    env.close()
    return traj


def impulse_at(time_s: float, delta: float) -> Callable[[int, NDArray[np.float64]], None]:
    """A perturbation adding ``delta`` [rad/s] to dq2 once, at ``time_s`` [s]."""
    k_hit = round(time_s / underactuated_env.DEFAULT_DT)

    def perturb(step: int, state: NDArray[np.float64]) -> None:
        if step == k_hit:
            state[3] += delta

    return perturb


def noise_on_dq2(std: float, seed: int = 0) -> Callable[[int, NDArray[np.float64]], None]:
    """A persistent perturbation: a Gaussian kick of ``std`` [rad/s] on dq2 every step."""
    rng = np.random.default_rng(seed)

    def perturb(step: int, state: NDArray[np.float64]) -> None:
        state[3] += rng.normal(0.0, std)

    return perturb


def describe(traj: Trajectory, tail: float = 30.0) -> dict[str, Any]:
    errors = traj.errors
    last = np.abs(errors[traj.times >= traj.times[-1] - tail])
    return {
        "settling_time_s": settling_time(traj.times, errors),
        "tail_max_abs_errors": last.max(axis=0).tolist(),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m controllers.cases.robustness_case",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--out", type=Path, default=Path("results/robustness"), help="output folder")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary: dict[str, Any] = {}
    nominal = run()
    hit = run(perturb=impulse_at(IMPULSE_TIME, IMPULSE))
    summary["nominal"] = describe(nominal)
    summary["impulse"] = {"time_s": IMPULSE_TIME, "delta_dq2": IMPULSE, **describe(hit)}
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for traj, name in ((nominal, "nominal"), (hit, f"impulse {IMPULSE} rad/s on dq2 at {IMPULSE_TIME:.0f} s")):
        ax.semilogy(traj.times, np.abs(traj.errors[:, 1]) + 1e-12, label=f"|q2 error| [rad], {name}")
        ax.semilogy(traj.times, np.abs(traj.errors[:, 3]) + 1e-12, ":", label=f"|dq2| [rad/s], {name}")
    ax.axvline(IMPULSE_TIME, color="grey", lw=0.8)
    ax.set(xlabel="time [s]", ylim=(1e-9, 3), title="Non-persistent perturbation is rejected")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, args.out / "impulse.png")
    plt.close(fig)

    def q2_error_figure(runs: list[tuple[str, Trajectory]], title: str, name: str) -> None:
        fig, ax = plt.subplots(figsize=(8, 3.8))
        for label, traj in runs:
            ax.semilogy(traj.times, np.abs(traj.errors[:, 1]) + 1e-12, label=label)
        ax.set(xlabel="time [s]", ylabel="|q2 error| [rad]", ylim=(1e-9, 3), title=title)
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        save_figure(fig, args.out / name)
        plt.close(fig)

    mismatch = [(K, run(plant_K=K)) for K in (0.45, 0.5, 0.55)]
    summary["mismatch"] = {f"{K:.2f}": describe(traj) for K, traj in mismatch}
    q2_error_figure(
        [(f"plant K = {K:.2f} (controller 0.50)", traj) for K, traj in mismatch],
        "Model mismatch of +-10% in K",
        "mismatch.png",
    )
    noisy = [(std, run(perturb=noise_on_dq2(std))) for std in NOISE_LEVELS]
    summary["noise"] = {f"{std:g}": describe(traj) for std, traj in noisy}
    q2_error_figure(
        [(f"dq2 kicks of std {std:g} rad/s per step", traj) for std, traj in noisy],
        "Persistent noise: ultimate boundedness",
        "noise.png",
    )

    atomic_write_text(args.out / "summary.json", json.dumps(summary, indent=2) + "\n")
    for key, value in summary.items():
        print(key, json.dumps(value))
    print(f"wrote {args.out}/impulse.png, mismatch.png, noise.png, summary.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
