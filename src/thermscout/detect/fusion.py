"""Human blob segmentation: paper 001 §3.3, eq. (7)–(8), and the scores.

The paper's rules (``paper=True``):
* flow (camera moving): P_r = B_r ∩ M_r (eq. 7): a static blob survives when enough of its
  pixels move;
* subtraction (camera still): P_r = B_r ∪ I_θ (eq. 8); where a blob is in both, the
  subtraction spot is kept.

The default (``paper=False``) keeps every static blob, because a victim lying still does not
move: motion raises a blob's score, it never removes it, and the blob keeps its own shape (at
30 fps a subtraction spot is only the leading edge of a walking body).  Spots with no heat behind
them are kept below the 0.5 operating point, so they count only in a ROC sweep.  Flow blobs without heat are never detections: after camera-motion compensation what is
left of them is mostly parallax and compensation error.

Scores in [0, 1]: a static blob just at the threshold scores ``STATIC_MIN``; contrast and size
raise it towards ``STATIC_MAX`` (0.5 is passed at a mean contrast 1.4× the threshold); motion
evidence m (fraction of moving pixels, saturating at ``MOTION_FULL_FRAC``) raises it further to
s + (1 − s)·m (flow evidence is weighed by the blob's heat quality); blobs under B_min stay
below 0.5.  So at the 0.5 operating point a weak warm spot needs motion to count, a clearly warm
body does not.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from thermscout.boxes import union
from thermscout.detect.confirm import OPERATING_SCORE
from thermscout.detect.split import split_columns
from thermscout.detect.static import (
    RECT_FILL,
    SUB_AREA_FRAC,
    StaticResult,
    axes,
    glow_reach,
    hot_distance,
    hot_within,
)

MOTION_FULL_FRAC = 0.1
# Heat alone scores STATIC_MIN…STATIC_MAX; motion lifts a blob above it.  A blob of 2·B_min
# pixels reaches 0.5 at a mean contrast 1.4× the threshold (excess 0.4).
STATIC_MIN = 0.3
STATIC_MAX = 0.8
EXCESS_FULL = 1.0
AREA_FULL = 2.0  # size counts fully from this many B_min
# Paper eq. (7) "a sufficient amount of pixels in movement": this fraction of the blob.
PAPER_MIN_MOTION_FRAC = 0.02
# Blobs below B_min down to SUB_AREA_FRAC of it stay as low-score candidates (ROC sweep only).
SUB_CAP = 0.49
# Blobs filling static.RECT_FILL of their box (with both sides at least RECT_MIN_SIDE_PX) are
# man-made rectangles; heat alone scores them at most RECT_CAP.
RECT_MIN_SIDE_PX = 5
RECT_CAP = 0.45
# ... and motion does not lift one of this many B_min or more.
RECT_STILL_AREA = 20.0
# A part cut from a blob (split_people) is warm background, not a person, when most of its pixels
# stand under this share of the faint limit (a tenth of the way to skin; people's parts at 1.5
# and more, their clothing about half-way; a warm wall panel beside a person at 0.15-0.25).
PART_FAINT = 0.5
# A person's blob with a warm upright core (CORE_UPRIGHT times taller than wide) is cut to the
# core's columns (widened by CORE_MARGIN_PX: the optics' blur of its edge) when faint pixels beside
# them are FAINT_SIDE of the blob (``trim_faint_sides``).
FAINT_SIDE = 0.15
# ... or when, fewer, they make the box this share of the core's columns wider (a warm strip of
# street under a car, joined to the feet of someone walking past it).
FAINT_WIDEN = 0.5
# ... and nothing warm lies outside the core's columns but this share of the warm pixels (another
# person beside the core, joined to it through faint pixels, is no background).
WARM_OUTSIDE = 0.02
CORE_UPRIGHT = 1.5
CORE_MARGIN_PX = 3
# No person is this many times longer than thick (second moments: a standing person ~4, a
# forearm with its hand ~5): a pipe or a cable, scored at most RECT_CAP by heat alone.  A blob
# lying along an image edge it touches over half its length is exempt (a person cut by the frame).
THIN_RATIO = 10.0
# Seen from the side (``fuse(side_view=True)``), a blob whose box is at most SPECK_BOX × B_min and
# at most SPECK_UPRIGHT times taller than wide is a speck, scored at most RECT_CAP by heat alone.
# (3 × B_min when boxes were a pixel short on one side per axis; the same blobs' boxes now.)
SPECK_BOX = 4.5
SPECK_UPRIGHT = 1.3


@dataclass(frozen=True)
class Blob:
    box_xywh: tuple[int, int, int, int]
    mask: np.ndarray
    score: float
    motion_frac: float = 0.0  # fraction of the blob's pixels with motion evidence
    fixture: bool = False  # a large filled rectangle (RECT_STILL_AREA): a radiator, a window


def _crop(labels: np.ndarray, ids: np.ndarray | list[int], box: tuple[int, int, int, int]) -> tuple[tuple[int, int, int, int], np.ndarray]:
    x, y, w, h = box
    sub = labels[y:y + h, x:x + w]
    m = np.isin(sub, ids) if len(ids) > 1 else sub == ids[0]
    rows = np.flatnonzero(m.any(axis=1))
    cols = np.flatnonzero(m.any(axis=0))
    y0, y1, x0, x1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
    return (x + int(x0), y + int(y0), int(x1 - x0), int(y1 - y0)), m[y0:y1, x0:x1]


def _crop_one(labels: np.ndarray, i: int, row: np.ndarray) -> tuple[tuple[int, int, int, int], np.ndarray]:
    """``_crop`` of one blob whose stats row is its tight box (components and growth keep it so)."""
    x, y, w, h = (int(v) for v in row[:4])
    return (x, y, w, h), labels[y:y + h, x:x + w] == i


def _thin(labels: np.ndarray, stats: np.ndarray, ids: np.ndarray, hot: np.ndarray | None = None,
          near_hot: np.ndarray | None = None) -> np.ndarray:
    """Which of blobs ``ids`` are longer than THIN_RATIO × their thickness (bool per blob); with
    ``hot`` (the incandescent pixels) also a blob whose part beyond the glow's reach of them, at
    least half of it, is that thin: a pipe with a lamp's halo on it (``near_hot``: as in
    ``StaticResult``, skips the blobs no hot pixel can reach)."""
    out = np.zeros(len(stats), bool)
    big_h, big_w = labels.shape
    s = stats[ids].astype(np.float64)
    longest2 = np.maximum(s[:, 2], s[:, 3]) ** 2
    # a box shorter than this holds nothing that thin (for a half: a quarter), even on its diagonal
    keep = longest2 >= (0.25 if hot is not None else 0.5) * THIN_RATIO * s[:, 4]
    reach = glow_reach(labels.shape)
    cand = ids[keep]
    reached = hot_within(near_hot, stats[cand], reach) if hot is not None else None
    for k, (i, whole) in enumerate(zip(cand, longest2[keep] >= 0.5 * THIN_RATIO * s[keep, 4])):
        x, y, w, h = (int(v) for v in stats[i, :4])
        if whole and _elongated(labels[y:y + h, x:x + w] == i, x, y, big_w, big_h):
            out[i] = True
            continue
        far = reached is None or not reached[k]
        dist = None if far else hot_distance(hot, (x, y, w, h), reach)
        if dist is not None:
            part = (labels[y:y + h, x:x + w] == i) & (dist > reach)
            out[i] = 2 * np.count_nonzero(part) >= int(stats[i, 4]) and _elongated(part, x, y, big_w, big_h)
    return out


def _elongated(m: np.ndarray, x: int, y: int, big_w: int, big_h: int) -> bool:
    """Is the crop ``m`` (at x, y in a big_w × big_h frame) longer than THIN_RATIO × its thickness
    by its second moments, and not lying along an image edge it touches (cut by the frame)?"""
    a, b, c, major, minor = axes(m)
    if major < THIN_RATIO ** 2 * minor:
        return False
    rows, cols = np.flatnonzero(m.any(axis=1)), np.flatnonzero(m.any(axis=0))
    # cut by the frame: long axis within 22.5 degrees of an image edge it touches over half its
    # length there
    if b - a > 2 * abs(c):
        edges = [m[:, k] for k, at in ((cols[0], x + cols[0] == 0), (cols[-1], x + cols[-1] + 1 == big_w)) if at]
        span = rows[-1] - rows[0] + 1
    elif a - b > 2 * abs(c):
        edges = [m[k] for k, at in ((rows[0], y + rows[0] == 0), (rows[-1], y + rows[-1] + 1 == big_h)) if at]
        span = cols[-1] - cols[0] + 1
    else:
        return True
    return not any(2 * int(np.count_nonzero(e)) >= span for e in edges)


def static_quality(excess: np.ndarray, area: np.ndarray, min_area: int) -> np.ndarray:
    """0…1: contrast (mean excess over the threshold, full at ``EXCESS_FULL``) × size."""
    # (np.minimum / np.maximum: np.clip's per-call cost is twice theirs on these short arrays)
    c = np.minimum(np.maximum(excess / EXCESS_FULL, 0.0), 1.0)
    return c * np.sqrt(np.minimum(np.maximum(area / (AREA_FULL * min_area), 0.0), 1.0))


def static_score(excess: np.ndarray, area: np.ndarray, min_area: int) -> np.ndarray:
    """``STATIC_MIN`` for a blob just at the threshold, up to ``STATIC_MAX`` with contrast and size."""
    return STATIC_MIN + (STATIC_MAX - STATIC_MIN) * static_quality(excess, area, min_area)


def fuse(
    st: StaticResult,
    motion: np.ndarray | None,
    *,
    kind: str,
    paper: bool = False,
    min_score: float = 0.0,
    motion_labels: tuple[int, np.ndarray, np.ndarray] | None = None,
    side_view: bool = False,
    faint: np.ndarray | None = None,
) -> list[Blob]:
    """Blobs of one frame with scores.

    ``motion`` (uint8 0/255) is I_θ (``kind="subtraction"``, or ``"evidence"`` to use it only
    to score the static blobs) or M_r (``kind="flow"``), or None
    (static only).  ``motion_labels`` = ``cv2.connectedComponentsWithStats`` of I_θ (n, labels,
    stats), needed for subtraction.  Blobs scoring under ``min_score`` are left out, but for
    fixtures (``Blob.fixture``: the detector remembers them, ``objects.py``).
    """
    labels, stats = st.labels, st.stats
    n = len(stats)
    area = stats[:, 4].astype(np.float64)
    if motion is not None:
        x, y, w, h = cv2.boundingRect(motion)  # only the box of the moving pixels
        box = np.s_[y:y + h, x:x + w]
        moving_px = np.bincount(labels[box][motion[box] > 0], minlength=n).astype(np.float64)
        frac = moving_px / np.maximum(area, 1.0)
    else:
        frac = np.zeros(n)
    frac[0] = 0.0
    s_motion = np.minimum(np.maximum(frac / MOTION_FULL_FRAC, 0.0), 1.0)
    s_static = static_score(st.excess, area, st.min_area)
    # A filled rectangle (window, screen, radiator, pipe) is not a person's silhouette.
    bw, bh = stats[:, 2].astype(np.float64), stats[:, 3].astype(np.float64)
    rect = (st.box_fill() >= RECT_FILL) & (np.minimum(bw, bh) >= RECT_MIN_SIDE_PX)
    s_static[rect] = np.minimum(s_static[rect], RECT_CAP)
    if faint is not None:
        s_static[faint] = np.minimum(s_static[faint], RECT_CAP)
    if side_view:
        # A person seen from the side this small is an upright sliver (a far walker); a compact
        # speck (a lit window, a lamp's glow, a warm stone) is not, unless cut by the frame.
        hh, ww = labels.shape
        speck = ((bw * bh <= SPECK_BOX * st.min_area) & (bh <= SPECK_UPRIGHT * bw)
                 & (stats[:, 0] > 0) & (stats[:, 1] > 0) & (stats[:, 0] + bw < ww) & (stats[:, 1] + bh < hh))
        s_static[speck] = np.minimum(s_static[speck], RECT_CAP)
    thin = _thin(labels, stats, np.flatnonzero(st.keep & (s_static > RECT_CAP)), st.hot if st.hot.any() else None,
                 st.near_hot)
    s_static[thin] = np.minimum(s_static[thin], RECT_CAP)
    sub = (~st.keep) & (area >= SUB_AREA_FRAC * st.min_area)
    sub[0] = False
    s_static[sub] = np.minimum(s_static[sub], STATIC_MIN) * area[sub] / st.min_area
    # Motion lifts a blob towards 1, a blob under B_min only towards SUB_CAP (never past 0.5),
    # one too warm for skin not at all (a person passing a radiator moves its visible pixels).
    cap = np.where(sub, SUB_CAP, 1.0)
    if st.overheated is not None:
        s_static[st.overheated] = np.minimum(s_static[st.overheated], RECT_CAP)
        cap[st.overheated] = s_static[st.overheated]
    if faint is not None:  # nor one holding neither skin nor clothing (moving or not)
        cap[faint] = s_static[faint]
    # nor a large filled rectangle: a screen's changing picture, or a radiator whose 8-bit levels
    # shift with the gain, moves; a person never fills such a box (a far one fills a small one).
    big = rect & (area >= RECT_STILL_AREA * st.min_area)
    cap[big] = s_static[big]
    if kind == "flow":
        # After compensation flow still holds parallax and compensation error: it lifts a
        # blob only as far as the blob's own heat evidence goes.
        s_motion = s_motion * static_quality(st.excess, area, st.min_area)
    score = s_static + (cap - s_static) * s_motion
    keep = st.keep | sub
    if paper and kind == "flow":
        keep &= frac >= PAPER_MIN_MOTION_FRAC
    blobs: list[Blob] = []
    if kind == "subtraction" and motion_labels is not None and motion_labels[0] > 1:
        nd, dlab, dstats = motion_labels
        # Which static blob does each subtraction spot overlap most?
        both = (labels > 0) & (dlab > 0)
        pairs = dlab[both].astype(np.int64) * n + labels[both]
        counts = np.bincount(pairs, minlength=nd * n).reshape(nd, n)
        counts[:, ~keep] = 0
        owner = counts.argmax(axis=1)
        owner[counts.max(axis=1) == 0] = 0
        owner[0] = 0
        for i in np.flatnonzero(keep):
            if score[i] < min_score and not big[i]:
                continue
            spots = np.flatnonzero(owner == i)
            if len(spots) == 0:
                box, m = _crop_one(labels, int(i), stats[i])
            else:
                # Paper eq. (8): the subtraction spot replaces the blob.  The default keeps the
                # static blob's shape: at 30 fps the spot is only the leading edge of the body.
                if paper:
                    box, m = _crop(dlab, spots.tolist(), tuple(int(v) for v in union(dstats[spots, :4])))
                else:
                    box, m = _crop_one(labels, int(i), stats[i])
            blobs.append(Blob(box, m, float(score[i]), float(frac[i]), bool(big[i])))
        min_area = st.min_area
        darea = dstats[:, 4].astype(np.float64)
        for j in np.flatnonzero((owner == 0) & (darea >= min_area)):
            if j == 0:
                continue
            s = 0.5 + 0.5 * min(1.0, darea[j] / (4.0 * min_area)) if paper else 0.25 + 0.2 * min(1.0, darea[j] / (4.0 * min_area))
            if s >= min_score:
                box, m = _crop_one(dlab, int(j), dstats[j])
                blobs.append(Blob(box, m, float(s), 1.0))
        return blobs
    for i in np.flatnonzero(keep & ((score >= min_score) | big)):
        box, m = _crop_one(labels, int(i), stats[i])
        blobs.append(Blob(box, m, float(score[i]), float(frac[i]), bool(big[i])))
    return blobs


def split_people(blobs: list[Blob], heat: np.ndarray | None = None,
                 faint: tuple[np.ndarray, float] | None = None, trim: bool = True) -> list[Blob]:
    """Cut upright multi-person blobs (``split.split_columns``) into one blob per person;
    ``heat``: the frame (kelvin or AGC levels) whose crowns also tell people apart.  ``faint``:
    (contrast image, faint limit of ``static.faint_limit``): first a person's blob is cut from
    the faint background beside it (``trim_faint_sides``; not with ``trim`` False: the paper's
    fusion keeps a subtraction spot as it is, and the pixels a walker left are faint by nature),
    and a part most of whose pixels stand under ``PART_FAINT`` × the limit is warm background the
    person's blob took in (a wall panel beside them), scored as a faint blob."""
    out: list[Blob] = []
    for b in blobs:
        if faint is not None and trim:
            b = trim_faint_sides(b, *faint)
        x, y, w, h = b.box_xywh
        cuts = split_columns(b.mask, None if heat is None else heat[y:y + h, x:x + w])
        if not cuts:
            out.append(b)
            continue
        edges = [0, *cuts, w]
        for c0, c1 in zip(edges[:-1], edges[1:]):
            part = np.zeros_like(b.mask)
            part[:, c0:c1] = b.mask[:, c0:c1]
            if part.any():
                box, m = tight((x, y, w, h), part)
                score = b.score
                if faint is not None and _median(faint[0], box, m) < PART_FAINT * faint[1]:
                    score = min(score, RECT_CAP)
                out.append(Blob(box, m, score, b.motion_frac))
    return out


