"""Geometry of boxes (x, y, w, h): intersections, IoU, coverage — one place for every stage."""

from __future__ import annotations

import numpy as np


def intersection_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Intersection area of every box of ``a`` (N, 4 xywh) with every box of ``b`` (M, 4)."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 4)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 4)
    iw = np.minimum(a[:, 0:1] + a[:, 2:3], b[:, 0] + b[:, 2]) - np.maximum(a[:, 0:1], b[:, 0])
    ih = np.minimum(a[:, 1:2] + a[:, 3:4], b[:, 1] + b[:, 3]) - np.maximum(a[:, 1:2], b[:, 1])
    return np.maximum(iw, 0.0) * np.maximum(ih, 0.0)


def areas(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64).reshape(-1, 4)
    return a[:, 2] * a[:, 3]


def iou_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Intersection over union of every box of ``a`` with every box of ``b`` (0 for empty boxes)."""
    inter = intersection_matrix(a, b)
    union = areas(a)[:, None] + areas(b)[None, :] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def inside_fraction(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Fraction of each box of ``a`` that lies in each box of ``b``."""
    return intersection_matrix(a, b) / np.maximum(areas(a)[:, None], 1e-12)


def intersection(a, b) -> float:
    """Intersection area of two boxes; plain floats, for loops over a handful of boxes per frame
    (where NumPy's per-call cost exceeds the arithmetic)."""
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    return float(max(w, 0.0) * max(h, 0.0))


def overlap_box(a, b) -> np.ndarray:
    """The box (x, y, w, h) where boxes ``a`` and ``b`` overlap (zero width or height if none)."""
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    return np.array([x0, y0, max(0.0, min(a[0] + a[2], b[0] + b[2]) - x0), max(0.0, min(a[1] + a[3], b[1] + b[3]) - y0)])


def iou(a, b) -> float:
    """Intersection over union of two boxes (``intersection``'s plain-float form)."""
    inter = intersection(a, b)
    return inter / max(a[2] * a[3] + b[2] * b[3] - inter, 1e-9)


def union(a: np.ndarray) -> tuple[float, float, float, float]:
    """The box (x, y, w, h) holding every box of ``a`` (N ≥ 1, 4 xywh)."""
    b = np.asarray(a, dtype=np.float64).reshape(-1, 4)
    x0, y0 = float(b[:, 0].min()), float(b[:, 1].min())
    return x0, y0, float((b[:, 0] + b[:, 2]).max()) - x0, float((b[:, 1] + b[:, 3]).max()) - y0
