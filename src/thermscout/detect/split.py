"""Splitting a blob of people standing side by side into one blob per person.

Warm people who overlap in the image form one blob.  Upright people show it in the blob's top
outline: a head at each person, with a dip between them.  A blob is cut at a column where the
outline dips by at least ``DIP_FRAC`` of the blob height between two peaks that both reach the
upper ``PEAK_FRAC`` of it, and where the column's pixel count is a valley too.  Lying or
crawling people (wider than tall) are left whole.
"""

from __future__ import annotations

import numpy as np

DIP_FRAC = 0.08
PEAK_FRAC = 0.25
MIN_PART_FRAC = 0.2  # of the blob height: the narrowest part a cut may leave
MIN_HEIGHT_PX = 16
VALLEY_FRAC = 1.0


def split_columns(mask: np.ndarray) -> list[int]:
    """Columns (in the mask crop) at which to cut an upright multi-person blob; [] to keep it."""
    h, w = mask.shape
    if h < MIN_HEIGHT_PX or w < 2 * MIN_PART_FRAC * h or w > 1.5 * h:
        return []
    filled = mask.any(axis=0)
    top = np.where(filled, h - np.argmax(mask, axis=0), 0).astype(np.float64)  # height of the outline
    count = mask.sum(axis=0).astype(np.float64)
    k = max(1, int(round(0.05 * h)))
    if k > 1:
        ker = np.ones(k) / k
        top = np.convolve(top, ker, mode="same")
        count = np.convolve(count, ker, mode="same")
    high = top >= (1.0 - PEAK_FRAC) * h
    min_part = int(np.ceil(MIN_PART_FRAC * h))
    cuts: list[int] = []
    start = 0
    while True:
        seg = slice(start + min_part, w - min_part)
        if seg.start >= seg.stop:
            break
        c = seg.start + int(np.argmin(top[seg]))
        left, right = top[start:c], top[c:]
        if not (high[start:c].any() and high[c:].any()):
            break
        dip = min(left.max(), right.max()) - top[c]
        valley = count[c] < VALLEY_FRAC * min(count[start:c].max(), count[c:].max())
        if dip < DIP_FRAC * h or not valley:
            break
        cuts.append(c)
        start = c
        if len(cuts) >= 4:
            break
    return cuts
