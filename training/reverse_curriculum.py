"""A reverse curriculum on the bang-bang expert's maneuvers: episodes start near the end of one, then earlier.

    python -m training.reverse_curriculum --episodes 768 --seed 40000 --out runs/arcs-starts.npz
    python -m training.train --algo ppo --vec-env native --start-curriculum runs/arcs-starts.npz ...

The first command flies the :class:`~controllers.arc_expert.ArcExpert` on batched episodes drawn as the
suites draw theirs (random goals, a quarter near goals at rest) and keeps every state it passes while
flying, with the rest of its maneuver: ``state (M, 4)`` in the goal's frame (e1, q2, dq1, dq2) [rad,
rad/s], the elbow's goal ``goal2 (M,)`` [rad], the maneuver's ``sign (M,)`` and ``durations (M, arcs)``
[s] from there, and ``remaining (M,)`` = their sum [s]. Each state is a start from which the goal at rest
is ``remaining`` seconds of bang-bang away (to rounding for most; within the expert's re-plan threshold,
0.02, for a plan it was still flying after a re-fit that did not land exactly).

With ``--start-curriculum FILE[:LEAD[:THRESHOLD]]``, ``training.train`` starts each training episode on a
state of that file at most ``lead`` seconds before the end of its maneuver (default 0.25 s), with the base's
goal turned to a random angle (the dynamics do not depend on ``q1``), and lets it run ``lead`` plus
``HOLD_STEPS`` periods: the agent learns the end of a maneuver and the holding first, with credit to assign
over a few dozen steps. Whenever ``THRESHOLD`` (default 0.6) of the last 100 episodes ended inside the
tolerances, ``lead`` grows by 1.3x; once it covers every maneuver of the file, a tenth more of the episodes
start from the env's own draw (the benchmark's starts) each time, until all do, with the configured time
limit. The periodic evaluations always use the benchmark's starts. The starts at the curriculum's end are
the benchmark's, so nothing of the expert is left at run time: the agent is an ordinary SB3 model.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from controllers.arc_expert import ArcExpert, flown_states
from training.vec_env import NativeVecEnv
from underactuated_env.dynamics import wrap_angle
from underactuated_env.io import atomic_path

FloatArray = NDArray[np.float64]

__all__ = ["FIELDS", "HOLD_STEPS", "PooledStartsVecEnv", "StartCurriculum", "collect_starts", "load_starts", "main"]

HOLD_STEPS = 80
"""Periods an episode runs past its start's ``lead`` while the curriculum is on (2 s at dt = 0.025 s)."""
FIELDS = ("state", "goal2", "sign", "durations", "remaining")
GROWTH = 1.3
WINDOW = 100


def draw_problems(rng: np.random.Generator, n: int, near_fraction: float = 0.25) -> tuple[FloatArray, FloatArray]:
    """``n`` starts in the goal's frame ``(n, 4)`` and elbow goals ``(n,)``, as the suites draw them: random goals
    (angles uniform, speeds within 0.5 rad/s), or near goals (within 0.3 rad of a start at rest)."""
    from training.plan_net import _draw

    return _draw(rng, n, near_fraction)


def collect_starts(
    episodes: int, seed: int, horizon: float = 6.0, env_kwargs: dict[str, Any] | None = None
) -> dict[str, FloatArray]:
    """The states the expert flies through on ``episodes`` batched episodes of ``horizon`` [s] (see the module)."""
    import gymnasium as gym

    env = gym.make("Underactuated2R-v0", **(env_kwargs or {}))
    base: Any = env.unwrapped
    expert = ArcExpert.from_env(env, seed=seed)
    x, g2 = draw_problems(np.random.default_rng(seed), episodes)
    flown = flown_states(expert, x, g2, round(horizon / base.dt))
    out = dict(zip(FIELDS[:4], flown, strict=True))
    out["remaining"] = out["durations"].sum(-1)
    return out


def load_starts(path: str | Path) -> dict[str, FloatArray]:
    """A file of :func:`collect_starts`, checked.

    Raises:
        ValueError: a missing or unreadable file, a missing field, rows that disagree or non-finite values.
    """
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"no start file at {p} (make one with python -m training.reverse_curriculum)")
    try:
        with np.load(p) as z:
            data = {k: np.asarray(z[k], dtype=np.float64) for k in FIELDS}
    except Exception as err:  # a corrupt or foreign file, or a missing field
        raise ValueError(f"cannot read the start file {p}: {err}") from None
    m = len(data["state"])
    if m == 0 or data["state"].shape != (m, 4) or any(len(v) != m for v in data.values()):
        raise ValueError(f"start file {p}: fields of different lengths or an empty file")
    if not all(np.all(np.isfinite(v)) for v in data.values()) or np.any(data["remaining"] <= 0):
        raise ValueError(f"start file {p}: non-finite values or maneuvers without time left")
    return data


