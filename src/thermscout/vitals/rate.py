"""Rate of a periodic component of a 1-D signal: band filter -> spectrum peak -> gated by SNR.

``method="paper"``: paper 000 §III-C/D, Mexican-hat CWT keeping the band's scales, inverse CWT,
FFT peak (here zero-padded and interpolated). ``method="baseline"``: Butterworth band-pass and a
Welch periodogram, the plain approach the paper's method is compared against.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy import signal as sps

from thermscout.vitals.errors import VitalsConfigError
from thermscout.vitals.spectrum import (
    PAD_FACTOR, Peak, confidence_from_snr, fft_peak, snr_gate_db, welch_peak,
)
from thermscout.vitals.wavelet import cwt_bandpass

HR_BAND_BPM = (40.0, 180.0)  # issue 5: heart-rate band, beats per minute
MIN_DURATION_S = 5.0  # shorter windows cannot resolve 40 bpm against 60 bpm


@dataclass(frozen=True, eq=False)
class RateEstimate:
    """``rate_per_min`` (beats or breaths per minute) or None with ``reason``; ``confidence`` in
    [0, 1] (0.5 at the detection threshold); ``snr_db``; ``n_samples`` used; for plots
    ``filtered`` (the band-limited signal), ``freqs_hz`` / ``power`` (the spectrum)."""


    rate_per_min: float | None
    confidence: float
    snr_db: float
    reason: str | None
    n_samples: int
    filtered: np.ndarray | None = None
    freqs_hz: np.ndarray | None = None
    power: np.ndarray | None = None
    peak_per_min: float | None = None  # the spectrum's band peak even when gated (evaluation)

    @property
    def bpm(self) -> float | None:
        return self.rate_per_min


def _null(reason: str, n: int) -> RateEstimate:
    return RateEstimate(None, 0.0, -np.inf, reason, n)


def _paper(x: np.ndarray, fps: float, band_hz: tuple[float, float]) -> tuple[np.ndarray, Peak]:
    filtered = cwt_bandpass(x, fps, band_hz).filtered
    return filtered, fft_peak(filtered, fps, band_hz, pad_factor=PAD_FACTOR)


def _baseline(x: np.ndarray, fps: float, band_hz: tuple[float, float]) -> tuple[np.ndarray, Peak]:
    sos = sps.butter(4, band_hz, btype="bandpass", fs=fps, output="sos")
    filtered = sps.sosfiltfilt(sos, x)
    return filtered, welch_peak(filtered, fps, band_hz)


METHODS: dict[str, Callable[[np.ndarray, float, tuple[float, float]], tuple[np.ndarray, Peak]]] = {
    "paper": _paper,
    "baseline": _baseline,
}


def pow2_length(n: int) -> int:
    """Largest power of two <= n (paper 000 §III-D: frame counts of 2^k for the FFT)."""
    return 1 << (int(n).bit_length() - 1) if n > 0 else 0


def estimate_rate(
    signal: np.ndarray,
    fps: float,
    band_per_min: tuple[float, float],
    *,
    method: str = "paper",
    min_snr_db: float | None = None,
    min_duration_s: float = MIN_DURATION_S,
    pow2: bool = False,
    what: str = "pulse",
) -> RateEstimate:
    """Rate (per minute) of the strongest component of ``signal`` inside ``band_per_min``.

    ``min_snr_db`` None uses the noise-calibrated gate for the window's band resolution."""
    if method not in METHODS:
        raise VitalsConfigError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    if not fps > 0:
        raise VitalsConfigError(f"fps must be > 0, got {fps}")
    if band_per_min[1] / 60.0 >= fps / 2.0:
        raise VitalsConfigError(
            f"band top {band_per_min[1]:g}/min is not below Nyquist ({fps * 30.0:g}/min at {fps:g} fps)")
    x = np.asarray(signal, dtype=np.float64).reshape(-1)
    if pow2 and len(x) > 0:
        x = x[-pow2_length(len(x)):]
    n = len(x)
    if n < max(8, min_duration_s * fps):
        return _null(f"too short: {n} samples ({n / fps:.1f} s) < {min_duration_s:g} s", n)
    if not np.isfinite(x).all():
        return _null(f"signal has {int((~np.isfinite(x)).sum())} NaN or infinite samples", n)
    x = sps.detrend(x)
    if np.ptp(x) <= 1e-9 * max(1.0, float(np.abs(signal).max())):
        return _null("flat signal", n)
    band_hz = (band_per_min[0] / 60.0, band_per_min[1] / 60.0)
    filtered, peak = METHODS[method](x, fps, band_hz)
    gate = snr_gate_db(peak.bins) if min_snr_db is None else float(min_snr_db)
    conf = confidence_from_snr(peak.snr_db, gate)
    if not peak.snr_db >= gate:
        reason = f"no credible {what}: SNR {peak.snr_db:.1f} dB < {gate:.1f} dB"
        return RateEstimate(None, conf, peak.snr_db, reason, n, filtered, peak.freqs_hz, peak.power,
                            peak.hz * 60.0)
    return RateEstimate(
        peak.hz * 60.0, conf, peak.snr_db, None, n, filtered, peak.freqs_hz, peak.power,
        peak.hz * 60.0,
    )


def heart_rate(
    signal: np.ndarray,
    fps: float,
    *,
    band_bpm: tuple[float, float] = HR_BAND_BPM,
    method: str = "paper",
    min_snr_db: float | None = None,
    min_duration_s: float = MIN_DURATION_S,
    pow2: bool = False,
) -> RateEstimate:
    """Heart rate (beats/min) of an ROI temperature signal sampled at ``fps``; None with a reason
    when the signal is too short, not finite, flat or its pulse peak is not above noise."""
    return estimate_rate(
        signal, fps, band_bpm, method=method, min_snr_db=min_snr_db,
        min_duration_s=min_duration_s, pow2=pow2, what="pulse",
    )
