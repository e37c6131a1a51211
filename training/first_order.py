"""The first-order probe: what a policy does to the combination of errors no input moves to first order.

    python -m training.apg --probe ppo:agents/ppo/apg-carry/model.zip --horizon 10

At rest at the goal the reduced model's linearization cannot move ``c = (1 + K cos q2_goal) e1 + e2``
(:func:`invariant`); a policy that only exploits the linear part of the dynamics moves the errors and
leaves ``c`` where it was. :func:`probe` measures that on the near-goal suite for any policy the harness
loads.
"""

from __future__ import annotations

from typing import Any

__all__ = ["invariant", "probe"]


def invariant(e1: Any, e2: Any, goal_q2: Any, K: float) -> Any:
    """``c = (1 + K cos q2_goal) e1 + e2`` [rad]: what no input moves to first order, at rest near the goal.

    At rest the reduced model's linearization (:func:`controllers.nilpotent.linearization`) has
    ``B = (0, 0, 1, -(1 + K cos q2))`` and ``AB = (1, -(1 + K cos q2), 0, 0)``, and ``A^2 B = 0``:
    ``(1 + K cos q2, 1, 0, 0)`` is orthogonal to all of them (tested), so moving ``c`` takes loops, an
    effect of second order in their size. Arguments broadcast.
    """
    import numpy as np

    return (1.0 + K * np.cos(goal_q2)) * e1 + e2


def probe(spec: str, episodes: int = 200, seed: int = 0, horizon: float = 10.0) -> dict[str, float]:
    """What the policy ``spec`` (``ALGO:PATH`` or a baseline name) does to the first-order invariant on near goals.

    Runs ``episodes`` near-goal episodes (goals within 0.3 rad of a start at rest, the leaderboard's near
    suite, seeds from ``seed``) for ``horizon`` seconds on the native vector env and returns the median absolute
    angle errors and the median absolute invariant ``c = (1 + K cos q2_goal) e1 + e2`` at the start and the
    end, the median change of ``c`` and the correlation of its start and end values. A policy that only uses
    the linear part of the dynamics moves the errors but leaves ``c`` where it was.
    """
    import numpy as np

    from training.policies import load_policy
    from underactuated_env.dynamics import wrap_angle
    from underactuated_env.vector import Underactuated2RVectorEnv

    kwargs: dict[str, Any] = {"goal_range": 0.3, "init_velocity_range": 0.0, "terminate_on_success": False}
    env = Underactuated2RVectorEnv(episodes, **kwargs)
    policy = load_policy(spec, env._template)
    obs, _ = env.reset(seed=seed)
    K = env.K

    def errors() -> Any:
        return wrap_angle(env.state[:, :2] - env.goal)

    def c_of(e: Any) -> Any:
        return invariant(e[:, 0], e[:, 1], env.goal[:, 1], K)

    e0 = errors()
    c0 = c_of(e0)
    starts = np.ones(episodes, dtype=bool)
    for _ in range(max(1, round(horizon / env.dt))):
        action, _ = policy.predict(obs, episode_start=starts, deterministic=True)
        starts[:] = False
        obs, *_ = env.step(np.asarray(action, dtype=np.float32).reshape(episodes, 1))
    e1 = errors()
    c1 = c_of(e1)
    return {
        "median_abs_e1_start": float(np.median(np.abs(e0[:, 0]))),
        "median_abs_e2_start": float(np.median(np.abs(e0[:, 1]))),
        "median_abs_e1_end": float(np.median(np.abs(e1[:, 0]))),
        "median_abs_e2_end": float(np.median(np.abs(e1[:, 1]))),
        "median_abs_c_start": float(np.median(np.abs(c0))),
        "median_abs_c_end": float(np.median(np.abs(c1))),
        "median_abs_c_change": float(np.median(np.abs(c1 - c0))),
        "correlation_c_start_end": float(np.corrcoef(c0, c1)[0, 1]),
    }
