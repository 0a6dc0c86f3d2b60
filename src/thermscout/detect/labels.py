"""Connected components of a mask with their stats, as ``cv2.connectedComponentsWithStats``.

OpenCV 5 spends most of that call on the stats, a pass over every pixel of the image; a
detection mask is mostly empty, so here the labelling alone runs in OpenCV
(``cv2.connectedComponentsWithAlgorithm``, BBDT) and the stats come from the nonzero pixels
only: the same numbers, 1.2–1.4 times faster on the detector's masks
(``benchmarks/bench_labels.py``).
"""

from __future__ import annotations

import cv2
import numpy as np


def components_with_stats(mask: np.ndarray) -> tuple[int, np.ndarray, np.ndarray]:
    """(n, labels int32, stats (n, 5) int32) of ``cv2.connectedComponentsWithStatsWithAlgorithm``
    (8-connected, BBDT) on the uint8 ``mask``: row 0 the background."""
    n, labels = cv2.connectedComponentsWithAlgorithm(mask, 8, cv2.CV_32S, cv2.CCL_BBDT)
    h, w = mask.shape
    pts = cv2.findNonZero(mask) if n > 1 else None
    if pts is None or len(pts) == h * w or not _zero_on_every_side(mask):
        # (the background's box is not the image's: OpenCV's own stats)
        n, labels, stats, _ = cv2.connectedComponentsWithStatsWithAlgorithm(mask, 8, cv2.CV_32S, cv2.CCL_BBDT)
        return n, labels, stats
    pts = pts.reshape(-1, 2)
    xs, ys = pts[:, 0], pts[:, 1]
    lab = labels.ravel()[ys * w + xs]  # (findNonZero's points in raster order)
    stats = np.empty((n, 5), np.int32)
    area = np.bincount(lab, minlength=n)
    lo_x, lo_y, hi_x, hi_y = label_boxes(lab, xs, ys, n, (h, w))
    stats[:, 0], stats[:, 1] = lo_x, lo_y
    stats[:, 2], stats[:, 3] = hi_x - lo_x + 1, hi_y - lo_y + 1
    stats[:, 4] = area
    stats[0] = 0, 0, w, h, h * w - len(pts)
    return n, labels, stats


def label_boxes(lab: np.ndarray, xs: np.ndarray, ys: np.ndarray, n: int,
                shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(lo_x, lo_y, hi_x, hi_y), (n,) of ``xs``'s dtype: per label 0..n-1 the least and
    greatest column and row of the pixels (``xs``, ``ys``) labelled ``lab``; labels without
    pixels get the image's width / height as their least and -1 as their greatest.  (One pass
    each: a loop over the labels costs a masked pass per label; ``ufunc.at`` is fast only
    without a dtype cast, hence the coordinates' own dtype.)"""
    h, w = shape
    t = xs.dtype
    lo_x, lo_y = np.full(n, w, t), np.full(n, h, t)
    hi_x, hi_y = np.full(n, -1, t), np.full(n, -1, t)
    np.minimum.at(lo_x, lab, xs)
    np.maximum.at(hi_x, lab, xs)
    np.minimum.at(lo_y, lab, ys)
    np.maximum.at(hi_y, lab, ys)
    return lo_x, lo_y, hi_x, hi_y


def _zero_on_every_side(mask: np.ndarray) -> bool:
    """Does the first and last row and column each hold a zero (the background's box is then the
    whole image)?"""
    return bool((mask[0] == 0).any() and (mask[-1] == 0).any()
                and (mask[:, 0] == 0).any() and (mask[:, -1] == 0).any())
