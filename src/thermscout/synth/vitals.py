"""Vital-sign waveforms: heart rate with variability, the skin pulse, breathing.

Everything is a pure function of time arrays, so a scene can evaluate a whole recording at once.
Phase integrates the instantaneous rate (a beat lasts 60 / HR(t) seconds), so heart-rate
variability shifts the beats the way it does in an ECG instead of just warping a sine.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Heart rate of a resting adult 60-100 bpm (AHA); a stressed or injured victim may exceed 120.
# Heart-rate variability at rest: respiratory sinus arrhythmia of a few bpm at the breathing rate
# and a Mayer-wave component near 0.1 Hz (Task Force of the ESC/NASPE, Circulation 93:1043, 1996).
RSA_BPM = 2.0
MAYER_BPM = 1.5
MAYER_HZ = 0.1
# Skin temperature pulsation over superficial arteries: 20-100 mK, below 100 mK (paper 000, [6]).
PULSE_AMPLITUDE_K = 0.05
# Quiet breathing 12-20 breaths/min in adults; nostril air temperature swings 0.2-1 K between cool
# inhaled and warm exhaled air (Murthy & Pavlidis, IEEE EMB Mag. 2006).
BREATH_NOSTRIL_K = 0.5
# Chest wall excursion in quiet breathing is a few millimetres (typ. 2-5 mm).
CHEST_EXCURSION_M = 0.003


@dataclass(frozen=True)
class Vitals:
    """One person's physiology. Rates are means; ``None`` rates mean dead."""

    heart_rate_bpm: float | None = 72.0
    breath_rate_bpm: float | None = 14.0
    pulse_amplitude_k: float = PULSE_AMPLITUDE_K
    nostril_amplitude_k: float = BREATH_NOSTRIL_K
    chest_excursion_m: float = CHEST_EXCURSION_M
    rsa_bpm: float = RSA_BPM
    mayer_bpm: float = MAYER_BPM

    @property
    def alive(self) -> bool:
        return self.heart_rate_bpm is not None


def heart_rate_series(
    t_s: np.ndarray, vitals: Vitals, rng: np.random.Generator, breath_bpm: np.ndarray | None
) -> np.ndarray:
    """Instantaneous heart rate (bpm) at ``t_s``: mean + RSA + Mayer wave + slow random walk."""
    hr0 = float(vitals.heart_rate_bpm)  # type: ignore[arg-type]
    phase0 = rng.uniform(0, 2 * np.pi, size=2)
    hr = hr0 + vitals.mayer_bpm * np.sin(2 * np.pi * MAYER_HZ * t_s + phase0[0])
    if breath_bpm is not None:
        breath_phase = 2 * np.pi * np.cumsum(breath_bpm / 60.0) * _dt(t_s)
        hr = hr + vitals.rsa_bpm * np.sin(breath_phase + phase0[1])
    # slow drift: random walk low-passed to well below the heart band, +-1 bpm
    walk = np.cumsum(rng.standard_normal(len(t_s))) * np.sqrt(_dt(t_s))
    walk -= np.linspace(walk[0], walk[-1], len(walk)) if len(walk) > 1 else 0.0
    scale = max(float(np.abs(walk).max()), 1e-9)
    return (hr + walk / scale).astype(np.float64)


def breath_rate_series(t_s: np.ndarray, vitals: Vitals, rng: np.random.Generator) -> np.ndarray:
    """Instantaneous breathing rate (breaths/min): mean with a slow +-8 % wander."""
    br0 = float(vitals.breath_rate_bpm)  # type: ignore[arg-type]
    f = rng.uniform(0.02, 0.05)
    return br0 * (1.0 + 0.08 * np.sin(2 * np.pi * f * t_s + rng.uniform(0, 2 * np.pi)))


def phase_from_rate(rate_per_min: np.ndarray, t_s: np.ndarray, phase0: float = 0.0) -> np.ndarray:
    """Cycle phase (in cycles) integrating an instantaneous rate: phi(t) = int rate/60 dt."""
    dt = _dt(t_s)
    return phase0 + np.concatenate([[0.0], np.cumsum(rate_per_min[:-1] / 60.0 * dt)])


def pulse_waveform(phase: np.ndarray) -> np.ndarray:
    """Skin-temperature pulse shape over one beat, peak-to-peak 1, mean 0.

    A steep systolic upstroke peaking at 20 % of the beat, a dicrotic notch near 36 % and a
    smaller diastolic wave near 45 %, then an exponential run-off (a two-Gaussian model of the
    arterial pulse, cf. Allen, Physiol. Meas. 28:R1, 2007). Skin heat diffusion would smooth the
    notch further; it is kept visible so waveform analyses have something to find.
    """
    y = _pulse_raw(np.mod(phase, 1.0))
    return _normalise(y, _PULSE_MIN, _PULSE_MAX)


def breath_waveform(phase: np.ndarray) -> np.ndarray:
    """Chest displacement over one breath in [0, 1]: inhale over 40 % of the cycle, exhale 60 %."""
    x = np.mod(phase, 1.0)
    inhale = 0.4
    up = 0.5 - 0.5 * np.cos(np.pi * np.clip(x / inhale, 0, 1))
    down = 0.5 + 0.5 * np.cos(np.pi * np.clip((x - inhale) / (1 - inhale), 0, 1))
    return np.where(x < inhale, up, down)


def nostril_waveform(phase: np.ndarray) -> np.ndarray:
    """Nostril temperature change over one breath in [-1, 1]: cools on inhale, warms on exhale."""
    x = np.mod(phase, 1.0)
    inhale = 0.4
    cool = -np.sin(np.pi * np.clip(x / inhale, 0, 1))
    warm = np.sin(np.pi * np.clip((x - inhale) / (1 - inhale), 0, 1))
    return np.where(x < inhale, cool, warm)


def _dt(t_s: np.ndarray) -> float:
    return float(t_s[1] - t_s[0]) if len(t_s) > 1 else 1.0


def _normalise(y: np.ndarray, lo: float, hi: float) -> np.ndarray:
    return (y - lo) / (hi - lo) - _PULSE_MEAN


def _pulse_raw(x: np.ndarray) -> np.ndarray:
    """Un-normalised beat shape at phase ``x`` in [0, 1), summed over neighbouring beats."""
    y = np.zeros_like(x, dtype=np.float64)
    for k in (-1.0, 0.0, 1.0):
        d = x - 0.2 + k
        sig = np.where(d < 0, 0.05, 0.08)  # fast systolic rise, slower fall
        y += np.exp(-0.5 * (d / sig) ** 2) + 0.45 * np.exp(-0.5 * ((x - 0.45 + k) / 0.06) ** 2)
    return y


_grid = np.linspace(0, 1, 4001)
_raw = _pulse_raw(_grid)
_PULSE_MIN, _PULSE_MAX = float(_raw.min()), float(_raw.max())
_PULSE_MEAN = float(((_raw - _PULSE_MIN) / (_PULSE_MAX - _PULSE_MIN)).mean())
del _grid, _raw
