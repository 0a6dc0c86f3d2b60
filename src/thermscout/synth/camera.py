"""Camera motion: where the view window sits in the world at each frame.

The robot's motion is rendered as a global image translation (pan and translation look alike
for a distant scene; bobbing is vertical): the view's top-left corner moves over a larger world
image. Image content moves opposite to the view: ``shift = -(offset[i] - offset[i-1])``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# A still robot on its wheels still vibrates (fans, motors, wind): ~0.05-0.2 px RMS jitter.
JITTER_PX = 0.08
# Bobbing of a tracked or legged robot while driving: 0.5-3 px at 1-3 Hz on a 320-px sensor.
BOB_PX = 1.5
BOB_HZ = 1.6


@dataclass(frozen=True)
class Segment:
    """A stretch of motion: from ``t0_s`` to ``t1_s`` the view pans at ``vx, vy`` px/s."""

    t0_s: float
    t1_s: float
    vx_px_s: float
    vy_px_s: float = 0.0


@dataclass(frozen=True)
class Trajectory:
    offsets_xy: np.ndarray  # (n, 2) float64, view top-left in world pixels
    moving: np.ndarray  # (n,) bool

    def shifts_xy(self) -> np.ndarray:
        """Image motion since the previous frame (0 for frame 0)."""
        d = np.zeros_like(self.offsets_xy)
        d[1:] = -(self.offsets_xy[1:] - self.offsets_xy[:-1])
        return d


def trajectory(
    rng: np.random.Generator,
    n_frames: int,
    fps: float,
    *,
    start_xy: tuple[float, float],
    segments: tuple[Segment, ...] = (),
    jitter_px: float = JITTER_PX,
    bob_px: float = BOB_PX,
    bob_hz: float = BOB_HZ,
) -> Trajectory:
    """Offsets for a still camera with jitter, plus pans (with bobbing) during ``segments``.

    Velocity ramps in and out over 0.3 s so the robot accelerates like a vehicle would.
    """
    t = np.arange(n_frames) / fps
    vel = np.zeros((n_frames, 2))
    moving = np.zeros(n_frames, bool)
    ramp_s = 0.3
    drive = np.zeros(n_frames)  # 0..1: how much the robot is under way
    for seg in segments:
        inside = (t >= seg.t0_s) & (t < seg.t1_s)
        env = np.clip(np.minimum(t - seg.t0_s, seg.t1_s - t) / ramp_s, 0, 1) * inside
        vel[:, 0] += env * seg.vx_px_s
        vel[:, 1] += env * seg.vy_px_s
        drive = np.maximum(drive, env)
        moving |= env > 0
    pos = np.concatenate([[[0.0, 0.0]], np.cumsum(vel[:-1] / fps, axis=0)]) if n_frames else vel
    # frame i is "moving" when the robot drove between frame i-1 and frame i (or at frame i)
    moving[1:] |= drive[:-1] > 0
    # bobbing only while driving, fading in and out with the speed; phase runs continuously
    pos[:, 1] += bob_px * drive * np.sin(2 * np.pi * bob_hz * t)
    # jitter: an Ornstein-Uhlenbeck process (correlation time ~0.1 s), RMS jitter_px
    rho = np.exp(-1.0 / (0.1 * fps))
    jit = np.zeros((n_frames, 2))
    kicks = rng.standard_normal((n_frames, 2)) * jitter_px * np.sqrt(1 - rho * rho)
    if n_frames:
        jit[0] = rng.standard_normal(2) * jitter_px
    for i in range(1, n_frames):  # sequential by nature; n_frames steps of two floats
        jit[i] = rho * jit[i - 1] + kicks[i]
    offsets = pos + jit + np.asarray(start_xy, dtype=np.float64)
    return Trajectory(offsets, moving)
