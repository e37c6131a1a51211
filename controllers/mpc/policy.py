"""The real-time minimum-time controller: bang-bang maneuvers re-fitted every period on the compiled planner.

:class:`MPCController` is :class:`controllers.arc_expert.ArcExpert`'s receding-horizon scheme (fly a short
bang-bang maneuver to the goal at rest; each period apply its average input, then re-fit the rest of it to
the state reached, as the env applies it; plan afresh when the re-fit no longer lands; hold inside a small
radius) with its planner compiled (:mod:`controllers.mpc.kernel`) and sized for the control rate: fewer
random starts for a fresh plan (``restarts``, in parallel over the cores), a coarser planning model
(``substeps`` RK4 steps an arc; the re-fits use the env's own integrator, so the landing does not depend on
it), and a few re-fit iterations a period. The planning and re-fit models carry the elbow's friction the
layers identify; a new estimate of K or friction retunes the controller without dropping its plan
(:meth:`MPCController.retuned`). Where it departs from ArcExpert: a fresh plan is re-fitted at once as the env
applies it, a plan near its end is flown out (:data:`FINISH_TIME`), re-flies for the elbow's momentum are
counted per episode, declared noise widens the hold (:func:`mpc_config`), and where no maneuver is found the
reference steers until one is (:mod:`controllers.mpc.guide`). ``python -m
benchmarks.bench_mpc`` measures its compute per period.

State in the goal's frame: ``(e1, q2, dq1, dq2)`` [rad, rad, rad/s, rad/s]; ``goal2`` the elbow's goal.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.arc_expert import ArcExpert, ExpertConfig, goal_frame
from controllers.arcs import ArcConfig, solve
from controllers.mpc import kernel
from controllers.mpc.guide import GRACE_TIME, GUIDE_GAIN, GUIDE_SPEED, RETRY_TIME, Guide
from controllers.robust import declared_layers
from controllers.three_phase import ControllerConfig, ThreePhaseController
from controllers.three_phase.policy import noise_settings
from underactuated_env.env import DEFAULT_MAX_VELOCITY

FloatArray = NDArray[np.float64]

K_TOLERANCE = 0.002
"""Relative change of the K estimate that retunes the controller (it keeps its plan, so retuning is cheap)."""
NOISY_HOLD_RADIUS = 0.04
"""[rad, rad/s]: the hold radius where noise is declared (:func:`mpc_config`)."""
NOISY_HOLD_DRIFT = 3e-4
"""[rad/s]: the elbow momentum the controller holds with where noise is declared (a drift of 0.03 rad in 100 s)."""
HOLD_ELBOW_ERROR = 5e-4
"""[rad]: without declared noise, a landing with a larger elbow error flies again (half the benchmark's finest
tolerance; a stiff arm, K = 5, lands the last arcs less precisely)."""
FINISH_TIME = 0.5
"""[s]: a tracked plan with less than this left is flown out if it lands within :data:`FINISH_ERROR`."""
FINISH_ERROR = 0.3
"""[rad, rad/s]: the largest final error of a plan flown out (:data:`FINISH_TIME`)."""
SETTLE_DRIFT = 2e-4
"""[rad]: with friction in the model, the controller holds once the elbow would drift less than this."""

__all__ = [
    "FINISH_ERROR",
    "FINISH_TIME",
    "HOLD_ELBOW_ERROR",
    "K_TOLERANCE",
    "NOISY_HOLD_DRIFT",
    "NOISY_HOLD_RADIUS",
    "SETTLE_DRIFT",
    "MPCController",
    "mpc_config",
]


def mpc_config(
    u_max: float, max_velocity: float, actuator_noise: bool = False, observation_noise: bool = False
) -> ExpertConfig:
    """The controller's settings for an arm's bounds: arcs at 98% of ``u_max`` [rad/s^2], speeds kept below
    85% (refused above 95%) of ``max_velocity`` [rad/s], 12 starts of a fresh plan, 6 RK4 steps an arc,
    3 re-fit iterations a period.

    Where the env declares noise, a landing never comes to the nominal ``hold_drift`` and noise pushes it out
    of the nominal radius within steps: the controller holds inside :data:`NOISY_HOLD_RADIUS` and flies again
    from there only for an elbow momentum above :data:`NOISY_HOLD_DRIFT`. Under actuator noise the hold's gain
    is 1 (the least base speed variance, which is what pumps the elbow's momentum,
    :func:`controllers.alignment.hold_input`) and the base holds where the joints' errors are equal (the elbow's
    drift then leaves the radius later, :func:`controllers.alignment.balanced_base_error`); under measurement
    noise the gain stays low (a noisy speed estimate)."""
    arcs = ArcConfig(
        level=0.98 * u_max,
        speed_bound=0.85 * max_velocity,
        speed_limit=0.95 * max_velocity,
        restarts=12,
        substeps=6,
    )
    config = ExpertConfig(arcs=arcs, polish_iterations=3, hold_elbow_error=HOLD_ELBOW_ERROR)
    if actuator_noise or observation_noise:
        config = replace(
            config, hold_radius=NOISY_HOLD_RADIUS, hold_drift=NOISY_HOLD_DRIFT, hold_elbow_error=float("inf")
        )
    if actuator_noise:
        config = replace(config, hold_gain=1.0, balanced_hold=True)
    return config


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
        *,
        max_velocity: float = DEFAULT_MAX_VELOCITY,
        guide: ControllerConfig | None = None,
        guided: bool = True,
    ) -> None:
        super().__init__(K, dt, u_max, config or mpc_config(u_max, max_velocity), seed)
        if not (np.isfinite(friction) and friction >= 0):
            raise ValueError(f"friction must be a finite number >= 0, got {friction!r}")
        if not (np.isfinite(max_velocity) and max_velocity > 0):
            raise ValueError(f"max_velocity must be a finite number > 0, got {max_velocity!r}")
        self.friction = float(friction)
        self.max_velocity = float(max_velocity)
        self.guide_config = guide or ControllerConfig()
        """The reference's settings where it steers for the planner (:mod:`controllers.mpc.guide`)."""
        self.guided = bool(guided)
        """Whether rows the planner finds no maneuver for are steered by the reference (else they hold)."""
        stiff = 1.0 + self.K > GUIDE_GAIN  # the hold's full input may drive the elbow through the limit
        self.guide = Guide(self._reference, round(RETRY_TIME / self.dt), 1 if stiff else round(GRACE_TIME / self.dt))
        kernel.warm_up()

    def _reference(self) -> ThreePhaseController:
        return ThreePhaseController(
            self.K, self.dt, self.u_max, self.guide_config, max_velocity=self.max_velocity, friction=self.friction
        )

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions ``(1,)`` or ``(B, 1)`` (``u / u_max``) at observations ``(10,)`` or ``(B, 10)``: the plan's,
        or, on rows the planner found no maneuver for (with :attr:`guided`), the reference's."""
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        rows = obs.reshape(1, -1) if single else obs
        x, goal2 = goal_frame(rows)
        start = np.zeros(len(x), dtype=bool) if episode_start is None else np.asarray(episode_start, bool).reshape(-1)
        skip = self.guide.begin(len(x), start) if self.guided else None
        a = (self.inputs(x, goal2, start, skip) / self.u_max).astype(np.float32).reshape(-1, 1)
        if self.guided:
            tried = np.ones(len(x), dtype=bool) if skip is None else ~skip
            assert self.plan is not None
            fast = np.abs(x[:, 2:]).max(-1) > GUIDE_SPEED * self.max_velocity
            self.guide.settle(tried, self.plan[1].sum(-1) > 0, self.unplanned, fast)
            a = self.guide.actions(rows, a)
        return (a[0] if single else a), state

    @classmethod
    def from_env(cls, env: Any, K: float | None = None, seed: int = 0, *, robust: bool = True) -> Any:
        """The controller for ``env``'s arm and limits (:func:`mpc_config`); ``K`` overrides the env's coupling.
        With ``robust`` (the default) it runs behind the layers for what the env declares, the elbow's friction
        identified (:func:`controllers.robust.declared_layers`); ``robust=False``: the bare controller. Declared
        noise widens the hold radius (:func:`mpc_config`)."""
        base = env.unwrapped
        declared = getattr(base, "disturbances", None)
        config = mpc_config(
            base.u_max,
            base.max_velocity,
            actuator_noise=declared is not None and declared.actuator_noise > 0,
            observation_noise=declared is not None and declared.observation_noise > 0,
        )
        settings: dict[str, Any] = {}
        if declared is not None:  # the reference's settings for the declared noise, as its own from_env takes
            settings = noise_settings(declared.actuator_noise, declared.observation_noise, base.dt)
        guide = ControllerConfig(**settings)
        arm = {"max_velocity": base.max_velocity, "guide": guide}
        bare = cls(base.K if K is None else K, base.dt, base.u_max, config, seed=seed, **arm)
        if not robust:
            return bare

        def build(K: float, friction: float) -> MPCController:
            return cls(K, bare.dt, bare.u_max, config, seed=seed, friction=friction, **arm)

        return declared_layers(build, env, identify_friction=True, K_tolerance=K_TOLERANCE, exact_coupling=True)

    def retuned(self, K: float, friction: float) -> MPCController:
        """This controller planning with coupling ``K`` and friction ``friction`` [1/s] from now on, its plans and
        counts kept (the identification layer's hook: a new estimate re-fits the plan at the next period
        instead of planning afresh)."""
        twin = self._like(self.config, K, friction)
        twin._sign, twin._durations, twin._refly, twin.plan = self._sign, self._durations, self._refly, self.plan
        twin.guide = self.guide  # rows the reference steers stay with it (planning with the K it was built with)
        return twin

    def with_arcs(self, **changes: Any) -> MPCController:
        """The same controller with some :class:`~controllers.arcs.ArcConfig` fields changed."""
        return self._like(replace(self.config, arcs=replace(self.config.arcs, **changes)), self.K, self.friction)

    def _like(self, config: ExpertConfig, K: float, friction: float) -> MPCController:
        return type(self)(
            K, self.dt, self.u_max, config, self.seed, friction,
            max_velocity=self.max_velocity, guide=self.guide_config, guided=self.guided,
        )  # fmt: skip

    def _fit(
        self, states: FloatArray, goal2: FloatArray, signs: FloatArray, d: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        c = self.config.arcs
        d = np.array(d, dtype=np.float64)
        err, peak = kernel.solve_batch(
            np.ascontiguousarray(states), np.ascontiguousarray(goal2), np.ascontiguousarray(signs), d,
            c.iterations, c.polish, c.time_weight, self.K, c.level, c.substeps, c.speed_bound, self.friction,
        )  # fmt: skip
        return d, err, peak

    def _fresh(self, state: FloatArray, goal2: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The shortest maneuver found in continuous time, re-fitted at once as the env applies it (so a plan
        the next period's re-fit would refuse is refused now); empty rows where none lands."""
        arcs = solve(state, goal2, self.K, self.config.arcs, seed=self.seed, fit=self._fit)
        d = np.where(arcs.ok[:, None], arcs.durations, 0.0)
        found = arcs.ok
        if found.any():
            d[found] = self._refit(
                state[found], goal2[found], arcs.sign[found], d[found], 2 * self.config.polish_iterations
            )
        return arcs.sign, d

    def _refit(
        self,
        state: FloatArray,
        goal2: FloatArray,
        sign: FloatArray,
        d: FloatArray,
        iterations: int,
        finish: bool = False,
    ) -> FloatArray:
        """``d (B, arcs)`` re-fitted by ``iterations`` as the env applies it; emptied where it then lands worse
        than ``replan_error``, unless (``finish``) less than :data:`FINISH_TIME` of it is left and it lands
        within :data:`FINISH_ERROR`: the last arcs cannot correct every error (four final errors, fewer
        switching times), so a plan near its end is flown out rather than replaced by a maneuver of seconds.
        A re-fit whose peak speed exceeds the arcs' ``speed_limit`` is emptied too."""
        fitted = np.array(d, dtype=np.float64)
        err, peak = kernel.polish_batch(
            np.ascontiguousarray(state), np.ascontiguousarray(goal2), np.ascontiguousarray(sign), fitted,
            iterations, self.K, self.config.arcs.level, self.config.arcs.speed_bound, self.dt, self.friction,
        )  # fmt: skip
        keep = err < self.config.replan_error
        if finish:
            keep |= (fitted.sum(-1) < FINISH_TIME) & (err < FINISH_ERROR)
        keep &= peak <= self.config.arcs.speed_limit  # a re-fit may not take a stiff arm through the limit
        return np.where(keep[:, None], fitted, 0.0)

    def _track(self, state: FloatArray, goal2: FloatArray, sign: FloatArray, d: FloatArray) -> FloatArray:
        return self._refit(state, goal2, sign, d, self.config.polish_iterations, finish=True)

    def _settled(self, momentum: FloatArray) -> NDArray[np.bool_]:
        """Below ``hold_drift``, or, where the model has friction, so little that the elbow comes to rest within
        ``settle_drift`` [rad] under the hold (``momentum / friction``)."""
        damped = momentum < self.friction * SETTLE_DRIFT
        return np.asarray((momentum < self.config.hold_drift) | damped)

    def _reflies(
        self, refly: NDArray[np.int64], need: NDArray[np.bool_], inside: NDArray[np.bool_]
    ) -> NDArray[np.int64]:
        """Counts only maneuvers begun from inside the radius, per episode: a re-fly whose plan fails on the way
        (and is replaced from outside the radius) must not start the count again."""
        return np.where(need & inside, refly + 1, refly)
