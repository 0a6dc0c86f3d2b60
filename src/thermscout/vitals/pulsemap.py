"""Find where in a region the pulse (or breath) shows, from the spectra of its cells.

Paper 000 picks the ROI by temperature (the warmest band of a body part). A superficial artery
is not warmer on average than the skin around it, only modulated, so here every cell of a grid
over the head, neck and hands keeps its own time series; the cells' normalised spectra are
averaged (phase-free, so differently delayed arteries add up), the band peak of that average
gives the frequency, and the cells with the most power there form the ROI whose plain mean is
then analysed like a given ROI. Choosing cells by their power favours noise that happens to
peak, so the SNR gate of a chosen ROI is raised by ``SELECTION_MARGIN_DB``, calibrated on
pulse-less scenes (``python -m thermscout.vitals.calibrate``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal as sps

# Extra SNR a map-chosen ROI must show over the single-signal gate (noise-only FPR < 0.5 %).
SELECTION_MARGIN_DB = 6.0
TOP_CELLS = 8  # cells averaged into the chosen ROI (spots of 1-2 cells plus their neighbours)


@dataclass(frozen=True, eq=False)
class CellChoice:
    """Cells ``index`` (flat, into the grid) chosen at ``peak_hz``; ``score_map`` (gh, gw)."""

    index: np.ndarray
    peak_hz: float
    score_map: np.ndarray


def fill_gaps(x: np.ndarray) -> np.ndarray:
    """Rows of NaN (skipped frames) filled by linear interpolation along axis 0, in place."""
    bad = np.isnan(x[:, 0])
    if bad.any() and not bad.all():
        t = np.arange(len(x))
        good = ~bad
        for j in range(x.shape[1]):
            x[bad, j] = np.interp(t[bad], t[good], x[good, j])
    return x


def cell_spectra(
    cells: np.ndarray, fps: float, band_hz: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """In-band frequencies (F,) and Hann-windowed power (F, P) of each detrended cell series."""
    x = sps.detrend(cells, axis=0)
    n = len(x)
    nfft = 1 << int(np.ceil(np.log2(2 * n)))
    spec = np.abs(np.fft.rfft(x * np.hanning(n)[:, None], nfft, axis=0)) ** 2
    freqs = np.fft.rfftfreq(nfft, 1.0 / fps)
    inband = (freqs >= band_hz[0]) & (freqs <= band_hz[1])
    return freqs[inband], spec[inband]


def inverse_variance_signal(cells: np.ndarray, band_power: np.ndarray) -> np.ndarray:
    """Mean of the cells weighted by 1 / their in-band power: cells on an edge, where the
    smallest motion swings the value by tenths of a kelvin, count for little, and cells of
    evenly warm skin (where a pulse is read) for much. The weights ignore *where* in the band
    the power lies, so they cannot favour a frequency."""
    v = band_power.sum(axis=0)
    w = 1.0 / np.maximum(v, 1e-30)
    return cells @ (w / w.sum())


def choose_cells(
    cells: np.ndarray, fps: float, band_hz: tuple[float, float], grid_hw: tuple[int, int],
    *, top: int = TOP_CELLS,
) -> tuple[CellChoice, np.ndarray]:
    """The ``top`` cells with the most power at the band peak of the cells' averaged
    normalised spectra, and their inverse-variance weighted mean signal."""
    freqs, p = cell_spectra(cells, fps, band_hz)
    pn = p / np.maximum(np.median(p, axis=0, keepdims=True), 1e-30)
    k = int(np.argmax(pn.mean(axis=1)))
    lo, hi = max(k - 1, 0), min(k + 2, len(pn))
    score = pn[lo:hi].sum(axis=0)
    top = min(top, score.size)
    index = np.argsort(-score)[:top]
    sig = inverse_variance_signal(cells[:, index], p[:, index])
    return CellChoice(index, float(freqs[k]), score.reshape(grid_hw)), sig
