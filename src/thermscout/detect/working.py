"""Bring any frame to the scales the detection stages work on.

Two images per frame:

* the *motion image* on the paper's 8-bit scale, used by differencing (θ = 20 grey levels) and by
  the flow.  AGC frames are normalised by eq. (1) of paper 001, ``I·γ/Ī``, which cancels the
  camera's automatic gain (stretching a dark frame at most ``MAX_AGC_GAIN`` times).  Radiometric
  frames (kelvin, or counts through their Planck constants) need no normalisation: they are
  scaled by a fixed gain of ``KELVIN_GAIN`` grey levels per kelvin, the gain of an 8-bit camera
  spreading a 30 K span over 255 levels.  Differences and gradients do not depend on an offset,
  so none is added; θ = 20 then means 2.35 K.
* the *static image* for the hot-spot threshold (``static.py``): the AGC levels themselves, or
  kelvin for radiometric frames (the threshold there is a temperature contrast, not a ratio).
"""

from __future__ import annotations

import numpy as np

from thermscout.detect.errors import DetectError
from thermscout.radiometry import counts_to_kelvin
from thermscout.types import Frame, Units

# Paper 001 §3.1, eq. (1): γ is "empirically calculated" and not given; we take the middle of
# the 8-bit scale, so a frame of mean grey 128 is left unchanged.
GAMMA = 128.0
# Eq. (1) stretches a dark frame (a lamp in view pulls a linear AGC's mean down to 15-20 levels)
# at most this many times: at a mean of 14, 2 % less mean (a walker leaving the view) made a
# radiator at 170 levels 24 warmer, past θ, and one grey level of quantisation was 9.
MAX_AGC_GAIN = 4.0
# 255 levels over a 30 K span: the scale of an 8-bit thermal camera on a room-to-body scene.
KELVIN_GAIN = 255.0 / 30.0


def check_frame(frame: object) -> Frame:
    """The frame, or a ``DetectError`` saying why it cannot be used."""
    if not isinstance(frame, Frame):
        raise DetectError(f"expected a thermscout Frame, got {type(frame).__name__}")
    data = frame.data
    if data.dtype != frame.units.dtype:
        raise DetectError(f"{frame.units.value} frame must be {frame.units.dtype}, got {data.dtype}")
    if frame.units is Units.KELVIN and not np.isfinite(data).all():
        raise DetectError(f"frame {frame.index} has NaN or infinite values")
    if frame.units is Units.COUNTS and frame.calib is None:
        raise DetectError("a counts frame needs Planck constants (calib) to be read as kelvin")
    return frame


def median(a: np.ndarray) -> float:
    """``float(np.median(a))`` for a finite array, without np.median's overhead (several calls
    per frame on small samples, where that overhead dominates)."""
    flat = a.ravel()
    k = flat.size // 2
    if flat.size % 2:
        return float(np.partition(flat, k)[k])
    p = np.partition(flat, (k - 1, k))
    return float((p[k - 1] + p[k]) / 2)


def kelvin_of(frame: Frame) -> np.ndarray:
    """Kelvin float32 of a radiometric frame."""
    if frame.units is Units.KELVIN:
        return np.ascontiguousarray(frame.data, dtype=np.float32)
    assert frame.calib is not None
    return counts_to_kelvin(frame.data, frame.calib)


def static_image(frame: Frame) -> np.ndarray:
    """float32 image for the static stage: AGC levels, or kelvin for radiometric frames."""
    if frame.units is Units.AGC:
        return frame.data.astype(np.float32)
    return kelvin_of(frame)


def motion_image(frame: Frame, static: np.ndarray, *, gamma: float = GAMMA) -> np.ndarray:
    """float32 image on the paper's 8-bit scale (module docstring); ``static`` from ``static_image``."""
    if frame.units is Units.AGC:
        mean = float(static.mean())
        return static * np.float32(gamma / max(mean, gamma / MAX_AGC_GAIN))  # eq. (1)
    return static * np.float32(KELVIN_GAIN)
