"""``VitalsMonitor``: pulse and breathing of one tracked person, updated frame by frame."""

from __future__ import annotations

import logging
from collections import deque
from dataclasses import dataclass

import cv2
import numpy as np

from thermscout.errors import ConfigError
from thermscout.roi.extract import (
    BAND_K, BAND_UNITS_8BIT, MAX_AREA_PX, MIN_AREA_PX, ROI_SIZES_PX, extract_rois,
)
from thermscout.roi.parts import BodyParts, PartLocator, locate_parts, person_mask
from thermscout.types import Frame, Units, is_frozen
from thermscout.vitals.breathing import (
    BREATH_BAND_PER_MIN, BREATH_MIN_DURATION_S, best_breathing_rate,
)
from thermscout.vitals.pulsemap import (
    SELECTION_MARGIN_DB, cell_fft, choose_cells, fill_gaps,
    inverse_variance_signal,
)
from thermscout.vitals.rate import (
    HR_BAND_BPM, MIN_DURATION_S, RateEstimate, heart_rate, pow2_length,
)
from thermscout.vitals.signal import PatchFollower, equalize, working_image
from thermscout.vitals.spectrum import snr_gate_db
from thermscout.vitals.wavelet import cwt_bandpass

log = logging.getLogger(__name__)

GRID_MAX = 48  # cells per side of the watched region (bounds memory and the per-second FFT)
ROI_GRID_MAX = 32  # pixels per side sampled from a given ROI (larger ROIs are area-averaged)
# A cell whose mean gradient exceeds this is on an edge: 0.2 px of breathing motion or
# vibration there moves its value by > 20 mK, half a typical pulse, with harmonics in band.
EDGE_K_PER_PX = 0.1
MASK_ERODE_PX = 2  # cells read for a pulse lie this far inside the person's silhouette
PART_MARGIN_PX = 10  # slack around located parts, for the locator's errors
FOLLOW_MARGIN_PX = 10
AGC_UNIT_K = 0.1  # kelvin per 8-bit level assumed for edge tests on AGC input (~25 K span)  # context around the ROI / head and neck the follower registers
JUMP_FRACTION = 0.25  # the box centre moving more than this x its size restarts the window
MAX_GAP_S = 1.0  # no update for longer restarts the window


@dataclass(frozen=True)
class VitalsReading:
    """The latest estimate; rates None with a reason when there is no credible one."""

    bpm: float | None
    bpm_confidence: float
    bpm_reason: str | None
    breaths_per_min: float | None
    breath_confidence: float
    breath_reason: str | None
    roi_xywh: tuple[int, int, int, int] | None
    peak_skin_k: float | None
    n_samples: int


def _box(b) -> tuple[int, int, int, int]:
    x, y, w, h = (float(v) for v in b)
    return (int(round(x)), int(round(y)), max(int(round(w)), 1), max(int(round(h)), 1))


def _union(boxes) -> tuple[int, int, int, int] | None:
    boxes = [b for b in boxes if b is not None]
    if not boxes:
        return None
    x0 = min(b[0] for b in boxes)
    y0 = min(b[1] for b in boxes)
    x1 = max(b[0] + b[2] for b in boxes)
    y1 = max(b[1] + b[3] for b in boxes)
    return (x0, y0, x1 - x0, y1 - y0)


