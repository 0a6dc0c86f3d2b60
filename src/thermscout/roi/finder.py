"""A simple warm-region person finder for the ``heartrate`` command (no detector needed).

Radiometric frames: pixels at skin temperature (30-38 C apparent, after the paper's 5x5
Gaussian) — hot pipes and engines are excluded by the upper bound, cold surroundings by the
lower one. AGC frames carry no temperatures, so the warm class of an Otsu split is used. The
largest connected region wins.
"""

from __future__ import annotations

import cv2
import numpy as np

from thermscout.types import Frame, Units
from thermscout.vitals.signal import working_image

SKIN_K = (303.15, 311.15)  # apparent skin temperature of exposed skin, 30-38 C
MIN_AREA_PX = 30


def find_person(frame: Frame) -> tuple[tuple[int, int, int, int], np.ndarray] | None:
    """(box_xywh, mask of the box) of the largest warm region, or None."""
    img = working_image(frame)
    smooth = cv2.GaussianBlur(np.asarray(img, np.float32), (5, 5), 0)
    if frame.units is Units.AGC:
        u8 = np.clip(smooth, 0, 255).astype(np.uint8)
        _, binary = cv2.threshold(u8, 0, 1, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    else:
        binary = ((smooth >= SKIN_K[0]) & (smooth <= SKIN_K[1])).astype(np.uint8)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    if n <= 1:
        return None
    k = 1 + int(np.argmax(stats[1:, 4]))
    if stats[k, 4] < MIN_AREA_PX:
        return None
    x, y, w, h = (int(v) for v in stats[k, :4])
    return (x, y, w, h), labels[y : y + h, x : x + w] == k
