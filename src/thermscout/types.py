"""Shared result types: frames and detections.

Units are explicit: a frame holds either kelvin (float32), raw sensor counts (uint16) or 8-bit
AGC display levels (uint8, no absolute meaning). Conversions live in ``thermscout.radiometry``.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from thermscout.errors import FrameError


class Units(str, enum.Enum):
    KELVIN = "kelvin"
    COUNTS = "counts"
    AGC = "agc"

    @property
    def dtype(self) -> np.dtype:
        return _DTYPES[self]

    @property
    def radiometric(self) -> bool:
        return self is not Units.AGC


_DTYPES = {
    Units.KELVIN: np.dtype(np.float32),
    Units.COUNTS: np.dtype(np.uint16),
    Units.AGC: np.dtype(np.uint8),
}


@dataclass(frozen=True)
class PlanckCalib:
    """FLIR Planck constants: T = B / ln(R1 / (R2 * (S + O)) + F), S in counts."""

    # Typical values read from FLIR camera metadata; each camera has its own.
    r1: float = 21_106.77
    r2: float = 0.012_545_258
    b: float = 1_501.0
    f: float = 1.0
    o: float = -7_340.0


@dataclass(frozen=True, eq=False)
class Frame:
    """One thermal image: ``data`` (H, W) in ``units``, taken at ``t_s`` seconds.

    ``index`` is the 0-based position in its source. ``calib`` carries the Planck constants of
    a ``counts`` frame; ``meta`` holds source facts (file name, ambient temperature, ...).
    """

    data: np.ndarray
    t_s: float
    units: Units
    index: int = 0
    calib: PlanckCalib | None = None
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        d = self.data
        if not isinstance(d, np.ndarray) or d.ndim != 2:
            raise FrameError(f"frame data must be a 2-D array, got {getattr(d, 'shape', type(d))}")
        if d.size == 0:
            raise FrameError("frame data is empty")
        if d.dtype != self.units.dtype:
            raise FrameError(
                f"{self.units.value} frame must be {self.units.dtype}, got {d.dtype}"
            )
        if self.units is Units.KELVIN and not np.isfinite(d).all():
            raise FrameError(f"frame {self.index} has NaN or infinite values")

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.data.shape[0]), int(self.data.shape[1]))

    @property
    def radiometric(self) -> bool:
        return self.units.radiometric


@dataclass(frozen=True, eq=False)
class Detections:
    """Detections in one frame, one array per field (N rows).

    ``boxes_xywh`` float (N, 4) in pixels; ``scores`` float (N,) in [0, 1]; ``ids`` int (N,),
    -1 when untracked; ``masks`` an optional tuple of N boolean arrays, each the size of its
    box rounded to whole pixels (``int(round(w))`` columns by ``int(round(h))`` rows).
    """

    boxes_xywh: np.ndarray
    scores: np.ndarray
    ids: np.ndarray
    masks: tuple[np.ndarray, ...] | None = None

    def __post_init__(self) -> None:
        n = len(self.boxes_xywh)
        if self.boxes_xywh.shape != (n, 4):
            raise FrameError(f"boxes_xywh must be (N, 4), got {self.boxes_xywh.shape}")
        if self.scores.shape != (n,) or self.ids.shape != (n,):
            raise FrameError("scores and ids must have one entry per box")
        if self.masks is not None and len(self.masks) != n:
            raise FrameError("masks must have one entry per box")

    @classmethod
    def empty(cls) -> Detections:
        return cls(np.zeros((0, 4)), np.zeros(0), np.zeros(0, dtype=np.int64))

    @classmethod
    def from_lists(
        cls,
        boxes_xywh: Any,
        scores: Any,
        ids: Any = None,
        masks: tuple[np.ndarray, ...] | None = None,
    ) -> Detections:
        boxes = np.asarray(boxes_xywh, dtype=np.float64).reshape(-1, 4)
        sc = np.asarray(scores, dtype=np.float64).reshape(-1)
        idv = (
            np.full(len(boxes), -1, dtype=np.int64)
            if ids is None
            else np.asarray(ids, dtype=np.int64).reshape(-1)
        )
        return cls(boxes, sc, idv, masks)

    def __len__(self) -> int:
        return len(self.boxes_xywh)

    def __getitem__(self, keep: Any) -> Detections:
        keep = np.asarray(keep)
        if keep.dtype == bool:
            keep = np.flatnonzero(keep)
        masks = None if self.masks is None else tuple(self.masks[i] for i in keep)
        return Detections(self.boxes_xywh[keep], self.scores[keep], self.ids[keep], masks)

    def widened(self, px: int, shape: tuple[int, int]) -> Detections:
        """Every box grown by ``px`` pixels on each side, clipped to a frame of ``shape`` (H, W);
        masks padded with False to their new boxes."""
        if px < 0:
            raise FrameError(f"px must be >= 0, got {px}")
        if px == 0 or len(self) == 0:
            return self
        hh, ww = shape
        b = self.boxes_xywh
        x0, y0 = np.maximum(b[:, 0] - px, 0.0), np.maximum(b[:, 1] - px, 0.0)
        x1 = np.minimum(b[:, 0] + b[:, 2] + px, float(ww))
        y1 = np.minimum(b[:, 1] + b[:, 3] + px, float(hh))
        boxes = np.stack([x0, y0, np.maximum(x1 - x0, 0.0), np.maximum(y1 - y0, 0.0)], 1)
        masks = None
        if self.masks is not None:
            masks = tuple(_pad_mask(m, int(round(b[i, 0] - x0[i])), int(round(b[i, 1] - y0[i])),
                                    (int(round(boxes[i, 3])), int(round(boxes[i, 2]))))
                          for i, m in enumerate(self.masks))
        return Detections(boxes, self.scores, self.ids, masks)


def _pad_mask(mask: np.ndarray, left: int, top: int, size: tuple[int, int]) -> np.ndarray:
    """``mask`` placed at (``left``, ``top``) in a False array of ``size`` (rows, cols), cut where
    it overhangs."""
    out = np.zeros(size, bool)
    h, w = min(mask.shape[0], size[0] - top), min(mask.shape[1], size[1] - left)
    if h > 0 and w > 0:
        out[top:top + h, left:left + w] = mask[:h, :w]
    return out


def is_frozen(prev: np.ndarray | None, cur: np.ndarray) -> bool:
    """True when ``cur`` repeats ``prev`` exactly: a camera shows its last image while the shutter
    is closed for a flat-field correction (a live sensor never repeats every pixel's noise).  A
    sparse grid is compared first, the whole image only when it matches."""
    return (prev is not None and prev.shape == cur.shape
            and bool(np.array_equal(prev[::7, ::5], cur[::7, ::5])) and bool(np.array_equal(prev, cur)))
