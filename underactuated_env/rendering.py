"""Drawing the arm, apart from the physics.

:class:`ArmRenderer` draws any state of the arm (and optionally the goal pose as a
ghost) into an ``(H, W, 3)`` uint8 frame with numpy alone, so frames can be made without
pygame and logged trajectories animated without an env. pygame is imported lazily, only
to show frames in a window (``render_mode="human"``); Pillow only to write GIFs.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from gymnasium.error import DependencyNotInstalled
from numpy.typing import ArrayLike, NDArray

from underactuated_env.io import atomic_path
from underactuated_env.params import ArmParameters

__all__ = ["ArmRenderer", "save_gif"]

_BACKGROUND = np.array([250, 250, 250], dtype=np.float64)
_LINK1 = np.array([40, 90, 170], dtype=np.float64)
_LINK2 = np.array([220, 110, 30], dtype=np.float64)
_GHOST = np.array([170, 170, 170], dtype=np.float64)
_JOINT = np.array([30, 30, 30], dtype=np.float64)


class ArmRenderer:
    """Rasterizes the arm seen from above (the plane of motion), base at the centre.

    Args:
        params: arm geometry; only the link lengths ``l1``, ``l2`` [m] are used.
        size: frame side [pixels].
    """

    def __init__(self, params: ArmParameters | None = None, size: int = 400) -> None:
        if size < 16:
            raise ValueError(f"size must be >= 16 pixels, got {size}")
        self.params = params or ArmParameters()
        self.size = int(size)
        reach = self.params.l1 + self.params.l2
        self._scale = 0.45 * self.size / reach  # pixels per metre
        ys, xs = np.mgrid[0 : self.size, 0 : self.size].astype(np.float64)
        self._px = xs - self.size / 2.0
        self._py = self.size / 2.0 - ys
        self._window: Any = None
        self._clock: Any = None

    def joint_positions(self, q1: float, q2: float) -> NDArray[np.float64]:
        """Base, elbow and tip positions ``(3, 2)`` [m] for joint angles ``q1, q2`` [rad]."""
        l1, l2 = self.params.l1, self.params.l2
        elbow = np.array([l1 * np.cos(q1), l1 * np.sin(q1)])
        tip = elbow + np.array([l2 * np.cos(q1 + q2), l2 * np.sin(q1 + q2)])
        return np.stack([np.zeros(2), elbow, tip])

    def _segment_mask(self, a: NDArray[np.float64], b: NDArray[np.float64], width: float) -> NDArray[np.float64]:
        """Soft coverage in [0, 1] of a thick segment from ``a`` to ``b`` (pixel coordinates)."""
        d = b - a
        length2 = float(d @ d) or 1e-12
        t = np.clip(((self._px - a[0]) * d[0] + (self._py - a[1]) * d[1]) / length2, 0.0, 1.0)
        dist = np.hypot(self._px - (a[0] + t * d[0]), self._py - (a[1] + t * d[1]))
        return np.clip(width / 2.0 + 0.5 - dist, 0.0, 1.0)

    def _disc_mask(self, c: NDArray[np.float64], radius: float) -> NDArray[np.float64]:
        dist = np.hypot(self._px - c[0], self._py - c[1])
        return np.clip(radius + 0.5 - dist, 0.0, 1.0)

    def draw(self, state: ArrayLike, goal: ArrayLike | None = None) -> NDArray[np.uint8]:
        """Frame ``(size, size, 3)`` uint8 of ``state (4,)`` (q1, q2, dq1, dq2); ``goal (2,)`` as a ghost."""
        s = np.asarray(state, dtype=np.float64).reshape(-1)
        if s.shape[0] < 2 or not np.all(np.isfinite(s[:2])):
            raise ValueError(f"state must hold finite q1, q2 first, got {s}")
        img = np.empty((self.size, self.size, 3))
        img[:] = _BACKGROUND
        width = max(3.0, self.size / 40.0)

        def paint(mask: NDArray[np.float64], colour: NDArray[np.float64]) -> None:
            img[:] = img * (1.0 - mask[..., None]) + colour * mask[..., None]

        if goal is not None:
            g = np.asarray(goal, dtype=np.float64).reshape(-1)
            pts = self.joint_positions(g[0], g[1]) * self._scale
            paint(self._segment_mask(pts[0], pts[1], width) * 0.6, _GHOST)
            paint(self._segment_mask(pts[1], pts[2], width) * 0.6, _GHOST)
        pts = self.joint_positions(s[0], s[1]) * self._scale
        paint(self._segment_mask(pts[0], pts[1], width), _LINK1)
        paint(self._segment_mask(pts[1], pts[2], width), _LINK2)
        paint(self._disc_mask(pts[0], width * 0.9), _JOINT)
        paint(self._disc_mask(pts[1], width * 0.7), _JOINT)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)

    def show(self, frame: NDArray[np.uint8], fps: float) -> None:
        """Display a frame in a pygame window (imported here, lazily)."""
        try:
            import pygame
        except ImportError as err:
            raise DependencyNotInstalled(
                'pygame is not installed; run `pip install "underactuated-env[render]"`'
            ) from err
        if self._window is None:
            pygame.init()
            pygame.display.init()
            self._window = pygame.display.set_mode((self.size, self.size))
            pygame.display.set_caption("Underactuated2R")
            self._clock = pygame.time.Clock()
        surface = pygame.surfarray.make_surface(np.transpose(frame, (1, 0, 2)))
        self._window.blit(surface, (0, 0))
        pygame.event.pump()
        pygame.display.flip()
        self._clock.tick(fps)

    def close(self) -> None:
        """Close the pygame window, if one was opened."""
        if self._window is not None:
            import pygame

            pygame.display.quit()
            pygame.quit()
            self._window = None


def save_gif(
    frames: Iterable[NDArray[np.uint8]] | Sequence[NDArray[np.uint8]], path: str | os.PathLike[str], fps: float
) -> None:
    """Write frames ``(H, W, 3)`` uint8 as an animated GIF, atomically (temp file, then rename).

    Needs Pillow (``pip install "underactuated-env[plots]"``).
    """
    try:
        from PIL import Image
    except ImportError as err:
        raise DependencyNotInstalled('Pillow is not installed; run `pip install "underactuated-env[plots]"`') from err
    images = [Image.fromarray(np.asarray(f, dtype=np.uint8)) for f in frames]
    if not images:
        raise ValueError("save_gif needs at least one frame")
    with atomic_path(path, suffix=".gif") as tmp:
        images[0].save(
            tmp, format="GIF", save_all=True, append_images=images[1:], duration=max(1, round(1000.0 / fps)), loop=0
        )
