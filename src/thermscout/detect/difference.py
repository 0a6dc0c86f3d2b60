"""Moving warm objects by image subtraction: paper 001 §3.2.1, eq. (6), for a still camera.

I_d = |I^n(t−1) − I^n(t)| (eq. 6) holds both the object at its new place and its "ghost" at the
old one.  The paper removes the ghost when binarising at θ = 20.  For an object warmer than what
it covers the sign tells the two apart: where the object arrived the pixel got warmer, where it
left it got cooler.  So the binarisation keeps I^n(t) − I^n(t−1) > θ, which is |I_d| > θ on the
new side only.  "Ties" (a vertical closing) then join split legs and heads.  The median
difference is removed first: a flat-field correction step changes every pixel at once; and the
change a sub-pixel shake would make at an edge (|∇I| × ``jitter_px``) is not counted.
"""

from __future__ import annotations

import cv2
import numpy as np

from thermscout.detect.working import median

# Paper 001 §3.2.1: θ = 20 grey levels on the normalised 8-bit scale.
DIFF_THRESHOLD = 20.0
# Camera shake tolerated by the differencing, pixels.
JITTER_PX = 0.5


def moving_mask(
    prev: np.ndarray,
    cur: np.ndarray,
    *,
    theta: float = DIFF_THRESHOLD,
    ties: np.ndarray | None = None,
    valid: np.ndarray | None = None,
    jitter_px: float = JITTER_PX,
) -> np.ndarray:
    """I_θ of paper 001 (uint8 0/255): pixels that got warmer by more than ``theta``.

    ``prev`` and ``cur`` are motion images (``working.motion_image``) already aligned; ``valid``
    (uint8, nonzero where both frames saw the scene) masks the border a camera shift uncovered.
    """
    diff = cv2.subtract(cur, prev)  # eq. (6), signed: the ghost side is negative
    # A change of the whole image (flat-field correction, gain or offset drift) is no motion.
    offset = median(diff[::8, ::8])
    if abs(offset) > 0.5:
        diff -= np.float32(offset)
    mask = cv2.compare(diff, theta, cv2.CMP_GT)
    x, y, w, h = cv2.boundingRect(mask)
    if jitter_px > 0 and w > 0:
        # A sub-pixel shake of the camera changes a pixel by about |∇I|·shift at an edge; only a
        # change larger than that (and than θ) is an object arriving.  It can only remove pixels
        # past θ: computed in their box (1 px more for the 3×3 kernel).
        hh, ww = cur.shape
        x0, y0, x1, y1 = max(0, x - 1), max(0, y - 1), min(ww, x + w + 1), min(hh, y + h + 1)
        c = cur[y0:y1, x0:x1]
        gx = cv2.Sobel(c, cv2.CV_32F, 1, 0, ksize=3, scale=0.125)
        gy = cv2.Sobel(c, cv2.CV_32F, 0, 1, ksize=3, scale=0.125)
        d = diff[y0:y1, x0:x1] - cv2.magnitude(gx, gy) * np.float32(jitter_px)
        mask[y0:y1, x0:x1] = cv2.compare(d, theta, cv2.CMP_GT)
    if valid is not None:
        mask = cv2.bitwise_and(mask, valid)
    if ties is not None and w > 0:
        mask = close_in_box(mask, ties, (x, y, w, h))
    return mask


def close_in_box(mask: np.ndarray, kernel: np.ndarray, box: tuple[int, int, int, int]) -> np.ndarray:
    """``cv2.morphologyEx(mask, MORPH_CLOSE, kernel)`` for a vertical line ``kernel`` and a mask
    whose nonzero pixels all lie in ``box`` (x, y, w, h): the closing in that box's columns and
    in its rows widened by twice the kernel's reach, the same pixels as on the whole frame (where
    the moving pixels are a small part of it)."""
    x, y, w, h = box
    r = kernel.shape[0] // 2
    y0, y1 = max(0, y - 2 * r), min(mask.shape[0], y + h + 2 * r)
    out = np.zeros_like(mask)
    out[y0:y1, x:x + w] = cv2.morphologyEx(mask[y0:y1, x:x + w], cv2.MORPH_CLOSE, kernel)
    return out