def trim_faint_sides(b: Blob, contrast: np.ndarray, limit: float) -> Blob:
    """``b`` (scoring ``OPERATING_SCORE`` or more) cut to the columns of its warm core, and the rows from its top
    down, when the pixels beside and above them are faint background: the core is its largest
    8-connected region past ``PART_FAINT`` × the faint ``limit``, ``CORE_UPRIGHT`` times taller
    than wide (a person standing or walking in front of a warm wall panel); the faint pixels
    outside its columns (widened by ``CORE_MARGIN_PX``) or over its top are ``FAINT_SIDE`` of the
    blob or more, or widen its box by ``FAINT_WIDEN`` of the core's columns with almost nothing
    warm outside them (``WARM_OUTSIDE``).  A lying person's warm torso
    is wider than tall: their cooler legs stay; so do a person's cooler legs below the core."""
    if b.score < OPERATING_SCORE:
        return b
    x, y, w, h = b.box_xywh
    m = b.mask.view(np.uint8)
    warm = cv2.compare(contrast[y:y + h, x:x + w], PART_FAINT * limit, cv2.CMP_GE) & m
    n, k = cv2.countNonZero(m), cv2.countNonZero(warm)
    if k == 0 or k == n:
        return b
    _, _, stats, _ = cv2.connectedComponentsWithStats(warm, connectivity=8)
    cx, cy, cw, ch, _ = stats[1 + int(np.argmax(stats[1:, 4]))]
    if ch < CORE_UPRIGHT * cw:
        return b
    c0, c1, r0 = max(0, cx - CORE_MARGIN_PX), min(w, cx + cw + CORE_MARGIN_PX), max(0, cy - 1)
    kept_warm = cv2.countNonZero(warm[r0:, c0:c1])
    faint_out = n - k - (cv2.countNonZero(m[r0:, c0:c1]) - kept_warm)
    widens = w - (c1 - c0) >= FAINT_WIDEN * (c1 - c0) and k - kept_warm <= WARM_OUTSIDE * k
    if faint_out < FAINT_SIDE * n and not widens:
        return b
    keep = np.zeros_like(b.mask)
    keep[r0:, c0:c1] = b.mask[r0:, c0:c1]
    box, crop = tight((x, y, w, h), keep)
    return Blob(box, crop, b.score, b.motion_frac)


