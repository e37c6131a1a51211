"""Rendering: frames, the human window (headless), RecordVideo, GIFs, missing pygame."""

from __future__ import annotations

import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import DependencyNotInstalled

import underactuated_env  # noqa: F401
from underactuated_env import ArmParameters, ArmRenderer, save_gif


def test_rgb_array_frame_shape_and_content() -> None:
    env = gym.make("Underactuated2R-v0", render_mode="rgb_array")
    env.reset(seed=0, options={"state": [0.0, 0.0, 0.0, 0.0], "goal": [np.pi / 2, 0.0]})
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    h, w, _ = frame.shape
    # arm straight along +x: pixels right of the base are link-coloured, the ghost points up (+y)
    right = frame[h // 2, int(w * 0.75)]
    up = frame[int(h * 0.25), w // 2]
    background = frame[5, 5]
    assert not np.array_equal(right, background)
    assert not np.array_equal(up, background) and np.ptp(up.astype(int)) < 10  # grey ghost


def test_frame_follows_state() -> None:
    r = ArmRenderer(ArmParameters(), size=120)
    a = r.draw([0.0, 0.0, 0.0, 0.0])
    b = r.draw([1.0, 0.5, 0.0, 0.0])
    assert a.shape == (120, 120, 3)
    assert np.mean(a != b) > 0.01


def test_renderer_rejects_bad_state() -> None:
    with pytest.raises(ValueError, match="state"):
        ArmRenderer(size=64).draw([np.nan, 0.0, 0.0, 0.0])


def test_human_mode_headless() -> None:
    env = gym.make("Underactuated2R-v0", render_mode="human")
    env.reset(seed=0)
    env.step(env.action_space.sample())
    assert env.render() is None
    env.close()


def test_human_mode_without_pygame_raises_dependency_not_installed(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pygame", None)
    env = gym.make("Underactuated2R-v0", render_mode="human")
    with pytest.raises(DependencyNotInstalled, match="pygame"):
        env.reset(seed=0)


def test_record_video_wrapper(tmp_path: Path) -> None:
    env = gym.make("Underactuated2R-v0", render_mode="rgb_array", max_episode_steps=20)
    env = gym.wrappers.RecordVideo(env, str(tmp_path / "videos"), episode_trigger=lambda e: True, disable_logger=True)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        done = terminated or truncated
    env.close()
    videos = list((tmp_path / "videos").glob("*.mp4"))
    assert videos and videos[0].stat().st_size > 1000


def test_gif_of_logged_trajectory_without_env(tmp_path: Path) -> None:
    r = ArmRenderer(size=64)
    states = np.stack([np.linspace(0, 1, 5), np.linspace(0, -1, 5), np.zeros(5), np.zeros(5)], axis=1)
    path = tmp_path / "sub" / "traj.gif"
    save_gif((r.draw(s, goal=[0.0, 0.0]) for s in states), path, fps=10)
    from PIL import Image

    with Image.open(path) as img:
        assert img.n_frames == 5
    assert [p.name for p in path.parent.iterdir()] == ["traj.gif"]  # no temp file left


def test_failed_gif_write_leaves_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from PIL import Image

    path = tmp_path / "bad.gif"
    with pytest.raises(ValueError, match="at least one frame"):
        save_gif([], path, fps=10)

    def broken_save(self: object, *args: object, **kwargs: object) -> None:
        with open(str(args[0]), "wb") as f:
            f.write(b"GIF89a half")  # a half-written file ...
        raise OSError("disk full")  # ... then a failure

    monkeypatch.setattr(Image.Image, "save", broken_save)
    with pytest.raises(OSError, match="disk full"):
        save_gif([np.zeros((8, 8, 3), dtype=np.uint8)], path, fps=10)
    assert list(tmp_path.iterdir()) == []  # neither the target nor a temp file
