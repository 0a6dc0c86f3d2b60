"""Camera motion in truth matches the image motion measured by phase correlation."""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
import pytest

from thermscout.synth import Scene, generate


@pytest.fixture(scope="module")
def patrol():
    scene = generate("patrol-moving", seed=2, frames=80, fps=10.0, units="kelvin")
    return scene, scene.truth


def test_truth_shift_matches_phase_correlation(patrol):
    """The world (everything but the people, who walk on their own) moves in the camera's
    frames by the shift the truth gives."""
    scene, truth = patrol
    world = Scene(dataclasses.replace(scene.spec, bodies=[]), seed=scene.seed, units="kelvin")
    frames = [f.data.astype(np.float64) for f in world.frames()]
    win = cv2.createHanningWindow(frames[0].shape[::-1], cv2.CV_64F)
    errors, moving = [], 0
    for i in range(1, len(frames)):
        fr, prev = truth["frames"][i], truth["frames"][i - 1]
        if fr["ffc"] or prev["ffc"]:
            continue
        a, b = frames[i - 1] - frames[i - 1].mean(), frames[i] - frames[i].mean()
        (dx, dy), _ = cv2.phaseCorrelate(a, b, win)
        errors.append(np.hypot(dx - fr["shift_xy"][0], dy - fr["shift_xy"][1]))
        moving += fr["moving"]
    errors = np.asarray(errors)
    assert moving >= 20, "the robot drives during the scene"
    assert np.median(errors) < 0.06
    assert np.percentile(errors, 95) < 0.2


def test_offsets_accumulate_the_shifts_and_motion_is_flagged(patrol):
    _, truth = patrol
    shifts = np.array([fr["shift_xy"] for fr in truth["frames"]])
    offsets = np.array([fr["offset_xy"] for fr in truth["frames"]])
    np.testing.assert_allclose(-np.cumsum(shifts, axis=0), offsets, atol=2e-3)
    moving = np.array([fr["moving"] for fr in truth["frames"]])
    speed = np.hypot(*shifts.T)
    assert speed[moving].mean() > 2.0  # ~29 px/s at 10 fps
    assert speed[~moving].max() < 0.6  # still: only the jitter


def test_still_camera_only_jitters():
    scene = generate("victim-rubble", seed=0, frames=60, fps=30.0)
    truth = scene.truth
    offsets = np.array([fr["offset_xy"] for fr in truth["frames"]])
    assert not any(fr["moving"] for fr in truth["frames"])
    assert 0.01 < offsets.std() < 0.3
