"""Breathing rate from a nostril temperature signal or a chest motion signal.

Exhaled air warms the nostrils and inhaled air cools them (Fei & Pavlidis, cited by paper 000);
the chest rises and falls, which moves its image by a fraction of a pixel. Either gives a
periodic signal in the breathing band; the same filter/peak/SNR machinery as the pulse applies.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from thermscout.vitals.rate import RateEstimate, estimate_rate
from thermscout.vitals.spectrum import snr_gate_db

BREATH_BAND_PER_MIN = (6.0, 40.0)  # issue 5: breathing band, breaths per minute
BREATH_MIN_DURATION_S = 10.0  # two breaths at the slowest rate


def breathing_rate(
    signal: np.ndarray,
    fps: float,
    *,
    band_per_min: tuple[float, float] = BREATH_BAND_PER_MIN,
    method: str = "paper",
    min_snr_db: float | None = None,
    min_duration_s: float = BREATH_MIN_DURATION_S,
) -> RateEstimate:
    """Breaths per minute of ``signal`` (nostril temperature or chest displacement)."""
    return estimate_rate(
        signal, fps, band_per_min, method=method, min_snr_db=min_snr_db,
        min_duration_s=min_duration_s, what="breathing",
    )


def best_breathing_rate(
    signals: Sequence[np.ndarray], fps: float, *, extra_gate_db: float = 1.0,
    band_per_min: tuple[float, float] = BREATH_BAND_PER_MIN, method: str = "paper",
) -> RateEstimate:
    """The estimate with the highest SNR over several candidate signals (nostril, chest).

    Each extra candidate is one more chance for noise to pass, so with more than one the
    calibrated gate is raised by ``extra_gate_db``."""
    if not signals:
        return RateEstimate(None, 0.0, -np.inf, "no breathing signal", 0)
    extra = extra_gate_db if len(signals) > 1 else 0.0
    results = []
    for s in signals:
        bins = (band_per_min[1] - band_per_min[0]) / 60.0 * len(s) / fps
        results.append(breathing_rate(
            s, fps, band_per_min=band_per_min, method=method, min_snr_db=snr_gate_db(bins) + extra,
        ))
    return max(results, key=lambda r: (r.rate_per_min is not None, r.snr_db))
