"""Synthetic thermal scenes with per-pixel ground truth.

``generate(scenario, seed=...)`` builds a :class:`Scene` from one of :data:`PRESETS`;
``Scene.frames()`` yields :class:`~thermscout.types.Frame` objects, ``Scene.truth`` is the
ground truth and ``write_scene`` stores both. The generator never imports the detectors or the
vital-sign estimators it is used to test.
"""

from thermscout.synth.errors import SynthError
from thermscout.synth.generate import generate
from thermscout.synth.presets import PRESETS, Preset
from thermscout.synth.scene import Scene
from thermscout.synth.sensor import OUTPUT_UNITS, SYNTH_CALIB, SensorModel
from thermscout.synth.truth import (
    MIN_VISIBLE_PX,
    decode_rle,
    encode_rle,
    load_truth,
    mot_lines,
    person_mask,
)
from thermscout.synth.writer import write_scene

__all__ = [
    "MIN_VISIBLE_PX",
    "OUTPUT_UNITS",
    "PRESETS",
    "SYNTH_CALIB",
    "Preset",
    "Scene",
    "SensorModel",
    "SynthError",
    "decode_rle",
    "encode_rle",
    "generate",
    "load_truth",
    "mot_lines",
    "person_mask",
    "write_scene",
]
