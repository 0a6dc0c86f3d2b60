"""A blob lying wholly inside another's box is a part of that person."""

from __future__ import annotations

import numpy as np

from thermscout.detect import Detector
from thermscout.detect.fusion import Blob
from thermscout.detect.parts import absorb_parts
from thermscout.types import Frame, Units


def _blob(x, y, w, h, score=0.8, fill=True):
    return Blob((x, y, w, h), np.full((h, w), fill, bool), score)


def test_a_part_joins_the_larger_blob_which_keeps_its_box_and_score():
    body = Blob((100, 50, 20, 60), np.zeros((60, 20), bool), 0.7)
    foot = _blob(102, 100, 4, 6, score=0.6)
    out = absorb_parts([foot, body])
    assert len(out) == 1
    assert out[0].box_xywh == body.box_xywh and out[0].score == 0.7
    assert out[0].mask[50:56, 2:6].all() and out[0].mask.sum() == 24


def test_a_blob_is_kept_when_it_pokes_out_or_is_not_small_enough():
    body = _blob(100, 50, 20, 60)
    assert len(absorb_parts([body, _blob(118, 60, 3, 10)])) == 2  # one column outside the box
    assert len(absorb_parts([body, _blob(100, 50, 20, 31)])) == 2  # over half the box's area
    assert len(absorb_parts([body, _blob(100, 50, 20, 30)])) == 1


def test_a_low_scored_container_does_not_take_a_person_inside_its_box():
    radiator = _blob(200, 100, 40, 18, score=0.45)  # a warm rectangle, capped by heat alone
    hand = _blob(210, 104, 6, 6, score=1.0)         # moving, in front of it
    assert len(absorb_parts([radiator, hand])) == 2


def test_a_detection_takes_a_part_scored_higher_than_itself():
    body = _blob(300, 120, 18, 80, score=0.6)
    foot = _blob(314, 186, 4, 13, score=0.9)  # moving, the body's own score from heat alone
    out = absorb_parts([body, foot])
    assert [(b.box_xywh, b.score) for b in out] == [((300, 120, 18, 80), 0.6)]


def test_a_part_of_a_part_goes_to_the_outermost_blob():
    out = absorb_parts([_blob(10, 10, 4, 4), _blob(8, 8, 10, 10), _blob(0, 0, 40, 40)])
    assert len(out) == 1 and out[0].box_xywh == (0, 0, 40, 40)
    assert out[0].mask[10:14, 10:14].all()


def test_a_foot_cut_off_from_the_body_is_not_a_second_person():
    # A person with arms spread (so the box is wide) and a foot apart from the legs, in the
    # corner of the box: one detection, the body's box.  (Not in single mode: seen from above,
    # as in aerial image collections, a person beside a car lies inside the car's box.)
    rng = np.random.default_rng(5)
    img = np.full((256, 320), 293.0, np.float32)
    yy, xx = np.mgrid[0:256, 0:320]
    img[((xx - 150) / 9.0) ** 2 + ((yy - 140) / 36.0) ** 2 < 1.0] = 305.0  # head, torso, legs
    img[112:118, 126:175] = 305.0                                         # arms spread
    img[168:176, 127:133] = 304.0                                         # a foot, apart
    det = Detector(mode="still")
    for t in range(5):
        noisy = img + rng.normal(0, 0.05, img.shape).astype(np.float32)
        dets = det.update(Frame(noisy, t / 30.0, Units.KELVIN, t))
    assert len(dets) == 1, dets.boxes_xywh
    x, y, w, h = dets.boxes_xywh[0]
    assert x <= 128 and x + w >= 173 and y <= 106 and y + h >= 175
