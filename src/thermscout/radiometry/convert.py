"""Explicit conversions between kelvin, raw counts, linear centikelvin and 8-bit AGC."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from thermscout.errors import UnitsError
from thermscout.types import Frame, PlanckCalib, Units

ZERO_C_K = 273.15


def k_to_c(temp_k: ArrayLike) -> np.ndarray:
    return np.asarray(temp_k, dtype=np.float64) - ZERO_C_K


def c_to_k(temp_c: ArrayLike) -> np.ndarray:
    return np.asarray(temp_c, dtype=np.float64) + ZERO_C_K


def kelvin_to_centikelvin(temp_k: ArrayLike) -> np.ndarray:
    """Kelvin → uint16 K×100, the TLinear convention of FLIR Lepton/Boson cores (max 655.35 K)."""
    t = np.asarray(temp_k, dtype=np.float64)
    return np.clip(np.rint(t * 100.0), 0, 65535).astype(np.uint16)


def centikelvin_to_kelvin(ck: ArrayLike, *, scale: float = 100.0) -> np.ndarray:
    """uint16 K×``scale`` → float32 kelvin (``scale`` 10 for decikelvin)."""
    return (np.asarray(ck, dtype=np.float32) / np.float32(scale)).astype(np.float32)


def counts_to_kelvin(counts: ArrayLike, calib: PlanckCalib) -> np.ndarray:
    """FLIR raw counts → kelvin: T = B / ln(R1 / (R2 (S + O)) + F)."""
    s = np.asarray(counts, dtype=np.float64)
    denom = calib.r2 * (s + calib.o)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = calib.b / np.log(calib.r1 / denom + calib.f)
    if not np.isfinite(t).all():
        raise UnitsError("counts outside the range the Planck constants can convert")
    return t.astype(np.float32)


def kelvin_to_counts(temp_k: ArrayLike, calib: PlanckCalib) -> np.ndarray:
    """Kelvin → FLIR raw counts (inverse of :func:`counts_to_kelvin`), clipped to uint16."""
    t = np.asarray(temp_k, dtype=np.float64)
    s = calib.r1 / (calib.r2 * (np.exp(calib.b / t) - calib.f)) - calib.o
    return np.clip(np.rint(s), 0, 65535).astype(np.uint16)


def agc_to_kelvin(agc: ArrayLike, t_min_k: float, t_max_k: float) -> np.ndarray:
    """8-bit AGC levels → kelvin, given the span the camera's gain mapped to 0…255."""
    if not t_max_k > t_min_k:
        raise UnitsError(f"AGC span must have t_max_k > t_min_k, got {t_min_k}..{t_max_k}")
    a = np.asarray(agc, dtype=np.float32)
    return (np.float32(t_min_k) + a * np.float32((t_max_k - t_min_k) / 255.0)).astype(np.float32)


def agc_span_from_reference(
    agc: ArrayLike, ambient_k: float, *, span_k: float
) -> tuple[float, float]:
    """Anchor an AGC frame of known span to the search module's ambient thermometer.

    The scene median is taken to be at ambient (most of a rubble scene is background), so the
    span is placed with the median level at ``ambient_k``.
    """
    if span_k <= 0:
        raise UnitsError(f"span_k must be positive, got {span_k}")
    med = float(np.median(np.asarray(agc)))
    t_min = ambient_k - med / 255.0 * span_k
    return t_min, t_min + span_k


def to_kelvin(frame: Frame, *, span_k: tuple[float, float] | None = None) -> Frame:
    """Return ``frame`` in kelvin. AGC frames need ``span_k`` (t_min_k, t_max_k)."""
    if frame.units is Units.KELVIN:
        return frame
    if frame.units is Units.COUNTS:
        if frame.calib is None:
            raise UnitsError("a counts frame needs Planck constants (calib) to become kelvin")
        data = counts_to_kelvin(frame.data, frame.calib)
    else:
        if span_k is None:
            raise UnitsError("an 8-bit AGC frame has no absolute temperature: give span_k")
        data = agc_to_kelvin(frame.data, *span_k)
    return Frame(data, frame.t_s, Units.KELVIN, frame.index, None, dict(frame.meta))


def robust_span_k(temp_k: np.ndarray, low_pct: float = 1.0, high_pct: float = 99.0) -> tuple[float, float]:
    """The 1–99 % range of a kelvin image, at least 1 K wide (sampled for speed)."""
    sample = temp_k[::4, ::4] if temp_k.size > 4096 else temp_k
    lo, hi = np.percentile(sample, [low_pct, high_pct])
    if hi - lo < 1.0:
        mid = 0.5 * (lo + hi)
        lo, hi = mid - 0.5, mid + 0.5
    return float(lo), float(hi)


def to_display8(frame: Frame, *, span_k: tuple[float, float] | None = None) -> np.ndarray:
    """An 8-bit image for display or 8-bit algorithms.

    AGC frames pass through; radiometric frames map linearly over ``span_k`` or, if not given,
    over the frame's robust 1–99 % range.
    """
    if frame.units is Units.AGC:
        return frame.data
    temp = to_kelvin(frame).data
    lo, hi = span_k if span_k is not None else robust_span_k(temp)
    if not hi > lo:
        raise UnitsError(f"display span must have high > low, got {lo}..{hi}")
    scale = 255.0 / (hi - lo)
    out = (temp.astype(np.float32) - np.float32(lo)) * np.float32(scale)
    return np.clip(out, 0, 255).astype(np.uint8)
