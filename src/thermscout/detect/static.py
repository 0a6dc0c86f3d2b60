"""Human candidates from one frame: paper 001 §3.1, eq. (1)–(5), plus a kelvin-domain variant.

AGC (8-bit) frames follow the paper: normalise by γ / mean (eq. 1), replace incandescent pixels
above θ_i = 3·(5/4)·γ by the mean (eq. 2–3), binarise at θ_h = (5/4)(γ + σ) (eq. 4–5), keep blobs
of at least B_min pixels, B_min a fraction of the image area.  Optionally the mean of eq. (1) is
taken over a local window (``background_frac``) so that warm ground or roofs in aerial images do
not raise the threshold for the whole frame.

Radiometric frames arrive in kelvin.  A ratio threshold on kelvin has no meaning (1.25 × 293 K is
93 °C), so the kelvin variant thresholds a temperature *contrast*: a pixel is a candidate when it
is at least ``min_contrast_k`` (and ``contrast_sigmas`` robust standard deviations) warmer than
the scene background.  Pixels hotter than ``max_person_k`` (45 °C, hotter than living skin) play
the part of the paper's incandescent points and are replaced by the background.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from thermscout.detect.working import GAMMA

# Paper 001 eq. (2): θ_i = 3 × (5/4) γ; eq. (4): θ_h = (5/4)(γ + σ).
INCANDESCENT_FACTOR = 3.0 * 5.0 / 4.0
SOFT_TOLERANCE = 5.0 / 4.0
# Paper 001 §3.1: B_min is "a function of the image size"; we use this fraction of the area.
MIN_AREA_FRAC = 1.0 / 8000.0
# Kelvin variant: living skin is 30–37 °C, clothing a few kelvin above ambient.
MAX_PERSON_K = 318.15
MIN_CONTRAST_K = 2.0
CONTRAST_SIGMAS = 4.0
# Paper 001 §3.2.1 "ties" joining a head or legs split from the body: vertical closing over
# this fraction of the image height.
TIE_FRAC = 1.0 / 64.0


@dataclass(frozen=True)
class StaticResult:
    """Blobs of one frame: ``labels`` (H, W) int32, 0 = background, blob i has label i.

    ``stats`` (N+1, 5) from ``cv2.connectedComponentsWithStats`` (row 0 background); ``excess``
    (N+1,) the blob's mean value above the threshold in units of (threshold − background),
    so 0 at the threshold and 1 at twice the threshold contrast; ``keep`` (N+1,) bool, blobs of
    at least ``min_area`` pixels (row 0 False); ``hot`` (H, W) bool, the removed incandescent
    pixels.
    """

    labels: np.ndarray
    stats: np.ndarray
    excess: np.ndarray
    keep: np.ndarray
    min_area: int
    hot: np.ndarray


def min_area_px(shape: tuple[int, int], *, min_area_frac: float = MIN_AREA_FRAC) -> int:
    """B_min of paper 001 §3.1 for an image of ``shape`` (H, W), at least 4 pixels."""
    return max(4, int(round(shape[0] * shape[1] * min_area_frac)))


def tie_kernel(shape: tuple[int, int], *, tie_frac: float = TIE_FRAC) -> np.ndarray | None:
    """Vertical structuring element for the "ties" of paper 001 §3.2.1 (None when under 3 px)."""
    n = int(round(shape[0] * tie_frac)) | 1
    return None if n < 3 else cv2.getStructuringElement(cv2.MORPH_RECT, (1, n))


def local_mean(img: np.ndarray, frac: float) -> np.ndarray:
    """Box mean over a square window of ``frac`` × the shorter image side."""
    k = max(3, int(round(min(img.shape) * frac)) | 1)
    return cv2.boxFilter(img, cv2.CV_32F, (k, k), borderType=cv2.BORDER_REFLECT)


def paper_threshold(
    img: np.ndarray,
    *,
    gamma: float = GAMMA,
    background_frac: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (1)–(5) on an AGC image: (soft-threshold mask uint8 0/255, contrast image, hot mask).

    The contrast image is I' − γ on the normalised scale; its threshold is θ_h − γ.  With
    ``background_frac`` the mean of eq. (1) is a local box mean (of the image after removing
    incandescent pixels) instead of the frame mean.
    """
    mean = max(float(img.mean()), 1.0)
    norm = img * np.float32(gamma / mean)  # eq. (1)
    theta_i = INCANDESCENT_FACTOR * gamma  # eq. (2)
    hot = norm > theta_i
    if hot.any():  # eq. (3): incandescent pixels take the mean of the normalised image
        norm[hot] = float(norm[~hot].mean()) if (~hot).any() else gamma
    if background_frac is not None:
        norm = norm * (np.float32(gamma) / np.maximum(local_mean(norm, background_frac), 1.0))
    sigma = float(norm.std())
    theta_h = SOFT_TOLERANCE * (gamma + sigma)  # eq. (4)
    mask = np.where(norm > theta_h, np.uint8(255), np.uint8(0))  # eq. (5)
    scale = np.float32(1.0 / max(theta_h - gamma, 1e-6))
    return mask, (norm - np.float32(gamma)) * scale, hot


def kelvin_threshold(
    temp_k: np.ndarray,
    *,
    max_person_k: float = MAX_PERSON_K,
    min_contrast_k: float = MIN_CONTRAST_K,
    contrast_sigmas: float = CONTRAST_SIGMAS,
    background_frac: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Kelvin variant of eq. (1)–(5): (mask uint8 0/255, contrast image, hot mask).

    Background = the frame median (or a local box mean with ``background_frac``); spread = the
    median absolute deviation ×1.4826 of a subsample.  The contrast image is (T − background) in
    units of the threshold contrast, so 1 at the threshold.
    """
    hot = temp_k > max_person_k
    sample = temp_k[::4, ::4]
    bg = float(np.median(sample))
    mad = 1.4826 * float(np.median(np.abs(sample - bg)))
    contrast_k = max(min_contrast_k, contrast_sigmas * mad)
    t = temp_k
    if hot.any():
        t = temp_k.copy()
        t[hot] = bg
    base = local_mean(t, background_frac) if background_frac is not None else np.float32(bg)
    rel = (t - base) * np.float32(1.0 / contrast_k)
    mask = np.where(rel > 1.0, np.uint8(255), np.uint8(0))
    return mask, rel, hot


def static_blobs(
    mask: np.ndarray,
    contrast: np.ndarray,
    hot: np.ndarray,
    *,
    min_area: int,
    ties: np.ndarray | None,
    hot_margin_px: int = 2,
) -> StaticResult:
    """Blobs of a threshold mask (paper's B_r): ties, halo removal round hot spots, B_min."""
    if ties is not None:
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, ties)
    if hot.any():
        # The blurred rim of an incandescent spot passes through the person range; drop it too.
        k = 2 * hot_margin_px + 1
        rim = cv2.dilate(hot.view(np.uint8), np.ones((k, k), np.uint8))
        mask[rim > 0] = 0
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8, ltype=cv2.CV_32S)
    area = stats[:, cv2.CC_STAT_AREA].astype(np.float64)
    sums = np.bincount(labels.ravel(), weights=contrast.ravel(), minlength=n)
    excess = sums / np.maximum(area, 1.0) - 1.0
    keep = area >= min_area
    keep[0] = False
    return StaticResult(labels, stats, excess, keep, min_area, hot)
