"""A fast bang-bang expert on :mod:`controllers.arcs`: batched, stateful or stateless.

The expert flies a short bang-bang maneuver to the goal at rest, planned by
:func:`~controllers.arcs.solve`, to its end; each step it applies the plan's input averaged over the
period (what a zero-order hold can apply), then drops the elapsed time from the plan and re-fits its
remaining arcs to the state actually reached (:func:`~controllers.arcs.polish`): a feedback on
the switching times. A plan that no longer lands (error above ``replan_error``) is replaced by a fresh
solve. With no maneuver under way, inside ``hold_radius`` (every error, angles in rad and speeds in
rad/s) it holds the base with
:func:`controllers.alignment.hold_input`; the elbow then keeps the momentum it arrived with, so the
radius is also how far the expert lets the elbow drift before it flies another maneuver (the system is
not small-time locally controllable: a small error may take a maneuver of seconds to correct, as a
large one does).

:meth:`ArcExpert.label` is the stateless form that DAgger needs: a fresh solve from every state (no
plan survives from an earlier call), the first period's input of the shortest maneuver found.

State in the goal's frame: ``(e1, q2, dq1, dq2)`` [rad, rad, rad/s, rad/s]; ``goal2`` the elbow's goal.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.alignment import balanced_base_error, hold_input
from controllers.arcs import ArcConfig, advance, first_input, polish, solve
from controllers.robust import declared_layers
from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import obs_to_state

FloatArray = NDArray[np.float64]

__all__ = ["ArcExpert", "ExpertConfig", "flown_states", "goal_frame"]


@dataclass(frozen=True)
class ExpertConfig:
    """Settings of :class:`ArcExpert`."""

    arcs: ArcConfig = field(default_factory=ArcConfig)
    hold_radius: float = 0.01
    hold_drift: float = 1e-6
    """The expert holds only while the elbow's momentum ``|(1 + K cos q2) dq1 + dq2|`` [rad/s], which the
    hold cannot change (:func:`controllers.alignment.hold_input`), is below this: it then drifts less than
    2e-4 rad in 200 s. A landing with more flies another maneuver."""
    hold_elbow_error: float = float("inf")
    """[rad]: a landing inside the radius whose elbow error exceeds this flies again (as one with momentum
    does, counted by ``max_refly``): the hold cannot move the elbow, so it would stay off by that much."""
    max_refly: int = 2
    """Maneuvers flown in a row from inside the radius for the momentum alone; then it holds anyway (an input
    error it is not told of would otherwise keep it flying)."""
    balanced_hold: bool = False
    """Hold the base where the joints' errors are equal (:func:`controllers.alignment.balanced_base_error`)
    instead of on its goal: an elbow left drifting (a landing with momentum under input noise) then takes
    ``2 + K cos q2`` times as long to leave the hold radius."""
    hold_gain: float = 0.4
    hold_settle_time: float = 0.25
    polish_iterations: int = 4
    replan_error: float = 0.02
    """A tracked plan whose re-fit lands worse than this [rad, rad/s] is replaced by a fresh solve."""


def goal_frame(observations: Any) -> tuple[FloatArray, FloatArray]:
    """Env observations ``(B, 10)`` -> states in the goal's frame ``(B, 4)`` and elbow goals ``(B,)``."""
    state, goal = obs_to_state(np.asarray(observations, dtype=np.float64).reshape(-1, 10))
    state[:, 0] = wrap_angle(state[:, 0] - goal[:, 0])
    return state, goal[:, 1]


