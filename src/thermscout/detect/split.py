"""Splitting a blob of people standing side by side into one blob per person.

Warm people who overlap in the image form one blob.  Upright people show it in the blob's top
outline: a head at each person, with a dip between them.  A blob is cut at a column where the
outline dips by at least ``DIP_FRAC`` of the blob height between two peaks that both reach the
upper ``PEAK_FRAC`` of it (crown to shoulder is about 0.18 of a person's height; overlap and blur
leave about half of that), and only when every part is shaped like an upright person (no wider
than ``PART_ASPECT`` × its height: a lying body with a raised arm is not cut).  People who overlap
fill every column, so the column's pixel count need not be a valley (``VALLEY_FRAC`` = 1).
Lying or crawling people (wider than tall) are left whole.

With the frame's heat, no dip is needed where the crowns differ in temperature: the crown (the
top ``CROWN_FRAC`` of the blob below its outline) reaches a face's warmth on a column at the top
of the blob on each side, the crown at the cut only clothing's (under half-way from the blob's
median to the cooler face).  Two people of different height standing close leave little or no
dip (the nearer one's head level with the farther one's shoulders), but a shoulder is never as
warm as the two faces beside it.  The outline must still fall at the cut, however little: a
hand held out at shoulder height leaves it flat between the face and the hand.  Where it falls
over several columns, the cut goes to the one whose crown is coolest: the outline's lowest may
lie at the very edge of a face, level with the neighbour's shoulder beside it.
"""

from __future__ import annotations

import numpy as np

DIP_FRAC = 0.08
PEAK_FRAC = 0.25
MIN_PART_FRAC = 0.2  # of the blob height: the narrowest part a cut may leave
# The shortest blob cut (pixels: a dip of one or two rows is still resolved; a far pair on a
# 160×120 sensor is 13–15 px tall).
MIN_HEIGHT_PX = 12
VALLEY_FRAC = 1.0
# ... and with the heat a column may count this much more: people at different depths overlap
# there (the far one's shoulder above the near one's head, the near one's legs below it).
VALLEY_HEAT = 1.02
# An upright person (arms down, legs apart) is at most this wide for its height.
PART_ASPECT = 0.8
# With the heat (module docstring): the crown's depth as a fraction of the blob height, and how
# far from clothing to face the crown at a cut may reach.
CROWN_FRAC = 0.1
CROWN_COOL = 0.5


def split_columns(mask: np.ndarray, heat: np.ndarray | None = None) -> list[int]:
    """Columns (in the mask crop) at which to cut an upright multi-person blob; [] to keep it.
    ``heat``: the frame's temperature (or AGC level) over the same crop."""
    h, w = mask.shape
    if h < MIN_HEIGHT_PX or w < 2 * MIN_PART_FRAC * h or w > 1.5 * h:
        return []
    filled = mask.any(axis=0)
    first = np.argmax(mask, axis=0)
    top = np.where(filled, h - first, 0).astype(np.float64)  # height of the outline
    crown = None  # the crowns' heat, read only where an outline dip is too shallow alone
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
        deep = dip >= DIP_FRAC * h
        if not deep and heat is not None and dip > 0:  # (an outline falling at c: a plateau is no gap)
            if crown is None:
                crown = _crowns(mask, heat, first, filled)
            c = _coolest_gap(crown[0], top, high, start, seg, c, min(left.max(), right.max()))
            deep = _cool_between(crown, high, start, c)
            valley = count[c] < VALLEY_HEAT * min(count[start:c].max(), count[c:].max())
        if not deep or not valley:
            break
        cuts.append(c)
        start = c
        if len(cuts) >= 4:
            break
    if cuts and not _upright_parts(mask, cuts):
        return []
    return cuts


def _upright_parts(mask: np.ndarray, cuts: list[int]) -> bool:
    """Is every part between the cuts shaped like an upright person (no wider than PART_ASPECT × tall)?"""
    edges = [0, *cuts, mask.shape[1]]
    for c0, c1 in zip(edges[:-1], edges[1:]):
        rows = np.flatnonzero(mask[:, c0:c1].any(axis=1))
        if len(rows) == 0 or (c1 - c0) > PART_ASPECT * (rows[-1] - rows[0] + 1):
            return False
    return True


def _crowns(mask: np.ndarray, heat: np.ndarray, first: np.ndarray, filled: np.ndarray) -> tuple[np.ndarray, float]:
    """(warmest value in the top CROWN_FRAC of each column below the outline, the blob's median)."""
    on = mask.astype(bool)
    depth = max(2, int(round(CROWN_FRAC * mask.shape[0])))
    rows = np.arange(mask.shape[0])[:, None]
    band = on & (rows >= first[None, :]) & (rows < first[None, :] + depth)
    vals = np.where(band, heat, -np.inf).max(axis=0)
    vals[~filled] = -np.inf
    return vals, float(np.median(heat[on]))


def _coolest_gap(vals: np.ndarray, top: np.ndarray, high: np.ndarray, start: int, seg: slice,
                 c: int, peak: float) -> int:
    """The column of ``seg`` with ``high`` ones on both sides (from ``start``), where the outline
    lies under the lower ``peak``, whose crown and its neighbours' are coolest (``c``, the
    outline's lowest, unless another is cooler): the outline's lowest may lie at a face's edge (a
    head level with a neighbour's shoulder); the gap between two faces is cool."""
    on = np.flatnonzero(high[start:]) + start  # (c has some on both sides)
    cols = np.flatnonzero(top[seg] < peak) + seg.start
    cols = cols[(cols > on[0]) & (cols <= on[-1])]
    near = [_crown_at(vals, start, j) for j in (c, *cols)]
    best = int(np.argmin(near))  # (the first of equals: c unless another is cooler)
    return c if best == 0 else int(cols[best - 1])


def _crown_at(vals: np.ndarray, start: int, c: int) -> float:
    """The warmest crown at column ``c`` and 2 % of the columns each side (not before ``start``)."""
    k = max(1, int(round(0.02 * len(vals))))
    return float(vals[max(start, c - k):c + k + 1].max())


def _cool_between(crown: tuple[np.ndarray, float], high: np.ndarray, start: int, c: int) -> bool:
    """Is the crown at column ``c`` clothing-cool between two face-warm crowns, each at the top of
    the blob (``high`` columns: a hand held out is as warm as a face)?"""
    vals, med = crown
    at = _crown_at(vals, start, c)
    face = min(vals[start:c][high[start:c]].max(), vals[c:][high[c:]].max())
    return bool(face > med and at < med + CROWN_COOL * (face - med))
