"""Camera motion: global shift between frames, its compensation, and still/moving mode.

The shift is measured by phase correlation (``cv2.phaseCorrelate``) at reduced size, with the
warm candidate blobs painted over by the background first: in a plain thermal scene a walking
person is often the strongest structure and would otherwise be taken for the camera's motion.
One Lucas–Kanade step over the whole background (the paper's Newton–Raphson alignment) then
refines the estimate to a fraction of a pixel.  Shift convention: a scene point at p in the
previous frame is at p + (dx, dy) in the current one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from thermscout.detect.working import median

# Mode hysteresis: enter "moving" above ENTER px/frame, leave below LEAVE px/frame; each change
# needs the condition on this many consecutive frames.
MOVING_ENTER_PX = 0.5
MOVING_LEAVE_PX = 0.2
ENTER_FRAMES = 2
LEAVE_FRAMES = 5
# A phase-correlation peak weaker than this means the background has no usable structure.
MIN_RESPONSE = 0.05
# Phase correlation size: the longer side is brought to about this many pixels.
SHIFT_SIDE_PX = 192


@dataclass
class ShiftEstimator:
    """Global translation between consecutive motion images."""

    side_px: int = SHIFT_SIDE_PX
    _window: np.ndarray | None = field(default=None, repr=False)
    _factor: int = 1

    def prepare(self, img: np.ndarray, exclude: np.ndarray | None) -> np.ndarray:
        """The reduced, background-only image of one frame (keep it for the next call)."""
        h, w = img.shape
        self._factor = max(1, int(round(max(h, w) / self.side_px)))
        f = self._factor
        small = img if f == 1 else cv2.resize(img, (w // f, h // f), interpolation=cv2.INTER_AREA)
        small = np.ascontiguousarray(small, dtype=np.float32)
        if exclude is not None and exclude.any():
            ex = exclude if f == 1 else cv2.resize(exclude, (w // f, h // f), interpolation=cv2.INTER_NEAREST)
            ex = cv2.dilate(ex, np.ones((5, 5), np.uint8)) > 0
            if (~ex).any():
                small = small.copy()
                small[ex] = median(small[~ex][::7])
        if self._window is None or self._window.shape != small.shape:
            self._window = cv2.createHanningWindow((small.shape[1], small.shape[0]), cv2.CV_32F)
        return small

    def shift(self, prev_small: np.ndarray, cur_small: np.ndarray) -> tuple[float, float, float]:
        """(dx, dy, response) in full-resolution pixels between two ``prepare`` results."""
        (dx, dy), response = cv2.phaseCorrelate(prev_small, cur_small, self._window)
        if response < MIN_RESPONSE:
            return 0.0, 0.0, float(response)
        dx, dy = refine_shift(prev_small, cur_small, dx, dy)
        f = self._factor
        return dx * f, dy * f, float(response)


def refine_shift(prev: np.ndarray, cur: np.ndarray, dx: float, dy: float, *, steps: int = 1) -> tuple[float, float]:
    """Lucas–Kanade steps on one global translation, starting from (dx, dy)."""
    h, w = prev.shape
    margin = int(np.ceil(max(abs(dx), abs(dy)))) + 2
    if h <= 2 * margin + 4 or w <= 2 * margin + 4:
        return dx, dy
    inner = (slice(margin, h - margin), slice(margin, w - margin))
    gx = cv2.Scharr(cur, cv2.CV_32F, 1, 0, scale=1.0 / 32.0)[inner]
    gy = cv2.Scharr(cur, cv2.CV_32F, 0, 1, scale=1.0 / 32.0)[inner]
    a = np.array([[float((gx * gx).sum()), float((gx * gy).sum())],
                  [float((gx * gy).sum()), float((gy * gy).sum())]])
    # Condition number of the symmetric 2×2 normal matrix from its eigenvalues (np.linalg.cond's
    # SVD costs more than the rest of this step).
    half_tr, det = 0.5 * (a[0, 0] + a[1, 1]), a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
    root = float(np.sqrt(max(half_tr * half_tr - det, 0.0)))
    if half_tr - root <= 0.0 or (half_tr + root) / (half_tr - root) > 1e6:
        return dx, dy
    for _ in range(steps):
        warped = compensate(prev, dx, dy)[inner]
        it = cur[inner] - warped
        b = -np.array([float((gx * it).sum()), float((gy * it).sum())])
        # cur ≈ warped(x − e) ≈ warped − e·∇cur, so e solves A e = −Σ ∇cur · (cur − warped).
        ddx, ddy = np.linalg.solve(a, b)
        dx, dy = dx + ddx, dy + ddy
        if abs(ddx) + abs(ddy) < 0.01:
            break
    return float(dx), float(dy)


def compensate(prev: np.ndarray, dx: float, dy: float) -> np.ndarray:
    """The previous frame moved by (dx, dy), i.e. aligned to the current frame."""
    m = np.float32([[1, 0, dx], [0, 1, dy]])
    return cv2.warpAffine(prev, m, (prev.shape[1], prev.shape[0]), flags=cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_REPLICATE)


def valid_mask(shape: tuple[int, int], dx: float, dy: float, *, margin: int = 0) -> np.ndarray | None:
    """uint8 mask (255 where both frames saw the scene) after a shift, or None if nothing was lost.

    ``margin`` more pixels are dropped on each uncovered side (the reach of a filter window).
    """
    bx = int(np.ceil(abs(dx))) + margin if abs(dx) > 1e-3 else 0
    by = int(np.ceil(abs(dy))) + margin if abs(dy) > 1e-3 else 0
    if bx == 0 and by == 0:
        return None
    h, w = shape
    m = np.zeros(shape, np.uint8)
    x0, x1 = (bx, w) if dx > 0 else (0, w - bx)
    y0, y1 = (by, h) if dy > 0 else (0, h - by)
    m[y0:y1, x0:x1] = 255
    return m


@dataclass
class ModeSwitch:
    """Still/moving with hysteresis from the measured camera shift, or as the caller says."""

    enter_px: float = MOVING_ENTER_PX
    leave_px: float = MOVING_LEAVE_PX
    enter_frames: int = ENTER_FRAMES
    leave_frames: int = LEAVE_FRAMES
    mode: str = "still"
    _run: int = 0

    def update(self, shift_px: float | None, moving: bool | None = None) -> str:
        if moving is not None:  # odometry wins
            self.mode, self._run = ("moving" if moving else "still"), 0
            return self.mode
        if shift_px is None:
            return self.mode
        if self.mode == "still":
            self._run = self._run + 1 if shift_px > self.enter_px else 0
            if self._run >= self.enter_frames:
                self.mode, self._run = "moving", 0
        else:
            self._run = self._run + 1 if shift_px < self.leave_px else 0
            if self._run >= self.leave_frames:
                self.mode, self._run = "still", 0
        return self.mode

    def reset(self) -> None:
        self.mode, self._run = "still", 0
