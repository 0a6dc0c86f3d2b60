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

The box's bottom row is taken for the feet.  Where the feet are hidden (a person behind a low
wall, in rubble) the bottom row is nearer the horizon, the range is overestimated and the person
looks too large for it: from a camera low over the ground (a ground robot) a person hidden to the
knees can reach the upper bound.  The prior suits cameras well above the people (drones, masts,
a robot's raised mast) best.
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
        v = np.asarray(feet_row, dtype=np.float64)
        alpha = np.radians(self.pitch_deg) + np.arctan((v - 0.5 * image_h) / self.focal_px)
        alpha = np.minimum(alpha, np.pi / 2)
        rng = self.height_m / np.sin(np.maximum(alpha, np.radians(MIN_DEPRESSION_DEG)))
        body = np.sqrt(BODY_W_M * (BODY_H_M * np.cos(alpha) + BODY_D_M * np.sin(alpha)))
        return np.where(alpha >= np.radians(MIN_DEPRESSION_DEG), self.focal_px / rng * body, np.nan)

    def plausible(self, boxes_xywh: np.ndarray, image_h: int) -> np.ndarray:
        """Per box: could a person be that size there? (True where the prior says nothing.)"""
        b = np.asarray(boxes_xywh, dtype=np.float64).reshape(-1, 4)
        if len(b) == 0:
            return np.zeros(0, bool)
        e = self.person_px(b[:, 1] + b[:, 3], image_h)
        q = np.sqrt(b[:, 2] * b[:, 3]) / np.where(np.isfinite(e), e, 1.0)
        return ~np.isfinite(e) | ((q >= SIZE_LO) & (q <= SIZE_HI))
