"""Reproduce the paper's Sect. 4.3 simulation and write its figures.

    python -m controllers.cases.paper_case --out results/paper

K = 0.5; after alignment q1 = q1_goal = 0, dq1 = 0, q2 = pi/8 rad, dq2 = 0.23 rad/s; goal
q2 = pi/4 rad. Runs the paper's controller (nilpotent planner, eqs. 7 and 9, constant
T2 = 1 s) and the project's improved one (cycles planned on the true model, T2 from eq. 7
between 0.4 and 2 s, cycles with int z3 != 0) on the env ``Underactuated2RPaper-v0``,
prints the phases and the settling time to |angle errors| < 1e-3 rad and
|velocities| < 1e-3 rad/s, and writes:

* ``fig3_error_samples.png``: q2 and dq2 errors sampled every T2 = 1 s in the second phase
  (analogue of the paper's Fig. 3), linear and logarithmic;
* ``fig4_q2_error.png``: the q2 error time history (analogue of Fig. 4);
* ``fig4_optimal.png``: q2 error and u of the paper's design, the reference and the
  minimum-time controller (:class:`controllers.optimal.OptimalController`, when CasADi is
  installed) on one time axis, with a zoom on the first 4 s;
* ``paper_case.gif``: an animation of the arm under the paper's controller;
* ``summary.json``: the figures printed.
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import underactuated_env
from controllers.three_phase import PAPER_CONFIG, ControllerConfig, ThreePhaseController
from underactuated_env import ArmRenderer, save_gif
from underactuated_env.evaluation import Trajectory, rollout, settling_time
from underactuated_env.io import atomic_path, atomic_write_text

PAPER_START = (0.0, math.pi / 8, 0.0, 0.23)
"""State after alignment in the paper's Sect. 4.3: q1, q2 [rad], dq1, dq2 [rad/s]."""
HORIZON = 90.0
"""Simulated time [s]."""


def run(config: ControllerConfig, horizon: float = HORIZON) -> tuple[Trajectory, ThreePhaseController]:
    """Roll out the paper case with a controller of the given config."""
    steps = round(horizon / underactuated_env.DEFAULT_DT)
    env = gym.make("Underactuated2RPaper-v0", terminate_on_success=False, max_episode_steps=steps)
    controller = ThreePhaseController.from_env(env, **asdict(config), robust=False)
    trajectory = rollout(env, controller, seed=0, options={"state": list(PAPER_START)})
    env.close()
    return trajectory, controller


def phase_table(controller: ThreePhaseController) -> list[dict[str, Any]]:
    """Merge consecutive segments of the same phase: [{phase, start [s], end [s], segments}]."""
    rows: list[dict[str, Any]] = []
    for record in controller.history:
        if rows and rows[-1]["phase"] == record.phase:
            rows[-1]["end"] = record.time + record.duration
            rows[-1]["segments"] += 1
        else:
            rows.append(
                {"phase": record.phase, "start": record.time, "end": record.time + record.duration, "segments": 1}
            )
    return rows


def save_figure(fig: Any, path: Path) -> None:
    """Save a matplotlib figure as PNG, atomically."""
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")


def write_figures(paper: Trajectory, improved: Trajectory, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dt = float(paper.times[1] - paper.times[0])
    every = round(1.0 / dt)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for traj, name, style in ((paper, "paper (eq. 9, T2 = 1 s)", "o"), (improved, "improved (model planner)", "s")):
        e = traj.errors
        t = traj.times[::every]
        axes[0].plot(t, e[::every, 1], style + "-", ms=3, label=f"q2 error [rad], {name}")
        axes[0].plot(t, e[::every, 3], style + ":", ms=3, label=f"dq2 [rad/s], {name}")
        axes[1].semilogy(t, np.abs(e[::every, 1]) + 1e-12, style + "-", ms=3, label=f"|q2 error|, {name}")
        axes[1].semilogy(t, np.abs(e[::every, 3]) + 1e-12, style + ":", ms=3, label=f"|dq2|, {name}")
    axes[0].set(xlabel="time [s]", title="Fig. 3 analogue: error samples every 1 s")
    axes[1].set(xlabel="time [s]", ylim=(1e-9, 3), title="same, log scale")
    axes[1].axhline(1e-3, color="grey", lw=0.8, ls="--")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, out / "fig3_error_samples.png")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(paper.times, paper.errors[:, 1], label="paper (eq. 9, T2 = 1 s)")
    ax.plot(improved.times, improved.errors[:, 1], label="improved (model planner)")
    ax.set(xlabel="time [s]", ylabel="q2 - q2_goal [rad]", title="Fig. 4 analogue: q2 error")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "fig4_q2_error.png")
    plt.close(fig)


