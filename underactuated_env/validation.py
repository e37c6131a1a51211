"""Argument checks shared by the envs: each returns the clean value or raises ``ValueError`` naming the argument."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from underactuated_env import integrator

if TYPE_CHECKING:
    from underactuated_env.task import Task

MAX_SUBSTEPS = 10_000
"""Most integrator substeps one step may need (the env's constructor refuses settings that need more)."""

MIN_DT = 1e-6
"""Shortest control period [s] the env accepts (shorter ones only add rounding; ``1 / dt`` must stay finite)."""

__all__ = [
    "MAX_SUBSTEPS",
    "MIN_DT",
    "StepDisturbances",
    "action_array",
    "boolean",
    "check_seed",
    "check_step_bounds",
    "finite_vector",
    "nonnegative_finite",
    "nonnegative_int",
    "positive_finite",
    "real_number",
]


def real_number(name: str, value: Any, allowed: str) -> float:
    """``value`` as a float if it is a real number (int, float or a numpy one; not a bool, str or complex)."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be {allowed}, got {value!r} of type {type(value).__name__}")
    return float(value)


def positive_finite(name: str, value: Any) -> float:
    allowed = "a finite number > 0"
    v = real_number(name, value, allowed)
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return v


def nonnegative_finite(name: str, value: Any) -> float:
    allowed = "a finite number >= 0"
    v = real_number(name, value, allowed)
    if not math.isfinite(v) or v < 0:
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return v


def boolean(name: str, value: Any) -> bool:
    """``value`` if it is a real boolean (``True``/``False`` or a numpy bool); strings and numbers are refused."""
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be True or False, got {value!r} of type {type(value).__name__}")
    return bool(value)


def nonnegative_int(name: str, value: Any, maximum: int | None = None) -> int:
    """``value`` as an int if it is an integer (a Python or numpy one, not a bool) in ``[0, maximum]``."""
    allowed = "an int >= 0" if maximum is None else f"an int between 0 and {maximum}"
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
        raise ValueError(f"{name} must be {allowed}, got {value!r} of type {type(value).__name__}")
    if value < 0 or (maximum is not None and value > maximum):
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return int(value)


def check_seed(name: str, seed: Any) -> int | None:
    """``seed`` as an int if it is ``None`` or an integer >= 0 (a Python or numpy one, not a bool)."""
    if seed is None:
        return None
    if isinstance(seed, bool | np.bool_) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"{name} must be None or an int >= 0, got {seed!r} of type {type(seed).__name__}")
    return int(seed)


def action_array(name: str, value: Any) -> NDArray[np.float64]:
    """``value`` as a float64 array if it holds real numbers (ints or floats; not bools, strings or complex)."""
    raw = np.asarray(value) if not isinstance(value, str | bytes) else np.asarray(None)
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"{name} must hold real numbers, got {value!r} (dtype {raw.dtype})")
    return raw.astype(np.float64)


def finite_vector(name: str, value: Any, length: int) -> NDArray[np.float64]:
    raw = np.asarray(value) if not isinstance(value, str | bytes) else np.asarray(None)
    if raw.dtype.kind not in "iuf":  # bools, strings, complex and objects are not coordinates
        raise ValueError(f"{name} must be {length} finite numbers, got {value!r}")
    arr = raw.astype(np.float64)
    if arr.shape != (length,):
        raise ValueError(f"{name} must have shape ({length},), got shape {arr.shape}: {value!r}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr}")
    return arr.copy()


class StepDisturbances(Protocol):
    """What :func:`check_step_bounds` reads of the declared disturbances (:class:`underactuated_env.disturbances.
    Disturbances` has it all)."""

    @property
    def impulse_count(self) -> int: ...
    @property
    def impulse_magnitude(self) -> float:
        """[rad/s]"""

    @property
    def actuator_noise(self) -> float:
        """[rad/s^2]"""

    @property
    def plant_K_range(self) -> tuple[float, float] | None: ...
    @property
    def elbow_friction(self) -> float:
        """[1/s]"""


def check_step_bounds(K: float, dt: float, u_max: float, max_velocity: float, d: StepDisturbances, task: Task) -> None:
    """Refuse settings whose step could not be computed promptly or whose reward could overflow.

    The fastest state a step starts from is at the velocity bound; from there one period needs
    :func:`integrator.substeps_for` substeps (more with friction), at most :data:`MAX_SUBSTEPS`. The error names
    the argument that asks for too many: the arm's (``K``, ``dt``, ``u_max``, ``max_velocity``) if the plain arm
    already does, else the disturbance arguments that do (each alone, or together).
    """
    if dt < MIN_DT:
        raise ValueError(f"dt must be at least {MIN_DT:g} s, got {dt!r}")

    def substeps(impulses: bool, noise: bool, K_range: bool, friction: bool) -> float:
        # the fastest a step can start from: the bound, one period of input, and every impulse at once
        speed = max_velocity + u_max * dt + (d.impulse_count * d.impulse_magnitude if impulses else 0.0)
        u_abs = u_max + (10.0 * d.actuator_noise if noise else 0.0)  # the noise's far tail
        K_max = max(K, d.plant_K_range[1]) if K_range and d.plant_K_range else K
        with np.errstate(over="ignore", invalid="ignore"):
            phase = dt * float(integrator.phase_rate(speed, u_abs, K_max)) / integrator.PHASE_STEP
        return max(phase, d.elbow_friction * dt / 0.125 if friction else 0.0)

    n = substeps(True, True, True, True)
    if not n <= MAX_SUBSTEPS:
        if not substeps(False, False, False, False) <= MAX_SUBSTEPS:
            raise ValueError(
                f"K={K}, dt={dt}, u_max={u_max}, max_velocity={max_velocity} would need "
                f"{substeps(False, False, False, False):.3g} integrator substeps per step, more than {MAX_SUBSTEPS}: "
                "choose a smaller dt, u_max, max_velocity or K"
            )
        named = {
            f"impulse_magnitude={d.impulse_magnitude!r} (with impulse_count={d.impulse_count})": (
                True,
                False,
                False,
                False,
            ),
            f"actuator_noise={d.actuator_noise!r}": (False, True, False, False),
            f"plant_K_range={list(d.plant_K_range) if d.plant_K_range else None!r}": (False, False, True, False),
            f"elbow_friction={d.elbow_friction!r}": (False, False, False, True),
        }
        alone = [name for name, flags in named.items() if not substeps(*flags) <= MAX_SUBSTEPS]
        culprits = alone or [
            name for name, flags in named.items() if substeps(*flags) > substeps(False, False, False, False)
        ]
        raise ValueError(
            f"{' and '.join(culprits)} would need {n:.3g} integrator substeps per step on this arm "
            f"(K={K}, dt={dt}, u_max={u_max}, max_velocity={max_velocity}), more than {MAX_SUBSTEPS}: choose a smaller "
            + ("value" if len(culprits) == 1 else "value of one of them")
        )
    speed = max_velocity + u_max * dt + d.impulse_count * d.impulse_magnitude
    worst = (
        task.angle_weight * 2.0 * math.pi**2
        + task.velocity_weight * 2.0 * speed**2
        + task.action_weight
        + task.velocity_limit_penalty
        + task.success_bonus
    )
    if not worst < 1e300:
        raise ValueError(f"the reward weights make a step's reward overflow (|reward| up to {worst:g})")
