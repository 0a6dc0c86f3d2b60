"""The 3-frame confirmation: how a detection continues the last frame's."""

from __future__ import annotations

import numpy as np

from thermscout.detect.confirm import Confirmer

WHOLE = [100.0, 50.0, 20.0, 70.0]
TORSO = [100.0, 50.0, 20.0, 20.0]  # the same person with the legs hidden: IoU 0.29 with WHOLE


def _runs(seq, *, still):
    c = Confirmer()
    return [int(c.update(np.array([b]), np.array([0.9]), None, still=still)[0]) for b in seq]


def test_a_box_that_shrinks_into_itself_continues_from_a_still_camera():
    assert _runs([WHOLE, WHOLE, TORSO, WHOLE], still=True) == [1, 2, 3, 4]


def test_from_a_moving_camera_only_the_iou_links():
    assert _runs([WHOLE, WHOLE, TORSO, WHOLE], still=False) == [1, 2, 1, 1]


def test_a_box_mostly_outside_the_other_does_not_continue_it():
    beside = [112.0, 80.0, 20.0, 20.0]  # 40 % of it inside WHOLE
    assert _runs([WHOLE, WHOLE, beside], still=True) == [1, 2, 1]


def test_low_scores_neither_continue_nor_are_continued():
    c = Confirmer()
    assert c.update(np.array([WHOLE]), np.array([0.9]), None, still=True).tolist() == [1]
    assert c.update(np.array([TORSO]), np.array([0.3]), None, still=True).tolist() == [0]
    assert c.update(np.array([TORSO]), np.array([0.9]), None, still=True).tolist() == [1]
