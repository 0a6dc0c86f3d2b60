"""The people of a group seen as one warm blob, parted at their heat peaks.

Seen from above (a drone's view) people standing together make one blob, but each keeps a warm
peak (head and shoulders) with cooler pixels between them.  ``peak_parts`` finds the peaks of a
blob that stand at least ``depth`` grey levels over the saddle joining them, and gives each its
share of the blob by a watershed over the heat.  Whether the parts are people is not decided
here: ``PersonScorer`` keeps them when the person cascade accepts more of their windows than of
the whole blob's.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

# Grey levels a peak must stand over the saddle to its neighbour (chosen on HIT-UAV's train
# split, F within 0.003 for 20-55: docs/cascade.md).
PEAK_DEPTH = 30.0
# A peak's region at the saddle's level needs this many pixels (a head is 10-40 px there).
PEAK_MIN_PX = 10
# Grey levels between the levels tried (a saddle is found to within this; a 1-level step took
# 1.65 times as long per candidate on HIT-UAV's test split, for F within 0.001).
LEVEL_STEP = 2.0


def peak_parts(
    img8: np.ndarray,
    box_xywh: Sequence[float],
    mask: np.ndarray,
    *,
    depth: float = PEAK_DEPTH,
    min_px: int = PEAK_MIN_PX,
) -> list[tuple[list[float], np.ndarray]]:
    """The parts of the blob ``mask`` (its box ``box_xywh`` in ``img8``): (box_xywh, mask in
    that box) per part, two or more, or [] when the blob has one peak at ``depth``."""
    x, y, w, h = (int(round(v)) for v in box_xywh)
    if w < 2 or h < 2 or mask.shape != (h, w) or x < 0 or y < 0 or y + h > img8.shape[0] or x + w > img8.shape[1]:
        return []
    heat = cv2.GaussianBlur(img8[y:y + h, x:x + w].astype(np.float32), (0, 0), 1.0)
    vals = heat[mask]
    if vals.size < 2 * min_px:
        return []
    # Lower a level from the top, LEVEL_STEP at a time: the peaks' regions grow until they join;
    # the last level with two or more of them deep enough marks the parts.  (OpenCV and SciPy
    # have no h-maxima; a blob spans at most a few hundred levels, each one labelling pass over
    # its box.)
    seeds = None
    for level in np.arange(float(vals.max()) - depth, float(vals.min()), -LEVEL_STEP):
        n, lab, stats, _ = cv2.connectedComponentsWithStats(((heat >= level) & mask).view(np.uint8), connectivity=8)
        tall = np.bincount(lab[heat >= level + depth], minlength=n) > 0  # (regions reaching depth over the level)
        deep = np.flatnonzero(tall[1:] & (stats[1:, cv2.CC_STAT_AREA] >= min_px)) + 1
        if len(deep) >= 2:
            seeds = (lab, deep)
        elif seeds is not None:
            break
    if seeds is None:
        return []
    lab, deep = seeds
    # (a 1 px frame of background round the box: the watershed marks the image's border -1)
    markers = np.full((h + 2, w + 2), len(deep) + 1, np.int32)
    inner = markers[1:-1, 1:-1]
    inner[mask] = 0
    for k, i in enumerate(deep, start=1):
        inner[lab == i] = k
    cool = cv2.copyMakeBorder(255 - np.clip(heat, 0, 255).astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_REPLICATE)
    cv2.watershed(cv2.cvtColor(cool, cv2.COLOR_GRAY2BGR), markers)  # (the parts flood the blob from their peaks)
    parts = []
    for k in range(1, len(deep) + 1):
        part = inner == k
        ys, xs = np.nonzero(part)
        if xs.size == 0:
            continue
        x0, x1, y0, y1 = xs.min(), xs.max() + 1, ys.min(), ys.max() + 1
        parts.append(([float(x + x0), float(y + y0), float(x1 - x0), float(y1 - y0)], part[y0:y1, x0:x1]))
    return parts if len(parts) >= 2 else []
