"""Band selection by the continuous wavelet transform (paper 000 §III-C, eq. 5).

The signal is decomposed with a Mexican-hat wavelet, the scales outside the wanted band are
dropped and the signal is rebuilt by the inverse transform. ssqueezepy provides both directions;
it works with analytic wavelets, so its ``cmhat`` (the Mexican hat's spectrum kept on positive
frequencies) stands in for the real Mexican hat: same scale/frequency behaviour, and the real
part of the reconstruction is the band-limited signal.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache

# A 512-sample transform is too small to gain from ssqueezepy's thread pool; on shared cores the
# fan-out costs more than it saves. The caller can still export SSQ_PARALLEL=1.
os.environ.setdefault("SSQ_PARALLEL", "0")

import numpy as np  # noqa: E402
from ssqueezepy import Wavelet, cwt  # noqa: E402
from ssqueezepy.utils import adm_ssq  # noqa: E402

from thermscout.vitals.errors import VitalsConfigError

WAVELET = "cmhat"  # paper 000 eq. (5) with m = 2: the Mexican hat


@lru_cache(maxsize=4)
def _wavelet(name: str) -> tuple[Wavelet, float]:
    wav = Wavelet(name)
    omega = np.linspace(1e-3, 20.0, 20_000)
    # radian frequency (per sample at scale 1) where the wavelet's spectrum peaks
    peak_omega = float(omega[np.argmax(np.abs(np.asarray(wav(omega))))])
    return wav, peak_omega


@lru_cache(maxsize=24)
def _bank(name: str, n: int, scales_key: tuple[float, ...]) -> Wavelet:
    """One Wavelet object per (length, scales): ssqueezepy caches the sampled filter bank in
    the object and, on every change of length or scales, drops it with a full gc.collect()
    (~0.2 s in a big process). Keeping one object per configuration avoids both."""
    return Wavelet(name)


@lru_cache(maxsize=4)
def _cpsi(name: str) -> float:
    """ssqueezepy's single-integral admissibility constant (computed once, not per inverse)."""
    return float(adm_ssq(_wavelet(name)[0]))


def icwt_log(wx: np.ndarray, voices: int, *, wavelet: str = WAVELET) -> np.ndarray:
    """ssqueezepy's single-integral inverse CWT for log-spaced scales and L1 norm
    (``ssqueezepy.icwt`` with ``one_int=True``): x = 2 ln(2) / (nv Cpsi) * sum_a Re W(a, t).
    Spelled out so the admissibility integral is not re-evaluated on every call."""
    return wx.real.sum(axis=0) * (2.0 / _cpsi(wavelet)) * (np.log(2.0) / voices)


def scales_for_band(
    band_hz: tuple[float, float], fps: float, *, voices: int = 16, wavelet: str = WAVELET
) -> np.ndarray:
    """Log-spaced CWT scales whose peak frequencies span ``band_hz`` (ascending scales)."""
    lo_hz, hi_hz = band_hz
    if not 0 < lo_hz < hi_hz:
        raise VitalsConfigError(f"band_hz must be 0 < low < high, got {band_hz}")
    if hi_hz >= fps / 2:
        raise VitalsConfigError(f"band top {hi_hz} Hz is not below Nyquist ({fps / 2} Hz)")
    _, peak_omega = _wavelet(wavelet)
    a_min = peak_omega * fps / (2 * np.pi * hi_hz)
    a_max = peak_omega * fps / (2 * np.pi * lo_hz)
    n = int(np.ceil(np.log2(a_max / a_min) * voices)) + 1
    return (a_min * 2.0 ** (np.arange(n) / voices)).astype(np.float32)


def scale_to_hz(scales: np.ndarray, fps: float, *, wavelet: str = WAVELET) -> np.ndarray:
    """Peak frequency (Hz) of each scale."""
    _, peak_omega = _wavelet(wavelet)
    return peak_omega * fps / (2 * np.pi * np.asarray(scales, dtype=np.float64))


@dataclass(frozen=True, eq=False)
class WaveletResult:
    """``filtered`` (N,) the band-limited signal; ``scalogram`` (S, N) complex over ``scales``
    (S,) with peak frequencies ``freqs_hz``; ``kept`` (S,) bool the scales inside the band."""

    filtered: np.ndarray
    scalogram: np.ndarray
    scales: np.ndarray
    freqs_hz: np.ndarray
    kept: np.ndarray


def cwt_bandpass(
    signal: np.ndarray,
    fps: float,
    band_hz: tuple[float, float],
    *,
    voices: int = 16,
    margin_octaves: float = 0.0,
    wavelet: str = WAVELET,
) -> WaveletResult:
    """CWT, keep the scales of ``band_hz``, inverse CWT.

    With ``margin_octaves`` > 0 the transform also covers scales outside the band (for the
    before/after figure); only the in-band ones go into the inverse.
    """
    x = np.asarray(signal, dtype=np.float64)
    x = x - x.mean()
    lo_hz, hi_hz = band_hz
    wide = (lo_hz / 2**margin_octaves, min(hi_hz * 2**margin_octaves, 0.49 * fps))
    scales = scales_for_band(wide, fps, voices=voices, wavelet=wavelet)
    freqs = scale_to_hz(scales, fps, wavelet=wavelet)
    kept = (freqs >= lo_hz * 0.999) & (freqs <= hi_hz * 1.001)
    wav = _bank(wavelet, len(x), tuple(float(a) for a in scales))
    wx, _ = cwt(x, wav, scales=scales, fs=fps)
    wx = np.asarray(wx)
    # the single-integral inverse sums rows over scales: dropping a scale drops its row
    filtered = icwt_log(wx[kept], voices, wavelet=wavelet)
    return WaveletResult(filtered.astype(np.float64), wx, scales, freqs, kept)
