"""Fixtures a person passes in front of: a radiator, a lit window, a screen.

A large filled rectangle (``fusion.RECT_STILL_AREA`` × B_min or more: a fixture) makes one blob
with a person who walks in front of it or touches it, and the blob's box is then neither the
fixture's nor the person's.  In kelvin a radiator is usually too warm for skin and seeded apart
(``static.MAX_SKIN_K``); an 8-bit frame has no such level.  Two rules cut it back:

* ``cut_fixtures`` (any frame): the blob's pixels in the upper half of its levels hold a filled
  rectangle (its gaps up to a radiator's fin gap closed) of a fixture's size, no taller than wide
  (a standing person's warm torso and head are taller), standing ``FIXTURE_LEAD`` times as far
  above the background as the rest of the blob, and the rest past the faint limit (clothing, not
  the cool legs of someone lying whose torso fills its box): the rectangle is the fixture, the
  rest the person.
* ``StillObjects`` (a still camera): a fixture seen on its own for ``OBJECT_AGE_S`` is remembered
  with its levels; a detection that later takes in most of its box loses the pixels in that box
  at about the remembered levels (``LEVEL_TOL`` of its lead over the background).  It needs no
  level gap: a person's head or arm in front of the fixture is at other levels and stays with them.

The fixture's part is scored as a rectangle (``RECT_CAP``); what is left, in pieces of at least
``REST_MIN`` × B_min, keeps the detection's score.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import cv2
import numpy as np

from thermscout.boxes import intersection, iou
from thermscout.detect.confirm import OPERATING_SCORE
from thermscout.detect.fusion import RECT_CAP, RECT_FILL, RECT_STILL_AREA, Blob, tight
from thermscout.detect.static import REMOVED_FILL_MAX, StaticResult, close_gaps, fin_gap_px
from thermscout.detect.working import median

OBJECT_AGE_S = 1.0
# A fixture's blob continues a remembered one when their boxes overlap this much.
SAME_IOU = 0.8
# A detection takes in a fixture when this much of the fixture's box lies in the detection's box,
# and the detection's box is at least GROWN times the fixture's.
COVER = 0.8
GROWN = 1.3
# Pixels within this share of the fixture's lead over the background of its remembered levels are
# the fixture's (an AGC gain change moves them a little; a person in front stands far off).
LEVEL_TOL = 0.25
# A fixture not seen on its own for this long is forgotten.
FORGET_S = 30.0
# What a cut leaves: its 8-connected pieces of at least this share of B_min (the fixture's
# blurred rim leaves specks).
REST_MIN = 0.25
# cut_fixtures: the top of a blob's levels is this quantile; the fixture stands this many times
# as far above the background as the rest of the blob (a radiator behind a walker: about 3).
TOP_QUANTILE = 0.95
FIXTURE_LEAD = 1.5


@dataclass
class _Object:
    box: tuple[int, int, int, int]
    ref: np.ndarray  # levels in the box when last seen alone (float32)
    lead: float  # its median level above the background
    age: int = 1
    unseen: int = 0


class StillObjects:
    """Remembers a still camera's fixtures and cuts them from the detections that take them in."""

    def __init__(self, fps: float) -> None:
        self.min_age = max(1, int(round(OBJECT_AGE_S * fps)))
        self.forget = max(1, int(round(FORGET_S * fps)))
        self._objects: list[_Object] = []

    def reset(self) -> None:
        self._objects = []

    def apply(self, blobs: list[Blob], heat: np.ndarray, level: float, min_area: int) -> list[Blob]:
        """``blobs`` of a still camera's frame with remembered fixtures cut from detections;
        ``heat``: the frame's levels (kelvin or AGC), ``level``: its background level."""
        self._remember(blobs, heat, level)
        known = [o for o in self._objects if o.age >= self.min_age and o.unseen > 0]
        if not known:
            return blobs
        out: list[Blob] = []
        for b in blobs:
            o = next((o for o in known if _takes_in(b.box_xywh, o.box)), None) if b.score >= OPERATING_SCORE else None
            if o is None:
                out.append(b)
                continue
            x, y, w, h = b.box_xywh
            ox, oy, ow, oh = o.box
            x0, y0, x1, y1 = max(x, ox), max(y, oy), min(x + w, ox + ow), min(y + h, oy + oh)
            own = np.zeros_like(b.mask)
            ref = o.ref[y0 - oy:y1 - oy, x0 - ox:x1 - ox]
            own[y0 - y:y1 - y, x0 - x:x1 - x] = np.abs(heat[y0:y1, x0:x1] - ref) <= LEVEL_TOL * o.lead
            out.extend(_cut(b, own & b.mask, min_area))
        return out

    def _remember(self, blobs: list[Blob], heat: np.ndarray, level: float) -> None:
        for o in self._objects:
            o.unseen += 1
        for b in blobs:
            if not b.fixture:
                continue
            x, y, w, h = b.box_xywh
            ref = heat[y:y + h, x:x + w].astype(np.float32)
            lead = median(ref[b.mask]) - level
            if lead <= 0:
                continue
            o = next((o for o in self._objects if iou(o.box, b.box_xywh) >= SAME_IOU), None)
            if o is None:
                self._objects.append(_Object(b.box_xywh, ref, lead))
            else:
                o.box, o.ref, o.lead, o.unseen = b.box_xywh, ref, lead, 0
                o.age += 1
        self._objects = [o for o in self._objects if o.unseen <= self.forget]


