"""Calibrate the SNR gate on noise: how far does the in-band peak of pure noise stand out?

Noise windows (white, 1/f and 1/f^2: sensor noise and thermal drift) go through the same
estimator as real signals. The noise peak's SNR depends mostly on how many independent
frequency bins the band holds (band width x window length), so the gate is tabulated by that
count. ``python -m thermscout.vitals.calibrate`` prints the table behind
``thermscout.vitals.spectrum.SNR_GATE_DB``.
"""

from __future__ import annotations

import numpy as np

from thermscout.vitals.breathing import BREATH_BAND_PER_MIN, BREATH_MIN_DURATION_S
from thermscout.vitals.rate import HR_BAND_BPM, MIN_DURATION_S, estimate_rate
from thermscout.vitals.spectrum import SNR_GATE_BINS

PERCENTILE = 99.5  # noise passes the gate in < 0.5 % of windows
MARGIN_DB = 0.5


def coloured_noise(n: int, exponent: float, rng: np.random.Generator) -> np.ndarray:
    """Gaussian noise with power spectrum ~ 1/f^exponent, unit std."""
    spec = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n)
    f[0] = f[1]
    x = np.fft.irfft(spec / f ** (exponent / 2.0), n)
    return x / x.std()


def noise_snrs(
    band_per_min: tuple[float, float], duration_s: float, fps: float, *, method: str = "paper",
    exponents: tuple[float, ...] = (0.0, 1.0, 2.0), trials: int = 100,
    rng: np.random.Generator | int | None = 0,
) -> np.ndarray:
    """SNR (dB) of the in-band peak of ``trials`` noise windows per exponent."""
    gen = np.random.default_rng(rng)
    n = int(round(duration_s * fps))
    out = []
    for e in exponents:
        for _ in range(trials):
            r = estimate_rate(coloured_noise(n, e, gen), fps, band_per_min, method=method,
                              min_snr_db=np.inf, min_duration_s=0.0)
            out.append(r.snr_db)
    return np.asarray(out)


def gate_table(
    *, fps: float = 30.0, trials: int = 100, max_duration_s: float = 60.0,
) -> list[tuple[float, float]]:
    """(bins, gate dB) for each of SNR_GATE_BINS: the worst over both bands that fit."""
    table = []
    for bins in SNR_GATE_BINS:
        worst = -np.inf
        for band, min_s in ((HR_BAND_BPM, MIN_DURATION_S),
                            (BREATH_BAND_PER_MIN, BREATH_MIN_DURATION_S)):
            width_hz = (band[1] - band[0]) / 60.0
            dur = bins / width_hz
            if dur < min_s or dur > max_duration_s:
                continue  # shorter than the estimator accepts, or needlessly long
            s = noise_snrs(band, dur, fps, trials=trials)
            worst = max(worst, float(np.percentile(s, PERCENTILE)) + MARGIN_DB)
        table.append((bins, worst))
    return table


def main() -> None:
    for bins, gate in gate_table():
        print(f"bins {bins:6.1f}  gate {gate:6.2f} dB")


if __name__ == "__main__":
    main()
