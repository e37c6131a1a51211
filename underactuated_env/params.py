"""Physical parameters of the horizontal 2R arm with a passive elbow.

The reduced (partially feedback-linearized) model depends on the arm only through

    K = m2 * l1 * d2 / (I2 + m2 * d2**2)        [dimensionless]

(De Luca, Mattone and Oriolo 1996, Sect. 4). The full torque-level model in
:mod:`underactuated_env.dynamics` uses every field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

__all__ = ["DEFAULT_K", "ArmParameters"]

DEFAULT_K = 0.5
"""The paper's value of K (Sect. 4.3)."""


MAX_K = 1e6
"""Largest coupling constant :meth:`ArmParameters.from_K` realizes (link 2's centre of mass moves to l1 / 2K)."""


@dataclass(frozen=True)
class ArmParameters:
    """Link masses [kg], lengths [m], centre-of-mass distances [m] and inertias [kg m^2].

    ``d1``/``d2`` are the distances from each joint axis to its link's centre of mass and
    ``I1``/``I2`` the links' barycentric inertias about the vertical axis. The default
    values give K = 0.5, the paper's value.
    """

    m1: float = 1.0
    m2: float = 1.0
    l1: float = 1.0
    l2: float = 1.0
    d1: float = 0.5
    d2: float = 0.5
    I1: float = 1.0 / 12.0
    I2: float = 0.75

    def __post_init__(self) -> None:
        for field in fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                raise ValueError(f"ArmParameters.{field.name} must be a finite number, got {value!r}")
            if field.name in ("I1", "I2", "d1"):
                if value < 0:
                    raise ValueError(f"ArmParameters.{field.name} must be >= 0, got {value!r}")
            elif value <= 0:
                raise ValueError(f"ArmParameters.{field.name} must be > 0, got {value!r}")

    @property
    def K(self) -> float:
        """Coupling constant K = m2 l1 d2 / (I2 + m2 d2^2) of the reduced model."""
        return self.m2 * self.l1 * self.d2 / (self.I2 + self.m2 * self.d2**2)

    @classmethod
    def from_K(cls, K: float) -> ArmParameters:
        """A physically valid arm (all inertias >= 0) whose coupling constant is ``K``.

        Keeps the default masses and lengths and solves for ``I2``; when K >= l1/d2 (which
        would need a negative inertia) the centre of mass of link 2 is moved inward to
        ``d2 = l1 / (2K)`` instead.
        """
        if isinstance(K, bool) or not isinstance(K, int | float) or not math.isfinite(K) or K <= 0:
            raise ValueError(f"K must be a finite number > 0, got {K!r}")
        if not K <= MAX_K:
            raise ValueError(
                f"K must be at most {MAX_K:g} (an arm with a larger K is not realizable in floats), got {K!r}"
            )
        base = cls()
        d2 = base.d2 if K < base.l1 / base.d2 else base.l1 / (2.0 * K)
        I2 = base.m2 * d2 * (base.l1 / K - d2)
        return cls(m1=base.m1, m2=base.m2, l1=base.l1, l2=base.l2, d1=base.d1, d2=d2, I1=base.I1, I2=I2)
