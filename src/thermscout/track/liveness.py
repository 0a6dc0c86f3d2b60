"""Liveness verdict per victim: alive / no-vital-signs / undetermined, each with its evidence.

The rule is physical, not fitted to any scene:
- ``alive``: a pulse or a breath was measured with confidence in ``confirm_readings``
  consecutive estimates (each estimate covers the vitals window, up to ~20 s of skin signal).
- ``no-vital-signs``: at least ``absent_after_s`` seconds of *good signal* (the body seen and its
  skin ROI sampled) without any confident pulse or breath, the latest estimate resting on a window
  of at least ``min_window_s``. 20 s hold at least two breaths even at a very slow 6 breaths/min
  and ~13 heartbeats at 40 bpm, so a living person would have shown either.
- ``undetermined`` otherwise (too little observation yet, or the body was hidden or not sampled).
A victim once ``alive`` drops back only after the same ``absent_after_s`` of good signal
without vital signs (the person may really have stopped breathing: that is news to report).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from statistics import median
from typing import Any, Protocol

from thermscout.errors import ConfigError

ALIVE = "alive"
NO_VITAL_SIGNS = "no-vital-signs"
UNDETERMINED = "undetermined"
VERDICTS = (ALIVE, NO_VITAL_SIGNS, UNDETERMINED)


class Reading(Protocol):
    """The fields of ``thermscout.vitals.VitalsReading`` the verdict uses."""

    bpm: float | None
    bpm_confidence: float
    bpm_reason: str | None
    breaths_per_min: float | None
    breath_confidence: float
    breath_reason: str | None
    roi_xywh: Any
    peak_skin_k: float | None
    n_samples: int


@dataclass(frozen=True)
class Verdict:
    state: str
    confidence: float
    since_s: float
    evidence: dict[str, Any] = field(default_factory=dict)


class LivenessJudge:
    """Turn a victim's successive vitals readings into a verdict.

    Call :meth:`observe` once per frame the victim is in (``seen`` when a detection matched it),
    and :meth:`judge` with each new vitals estimate.
    """

    def __init__(
        self,
        fps: float,
        *,
        min_confidence: float = 0.5,
        confirm_readings: int = 2,
        absent_after_s: float = 20.0,
        min_window_s: float = 10.0,
        rate_history: int = 5,
    ) -> None:
        if fps <= 0:
            raise ConfigError(f"fps must be positive, got {fps}")
        if not 0 < min_confidence <= 1:
            raise ConfigError(f"min_confidence must be in (0, 1], got {min_confidence}")
        if confirm_readings < 1:
            raise ConfigError(f"confirm_readings must be >= 1, got {confirm_readings}")
        if absent_after_s <= 0 or min_window_s <= 0:
            raise ConfigError("absent_after_s and min_window_s must be positive")
        self.fps = fps
        self.min_confidence = min_confidence
        self.confirm_readings = confirm_readings
        self.absent_after_s = absent_after_s
        self.min_window_s = min_window_s
        self.rate_history = rate_history
        self.verdict = Verdict(UNDETERMINED, 0.0, 0.0, {"reason": "not observed yet"})
        self.observed_s = 0.0  # time the body was in view
        self.good_signal_s = 0.0  # ... with its skin ROI sampled
        self.absent_s = 0.0  # good-signal time since the last confident vital sign
        self._streak = 0
        self._bpms: list[float] = []
        self._breaths: list[float] = []
        self._last_t_s: float | None = None
        self._good_now = False

    def observe(self, t_s: float, *, seen: bool) -> None:
        """Account the time since the previous call; it counts as good signal only when the
        body was seen and the latest reading sampled a skin ROI."""
        if self._last_t_s is not None and seen:
            dt = min(max(0.0, t_s - self._last_t_s), 2.0 / self.fps)
            self.observed_s += dt
            if self._good_now:
                self.good_signal_s += dt
                self.absent_s += dt
        self._last_t_s = t_s

    def _good(self, r: Reading) -> bool:
        return r.roi_xywh is not None and r.n_samples > 0

    def _window_ok(self, r: Reading) -> bool:
        return r.roi_xywh is not None and r.n_samples >= self.min_window_s * self.fps

    def judge(self, r: Reading, t_s: float) -> Verdict:
        """Fold in one vitals estimate; return the (possibly unchanged) verdict."""
        self._good_now = self._good(r)
        pulse = r.bpm is not None and r.bpm_confidence >= self.min_confidence
        breath = r.breaths_per_min is not None and r.breath_confidence >= self.min_confidence
        if pulse or breath:
            self._streak += 1
            self.absent_s = 0.0
            if pulse:
                self._bpms = (self._bpms + [float(r.bpm)])[-self.rate_history :]  # type: ignore[arg-type]
            if breath:
                self._breaths = (self._breaths + [float(r.breaths_per_min)])[-self.rate_history :]  # type: ignore[arg-type]
        else:
            self._streak = 0
        evidence = {
            "observed_s": round(self.observed_s, 2),
            "good_signal_s": round(self.good_signal_s, 2),
            "absent_s": round(self.absent_s, 2),
            "bpm": r.bpm,
            "bpm_confidence": round(float(r.bpm_confidence), 3),
            "bpm_reason": r.bpm_reason,
            "breaths_per_min": r.breaths_per_min,
            "breath_confidence": round(float(r.breath_confidence), 3),
            "breath_reason": r.breath_reason,
            "n_samples": int(r.n_samples),
            "confirm_readings": self.confirm_readings,
            "min_confidence": self.min_confidence,
            "absent_after_s": self.absent_after_s,
        }
        best = max(float(r.bpm_confidence), float(r.breath_confidence))
        state = self.verdict.state
        if self._streak >= self.confirm_readings:
            state = ALIVE
            reason = "pulse" if pulse else "breathing"
            if pulse and breath:
                reason = "pulse and breathing"
            evidence["reason"] = f"{reason} measured with confidence in {self._streak} estimates"
            confidence = best
        elif self.absent_s >= self.absent_after_s and self._window_ok(r):
            state = NO_VITAL_SIGNS
            evidence["reason"] = (
                f"{self.absent_s:.0f} s of good signal without pulse or breathing"
            )
            confidence = 1.0 - best
        elif state == ALIVE:
            evidence["reason"] = "vital signs seen recently"
            confidence = max(best, self.verdict.confidence)
        else:
            state = UNDETERMINED
            need = self.absent_after_s - self.absent_s
            evidence["reason"] = (
                f"not enough good signal yet ({self.good_signal_s:.0f} s observed; "
                f"{need:.0f} s more without vital signs needed for no-vital-signs)"
            )
            confidence = 0.0
        since = self.verdict.since_s if state == self.verdict.state else t_s
        self.verdict = Verdict(state, round(float(confidence), 3), since, evidence)
        return self.verdict

    @property
    def bpm(self) -> float | None:
        """Median of the latest confident heart-rate estimates."""
        return float(median(self._bpms)) if self._bpms else None

    @property
    def breaths_per_min(self) -> float | None:
        return float(median(self._breaths)) if self._breaths else None
