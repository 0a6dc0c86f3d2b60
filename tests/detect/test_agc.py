"""8-bit AGC frames: a lamp in view stretches the gain, and people must still be found."""

from __future__ import annotations

import pytest

from thermscout.detect import Detector
from thermscout.errors import ConfigError
from thermscout.synth import generate
from thermscout.types import Units

from .test_occlusion import _matches


@pytest.fixture(scope="module")
def agc_hall():
    """90 frames of surveillance-still as an 8-bit camera with automatic gain shows them (a
    400+ K lamp and a radiator in view), with the true boxes per frame."""
    scene = generate("surveillance-still", seed=0, frames=90, units="agc")
    frames = list(scene.frames())
    truth = [[p["box_xywh"] for p in f["people"]] for f in scene.truth["frames"]]
    return frames, truth


def _sensitivity(frames, truth, **kw) -> float:
    det = Detector(mode="still", fps=30.0, **kw)
    found = total = 0
    for f, boxes in zip(frames, truth):
        found += _matches(boxes, det.update(f).boxes_xywh)
        total += len(boxes)
    return found / total


def test_people_are_found_in_agc_frames_with_a_lamp_in_view(agc_hall):
    frames, truth = agc_hall
    assert frames[0].units is Units.AGC and sum(map(len, truth)) > 200
    contrast = _sensitivity(frames, truth)
    paper = _sensitivity(frames, truth, agc_threshold="paper")
    # the paper's ratio to the frame mean: the lamp leaves the mean so low that skin counts as
    # incandescent and clothing stays under (5/4)(γ + σ)
    assert contrast >= 0.85
    assert paper <= 0.5


def test_agc_threshold_must_be_known():
    with pytest.raises(ConfigError, match="agc_threshold"):
        Detector(agc_threshold="ratio")
