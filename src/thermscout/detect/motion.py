"""Camera motion: global shift between frames, its compensation, and still/moving mode.

The shift is searched by phase correlation (``cv2.phaseCorrelate``) at reduced size, of the
whole images and of the images with the warm candidate blobs painted over, each refined to a
fraction of a pixel by one Lucas–Kanade step (the paper's Newton–Raphson alignment) summed over
the background only; the candidate that best aligns the background wins.  Between searches the
shift is tracked by Lucas–Kanade steps from the last one, checked by the background residual.
Shift convention: a scene point at p in the previous frame is at p + (dx, dy) in the current one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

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
# Two phase-correlation peaks closer than this (reduced pixels) are refined as one.
AGREE_PX = 0.5
# Tracking: a full search at least every SEARCH_EVERY frames, and whenever the tracked shift
# leaves a residual over TRACK_COST_RATIO × the recent ones (their running mean, weight
# COST_EMA) or its steps moved it more than TRACK_STEP_PX reduced pixels.
SEARCH_EVERY = 10
TRACK_COST_RATIO = 1.3
COST_EMA = 0.1
TRACK_STEP_PX = 1.0


@dataclass
class ShiftEstimator:
    """Global translation between consecutive motion images.

    Between full searches (phase correlation, ``search``) the shift is tracked: Lucas–Kanade
    steps from the last one.  A camera's motion changes little from frame to frame, so the
    track is kept while it leaves a background residual like the recent ones and its steps stay
    small; otherwise, and every ``search_every`` frames, the full search runs again.
    """

    side_px: int = SHIFT_SIDE_PX
    search_every: int = SEARCH_EVERY
    searches: int = 0  # full searches run (the other shifts were tracked)
    _window: np.ndarray | None = field(default=None, repr=False)
    _factor: int = 1
    _last: tuple[float, float] | None = None
    _cost: float = 0.0
    _since: int = 0
    _response: float = 0.0

    def reset(self) -> None:
        """Forget the tracked shift (a new stream, or frames lost)."""
        self._last, self._cost, self._since, self._response = None, 0.0, 0, 0.0

    def prepare(self, img: np.ndarray, exclude: np.ndarray | None) -> Reduced:
        """The reduced image of one frame and its warm-candidate mask (keep it for the next call)."""
        h, w = img.shape
        self._factor = max(1, int(round(max(h, w) / self.side_px)))
        f = self._factor
        small = img if f == 1 else cv2.resize(img, (w // f, h // f), interpolation=cv2.INTER_AREA)
        small = np.ascontiguousarray(small, dtype=np.float32)
        keep = None
        if exclude is not None and exclude.any():
            ex = exclude if f == 1 else cv2.resize(exclude, (w // f, h // f), interpolation=cv2.INTER_NEAREST)
            keep = cv2.dilate(ex.astype(np.uint8), np.ones((5, 5), np.uint8)) == 0
        if self._window is None or self._window.shape != small.shape:
            self._window = cv2.createHanningWindow((small.shape[1], small.shape[0]), cv2.CV_32F)
        # Each frame is the current one once and the previous one once: its gradients are made
        # here, once.
        gx = cv2.Scharr(small, cv2.CV_32F, 1, 0, scale=1.0 / 32.0)
        gy = cv2.Scharr(small, cv2.CV_32F, 0, 1, scale=1.0 / 32.0)
        return Reduced(small, keep, gx, gy, None if keep is None else keep.astype(np.float32))

    def shift(self, prev: Reduced, cur: Reduced) -> tuple[float, float, float]:
        """(dx, dy, response) in full-resolution pixels between two ``prepare`` results
        (``response``: that of the last full search's phase-correlation peak)."""
        tracked = best = None
        if self._last is not None:
            tracked = self._track(prev, cur, *self._last)
            due = self._since >= self.search_every
            if tracked is not None and not due and tracked[0] <= TRACK_COST_RATIO * self._cost + 1e-6:
                best = tracked
        if best is None:
            best = self.search(prev, cur)
            if best is not None:
                self._since, self._response = 0, best[3]
                if tracked is not None and tracked[0] < best[0]:  # the track may still be the better
                    best = tracked
        if best is None:
            self._last = None
            return 0.0, 0.0, 0.0
        cost, dx, dy = best[:3]
        self._since += 1
        self._cost = cost if self._last is None else (1.0 - COST_EMA) * self._cost + COST_EMA * cost
        self._last = (dx, dy)
        f = self._factor
        return dx * f, dy * f, self._response

    def _track(self, prev: Reduced, cur: Reduced, dx: float, dy: float) -> tuple[float, float, float, float] | None:
        """(cost, dx, dy, 0) of Lucas–Kanade steps from (dx, dy), or None if they moved far."""
        keep = _background(prev, cur, dx, dy)
        tx, ty = refine_shift(prev.img, cur.img, dx, dy, weights=keep, grads=(cur.gx, cur.gy), steps=2)
        if max(abs(tx - dx), abs(ty - dy)) > TRACK_STEP_PX:
            return None
        return _residual(prev.img, cur.img, tx, ty, _background(prev, cur, tx, ty)), tx, ty, 0.0

    def search(self, prev: Reduced, cur: Reduced) -> tuple[float, float, float, float] | None:
        """(cost, dx, dy, response) in reduced pixels by a full search, or None if no peak.

        Two candidates: phase correlation of the whole images, and of the images with the warm
        candidates painted over (in a plain scene a walking person can dominate the first;
        painted outlines that change between frames can bias the second). Each is refined by
        a Lucas–Kanade step over the background only, and the one that leaves the smaller
        background residual wins.
        """
        self.searches += 1
        h, w = cur.img.shape
        limit = 0.25 * min(h, w)  # farther than this the match is not a camera step (an FFC, a cut)
        starts = []
        pairs = [(prev.img, cur.img)]
        if prev.background is not None or cur.background is not None:
            pairs.append((_paint(prev.img, prev.background), _paint(cur.img, cur.background)))
        for a, b in pairs:
            (dx, dy), response = cv2.phaseCorrelate(a, b, self._window)
            if response >= MIN_RESPONSE and max(abs(dx), abs(dy)) < limit:
                starts.append((dx, dy, float(response)))
        if len(starts) == 2 and max(abs(starts[0][0] - starts[1][0]), abs(starts[0][1] - starts[1][1])) < AGREE_PX:
            starts = starts[:1]  # both land in one basin: one refinement reaches it
        best: tuple[float, float, float, float] | None = None
        for dx, dy, response in starts:
            keep = _background(prev, cur, dx, dy)
            dx, dy = refine_shift(prev.img, cur.img, dx, dy, weights=keep, grads=(cur.gx, cur.gy))
            if max(abs(dx), abs(dy)) >= limit:
                continue
            cost = _residual(prev.img, cur.img, dx, dy, _background(prev, cur, dx, dy))
            if best is None or cost < best[0]:
                best = (cost, dx, dy, response)
        return best


def _paint(img: np.ndarray, background: np.ndarray | None) -> np.ndarray:
    """``img`` with the warm candidates painted over by the background's median."""
    if background is None or not background.any():
        return img
    out = img.copy()
    out[~background] = median(img[background][::7])
    return out


def _residual(prev: np.ndarray, cur: np.ndarray, dx: float, dy: float, keep: np.ndarray | None) -> float:
    """Mean absolute difference over the background after aligning ``prev`` by the shift."""
    m = int(np.ceil(max(abs(dx), abs(dy)))) + 1
    diff = cv2.absdiff(cur, compensate(prev, dx, dy))[m:-m, m:-m]
    if diff.size == 0:
        return float("inf")
    if keep is not None:
        k = keep[m:-m, m:-m].view(np.uint8)
        if cv2.countNonZero(k):
            return float(cv2.mean(diff, mask=k)[0])
    return float(cv2.mean(diff)[0])


def _background(prev: Reduced, cur: Reduced, dx: float, dy: float) -> np.ndarray | None:
    """Pixels of the current image that are background in both frames (prev moved by the shift)."""
    keep = cur.background
    if prev.background is not None:
        moved = compensate(prev.weight, dx, dy) > 0.99
        keep = moved if keep is None else keep & moved
    return keep


class Reduced(NamedTuple):
    """A frame reduced for global-shift estimation; ``background`` is False on warm candidates,
    (``gx``, ``gy``) the image's gradients, ``weight`` the background as float32 (each frame's
    is warped by several trial shifts: converted once)."""

    img: np.ndarray
    background: np.ndarray | None
    gx: np.ndarray
    gy: np.ndarray
    weight: np.ndarray | None


def refine_shift(prev: np.ndarray, cur: np.ndarray, dx: float, dy: float, *, steps: int = 1,
                 weights: np.ndarray | None = None,
                 grads: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[float, float]:
    """Lucas–Kanade steps on one global translation, starting from (dx, dy); ``grads``, the Scharr
    gradients of ``cur`` (1/32 scale) if already at hand."""
    h, w = prev.shape
    margin = int(np.ceil(max(abs(dx), abs(dy)))) + 2
    if h <= 2 * margin + 4 or w <= 2 * margin + 4:
        return dx, dy
    inner = (slice(margin, h - margin), slice(margin, w - margin))
    if grads is None:
        grads = (cv2.Scharr(cur, cv2.CV_32F, 1, 0, scale=1.0 / 32.0), cv2.Scharr(cur, cv2.CV_32F, 0, 1, scale=1.0 / 32.0))
    gx, gy = np.ascontiguousarray(grads[0][inner]), np.ascontiguousarray(grads[1][inner])
    if weights is not None and weights[inner].any():
        keep = weights[inner].astype(np.float32)  # sum over the background only
        gx *= keep
        gy *= keep
    gx, gy = gx.ravel(), gy.ravel()
    # Sums of products as dot products (BLAS; far cheaper than element-wise product then sum).
    sxx, sxy, syy = float(gx @ gx), float(gx @ gy), float(gy @ gy)
    # Condition number of the symmetric 2×2 normal matrix from its eigenvalues (np.linalg.cond's
    # SVD costs more than the rest of this step).
    half_tr, det = 0.5 * (sxx + syy), sxx * syy - sxy * sxy
    root = float(np.sqrt(max(half_tr * half_tr - det, 0.0)))
    if half_tr - root <= 0.0 or (half_tr + root) / (half_tr - root) > 1e6:
        return dx, dy
    for _ in range(steps):
        it = np.ascontiguousarray(cur[inner] - compensate(prev, dx, dy)[inner]).ravel()
        bx, by = -float(gx @ it), -float(gy @ it)
        # cur ≈ warped(x − e) ≈ warped − e·∇cur, so e solves A e = −Σ ∇cur · (cur − warped)
        # (2×2, by Cramer's rule: np.linalg.solve's overhead is most of this step's time).
        ddx, ddy = (syy * bx - sxy * by) / det, (sxx * by - sxy * bx) / det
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