def run_optimal(horizon: float = HORIZON) -> Trajectory | None:
    """The paper case under the minimum-time controller, or None without CasADi."""
    try:
        from controllers.optimal import OptimalController
    except ImportError:
        return None
    steps = round(horizon / underactuated_env.DEFAULT_DT)
    env = gym.make("Underactuated2RPaper-v0", terminate_on_success=False, max_episode_steps=steps)
    trajectory = rollout(
        env, OptimalController.from_env(env, robust=False), seed=0, options={"state": list(PAPER_START)}
    )
    env.close()
    return trajectory


def write_optimal_figure(runs: dict[str, Trajectory], out: Path) -> None:
    """q2 error and u of every run on one time axis (left) and over the first 4 s (right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 5.5), sharex="col")
    for name, traj in runs.items():
        for col, end in ((0, traj.times[-1]), (1, 4.0)):
            keep = traj.times <= end
            axes[0, col].plot(traj.times[keep], traj.errors[keep, 1], label=name)
            held = traj.times[:-1] <= end  # u[k] is held from times[k]
            axes[1, col].step(traj.times[:-1][held], traj.u[held], where="post")
    axes[0, 0].set(ylabel="q2 - q2_goal [rad]", title="paper case (Sect. 4.3): whole run")
    axes[0, 1].set(title="first 4 s")
    axes[1, 0].set(xlabel="time [s]", ylabel="u [rad/s^2]")
    axes[1, 1].set(xlabel="time [s]")
    axes[0, 0].legend(fontsize=8)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, out / "fig4_optimal.png")
    plt.close(fig)


def write_gif(traj: Trajectory, out: Path, seconds_per_frame: float = 0.2, fps: float = 20.0) -> None:
    renderer = ArmRenderer(size=240)
    dt = float(traj.times[1] - traj.times[0])
    stride = max(1, round(seconds_per_frame / dt))
    save_gif((renderer.draw(s, traj.goal) for s in traj.states[::stride]), out / "paper_case.gif", fps=fps)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m controllers.cases.paper_case",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--out", type=Path, default=Path("results/paper"), help="output folder")
    parser.add_argument("--no-gif", action="store_true", help="skip the animation")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    summary: dict[str, Any] = {"start": PAPER_START, "goal": list(underactuated_env.PAPER_GOAL), "K": 0.5}
    trajectories = {}
    for name, config in (("paper", PAPER_CONFIG), ("improved", ControllerConfig())):
        traj, controller = run(config)
        t_settle = settling_time(traj.times, traj.errors)
        trajectories[name] = traj
        phases = phase_table(controller)
        summary[name] = {
            "settling_time_s": t_settle,
            "final_errors": traj.errors[-1].tolist(),
            "max_abs_u": float(np.abs(traj.u).max()),
            "phases": phases,
        }
        print(f"== {name} controller ==")
        for row in phases:
            print(f"  {row['phase']:<12s} {row['start']:7.2f} s -> {row['end']:7.2f} s  ({row['segments']} segments)")
        print(f"  settling time (|e1|, |e2| < 1e-3 rad and |dq1|, |dq2| < 1e-3 rad/s from then on): {t_settle} s")
        print(f"  final errors: {np.array2string(traj.errors[-1], precision=2)}; max |u| = {np.abs(traj.u).max():.3f}")
    write_figures(trajectories["paper"], trajectories["improved"], args.out)
    optimal = run_optimal()
    written = ["fig3_error_samples.png", "fig4_q2_error.png"]
    if optimal is None:
        print("minimum-time controller skipped: CasADi is not installed (pip install 'underactuated-env[optimal]')")
    else:
        t_settle = settling_time(optimal.times, optimal.errors)
        summary["optimal"] = {
            "settling_time_s": t_settle,
            "final_errors": optimal.errors[-1].tolist(),
            "max_abs_u": float(np.abs(optimal.u).max()),
        }
        print(f"== minimum-time controller ==\n  settling time: {t_settle} s; max |u| = {np.abs(optimal.u).max():.3f}")
        runs = {
            "paper (eq. 9, T2 = 1 s)": trajectories["paper"],
            "reference (model planner)": trajectories["improved"],
            "minimum time + TVLQR": optimal,
        }
        write_optimal_figure(runs, args.out)
        written.append("fig4_optimal.png")
    if not args.no_gif:
        write_gif(trajectories["paper"], args.out)
    atomic_write_text(args.out / "summary.json", json.dumps(summary, indent=2) + "\n")
    written += [] if args.no_gif else ["paper_case.gif"]
    print(f"wrote {args.out}/{', '.join([*written, 'summary.json'])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
