"""Body parts of a detected person: head, neck, chest and hands (paper 000 §III-A).

The paper finds them with Haar cascades; here the default is a geometric locator on the person's
mask: the body axis from the mask's principal axis, the head at the warmer end (bare skin against
clothing), the neck and chest at anthropometric fractions of stature along the axis (Drillis &
Contini 1966: head 0.13, neck to 0.18, chest to 0.40 of stature), the hands as the warm skin
blobs away from the head. Any callable with the ``PartLocator`` signature can replace it, and a
``verify`` callable (e.g. a trained cascade) can prune or correct what it returns.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Protocol

import cv2
import numpy as np

Box = tuple[int, int, int, int]

# fractions of stature from the crown (Drillis & Contini 1966, Winter fig. 4.1)
HEAD_FRAC = (0.0, 0.13)
NECK_FRAC = (0.11, 0.18)
CHEST_FRAC = (0.18, 0.40)
HAND_SKIN_K = 3.0  # hands run 1-3 K below the face; clothing further below
UPRIGHT_ASPECT = 1.4  # box taller than this x its width: the head is at the top


@dataclass(frozen=True)
class BodyParts:
    """Part boxes in image pixels (x, y, w, h); None where the part is not found."""

    head: Box | None = None
    neck: Box | None = None
    chest: Box | None = None
    hand_left: Box | None = None
    hand_right: Box | None = None
    axis_xy: tuple[float, float] = (0.0, 1.0)  # unit vector crown -> feet, image coordinates

    def as_dict(self) -> dict[str, Box]:
        names = ("head", "neck", "chest", "hand_left", "hand_right")
        return {n: getattr(self, n) for n in names if getattr(self, n) is not None}


class PartLocator(Protocol):
    def __call__(self, image: np.ndarray, box_xywh: Box, mask: np.ndarray | None) -> BodyParts: ...


def _crop(image: np.ndarray, box_xywh) -> tuple[np.ndarray, int, int]:
    h, w = image.shape[:2]
    x, y, bw, bh = (int(round(v)) for v in box_xywh)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + bw, w), min(y + bh, h)
    return image[y0:y1, x0:x1], x0 - x, y0 - y


def person_mask(crop: np.ndarray) -> np.ndarray:
    """Warm pixels of a person crop when detection gave no mask: Otsu on the crop's values."""
    img = crop.astype(np.float32)
    lo, hi = float(img.min()), float(img.max())
    if hi <= lo:
        return np.zeros(img.shape, bool)
    u8 = np.rint((img - lo) * (255.0 / (hi - lo))).astype(np.uint8)
    _, binary = cv2.threshold(u8, 0, 1, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    return binary.astype(bool)


def _bbox(sel: np.ndarray, ox: int, oy: int) -> Box | None:
    ys, xs = np.nonzero(sel)
    if len(xs) == 0:
        return None
    return (ox + int(xs.min()), oy + int(ys.min()), int(xs.max() - xs.min() + 1),
            int(ys.max() - ys.min() + 1))


def locate_parts(
    image: np.ndarray,
    box_xywh,
    mask: np.ndarray | None = None,
    *,
    unit_k: float = 1.0,
) -> BodyParts:
    """Geometric body parts of the person in ``box_xywh`` of ``image`` (kelvin or levels;
    ``unit_k`` is the kelvin per unit, for the hand skin threshold)."""
    crop, dx, dy = _crop(image, box_xywh)
    if crop.size == 0:
        return BodyParts()
    if mask is not None:
        m = np.asarray(mask, bool)
        m = m[dy : dy + crop.shape[0], dx : dx + crop.shape[1]]
        if m.shape != crop.shape:
            m = person_mask(crop)
    else:
        m = person_mask(crop)
    ys, xs = np.nonzero(m)
    if len(xs) < 10:
        return BodyParts()
    x0 = int(round(box_xywh[0])) + dx
    y0 = int(round(box_xywh[1])) + dy
    pts = np.stack([xs, ys], 1).astype(np.float64)
    bh, bw = crop.shape
    if bh > UPRIGHT_ASPECT * bw:
        axis = np.array([0.0, 1.0])
    else:
        c = pts - pts.mean(0)
        _, vecs = np.linalg.eigh(c.T @ c)
        axis = vecs[:, -1]
        if axis[1] < 0 or (abs(axis[1]) < 1e-9 and axis[0] < 0):
            axis = -axis
    s = (pts - pts.mean(0)) @ axis
    lo, hi = float(s.min()), float(s.max())
    length = max(hi - lo, 1.0)
    vals = crop[ys, xs].astype(np.float64)
    if not bh > UPRIGHT_ASPECT * bw:
        # head at the warmer end: bare face against clothed legs
        end = 0.15 * length
        a, b = vals[s <= lo + end], vals[s >= hi - end]
        if len(a) and len(b) and np.percentile(b, 90) > np.percentile(a, 90):
            axis, s = -axis, -s
            lo, hi = -hi, -lo
    f = (s - lo) / length  # 0 at the crown, 1 at the feet
    sel = np.zeros(m.shape, bool)

    def part(fr: tuple[float, float]) -> Box | None:
        sel[:] = False
        k = (f >= fr[0]) & (f < fr[1])
        sel[ys[k], xs[k]] = True
        return _bbox(sel, x0, y0)

    head, neck, chest = part(HEAD_FRAC), part(NECK_FRAC), part(CHEST_FRAC)
    hands = _hands(crop, m, f, xs, ys, vals, axis, unit_k)
    hl = hr = None
    if hands:
        hands.sort(key=lambda hb: hb[0])
        hl = (x0 + hands[0][0], y0 + hands[0][1], hands[0][2], hands[0][3])
        if len(hands) > 1:
            hr = (x0 + hands[-1][0], y0 + hands[-1][1], hands[-1][2], hands[-1][3])
    return BodyParts(head, neck, chest, hl, hr, (float(axis[0]), float(axis[1])))


def _hands(crop, m, f, xs, ys, vals, axis, unit_k) -> list[Box]:
    """Warm skin blobs below the neck, far from the body axis: up to two."""
    headv = vals[f < HEAD_FRAC[1]]
    if len(headv) == 0:
        return []
    skin = np.percentile(headv, 75) - HAND_SKIN_K / unit_k
    cand = np.zeros(m.shape, np.uint8)
    k = (f > CHEST_FRAC[0]) & (vals >= skin)
    cand[ys[k], xs[k]] = 1
    n, _, stats, cents = cv2.connectedComponentsWithStats(cand, connectivity=8)
    if n <= 1:
        return []
    # the torso's own skin (a bare chest) is near the axis; hands are at the sides or ends
    centre = np.array([xs.mean(), ys.mean()])
    perp = np.array([-axis[1], axis[0]])
    blobs = []
    for i in range(1, n):
        if stats[i, 4] < 3:
            continue
        side = abs(float((cents[i] - centre) @ perp))
        blobs.append((side * np.sqrt(stats[i, 4]), tuple(int(v) for v in stats[i, :4])))
    blobs.sort(key=lambda b: -b[0])
    return [b[1] for b in blobs[:2]]


def located_parts(
    locator: PartLocator = locate_parts,
    verify: Callable[[np.ndarray, BodyParts], BodyParts] | None = None,
) -> PartLocator:
    """A locator followed by an optional verifier (e.g. a trained classifier's check)."""

    def run(image: np.ndarray, box_xywh: Box, mask: np.ndarray | None) -> BodyParts:
        parts = locator(image, box_xywh, mask)
        return verify(image, parts) if verify is not None else parts

    return run


def drop_parts(parts: BodyParts, *names: str) -> BodyParts:
    """``parts`` without the named ones (a verifier's building block)."""
    return replace(parts, **{n: None for n in names})