class PooledStartsVecEnv(NativeVecEnv):
    """:class:`~training.vec_env.NativeVecEnv` whose episodes start on states of a start file.

    A new episode takes a state with ``remaining <= lead`` [s], drawn with this env's own generator, except
    a share ``own_share`` of them, which keep the vector env's own draw.
    """

    def __init__(self, num_envs: int, starts: dict[str, FloatArray], lead: float, seed: int | None = None, **kw: Any):
        self.starts, self.lead, self.own_share = starts, float(lead), 0.0
        self.full_steps = kw.pop("max_episode_steps", None)
        super().__init__(num_envs, seed=seed, max_episode_steps=self.full_steps, **kw)
        self.venv.max_episode_steps = self._steps_for(self.lead)
        self._rng = np.random.default_rng(None if seed is None else seed + 7919)
        self._eligible = self._within(self.lead)

    def _within(self, lead: float) -> NDArray[np.intp]:
        """Rows of the file with at most ``lead`` [s] to go (the shortest maneuvers if none is that short)."""
        remaining = self.starts["remaining"]
        rows = np.flatnonzero(remaining <= lead)
        return rows if len(rows) else np.flatnonzero(remaining <= remaining.min())

    def _steps_for(self, lead: float) -> int:
        return math.ceil(lead / self.venv.dt) + HOLD_STEPS

    @property
    def longest(self) -> float:
        """The longest maneuver in the file [s]."""
        return float(self.starts["remaining"].max())

    def widen(self) -> None:
        """One step of the curriculum: ``lead`` x1.3 until it covers the file, then 10% more own draws."""
        if self.lead < self.longest:
            self.lead *= GROWTH
            self._eligible = self._within(self.lead)
        else:
            self.own_share = min(1.0, round(self.own_share + 0.1, 10))
        self.venv.max_episode_steps = self.full_steps if self.own_share >= 1.0 else self._steps_for(self.lead)

    def _place(self, rows: NDArray[np.intp]) -> None:
        rows = rows[self._rng.random(len(rows)) >= self.own_share]
        if len(rows) == 0:
            return
        pick = self._eligible[self._rng.integers(0, len(self._eligible), len(rows))]
        g1 = self._rng.uniform(-math.pi, math.pi, len(rows))
        v = self.venv
        s = self.starts["state"][pick]
        v.state[rows, 0] = wrap_angle(s[:, 0] + g1)
        v.state[rows, 1:] = s[:, 1:]
        v.goal[rows, 0] = g1
        v.goal[rows, 1] = self.starts["goal2"][pick]
        v._goal_changed(rows)

    def reset(self) -> VecEnvObs:
        super().reset()
        self._place(np.arange(self.num_envs))
        return self.venv._obs()

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = super().step_wait()
        ended = np.flatnonzero(dones)
        if len(ended):
            self._place(ended)
            obs = self.venv._obs()
        return obs, rewards, dones, infos


def pooled_env(venv: Any) -> PooledStartsVecEnv | None:
    """The :class:`PooledStartsVecEnv` under SB3 wrappers, if any."""
    while venv is not None:
        if isinstance(venv, PooledStartsVecEnv):
            return venv
        venv = getattr(venv, "venv", None)
    return None


class StartCurriculum(BaseCallback):
    """Widens :class:`PooledStartsVecEnv` after a rollout once ``threshold`` of the last 100 episodes succeeded."""

    def __init__(self, threshold: float) -> None:
        super().__init__()
        self.threshold = float(threshold)
        self.history: list[tuple[int, float, float]] = []

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        env = pooled_env(self.training_env)
        assert env is not None, "StartCurriculum needs a PooledStartsVecEnv among the training envs"
        buf = self.model.ep_success_buffer
        assert buf is not None, "SB3 keeps the episodes' success flags once learning has started"
        if len(buf) >= WINDOW and float(np.mean(buf)) >= self.threshold and env.own_share < 1.0:
            env.widen()
            buf.clear()
            self.history.append((self.num_timesteps, env.lead, env.own_share))
        self.logger.record("curriculum/lead", env.lead)
        self.logger.record("curriculum/own_share", env.own_share)


def parse_start_curriculum(text: str) -> dict[str, Any]:
    """``FILE[:LEAD[:THRESHOLD]]`` -> ``{"path", "lead", "threshold"}``, the file checked."""
    path, *rest = text.rsplit(":", 2)
    try:
        values = [float(v) for v in rest]
    except ValueError:
        raise ValueError(f"--start-curriculum {text!r}: expected FILE[:LEAD[:THRESHOLD]] with numbers") from None
    lead = values[0] if values else 0.25
    threshold = values[1] if len(values) > 1 else 0.6
    if not (0 < lead < math.inf and 0 < threshold <= 1):
        raise ValueError(f"--start-curriculum {text!r}: need LEAD > 0 [s] and 0 < THRESHOLD <= 1")
    load_starts(path)
    return {"path": str(path), "lead": lead, "threshold": threshold}


def main(argv: Sequence[str] | None = None) -> int:
    from training import cli

    parser = argparse.ArgumentParser(
        prog="python -m training.reverse_curriculum",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--episodes", type=int, default=768, help="expert episodes to fly")
    parser.add_argument("--seed", type=int, default=40000, help="seed of the starts and of the expert's solver")
    parser.add_argument("--horizon", type=float, default=6.0, help="length of each expert episode [s]")
    parser.add_argument("--out", type=Path, required=True, help="the start file to write (.npz)")
    args = parser.parse_args(argv)
    try:
        cli.count("--episodes", args.episodes, 10**6)
        cli.seed("--seed", args.seed)
        cli.positive("--horizon", args.horizon)
        if args.out.suffix != ".npz":
            raise ValueError(f"--out must end in .npz, got {args.out}")
        cli.writable_folder("--out", args.out.parent if str(args.out.parent) else Path("."))
        t0 = time.perf_counter()
        data = collect_starts(args.episodes, args.seed, args.horizon)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(args.out, suffix=".npz") as tmp:
            np.savez_compressed(tmp, **data)  # type: ignore[arg-type]
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    size = args.out.stat().st_size / 1e6
    print(f"wrote {len(data['state'])} starts to {args.out} ({size:.1f} MB) in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
