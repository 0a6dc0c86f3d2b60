"""A scale prior: how large a person looks, from the camera's pose over flat ground.

A camera ``height_m`` above the ground, tilted down by ``pitch_deg`` (90 = straight down), with
focal length ``focal_px`` sees the ground point of image row v along a ray depressed by
α = pitch + atan((v − c_y) / f), at range R = height / sin α.  A standing person whose feet are
there shows a box of about W × (H cos α + D sin α) metres (shoulder width, height foreshortened
by the view from above, body depth), so √(w·h) ≈ f / R · √(W (H cos α + D sin α)) pixels.

Warm blobs far larger than that (cars, roofs, road patches) or far smaller (a warm stone) are
not a person at that place: their score is capped under the operating point.  The window is
wide (the blob of a person is its warm core, people sit, crouch, lie or are half hidden), so it
rejects what cannot be a person, not what looks unusual.

The box's bottom row is read as the feet and its top row as the head; a size either reading
explains is plausible.  Where the feet are hidden (a person behind a low wall, in rubble) the
bottom row lies nearer the horizon and alone would read the person as too far, hence too large;
the head still gives their distance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from thermscout.errors import ConfigError

# A standing adult: shoulder width, height, depth (metres).
BODY_W_M, BODY_H_M, BODY_D_M = 0.5, 1.7, 0.3
# Blobs with √(w·h) outside [SIZE_LO, SIZE_HI] × the expected size score at most SIZE_CAP.  The
# lower bound only rejects specks smaller than a head and shoulders (a victim half buried still
# counts); on the HIT-UAV train split F did not change between 0.25 and 0.6, nor between upper
# bounds 2.0 and 2.4 (3.0 let cars through).
SIZE_LO, SIZE_HI = 0.25, 2.4
SIZE_CAP = 0.3
# Rays less depressed than this meet the ground too far away (or not at all): no prior there.
MIN_DEPRESSION_DEG = 2.0


@dataclass(frozen=True)
class GroundView:
    """Camera pose over flat ground: ``height_m`` above it, ``pitch_deg`` below the horizon,
    ``focal_px`` focal length in pixels (principal point at the image centre)."""

    height_m: float
    pitch_deg: float
    focal_px: float

    def __post_init__(self) -> None:
        for name, v, lo, hi in (("height_m", self.height_m, 0.05, 10_000.0), ("pitch_deg", self.pitch_deg, -30.0, 90.0),
                                ("focal_px", self.focal_px, 10.0, 100_000.0)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and lo <= v <= hi):
                raise ConfigError(f"{name} must be in {lo:g}..{hi:g}, got {v!r}")

    def person_px(self, feet_row: np.ndarray | float, image_h: int) -> np.ndarray:
        """Expected √(w·h) in pixels of a standing person whose feet are at ``feet_row``
        (NaN where the ray is under ``MIN_DEPRESSION_DEG`` below the horizon)."""
        alpha = self._depression(feet_row, image_h)
        rng = self.height_m / np.sin(np.maximum(alpha, np.radians(MIN_DEPRESSION_DEG)))
        return np.where(alpha >= np.radians(MIN_DEPRESSION_DEG), self.focal_px / rng * _body_m(alpha), np.nan)

    def person_px_from_head(self, head_row: np.ndarray | float, image_h: int) -> np.ndarray:
        """Expected √(w·h) in pixels of a standing person whose head top is at ``head_row``: the
        ray through it reaches ``BODY_H_M`` above the ground at one distance (NaN where it never
        does, or where the camera is within 0.2 m of that height)."""
        alpha = self._depression(head_row, image_h)
        drop = self.height_m - BODY_H_M  # camera above (> 0) or below (< 0) the head
        tan = np.tan(alpha)
        with np.errstate(divide="ignore", invalid="ignore"):
            dist = np.where(np.abs(tan) > 1e-9, drop / tan, np.nan)
        ok = (abs(drop) >= 0.2) & np.isfinite(dist) & (dist > 0)
        rng = np.hypot(np.where(ok, dist, 1.0), drop)
        view = np.clip(np.arctan2(self.height_m - 0.5 * BODY_H_M, np.where(ok, dist, 1.0)), 0.0, np.pi / 2)
        return np.where(ok, self.focal_px / rng * _body_m(view), np.nan)

    def _depression(self, row: np.ndarray | float, image_h: int) -> np.ndarray:
        """Angle (radians, at most 90°) below the horizon of the ray through image ``row``."""
        v = np.asarray(row, dtype=np.float64)
        return np.minimum(np.radians(self.pitch_deg) + np.arctan((v - 0.5 * image_h) / self.focal_px), np.pi / 2)

    def plausible(self, boxes_xywh: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
        """Per box in an image of ``shape`` (H, W): could a person be that size there? Read from
        the box's bottom row as the feet or, where they may be hidden, its top row as the head:
        either reading will do.  A box on the image's edge may hold part of a person only, so
        only the upper bound applies to it.  (True where the feet reading says nothing: above
        the horizon.)"""
        b = np.asarray(boxes_xywh, dtype=np.float64).reshape(-1, 4)
        if len(b) == 0:
            return np.zeros(0, bool)
        image_h, image_w = shape
        cut = (b[:, 0] <= 0) | (b[:, 1] <= 0) | (b[:, 0] + b[:, 2] >= image_w) | (b[:, 1] + b[:, 3] >= image_h)
        lo = np.where(cut, 0.0, SIZE_LO)
        size = np.sqrt(b[:, 2] * b[:, 3])
        ok = np.zeros(len(b), bool)
        for e, silent in ((self.person_px(b[:, 1] + b[:, 3], image_h), True),
                          (self.person_px_from_head(b[:, 1], image_h), False)):
            known = np.isfinite(e)
            q = size / np.where(known, e, 1.0)
            ok |= (known & (q >= lo) & (q <= SIZE_HI)) | (~known & silent)
        return ok


def _body_m(alpha: np.ndarray) -> np.ndarray:
    """√(w·h) in metres of a standing person's box seen from ``alpha`` below the horizontal."""
    return np.sqrt(BODY_W_M * (BODY_H_M * np.cos(alpha) + BODY_D_M * np.sin(alpha)))