class ArcExpert:
    """The expert for an arm of coupling ``K``, period ``dt`` [s] and bound ``u_max`` [rad/s^2].

    :meth:`predict` follows SB3's interface on env observations ``(10,)`` or ``(B, 10)``; it keeps a plan
    per row, dropped where ``episode_start`` is True.
    """

    def __init__(self, K: float, dt: float, u_max: float, config: ExpertConfig | None = None, seed: int = 0) -> None:
        self.K, self.dt, self.u_max = float(K), float(dt), float(u_max)
        self.config = config or ExpertConfig()
        if self.config.arcs.level > self.u_max:
            raise ValueError(f"the arcs' level {self.config.arcs.level} exceeds u_max {self.u_max}")
        self.seed = seed
        self._sign: FloatArray | None = None
        self._durations: FloatArray | None = None
        self._refly = np.zeros(0, dtype=np.int64)
        self.plan: tuple[FloatArray, FloatArray] | None = None
        """``(sign (B,), durations (B, arcs))`` behind the last :meth:`inputs` call."""
        self.unplanned = np.zeros(0, dtype=bool)
        """Rows of the last :meth:`inputs` call whose fresh plan found no maneuver (they held)."""

    @classmethod
    def from_env(cls, env: Any, K: float | None = None, seed: int = 0, *, robust: bool = True) -> Any:
        """The expert for ``env``'s arm and limits: arcs at 98% of ``u_max``, speeds kept below 85% (at most
        95%) of ``max_velocity``. ``K`` overrides the env's coupling (an estimate, say). With ``robust`` (the
        default) it runs behind the layers for what the env declares
        (:func:`controllers.robust.declared_layers`); ``robust=False`` returns the bare :class:`ArcExpert`."""
        base = env.unwrapped
        arcs = ArcConfig(
            level=0.98 * base.u_max, speed_bound=0.85 * base.max_velocity, speed_limit=0.95 * base.max_velocity
        )
        bare = cls(base.K if K is None else K, base.dt, base.u_max, ExpertConfig(arcs=arcs), seed=seed)
        if not robust:
            return bare

        def build(K: float, friction: float) -> ArcExpert:  # friction: never identified here
            return cls(K, bare.dt, bare.u_max, bare.config, seed=seed)

        return declared_layers(build, env)

    def _fresh(self, state: FloatArray, goal2: FloatArray) -> tuple[FloatArray, FloatArray]:
        arcs = solve(state, goal2, self.K, self.config.arcs, seed=self.seed)
        # no maneuver found: an empty plan (the expert holds, and tries again next step)
        return arcs.sign, np.where(arcs.ok[:, None], arcs.durations, 0.0)

    def _track(self, state: FloatArray, goal2: FloatArray, sign: FloatArray, d: FloatArray) -> FloatArray:
        """The rest of each maneuver ``d (B, arcs)`` re-fitted to ``state`` as the env applies it, emptied
        (all zero) where the re-fit lands worse than ``replan_error``."""
        c = self.config
        d_fit, err, _ = polish(state, goal2, sign, d, self.K, c.arcs, c.polish_iterations, dt=self.dt)
        return np.where((err < c.replan_error)[:, None], d_fit, 0.0)

    def _hold(self, state: FloatArray, goal2: FloatArray) -> FloatArray:
        """:func:`controllers.alignment.hold_input` on every row ``(B,)`` [rad/s^2], on the base's error or, with
        ``balanced_hold``, on its error from where the joints' errors are equal."""
        c = self.config
        e1 = state[:, 0]
        if c.balanced_hold:
            k = 1.0 + self.K * np.cos(state[:, 1])
            e1 = balanced_base_error(e1, wrap_angle(state[:, 1] - goal2) + k * e1, k)
        rows = zip(e1, state[:, 2], strict=True)
        return np.array([hold_input(e, v, self.dt, self.u_max, c.hold_gain, c.hold_settle_time) for e, v in rows])

    def _inside(self, state: FloatArray, goal2: FloatArray) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """Rows with every error inside ``hold_radius``, and rows whose elbow momentum is below ``hold_drift`` and
        elbow error at most ``hold_elbow_error``."""
        e = np.abs(np.stack([state[:, 0], wrap_angle(state[:, 1] - goal2), state[:, 2], state[:, 3]], -1))
        momentum = np.abs((1.0 + self.K * np.cos(state[:, 1])) * state[:, 2] + state[:, 3])
        still = self._settled(momentum) & (e[:, 1] <= self.config.hold_elbow_error)
        return e.max(-1) < self.config.hold_radius, still

    def _settled(self, momentum: FloatArray) -> NDArray[np.bool_]:
        """Rows whose elbow momentum ``(B,)`` [rad/s] lets the expert hold: below ``hold_drift``."""
        return momentum < self.config.hold_drift

    def _reflies(
        self, refly: NDArray[np.int64], need: NDArray[np.bool_], inside: NDArray[np.bool_]
    ) -> NDArray[np.int64]:
        """The count of maneuvers begun from inside the radius after this period's fresh plans (``need``): one
        begun from outside starts it again."""
        return np.where(need, np.where(inside, refly + 1, 0), refly)

    def _near(self, state: FloatArray, goal2: FloatArray) -> NDArray[np.bool_]:
        """Rows to hold, for a state met afresh: inside the radius and without elbow momentum."""
        inside, still = self._inside(state, goal2)
        return inside & still

    def inputs(
        self, state: FloatArray, goal2: FloatArray, start: NDArray[np.bool_], skip: NDArray[np.bool_] | None = None
    ) -> FloatArray:
        """This period's input ``(B,)`` [rad/s^2] from ``state (B, 4)``; ``start`` rows forget their plan, and
        ``skip`` rows (another controller's this period) are neither planned nor flown (their input is the
        hold's). Afterwards :attr:`unplanned` marks the rows whose fresh plan found no maneuver."""
        b = len(state)
        if self._sign is None or len(self._sign) != b:
            self._sign, self._durations = np.ones(b), np.zeros((b, self.config.arcs.arcs))
            self._refly = np.zeros(b, dtype=np.int64)
            start = np.ones(b, dtype=bool)
        assert self._durations is not None
        sign, d = self._sign.copy(), self._durations.copy()
        d[start] = 0.0
        if skip is not None:
            d[skip] = 0.0
        self._refly[start] = 0
        inside, still = self._inside(state, goal2)
        # inside the radius it holds unless the elbow still moves; then it flies again, at most max_refly times
        near = inside & (still | (self._refly >= self.config.max_refly))
        flying = d.sum(-1) > 0  # a maneuver under way is flown to its end, even through the hold radius
        if flying.any():
            d[flying] = self._track(state[flying], goal2[flying], sign[flying], d[flying])
        need = (d.sum(-1) <= 0) & ~near
        if skip is not None:
            need &= ~skip
        if need.any():
            sign[need], d[need] = self._fresh(state[need], goal2[need])
        self.unplanned = need & (d.sum(-1) <= 0)
        # counts maneuvers begun from inside the radius; one begun from outside starts the count again
        self._refly = self._reflies(self._refly, need, inside)
        active = d.sum(-1) > 0
        u = self._hold(state, goal2)
        self.plan = (sign, d)  # the maneuvers this period's inputs came from (empty rows: holding)
        if active.any():  # (an empty plan's input would be the hold's and its rest empty: skipped while all hold)
            u = np.where(active, first_input(sign, d, self.config.arcs.level, self.dt), u)
            sign, d = advance(sign, d, self.dt)
        self._sign, self._durations = sign, d
        return u

    def label(self, observations: Any) -> NDArray[np.float32]:
        """Stateless actions ``(B, 1)`` (normalized by ``u_max``) at env observations ``(B, 10)``."""
        state, goal2 = goal_frame(observations)
        near = self._near(state, goal2)
        u = self._hold(state, goal2)
        if (~near).any():
            sign, d = self._fresh(state[~near], goal2[~near])
            u[~near] = first_input(sign, d, self.config.arcs.level, self.dt)
        return (u / self.u_max).astype(np.float32).reshape(-1, 1)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        x, goal2 = goal_frame(obs)
        start = np.zeros(len(x), dtype=bool) if episode_start is None else np.asarray(episode_start, bool).reshape(-1)
        a = (self.inputs(x, goal2, start) / self.u_max).astype(np.float32).reshape(-1, 1)
        return (a[0] if single else a), state


def flown_states(
    expert: ArcExpert, state: FloatArray, goal2: FloatArray, steps: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Fly ``expert`` from ``state (B, 4)`` (goal's frame) to elbow goals ``goal2 (B,)`` for ``steps`` periods
    on the env's integrator; every state it met while flying (not holding), with the maneuver it was flying
    from there: ``(states (M, 4), goal2 (M,), sign (M,), durations (M, arcs))``."""
    from underactuated_env import integrator

    x = np.array(state, dtype=np.float64)
    start = np.ones(len(x), dtype=bool)
    rows: list[tuple[FloatArray, ...]] = []
    for _ in range(steps):
        u = expert.inputs(x, goal2, start)
        start[:] = False
        assert expert.plan is not None
        sign, d = expert.plan
        flying = d.sum(-1) > 0
        rows.append((x[flying], goal2[flying], sign[flying], d[flying]))
        x = integrator.step(x, u, np.full(len(x), expert.K), expert.dt)
        x[:, :2] = wrap_angle(x[:, :2])
    a, b, c, d_ = (np.concatenate([r[i] for r in rows]) for i in range(4))
    return a, b, c, d_
