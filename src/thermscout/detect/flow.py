"""Dense Lucas–Kanade flow without pyramids and the moments image: paper 001 §3.2.2.

OpenCV dropped the old dense ``cvCalcOpticalFlowLK`` (it is sparse-only now, with pyramids), so
the flow is computed here: per pixel, the 2×2 normal equations of Lucas & Kanade summed over a
window, i.e. five box filters over products of image gradients.  A small ridge term (Tikhonov)
gives the normal flow on straight edges and zero in uniform regions, where LK has no estimate.

The paper turns the flow into angle α and magnitude ("moments") images M, then: soft threshold
μ_s = 10 → M_s, opening → M_o, hard threshold μ_h = 25 → M_h, and keeps the blobs of M_o that
contain a blob of M_h (M_r).  The paper does not state the unit of M; its histogram lies in
[0, 64] with mean near 1.  We read M as ``MOMENTS_PER_PX`` × the displacement in pixels
between the two frames: sensor noise gives LK flow of about 0.1 px on textured ground, which is
the paper's mean of 1; μ_s is then 1 px and μ_h 2.5 px per frame pair.
"""

from __future__ import annotations

import cv2
import numpy as np

from thermscout.detect.working import median

# Paper 001 §3.2.2: moments soft and hard thresholds.
MU_SOFT = 10.0
MU_HARD = 25.0
# Our reading of the moments unit (module docstring); the paper's camera rate (§4: 5 fps).
MOMENTS_PER_PX = 10.0
PAPER_FPS = 5.0
LK_WINDOW = 7
# Ridge term: this many times the variance that sensor noise gives a Scharr gradient (noise
# measured on the current image), so flat noisy regions get no flow.
LK_RIDGE_NOISE = 4.0
LK_RIDGE_MIN = 1.0  # (grey levels per pixel)², against interpolation residue at sharp bars
# Variance of the 1/32-scaled Scharr derivative of unit white noise: 2·(3² + 10² + 3²)/32².
SCHARR_NOISE_GAIN = 236.0 / 1024.0
OPEN_SIZE = 3


NOISE_SAMPLES = 8192
_NOISE_KERNEL = np.array([[1, -2, 1], [-2, 4, -2], [1, -2, 1]], np.float32)


def noise_sigma(img: np.ndarray) -> float:
    """Sensor noise of one image (Immerkær's Laplacian-difference estimate, robust form).

    The kernel cancels smooth structure; on white noise its response has 6σ spread.
    """
    lap = cv2.filter2D(img[::2, ::2] if min(img.shape) > 128 else img, cv2.CV_32F, _NOISE_KERNEL)
    step = 2 if lap.size > NOISE_SAMPLES else 1  # a few thousand samples fix a median to ~1 %
    return 1.4826 * median(np.abs(lap[::step, ::step])) / 6.0


def lk_ridge(img: np.ndarray) -> float:
    """The default ``ridge`` of ``lucas_kanade`` for frames like ``img``: ``LK_RIDGE_NOISE`` × the
    gradient noise its sensor noise makes, at least ``LK_RIDGE_MIN``."""
    return max(LK_RIDGE_MIN, LK_RIDGE_NOISE * SCHARR_NOISE_GAIN * noise_sigma(img) ** 2)


def lucas_kanade(
    prev: np.ndarray,
    cur: np.ndarray,
    *,
    window: int = LK_WINDOW,
    ridge: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Dense LK flow (u, v) in pixels from ``prev`` to ``cur`` (float32, same shape).

    One Newton step of Lucas & Kanade from zero, no pyramid: reliable up to about a third of
    ``window`` pixels; larger motions come out smaller but not zero.  ``ridge`` (in squared
    grey levels per pixel, per window mean) defaults to ``LK_RIDGE_NOISE`` × the gradient noise.
    """
    avg = (prev + cur) * np.float32(0.5)
    ix = cv2.Scharr(avg, cv2.CV_32F, 1, 0, scale=1.0 / 32.0)
    iy = cv2.Scharr(avg, cv2.CV_32F, 0, 1, scale=1.0 / 32.0)
    it = cur - prev
    if ridge is None:
        ridge = lk_ridge(cur)
    k = (window, window)
    sxx = cv2.boxFilter(ix * ix, -1, k)
    syy = cv2.boxFilter(iy * iy, -1, k)
    sxy = cv2.boxFilter(ix * iy, -1, k)
    sxt = cv2.boxFilter(ix * it, -1, k)
    syt = cv2.boxFilter(iy * it, -1, k)
    sxx += np.float32(ridge)
    syy += np.float32(ridge)
    det = sxx * syy - sxy * sxy
    u = (sxy * syt - syy * sxt) / det
    v = (sxy * sxt - sxx * syt) / det
    return u, v


def moments_image(
    u: np.ndarray, v: np.ndarray, *, px_scale: float = 1.0, angle: bool = True
) -> tuple[np.ndarray, np.ndarray | None]:
    """(M, α): moments and angle (radians) images of paper 001 §3.2.2.

    ``px_scale`` converts flow pixels to full-resolution pixels (2 for flow at half size).
    The paper finds angles of little use for people (limbs move every way); ``angle=False``
    skips them (α is None).
    """
    gain = np.float32(MOMENTS_PER_PX * px_scale)
    if not angle:
        return cv2.magnitude(u, v) * gain, None
    mag, ang = cv2.cartToPolar(u, v)
    return mag * gain, ang


def refined_moments(
    moments: np.ndarray,
    *,
    mu_soft: float = MU_SOFT,
    mu_hard: float = MU_HARD,
    open_size: int = OPEN_SIZE,
    valid: np.ndarray | None = None,
) -> np.ndarray:
    """M_r (uint8 0/255): opened soft-threshold blobs that hold a hard-threshold pixel."""
    soft = cv2.compare(moments, mu_soft, cv2.CMP_GT)
    if valid is not None:
        soft = cv2.bitwise_and(soft, valid)
    if open_size > 1:
        soft = cv2.morphologyEx(soft, cv2.MORPH_OPEN, np.ones((open_size, open_size), np.uint8))
    n, labels = cv2.connectedComponents(soft, connectivity=8, ltype=cv2.CV_32S)
    if n <= 1:
        return soft
    has_hard = np.bincount(labels[moments > mu_hard], minlength=n) > 0
    has_hard[0] = False
    if has_hard[1:].all():
        return soft
    return np.where(has_hard[labels], np.uint8(255), np.uint8(0))
