"""Haar-like features over integral images, evaluated for many windows at once.

A feature is up to three weighted rectangles relative to the window origin, in the form
``opencv_traincascade`` writes: the first rectangle covers the whole feature with weight -1, the
others carry +2, +3 or +9 so that a flat patch gives zero. Values are normalised like OpenCV's
``HaarEvaluator``: divided by ``area * std`` of the window shrunk by one pixel on each side, and
windows with std <= 10 grey levels are rejected before any stage. The float32 arithmetic below
follows that evaluator so thermscout and ``cv2.CascadeClassifier`` make the same decisions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from thermscout.cascade.errors import CascadeError

# OpenCV HaarEvaluator::setWindow: a window passes only if area / sqrt(area*sqsum - sum^2) < 0.1,
# i.e. its grey-level std over the inner rectangle exceeds 10.
OPENCV_MIN_STD = 10.0

MODES = ("basic", "core", "all")


@dataclass(frozen=True)
class HaarFeatures:
    """``rects`` int32 (F, 3, 4) x, y, w, h; ``weights`` float32 (F, 3), 0 for an unused rect."""

    rects: np.ndarray
    weights: np.ndarray

    def __len__(self) -> int:
        return len(self.rects)

    def subset(self, index: np.ndarray) -> HaarFeatures:
        index = np.asarray(index, dtype=np.int64)
        return HaarFeatures(self.rects[index], self.weights[index])


def haar_features(
    width: int,
    height: int,
    *,
    mode: str = "basic",
    max_features: int | None = None,
    rng: np.random.Generator | int | None = 0,
) -> HaarFeatures:
    """All upright Haar-like features of a ``width`` x ``height`` window (OpenCV's generator).

    ``mode`` "basic": two- and three-rect edges/lines and the 2x2 checker; "core" adds four-wide
    lines and the 3x3 centre-surround. ``max_features`` keeps a random subset (training time).
    """
    if mode not in MODES:
        raise CascadeError(f"feature mode must be one of {MODES}, got {mode!r}")
    if width < 3 or height < 3:
        raise CascadeError(f"window must be at least 3x3, got {width}x{height}")
    rows: list[tuple] = []
    for x in range(width):
        for y in range(height):
            for dx in range(1, width + 1):
                for dy in range(1, height + 1):
                    if x + dx * 2 <= width and y + dy <= height:
                        rows.append((x, y, dx * 2, dy, -1, x + dx, y, dx, dy, 2, 0, 0, 0, 0, 0))
                    if x + dx <= width and y + dy * 2 <= height:
                        rows.append((x, y, dx, dy * 2, -1, x, y + dy, dx, dy, 2, 0, 0, 0, 0, 0))
                    if x + dx * 3 <= width and y + dy <= height:
                        rows.append((x, y, dx * 3, dy, -1, x + dx, y, dx, dy, 3, 0, 0, 0, 0, 0))
                    if x + dx <= width and y + dy * 3 <= height:
                        rows.append((x, y, dx, dy * 3, -1, x, y + dy, dx, dy, 3, 0, 0, 0, 0, 0))
                    if mode != "basic":
                        if x + dx * 4 <= width and y + dy <= height:
                            rows.append((x, y, dx * 4, dy, -1, x + dx, y, dx * 2, dy, 2, 0, 0, 0, 0, 0))
                        if x + dx <= width and y + dy * 4 <= height:
                            rows.append((x, y, dx, dy * 4, -1, x, y + dy, dx, dy * 2, 2, 0, 0, 0, 0, 0))
                    if x + dx * 2 <= width and y + dy * 2 <= height:
                        rows.append(
                            (x, y, dx * 2, dy * 2, -1, x, y, dx, dy, 2, x + dx, y + dy, dx, dy, 2)
                        )
                    if mode != "basic" and x + dx * 3 <= width and y + dy * 3 <= height:
                        rows.append(
                            (x, y, dx * 3, dy * 3, -1, x + dx, y + dy, dx, dy, 9, 0, 0, 0, 0, 0)
                        )
    table = np.asarray(rows, dtype=np.float64).reshape(-1, 3, 5)
    feats = HaarFeatures(table[:, :, :4].astype(np.int32), table[:, :, 4].astype(np.float32))
    if max_features is not None and len(feats) > max_features:
        gen = np.random.default_rng(rng)
        feats = feats.subset(np.sort(gen.choice(len(feats), max_features, replace=False)))
    return feats


def integral(images: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sum and squared-sum integral images, int64 (..., H+1, W+1) with a zero first row/column."""
    img = np.asarray(images)
    if img.dtype != np.uint8:
        raise CascadeError(f"cascade images must be 8-bit (uint8), got {img.dtype}")
    pad = [(0, 0)] * (img.ndim - 2) + [(1, 0), (1, 0)]
    v = img.astype(np.int64)
    ii = np.pad(v.cumsum(-1).cumsum(-2), pad)
    sq = np.pad((v * v).cumsum(-1).cumsum(-2), pad)
    return ii, sq


def rect_sums(ii_flat: np.ndarray, base: np.ndarray, stride: int, rects: np.ndarray) -> np.ndarray:
    """Sums of rectangles ``rects`` (K, 4) placed at window origins ``base`` -> int64 (M, K)."""
    x, y, w, h = (rects[:, i].astype(np.int64) for i in range(4))
    tl = y * stride + x
    tr = tl + w
    bl = tl + h * stride
    br = bl + w
    b = base[:, None]
    return ii_flat[b + br] - ii_flat[b + tr] - ii_flat[b + bl] + ii_flat[b + tl]


def window_norm(
    ii_flat: np.ndarray, sq_flat: np.ndarray, base: np.ndarray, stride: int, width: int, height: int
) -> tuple[np.ndarray, np.ndarray]:
    """OpenCV's variance normalisation factor (float32) and the std > 10 gate, per window."""
    inner = np.array([[1, 1, width - 2, height - 2]])
    s = rect_sums(ii_flat, base, stride, inner)[:, 0].astype(np.float64)
    q = rect_sums(sq_flat, base, stride, inner)[:, 0].astype(np.float64)
    area = float((width - 2) * (height - 2))
    nf = area * q - s * s
    ok = nf > 0
    root = np.sqrt(np.where(ok, nf, 1.0))
    norm = np.where(ok, (1.0 / root), 1.0).astype(np.float32)
    valid = ok & (area * norm.astype(np.float64) < 1.0 / OPENCV_MIN_STD)
    return norm, valid


def feature_values(
    ii_flat: np.ndarray,
    base: np.ndarray,
    stride: int,
    feats: HaarFeatures,
    norm: np.ndarray,
    *,
    chunk: int = 4096,
) -> np.ndarray:
    """Normalised feature values float32 (M windows, F features), OpenCV's float32 arithmetic."""
    base = np.asarray(base, dtype=np.int64)
    out = np.empty((len(base), len(feats)), dtype=np.float32)
    third = feats.weights[:, 2] != 0
    for start in range(0, len(base), chunk):
        b = base[start : start + chunk]
        val = np.zeros((len(b), len(feats)), dtype=np.float32)
        for r in range(3):
            sums = rect_sums(ii_flat, b, stride, feats.rects[:, r]).astype(np.float32)
            term = sums * feats.weights[:, r]
            if r < 2:
                val += term
            else:
                val[:, third] += term[:, third]
        out[start : start + chunk] = val * norm[start : start + chunk, None]
    return out


def corner_matrix(feats: HaarFeatures, width: int, height: int) -> sparse.csr_matrix:
    """Sparse ((H+1)*(W+1), F) matrix of signed rectangle-corner weights: a flat window integral
    image times it gives every raw feature value. The values are integers far below 2**24, so
    they are exact and equal OpenCV's float32 sums; only the normalising product rounds."""
    stride = width + 1
    rows, cols, vals = [], [], []
    for r in range(3):
        x, y, w, h = (feats.rects[:, r, i].astype(np.int64) for i in range(4))
        wt = feats.weights[:, r].astype(np.float64)
        tl = y * stride + x
        for off, sign in ((tl, 1.0), (tl + w, -1.0), (tl + h * stride, -1.0),
                          (tl + h * stride + w, 1.0)):
            rows.append(off)
            cols.append(np.arange(len(feats)))
            vals.append(sign * wt)
    m = sparse.coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=((height + 1) * stride, len(feats)),
    )
    return m.tocsr()


def window_stack_values(
    windows: np.ndarray, feats: HaarFeatures, *, chunk: int = 2048
) -> tuple[np.ndarray, np.ndarray]:
    """Feature values (N, F) and the OpenCV std gate (N,) of a stack of (N, H, W) uint8 windows."""
    if windows.ndim != 3:
        raise CascadeError(f"windows must be (N, H, W), got shape {windows.shape}")
    n, h, w = windows.shape
    corners = corner_matrix(feats, w, h).T.tocsr()  # (F, P)
    out = np.empty((n, len(feats)), dtype=np.float32)
    valid = np.empty(n, dtype=bool)
    for start in range(0, n, chunk):
        ii, sq = integral(windows[start : start + chunk])
        m = len(ii)
        ii_f, sq_f = ii.reshape(m, -1), sq.reshape(m, -1)
        base = np.arange(m, dtype=np.int64) * ii_f.shape[1]
        norm, ok = window_norm(ii_f.reshape(-1), sq_f.reshape(-1), base, w + 1, w, h)
        raw = (corners @ ii_f.T.astype(np.float64)).T
        out[start : start + m] = raw.astype(np.float32) * norm[:, None]
        valid[start : start + m] = ok
    return out, valid
