"""Direct multiple shooting of the 2R arm's minimum-time problem, on CasADi and IPOPT.

The model inside every shooting interval is the env's own integrator scheme: the base joint
stepped exactly, the elbow by :func:`underactuated_env.integrator.elbow_substep` evaluated on
CasADi symbols. Two transcriptions share it:

* :class:`FreeTimeNLP`: ``N`` intervals of equal, free length ``T / N``, the input constant on
  each; minimise ``T``. This finds the minimum time ``T*`` (a local optimum: an upper bound on
  the true minimum).
* :class:`GridNLP`: ``n`` intervals of exactly the env's control period ``dt`` with ``u`` constant
  per period (the env's zero-order hold); minimise the control effort subject to landing on the
  goal at rest. Its solution, replayed by the env's integrator, lands on the goal.

Both bound ``|u| <= u_bound`` and ``|dq1|, |dq2| <= v_bound`` at every node and pin the final
state to ``(q1_goal, q2_goal, 0, 0)`` for a given representative of the goal angles (the caller
tries the neighbouring whole turns). ``state (4,): q1, q2, dq1, dq2`` [rad, rad/s] throughout.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from underactuated_env.integrator import elbow_substep

FloatArray = NDArray[np.float64]

IPOPT_OPTIONS: dict[str, Any] = {
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "print_time": False,
    "expand": True,
    "ipopt.max_iter": 400,
    "ipopt.tol": 1e-10,
    "ipopt.constr_viol_tol": 1e-10,
    "ipopt.mu_strategy": "adaptive",
}


def period_function(K: float, substeps: int) -> ca.Function:
    """``F(x (4,), u, h) -> x_next (4,)``: one interval of length ``h`` [s] with ``u`` [rad/s^2] held.

    The env's scheme (exact base, ``substeps`` Runge-Kutta-Nystrom substeps of the elbow) on CasADi SX.
    """
    x = ca.SX.sym("x", 4)
    u = ca.SX.sym("u")
    h = ca.SX.sym("h")
    q1, q2, dq1, dq2 = x[0], x[1], x[2], x[3]
    sub = h / substeps
    for i in range(substeps):
        q2, dq2 = elbow_substep(q2, dq2, dq1 + (i * sub) * u, u, K, sub, ca.sin, ca.cos)
    nxt = ca.vertcat(q1 + x[2] * h + 0.5 * u * h * h, q2, x[2] + u * h, dq2)
    return ca.Function("F", [x, u, h], [nxt])


@dataclass(frozen=True)
class Solution:
    """A solved transcription: ``T`` [s], inputs ``u (N,)`` [rad/s^2], node states ``x (N + 1, 4)``."""

    T: float
    u: FloatArray
    x: FloatArray
    success: bool
    """IPOPT's own verdict and the constraint violation below 1e-8."""


class _ShootingNLP:
    """Shared build and solve: decision vector ``[T?, U (N), X (4 (N + 1))]``, parameters ``x0, x_goal``."""

    def __init__(self, N: int, F: ca.Function, h: Any, T: Any | None, u_bound: float, v_bound: float) -> None:
        self.N = N
        U = ca.MX.sym("U", 1, N)
        X = ca.MX.sym("X", 4, N + 1)
        P = ca.MX.sym("P", 8)
        free = [T] if T is not None else []
        z = ca.vertcat(*free, ca.vec(U), ca.vec(X))
        nxt = F.map(N)(X[:, :N], U, h)
        g = ca.vertcat(ca.vec(X[:, 0] - P[:4]), ca.vec(X[:, 1:] - nxt), X[:, N] - P[4:])
        self._objective_inputs = (T, U, X)
        self._z, self._g, self._P = z, g, P
        self.n_free = len(free)
        self.u_bound, self.v_bound = u_bound, v_bound

    def _build(self, objective: Any, T_bounds: tuple[float, float] | None, expand: bool = True) -> None:
        """The IPOPT problem; ``expand``: to scalar expressions first (a slower build, faster solves)."""
        nlp = {"x": self._z, "p": self._P, "f": objective, "g": self._g}
        self._solver = ca.nlpsol("nlp", "ipopt", nlp, {**IPOPT_OPTIONS, "expand": expand})
        N = self.N
        lo_x = np.tile([-np.inf, -np.inf, -self.v_bound, -self.v_bound], N + 1)
        lo_x[:4] = -np.inf  # the start is pinned by an equality (and may be faster than the bound)
        lbz = [*([T_bounds[0]] if T_bounds else []), *np.full(N, -self.u_bound), *lo_x]
        ubz = [*([T_bounds[1]] if T_bounds else []), *np.full(N, self.u_bound), *(-lo_x)]
        self._lbz, self._ubz = np.array(lbz), np.array(ubz)

    def solve(self, x0: FloatArray, x_goal: FloatArray, T: float, u: FloatArray, x: FloatArray) -> Solution:
        """Solve from the guess ``T, u (N,), x (N + 1, 4)`` (clipped into the bounds)."""
        z0 = np.concatenate([[T] * self.n_free, np.clip(u, -self.u_bound, self.u_bound), x.reshape(-1)])
        z0 = np.clip(z0, self._lbz, self._ubz)
        res = self._solver(x0=z0, p=np.concatenate([x0, x_goal]), lbx=self._lbz, ubx=self._ubz, lbg=0.0, ubg=0.0)
        z = np.asarray(res["x"]).reshape(-1)
        violation = float(np.max(np.abs(np.asarray(res["g"])))) if self._g.numel() else 0.0
        ok = bool(self._solver.stats()["success"]) and violation < 1e-8
        T_out = float(z[0]) if self.n_free else T
        U = z[self.n_free : self.n_free + self.N]
        X = z[self.n_free + self.N :].reshape(self.N + 1, 4)
        return Solution(T_out, U.copy(), X.copy(), ok)


class FreeTimeNLP(_ShootingNLP):
    """Minimum time over ``N`` equal intervals of free length ``T / N``, ``T`` in ``T_bounds`` [s]."""

    def __init__(
        self,
        K: float,
        N: int,
        u_bound: float,
        v_bound: float,
        substeps: int,
        T_bounds: tuple[float, float],
    ) -> None:
        T = ca.MX.sym("T")
        super().__init__(N, period_function(K, substeps), T / N, T, u_bound, v_bound)
        self._build(T, T_bounds)


class GridNLP(_ShootingNLP):
    """``n`` periods of exactly ``dt`` [s], ``u`` constant per period; minimum ``sum(u^2) dt``.

    Not expanded: one is built per length, and the expansion (about 1 s at 120 periods) costs more than it
    saves on the one or two solves a length gets (the results agree to 1e-14 s)."""

    def __init__(self, K: float, n: int, dt: float, u_bound: float, v_bound: float, substeps: int) -> None:
        super().__init__(n, period_function(K, substeps), dt, None, u_bound, v_bound)
        U = self._objective_inputs[1]
        self._build(ca.sumsqr(U) * (dt / u_bound**2), None, expand=False)
