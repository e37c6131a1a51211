"""Goal-distance curricula for ``training.rl.train --goal-curriculum``: parsing, the linear schedule and the
callback that widens the training envs' goal range (linearly or when the agent succeeds often enough)."""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

__all__ = ["GoalCurriculum", "curriculum_goal_range", "parse_curriculum"]


def parse_curriculum(value: Any) -> dict[str, Any]:
    """Parse a goal curriculum: ``"START:END:FRACTION"`` or ``"success:START:END:THRESHOLD"`` (or a dict).

    Linear: the goal range [rad] grows from START to END over FRACTION of the run. Success-gated:
    it starts at START and grows by a factor 1.25 (up to END) whenever the last 64 training
    episodes at the current range ended inside the success tolerances at a rate >= THRESHOLD.
    """
    if isinstance(value, dict):
        return parse_curriculum(
            f"success:{value['start']}:{value['end']}:{value['threshold']}"
            if value.get("mode") == "success"
            else f"{value['start']}:{value['end']}:{value['fraction']}"
        )
    parts = value.split(":") if isinstance(value, str) else list(value)
    mode = "linear"
    if parts and parts[0] == "success":
        mode, parts = "success", parts[1:]
    try:
        start, end, third = (float(p) for p in parts)
    except (TypeError, ValueError):
        raise ValueError(
            f"goal curriculum must be START:END:FRACTION or success:START:END:THRESHOLD, got {value!r}"
        ) from None
    if not (0 < start <= end and 0 < third <= 1):
        raise ValueError(f"goal curriculum needs 0 < START <= END and a FRACTION/THRESHOLD in (0, 1], got {value!r}")
    key = "fraction" if mode == "linear" else "threshold"
    return {"mode": mode, "start": start, "end": end, key: third}


def curriculum_goal_range(curriculum: dict[str, Any], progress: float) -> float | None:
    """Goal range [rad] of a linear curriculum at training ``progress`` in [0, 1].

    None (goals anywhere, the benchmark's distribution) once the range reaches pi.
    """
    start, end = curriculum["start"], curriculum["end"]
    r = start + (end - start) * min(1.0, progress / curriculum["fraction"])
    return None if r >= np.pi else r


class GoalCurriculum(BaseCallback):
    """Widens the training envs' goal range (``env_method("set_goal_range", r)``), linearly with
    progress or when the agent succeeds often enough (:func:`parse_curriculum`).

    The initial velocity range grows with it, as ``r / pi`` of the env's own. Logs
    ``curriculum/goal_range`` [rad] (pi once goals are drawn anywhere) and, success-gated,
    ``curriculum/success_rate`` at the current range.
    """

    WINDOW = 64
    GROWTH = 1.25

    def __init__(self, curriculum: dict[str, Any], total_timesteps: int) -> None:
        super().__init__()
        self.curriculum = curriculum
        self.total = total_timesteps
        self.current: float | None = -1.0
        self.level: float | None = curriculum["start"]
        self.outcomes: list[bool] = []

    def _on_training_start(self) -> None:
        assert self.training_env is not None
        self.full_velocity_range = float(self.training_env.get_attr("init_velocity_range")[0])
        self._update()

    def _target(self) -> float | None:
        if self.curriculum["mode"] == "linear":
            return curriculum_goal_range(self.curriculum, self.num_timesteps / self.total)
        recent = self.outcomes[-self.WINDOW :]
        if self.level is not None and len(recent) == self.WINDOW:
            rate = sum(recent) / self.WINDOW
            self.logger.record("curriculum/success_rate", rate)
            if rate >= self.curriculum["threshold"]:
                grown = min(self.curriculum["end"], self.level * self.GROWTH)
                self.level = None if grown >= np.pi else grown
                self.outcomes = []
        return self.level

    def _update(self) -> None:
        r = self._target()
        if r != self.current:
            assert self.training_env is not None
            # the initial speeds grow with the goal range: near goals start nearly at rest
            v = self.full_velocity_range * (1.0 if r is None else r / np.pi)
            self.training_env.env_method("set_goal_range", r)
            self.training_env.env_method("set_init_velocity_range", v)
            self.current = r
        self.logger.record("curriculum/goal_range", np.pi if r is None else r)

    def _on_rollout_start(self) -> None:
        self._update()

    def _on_step(self) -> bool:
        for done, info in zip(self.locals["dones"], self.locals["infos"], strict=True):
            if done:
                self.outcomes.append(bool(info.get("is_success", False)))
        return True
