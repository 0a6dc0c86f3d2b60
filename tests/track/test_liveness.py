"""Liveness verdict from crafted vitals readings (fields of the VitalsReading contract)."""

from dataclasses import dataclass

import pytest

from thermscout.errors import ConfigError
from thermscout.track import ALIVE, NO_VITAL_SIGNS, UNDETERMINED, LivenessJudge

FPS = 30.0


@dataclass(frozen=True)
class Reading:
    bpm: float | None = None
    bpm_confidence: float = 0.1
    bpm_reason: str | None = "no credible pulse"
    breaths_per_min: float | None = None
    breath_confidence: float = 0.1
    breath_reason: str | None = "no credible breathing"
    roi_xywh: tuple | None = (10, 10, 8, 8)
    peak_skin_k: float | None = 307.0
    n_samples: int = 600


PULSE = Reading(bpm=72.0, bpm_confidence=0.9, bpm_reason=None)
NOTHING = Reading()
NO_ROI = Reading(roi_xywh=None, n_samples=0, bpm_reason="no skin ROI")


def run(judge, readings_per_s, seconds, *, t0=0.0, seen=True):
    """Feed frames at FPS for ``seconds`` and one reading per second; return the verdicts."""
    out = []
    n = int(round(seconds * FPS))
    for i in range(1, n + 1):
        t = t0 + i / FPS
        judge.observe(t, seen=seen)
        if i % int(FPS) == 0:
            r = readings_per_s(t) if callable(readings_per_s) else readings_per_s
            out.append(judge.judge(r, t))
    return out


def test_two_confident_pulse_estimates_make_alive_with_median_rate():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    rates = iter([71.0, 73.0, 72.5])
    vs = run(j, lambda t: Reading(bpm=next(rates), bpm_confidence=0.8, bpm_reason=None), 3.0)
    assert [v.state for v in vs] == [UNDETERMINED, ALIVE, ALIVE]
    assert j.bpm == pytest.approx(72.5)
    assert vs[-1].confidence == pytest.approx(0.8)
    assert "pulse" in vs[-1].evidence["reason"]


def test_breathing_alone_is_enough_for_alive():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    vs = run(j, Reading(breaths_per_min=14.0, breath_confidence=0.7, breath_reason=None), 2.0)
    assert vs[-1].state == ALIVE and j.breaths_per_min == 14.0 and j.bpm is None


def test_one_lucky_estimate_among_noise_is_not_alive():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    vs = run(j, lambda t: PULSE if int(round(t)) % 2 == 0 else NOTHING, 15.0)
    assert all(v.state == UNDETERMINED for v in vs)


def test_no_vital_signs_needs_twenty_seconds_of_good_signal():
    j = LivenessJudge(FPS, absent_after_s=20.0)
    j.observe(0.0, seen=True)
    vs = run(j, NOTHING, 20.5)
    states = [v.state for v in vs]
    # the first reading only makes the signal "good"; 20 s of good signal follow it
    assert states[:20] == [UNDETERMINED] * 20
    vs += run(j, NOTHING, 1.5, t0=20.5)
    assert vs[-1].state == NO_VITAL_SIGNS
    assert vs[-1].evidence["absent_s"] >= 20.0
    assert vs[-1].confidence == pytest.approx(0.9)


def test_poor_signal_stays_undetermined_however_long():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    vs = run(j, NO_ROI, 60.0)
    assert {v.state for v in vs} == {UNDETERMINED}
    assert j.good_signal_s == 0.0 and j.observed_s == pytest.approx(60.0, abs=0.1)


def test_no_vital_signs_needs_a_long_enough_estimation_window():
    # e.g. the monitor's window keeps restarting (box jumps): estimates rest on 9 s only
    j = LivenessJudge(FPS, min_window_s=10.0)
    j.observe(0.0, seen=True)
    vs = run(j, Reading(n_samples=int(9 * FPS)), 40.0)
    assert {v.state for v in vs} == {UNDETERMINED}
    assert j.good_signal_s > 30.0


def test_hidden_body_does_not_count_as_observation():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    run(j, NOTHING, 1.0)
    vs = run(j, NOTHING, 40.0, t0=1.0, seen=False)
    assert vs[-1].state == UNDETERMINED
    assert j.observed_s == pytest.approx(1.0, abs=0.05)


def test_alive_victim_who_stops_breathing_becomes_no_vital_signs():
    j = LivenessJudge(FPS)
    j.observe(0.0, seen=True)
    run(j, PULSE, 5.0)
    assert j.verdict.state == ALIVE
    vs = run(j, NOTHING, 19.0, t0=5.0)
    assert vs[-1].state == ALIVE  # not yet: under 20 s without vital signs
    vs = run(j, NOTHING, 3.0, t0=24.0)
    assert vs[-1].state == NO_VITAL_SIGNS


@pytest.mark.parametrize(
    "kw, match",
    [({"fps": 0}, "fps"), ({"min_confidence": 0}, "min_confidence"),
     ({"confirm_readings": 0}, "confirm_readings"), ({"absent_after_s": 0}, "positive")],
)
def test_bad_options(kw, match):
    args = {"fps": FPS, **kw}
    fps = args.pop("fps")
    with pytest.raises(ConfigError, match=match):
        LivenessJudge(fps, **args)