def cut_fixtures(blobs: list[Blob], heat: np.ndarray, level: float, min_area: int,
                 faint: tuple[np.ndarray, float]) -> list[Blob]:
    """``blobs`` with the fixture a detection holds at the top of its levels cut off (module
    docstring); ``heat``, ``level`` as for ``StillObjects.apply``; ``faint``: (contrast image,
    faint limit of ``static.faint_limit``): the rest must stand past the limit (clothing does; a
    lying person's legs in cool trousers, cut from their warm torso, do not)."""
    big = RECT_STILL_AREA * min_area
    r = fin_gap_px(heat.shape)
    out: list[Blob] = []
    for b in blobs:
        fix = None
        x, y, w, h = b.box_xywh
        if b.score >= OPERATING_SCORE and not b.fixture and _room_for_fixture(w, h, big):
            fix = _fixture(heat[y:y + h, x:x + w], b.mask, level, big, r, faint[0][y:y + h, x:x + w], faint[1])
        out.extend([b] if fix is None else _cut(b, fix, min_area))
    return out


def without_fixtures(st: StaticResult, heat: np.ndarray, level: float, contrast: np.ndarray,
                     warm: np.ndarray) -> np.ndarray:
    """``warm`` (``static.warmest`` of ``st`` over ``contrast``) with each blob that holds a
    fixture at the top of its levels (``_fixture`` but for the faint test) read without it: a
    walker touching a radiator makes one blob whose warmest pixel is the radiator's, no person's
    skin (``static.agc_faint_limit``)."""
    out = warm.copy()
    big = RECT_STILL_AREA * st.min_area
    r = fin_gap_px(heat.shape)
    for i in np.flatnonzero(st.keep & (st.stats[:, 4] >= big)):
        x, y, w, h = (int(v) for v in st.stats[i, :4])
        if not _room_for_fixture(w, h, big):
            continue
        mask = st.labels[y:y + h, x:x + w] == i
        fix = _fixture_part(heat[y:y + h, x:x + w], mask, level, big, r)
        if fix is not None:
            out[i] = float(contrast[y:y + h, x:x + w][mask & ~fix].max())
    return out


def _room_for_fixture(w: int, h: int, big: float) -> bool:
    """Can a blob's ``w`` × ``h`` box hold a fixture of ``big`` pixels and more besides it?  (One
    no taller than wide is at least √big wide.)"""
    return w * h >= GROWN * big and w * w >= big


def _fixture(crop: np.ndarray, mask: np.ndarray, level: float, big: float, r: int,
             contrast: np.ndarray, limit: float) -> np.ndarray | None:
    """The fixture's pixels in a blob (``mask`` over ``crop``, ``contrast`` its crop of the
    contrast image), or None if it holds none."""
    fix = _fixture_part(crop, mask, level, big, r)
    if fix is None or median(contrast[mask & ~fix]) < limit:
        return None
    return fix


def _fixture_part(crop: np.ndarray, mask: np.ndarray, level: float, big: float, r: int) -> np.ndarray | None:
    """``_fixture`` without the faint test."""
    v = crop[mask]
    k = int(TOP_QUANTILE * (v.size - 1))
    t = level + 0.5 * (float(np.partition(v, k)[k]) - level)
    bright = cv2.compare(crop, t, cv2.CMP_GE) & mask.view(np.uint8)
    _, _, bw, bh = cv2.boundingRect(bright)
    if bw < bh or cv2.countNonZero(bright) < big:  # (a fixture's box lies in that one)
        return None
    closed = close_gaps(np.pad(bright, r), r)[r:-r, r:-r]  # (bright is 0/1: the mask is)
    _, labels, stats, _ = cv2.connectedComponentsWithStats(closed, connectivity=8)
    i = 1 + int(np.argmax(stats[1:, 4]))
    bx, by, bw, bh, area = (int(s) for s in stats[i])
    # The blob's dimmer pixels in its box are someone in front of it: they count towards its fill
    # up to static.REMOVED_FILL_MAX of the box, as the removed pixels of a hot object do.
    front = cv2.countNonZero(mask[by:by + bh, bx:bx + bw].view(np.uint8)) - area
    if area < big or area + min(max(front, 0), REMOVED_FILL_MAX * bw * bh) < RECT_FILL * bw * bh or bw < bh:
        return None
    fix = (labels == i) & (bright > 0)
    rest = mask & ~fix
    if not rest.any() or median(crop[fix]) - level < FIXTURE_LEAD * (median(crop[rest]) - level):
        return None
    return fix


def _takes_in(box: tuple[int, int, int, int], obj: tuple[int, int, int, int]) -> bool:
    return (intersection(box, obj) >= COVER * obj[2] * obj[3]
            and box[2] * box[3] >= GROWN * obj[2] * obj[3])


def _cut(b: Blob, fix: np.ndarray, min_area: int) -> list[Blob]:
    """``b`` split into the fixture's pixels ``fix`` (scored as a rectangle) and the rest, one
    blob of its pieces of ``REST_MIN`` × B_min and more (none when under B_min together)."""
    if not fix.any():
        return [b]
    rest = b.mask & ~fix
    _, labels, stats, _ = cv2.connectedComponentsWithStats(rest.view(np.uint8), connectivity=8)
    keep = np.flatnonzero(stats[1:, 4] >= REST_MIN * min_area) + 1
    box, m = tight(b.box_xywh, fix)
    out = [Blob(box, m, min(b.score, RECT_CAP), b.motion_frac)]
    if len(keep) and int(stats[keep, 4].sum()) >= min_area:
        box, m = tight(b.box_xywh, np.isin(labels, keep))
        out.append(replace(b, box_xywh=box, mask=m))
    return out