class VitalsMonitor:
    """Heart and breathing rate of one person from the frames they are seen in.

    ``update`` samples the person each frame (cheap: one registration and one resampled crop);
    the rates are re-estimated at most every ``update_period_s`` over the last ``window_s``.
    With ``roi_xywh`` the pulse is read from that fixed ROI (following the person's small
    motion); otherwise head, neck and hands are located and the cells where the pulse shows
    are chosen from their spectra. ``equalize=True`` applies the paper's per-frame histogram
    equalisation before averaging (worse on radiometric input; see docs/vitals.md)."""

    def __init__(
        self,
        fps: float,
        *,
        window_s: float = 20.0,
        update_period_s: float = 1.0,
        roi_xywh=None,
        method: str = "paper",
        equalize: bool = False,
        follow: bool = True,
        part_locator: PartLocator = locate_parts,
        band_bpm: tuple[float, float] = HR_BAND_BPM,
        breath_band_per_min: tuple[float, float] = BREATH_BAND_PER_MIN,
        selection_margin_db: float = SELECTION_MARGIN_DB,
        keep_debug: bool = True,
        roi_select: str = "pulse-map",
    ) -> None:
        if not fps > 0:
            raise ConfigError(f"fps must be > 0, got {fps}")
        if not window_s * fps >= 16:
            raise ConfigError(f"window_s x fps must give >= 16 samples, got {window_s * fps:.0f}")
        self.fps = float(fps)
        self.window_s = float(window_s)
        self.update_period_s = float(update_period_s)
        self.fixed_roi = None if roi_xywh is None else _box(roi_xywh)
        self.method = method
        self.equalize = bool(equalize)
        self.follow = bool(follow)
        self.part_locator = part_locator
        top = 0.45 * self.fps * 60.0  # keep the band below Nyquist on slow cameras
        if band_bpm[1] > top:
            log.warning("%.1f fps: heart-rate band capped at %.0f bpm", self.fps, top)
            band_bpm = (band_bpm[0], top)
        if band_bpm[0] >= band_bpm[1]:
            raise ConfigError(f"{self.fps:g} fps is too slow for a {band_bpm[0]:g} bpm band floor")
        self.band_bpm = band_bpm
        self.breath_band = breath_band_per_min
        self.selection_margin_db = float(selection_margin_db)
        self.keep_debug = keep_debug
        if roi_select not in ("pulse-map", "paper"):
            raise ConfigError(f"roi_select must be 'pulse-map' or 'paper', got {roi_select!r}")
        self.roi_select = roi_select
        self._given_roi = self.fixed_roi
        self._cap = int(round(window_s * fps))
        self.series: list[tuple[float, float | None]] = []  # (t_s, bpm) per estimate
        self.reset()

    # -- state -------------------------------------------------------------------------------
    def reset(self) -> None:
        """Forget the person: the next update starts a new window."""
        self._rows: deque[np.ndarray] = deque(maxlen=self._cap)
        self._times: deque[float] = deque(maxlen=self._cap)
        self._shifts: deque[tuple[float, float]] = deque(maxlen=self._cap)
        self._ref_box: tuple[int, int, int, int] | None = None
        self._region: tuple[int, int, int, int] | None = None
        self._grid: tuple[int, int] = (1, 1)
        self._follower: PatchFollower | None = None
        self._prev_raw: np.ndarray | None = None
        self._last_t: float | None = None
        self._last_est_t: float | None = None
        self.parts: BodyParts | None = None
        self.fixed_roi = self._given_roi if hasattr(self, "_given_roi") else self.fixed_roi
        self._peak_skin_k: float | None = None
        self._peak_args: tuple | None = None  # (img, box, mask) of the latest sample, read lazily
        self._reading = VitalsReading(None, 0.0, "no samples yet", None, 0.0, "no samples yet",
                                      self.fixed_roi, None, 0)
        # inputs of debug() for the latest estimate, and (inputs, dict) once debug() built it
        self._debug_args: tuple | None = None
        self._debug_built: tuple[tuple, dict] | None = None
        self.last_heart: RateEstimate | None = None
        self.last_breath: RateEstimate | None = None

    def _start(self, img: np.ndarray, box, mask) -> None:
        self._rows.clear()
        self._times.clear()
        self._shifts.clear()
        self._ref_box = box
        h, w = img.shape
        if self._given_roi is None and self.roi_select == "paper":
            self.parts = self.part_locator(img, box, mask)
            self.fixed_roi = _paper_roi(img, self.parts, box, self._unit_k)
        if self.fixed_roi is not None:
            region = self.fixed_roi
        else:
            self.parts = self.part_locator(img, box, mask)
            p = self.parts
            grown = [_grow(b, PART_MARGIN_PX, (h, w)) if b is not None else None
                     for b in (p.head, p.neck, p.hand_left, p.hand_right, p.chest)]
            region = _intersect(_union(grown), box) or box
        x, y, rw, rh = region
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + rw, w), min(y + rh, h)
        self._region = (x0, y0, max(x1 - x0, 1), max(y1 - y0, 1))
        rw, rh = self._region[2], self._region[3]
        cap = ROI_GRID_MAX if self.fixed_roi is not None else GRID_MAX
        cell = max(1, int(np.ceil(max(rw, rh) / cap)))
        self._grid = (max(rh // cell, 1), max(rw // cell, 1))
        # follow the ROI's surroundings, or the head and neck (the most rigid skin in view)
        if self.fixed_roi is not None:
            anchor = self.fixed_roi
        else:
            anchor = _union([self.parts.head, self.parts.neck]) or self._region  # type: ignore[union-attr]
        follow_box = _grow(anchor, FOLLOW_MARGIN_PX, (h, w))
        self._follower = PatchFollower(img, follow_box, margin_px=0) if self.follow else None
        self._exclude = None if self.fixed_roi is not None else self._bad_cells(img, box, mask)

    def _bad_cells(self, img: np.ndarray, box, mask) -> np.ndarray:
        """Cells not to read a pulse from: mostly off the person, or on a steep edge where the
        least motion (vibration, breathing) swings the value more than a pulse does."""
        x, y, w, h = self._region  # type: ignore[misc]
        gh, gw = self._grid
        patch = np.asarray(img[y : y + h, x : x + w], np.float32)
        gx = cv2.Sobel(patch, cv2.CV_32F, 1, 0, ksize=3) / 8.0
        gy = cv2.Sobel(patch, cv2.CV_32F, 0, 1, ksize=3) / 8.0
        grad = cv2.resize(np.hypot(gx, gy), (gw, gh), interpolation=cv2.INTER_AREA).reshape(-1)
        person = np.zeros(patch.shape, np.float32)
        bx, by, bw, bh = box
        if mask is not None and np.asarray(mask).shape == (bh, bw):
            m = np.asarray(mask, np.float32)
        else:
            crop = np.asarray(img[max(by, 0) : by + bh, max(bx, 0) : bx + bw])
            m = person_mask(crop).astype(np.float32)
            bx, by = max(bx, 0), max(by, 0)
        # paste the box mask into region coordinates
        ox0, oy0 = max(bx, x), max(by, y)
        ox1, oy1 = min(bx + m.shape[1], x + w), min(by + m.shape[0], y + h)
        if ox1 > ox0 and oy1 > oy0:
            person[oy0 - y : oy1 - y, ox0 - x : ox1 - x] = m[oy0 - by : oy1 - by, ox0 - bx : ox1 - bx]
        # keep clear of the silhouette, where breathing and vibration move the edge
        person = cv2.erode(person, np.ones((2 * MASK_ERODE_PX + 1,) * 2, np.uint8),
                           borderType=cv2.BORDER_CONSTANT, borderValue=0)
        cover = cv2.resize(person, (gw, gh), interpolation=cv2.INTER_AREA).reshape(-1)
        unit = self._unit_k
        return (cover < 0.5) | (grad * unit > EDGE_K_PER_PX)

    # -- per frame ---------------------------------------------------------------------------
    def update(self, frame: Frame, box_xywh, mask: np.ndarray | None = None) -> None:
        """Add one frame in which the person is at ``box_xywh`` (``mask`` the box's person
        pixels, optional). Frozen (FFC) frames are recorded as gaps."""
        box = _box(box_xywh)
        t = float(frame.t_s)
        raw = frame.data
        crop_box = self._region or box
        raw_crop = raw[max(crop_box[1], 0) : crop_box[1] + crop_box[3],
                       max(crop_box[0], 0) : crop_box[0] + crop_box[2]]
        frozen = is_frozen(self._prev_raw, raw_crop)
        self._prev_raw = raw_crop.copy()
        img = working_image(frame)
        self._unit_k = 1.0 if frame.units is not Units.AGC and not self.equalize else AGC_UNIT_K
        if self.equalize:
            img = equalize(frame.data if frame.units is Units.AGC else img)
        restart = (
            self._ref_box is None
            or (self._last_t is not None and t - self._last_t > MAX_GAP_S)
            or _jumped(self._ref_box, box)
        )
        if restart and not frozen:
            self._start(img, box, mask)
        self._last_t = t
        if self._ref_box is None:
            return
        if frozen:
            self._rows.append(np.full(self._grid[0] * self._grid[1], np.nan, np.float32))
            self._times.append(t)
            self._shifts.append((np.nan, np.nan))
        else:
            coarse = ((box[0] + box[2] / 2) - (self._ref_box[0] + self._ref_box[2] / 2),
                      (box[1] + box[3] / 2) - (self._ref_box[1] + self._ref_box[3] / 2))
            shift = self._follower.update(img, coarse) if self._follower is not None else coarse
            self._rows.append(self._sample(img, shift))
            self._times.append(t)
            self._shifts.append(shift)
            if frame.units is not Units.AGC and not self.equalize:
                # only the latest sample's peak is ever reported: computed when an estimate reads it
                self._peak_args = (img, box, mask)
        if self._last_est_t is None or t - self._last_est_t >= self.update_period_s - 1e-9:
            self._estimate_now()
            self._last_est_t = t

    def _sample(self, img: np.ndarray, shift) -> np.ndarray:
        x, y, w, h = self._region  # type: ignore[misc]
        centre = (x + (w - 1) / 2.0 + shift[0], y + (h - 1) / 2.0 + shift[1])
        patch = cv2.getRectSubPix(np.asarray(img, np.float32), (w, h), centre)
        gh, gw = self._grid
        if (gh, gw) == (1, 1):
            return np.array([patch.mean()], np.float32)
        cells = cv2.resize(patch, (gw, gh), interpolation=cv2.INTER_AREA)
        return cells.reshape(-1)

    # -- estimation --------------------------------------------------------------------------
    def _estimate_now(self) -> None:
        if self._peak_args is not None:
            self._peak_skin_k = _peak(*self._peak_args)
            self._peak_args = None
        n = len(self._rows)
        hr_min = max(5.0 * self.fps, 16)
        if n < hr_min:
            reason = f"collecting: {n / self.fps:.1f} s of {self.window_s:g} s"
            self._reading = VitalsReading(None, 0.0, reason, None, 0.0, reason,
                                          self._roi_now(), self._peak_skin_k, n)
            return
        x = fill_gaps(np.stack(self._rows).astype(np.float64))
        m = pow2_length(n)
        xh = x[-m:]
        band_hz = (self.band_bpm[0] / 60.0, self.band_bpm[1] / 60.0)
        br_hz = (self.breath_band[0] / 60.0, self.breath_band[1] / 60.0)
        score_map = None
        spectra = cell_fft(xh, self.fps)  # one FFT for the pulse and the breathing band
        if self.fixed_roi is not None:
            _, p = spectra.band(band_hz)
            hr_sig, margin, roi = inverse_variance_signal(xh, p), 0.0, self._roi_now()
            _, pb = spectra.band(br_hz)
            br_sig = inverse_variance_signal(xh, pb)
        else:
            busy = np.zeros(xh.shape[1], bool)
            bad = busy | self._exclude if self._exclude is not None else busy
            choice, hr_sig = choose_cells(xh, self.fps, band_hz, self._grid, exclude=bad,
                                          spectra=spectra)
            margin, roi = self.selection_margin_db, self._cells_roi(choice.index)
            score_map = choice.score_map
            _, br_sig = choose_cells(xh, self.fps, br_hz, self._grid, spectra=spectra)
        bins = (band_hz[1] - band_hz[0]) * m / self.fps
        hr = heart_rate(hr_sig, self.fps, band_bpm=self.band_bpm, method=self.method,
                        min_snr_db=snr_gate_db(bins) + margin)
        if m >= BREATH_MIN_DURATION_S * self.fps:
            # breath shows as nostril temperature or as the chest/head rising (the follower);
            # the same 2^k window as the pulse, so the wavelet filter banks are reused
            sh = fill_gaps(np.asarray(self._shifts, dtype=np.float64))[-m:]
            cands = [br_sig] + ([sh[:, 0], sh[:, 1]] if self._follower is not None else [])
            br = best_breathing_rate(cands, self.fps, band_per_min=self.breath_band,
                                     method=self.method, extra_gate_db=1.0 + margin)
        else:
            br = RateEstimate(None, 0.0, -np.inf,
                              f"collecting: {m / self.fps:.1f} s of {BREATH_MIN_DURATION_S:g} s"
                              " (in a 2^k window)", n)
        self.last_heart, self.last_breath = hr, br
        self._reading = VitalsReading(
            hr.rate_per_min, hr.confidence, hr.reason, br.rate_per_min, br.confidence, br.reason,
            roi, self._peak_skin_k, n,
        )
        if self.series and self.series[-1][0] == self._times[-1]:
            self.series.pop()  # re-estimated at the same instant (refresh)
        self.series.append((self._times[-1], hr.rate_per_min))
        if self.keep_debug:
            # the wide scalogram of debug() costs a CWT: built on the first debug() call only
            t = np.asarray(self._times, dtype=np.float64)[-m:]
            self._debug_args = (t, hr_sig, hr, br_sig, br, score_map, band_hz)

    def _make_debug(self, t, hr_sig, hr, br_sig, br, score_map, band_hz) -> dict:
        wide = cwt_bandpass(hr_sig - hr_sig.mean(), self.fps, band_hz, margin_octaves=1.0)
        mag = np.abs(wide.scalogram)
        d = {
            "fps": self.fps,
            "t_s": t,
            "raw": hr_sig,
            "filtered": hr.filtered if hr.filtered is not None else np.zeros(0),
            "scalogram": mag,
            "scalogram_selected": mag * wide.kept[:, None],
            "scalogram_freqs_hz": wide.freqs_hz,
            "spectrum": hr.power if hr.power is not None else np.zeros(0),
            "spectrum_freqs_hz": hr.freqs_hz if hr.freqs_hz is not None else np.zeros(0),
            "bpm": np.nan if hr.rate_per_min is None else hr.rate_per_min,
            "breath_raw": br_sig,
            "breath_filtered": br.filtered if br.filtered is not None else np.zeros(0),
        }
        if score_map is not None:
            d["pulse_map"] = score_map
        return d

    def _roi_now(self) -> tuple[int, int, int, int] | None:
        if self._region is None:
            return self.fixed_roi
        return self._region

    def _cells_roi(self, index: np.ndarray) -> tuple[int, int, int, int]:
        """Bounding box (image pixels, reference frame) of the chosen cells."""
        x, y, w, h = self._region  # type: ignore[misc]
        gh, gw = self._grid
        rows, cols = np.divmod(np.asarray(index), gw)
        cw, ch = w / gw, h / gh
        # the strongest cell and those adjacent to it; scattered picks would make a huge box
        r0, c0 = rows[0], cols[0]
        near = (np.abs(rows - r0) <= 1) & (np.abs(cols - c0) <= 1)
        r, c = rows[near], cols[near]
        return (int(x + c.min() * cw), int(y + r.min() * ch),
                int(np.ceil((c.max() - c.min() + 1) * cw)), int(np.ceil((r.max() - r.min() + 1) * ch)))

    def warm_up(self) -> None:
        """Build now the wavelet filter banks this monitor's estimates will use (numba loading
        and one bank per window length and band: ~0.1-0.3 s once per process), so the first
        estimates of a live stream do not stall it. Readings are not affected."""
        if self.method != "paper":
            return
        noise = np.random.default_rng(0).standard_normal(self._cap)
        bands = ((self.band_bpm, MIN_DURATION_S), (self.breath_band, BREATH_MIN_DURATION_S))
        m = pow2_length(self._cap)
        while m >= 16:  # the 2^k windows an estimate can use (see _estimate_now)
            for band, min_s in bands:
                if m >= min_s * self.fps:
                    cwt_bandpass(noise[:m], self.fps, (band[0] / 60.0, band[1] / 60.0))
            m //= 2

    # -- results -----------------------------------------------------------------------------
    def refresh(self) -> VitalsReading:
        """Re-estimate now from all samples held (e.g. at the end of a recording)."""
        if self._rows:
            self._estimate_now()
        return self._reading

    def estimate(self) -> VitalsReading:
        """The latest reading (recomputed at most every ``update_period_s`` by ``update``)."""
        return self._reading

    def debug(self) -> dict:
        """Arrays behind the latest estimate, for paper 000 figures 7-9 (see docs/vitals.md)."""
        args, built = self._debug_args, self._debug_built
        if args is None:
            return {"fps": self.fps, **{k: np.zeros(0) for k in (
                "t_s", "raw", "filtered", "scalogram", "scalogram_selected", "scalogram_freqs_hz",
                "spectrum", "spectrum_freqs_hz", "breath_raw", "breath_filtered")}, "bpm": np.nan}
        if built is None or built[0] is not args:
            built = (args, self._make_debug(*args))
            self._debug_built = built
        return dict(built[1])


def _grow(b, px: int, shape_hw) -> tuple[int, int, int, int]:
    h, w = shape_hw
    x0, y0 = max(b[0] - px, 0), max(b[1] - px, 0)
    x1, y1 = min(b[0] + b[2] + px, w), min(b[1] + b[3] + px, h)
    return (x0, y0, x1 - x0, y1 - y0)


def _paper_roi(img: np.ndarray, parts: BodyParts, box, unit_k: float) -> tuple[int, int, int, int]:
    """Paper 000 §III-B on the neck, then the head, then the hands: 5x5 Gaussian, the warmest
    [T2 - 5 units, T2] band, regions of 100-1500 px (scaled down for small parts), NMS at 65 %,
    a 10 px ROI on the warmest pixel of the best region; the part's centre if none qualifies."""
    band = BAND_K / unit_k if unit_k == 1.0 else BAND_UNITS_8BIT
    for part in (parts.neck, parts.head, parts.hand_left, parts.hand_right):
        if part is None:
            continue
        x, y, w, h = part
        crop = img[max(y, 0) : y + h, max(x, 0) : x + w]
        if crop.size < 25:
            continue
        area = crop.size
        rois = extract_rois(crop, band=band, min_area_px=max(4, min(MIN_AREA_PX, area // 10)),
                            max_area_px=max(MAX_AREA_PX, area), size_px=ROI_SIZES_PX[0])
        if rois:
            rx, ry, rw, rh = rois[0]
            return (max(x, 0) + rx, max(y, 0) + ry, rw, rh)
    x, y, w, h = parts.neck or parts.head or box
    s = min(ROI_SIZES_PX[0], w, h)
    return (x + (w - s) // 2, y + (h - s) // 2, s, s)


def _intersect(a, b) -> tuple[int, int, int, int] | None:
    if a is None:
        return None
    x0, y0 = max(a[0], b[0]), max(a[1], b[1])
    x1, y1 = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    return (x0, y0, x1 - x0, y1 - y0) if x1 > x0 and y1 > y0 else None


def _jumped(ref, box) -> bool:
    dx = (box[0] + box[2] / 2) - (ref[0] + ref[2] / 2)
    dy = (box[1] + box[3] / 2) - (ref[1] + ref[3] / 2)
    return bool(np.hypot(dx, dy) > JUMP_FRACTION * max(ref[2], ref[3], 8))


def _peak(img: np.ndarray, box, mask) -> float | None:
    x, y, w, h = box
    crop = img[max(y, 0) : y + h, max(x, 0) : x + w]
    if crop.size == 0:
        return None
    if min(crop.shape) >= 3:
        crop = cv2.GaussianBlur(crop, (3, 3), 0)
    if mask is not None and np.asarray(mask).shape == crop.shape and np.asarray(mask).any():
        return float(crop[np.asarray(mask, bool)].max())
    return float(crop.max())
