"""Vital signs in the rendered scene match the truth: pulse and breathing rates, dead bodies."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.synth import generate
from thermscout.synth.vitals import breath_waveform, phase_from_rate, pulse_waveform


def _roi_series(stack: np.ndarray, box) -> np.ndarray:
    x, y, w, h = box
    return stack[:, y:y + h, x:x + w].mean(axis=(1, 2)).astype(np.float64)


def _inside_box(inner, outer) -> bool:
    x, y, w, h = inner
    ox, oy, ow, oh = outer
    return x >= ox and y >= oy and x + w <= ox + ow and y + h <= oy + oh


def _peak_per_min(signal: np.ndarray, fps: float, band_hz: tuple[float, float]) -> float:
    s = signal - np.polyval(np.polyfit(np.arange(len(signal)), signal, 1), np.arange(len(signal)))
    s *= np.hanning(len(s))
    n = 16 * len(s)  # zero padding interpolates the spectrum
    spec = np.abs(np.fft.rfft(s, n)) ** 2
    f = np.fft.rfftfreq(n, 1.0 / fps)
    band = (f >= band_hz[0]) & (f <= band_hz[1])
    return float(f[band][np.argmax(spec[band])] * 60.0)


FPS = 15.0
_CACHE: dict = {}


def _scene(scenario: str, seed: int, hr: float | None):
    """20 s at 15 fps, rendered once per module for the tests that share it."""
    key = (scenario, seed, hr)
    if key not in _CACHE:
        overrides = {} if hr is None else {"heart_rate_bpm": hr}
        scene = generate(scenario, seed=seed, frames=300, fps=FPS, overrides=overrides)
        _CACHE[key] = (scene, scene.truth, np.stack(list(scene.scene_k())))
    return _CACHE[key]


@pytest.mark.parametrize(("scenario", "seed", "hr"), [
    ("vitals-closeup", 0, None),
    ("vitals-closeup", 5, 112.0),
    ("victim-rubble", 1, None),
])
def test_spectral_peak_of_the_noiseless_artery_signal_is_the_true_heart_rate(scenario, seed, hr):
    fps = FPS
    scene, truth, stack = _scene(scenario, seed, hr)
    subject = next(p for p in truth["frames"][0]["people"] if p["alive"])
    true_bpm = float(np.mean(truth["people"][str(subject["id"])]["heart_rate_bpm"]))
    if hr is not None:
        assert true_bpm == pytest.approx(hr, abs=1.5)
    for artery in subject["arteries"]:
        # follow the truth ROI frame by frame (a standing subject sways by a pixel or two)
        boxes = []
        for fr in truth["frames"]:
            p = next(q for q in fr["people"] if q["id"] == subject["id"])
            boxes.append(p["arteries"].get(artery, boxes[-1] if boxes else None))
        sig = np.array([img[y:y + h, x:x + w].mean() for img, (x, y, w, h) in zip(stack, boxes)],
                       dtype=np.float64)
        # 20-100 mK on the skin; the ROI mean of a Gaussian spot is a fraction of the peak
        assert sig.std() > 0.004, artery
        assert _peak_per_min(sig, fps, (0.7, 3.5)) == pytest.approx(true_bpm, abs=2.0), artery


def test_dead_body_and_pipe_have_no_pulse():
    _, truth, stack = _scene("victim-rubble", 1, None)
    fr = truth["frames"][0]
    dead = next(p for p in fr["people"] if not p["alive"])
    live = next(p for p in fr["people"] if p["alive"])
    assert dead["arteries"]

    def heart_band_power(box):
        s = _roi_series(stack, box)
        s = s - np.polyval(np.polyfit(np.arange(len(s)), s, 1), np.arange(len(s)))
        f = np.fft.rfftfreq(len(s), 1 / 15.0)
        return float((np.abs(np.fft.rfft(s)) ** 2)[(f > 0.7) & (f < 3.5)].sum())

    live_power = min(heart_band_power(b) for b in live["arteries"].values())
    for box in dead["arteries"].values():
        # only cooling and the camera's sub-pixel jitter (on the few edge pixels of a small
        # ROI box) move a dead body's skin
        assert heart_band_power(box) < 0.1 * live_power
    x, y, w, h = fr["negatives"][0]["box_xywh"]
    pipe = stack[:, y:y + h, x + w // 3:x + 2 * w // 3].mean(axis=(1, 2))
    assert pipe.std() < 0.005


def test_dead_body_cools_towards_ambient():
    scene = generate("victim-rubble", seed=0, frames=2, fps=1 / 600.0)  # 10 minutes apart
    stack = list(scene.scene_k())
    fr = scene.truth["frames"][0]
    dead = next(p for p in fr["people"] if not p["alive"])
    x, y, w, h = dead["parts"]["head"]
    first, later = stack[0][y:y + h, x:x + w].mean(), stack[1][y:y + h, x:x + w].mean()
    amb = scene.truth["ambient_k"]
    # Newton cooling, tau 4 h: 10 min removes ~4 % of the excess over the air
    assert later < first
    assert (first - later) / (first - amb) == pytest.approx(1 - np.exp(-600 / 14400), rel=0.25)


def test_breathing_moves_the_nostrils_at_the_true_rate():
    fps = 10.0
    scene = generate("vitals-closeup", seed=3, frames=300, fps=fps)  # 30 s
    truth = scene.truth
    stack = np.stack(list(scene.scene_k()))
    subject = truth["frames"][0]["people"][0]
    nose = subject["breathing"]["nostril"]
    assert _inside_box(nose, subject["parts"]["face"])
    true_br = float(np.mean(truth["people"]["1"]["breath_rate_bpm"]))
    assert _peak_per_min(_roi_series(stack, nose), fps, (0.1, 0.7)) == pytest.approx(true_br,
                                                                                    abs=1.5)


def test_pulse_waveform_has_a_systolic_peak_and_a_dicrotic_notch():
    x = np.linspace(0, 1, 1001)
    y = pulse_waveform(x)
    assert y.max() - y.min() == pytest.approx(1.0)
    assert abs(y.mean()) < 0.01
    peak = x[np.argmax(y)]
    assert 0.15 < peak < 0.25
    # a notch: a local minimum after the peak followed by a second (diastolic) maximum
    after = y[(x > peak) & (x < 0.6)]
    d = np.diff(after)
    assert ((d[:-1] < 0) & (d[1:] >= 0)).any() and ((d[:-1] > 0) & (d[1:] <= 0)).any()
    # the rise is steeper than the fall
    assert np.max(np.diff(y)) > 1.5 * np.max(-np.diff(y))
    b = breath_waveform(x)
    assert b.min() == pytest.approx(0.0, abs=1e-9) and b.max() == pytest.approx(1.0)


def test_phase_integrates_the_instantaneous_rate():
    t = np.arange(0, 60, 0.01)
    rate = 60 + 20 * np.sin(2 * np.pi * t / 60)  # mean 60 bpm over a full cycle
    ph = phase_from_rate(rate, t)
    assert ph[-1] - ph[0] == pytest.approx(60.0, abs=0.05)


def test_breathing_moves_the_buried_victims_chest():
    """Sub-pixel chest motion: the chest box's mean follows the breath (its edges move)."""
    _, truth, stack = _scene("victim-rubble", 1, None)
    victim = next(p for p in truth["frames"][0]["people"] if p["alive"])
    sig = _roi_series(stack, victim["parts"]["chest"])
    true_br = float(np.mean(truth["people"][str(victim["id"])]["breath_rate_bpm"]))
    assert _peak_per_min(sig, FPS, (0.1, 0.7)) == pytest.approx(true_br, abs=1.5)
    # a 3 mm excursion at 1.2-1.5 m is under a pixel: the box mean moves by millikelvin
    assert 0.001 < sig.std() < 0.1
