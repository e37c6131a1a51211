"""How far one step of the integrator's default substep rule is from the exact ZOH step, by K and dt.

    python -m benchmarks.audit_integrator [--states 20000] [--seed 0] [--confirm 3]
    python -m benchmarks.audit_integrator --rules [--states 20000] [--seed 0]

For each coupling ``K`` and control period ``dt`` of the grid, ``--states`` random states (angles uniform,
both joint speeds uniform up to 10 rad/s, a fifth of them slow, ``|u| <= 10`` with a quarter at the bound)
are stepped once by :func:`underactuated_env.integrator.step` with its own substep rule, and compared
with the same scheme at four times the substeps (converged far below the figures printed). The
``--confirm`` worst states of each cell are stepped again by ``solve_ivp(DOP853, rtol=atol=1e-12)``, the
tests' independent reference, and the largest of those errors is printed too. The tests hold the rule to
1e-9 rad per step at dt = 0.025 s on their own samples; this prints where, across the grid, it holds.

``--rules`` asks what other substep rules would cost. For every state of every cell it finds the fewest
substeps that keep the step within 1e-9 of the same scheme at 64 substeps; then, for each candidate rate
``omega`` and exponent ``p`` of the rule ``n = ceil((dt omega / theta)^p)``, it picks the largest
``theta`` under which no state of any cell gets fewer than it needs, and prints the mean substeps that rule
takes in each cell (``p = 7/6``: a step of ``n`` substeps of a 6th-order scheme errs like ``n^-6``).
"""

from __future__ import annotations

import argparse

import numpy as np
from scipy.integrate import solve_ivp

from underactuated_env import dynamics, integrator

K_GRID = (0.1, 0.5, 1.0, 2.0, 5.0, 10.0)
DT_GRID = (0.01, 0.025, 0.1)
MAX_SPEED = 10.0
U_MAX = 10.0


def random_cases(rng: np.random.Generator, m: int) -> tuple[np.ndarray, np.ndarray]:
    """``m`` states ``(m, 4)`` and inputs ``(m,)`` [rad/s^2] spread over the operating range."""
    speed = rng.uniform(0.0, MAX_SPEED, (m, 1))
    speed[: m // 5] *= 0.05
    states = np.column_stack([rng.uniform(-np.pi, np.pi, (m, 2)), rng.uniform(-1.0, 1.0, (m, 2)) * speed])
    u = rng.choice([-1.0, 1.0], m) * rng.uniform(0.0, U_MAX, m)
    u[: m // 4] = np.sign(u[: m // 4]) * U_MAX
    return states, u


def dop853_step(state: np.ndarray, u: float, K: float, dt: float) -> np.ndarray:
    sol = solve_ivp(
        lambda _t, y: dynamics.reduced_rhs(y, u, K), (0.0, dt), state, method="DOP853", rtol=1e-12, atol=1e-12
    )
    return np.asarray(sol.y[:, -1])


RULES = {
    "today: max(1, K) max(|w|, |dq2|) + 2 sqrt(K |u|)": lambda K, w, v, au: (
        max(1.0, K) * np.maximum(w, v) + 2.0 * np.sqrt(K * au)
    ),
    "|dq2| + sqrt(K) |w| + sqrt(K |u|)": lambda K, w, v, au: v + np.sqrt(K) * w + np.sqrt(K * au),
    "|dq2| + sqrt(K (w^2 + |u|))": lambda K, w, v, au: v + np.sqrt(K * (w * w + au)),
}
"""Candidate rates [rad/s] from ``K``, the base's largest speed ``w``, the elbow's speed and ``|u|``."""


def rule_study(rng: np.random.Generator, states: int, tol: float = 1e-9) -> None:
    cells = []
    for K in K_GRID:
        for dt in DT_GRID:
            s, u = random_cases(rng, states)
            ref = integrator.step(s, u, K, dt, substeps=64)
            err = np.stack(
                [np.max(np.abs(integrator.step(s, u, K, dt, substeps=n) - ref), axis=1) for n in range(1, 17)]
            )
            ok = err <= tol
            need = np.where(ok.any(0), ok.argmax(0) + 1, 0)  # 0: more than 16, left out
            w, v, au = np.abs(s[:, 2]) + np.abs(u) * dt, np.abs(s[:, 3]), np.abs(u)
            cells.append((K, dt, w, v, au, need))
    print(f"fewest substeps within {tol:g} (mean per cell; cells K x dt = {DT_GRID}):")
    print("  needed: " + " ".join(f"{c[5][c[5] > 0].mean():.2f}" for c in cells))
    shipped = [np.mean(integrator.substeps_for(np.maximum(w, v), au, dt, K)) for K, dt, w, v, au, _ in cells]
    print(f"  the rule as shipped (theta = {integrator.PHASE_STEP}): " + " ".join(f"{m:.2f}" for m in shipped))
    for name, rate in RULES.items():
        for p in (1.0, 7.0 / 6.0):
            x = [dt * rate(K, w, v, au) for K, dt, w, v, au, _ in cells]
            limits = [
                np.min(xi[n > 1] / (n[n > 1] - 1.0) ** (1.0 / p), initial=np.inf)
                for xi, (*_, n) in zip(x, cells, strict=True)
            ]
            theta = 0.999 * min(limits)
            means = [np.maximum(1.0, np.ceil((xi / theta) ** p)).mean() for xi in x]
            print(f"  {name}, p = {p:.3g}, theta = {theta:.3f}: " + " ".join(f"{m:.2f}" for m in means))


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.audit_integrator",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--states", type=int, default=20000, help="random states per (K, dt) cell")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--confirm", type=int, default=3, help="worst states per cell re-checked with DOP853")
    parser.add_argument("--rules", action="store_true", help="what other substep rules would cost (see above)")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    if args.rules:
        rule_study(rng, args.states)
        return
    print(f"integrator: {integrator.backend()}; {args.states} states per cell, seed {args.seed}\n")
    print("| K | dt [s] | mean substeps | worst error (4x substeps) | worst error (DOP853) | worst state, u |")
    print(
        "|--:|-------:|--------------:|--------------------------:|---------------------:|------------------------------|"
    )
    for K in K_GRID:
        for dt in DT_GRID:
            s, u = random_cases(rng, args.states)
            speed = np.maximum(np.abs(s[:, 2]) + np.abs(u) * dt, np.abs(s[:, 3]))
            n = integrator.substeps_for(speed, np.abs(u), dt, K)
            ours = integrator.step(s, u, K, dt)
            err = np.max(np.abs(ours - integrator.step(s, u, K, dt, substeps=4 * n)), axis=1)
            worst = np.argsort(err)[::-1][: args.confirm]
            exact = max(float(np.max(np.abs(ours[i] - dop853_step(s[i], float(u[i]), K, dt)))) for i in worst)
            i = worst[0]
            where = ", ".join(f"{x:.2f}" for x in s[i]) + f"; {u[i]:.1f}"
            print(f"| {K:g} | {dt:g} | {n.mean():.2f} | {err[i]:.1e} | {exact:.1e} | {where} |")


if __name__ == "__main__":
    main()
