"""The ROI signal (paper 000 §III-C): per-frame values, equalisation, ROI following, frozen frames."""

from __future__ import annotations

import cv2
import numpy as np

from thermscout.radiometry import counts_to_kelvin
from thermscout.types import Frame, Units

EQ_LEVELS = 256  # paper 000 eq. (4)-(5): L grey levels of the 8-bit image


def working_image(frame: Frame) -> np.ndarray:
    """The frame as float32: kelvin for radiometric frames, 0-255 levels for AGC frames."""
    if frame.units is Units.KELVIN:
        return frame.data
    if frame.units is Units.COUNTS:
        if frame.calib is None:
            from thermscout.errors import UnitsError

            raise UnitsError("a counts frame needs its Planck calibration (frame.calib)")
        return counts_to_kelvin(frame.data, frame.calib).astype(np.float32)
    return frame.data.astype(np.float32)


def equalize(image: np.ndarray, *, span: tuple[float, float] | None = None) -> np.ndarray:
    """Histogram equalisation, eq. (4)-(5): s_k = sum_{j<=k} n_j / n over L = 256 levels.

    8-bit input goes straight to OpenCV's ``equalizeHist`` (which implements eq. 4-5); other
    input is first mapped linearly to 8 bits over ``span`` (default: its 1-99 % range), as an
    AGC camera would, then equalised. Returns float32 levels 0-255."""
    if image.dtype == np.uint8:
        u8 = image
    else:
        img = np.asarray(image, dtype=np.float32)
        lo, hi = span if span is not None else np.percentile(img[::2, ::2], (1.0, 99.0))
        hi = max(float(hi), float(lo) + 1e-6)
        u8 = np.clip(np.rint((img - lo) * (255.0 / (hi - lo))), 0, 255).astype(np.uint8)
    return cv2.equalizeHist(u8).astype(np.float32)


def is_frozen(prev: np.ndarray | None, cur: np.ndarray) -> bool:
    """True when ``cur`` repeats ``prev`` exactly: a camera shows its last image while the shutter
    is closed for a flat-field correction (a live sensor never repeats every pixel's noise)."""
    return prev is not None and prev.shape == cur.shape and bool(np.array_equal(prev, cur))


def subpixel_mean(image: np.ndarray, roi_xywh, shift_xy=(0.0, 0.0)) -> float:
    """Mean of ``image`` over ``roi_xywh`` moved by a sub-pixel ``shift_xy`` (bilinear)."""
    x, y, w, h = roi_xywh
    cx = x + (w - 1) / 2.0 + float(shift_xy[0])
    cy = y + (h - 1) / 2.0 + float(shift_xy[1])
    patch = cv2.getRectSubPix(np.asarray(image, np.float32), (int(w), int(h)), (cx, cy))
    return float(patch.mean())


class PatchFollower:
    """Follow a patch by phase correlation against its first appearance (no drift build-up).

    ``coarse_xy`` (e.g. the detection box's displacement) says roughly where to look; phase
    correlation measures the rest to a fraction of a pixel. The result is the shift of the
    patch content since the reference frame."""

    def __init__(self, image: np.ndarray, box_xywh, *, margin_px: int = 4) -> None:
        x, y, w, h = (int(round(v)) for v in box_xywh)
        self.box = (x - margin_px, y - margin_px, w + 2 * margin_px, h + 2 * margin_px)
        self.ref = self._patch(image, self.box, (0.0, 0.0))
        self.window = cv2.createHanningWindow((self.box[2], self.box[3]), cv2.CV_32F)
        self.shift = (0.0, 0.0)
        self.response = 1.0

    @staticmethod
    def _patch(image: np.ndarray, box, shift_xy) -> np.ndarray:
        x, y, w, h = box
        centre = (x + (w - 1) / 2.0 + shift_xy[0], y + (h - 1) / 2.0 + shift_xy[1])
        p = cv2.getRectSubPix(np.asarray(image, np.float32), (w, h), centre)
        return p - p.mean()

    def update(self, image: np.ndarray, coarse_xy=(0.0, 0.0)) -> tuple[float, float]:
        guess = (float(round(coarse_xy[0])), float(round(coarse_xy[1])))
        cur = self._patch(image, self.box, guess)
        (dx, dy), self.response = cv2.phaseCorrelate(self.ref, cur, self.window)
        if not (np.isfinite(dx) and np.isfinite(dy)) or max(abs(dx), abs(dy)) > self.box[2] / 4:
            dx, dy = 0.0, 0.0  # lost: keep the coarse guess
        self.shift = (guess[0] + dx, guess[1] + dy)
        return self.shift
