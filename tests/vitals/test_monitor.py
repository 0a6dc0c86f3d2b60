"""VitalsMonitor on toy scenes with a known pulse, breath, sub-pixel motion and an FFC freeze."""

import numpy as np
import pytest

from thermscout.errors import ConfigError
from thermscout.evaluate.heartrate import _decode_mask
from thermscout.types import Frame, Units
from thermscout.vitals import VitalsMonitor, VitalsReading
from thermscout.vitals.toy import toy_frames, toy_scene

FPS = 30.0


@pytest.fixture(scope="module")
def alive():
    frames, truth = toy_scene(bpm=84.0, breaths_per_min=14.0, seconds=18.0, size=48, rng=11)
    return frames, truth


@pytest.fixture(scope="module")
def pulseless():
    frames, truth = toy_scene(bpm=None, seconds=18.0, size=48, rng=12)
    return frames, truth


def run(frames, truth, **kw):
    p = truth["frames"][0]["people"][0]
    mon = VitalsMonitor(FPS, **kw)
    for f in toy_frames(frames, FPS):
        mon.update(f, p["box_xywh"], _decode_mask(p))
    return mon


def test_given_roi_recovers_pulse_and_breath(alive):
    frames, truth = alive
    roi = truth["frames"][0]["people"][0]["arteries"]["carotid"]
    mon = run(frames, truth, roi_xywh=roi)
    r = mon.refresh()
    assert isinstance(r, VitalsReading)
    assert r.bpm == pytest.approx(84.0, abs=2.0) and r.bpm_confidence > 0.5
    assert r.breaths_per_min == pytest.approx(14.0, abs=1.0)
    assert r.roi_xywh == tuple(roi) and r.n_samples == len(frames)
    assert r.peak_skin_k == pytest.approx(307.0, abs=0.5)
    # one estimate per second once 5 s are in
    assert 10 <= len(mon.series) <= 15


def test_auto_roi_finds_the_pulse(alive):
    frames, truth = alive
    r = run(frames, truth).refresh()
    assert r.bpm == pytest.approx(84.0, abs=3.0)
    x, y, w, h = r.roi_xywh
    cx, cy = 24, 8 + 32 / 3  # where toy_scene puts the artery at size 48
    assert x - 2 <= cx <= x + w + 2 and y - 2 <= cy <= y + h + 2


@pytest.mark.parametrize("roi", [True, False])
def test_pulseless_body_gives_null(pulseless, roi):
    frames, truth = pulseless
    kw = {"roi_xywh": truth["frames"][0]["people"][0]["arteries"]["carotid"]} if roi else {}
    r = run(frames, truth, **kw).refresh()
    assert r.bpm is None and r.bpm_reason.startswith("no credible pulse")


def test_equalised_path_runs_and_plain_mean_is_not_worse(alive):
    frames, truth = alive
    roi = truth["frames"][0]["people"][0]["arteries"]["carotid"]
    plain = run(frames, truth, roi_xywh=roi).refresh()
    eq_mon = run(frames, truth, roi_xywh=roi, equalize=True)
    eq = eq_mon.refresh()
    assert eq.peak_skin_k is None or eq.peak_skin_k == plain.peak_skin_k
    assert plain.bpm_confidence >= eq.bpm_confidence - 0.05


def test_agc_input(alive):
    frames, truth = alive
    lo, hi = 294.0, 309.0
    agc = np.clip(np.rint((frames - lo) * 255 / (hi - lo)), 0, 255).astype(np.uint8)
    p = truth["frames"][0]["people"][0]
    mon = VitalsMonitor(FPS, roi_xywh=p["arteries"]["carotid"])
    for i in range(len(agc)):
        mon.update(Frame(agc[i], i / FPS, Units.AGC, i), p["box_xywh"])
    r = mon.refresh()
    assert r.peak_skin_k is None
    # 8 bits over 15 K is 59 mK a level: the pulse is at the quantisation step, the estimate,
    # when given, must still be right
    assert r.bpm is None or r.bpm == pytest.approx(84.0, abs=3.0)


def test_debug_arrays_line_up(alive):
    frames, truth = alive
    mon = run(frames, truth, roi_xywh=truth["frames"][0]["people"][0]["arteries"]["carotid"])
    mon.refresh()
    d = mon.debug()
    n = len(d["t_s"])
    assert n == 512 and d["raw"].shape == (n,) and d["filtered"].shape == (n,)
    assert d["scalogram"].shape == (len(d["scalogram_freqs_hz"]), n)
    assert d["scalogram_selected"].shape == d["scalogram"].shape
    assert d["spectrum"].shape == d["spectrum_freqs_hz"].shape
    f = d["spectrum_freqs_hz"][np.argmax(d["spectrum"])]
    assert f * 60 == pytest.approx(84.0, abs=2.0)


def test_debug_is_built_on_demand_once_per_estimate(alive):
    frames, truth = alive
    p = truth["frames"][0]["people"][0]
    mon = VitalsMonitor(FPS)
    fs = list(toy_frames(frames, FPS))
    for f in fs[:400]:
        mon.update(f, p["box_xywh"], _decode_mask(p))
    d1, d2 = mon.debug(), mon.debug()
    assert d1["scalogram"] is d2["scalogram"]  # the CWT of debug() ran once for this estimate
    for f in fs[400:]:
        mon.update(f, p["box_xywh"], _decode_mask(p))
    d3 = mon.debug()
    assert d3["t_s"][-1] > d1["t_s"][-1] and d3["t_s"][-1] == mon.series[-1][0]


def test_warm_up_builds_every_filter_bank_and_changes_nothing(alive):
    from thermscout.vitals import wavelet

    frames, truth = alive
    cold = run(frames, truth, keep_debug=False).refresh()
    wavelet._bank.cache_clear()
    mon = VitalsMonitor(FPS, keep_debug=False)
    mon.warm_up()
    built = wavelet._bank.cache_info().misses
    assert built >= 2  # pulse and breathing banks
    p = truth["frames"][0]["people"][0]
    for f in toy_frames(frames, FPS):
        mon.update(f, p["box_xywh"], _decode_mask(p))
    warm = mon.refresh()
    assert wavelet._bank.cache_info().misses == built  # no bank built mid-stream
    assert warm == cold


def test_frozen_frames_are_gaps_not_samples(alive):
    frames, truth = alive
    mon = run(frames[:300], truth, roi_xywh=truth["frames"][0]["people"][0]["arteries"]["carotid"])
    rows = np.stack(mon._rows)
    assert np.isnan(rows).any()  # the FFC freeze at 8 s was recorded as a gap


def test_before_enough_data_reason():
    mon = VitalsMonitor(FPS)
    r = mon.estimate()
    assert r.bpm is None and r.bpm_reason == "no samples yet"
    f = Frame(np.full((32, 32), 300.0, np.float32), 0.0, Units.KELVIN)
    mon.update(f, (8, 8, 16, 16))
    assert mon.estimate().bpm_reason.startswith("collecting")


def test_bad_options():
    with pytest.raises(ConfigError, match="fps"):
        VitalsMonitor(0.0)
    with pytest.raises(ConfigError, match="window_s"):
        VitalsMonitor(30.0, window_s=0.1)


def test_paper_roi_selection_runs_and_rejects_bad_choice(alive):
    frames, truth = alive
    mon = run(frames[:200], truth, roi_select="paper")
    r = mon.refresh()
    assert r.roi_xywh is not None and r.roi_xywh[2] <= 10
    with pytest.raises(ConfigError, match="roi_select"):
        VitalsMonitor(FPS, roi_select="warmest")
