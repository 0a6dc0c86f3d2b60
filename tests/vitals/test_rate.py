"""heart_rate / breathing_rate on signals with a known answer."""

import numpy as np
import pytest

from thermscout.vitals import breathing_rate, heart_rate
from thermscout.vitals.errors import VitalsConfigError
from thermscout.vitals.spectrum import SNR_GATE_BINS, snr_gate_db

FPS = 30.0


def tone(bpm, seconds, *, amp=1.0, noise=0.0, fps=FPS, rng=0, drift=0.0):
    gen = np.random.default_rng(rng)
    t = np.arange(int(round(seconds * fps))) / fps
    x = amp * np.sin(2 * np.pi * bpm / 60 * t + gen.uniform(0, 2 * np.pi))
    # a slow breathing-like swing and sensor drift, both outside the pulse band
    x += drift * np.sin(2 * np.pi * 0.25 * t) + drift * t / t[-1]
    return x + noise * gen.standard_normal(len(t))


@pytest.mark.parametrize("bpm", [42.0, 72.0, 97.3, 151.0, 178.0])
@pytest.mark.parametrize("method", ["paper", "baseline"])
def test_clean_tone_recovered(bpm, method):
    r = heart_rate(tone(bpm, 20.0, drift=3.0), FPS, method=method)
    assert r.rate_per_min is not None and r.reason is None
    # Welch with 10 s segments has 6 bpm bins: within half a bin; the paper path refines
    assert abs(r.rate_per_min - bpm) <= (0.3 if method == "paper" else 3.1)
    assert r.confidence > 0.9


@pytest.mark.parametrize("bpm", [55.0, 88.8, 123.0])
def test_refinement_beats_the_6_bpm_bin_of_a_10_s_window(bpm):
    # 10 s: the plain FFT bin is 6 bpm wide (paper's "within 6 pulses"); zero-padding and
    # interpolation of the Hann-windowed spectrum must do far better
    errs = [abs(heart_rate(tone(bpm, 10.0, noise=0.3, rng=s), FPS).rate_per_min - bpm)
            for s in range(5)]
    assert max(errs) < 1.0


def test_noisy_pulse_like_a_50mK_pulse_in_an_averaged_roi():
    # 50 mK peak-to-peak pulse; 45 mK NETD averaged over 9 pixels -> 15 mK per frame
    r = heart_rate(tone(84.0, 20.0, amp=0.025, noise=0.015, rng=3), FPS, pow2=True)
    assert r.rate_per_min == pytest.approx(84.0, abs=1.0)
    assert r.n_samples == 512


def test_pure_noise_is_null_nearly_always():
    gen = np.random.default_rng(7)
    hits = sum(heart_rate(gen.standard_normal(600), FPS).rate_per_min is not None
               for _ in range(200))
    assert hits <= 4  # gate calibrated for < 0.5 %, allow sampling slack


def test_flat_signal_is_null_with_reason():
    r = heart_rate(np.full(600, 307.2), FPS)
    assert r.rate_per_min is None and r.reason == "flat signal" and r.confidence == 0.0


def test_too_short_is_null_with_reason():
    r = heart_rate(tone(70, 3.0), FPS)
    assert r.rate_per_min is None and r.reason.startswith("too short")


def test_nan_is_null_with_reason():
    x = tone(70, 20.0)
    x[100] = np.nan
    r = heart_rate(x, FPS)
    assert r.rate_per_min is None and "NaN" in r.reason


def test_bad_options_raise():
    with pytest.raises(VitalsConfigError, match="method"):
        heart_rate(tone(70, 20), FPS, method="nope")
    with pytest.raises(VitalsConfigError, match="fps"):
        heart_rate(tone(70, 20), 0.0)
    with pytest.raises(VitalsConfigError, match="Nyquist"):
        heart_rate(tone(70, 20, fps=5.0), 5.0)


def test_gate_falls_with_more_bins_and_refuses_too_few():
    gates = [snr_gate_db(b) for b in SNR_GATE_BINS]
    assert all(a > b for a, b in zip(gates, gates[1:]))
    assert snr_gate_db(SNR_GATE_BINS[0] - 1) == np.inf


@pytest.mark.parametrize("per_min", [8.0, 15.0, 32.0])
def test_breathing_rate_recovered(per_min):
    r = breathing_rate(tone(per_min, 30.0, amp=0.3, noise=0.1, rng=2), FPS)
    assert r.rate_per_min == pytest.approx(per_min, abs=0.7)


def test_breathing_of_noise_is_null():
    r = breathing_rate(np.random.default_rng(5).standard_normal(900), FPS)
    assert r.rate_per_min is None and r.reason.startswith("no credible breathing")
