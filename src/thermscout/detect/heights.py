"""How tall a person stands at each image row of a still camera, learned from the walkers it saw.

Over flat ground a pinhole camera sees a standing person whose feet are at image row v with a
box about h = k (v - v0) pixels tall: v0 is the horizon's row and k the person's height over the
camera's (the synthetic scenes' truth fits this within 2-4 %, a real crowd's spread of heights
within some 10 %).  The fit comes from people who walk alone in view (``MergeKeeper.walkers``):
they cover many rows, and a seated person or a warm fixture is no sample.

From a camera above head height (k < 1) all of a person lies below the horizon: a blob that
ends above it (a lit window on a facade) is no one on that ground, unless it moves.
A farther person's head shows above a nearer one's,
and the two make one blob too tall for its bottom row: ``cut`` parts it into the near person
(the expected height up from the bottom row) and the far one (from the top row down by the
height that a person whose head is there has, k (t - v0) / (1 - k); at least as wide as the
walkers were for their height, since above the near one's head only the far one's head and chest
show, their arms and legs lie in the rows the two share).  A person lying,
crouching or half hidden is shorter than expected, never taller, so only a blob STACK_RATIO
times too tall is cut.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from thermscout.detect.fusion import Blob, clip
from thermscout.detect.occlusion import UPRIGHT  # samples: boxes as upright as a standing person

# Samples (foot row, height) kept, and how many before a fit; refit every FIT_EVERY frames.
MAX_SAMPLES = 900
MIN_SAMPLES = 120
FIT_EVERY = 15
# A fit keeps the samples within FIT_TOL of it (relative height), and is used when at least
# FIT_KEEP of them are, over foot rows spanning MIN_SPAN of the image height.
FIT_TOL = 0.1
FIT_KEEP = 0.5
MIN_SPAN = 0.15
# The camera above head height, by this much at least (k at most K_MAX), and people no smaller
# than MIN_HEIGHT_PX where the split is tried.
K_MAX = 0.85
MIN_HEIGHT_PX = 12
# A blob this many times the expected height of its bottom row is two people, one above the
# other (more than MAX_RATIO: something else); the far one shows at least REST_FRAC of their own
# expected height above the near one's head.
STACK_RATIO = 1.3
MAX_RATIO = 2.5
REST_FRAC = 0.25
# A blob whose bottom row lies this share of the image height above the horizon has no ground
# under it (``groundless``).
HORIZON_MARGIN = 0.05


class HeightModel:
    """The row-to-height fit of a still camera (module docstring); ``reset`` when it moves."""

    def __init__(self) -> None:
        self._samples: deque[tuple[float, float, float]] = deque(maxlen=MAX_SAMPLES)
        self.reset()

    def reset(self) -> None:
        self._samples.clear()
        self._since = 0
        self.fit: tuple[float, float] | None = None  # (k, v0)
        self._rows = (0.0, 0.0)  # foot rows the fit has seen
        self.aspect = 0.0  # the fitted walkers' median width over height

    def learn(self, boxes: list[np.ndarray], shape: tuple[int, int]) -> None:
        """Add the boxes (x, y, w, h) of people seen walking alone in a frame of ``shape``
        (H, W); boxes cut by the frame's edge give no sample."""
        h_img, w_img = shape
        for x, y, w, h in boxes:
            if h >= UPRIGHT * w and y > 1 and y + h < h_img - 1 and x > 1 and x + w < w_img - 1:
                self._samples.append((float(y + h), float(h), float(w)))
        self._since += 1
        if self._since >= FIT_EVERY and len(self._samples) >= MIN_SAMPLES:
            self._since = 0
            self._refit(h_img)

    def _refit(self, h_img: int) -> None:
        a = np.array(self._samples)
        foot, h, w = a[:, 0], a[:, 1], a[:, 2]
        keep = np.ones(len(a), bool)
        k = v0 = 0.0
        # Least squares, then again on the samples near it: merged pairs (too tall) and people
        # whose feet are hidden (too short) fall out.  (NumPy: a few hundred points.)
        for _ in range(4):
            if keep.sum() < 2 or np.ptp(foot[keep]) == 0:
                self.fit = None
                return
            slope, icpt = np.polyfit(foot[keep], h[keep], 1)
            k, v0 = float(slope), float(-icpt / slope) if slope else 0.0
            keep = np.abs(h - (slope * foot + icpt)) <= FIT_TOL * h
        ok = (0.0 < k <= K_MAX and keep.mean() >= FIT_KEEP
              and np.ptp(foot[keep]) >= MIN_SPAN * h_img)
        self.fit = (k, v0) if ok else None
        self._rows = (float(foot[keep].min()), float(foot[keep].max())) if ok else (0.0, 0.0)
        self.aspect = float(np.median(w[keep] / h[keep])) if ok else 0.0

    def height(self, foot: float) -> float | None:
        """Expected height (px) of a person whose feet are at row ``foot``; None without a fit
        or farther from the rows it has seen than one expected height."""
        if self.fit is None:
            return None
        k, v0 = self.fit
        e = k * (foot - v0)
        lo, hi = self._rows
        return e if e > 0 and lo - e <= foot <= hi + e else None

    def whole(self, foot: float, tall: float) -> bool:
        """Is a box ``tall`` pixels high with its bottom at row ``foot`` within FIT_TOL of the
        height of a person standing there (seen whole, feet included)?  False without a fit."""
        e = self.height(foot)
        return e is not None and abs(tall - e) <= FIT_TOL * e

    def groundless(self, box: tuple[int, int, int, int], h_img: int) -> bool:
        """Does ``box`` (x, y, w, h) end above the horizon (by HORIZON_MARGIN of ``h_img``)?
        From a camera above head height every part of a person on the ground lies below it, the
        head included: such a blob stands on nothing the walkers walked on (a lit window, a
        lamp).  False without a fit."""
        return self.fit is not None and box[1] + box[3] < self.fit[1] - HORIZON_MARGIN * h_img

    def height_below(self, top: float) -> float | None:
        """Expected height of a person whose head is at row ``top`` (None without a fit)."""
        if self.fit is None:
            return None
        k, v0 = self.fit
        e = k * (top - v0) / (1.0 - k)
        return e if e > 0 else None

    def cut(self, b: Blob, shape: tuple[int, int]) -> list[Blob] | None:
        """The far and the near person of blob ``b`` (in a frame of ``shape``, H x W) when it is
        too tall for its bottom row (module docstring); None to keep it whole.  A blob the
        frame's top or bottom edge cuts is kept: its head or feet are out of view."""
        x, y, w, h = b.box_xywh
        if self.fit is None or y <= 0 or y + h >= shape[0]:
            return None
        near = self.height(y + h)
        if near is None or near < MIN_HEIGHT_PX or w > h or not STACK_RATIO * near <= h <= MAX_RATIO * near:
            return None
        far = self.height_below(y)
        if far is None or far < MIN_HEIGHT_PX:
            return None
        head = h - int(round(near))  # the near person's head row in the crop
        if head < REST_FRAC * far:
            return None
        cols = np.flatnonzero(b.mask[:head].any(axis=0))
        if len(cols) == 0:
            return None
        c0, c1 = int(cols[0]), int(cols[-1]) + 1
        grow = int(round(self.aspect * far)) - (c1 - c0)
        if grow > 0:
            c0, c1 = max(0, c0 - grow // 2), min(w, c1 + grow - grow // 2)
        high = clip(b, (x + c0, y, c1 - c0, min(h, int(round(far)))))
        low = clip(b, (x, y + head, w, h - head))
        return [high, low] if high is not None and low is not None else None
