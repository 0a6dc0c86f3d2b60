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
from scipy import fft as sfft

# Extra SNR a map-chosen ROI must show over the single-signal gate (noise-only FPR < 0.5 %).
SELECTION_MARGIN_DB = 6.0
# white noise puts ~1/4 of the pulse band's power in the breathing band (0.57 vs 2.33 Hz wide);
# a cell with 100 x that is ruled by breathing
BREATH_RATIO = 25.0
TOP_CELLS = 8  # cells averaged into the chosen ROI (spots of 1-2 cells plus their neighbours)


@dataclass(frozen=True, eq=False)
class CellChoice:
    """Cells ``index`` (flat, into the grid) chosen at ``peak_hz``; ``score_map`` (gh, gw)."""

    index: np.ndarray
    peak_hz: float
    score_map: np.ndarray


def fill_gaps(x: np.ndarray) -> np.ndarray:
    """Rows of NaN (skipped frames) filled by linear interpolation along axis 0, in place;
    leading/trailing gaps take the nearest good row."""
    bad = np.isnan(x[:, 0])
    if not bad.any() or bad.all():
        return x
    t = np.arange(len(x))
    good = np.flatnonzero(~bad)
    tb = t[bad]
    nxt = np.searchsorted(good, tb)  # first good row after each gap row
    hi = good[np.minimum(nxt, len(good) - 1)]
    lo = good[np.maximum(nxt - 1, 0)]
    span = np.maximum(hi - lo, 1)
    w = np.clip((tb - lo) / span, 0.0, 1.0)[:, None]
    x[bad] = x[lo] * (1.0 - w) + x[hi] * w
    return x


@dataclass(frozen=True, eq=False)
class CellSpectra:
    """Hann-windowed spectra ``spec`` (F, P) of each detrended cell series at ``freqs_hz`` (F,),
    all frequencies to Nyquist: the pulse and breathing bands are cut from one FFT."""

    freqs_hz: np.ndarray
    spec: np.ndarray

    def band(self, band_hz: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        """In-band frequencies (F,) and power (F, P)."""
        inband = (self.freqs_hz >= band_hz[0]) & (self.freqs_hz <= band_hz[1])
        s = self.spec[inband]
        # cells on the fast axis of memory, as the per-cell sums over frequency expect
        return self.freqs_hz[inband], np.ascontiguousarray((s.real**2 + s.imag**2).T).T


def cell_fft(cells: np.ndarray, fps: float) -> CellSpectra:
    """Spectra of the cell series ``cells`` (N, P), each detrended and Hann-windowed."""
    x = np.asarray(cells, dtype=np.float64)
    n = len(x)
    # remove each cell's mean and linear trend (least squares against a centred ramp); time stays
    # on axis 0, so the (N, P) input is never transposed in memory
    ramp = np.arange(n) - (n - 1) / 2.0
    x = x - x.mean(axis=0)
    x -= np.outer(ramp, ramp @ x / (ramp @ ramp))
    x *= np.hanning(n)[:, None]
    nfft = 1 << int(np.ceil(np.log2(n)))
    spec = sfft.rfft(x.astype(np.float32), nfft, axis=0)
    return CellSpectra(np.fft.rfftfreq(nfft, 1.0 / fps), spec)


def cell_spectra(
    cells: np.ndarray, fps: float, band_hz: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """In-band frequencies (F,) and Hann-windowed power (F, P) of each detrended cell series."""
    return cell_fft(cells, fps).band(band_hz)


def inverse_variance_signal(cells: np.ndarray, band_power: np.ndarray) -> np.ndarray:
    """Mean of the cells weighted by 1 / their in-band power: cells on an edge, where the
    smallest motion swings the value by tenths of a kelvin, count for little, and cells of
    evenly warm skin (where a pulse is read) for much. The weights ignore *where* in the band
    the power lies, so they cannot favour a frequency."""
    v = band_power.sum(axis=0)
    w = 1.0 / np.maximum(v, 1e-30)
    return cells @ (w / w.sum())


def breath_dominated(
    cells: np.ndarray, fps: float, breath_hz: tuple[float, float], pulse_hz: tuple[float, float],
    *, ratio: float = BREATH_RATIO,
) -> np.ndarray:
    """Cells whose breathing-band power exceeds ``ratio`` x their pulse-band power: nostrils,
    mouth and edges that the breath moves. Their breathing harmonics reach into the pulse band
    (a 12 /min breath has its 4th harmonic at 48 bpm), so they must not be read for a pulse."""
    spectra = cell_fft(cells, fps)
    _, pb = spectra.band(breath_hz)
    _, ph = spectra.band(pulse_hz)
    return pb.sum(axis=0) > ratio * np.maximum(ph.sum(axis=0), 1e-30)


def choose_cells(
    cells: np.ndarray, fps: float, band_hz: tuple[float, float], grid_hw: tuple[int, int],
    *, top: int = TOP_CELLS, exclude: np.ndarray | None = None, spectra: CellSpectra | None = None,
) -> tuple[CellChoice, np.ndarray]:
    """The ``top`` cells with the most power at the band peak of the cells' averaged
    normalised spectra, and their inverse-variance weighted mean signal. ``exclude`` (P,) bool
    marks cells not to choose; ``spectra`` is ``cell_fft(cells, fps)`` if already computed."""
    freqs, p = (spectra if spectra is not None else cell_fft(cells, fps)).band(band_hz)
    pn = p / np.maximum(np.median(p, axis=0, keepdims=True), 1e-30)
    if exclude is not None and not exclude.all():
        pn[:, exclude] = 0.0
    # the frequency at which the ``top`` most responsive cells respond most: a pulse lives in a
    # few cells, so a mean over all cells would be ruled by motion and noise elsewhere
    top = min(top, pn.shape[1])
    k = int(np.argmax(np.partition(pn, pn.shape[1] - top, axis=1)[:, -top:].mean(axis=1)))
    lo, hi = max(k - 1, 0), min(k + 2, len(pn))
    score = pn[lo:hi].sum(axis=0)
    index = np.argsort(-score)[:top]
    sig = inverse_variance_signal(cells[:, index], p[:, index])
    return CellChoice(index, float(freqs[k]), score.reshape(grid_hw)), sig
