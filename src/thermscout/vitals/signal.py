"""The ROI signal (paper 000 §III-C): per-frame values, equalisation, ROI following (frozen frames: ``types.is_frozen``)."""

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


def subpixel_mean(image: np.ndarray, roi_xywh, shift_xy=(0.0, 0.0)) -> float:
    """Mean of ``image`` over ``roi_xywh`` moved by a sub-pixel ``shift_xy`` (bilinear)."""
    x, y, w, h = roi_xywh
    cx = x + (w - 1) / 2.0 + float(shift_xy[0])
    cy = y + (h - 1) / 2.0 + float(shift_xy[1])
    patch = cv2.getRectSubPix(np.asarray(image, np.float32), (int(w), int(h)), (cx, cy))
    return float(patch.mean())


class PatchFollower:
    """Follow a patch to a fraction of a pixel: Lucas-Kanade translation against its first
    appearance (no drift build-up).

    The reference patch is smoothed (``sigma_px``) and its gradients fixed once; each update
    solves the 2x2 normal equations of the brightness-constancy residual (``iters`` Gauss-Newton
    steps from the previous shift). ``coarse_xy`` (e.g. the box displacement) reseeds the
    estimate when the person moves more than a pixel. The result is where the reference
    content now is, relative to where it was. Written out because OpenCV's ``phaseCorrelate``
    measured 2-3x noisier sub-pixel shifts on noisy thermal patches, and ``findTransformECC``
    re-derives the reference gradients every call."""

    def __init__(self, image: np.ndarray, box_xywh, *, margin_px: int = 4, sigma_px: float = 1.0,
                 iters: int = 2) -> None:
        x, y, w, h = (int(round(v)) for v in box_xywh)
        self.box = (x - margin_px, y - margin_px, max(w + 2 * margin_px, 4), max(h + 2 * margin_px, 4))
        self.sigma_px = sigma_px
        self.iters = iters
        self.centre = (self.box[0] + (self.box[2] - 1) / 2.0, self.box[1] + (self.box[3] - 1) / 2.0)
        self.ref = self._patch(image, (0.0, 0.0))
        gx = cv2.Sobel(self.ref, cv2.CV_32F, 1, 0, ksize=3) / 8.0
        gy = cv2.Sobel(self.ref, cv2.CV_32F, 0, 1, ksize=3) / 8.0
        a = np.array([[np.sum(gx * gx), np.sum(gx * gy)], [np.sum(gx * gy), np.sum(gy * gy)]],
                     dtype=np.float64)
        self._ok = bool(np.linalg.cond(a) < 1e6) and a[0, 0] > 0
        self._ainv = np.linalg.inv(a) if self._ok else np.zeros((2, 2))
        self._gx, self._gy = gx, gy
        self.shift = (0.0, 0.0)

    def _patch(self, image: np.ndarray, shift_xy) -> np.ndarray:
        w, h = self.box[2], self.box[3]
        c = (self.centre[0] + float(shift_xy[0]), self.centre[1] + float(shift_xy[1]))
        # smooth only the patch plus a border, not the whole frame
        pad = int(np.ceil(3 * self.sigma_px)) + 1
        p = cv2.getRectSubPix(np.asarray(image, np.float32), (w + 2 * pad, h + 2 * pad), c)
        if self.sigma_px > 0:
            p = cv2.GaussianBlur(p, (0, 0), self.sigma_px)
        return p[pad : pad + h, pad : pad + w]

    def update(self, image: np.ndarray, coarse_xy=(0.0, 0.0)) -> tuple[float, float]:
        d = np.array(self.shift, dtype=np.float64)
        coarse = np.asarray(coarse_xy, dtype=np.float64)
        if np.abs(coarse - d).max() > 1.5:
            d = coarse.copy()
        if self._ok:
            for _ in range(self.iters):
                e = self._patch(image, d) - self.ref
                step = -self._ainv @ np.array([np.sum(self._gx * e), np.sum(self._gy * e)])
                if not np.isfinite(step).all():
                    break
                d += np.clip(step, -1.0, 1.0)
        self.shift = (float(d[0]), float(d[1]))
        return self.shift