def _median(image: np.ndarray, box: tuple[int, int, int, int], m: np.ndarray) -> float:
    x, y, w, h = box
    return float(np.median(image[y:y + h, x:x + w][m.astype(bool)]))


def tight(box: tuple[int, int, int, int], m: np.ndarray) -> tuple[tuple[int, int, int, int], np.ndarray]:
    """The box and crop of mask ``m`` (of a blob at ``box``) tightened to its pixels."""
    rows = np.flatnonzero(m.any(axis=1))
    cols = np.flatnonzero(m.any(axis=0))
    y0, y1, x0, x1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
    return (box[0] + int(x0), box[1] + int(y0), int(x1 - x0), int(y1 - y0)), m[y0:y1, x0:x1]


def clip(blob: Blob, box) -> Blob | None:
    """The part of ``blob`` inside ``box`` (x, y, w, h in the frame; tightened to its pixels),
    or None if it holds none."""
    x, y, w, h = blob.box_xywh
    x0 = max(int(np.floor(box[0])), x)
    y0 = max(int(np.floor(box[1])), y)
    x1 = min(int(np.ceil(box[0] + box[2])), x + w)
    y1 = min(int(np.ceil(box[1] + box[3])), y + h)
    if x1 <= x0 or y1 <= y0:
        return None
    m = blob.mask[y0 - y:y1 - y, x0 - x:x1 - x]
    if not m.any():
        return None
    b, crop = tight((x0, y0, x1 - x0, y1 - y0), m)
    return Blob(b, crop, blob.score, blob.motion_frac)
