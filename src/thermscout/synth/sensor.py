"""The camera: optics blur, vignetting, fixed-pattern and row noise, NETD, drift, FFC, output units.

Applied to the kelvin scene frame by frame, in that order. The noise model is additive in
kelvin, which is accurate for the small signals it matters for (a microbolometer's response is
near-linear over a few kelvin). Output is 16-bit centikelvin (TLinear, FLIR Lepton/Boson
convention), 14-bit raw counts through Planck constants, or 8-bit AGC.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import cv2

from thermscout.radiometry import kelvin_to_counts
from thermscout.types import PlanckCalib

OUTPUT_UNITS = ("centikelvin", "kelvin", "counts", "agc")

# Planck constants that span about -40..+120 C in 14 bits (86 counts/K at 300 K, i.e. 12 mK a
# count), like a FLIR A35's 14-bit high-gain range. Fitted for this generator; real cameras
# store their own in EXIF/GenICam.
SYNTH_CALIB = PlanckCalib(r1=621_520.0, r2=1.0, b=1_428.0, f=1.0, o=857.0)
COUNTS_MAX = 2**14 - 1


@dataclass(frozen=True)
class SensorModel:
    """Parameters of the simulated microbolometer. Defaults are a FLIR A35-class core.

    - ``netd_k``: temporal noise std, 40-60 mK for A35/Lepton/Boson class cores (datasheets:
      A35 < 50 mK, Lepton 3.5 < 50 mK). Split into white pixel noise and row noise so the total
      temporal std of a pixel equals ``netd_k``.
    - ``row_fraction``: share of the noise std that is common to a row (readout noise), 0.1-0.4.
    - ``fpn_k``: residual per-pixel and per-column offsets after a flat-field correction,
      10-50 mK.
    - ``fpn_growth_k_s`` / ``drift_k_s``: pattern and global offset growth between FFCs as the
      housing warms; 0.1-1 K/min uncorrected, far less for a radiometric camera.
    - ``vignette_k``: residual cos^4-like fall-off to the corners, 0.1-0.5 K.
    - ``blur_px``: optics point-spread (Gaussian sigma), 0.4-0.8 px for f/1.2 LWIR at 17 um.
    - ``ffc_len_s``: an FFC closes the shutter and freezes the image for 0.2-0.5 s.
    - ``agc_tau_s``: time constant of the camera's automatic gain, 0.5-2 s.
    """

    netd_k: float = 0.05
    row_fraction: float = 0.25
    fpn_k: float = 0.02
    fpn_growth_k_s: float = 0.001
    drift_k_s: float = 0.004
    vignette_k: float = 0.3
    blur_px: float = 0.55
    ffc_times_s: tuple[float, ...] = ()
    ffc_len_s: float = 0.4
    agc_tau_s: float = 1.0
    calib: PlanckCalib = SYNTH_CALIB

    def ffc_frames(self, n_frames: int, fps: float) -> tuple[list[int], set[int]]:
        """FFC start frames, and every frame that is frozen by one."""
        starts, frozen = [], set()
        length = max(int(round(self.ffc_len_s * fps)), 1)
        for t in self.ffc_times_s:
            i = int(round(t * fps))
            if 1 <= i < n_frames:
                starts.append(i)
                frozen.update(range(i, min(i + length, n_frames)))
        return starts, frozen


class Sensor:
    """Stateful sensor: feed scene frames in order with :meth:`expose`."""

    def __init__(self, model: SensorModel, shape: tuple[int, int], fps: float, units: str,
                 rng: np.random.Generator) -> None:
        if units not in OUTPUT_UNITS:
            raise ValueError(f"units must be one of {OUTPUT_UNITS}")
        self.model, self.fps, self.units, self.rng = model, fps, units, rng
        h, w = shape
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        r2 = ((xx - (w - 1) / 2) / (w / 2)) ** 2 + ((yy - (h - 1) / 2) / (h / 2)) ** 2
        self._vignette = (-model.vignette_k * r2 / 2.0).astype(np.float32)
        fpn = rng.standard_normal(shape).astype(np.float32) * (model.fpn_k * 0.8)
        fpn += rng.standard_normal((1, w)).astype(np.float32) * (model.fpn_k * 0.6)
        self._static = self._vignette + fpn
        self._growth = rng.standard_normal(shape).astype(np.float32) * model.fpn_growth_k_s
        self._row_k = model.netd_k * model.row_fraction
        self._pix_k = model.netd_k * float(np.sqrt(1.0 - model.row_fraction**2))
        self._since_ffc_s = 0.0
        self.agc_range_k: tuple[float, float] | None = None

    def flat_field(self) -> None:
        """An FFC: offsets that grew since the last one are removed (the step after a freeze)."""
        self._since_ffc_s = 0.0

    def expose(self, scene_k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One frame: returns (apparent kelvin float32, output array in ``units``)."""
        m = self.model
        img = cv2.GaussianBlur(scene_k, (0, 0), m.blur_px) if m.blur_px > 0 else scene_k.copy()
        h, w = img.shape
        s = self._since_ffc_s
        img += self._static
        if s > 0:
            img += self._growth * np.float32(s)
            img += np.float32(m.drift_k_s * s)
        img += self.rng.standard_normal((h, w), dtype=np.float32) * np.float32(self._pix_k)
        img += self.rng.standard_normal((h, 1), dtype=np.float32) * np.float32(self._row_k)
        self._since_ffc_s += 1.0 / self.fps
        return img, self._encode(img)

    def _encode(self, img: np.ndarray) -> np.ndarray:
        if self.units == "kelvin":
            return img.astype(np.float32)
        if self.units == "centikelvin":
            return np.clip(np.rint(img * 100.0), 0, 65535).astype(np.uint16)
        if self.units == "counts":
            return np.minimum(kelvin_to_counts(img, self.model.calib), COUNTS_MAX).astype(np.uint16)
        return self._agc(img)

    def _agc(self, img: np.ndarray) -> np.ndarray:
        """Linear AGC over the 1-99 % range, smoothed with time constant ``agc_tau_s``."""
        sample = img[::2, ::2].ravel()
        lo, hi = np.percentile(sample, (1.0, 99.0))
        hi = max(hi, lo + 1.0)  # never stretch less than 1 K over the 8 bits
        if self.agc_range_k is None:
            cur = (float(lo), float(hi))
        else:
            a = 1.0 - np.exp(-1.0 / (self.model.agc_tau_s * self.fps))
            cur = (self.agc_range_k[0] + a * (lo - self.agc_range_k[0]),
                   self.agc_range_k[1] + a * (hi - self.agc_range_k[1]))
        self.agc_range_k = cur
        scale = 255.0 / (cur[1] - cur[0])
        return np.clip(np.rint((img - cur[0]) * scale), 0, 255).astype(np.uint8)
