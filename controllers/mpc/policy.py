"""The real-time minimum-time controller: bang-bang maneuvers re-fitted every period on the compiled planner.

:class:`MPCController` is :class:`controllers.arc_expert.ArcExpert`'s receding-horizon scheme (fly a short
bang-bang maneuver to the goal at rest; each period apply its average input, then re-fit the rest of it to
the state reached, as the env applies it; plan afresh when the re-fit no longer lands; hold inside a small
radius) with its planner compiled (:mod:`controllers.mpc.kernel`) and sized for the control rate: fewer
random starts for a fresh plan (``restarts``, in parallel over the cores), a coarser planning model
(``substeps`` RK4 steps an arc; the re-fits use the env's own integrator, so the landing does not depend on
it), and a few re-fit iterations a period. The re-fit's model carries the elbow's friction the layers
identify. ``python -m benchmarks.bench_mpc`` measures its compute per period.

State in the goal's frame: ``(e1, q2, dq1, dq2)`` [rad, rad, rad/s, rad/s]; ``goal2`` the elbow's goal.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from controllers.arc_expert import ArcExpert, ExpertConfig
from controllers.arcs import ArcConfig, solve
from controllers.mpc import kernel
from controllers.robust import declared_layers
from underactuated_env.env import DEFAULT_MAX_VELOCITY

FloatArray = np.ndarray

__all__ = ["MPCController", "mpc_config"]


def mpc_config(u_max: float, max_velocity: float) -> ExpertConfig:
    """The controller's settings for an arm's bounds: arcs at 98% of ``u_max`` [rad/s^2], speeds kept below
    85% (refused above 95%) of ``max_velocity`` [rad/s], 12 starts of a fresh plan, 6 RK4 steps an arc,
    3 re-fit iterations a period."""
    arcs = ArcConfig(
        level=0.98 * u_max,
        speed_bound=0.85 * max_velocity,
        speed_limit=0.95 * max_velocity,
        restarts=12,
        substeps=6,
    )
    return ExpertConfig(arcs=arcs, polish_iterations=3)


class MPCController(ArcExpert):
    """The controller for an arm of coupling ``K``, period ``dt`` [s], bound ``u_max`` [rad/s^2] and elbow
    friction ``friction`` [1/s] (the re-fits' model); SB3's ``predict`` on ``(10,)`` or ``(B, 10)``
    observations, a plan per row."""

    def __init__(
        self,
        K: float,
        dt: float,
        u_max: float,
        config: ExpertConfig | None = None,
        seed: int = 0,
        friction: float = 0.0,
    ) -> None:
        super().__init__(K, dt, u_max, config or mpc_config(u_max, DEFAULT_MAX_VELOCITY), seed)
        if not (np.isfinite(friction) and friction >= 0):
            raise ValueError(f"friction must be a finite number >= 0, got {friction!r}")
        self.friction = float(friction)
        kernel.warm_up()

    @classmethod
    def from_env(cls, env: Any, K: float | None = None, seed: int = 0, *, robust: bool = True) -> Any:
        """The controller for ``env``'s arm and limits (:func:`mpc_config`); ``K`` overrides the env's coupling.
        With ``robust`` (the default) it runs behind the layers for what the env declares, the elbow's friction
        identified (:func:`controllers.robust.declared_layers`); ``robust=False``: the bare controller."""
        base = env.unwrapped
        config = mpc_config(base.u_max, base.max_velocity)
        bare = cls(base.K if K is None else K, base.dt, base.u_max, config, seed=seed)
        if not robust:
            return bare

        def build(K: float, friction: float) -> MPCController:
            return cls(K, bare.dt, bare.u_max, config, seed=seed, friction=friction)

        return declared_layers(build, env, identify_friction=True)

    def with_arcs(self, **changes: Any) -> MPCController:
        """The same controller with some :class:`~controllers.arcs.ArcConfig` fields changed."""
        config = replace(self.config, arcs=replace(self.config.arcs, **changes))
        return type(self)(self.K, self.dt, self.u_max, config, self.seed, self.friction)

    def _fit(
        self, states: FloatArray, goal2: FloatArray, signs: FloatArray, d: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        c = self.config.arcs
        d = np.array(d, dtype=np.float64)
        err, peak = kernel.solve_batch(
            np.ascontiguousarray(states), np.ascontiguousarray(goal2), np.ascontiguousarray(signs), d,
            c.iterations, c.polish, c.time_weight, self.K, c.level, c.substeps, c.speed_bound,
        )  # fmt: skip
        return d, err, peak

    def _fresh(self, state: FloatArray, goal2: FloatArray) -> tuple[FloatArray, FloatArray]:
        arcs = solve(state, goal2, self.K, self.config.arcs, seed=self.seed, fit=self._fit)
        return arcs.sign, np.where(arcs.ok[:, None], arcs.durations, 0.0)

    def _track(self, state: FloatArray, goal2: FloatArray, sign: FloatArray, d: FloatArray) -> FloatArray:
        c = self.config
        fitted = np.array(d, dtype=np.float64)
        err, _ = kernel.polish_batch(
            np.ascontiguousarray(state), np.ascontiguousarray(goal2), np.ascontiguousarray(sign), fitted,
            c.polish_iterations, self.K, c.arcs.level, c.arcs.speed_bound, self.dt, self.friction,
        )  # fmt: skip
        return np.where((err < c.replan_error)[:, None], fitted, 0.0)
