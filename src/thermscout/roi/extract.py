"""ROI definition and extraction (paper 000 §III-B).

Inside a body part: a 5x5 Gaussian softens the edges, an interval threshold [T1, T2] (eq. 3)
keeps the warmest band of pixels (arteries and veins run warmest), connected regions of
100-1500 px survive, their bounding rectangles are pruned by non-maximum suppression at 65 %
overlap, and each survivor gives a square ROI of 10, 30 or 60 px (§III-D).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from thermscout.errors import ConfigError

GAUSS_KSIZE = 5  # paper 000 §III-B: 5x5 Gaussian
# paper 000 eq. (3): an interval 5 units wide on the 8-bit AGC scale. In kelvin: the A35's AGC
# spreads a ~25 K indoor scene over 256 levels, so 5 levels ~ 0.5 K.
BAND_UNITS_8BIT = 5.0
BAND_K = 0.5
MIN_AREA_PX = 100  # paper 000 §III-B: connected regions larger than 100 px ...
MAX_AREA_PX = 1500  # ... and smaller than 1500 px (at 320 x 250)
NMS_OVERLAP = 0.65  # paper 000 §III-B: suppress rectangles 65 % inside another
ROI_SIZES_PX = (10, 30, 60)  # paper 000 §III-D: ROI windows tried


@dataclass(frozen=True)
class Region:
    """A thresholded region: bounding ``box_xywh``, ``area_px``, ``mean`` value, ``peak_xy``."""

    box_xywh: tuple[int, int, int, int]
    area_px: int
    mean: float
    peak_xy: tuple[int, int]


def overlap_of_smaller(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Intersection area / area of the smaller box, for box ``a`` (4,) against boxes ``b`` (N, 4)."""
    x0 = np.maximum(a[0], b[:, 0])
    y0 = np.maximum(a[1], b[:, 1])
    x1 = np.minimum(a[0] + a[2], b[:, 0] + b[:, 2])
    y1 = np.minimum(a[1] + a[3], b[:, 1] + b[:, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    smaller = np.minimum(a[2] * a[3], b[:, 2] * b[:, 3])
    return inter / np.maximum(smaller, 1e-12)


def nms(boxes_xywh: np.ndarray, scores: np.ndarray, *, overlap: float = NMS_OVERLAP) -> np.ndarray:
    """Indices of the boxes kept, best score first. A box is dropped when ``overlap`` or more of
    it (or of a smaller kept box) lies inside a better-scored kept box: the paper's "rectangles
    totally or partially within other rectangles". OpenCV's NMSBoxes uses IoU, which keeps a
    small box wholly inside a large one, so this one is written here."""
    boxes = np.asarray(boxes_xywh, dtype=np.float64).reshape(-1, 4)
    order = np.argsort(-np.asarray(scores, dtype=np.float64), kind="stable")
    keep: list[int] = []
    for i in order:
        if keep and (overlap_of_smaller(boxes[i], boxes[keep]) >= overlap).any():
            continue
        keep.append(int(i))
    return np.asarray(keep, dtype=np.int64)


def threshold_regions(
    image: np.ndarray,
    *,
    band: float,
    top: float | None = None,
    valid: np.ndarray | None = None,
    min_area_px: int = MIN_AREA_PX,
    max_area_px: int = MAX_AREA_PX,
    ksize: int = GAUSS_KSIZE,
) -> list[Region]:
    """Regions of ``image`` (one body part, any units) inside [T1, T2] = [top - band, top]
    (eq. 3) after a ``ksize`` Gaussian; ``top`` defaults to the part's smoothed maximum."""
    if band <= 0:
        raise ConfigError(f"band must be > 0, got {band}")
    if not 0 < min_area_px <= max_area_px:
        raise ConfigError(f"need 0 < min_area_px <= max_area_px, got {min_area_px}, {max_area_px}")
    img = np.asarray(image, dtype=np.float32)
    smooth = cv2.GaussianBlur(img, (ksize, ksize), 0)
    inside = np.ones(img.shape, bool) if valid is None else np.asarray(valid, bool)
    if not inside.any():
        return []
    t2 = float(smooth[inside].max()) if top is None else float(top)
    binary = ((smooth >= t2 - band) & (smooth <= t2) & inside).astype(np.uint8)  # eq. (3)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    out = []
    for k in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[k])
        if not min_area_px <= area <= max_area_px:
            continue
        sel = labels[y : y + h, x : x + w] == k
        vals = np.where(sel, smooth[y : y + h, x : x + w], -np.inf)
        py, px = np.unravel_index(int(np.argmax(vals)), vals.shape)
        out.append(Region((x, y, w, h), area, float(smooth[y : y + h, x : x + w][sel].mean()),
                          (x + int(px), y + int(py))))
    return out


def square_roi(
    centre_xy: tuple[float, float], size_px: int, shape_hw: tuple[int, int]
) -> tuple[int, int, int, int]:
    """A ``size_px`` square centred on ``centre_xy``, shifted (and if need be shrunk) to fit."""
    h, w = shape_hw
    s = int(min(size_px, w, h))
    x = int(round(centre_xy[0] - s / 2))
    y = int(round(centre_xy[1] - s / 2))
    return (min(max(x, 0), w - s), min(max(y, 0), h - s), s, s)


def extract_rois(
    image: np.ndarray,
    *,
    band: float,
    valid: np.ndarray | None = None,
    min_area_px: int = MIN_AREA_PX,
    max_area_px: int = MAX_AREA_PX,
    overlap: float = NMS_OVERLAP,
    size_px: int | None = ROI_SIZES_PX[0],
) -> list[tuple[int, int, int, int]]:
    """Paper 000 §III-B end to end: regions -> rectangles -> NMS; best (warmest) first.

    With ``size_px`` each kept rectangle becomes a square ROI of that size centred on the
    region's warmest pixel; with None the rectangles themselves are returned."""
    regions = threshold_regions(image, band=band, valid=valid, min_area_px=min_area_px,
                                max_area_px=max_area_px)
    if not regions:
        return []
    boxes = np.array([r.box_xywh for r in regions], dtype=np.float64)
    keep = nms(boxes, np.array([r.mean for r in regions]), overlap=overlap)
    if size_px is None:
        return [regions[i].box_xywh for i in keep]
    return [square_roi(regions[i].peak_xy, size_px, image.shape[:2]) for i in keep]
