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

AGC frames can also take the kelvin variant's rule in grey levels (``agc_masks``, the detector's
default): contrast to the local background in units of its spread, floor ``AGC_MIN_CONTRAST``
levels.  Incandescent there is the paper's θ_i but never below ``AGC_HOT_FLOOR`` levels: with a
lamp in view a linear AGC leaves the frame mean so low that θ_i = 3.75 × mean falls on skin.
Pixels of ``AGC_HOT_FLOOR`` levels and more joined to incandescent ones are incandescent too:
the pockets a clipped hot block's texture leaves just under θ_i.

Blobs then grow by hysteresis (``grow``): seeds past the threshold take the neighbouring pixels
past half of it that the background does not reach first, so a blob covers its body's blurred
rim and two bodies touching through cooler pixels stay two.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import cv2
import numpy as np

from thermscout.detect.labels import components_with_stats, label_boxes
from thermscout.detect.working import GAMMA, median

# Paper 001 eq. (2): θ_i = 3 × (5/4) γ; eq. (4): θ_h = (5/4)(γ + σ).
INCANDESCENT_FACTOR = 3.0 * 5.0 / 4.0
SOFT_TOLERANCE = 5.0 / 4.0
# Paper 001 §3.1: B_min is "a function of the image size"; we use this fraction of the area.
MIN_AREA_FRAC = 1.0 / 4000.0
# Blobs from this fraction of B_min up are candidates (below B_min: low scores, for a ROC sweep).
SUB_AREA_FRAC = 0.25
# Kelvin variant: living skin is 30–37 °C, clothing a few kelvin above ambient.
MAX_PERSON_K = 318.15
# No living skin shows warmer than this (skin 30-37 C, under the core's 37 C): a warm object at
# MAX_SKIN_K…MAX_PERSON_K (a radiator, a pipe) seeds apart from a person touching it, its seed
# kept SKIN_BAND_PX from the cooler pixels next to it (growth gives the band to either).
MAX_SKIN_K = 311.15
SKIN_BAND_PX = 2
# Clothed people are no cooler than this; below it a cool spot is not taken for a person.
MIN_PERSON_K = 301.15
MIN_CONTRAST_K = 1.0
# Skin as a person shows it (33 C); clothing lies about half-way between the air and the skin.
# A blob whose warmest pixel stands under FAINT_FRAC of the way from its surroundings to skin
# (a fifth: under half of clothing's usual lead) holds neither (a sun-warmed stone, a warm patch
# of floor).  In the synthetic scenes 95 % of people's blobs stand at 0.34 and more (the rest
# mostly bodies entering at an image edge, which motion still lifts), rubble at 0.10-0.2.
# Not where the room is within FAINT_ROOM_K of skin: there people look faint.
SKIN_K = 306.15
FAINT_FRAC = 0.2
FAINT_ROOM_K = 4.0
# An AGC frame has no skin level, but a linear gain keeps ratios of level differences: skin
# stands at least as far above the background as the warmest pixel of any person in view, and
# at least TOP_TO_SKIN times as far as the top of a saturated body (SATURATED_BODY_*: mostly
# clothing, at most about half-way from the air to skin).
TOP_TO_SKIN = 2.0
# Blobs filling this much of their box are man-made rectangles (a window, a screen, a radiator;
# fusion caps them): no person's outline.
RECT_FILL = 0.9
# Under this many pixels on the short side the floor rises with the square root of the pixel
# size: coarse pixels mix neighbouring patches of a textured scene (rubble), so the texture's
# measured spread falls while its patches keep their contrast (160×120: 1.46 × the floor).
FLOOR_REF_PX = 256
# AGC frames: the contrast floor in grey levels.
AGC_MIN_CONTRAST = 3.0
# Incandescent pixels of an AGC frame are at least this bright (78 % of the scale; F flat from
# 170 to 230 on the 8-bit synthetic scenes).
AGC_HOT_FLOOR = 200.0
# Seen from the side (a robot's or a mast's view), pixels at the top of the scale count as
# incandescent even where θ_i lies past it (a night street stretched to mid-grey: 3.75 × the mean
# is off the scale): a lamp's core saturates a linear gain its few pixels do not stretch.  From
# above (aerial image collections) sun-warmed people and cars saturate instead.
AGC_TOP = 254.5
# A linear AGC clipping at a high percentile (the 99th) saturates a near person who fills more of
# the view than that: a region at the top of the scale of at least SATURATED_BODY_AREA × B_min
# (1 % of the frame), filling under SATURATED_BODY_FILL of its box (a body's outline; an engine's
# block, a radiator or a window fills it) and under SATURATED_BODY_LONG times longer than thick
# (a pipe is), is a body, not an incandescent spot (a lamp's with its glow is a few B_min; 12 on
# a 160×120 sensor, where 10 took it for a body).
SATURATED_BODY_AREA = 40.0
SATURATED_BODY_FILL = 0.75
SATURATED_BODY_LONG = 6.0
SATURATED_BODY_SHARE = 0.25
CONTRAST_SIGMAS = 4.0
# A still camera's background (level, local background, threshold) is measured again every
# BACKGROUND_EVERY frames, or sooner when the sampled mean moves by BACKGROUND_SHIFT × the
# threshold (an FFC, an AGC step, someone large walking in) or the sampled pixels change by a
# median of BACKGROUND_MOVED × the threshold (the view moved over a textured scene).
BACKGROUND_EVERY = 8
BACKGROUND_SHIFT = 0.1
BACKGROUND_MOVED = 0.25
# Local background window, as a fraction of the shorter image side.
BACKGROUND_FRAC = 0.25
# The blurred glow round an incandescent spot: a blob lying mostly within this fraction of the
# shorter side of one is its halo, not a person.
HALO_FRAC = 0.06
# Paper 001 §3.2.1 "ties" joining a head or legs split from the body: vertical closing over
# this fraction of the image height.
TIE_FRAC = 1.0 / 64.0
# Hysteresis (the paper's hard-in-soft check of §3.2.2 applied to temperature): a blob seeded by
# pixels past the threshold grows into connected pixels past this fraction of it, so cooler
# clothing, limbs or a cooling body join the warm core it belongs to.
SOFT_FRAC = 0.5
# Only seeds of at least this fraction of B_min grow (smaller ones are texture and noise specks).
SEED_MIN_FRAC = 1.0
# Seeds are eroded by this many pixels before they grow, so thin bridges between two bodies break.
SEED_ERODE_PX = 1
GROW_MARGIN_PX = 8
ERODE_MIN_AREA = 1.5
# Glow round an incandescent spot: the band of this width next to it is not a body; a blob whose
# contrast within GLOW_FAR_PX of the spot is this many times that farther out, or with under
# GLOW_MIN_FAR of its pixels farther out, is glow.
GLOW_BAND_PX = 3
# Pixels in a gap of a hot object (up to twice this fraction of the shorter image side wide along
# a row or column, 12 px at 256; in kelvin those no warmer than skin) are in front of it (a
# person's legs crossing a car's engine): the band does not drop them.
FRONT_GAP_FRAC = 6.0 / 256.0
# A radiator's fins leave gaps up to 2 × this fraction of the shorter side between their hot
# tops (4 px at 320×256; a leg crossing a hot engine is wider).
FIN_GAP_FRAC = 2.0 / 256.0
# (on images over FLOOR_REF_PX on the short side, in proportion: the optics blur a few pixels, but
# a lamp's heated fitting and what it warms are an angle, more pixels on a finer sensor)
GLOW_FAR_PX = 10
GLOW_DECAY = 1.5
GLOW_MIN_FAR = 0.1
# ... but not one whose pixels beyond GLOW_FAR_PX keep a mean contrast of this many thresholds:
# glow fades to the threshold there (at most 3.1 for blobs of B_min in every synthetic scene), a
# body keeps its warmth (a far walker whose face is under a lamp, warmer than their clothing:
# 3.8 to 9.6).
GLOW_BODY = 3.5
# Glow fades with distance from the spot; a blob whose mean contrast at some distance (1 px rings
# holding at least GLOW_RING_FRAC of its pixels and GLOW_RING_PX; thinner ones are its ragged
# edge) is GLOW_RISE times that of a nearer ring, and a body's warmth (GLOW_BODY), is a body
# beside the spot (a walker passing a hot window), not its glow.
GLOW_RING_FRAC = 0.05
GLOW_RING_PX = 5
GLOW_RISE = 1.25
# Removed pixels count towards a blob's fill up to this share of its box (more: a person in
# front of a hot object, not a hot object's rim).
REMOVED_FILL_MAX = 0.25
# The glow band is bridged vertically over this many pixels: a band on both sides of a hot edge,
# with a pixel to spare each way.
BRIDGE_PX = 2 * GLOW_BAND_PX + 3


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
    fill: np.ndarray | None = None  # (N+1,) seed area / seed box area (None: from ``stats``)
    # integral image of the pixels near a hot one (``hot_within``), None when none is hot
    near_hot: np.ndarray | None = None
    # (N+1,) bool: most of the blob past MAX_SKIN_K, too warm for a person (None: none is)
    overheated: np.ndarray | None = None

    def box_fill(self) -> np.ndarray:
        """(N+1,) the share of its box each blob fills (grown blobs: their seed's, ``fill``)."""
        if self.fill is not None:
            return self.fill
        s = self.stats.astype(np.float64)
        return s[:, 4] / np.maximum(s[:, 2] * s[:, 3], 1.0)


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


