"""Parts of a detected person: a blob whose box lies wholly inside another's.

A person seen in pieces (a foot cut off by the floor's glow, a head behind a raised arm, a leg
behind a table) gives small blobs lying inside the box of the larger piece.  Another person's
box lies wholly inside someone's only when all of them is in front of or behind that person's
silhouette, and then their pixels touch and make one blob.  So a blob inside the box of one at
least ``CONTAINER_AREA`` times its area is a part of that person when the larger is a detection
(score ≥ 0.5) or scores at least as high: its pixels join the larger blob, which keeps its box
and its score.  (A radiator, scored under 0.5 by heat alone, does not take the moving hand in
front of it.)
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from thermscout.boxes import areas, inside_fraction
from thermscout.detect.confirm import OPERATING_SCORE
from thermscout.detect.fusion import Blob

CONTAINER_AREA = 2.0


def absorb_parts(blobs: list[Blob]) -> list[Blob]:
    """``blobs`` without the parts of others (module docstring), their pixels in the larger mask."""
    if len(blobs) < 2:
        return blobs
    boxes = np.array([b.box_xywh for b in blobs], dtype=np.float64)
    area = areas(boxes)
    score = np.array([b.score for b in blobs])
    # holds[i, j]: box j lies within box i, the larger by CONTAINER_AREA, a detection or no lower scored.
    holds = ((inside_fraction(boxes, boxes).T >= 1.0)
             & (area[:, None] >= CONTAINER_AREA * area[None, :])
             & ((score[:, None] >= score[None, :]) | (score[:, None] >= OPERATING_SCORE)))
    if not holds.any():
        return blobs
    out = list(blobs)
    for j in np.flatnonzero(holds.any(axis=0)):
        i = int(np.argmax(np.where(holds[:, j], area, -1)))  # the largest box holding it
        while holds[:, i].any():  # a part of a part: to the outermost blob
            i = int(np.argmax(np.where(holds[:, i], area, -1)))
        out[i] = _with_pixels(out[i], blobs[j])
        out[j] = None  # type: ignore[call-overload]
    return [b for b in out if b is not None]


def _with_pixels(whole: Blob, part: Blob) -> Blob:
    """``whole`` with ``part``'s pixels (its box lies in ``whole``'s) added to its mask."""
    x, y, _, _ = whole.box_xywh
    px, py, pw, ph = part.box_xywh
    mask = whole.mask.copy()
    mask[py - y:py - y + ph, px - x:px - x + pw] |= part.mask.astype(bool)
    return replace(whole, mask=mask)
