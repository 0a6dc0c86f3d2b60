"""Each stage against a crafted scene with a known answer."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.detect.difference import close_in_box, moving_mask
from thermscout.detect.flow import lucas_kanade, moments_image, refined_moments
from thermscout.detect.motion import ModeSwitch, ShiftEstimator, compensate
from thermscout.detect.static import (
    hot_distance,
    hot_within,
    kelvin_threshold,
    min_area_px,
    paper_threshold,
    static_blobs,
    tie_kernel,
)
from thermscout.detect.working import KELVIN_GAIN, motion_image
from thermscout.types import Frame, Units


def _textured(seed: int = 1, shape=(256, 320)) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = cv2.GaussianBlur(rng.normal(0, 1, shape).astype(np.float32), (0, 0), 2) * 150 + 100
    return img.astype(np.float32)


def test_paper_threshold_follows_eq_1_to_5():
    img = np.full((100, 120), 50.0, np.float32)
    img[40:60, 50:60] = 150.0  # warm person (3× the mean: not incandescent)
    img[5:8, 5:8] = 255.0  # incandescent: > 3·(5/4)·mean (eq. 2)
    img[0:3, 100:103] = 0.0
    mask, contrast, hot = paper_threshold(img * 0.3)  # a dark frame: normalisation rescales it
    assert hot[5:8, 5:8].all() and hot.sum() == 9
    assert (mask[40:60, 50:60] == 255).all()
    assert mask[5:8, 5:8].max() == 0  # replaced by the mean, eq. (3)
    assert (mask > 0).sum() == 200
    assert contrast[50, 55] > 1.0 > contrast[20, 20]


def test_kelvin_threshold_finds_warm_and_ignores_hot_spots(make_scene):
    frames, boxes = make_scene(1, pipe=False)
    t = frames[0].data.copy()
    t[10:16, 10:16] = 400.0  # a lamp, far above skin temperature
    mask, _, hot = kelvin_threshold(t)
    assert hot[10:16, 10:16].all()
    x, y, w, h = boxes[0]
    inside = mask[y:y + h, x:x + w] > 0
    assert inside.mean() > 0.7
    outside = mask.copy()
    outside[y:y + h, x:x + w] = 0
    outside[4:22, 4:22] = 0
    assert (outside > 0).sum() < 20


def test_hot_spot_halo_is_not_a_blob(make_scene):
    frames, _ = make_scene(1, pipe=False, person_v_px=None)
    t = frames[0].data.copy()
    yy, xx = np.mgrid[0:256, 0:320]
    r = np.hypot(xx - 200, yy - 60)
    t += (400.0 - 293.0) * np.exp(-(r / 6.0) ** 2)  # a lamp blurred by the optics
    mask, contrast, hot = kelvin_threshold(t)
    assert (mask[40:80, 180:220] > 0).any()  # the glow passes the threshold ...
    st = static_blobs(mask, contrast, hot, min_area=min_area_px(t.shape), ties=tie_kernel(t.shape))
    assert not st.keep.any()  # ... but is recognised as the lamp's halo


def test_hot_prefilter_never_drops_a_box_the_distances_reach():
    # hot_within (one integral image of a mask holding the hot pixels) may pass boxes no hot pixel
    # reaches, never the reverse: hot_distance finds nothing in a box it turns away.
    rng = np.random.default_rng(5)
    for _ in range(200):
        hot = np.zeros((60, 80), bool)
        for _ in range(int(rng.integers(0, 3))):
            y, x = int(rng.integers(0, 60)), int(rng.integers(0, 80))
            hot[y:y + 3, x:x + 4] = True
        near = cv2.dilate(hot.view(np.uint8), np.ones((7, 7), np.uint8))
        boxes = np.array([[rng.integers(0, 70), rng.integers(0, 50), rng.integers(1, 12), rng.integers(1, 12), 1]
                          for _ in range(10)])
        reach = int(rng.integers(1, 8))
        passed = hot_within(cv2.integral(near), boxes, reach)
        exact = np.array([hot_distance(hot, tuple(int(v) for v in b[:4]), reach) is not None for b in boxes])
        assert not (exact & ~passed).any()
        assert np.array_equal(hot_within(cv2.integral(hot.view(np.uint8)), boxes, reach), exact)


def test_ties_join_a_split_head():
    mask = np.zeros((256, 320), np.uint8)
    mask[100:110, 50:60] = 255  # head
    mask[112:160, 45:65] = 255  # body, 2 px gap (a cold collar)
    contrast = np.ones(mask.shape, np.float32) * 2
    hot = np.zeros(mask.shape, bool)
    with_ties = static_blobs(mask.copy(), contrast, hot, min_area=10, ties=tie_kernel(mask.shape))
    without = static_blobs(mask.copy(), contrast, hot, min_area=10, ties=None)
    assert with_ties.keep.sum() == 1 and without.keep.sum() == 2


def test_subtraction_keeps_the_new_position_not_the_ghost():
    prev = np.full((100, 100), 50.0, np.float32)
    cur = prev.copy()
    prev[40:60, 20:30] = 150.0  # person was here
    cur[40:60, 60:70] = 150.0  # and is here now
    m = moving_mask(prev, cur)
    assert (m[40:60, 60:70] == 255).all()
    assert m[40:60, 20:30].max() == 0
    assert (m > 0).sum() == 200


def test_ties_in_the_moving_pixels_box_are_the_full_frames():
    rng = np.random.default_rng(3)
    for _ in range(300):
        h, w = (int(v) for v in rng.integers(8, 60, 2))
        m = np.where(rng.random((h, w)) < 0.03, 255, 0).astype(np.uint8)
        y, x = int(rng.integers(0, h)), int(rng.integers(0, w))
        m[y:y + 6, x:x + 3] = 255  # a blob, often at the frame's edge
        ker = cv2.getStructuringElement(cv2.MORPH_RECT, (1, int(rng.choice([3, 5, 7]))))
        assert np.array_equal(close_in_box(m, ker, cv2.boundingRect(m)), cv2.morphologyEx(m, cv2.MORPH_CLOSE, ker))


def test_subtraction_ignores_flat_field_step_and_sub_pixel_shake():
    img = _textured()
    shaken = compensate(img, 0.3, -0.2) + np.float32(30.0)  # shake plus an FFC offset step
    assert np.abs(shaken - img).max() > 20  # the plain difference would fire
    assert moving_mask(img, shaken).sum() == 0


def test_a_dark_agc_frame_whose_mean_falls_shows_no_motion_on_a_still_radiator():
    # A lamp in view keeps an 8-bit frame dark (mean ~16).  A walker leaves the view and a far
    # one comes in: the mean falls by 2 %, and eq. (1) stretches the whole frame by that much
    # more.  Stretched 8 times, a radiator at 170 levels would grow warmer by 27, past θ;
    # stretched at most MAX_AGC_GAIN times it does not.  The far walker's pixels move.
    rng = np.random.default_rng(4)
    prev = np.clip(rng.normal(12.0, 1.0, (256, 320)), 0, 255).astype(np.uint8)
    prev[60:90, 150:230] = 170
    cur = prev.copy()
    prev[120:165, 0:15] = 60  # a walker, leaving
    cur[170:190, 280:286] = 60  # a far one, coming in
    frames = [Frame(a, 0.0, Units.AGC, i) for i, a in enumerate((prev, cur))]
    p, c = (motion_image(f, f.data.astype(np.float32)) for f in frames)
    assert prev.mean() / cur.mean() > 1.02
    m = moving_mask(p, c)
    assert m[60:90, 150:230].max() == 0
    assert (m[170:190, 280:286] > 0).mean() > 0.9


def test_lucas_kanade_recovers_a_known_shift():
    rng = np.random.default_rng(3)
    img = _textured()
    moved = compensate(img, 0.6, -0.4) + rng.normal(0, 0.5, img.shape).astype(np.float32)
    u, v = lucas_kanade(img, moved)
    inner = (slice(20, -20), slice(20, -20))
    assert np.median(u[inner]) == pytest.approx(0.6, abs=0.05)
    assert np.median(v[inner]) == pytest.approx(-0.4, abs=0.05)


def test_warm_blob_moving_by_known_flow(make_scene):
    frames, boxes = make_scene(2, person_v_px=(2.0, 1.0), pipe=False)
    a, b = (f.data * np.float32(KELVIN_GAIN) for f in frames)
    u, v = lucas_kanade(a, b)
    mom, _ = moments_image(u, v)
    x, y, w, h = boxes[1]
    body = np.zeros(a.shape, bool)
    body[y:y + h, x:x + w] = True
    edge = body & (mom > 10)
    # LK sees the blob's motion at its edges, in the direction it moved (2, 1)
    assert edge.sum() > 20
    ang = np.degrees(np.arctan2(np.median(v[edge]), np.median(u[edge])))
    assert 0 < ang < 60
    refined = refined_moments(mom)
    x0, y0, w0, h0 = boxes[0]
    both = body.copy()
    both[y0:y0 + h0, x0:x0 + w0] = True
    near = cv2.dilate(both.view(np.uint8), np.ones((9, 9), np.uint8)) > 0  # the LK window's reach
    assert refined[body].any() and not refined[~near].any()


def test_shift_estimator_ignores_the_person(make_scene):
    frames, _ = make_scene(2, pan_px=(2.5, -1.0), person_v_px=(6.0, 0.0), pipe=False)
    est = ShiftEstimator()
    # the warm candidates are painted over, as the detector does
    a = est.prepare(frames[0].data, kelvin_threshold(frames[0].data)[0])
    b = est.prepare(frames[1].data, kelvin_threshold(frames[1].data)[0])
    dx, dy, _ = est.shift(a, b)
    assert (dx, dy) == (pytest.approx(2.5, abs=0.1), pytest.approx(-1.0, abs=0.1))


def test_shift_tracking_follows_pans_stops_and_jumps():
    rng = np.random.default_rng(3)
    big = cv2.GaussianBlur(rng.normal(0, 1, (400, 520)).astype(np.float32), (0, 0), 3) * 40 + 100
    steps = [(1.5, 0.0)] * 12 + [(7.0, -4.0)] + [(0.0, 0.0)] * 12 + [(-2.0, 1.0)] * 12
    est = ShiftEstimator()
    pos = np.zeros(2)
    prev = None
    for k, step in enumerate([(0.0, 0.0), *steps]):
        pos += step
        img = compensate(big, *pos)[60:316, 80:400] + rng.normal(0, 0.3, (256, 320)).astype(np.float32)
        cur = est.prepare(img, None)
        if prev is not None:
            dx, dy, _ = est.shift(prev, cur)
            assert (dx, dy) == (pytest.approx(step[0], abs=0.15), pytest.approx(step[1], abs=0.15)), k
        prev = cur
    # tracked between searches: one search per SEARCH_EVERY frames, plus the jump and the turns
    assert est.searches <= len(steps) // est.search_every + 6


def test_mode_switch_hysteresis():
    sw = ModeSwitch()
    assert [sw.update(s) for s in (0.0, 0.8, 0.1, 0.8, 0.8)] == ["still"] * 4 + ["moving"]
    assert [sw.update(s) for s in (0.3, 0.1, 0.1, 0.1, 0.1)] == ["moving"] * 4 + ["moving"]
    assert sw.update(0.1) == "still"
    assert sw.update(0.0, moving=True) == "moving"  # odometry wins


def test_lk_in_a_box_is_the_full_frames_flow_inside_it():
    """The detector computes the flow only in its candidates' box, widened by the LK reach: the
    flow there is the full frame's."""
    from thermscout.detect.flow import LK_WINDOW, lk_ridge

    prev = _textured(5, (128, 160))
    cur = compensate(prev, 0.8, -0.4)
    ridge = lk_ridge(cur)
    u, v = lucas_kanade(prev, cur, ridge=ridge)
    y0, y1, x0, x1 = 30, 90, 40, 120
    m = LK_WINDOW // 2 + 2
    ub, vb = lucas_kanade(prev[y0 - m:y1 + m, x0 - m:x1 + m], cur[y0 - m:y1 + m, x0 - m:x1 + m], ridge=ridge)
    np.testing.assert_allclose(ub[m:-m, m:-m], u[y0:y1, x0:x1], atol=1e-4)
    np.testing.assert_allclose(vb[m:-m, m:-m], v[y0:y1, x0:x1], atol=1e-4)
