"""Spectrum peak with sub-bin refinement, its SNR, and the noise-calibrated SNR threshold."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal as sps

PAD_FACTOR = 8  # zero-padding: FFT length >= 8 x window (issue 5 item 4: refine the 1/T bin)


@dataclass(frozen=True, eq=False)
class Peak:
    """Strongest in-band frequency ``hz``; ``snr_db`` power near it vs. the rest of the band;
    ``freqs_hz`` / ``power`` the (padded) spectrum the peak was read from."""

    hz: float
    snr_db: float
    freqs_hz: np.ndarray
    power: np.ndarray
    bins: float  # independent frequency bins in the band (band width x resolution^-1)


def _parabolic(power: np.ndarray, i: int) -> float:
    """Offset (bins, in [-0.5, 0.5]) of the vertex of a parabola through log power at i-1, i, i+1.
    On a Hann-windowed, zero-padded spectrum this removes most of the bin quantisation."""
    if i <= 0 or i >= len(power) - 1:
        return 0.0
    a, b, c = np.log(power[i - 1 : i + 2] + 1e-300)
    den = a - 2 * b + c
    return float(np.clip(0.5 * (a - c) / den, -0.5, 0.5)) if den < 0 else 0.0


def snr_db(
    freqs_hz: np.ndarray, power: np.ndarray, peak_hz: float, band_hz: tuple[float, float],
    half_width_hz: float,
) -> float:
    """10 log10 (power within ``half_width_hz`` of the peak / the rest of the band's power)."""
    inband = (freqs_hz >= band_hz[0]) & (freqs_hz <= band_hz[1])
    near = inband & (np.abs(freqs_hz - peak_hz) <= half_width_hz)
    sig = float(power[near].sum())
    rest = float(power[inband & ~near].sum())
    if sig <= 0:
        return -np.inf
    if rest <= 0:
        return np.inf
    return 10.0 * np.log10(sig / rest)


def fft_peak(
    x: np.ndarray, fps: float, band_hz: tuple[float, float], *, pad_factor: int = PAD_FACTOR,
) -> Peak:
    """Hann-windowed FFT zero-padded to ``pad_factor`` x the length, peak refined parabolically."""
    n = len(x)
    nfft = 1 << int(np.ceil(np.log2(max(n * pad_factor, 2))))
    y = (x - x.mean()) * np.hanning(n)
    power = np.abs(np.fft.rfft(y, nfft)) ** 2
    freqs = np.fft.rfftfreq(nfft, 1.0 / fps)
    inband = np.flatnonzero((freqs >= band_hz[0]) & (freqs <= band_hz[1]))
    i = int(inband[np.argmax(power[inband])])
    hz = float(freqs[i] + _parabolic(power, i) * (freqs[1] - freqs[0]))
    # 1.5 bins of the unpadded FFT: the Hann main lobe's core, where ~90 % of a tone's power falls
    half = 1.5 * fps / n
    bins = (band_hz[1] - band_hz[0]) * n / fps
    return Peak(hz, snr_db(freqs, power, hz, band_hz, half), freqs, power, bins)


def welch_peak(x: np.ndarray, fps: float, band_hz: tuple[float, float]) -> Peak:
    """Baseline: Welch periodogram (Hann, half-length segments, 50 % overlap), plain argmax."""
    n = len(x)
    freqs, power = sps.welch(x, fs=fps, nperseg=max(8, n // 2), detrend="linear")
    inband = np.flatnonzero((freqs >= band_hz[0]) & (freqs <= band_hz[1]))
    i = int(inband[np.argmax(power[inband])])
    nseg = max(8, n // 2)
    half = 1.5 * fps / nseg
    bins = (band_hz[1] - band_hz[0]) * nseg / fps
    hz = float(freqs[i])
    return Peak(hz, snr_db(freqs, power, hz, band_hz, half), freqs, power, bins)


# SNR gate (dB) by the number of independent bins in the band: the 99.5th percentile of the
# in-band peak SNR of white, 1/f and 1/f^2 noise windows plus 0.5 dB, so noise alone passes
# < 0.5 % of the time. The more bins, the lower the highest noise peak stands above the rest.
# Produced by `python -m thermscout.vitals.calibrate` (re-run it after changing the estimator).
SNR_GATE_BINS = (6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0)
SNR_GATE_DB = (16.02, 12.04, 8.80, 7.46, 5.52, 3.28, -0.01, -1.92, -3.84, -4.45)


def snr_gate_db(bins: float) -> float:
    """Calibrated SNR threshold for a band of ``bins`` independent frequency bins."""
    if bins < SNR_GATE_BINS[0]:
        return np.inf  # too coarse a spectrum to tell a peak from noise
    return float(np.interp(np.log(bins), np.log(SNR_GATE_BINS), SNR_GATE_DB))


def confidence_from_snr(snr: float, threshold_db: float, *, slope_db: float = 2.0) -> float:
    """Logistic map of SNR to [0, 1]: 0.5 at the detection threshold, ~0.9 at +4.4 dB."""
    if not np.isfinite(snr):
        return 1.0 if snr > 0 else 0.0
    return float(1.0 / (1.0 + np.exp(-(snr - threshold_db) / slope_db)))
