"""Kelvin -> centikelvin for the wire, in float32.

``thermscout.radiometry.kelvin_to_centikelvin`` works in float64 (exact for any input); a
640x512 image takes ~10x longer that way, and this runs on every published image. float32
holds 655.35 K to 6e-5 K, far below the 0.005 K rounding step, so the result is the same.
"""

from __future__ import annotations

import numpy as np


def kelvin_to_centikelvin_f32(temp_k: np.ndarray) -> np.ndarray:
    """Kelvin (float32 array) -> uint16 K x 100, rounded to nearest, clipped to 0..655.35 K."""
    ck = np.multiply(temp_k, np.float32(100.0), dtype=np.float32)
    np.clip(ck, 0.0, 65535.0, out=ck)
    np.rint(ck, out=ck)
    return ck.astype(np.uint16)
