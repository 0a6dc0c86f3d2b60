"""The CWT band filter: Mexican hat scales for 40-180 bpm, inverse CWT."""

import numpy as np
import pytest

from thermscout.vitals.errors import VitalsConfigError
from thermscout.vitals.wavelet import cwt_bandpass, scale_to_hz, scales_for_band

FPS = 30.0
BAND = (40 / 60, 3.0)


def test_scales_span_the_band():
    sc = scales_for_band(BAND, FPS)
    f = scale_to_hz(sc, FPS)
    assert f.max() == pytest.approx(BAND[1], rel=1e-3) and f.min() <= BAND[0] * 1.001


def test_inverse_cwt_reconstructs_a_band_limited_signal():
    t = np.arange(512) / FPS
    x = np.sin(2 * np.pi * 1.1 * t) + 0.6 * np.sin(2 * np.pi * 2.2 * t + 1.0)
    y = cwt_bandpass(x, FPS, BAND).filtered
    core = slice(60, -60)  # away from the ends
    assert np.corrcoef(x[core], y[core])[0, 1] > 0.99
    assert np.std(y[core]) == pytest.approx(np.std(x[core]), rel=0.1)


@pytest.mark.parametrize("hz", [0.15, 0.3, 6.0, 9.0])
def test_out_of_band_is_removed(hz):
    t = np.arange(512) / FPS
    y = cwt_bandpass(np.sin(2 * np.pi * hz * t), FPS, BAND).filtered
    assert np.std(y[60:-60]) < 0.1 / np.sqrt(2)  # at least 20 dB down


def test_wide_transform_keeps_only_band_rows():
    t = np.arange(256) / FPS
    r = cwt_bandpass(np.sin(2 * np.pi * 1.5 * t), FPS, BAND, margin_octaves=1.0)
    assert r.scalogram.shape == (len(r.scales), 256)
    assert r.kept.any() and not r.kept.all()
    assert (r.freqs_hz[r.kept] >= BAND[0] * 0.999).all()
    assert (r.freqs_hz[r.kept] <= BAND[1] * 1.001).all()


def test_bad_band_raises():
    with pytest.raises(VitalsConfigError, match="band_hz"):
        scales_for_band((3.0, 1.0), FPS)