def soft_mask(contrast: np.ndarray, *, soft_frac: float = SOFT_FRAC) -> np.ndarray:
    """uint8 0/255 mask of pixels past ``soft_frac`` × the threshold (contrast image = 1 there)."""
    return cv2.threshold(contrast, soft_frac, 255, cv2.THRESH_BINARY)[1].astype(np.uint8)


def _robust_level(sample: np.ndarray) -> tuple[float, float]:
    """(level, spread) of the background: median and MAD×1.4826, once more without the warm tail."""
    med = median(sample)
    mad = 1.4826 * median(np.abs(sample - med))
    low = sample[sample < med + 2.0 * mad] if mad > 0 else sample
    if low.size >= 16:
        med = median(low)
        mad = 1.4826 * median(np.abs(low - med))
    return med, mad


def local_background(img: np.ndarray, level: float, band: float, frac: float) -> np.ndarray:
    """Local background of ``img``: a box mean over the pixels within ``band`` of ``level``
    (the background-like ones), on a window of ``frac`` × the shorter side, computed at about
    64 px on the short side; ``level`` where no pixel counts."""
    h, w = img.shape
    f = max(1, min(h, w) // 64)
    size = (max(1, w // f), max(1, h // f))
    small = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
    wt = (np.abs(small - np.float32(level)) < np.float32(band)).astype(np.float32)
    k = max(3, int(round(min(size) * frac)) | 1)
    num = cv2.boxFilter(small * wt, -1, (k, k), borderType=cv2.BORDER_REFLECT)
    den = cv2.boxFilter(wt, -1, (k, k), borderType=cv2.BORDER_REFLECT)
    eps = np.float32(0.02)
    out = (num + eps * np.float32(level)) / (den + eps)
    return cv2.resize(out, (w, h), interpolation=cv2.INTER_LINEAR)


def kelvin_threshold(temp_k: np.ndarray, **kwargs: float | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(mask, contrast, hot) of ``kelvin_masks`` (without the soft mask)."""
    mask, _, contrast, hot = kelvin_masks(temp_k, **kwargs)  # type: ignore[arg-type]
    return mask, contrast, hot


@dataclass(frozen=True)
class Background:
    """What ``masks_with_background`` measured of a frame's background, for the next frames of a
    still camera: the robust level and band, the local background (None: the level) and the
    threshold (kelvin or grey levels)."""

    level: float
    band: float
    local: np.ndarray | None
    contrast_k: float
    sample_mean: float  # of the level's sample: a scene that shifted needs a new measurement
    grid: np.ndarray  # the sampled pixels (every ``step``-th row and column)

    def fits(self, sample_mean: float, grid: np.ndarray) -> bool:
        """Still this frame's background: the sampled mean within ``BACKGROUND_SHIFT`` × the
        threshold of the measured one, and the sampled pixels (``grid``) changed by a median of
        at most ``BACKGROUND_MOVED`` × the threshold: people walking change a few of them, a
        view that moved over a textured scene most.  (A view moving over a plain scene keeps
        them, and the background it measured still holds.)"""
        if grid.shape != self.grid.shape or abs(sample_mean - self.sample_mean) > BACKGROUND_SHIFT * self.contrast_k:
            return False
        return median(np.abs(grid - self.grid)) <= BACKGROUND_MOVED * self.contrast_k


def kelvin_masks(temp_k: np.ndarray, **params: float | None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Kelvin variant of eq. (1)–(5): (mask uint8 0/255, soft mask, contrast image, hot mask);
    ``params`` those of ``masks_with_background``.

    The background is a local mean over background-like pixels (within a few spreads of the
    frame's robust level), on a window of ``background_frac`` × the shorter side (None: the
    frame level).  A pixel is a candidate when it differs from it by more than
    max(floor, ``contrast_sigmas`` × the residual's robust spread), the floor ``min_contrast_k``
    (raised on frames under ``FLOOR_REF_PX`` on the short side): warmer, or, in a
    room hotter than clothed people (``min_person_k`` ≤ T), cooler.  The contrast image is
    |T − background| in units of that threshold, so 1 at the threshold.  The soft mask is the
    same rule at ``soft_frac`` × the threshold.
    """
    return masks_with_background(temp_k, None, **params)[:4]  # type: ignore[arg-type]


def masks_with_background(
    temp_k: np.ndarray,
    known: Background | None,
    *,
    max_person_k: float = MAX_PERSON_K,
    min_person_k: float = MIN_PERSON_K,
    min_contrast_k: float = MIN_CONTRAST_K,
    contrast_sigmas: float = CONTRAST_SIGMAS,
    background_frac: float | None = BACKGROUND_FRAC,
    soft_frac: float = SOFT_FRAC,
    hot: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Background]:
    """``kelvin_masks`` and the ``Background`` it used: ``known`` (measured on an earlier frame of
    a still camera) when it still fits this frame (``Background.fits``), else measured anew.
    ``hot``: the incandescent pixels, when not all those past ``max_person_k`` are."""
    if hot is None:
        hot = temp_k > np.float32(max_person_k)
    step = max(1, min(temp_k.shape) // 32)
    grid = temp_k[::step, ::step]
    sample = grid[grid <= max_person_k]
    if sample.size < 16:
        sample = grid.ravel()
    sample_mean = float(sample.mean())
    bg = known if known is not None and known.fits(sample_mean, grid) else None
    if bg is None:
        level, spread = _robust_level(sample)
        band = 3.0 * spread + 0.5
    else:
        level, band = bg.level, bg.band
    t = temp_k
    if bool(hot.any()):
        t = temp_k.copy()
        t[hot] = level  # eq. (3), kelvin form: incandescent pixels take the background level
    if bg is None:
        local = local_background(t, level, band, background_frac) if background_frac is not None else None
    else:
        local = bg.local
    resid = cv2.subtract(t, local) if local is not None else t - np.float32(level)
    if bg is None:
        rs = resid[::step, ::step]
        r = rs[np.abs(t[::step, ::step] - np.float32(level)) < np.float32(band)]
        r_spread = 1.4826 * median(np.abs(r - median(r))) if r.size >= 16 else (band - 0.5) / 3.0
        floor = min_contrast_k * max(1.0, (FLOOR_REF_PX / min(temp_k.shape)) ** 0.5)
        bg = Background(level, band, local, max(floor, contrast_sigmas * r_spread), sample_mean,
                        grid.copy())
    rel = resid
    rel *= np.float32(1.0 / bg.contrast_k)
    mask = cv2.compare(rel, 1.0, cv2.CMP_GT)
    soft = cv2.compare(rel, soft_frac, cv2.CMP_GT)
    if level + band > min_person_k:  # a room warm enough for people to look cool in it
        person_range = t >= np.float32(min_person_k)
        mask[(rel < -1.0) & person_range] = 255
        soft[(rel < -soft_frac) & person_range] = 255
    return mask, soft, np.abs(rel, out=rel), hot, bg


def agc_masks(levels: np.ndarray, *, gamma: float = GAMMA, min_contrast: float = AGC_MIN_CONTRAST,
              background_frac: float | None = BACKGROUND_FRAC,
              known: Background | None = None, side_view: bool = False,
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Background, float | None]:
    """``kelvin_masks`` on 8-bit AGC levels: the same contrast to the local background in units of
    the background's own spread, with the paper's incandescent rule (eq. 2: above 3·(5/4)·γ on
    the mean-normalised scale) for the hot spots, but for saturated bodies
    (``SATURATED_BODY_*``), and ``min_contrast`` grey levels as the floor; no absolute
    temperatures (an AGC level has none).  Also returns the ``Background`` used (``known`` when it
    fits, as in ``masks_with_background``) and the top level of a saturated body in view (None
    if none is): no warmer than skin, it is a level skin reaches.  ``side_view``: θ_i at most
    ``AGC_TOP``."""
    mean = max(float(levels.mean()), 1.0)
    theta_i = max(INCANDESCENT_FACTOR * mean, AGC_HOT_FLOOR)
    if side_view:
        theta_i = min(theta_i, AGC_TOP)
    hot = levels > np.float32(theta_i)
    top = None
    if bool(hot.any()):
        body = _saturated_bodies(hot, cv2.compare(levels, 0.5 * (mean + theta_i), cv2.CMP_GT) // 255)
        if body is not None:
            top = float(levels[body].max())
            hot = hot & ~body
        hot = _with_pockets(levels, hot, body)
    out = masks_with_background(levels, known, max_person_k=theta_i, min_person_k=np.inf,
                                min_contrast_k=min_contrast, background_frac=background_frac, hot=hot)
    return (*out, top)


def _with_pockets(levels: np.ndarray, hot: np.ndarray, body: np.ndarray | None) -> np.ndarray:
    """``hot`` with the pixels of at least ``AGC_HOT_FLOOR`` levels joined to it (8-connected),
    saturated bodies' pixels apart: a hot block clipped by the gain leaves pockets just under
    θ_i where its texture dips (an engine at 240-250 among its 255s), which are the block, not a
    warm person in front of it (people under a gain that clips such a block stay far darker)."""
    if not hot.any():  # (all of it a saturated body)
        return hot
    bright = cv2.compare(levels, AGC_HOT_FLOOR, cv2.CMP_GE)
    if body is not None:
        bright[body] = 0
    x, y, w, h = cv2.boundingRect(bright)  # (hot pixels are bright)
    n, labels = cv2.connectedComponents(bright[y:y + h, x:x + w], connectivity=8)
    held = np.zeros(n, bool)
    held[labels[hot[y:y + h, x:x + w]]] = True
    held[0] = False
    out = hot.copy()
    out[y:y + h, x:x + w] |= held[labels]
    return out


def _saturated_bodies(hot: np.ndarray, bright: np.ndarray) -> np.ndarray | None:
    """The pixels of ``hot`` (bool) in a saturated body (None if there are none): regions of
    ``bright`` (uint8 0/1, the pixels half-way to the incandescent level: a body's parts that
    saturate apart, joined by the rest of it) at least ``SATURATED_BODY_SHARE`` hot (a lamp on a
    warm wall is a few pixels of it) that ``_is_body``."""
    min_area = SATURATED_BODY_AREA * MIN_AREA_FRAC * hot.size
    n, labels, stats, _ = cv2.connectedComponentsWithStats(bright, connectivity=8)
    share = np.bincount(labels[hot], minlength=n) / np.maximum(stats[:, 4], 1)
    big = np.flatnonzero((stats[:, 4] >= min_area) & (share >= SATURATED_BODY_SHARE))
    bodies = [i for i in big[big > 0] if _is_body(labels, hot, stats[i], i)]
    return hot & np.isin(labels, bodies) if bodies else None


def _is_body(labels: np.ndarray, hot: np.ndarray, row: np.ndarray, i: int) -> bool:
    """Is region ``i`` (stats ``row``) a body's outline: under ``SATURATED_BODY_FILL`` of its box,
    under ``SATURATED_BODY_LONG`` times longer than thick (a pipe is), and its hot pixels, their
    gaps up to ``FRONT_GAP_FRAC`` closed, not filling that share of their own box (a hot window or
    engine block with a person's warm head or legs in front of it)?"""
    x, y, w, h = (int(v) for v in row[:4])
    if row[4] >= SATURATED_BODY_FILL * w * h:
        return False
    m = labels[y:y + h, x:x + w] == i
    *_, major, minor = axes(m)
    if major >= SATURATED_BODY_LONG ** 2 * minor:
        return False
    r = _gap_px(hot.shape)
    m = close_gaps(np.pad(hot[y:y + h, x:x + w] & m, r).view(np.uint8), r)[r:-r, r:-r] > 0
    rows, cols = np.flatnonzero(m.any(axis=1)), np.flatnonzero(m.any(axis=0))
    box = (rows[-1] - rows[0] + 1) * (cols[-1] - cols[0] + 1)
    return int(np.count_nonzero(m)) < SATURATED_BODY_FILL * box


def axes(m: np.ndarray) -> tuple[float, float, float, float, float]:
    """Second moments of the bool crop ``m``: (mu20, mu02, mu11, major, minor), the last two
    along its principal axes (their ratio is the square of its length over its thickness)."""
    mo = cv2.moments(m.view(np.uint8), binaryImage=True)
    a, b, c = mo["mu20"], mo["mu02"], mo["mu11"]
    r = float(np.hypot(0.5 * (a - b), c))
    return a, b, c, 0.5 * (a + b) + r, max(0.5 * (a + b) - r, 1e-9)


def static_blobs(
    mask: np.ndarray,
    contrast: np.ndarray,
    hot: np.ndarray,
    *,
    min_area: int,
    ties: np.ndarray | None,
    halo_frac: float = HALO_FRAC,
    soft: np.ndarray | None = None,
    overheat: np.ndarray | None = None,
) -> StaticResult:
    """Blobs of a threshold mask (paper's B_r): ties, halos of hot spots removed, B_min.

    With ``soft`` (the soft-threshold mask) the blobs are eroded by ``SEED_ERODE_PX`` (not those
    under ``ERODE_MIN_AREA`` × B_min) and grow into the soft pixels (``grow``); a blob's contrast
    (``excess``) stays that of its pixels past the threshold, and ``fill`` that of its seed.
    Pixels within ``GLOW_BAND_PX`` of an incandescent one are dropped; a blob mostly within the
    glow's reach whose contrast falls off away from the spot is its halo.  ``overheat`` (uint8,
    nonzero past ``MAX_SKIN_K``; None when no pixel is): with ``soft``, warm objects seed apart
    from the people touching them (``_apart``) and are ``overheated``.
    """
    if ties is not None:
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, ties)
    any_hot = bool(hot.any())
    removed = dropped = front = behind = near = None
    if GLOW_BAND_PX > 0 and any_hot:
        # The glow band right next to an incandescent pixel is dropped, so a person in front of a
        # hot object is not joined to it by that band.
        near = cv2.dilate(hot.view(np.uint8), _chamfer_disc(GLOW_BAND_PX))  # 1 near a hot pixel
        removed = cv2.integral(near)
        band = near
        # but not the pixels in a gap of the hot object (in kelvin, those no warmer than skin):
        # in front of it
        front = close_gaps(hot.view(np.uint8), _gap_px(hot.shape))
        behind = cv2.compare(front, 0, cv2.CMP_EQ)
        band = cv2.bitwise_and(near, behind if overheat is None else cv2.bitwise_or(behind, overheat))
        outside = cv2.compare(band, 0, cv2.CMP_EQ)
        mask = cv2.bitwise_and(mask, outside)
        if soft is not None:
            soft = cv2.bitwise_and(soft, outside)
        mask = _bridge(mask, near, hot)
    hard = mask
    hard_box = None
    if soft is not None:
        soft = cv2.max(soft, mask)
    if soft is not None and SEED_ERODE_PX > 0:
        # Thin bridges between two bodies (a hand touching a leg) break before the seeds grow back.
        # Blobs under ERODE_MIN_AREA × B_min (one small or distant person) are not eroded: the
        # erosion would shrink them under B_min.
        k = 2 * SEED_ERODE_PX + 1
        eroded = cv2.erode(mask, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
        hard_box = cv2.boundingRect(mask)
        _, lab0, st0, bx, by = _components_box(mask, hard_box)
        small = st0[:, cv2.CC_STAT_AREA] < ERODE_MIN_AREA * min_area
        small[0] = False
        for i in np.flatnonzero(small):  # per box: a full-frame label lookup costs more
            x, y, w, h = st0[i, :4]
            sub = eroded[by + y:by + y + h, bx + x:bx + x + w]
            sub[lab0[y:y + h, x:x + w] == i] = 255
        mask = eroded if overheat is None else _apart(eroded, overheat, behind)
    n, labels, stats = components(mask)
    area = stats[:, cv2.CC_STAT_AREA].astype(np.float64)
    if near is not None:  # (what the seeds lost near a hot pixel: its band, and the narrow gaps
        # between a radiator's hot fins that the erosion took; a leg crossing a hot engine is wider)
        fins = cv2.bitwise_and(close_gaps(hot.view(np.uint8), fin_gap_px(hot.shape)), cv2.compare(mask, 0, cv2.CMP_EQ))
        dropped = cv2.integral(cv2.bitwise_or(band, fins))
    fill = _fill(stats, dropped)  # of the seeds, before they grow
    if soft is None or n <= 1:
        sums = np.bincount(labels.ravel(), weights=contrast.ravel(), minlength=n)
        excess = sums / np.maximum(area, 1.0) - 1.0
    else:
        labels, stats = grow(labels, stats, soft, contrast, min_seed=max(1, int(min_area * SEED_MIN_FRAC)))
        area = stats[:, cv2.CC_STAT_AREA].astype(np.float64)
        # Contrast of each grown blob over its pixels past the threshold (not the eroded core).
        x, y, w, h = hard_box or cv2.boundingRect(hard)  # (same pixels in the same order as the full frame)
        box = np.s_[y:y + h, x:x + w]
        on = hard[box] > 0
        lab_on = labels[box][on]
        cnt = np.bincount(lab_on, minlength=n)[:n]
        sums = np.bincount(lab_on, weights=contrast[box][on], minlength=n)[:n]
        excess = np.where(cnt > 0, sums / np.maximum(cnt, 1) - 1.0, 0.0)
    keep = area >= min_area
    keep[0] = False
    warm_any = overheat is not None and soft is not None
    warm = None
    if warm_any:
        x, y, w, h = cv2.boundingRect(overheat)
        lab = labels[y:y + h, x:x + w][overheat[y:y + h, x:x + w] > 0]
        warm = 2 * np.bincount(lab, minlength=n)[:n] > stats[:, cv2.CC_STAT_AREA]
        warm[0] = False
    if n > 1 and (any_hot or warm_any):
        # The optics blur an incandescent spot into a glow that passes through the person range:
        # a blob lying mostly within the glow's reach whose warmth fades away from the spot is
        # that halo.  (Smaller blobs than SUB_AREA_FRAC × B_min are never used.)  Pixels too
        # warm for skin are spots too: a glow's outer ring, seeded apart from its core, fades
        # away from that core.
        spot, spot_ii = hot, removed
        if warm_any:
            spot = hot | (overheat > 0)
            spot_ii = cv2.integral(spot.view(np.uint8))
        reach = glow_reach(hot.shape, halo_frac)
        halo = np.zeros(n, bool)
        used = area >= SUB_AREA_FRAC * min_area
        used[0] = False
        if warm is not None:
            used &= ~warm  # (too warm for a person whatever it is: fusion caps it)
        ids = np.flatnonzero(used)
        for i in ids[hot_within(spot_ii, stats[ids], reach)]:
            halo[i] = _is_glow(labels, contrast, spot, i, stats[i], reach, front)
        keep &= ~halo
        stats = stats.copy()
        stats[halo, cv2.CC_STAT_AREA] = 0
    return StaticResult(labels, stats, excess, keep, min_area, hot, fill, removed, warm)


def faint_limit(bg: Background, skin: float = SKIN_K, room: float = FAINT_ROOM_K) -> float | None:
    """``FAINT_FRAC`` of the way from the local background to ``skin``, in the units of the
    contrast image of ``masks_with_background`` (``bg`` its background); None in a room within
    ``room`` of skin."""
    lead = skin - bg.level
    if lead < room:
        return None
    return FAINT_FRAC * lead / bg.contrast_k


def faint_blobs(st: StaticResult, warm: np.ndarray, limit: float) -> np.ndarray:
    """Per blob of ``st`` kept at B_min (bool; False for the others): is its warmest pixel
    (``warm``, from ``warmest``) under ``limit`` (``faint_limit``)?"""
    return st.keep & (warm < limit)


def warmest(st: StaticResult, contrast: np.ndarray) -> np.ndarray:
    """Per blob of ``st``: the largest ``contrast`` among its pixels (0 for blobs under B_min)."""
    out = np.zeros(len(st.stats))
    for i in np.flatnonzero(st.keep):  # (only blobs of B_min can score 0.5: a handful per frame)
        x, y, w, h = (int(v) for v in st.stats[i, :4])
        c = contrast[y:y + h, x:x + w]
        out[i] = float(c[st.labels[y:y + h, x:x + w] == i].max())
    return out


def agc_faint_limit(st: StaticResult, warm: np.ndarray, bg: Background, top: float | None) -> float | None:
    """``faint_limit`` of an AGC frame, with skin's level taken at its least (``TOP_TO_SKIN``):
    from the top level of a saturated body (``top``, from ``agc_masks``) and the warmest pixel
    (``warm``) of the blobs that do not fill their box (a person's outline; a radiator or a
    window fills its box).  None without either."""
    outline = st.keep & (st.box_fill() < RECT_FILL)
    lead = float(warm[outline].max()) * bg.contrast_k if outline.any() else 0.0
    if top is not None:
        lead = max(lead, TOP_TO_SKIN * (top - bg.level))
    if lead <= 0.0:
        return None
    return faint_limit(bg, skin=bg.level + lead, room=0.0)


@functools.lru_cache(maxsize=8)
def _lines(r: int) -> tuple[np.ndarray, np.ndarray]:
    return np.ones((1, 2 * r + 1), np.uint8), np.ones((2 * r + 1, 1), np.uint8)


def _gap_px(shape: tuple[int, ...]) -> int:
    """Half the widest gap of a hot object that a body in front of it leaves (``FRONT_GAP_FRAC``)."""
    return max(1, int(round(FRONT_GAP_FRAC * min(shape))))


def fin_gap_px(shape: tuple[int, ...]) -> int:
    """Half the widest gap between a radiator's hot fins (``FIN_GAP_FRAC``)."""
    return max(1, int(round(FIN_GAP_FRAC * min(shape))))


def close_gaps(hot: np.ndarray, r: int) -> np.ndarray:
    """``hot`` (uint8 0/1) with its gaps up to 2r pixels wide along a row or a column filled:
    closings by a line each way (a disc would not fill a notch near the object's edge, where a
    body's legs enter it)."""
    across, down = _lines(r)
    return cv2.bitwise_or(cv2.morphologyEx(hot, cv2.MORPH_CLOSE, across), cv2.morphologyEx(hot, cv2.MORPH_CLOSE, down))


def _apart(seeds: np.ndarray, overheat: np.ndarray, behind: np.ndarray | None = None) -> np.ndarray:
    """``seeds`` without the pixels under ``MAX_SKIN_K`` within ``SKIN_BAND_PX`` of one past it:
    an object too warm for skin and the body touching it become two seeds (the watershed growth
    shares the band out along the step between them).  Only those ``behind`` (0 / 255: not in a
    gap of the hot object): legs striding across an engine are a few pixels wide, all of them in
    that band, and without them the flood gives the legs to the background."""
    band = cv2.subtract(cv2.dilate(overheat, _chamfer_disc(SKIN_BAND_PX)), overheat)
    if behind is not None:
        band = cv2.bitwise_and(band, behind)
    return cv2.subtract(seeds, band)


def glow_reach(shape: tuple[int, int], halo_frac: float = HALO_FRAC) -> int:
    """How far (pixels) an incandescent spot's glow reaches in an image of ``shape``."""
    return max(1, int(round(min(shape) * halo_frac)))


def _fill(stats: np.ndarray, removed: np.ndarray | None) -> np.ndarray:
    """Each blob's share of its box; pixels near incandescent ones that are not the blob's (the
    hot pixels, their glow band, the gaps between hot fins; ``removed``: their integral image)
    count as filled up to ``REMOVED_FILL_MAX`` of the box, so a radiator whose hottest fins
    were removed is still a filled rectangle."""
    x, y, w, h = (stats[:, i].astype(np.int64) for i in range(4))
    box = np.maximum(w * h, 1).astype(np.float64)
    area = stats[:, cv2.CC_STAT_AREA].astype(np.float64)
    if removed is not None:
        r = removed
        area = area + np.minimum(r[y + h, x + w] - r[y, x + w] - r[y + h, x] + r[y, x], REMOVED_FILL_MAX * box)
    return np.minimum(area / box, 1.0)


def _components_box(mask: np.ndarray, rect: tuple[int, int, int, int] | None = None) -> tuple[int, np.ndarray, np.ndarray, int, int]:
    """(n, labels, stats, x0, y0): connected components of the box of ``mask``'s nonzero pixels
    (``rect``: that box, when known), whose corner is (x0, y0); labels and stats in box
    coordinates."""
    x, y, w, h = rect if rect is not None else cv2.boundingRect(mask)
    if w == 0:
        return 1, np.zeros((0, 0), np.int32), np.zeros((1, 5), np.int32), 0, 0
    x0, y0 = x & ~1, y & ~1  # even corner: BBDT's 2×2 blocks, so labels come in the same order
    n, lab, stats = components_with_stats(mask[y0:y + h, x0:x + w])
    return n, lab, stats, x0, y0


def components(mask: np.ndarray) -> tuple[int, np.ndarray, np.ndarray]:
    """(n, labels, stats) of ``cv2.connectedComponentsWithStats`` (8-connected), computed on the
    box of the nonzero pixels only; row 0 (background) has the frame as its box."""
    hh, ww = mask.shape
    n, lab, stats, x0, y0 = _components_box(mask)
    labels = np.zeros((hh, ww), np.int32)
    labels[y0:y0 + lab.shape[0], x0:x0 + lab.shape[1]] = lab
    stats[1:, 0] += x0
    stats[1:, 1] += y0
    stats[0] = 0, 0, ww, hh, hh * ww - int(stats[1:, 4].sum())
    return n, labels, stats


def _bridge(mask: np.ndarray, near: np.ndarray, hot: np.ndarray) -> np.ndarray:
    """``mask`` with the glow band bridged where a body crosses it: a body crossing a hot
    object's edge (a neck over an engine's top) is cut by the band, and a vertical closing over
    the band's width on both sides joins it again, in band pixels only (never hot ones).  Works
    in the band's box."""
    k = BRIDGE_PX
    x, y, w, h = cv2.boundingRect(near)
    hh, ww = mask.shape
    x0, y0, x1, y1 = x, max(0, y - k), x + w, min(hh, y + h + k)
    box = np.s_[y0:y1, x0:x1]
    band = cv2.compare(near[box] - hot[box].view(np.uint8), 0, cv2.CMP_GT)
    across = cv2.morphologyEx(mask[box], cv2.MORPH_CLOSE, _bridge_kernel())
    out = mask.copy()
    out[box] = cv2.max(mask[box], cv2.bitwise_and(across, band))
    return out


@functools.lru_cache(maxsize=1)
def _bridge_kernel() -> np.ndarray:
    """The vertical line of ``_bridge``'s closing, BRIDGE_PX long."""
    return cv2.getStructuringElement(cv2.MORPH_RECT, (1, BRIDGE_PX))


@functools.lru_cache(maxsize=4)
def _chamfer_disc(r: int) -> np.ndarray:
    """Structuring element of the offsets within ``r`` of the centre in the 3×3 chamfer metric of
    ``cv2.distanceTransform(..., cv2.DIST_L2, 3)`` (steps 0.955 and 1.3693): dilating by it marks
    the pixels that transform puts within ``r``, at a fraction of its cost."""
    k = np.arange(-r, r + 1)
    ax, ay = np.abs(k)[None, :], np.abs(k)[:, None]
    lo, hi = np.minimum(ax, ay), np.maximum(ax, ay)
    disc = ((lo * 1.3693 + (hi - lo) * 0.955) <= r + 1e-6).astype(np.uint8)
    disc.flags.writeable = False  # shared by every call (cached)
    return disc


def hot_within(ii: np.ndarray | None, stats: np.ndarray, reach: int) -> np.ndarray:
    """For each box of ``stats`` (rows x, y, w, h, …): can an incandescent pixel lie within
    ``reach`` of it (in the box widened by ``reach``, where ``hot_distance`` looks)?  ``ii``: the
    integral image of a mask holding every hot pixel (the glow band's); False only where none
    can, so the boxes it passes still need ``hot_distance``.  One look for every box instead of
    one per box."""
    if ii is None:
        return np.ones(len(stats), bool)
    if len(stats) == 0:
        return np.zeros(0, bool)
    hh, ww = ii.shape[0] - 1, ii.shape[1] - 1
    x, y, w, h = (stats[:, k].astype(np.int64) for k in range(4))
    x0, y0 = np.maximum(x - reach, 0), np.maximum(y - reach, 0)
    x1, y1 = np.minimum(x + w + reach, ww), np.minimum(y + h + reach, hh)
    return ii[y1, x1] - ii[y0, x1] - ii[y1, x0] + ii[y0, x0] > 0


def hot_distance(hot: np.ndarray, box: tuple[int, int, int, int], reach: int) -> np.ndarray | None:
    """Distance (3×3 chamfer) from each pixel of ``box`` (x, y, w, h) to the nearest incandescent
    pixel, exact up to ``reach`` and inf beyond; None when none lies within ``reach`` of the box.
    The transform runs only in the box of the hot pixels within reach, widened by ``reach`` (a
    pipe across a large blob is a thin band of it): every distance up to ``reach`` lies there."""
    hh, ww = hot.shape
    x, y, w, h = box
    x0, y0, x1, y1 = max(0, x - reach), max(0, y - reach), min(ww, x + w + reach), min(hh, y + h + reach)
    near_hot = hot[y0:y1, x0:x1].view(np.uint8)
    if not near_hot.any():
        return None
    hx, hy, hw, hh_ = cv2.boundingRect(near_hot)
    dx0, dy0 = max(x0, x0 + hx - reach), max(y0, y0 + hy - reach)
    dx1, dy1 = min(x1, x0 + hx + hw + reach), min(y1, y0 + hy + hh_ + reach)
    near = cv2.distanceTransform(cv2.compare(hot[dy0:dy1, dx0:dx1].view(np.uint8), 0, cv2.CMP_EQ), cv2.DIST_L2, 3)
    dist = np.full((h, w), np.inf, np.float32)
    ix0, iy0, ix1, iy1 = max(x, dx0), max(y, dy0), min(x + w, dx1), min(y + h, dy1)
    if ix0 < ix1 and iy0 < iy1:
        dist[iy0 - y:iy1 - y, ix0 - x:ix1 - x] = near[iy0 - dy0:iy1 - dy0, ix0 - dx0:ix1 - dx0]
    return dist


def _is_glow(labels: np.ndarray, contrast: np.ndarray, hot: np.ndarray, i: int, box: np.ndarray, reach: int,
             front: np.ndarray | None = None) -> bool:
    """Is blob ``i`` (``box`` its stats row) the glow round an incandescent spot?

    Glow lies mostly within ``reach`` pixels of the spot and fades within a few: a blob with half
    its pixels in reach and under ``GLOW_MIN_FAR`` of them beyond ``GLOW_FAR_PX``, or whose
    contrast there is under 1/``GLOW_DECAY`` of that nearer and under ``GLOW_BODY``, is glow.
    (A person in front of a hot engine has most of their pixels near it but keeps their warmth
    away from it.)  Pixels in ``front`` (gaps of the hot object) are left out: glow fades out from
    the spot, it does not fill a cool hole in it, so they are a body's (a head seen against a
    hot window, warm and next to it).  The distances come from the blob's box widened by
    ``reach`` only: every hot pixel within reach of the blob is in it, so they are those of the
    whole frame up to ``reach`` (``hot_distance``).
    """
    x, y, w, h = (int(v) for v in box[:4])
    dist = hot_distance(hot, (x, y, w, h), reach)
    if dist is None:
        return False
    on = labels[y:y + h, x:x + w] == i
    if front is not None:
        on &= front[y:y + h, x:x + w] == 0
    d = dist[on]
    if d.size == 0 or np.count_nonzero(d <= reach) < 0.5 * d.size:
        return False
    c = contrast[y:y + h, x:x + w][on]
    if _rises(d, c, reach):
        return False
    near = d <= GLOW_FAR_PX * max(1.0, min(labels.shape) / FLOOR_REF_PX)
    n_near = int(np.count_nonzero(near))
    n_far = d.size - n_near
    if n_far < GLOW_MIN_FAR * d.size:
        return True
    c_near = float(c[near].sum()) / max(n_near, 1)
    c_far = float(c[~near].sum()) / max(n_far, 1)
    return c_near >= GLOW_DECAY * c_far and c_far < GLOW_BODY


def _rises(d: np.ndarray, c: np.ndarray, reach: int) -> bool:
    """Does the contrast ``c`` of a blob's pixels rise again with their distance ``d`` from the
    spot: a ring (1 px, within ``reach``, of GLOW_RING_FRAC of the blob and GLOW_RING_PX pixels)
    GLOW_RISE times as warm as a nearer one and past GLOW_BODY?"""
    use = (d >= GLOW_BAND_PX + 2) & (d <= reach)  # (the rings next to the band hold mixed pixels)
    ring = np.floor(d[use]).astype(np.int64)
    if ring.size == 0:
        return False
    n = np.bincount(ring, minlength=reach + 1)
    ok = n >= max(GLOW_RING_PX, GLOW_RING_FRAC * d.size)
    if np.count_nonzero(ok) < 2:
        return False
    mean = np.bincount(ring, weights=c[use], minlength=reach + 1)[ok] / n[ok]
    low = np.minimum.accumulate(mean)  # the coolest ring so far, from the spot outwards
    return bool(np.any((mean >= GLOW_RISE * low) & (mean >= GLOW_BODY)))


_NEIGHBOUR_DY, _NEIGHBOUR_DX = (v.reshape(9, 1) - 1 for v in np.divmod(np.arange(9), 3))


def _claim_edge(markers: np.ndarray, unknown: np.ndarray, contrast: np.ndarray, n: int) -> None:
    """Give a seed the pixels of the watershed's dividing line (-1) that lie on its own edge.

    ``cv2.watershed`` leaves its line to neither side, and the line runs along the body's edge
    (the contrast gradient's ridge), so a grown body lost one pixel on the sides where it fell
    inside: boxes one pixel short, mostly on the left and at the bottom.  A line pixel (one of
    ``unknown``) next to one seed, no other and no pixel the flood left unlabelled, joins it when
    at least half-way from the 3x3 neighbourhood's lowest contrast to its highest (at least half
    covered by the body); a line between two seeds stays the border.  (OpenCV has no option for
    this.  The line is a few thousand pixels: their neighbourhoods are gathered directly, cheaper
    than filtering the box.  ``markers`` (C-contiguous) changes in place, background label
    ``n``; ``unknown`` is False on the box's border, so every neighbourhood lies in the box.)"""
    line = cv2.findNonZero(cv2.bitwise_and(cv2.compare(markers, -1, cv2.CMP_EQ), unknown.view(np.uint8)))
    if line is None:
        return
    xs, ys = line.reshape(-1, 2).T
    w = markers.shape[1]
    at = ys * w + xs
    flat = markers.reshape(-1)  # (a view)
    lab = flat[at[None, :] + (_NEIGHBOUR_DY * w + _NEIGHBOUR_DX)]  # (9, N): the 3x3 round each, centre 4th
    c = contrast[ys[None, :] + _NEIGHBOUR_DY, xs[None, :] + _NEIGHBOUR_DX]
    seed = (lab > 0) & (lab < n)
    hi = np.where(seed, lab, 0).max(axis=0)
    # hi == lo: exactly one seed among the neighbours, and none left unflooded (0)
    lo = np.where(seed | (lab == 0), lab, n).min(axis=0)
    take = (hi == lo) & (2.0 * c[4] >= c.max(axis=0) + c.min(axis=0))
    flat[at[take]] = hi[take]


def grow(
    labels: np.ndarray,
    stats: np.ndarray,
    soft: np.ndarray,
    contrast: np.ndarray,
    *,
    min_seed: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Grow seed blobs (``labels``, updated in place) into the connected pixels of ``soft``:
    (labels, stats).

    Seeds of at least ``min_seed`` pixels compete for the soft pixels by a watershed flood over
    the contrast gradient (``cv2.watershed``), so two bodies joined only by soft pixels stay two.
    Seeds too small to grow keep their pixels, and the watershed's line along a body's edge is
    that body's (``_claim_edge``).
    """
    n = len(stats)
    seed_ok = stats[:, cv2.CC_STAT_AREA] >= min_seed
    seed_ok[0] = False
    if not seed_ok.any():
        return labels, stats
    # Work in the box round the growing seeds (growth reaches at most GROW_MARGIN_PX beyond them
    # in practice: the background floods the rest); elsewhere the labels stay as they are.
    big = stats[seed_ok]
    hh, ww = labels.shape
    x0, y0 = max(0, int(big[:, 0].min()) - GROW_MARGIN_PX), max(0, int(big[:, 1].min()) - GROW_MARGIN_PX)
    x1 = min(ww, int((big[:, 0] + big[:, 2]).max()) + GROW_MARGIN_PX)
    y1 = min(hh, int((big[:, 1] + big[:, 3]).max()) + GROW_MARGIN_PX)
    lab = labels[y0:y1, x0:x1]
    # Background (label n) outside ``soft`` and on the box's border, then the seeds that grow.
    markers = (soft[y0:y1, x0:x1] == 0).astype(np.int32)  # (np.where with scalars is 3x slower)
    markers *= n
    markers[[0, -1], :] = n
    markers[:, [0, -1]] = n
    for i in np.flatnonzero(seed_ok):
        x, y, w, h = stats[i, :4]
        sub = markers[y - y0:y - y0 + h, x - x0:x - x0 + w]
        sub[lab[y - y0:y - y0 + h, x - x0:x - x0 + w] == i] = i
    # Flood over the contrast gradient: a cooler body next to a warm one is reached from its own
    # seed across its flat interior before the warm body's front climbs the edge between them.
    unknown = markers == 0
    c = contrast[y0:y1, x0:x1]
    grad = cv2.magnitude(cv2.Sobel(c, cv2.CV_32F, 1, 0, ksize=3), cv2.Sobel(c, cv2.CV_32F, 0, 1, ksize=3))
    level = cv2.convertScaleAbs(grad, alpha=32.0)
    cv2.watershed(cv2.cvtColor(level, cv2.COLOR_GRAY2BGR), markers)
    _claim_edge(markers, unknown, c, n)
    # Only the pixels left unknown (0) can change hands; boundaries (-1) and the background (n)
    # keep their label or 0, and so do seeds too small to grow.  Areas and boxes are updated
    # from those pixels alone (a full-box relabelling pass cost more than the flood).
    bw = lab.shape[1]
    idx = np.flatnonzero(unknown)
    got = markers.ravel()[idx]
    take = (got > 0) & (got < n)
    idx, got = idx[take], got[take]
    old = lab.ravel()[idx]
    moved = got != old
    idx, got, old = idx[moved], got[moved], old[moved]
    out = stats.copy()
    if idx.size == 0:
        return labels, out
    lost = np.bincount(old, minlength=n)[:n]
    out[:, cv2.CC_STAT_AREA] += np.bincount(got, minlength=n)[:n] - lost
    ys, xs = np.divmod(idx, bw)
    lab[ys, xs] = got  # (a view: writes into labels)
    # Grown seeds: their box and that of the pixels they took.
    lo_x, lo_y, hi_x, hi_y = label_boxes(got, xs, ys, n, (hh, ww))
    g = np.flatnonzero(hi_x >= 0)
    sx, sy = stats[g, 0].astype(np.int64), stats[g, 1].astype(np.int64)
    nx0, ny0 = np.minimum(sx, lo_x[g] + x0), np.minimum(sy, lo_y[g] + y0)
    out[g, 0], out[g, 1] = nx0, ny0
    out[g, 2] = np.maximum(sx + stats[g, 2], hi_x[g] + x0 + 1) - nx0
    out[g, 3] = np.maximum(sy + stats[g, 3], hi_y[g] + y0 + 1) - ny0
    for i in np.flatnonzero(lost[1:]) + 1:  # small seeds that lost pixels: box afresh, where any are left
        sx, sy, sw, sh = (int(v) for v in stats[i, :4])
        sub = labels[sy:sy + sh, sx:sx + sw] == i
        if sub.any():
            rows, cols = np.flatnonzero(sub.any(axis=1)), np.flatnonzero(sub.any(axis=0))
            out[i, :4] = sx + cols[0], sy + rows[0], cols[-1] - cols[0] + 1, rows[-1] - rows[0] + 1
    return labels, out
