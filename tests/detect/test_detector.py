"""The Detector end to end on crafted scenes, in every unit, and its error branches."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.boxes import iou as _iou
from thermscout.detect import DetectError, Detector, KOfN
from thermscout.detect.static import kelvin_masks, masks_with_background
from thermscout.errors import ConfigError, FrameError
from thermscout.radiometry import kelvin_to_counts, to_display8
from thermscout.synth import generate
from thermscout.types import Detections, Frame, PlanckCalib, Units


def _run(det: Detector, frames):
    out = []
    for f in frames:
        out.append((det.update(f), det.motion_frac.copy(), det.mode_now, det.camera_shift))
    return out


def _as_counts(frames):
    calib = PlanckCalib()
    return [Frame(kelvin_to_counts(f.data, calib), f.t_s, Units.COUNTS, f.index, calib) for f in frames]


@pytest.mark.parametrize("units", ["kelvin", "counts", "agc"])
@pytest.mark.parametrize("mode", ["still", "auto", "single"])
def test_walking_person_found_in_every_unit(make_scene, to_agc, iou, units, mode):
    frames, boxes = make_scene(12, pipe=False)
    frames = {"kelvin": frames, "counts": _as_counts(frames), "agc": to_agc(frames)}[units]
    det = Detector(mode=mode)
    for (dets, motion, _, _), box in list(zip(_run(det, frames), boxes))[2:]:
        assert len(dets) == 1, dets.boxes_xywh
        assert iou(dets.boxes_xywh[0], box) > 0.7
        assert 0.5 <= dets.scores[0] <= 1.0
        assert dets.masks[0].shape == (int(dets.boxes_xywh[0][3]), int(dets.boxes_xywh[0][2]))
        if mode != "single":
            assert motion[0] > 0.05  # differencing saw it move


def test_still_warm_pipe_is_not_a_moving_object(make_scene):
    frames, boxes = make_scene(12)
    det = Detector(mode="still", min_score=0.0)
    dets, motion, _, _ = _run(det, frames)[-1]
    x, y, w, h = boxes[-1]
    person = np.array([abs(b[0] - x) < 5 and abs(b[1] - y) < 5 for b in dets.boxes_xywh])
    pipe = np.array([b[2] > 100 for b in dets.boxes_xywh])
    assert person.sum() == 1 and pipe.sum() == 1
    assert motion[pipe][0] == 0.0 and motion[person][0] > 0.05
    assert dets.scores[person][0] > dets.scores[pipe][0]  # motion raises the person's score


def test_camera_pan_alone_yields_no_motion(make_scene):
    frames, _ = make_scene(12, pan_px=(3.0, 1.0), person_v_px=None)
    for mode in ("moving", "auto"):
        det = Detector(mode=mode, min_score=0.0)
        runs = _run(det, frames)
        for dets, motion, mode_now, shift in runs[3:]:
            assert mode_now == "moving"
            assert shift == (pytest.approx(3.0, abs=0.15), pytest.approx(1.0, abs=0.15))
            assert (motion == 0).all()  # the pipe is found, but as a still object
            assert len(dets) == 1 and dets.boxes_xywh[0][2] > 100


def test_moving_camera_flow_sees_the_walking_person(make_scene, iou):
    # 4 px/frame relative to the panning scene: above μ_h = 25 (2.5 px)
    frames, boxes = make_scene(12, pan_px=(3.0, 1.0), person_v_px=(7.0, 1.0), pipe=False)
    det = Detector(mode="moving")
    for (dets, motion, _, _), box in list(zip(_run(det, frames), boxes))[2:]:
        assert len(dets) == 1 and iou(dets.boxes_xywh[0], box) > 0.7
        assert motion[0] > 0.02


def test_motionless_victim_is_kept_unless_paper_fusion(make_scene):
    # the victim lies still in the world, so it moves with the panning scene
    frames, boxes = make_scene(10, pan_px=(2.0, 0.0), person_v_px=(2.0, 0.0), pipe=False)
    soft = _run(Detector(mode="moving"), frames)[-1][0]
    paper = _run(Detector(mode="moving", paper_fusion=True), frames)[-1][0]
    assert len(soft) == 1 and soft.scores[0] >= 0.5  # found on heat alone
    assert len(paper) == 0  # eq. (7) AND drops a person who does not move


def test_auto_mode_follows_the_camera(make_scene):
    still, _ = make_scene(8, person_v_px=None)
    moving, _ = make_scene(8, pan_px=(2.0, 0.0), person_v_px=None, seed=1)
    det = Detector(mode="auto")
    modes = [r[2] for r in _run(det, still)]
    assert set(modes) == {"still"}
    det.reset()
    assert [r[2] for r in _run(det, moving)][-1] == "moving"
    det.update(moving[-1], moving=False)  # odometry says stopped
    assert det.mode_now == "still"


def test_a_frozen_camera_brings_no_new_evidence(make_scene):
    """Frames a camera repeats exactly (its shutter closed for a flat-field correction) return
    the last answer and do not count towards the 3 frames that confirm a detection."""
    frames, _ = make_scene(6, pipe=False)
    seq = [frames[0], frames[0], frames[0], frames[1], frames[2], frames[3]]
    det = Detector(mode="still")
    out = []
    for f in seq:
        d = det.update(f)
        out.append((d.scores.max() if len(d) else 0.0, det.frozen))
    assert [fz for _, fz in out] == [False, True, True, False, False, False]
    assert all(s <= 0.49 for s, _ in out[:4]) and out[4][0] >= 0.5


def test_people_confirmed_before_a_freeze_stay_confirmed_after_it(make_scene):
    """A walker confirmed before the camera froze for 0.4 s, seen 26 px on when it resumes, is
    the same confirmed detection (not capped again for two frames)."""
    frames, _ = make_scene(24, pipe=False)  # walking 2 px a frame
    seq = frames[:10] + [frames[9]] * 12 + frames[22:]
    det = Detector(mode="still")
    scores = [(max(det.update(f).scores, default=0.0), det.frozen) for f in seq]
    assert scores[9][0] >= 0.5 and all(fz for _, fz in scores[10:22])
    assert scores[22][0] >= 0.5 and not scores[22][1]


def test_verifier_is_applied_last(make_scene):
    frames, _ = make_scene(3, pipe=False)
    seen = []

    def reject_all(frame: Frame, dets: Detections) -> Detections:
        seen.append(len(dets))
        return dets[np.zeros(len(dets), bool)]

    det = Detector(mode="single", verifier=reject_all)
    assert all(len(det.update(f)) == 0 for f in frames)
    assert seen == [1, 1, 1]


def test_motion_evidence_follows_what_the_verifier_keeps(make_scene):
    """A verifier that drops the walker leaves the standing person with its own motion share
    (none), not the walker's."""
    frames, _ = make_scene(8, pipe=False)  # a walker from x = 80
    yy, xx = np.mgrid[0:256, 0:320]
    for f in frames:  # and a person standing at x = 230
        f.data[((xx - 230) / 10.0) ** 2 + ((yy - 120) / 32.0) ** 2 < 1.0] = 306.0

    def drop_left(frame: Frame, dets: Detections) -> Detections:
        return dets[dets.boxes_xywh[:, 0] > 160]

    plain, kept = _run(Detector(mode="still"), frames)[-1], _run(Detector(mode="still", verifier=drop_left), frames)[-1]
    walker = plain[0].boxes_xywh[:, 0] < 160
    assert walker.sum() == 1 and plain[1][walker][0] > 0.2 and len(plain[0]) == 2
    assert len(kept[0]) == 1 and kept[0].boxes_xywh[0, 0] > 160
    assert np.array_equal(kept[1], plain[1][~walker]) and (kept[0].ids == -1).all()


def test_a_verifier_must_pass_ids_through(make_scene):
    frames, _ = make_scene(3, pipe=False)

    def renumber(frame: Frame, dets: Detections) -> Detections:
        return Detections(dets.boxes_xywh, dets.scores, np.full(len(dets), 7), dets.masks)

    with pytest.raises(ConfigError, match="pass each detection's id"):
        Detector(mode="single", verifier=renumber).update(frames[0])


def test_box_margin_grows_every_box_in_the_frame(make_scene):
    """The same blobs, each box grown by the margin on every side and cut at the frame's edge;
    masks padded to their new boxes."""
    frames, _ = make_scene(1, person_xy=(2.0, 120.0), person_v_px=(0.0, 0.0))  # at the left edge
    plain = Detector(mode="single", min_score=0.0).update(frames[0])
    wide = Detector(mode="single", min_score=0.0, box_margin=3).update(frames[0])
    assert len(plain) >= 1 and len(wide) == len(plain)
    b, w = plain.boxes_xywh, wide.boxes_xywh
    x0, y0 = np.maximum(b[:, 0] - 3, 0), np.maximum(b[:, 1] - 3, 0)
    x1, y1 = np.minimum(b[:, 0] + b[:, 2] + 3, 320), np.minimum(b[:, 1] + b[:, 3] + 3, 256)
    assert np.array_equal(w, np.stack([x0, y0, x1 - x0, y1 - y0], 1))
    assert (b[:, 0] < 3).any()  # one box was cut by the edge
    for m, mw, bb, ww in zip(plain.masks, wide.masks, b, w):
        assert mw.shape == (int(ww[3]), int(ww[2])) and mw.sum() == m.sum()
        dx, dy = int(bb[0] - ww[0]), int(bb[1] - ww[1])
        assert np.array_equal(mw[dy:dy + m.shape[0], dx:dx + m.shape[1]], m)
    assert np.array_equal(wide.scores, plain.scores)


def test_wrong_dtype_is_a_clear_error():
    with pytest.raises(DetectError, match="must be uint8 .AGC. or float32"):
        Detector().update(np.zeros((64, 64), np.int32))


def test_nan_is_a_clear_error(make_scene):
    frames, _ = make_scene(1)
    data = frames[0].data
    data[10, 10] = np.nan  # written after the Frame checked it
    with pytest.raises(FrameError, match="NaN"):
        Detector().update(frames[0])


def test_counts_without_calib_is_a_clear_error():
    with pytest.raises(DetectError, match="needs Planck constants"):
        Detector().update(Frame(np.full((64, 64), 7000, np.uint16), 0.0, Units.COUNTS))


def test_changing_frame_size_is_a_clear_error(make_scene):
    a, _ = make_scene(1)
    b, _ = make_scene(1, size=(160, 128))
    det = Detector(mode="still")
    det.update(a[0])
    with pytest.raises(DetectError, match="stream started at 320x256"):
        det.update(b[0])
    single = Detector(mode="single")  # unrelated images may differ in size
    single.update(a[0])
    single.update(b[0])


def test_changing_units_is_a_clear_error(make_scene, to_agc):
    a, _ = make_scene(1)
    det = Detector()
    det.update(a[0])
    with pytest.raises(DetectError, match="stream started in kelvin"):
        det.update(to_agc(a)[0])


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"mode": "sideways"}, "mode must be one of"),
        ({"fps": 0.0}, "fps must be positive"),
        ({"min_score": 2.0}, "min_score must be in"),
        ({"flow_scale": 0.0}, "flow_scale must be in"),
        ({"background_frac": 3.0}, "background_frac must be in"),
        ({"verifier": 5}, "verifier must be callable"),
        ({"box_margin": -1}, "box_margin must be an integer"),
        ({"box_margin": 1.5}, "box_margin must be an integer"),
        ({"side_view": "yes"}, "side_view must be"),
    ],
)
def test_bad_options_are_config_errors(kwargs, match):
    with pytest.raises(ConfigError, match=match):
        Detector(**kwargs)


def test_verifier_must_return_detections(make_scene):
    frames, _ = make_scene(1)
    with pytest.raises(ConfigError, match="verifier returned list"):
        Detector(verifier=lambda f, d: []).update(frames[0])


def test_k_of_n_alarm():
    alarm = KOfN(3, 5)
    hits = [1, 0, 1, 0, 0, 1, 1, 0, 1, 0, 0, 0]
    assert [alarm.update(bool(h)) for h in hits] == [
        False, False, False, False, False, False, True, False, True, True, False, False
    ]
    alarm.reset()
    assert alarm.hits == 0 and not alarm.update(True)
    with pytest.raises(ConfigError, match="1 <= k <= n"):
        KOfN(4, 3)


def test_low_min_score_only_adds_candidates(make_scene):
    frames, _ = make_scene(10)
    full = _run(Detector(mode="still", min_score=0.0), frames)
    operating = _run(Detector(mode="still"), frames)
    for (a, *_), (b, *_) in zip(full, operating):
        keep = a.scores >= 0.5
        assert np.array_equal(a.boxes_xywh[keep], b.boxes_xywh)
        assert np.allclose(a.scores[keep], b.scores)


def test_pipes_and_radiators_are_not_people_but_a_person_cut_by_the_frame_is():
    rng = np.random.default_rng(3)
    img = np.full((256, 320), 293.0, np.float32)
    yy, xx = np.mgrid[0:256, 0:320]
    cv2.line(img, (20, 30), (300, 52), 316.0, 3)               # a sloped pipe under 45 °C
    img[100:118, 200:240] = 312.0                              # a radiator whose top fins
    img[100:101, 200:240:8] = 330.0                            # are incandescent
    img[((xx - 100) / 10.0) ** 2 + ((yy - 150) / 32.0) ** 2 < 1.0] = 305.0  # a person
    img[160:220, 0:4] = 305.0                                  # a person cut by the frame
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single", min_score=0.0).update(Frame(img, 0.0, Units.KELVIN, 0))
    by_place = {}
    for (x, y, w, h), s in zip(dets.boxes_xywh, dets.scores):
        key = ("pipe" if w > 200 else "radiator" if 190 < x < 210 and w > 30 else
               "person" if 85 < x < 95 else "edge" if x == 0 and h > 50 else None)
        if key:
            by_place[key] = max(s, by_place.get(key, 0.0))
    assert set(by_place) == {"pipe", "radiator", "person", "edge"}, dets.boxes_xywh
    assert by_place["pipe"] < 0.5 and by_place["radiator"] < 0.5
    assert by_place["person"] >= 0.5 and by_place["edge"] >= 0.5


def test_a_pipe_with_a_lamp_hanging_from_it_is_not_a_person():
    # the lamp's glow and stem make the pipe's blob compact; beyond the glow's reach it is a pipe
    rng = np.random.default_rng(2)
    img = np.full((256, 320), 293.0, np.float32)
    yy, xx = np.mgrid[0:256, 0:320]
    r = np.hypot(xx - 100, yy - 14)
    glow = (abs(xx - 100) <= 17) & (abs(yy - 14) <= 14)
    img[glow] = np.maximum(293.0, 312.0 - 0.8 * r[glow])    # the lamp's glow
    img[r < 4] = 450.0                                       # the lamp
    img[28:40, 99:102] = 305.0                               # its stem
    img[40:47, 0:250] = 316.0                                # the pipe (under 45 °C)
    img[((xx - 200) / 10.0) ** 2 + ((yy - 150) / 32.0) ** 2 < 1.0] = 305.0  # a person
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single", min_score=0.0).update(Frame(img, 0.0, Units.KELVIN, 0))
    pipe = [s for b, s in zip(dets.boxes_xywh, dets.scores) if b[2] > 200]
    person = [s for b, s in zip(dets.boxes_xywh, dets.scores) if 185 < b[0] < 200]
    assert len(pipe) == 1 and pipe[0] < 0.5
    assert len(person) == 1 and person[0] >= 0.5


@pytest.mark.parametrize("units", ["kelvin", "agc"])
def test_still_background_measured_again_after_a_step(make_scene, to_agc, iou, units):
    # A still camera's background is reused between frames; a flat-field step of the whole image
    # (+1.5 K, over the 1 K threshold) must not turn the frame into one blob.
    frames, boxes = make_scene(12, pipe=False)
    if units == "agc":
        frames = to_agc(frames)
    step = np.float32(1.5) if units == "kelvin" else np.uint8(12)
    stepped = [Frame(f.data + step, f.t_s, f.units, f.index) if f.index >= 6 else f for f in frames]
    det = Detector(mode="still")
    for (dets, _, _, _), box, f in list(zip(_run(det, stepped), boxes, stepped))[2:]:
        assert len(dets) == 1, (f.index, dets.boxes_xywh)
        assert iou(dets.boxes_xywh[0], box) > 0.7


def test_reused_background_gives_the_measured_masks(make_scene):
    frames, _ = make_scene(3, pipe=True)
    *_, bg = masks_with_background(frames[0].data, None)
    mask, soft, contrast, hot, again = masks_with_background(frames[1].data, bg)
    assert again is bg  # the same scene: reused
    fresh = kelvin_masks(frames[1].data)
    assert np.mean(mask != fresh[0]) < 1e-3 and np.mean(soft != fresh[1]) < 1e-3
    assert np.array_equal(hot, fresh[3])
    warmer = frames[1].data + np.float32(1.5)
    out = masks_with_background(warmer, bg)
    assert out[4] is not bg
    assert all(np.array_equal(a, b) for a, b in zip(out[:4], kelvin_masks(warmer)))


@pytest.mark.parametrize("pan", [(3.0, 1.0), (0.0, 0.0)])
def test_a_detection_needs_three_frames_to_confirm(make_scene, pan):
    # A warm spot that flickers for two frames (the camera panning or still) is not a person; one
    # that stays is, from its third frame.
    frames, _ = make_scene(12, pan_px=pan, person_v_px=None, pipe=False)
    yy, xx = np.mgrid[0:256, 0:320]
    spot = ((xx - 200) / 10.0) ** 2 + ((yy - 120) / 30.0) ** 2 < 1.0
    for f in frames[5:7]:
        f.data[spot] = 307.0
    for f in frames[8:]:
        f.data[((xx - 100) / 10.0) ** 2 + ((yy - 120) / 30.0) ** 2 < 1.0] = 307.0
    seen = {}
    for k in (1, 3):
        det = Detector(mode="moving" if pan[0] else "still", confirm_frames=k)
        seen[k] = [len(dets) for dets, *_ in _run(det, frames)]
    assert seen[1][5:7] == [1, 1] and seen[3][5:7] == [0, 0]
    assert seen[1][8:] == [1, 1, 1, 1] and seen[3][8:] == [0, 0, 1, 1]
    assert seen[1][:5] == seen[3][:5] == [0] * 5 and seen[1][7] == seen[3][7] == 0


def test_background_measured_again_when_the_view_moves():
    # A pan over a textured scene keeps the frame's mean but moves its local background: the
    # background measured before the pan must not be reused (it made the moved texture people).
    h, w = 192, 256
    rng = np.random.default_rng(0)
    base = np.repeat((297.0 + 4.0 * np.sin(2 * np.pi * np.arange(w) / 128.0))[None, :], h, axis=0)

    def frame(shift: int, i: int) -> Frame:
        data = np.roll(base, shift, axis=1) + rng.normal(0, 0.05, (h, w))
        return Frame(data.astype(np.float32), i / 9.0, Units.KELVIN, i)

    det = Detector(mode="auto", fps=9.0, confirm_frames=1)
    assert all(len(det.update(frame(0, i))) == 0 for i in range(4))
    assert len(det.update(frame(32, 4))) == 0


def test_a_person_touching_a_radiator_is_found_apart_from_it(iou):
    # a panel radiator at 38-42 °C (under MAX_PERSON_K, so not removed as incandescent), a
    # person walking along its side and on in front of it: one blob unless the radiator seeds
    # apart, and the radiator lifted by the motion at its edge unless too warm for a person
    rng = np.random.default_rng(5)
    h, w = 256, 320
    yy, xx = np.mgrid[0:h, 0:w]
    det = Detector(mode="still", min_score=0.0)
    found = radiator = 0
    for t in range(20):
        img = np.full((h, w), 293.0, np.float32)
        img[100:122, 200:250] = np.linspace(315.0, 311.5, 22, dtype=np.float32)[:, None]
        cx = 192.0 + 0.5 * t  # from its side to in front of its corner
        body = ((xx - cx) / 7.0) ** 2 + ((yy - 125) / 25.0) ** 2 < 1.0
        img[body] = 303.0
        img = cv2.GaussianBlur(img, (0, 0), 0.8) + rng.normal(0, 0.05, img.shape).astype(np.float32)
        dets = det.update(Frame(img, t / 30.0, Units.KELVIN, t))
        ys, xs = np.nonzero(body)
        truth = (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1)
        live = dets.scores >= 0.5
        found += any(iou(b, truth) >= 0.5 for b in dets.boxes_xywh[live])
        radiator += any(b[0] >= 196 and b[2] > 30 for b in dets.boxes_xywh[live])
    assert found >= 17 and radiator == 0, (found, radiator)


def test_operating_point_does_not_depend_on_min_score():
    # what is reported at score >= 0.5 is the same whether the weaker candidates are kept
    # (for a ROC sweep) or dropped: nothing below 0.5 may steer the detector's memory
    scene = generate("surveillance-still", seed=3, frames=240, size=(320, 256), units="kelvin")
    full, operating = Detector(min_score=0.0), Detector(min_score=0.5)
    differ = 0
    for arr in scene.arrays():
        a, b = full.update(arr), operating.update(arr)
        keep = a.scores >= 0.5
        differ += not (np.array_equal(a.boxes_xywh[keep], b.boxes_xywh) and np.allclose(a.scores[keep], b.scores))
    assert differ == 0


def test_a_moving_object_too_warm_for_skin_is_not_a_person():
    # 40 °C: no living skin shows that warm; its motion must not lift it as it lifts a person
    rng = np.random.default_rng(6)
    yy, xx = np.mgrid[0:256, 0:320]
    scores = {}
    for temp in (305.0, 313.0):
        det = Detector(mode="still", min_score=0.0)
        for t in range(12):
            img = np.full((256, 320), 293.0, np.float32) + rng.normal(0, 0.05, (256, 320)).astype(np.float32)
            img[((xx - 80 - 2 * t) / 10.0) ** 2 + ((yy - 120) / 32.0) ** 2 < 1.0] = temp
            dets = det.update(Frame(img, t / 30.0, Units.KELVIN, t))
        scores[temp] = dets.scores.max()
    assert scores[305.0] >= 0.9 and scores[313.0] < 0.5, scores


def test_a_lamps_glow_in_a_warm_room_is_not_people():
    # 34 °C air: the glow passes 38 °C over a ring round the bulb; seeded apart from that ring,
    # the glow's outer part still fades away from it and is glow, not a person
    rng = np.random.default_rng(7)
    yy, xx = np.mgrid[0:256, 0:320]
    img = np.full((256, 320), 307.0, np.float32)
    d = np.hypot(xx - 200, yy - 60)
    img += 0.08 * (450.0 - 307.0) * np.exp(-0.5 * (d / 10.0) ** 2).astype(np.float32)
    img[d < 4.5] = 450.0
    img[((xx - 80) / 10.0) ** 2 + ((yy - 150) / 32.0) ** 2 < 1.0] = 309.0  # a person, skin-warm
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    assert [tuple(b) for b in dets.boxes_xywh if b[0] < 150] and not [b for b in dets.boxes_xywh if b[0] >= 150], dets.boxes_xywh


def test_legs_crossing_a_hot_engine_stay_with_the_body():
    """A person standing in front of a car's hot engine, the legs crossing it: the legs lie in a
    gap of the hot object, within the glow band on both sides, and must not be dropped with the
    band, or the person is cut into a torso above the engine and feet below it."""
    rng = np.random.default_rng(5)
    yy, xx = np.mgrid[0:256, 0:320]
    img = np.full((256, 320), 278.0, np.float32)  # a cold night
    img[120:150, 80:260] = 335.0  # the engine, 62 °C
    img[((xx - 160) / 4.5) ** 2 + ((yy - 90) / 5.5) ** 2 < 1] = 305.0  # head
    img[((xx - 160) / 5.5) ** 2 + ((yy - 108) / 15.0) ** 2 < 1] = 292.0  # clothed torso
    img[120:162, 156:164] = 292.0  # legs, in front of the engine down to row 150
    img = cv2.GaussianBlur(img, (0, 0), 0.8) + rng.normal(0, 0.05, img.shape).astype(np.float32)
    truth = (155, 85, 11, 77)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    best = max((_iou(tuple(b), truth) for b in dets.boxes_xywh), default=0.0)
    assert best >= 0.8, dets.boxes_xywh


def _striding_across_an_engine() -> tuple[np.ndarray, tuple[int, int, int, int]]:
    """A walker's two legs, 4 px each and apart in mid-stride, crossing a 70 °C engine on a cold
    night (kelvin frame, the walker's box)."""
    rng = np.random.default_rng(6)
    yy, xx = np.mgrid[0:256, 0:320]
    img = np.full((256, 320), 281.0, np.float32)
    img[130:160, 60:260] = 343.0  # the engine
    img[((xx - 160) / 4.0) ** 2 + ((yy - 100) / 5.0) ** 2 < 1] = 305.0  # head
    img[((xx - 160) / 6.0) ** 2 + ((yy - 120) / 15.0) ** 2 < 1] = 296.0  # clothed torso
    for x0, x1 in ((152, 156), (164, 168)):
        img[128:166, x0:x1] = 296.0  # the legs, across the engine and below it
    img[128:134, 154:166] = 296.0  # the hips
    img = cv2.GaussianBlur(img, (0, 0), 0.8) + rng.normal(0, 0.05, img.shape).astype(np.float32)
    return img, (152, 95, 16, 71)


@pytest.mark.parametrize("units", [Units.KELVIN, Units.AGC])
def test_thin_legs_striding_across_a_hot_engine_stay_with_the_body(units: Units) -> None:
    """Every leg pixel lies within the glow band of the engine and, in kelvin, within the skin
    band of its blurred too-warm edges on both sides.  Body pixels in a gap of the hot object are
    neither dropped as that band nor cut off as the skin band, or the person ends at the engine's
    top."""
    img, truth = _striding_across_an_engine()
    if units is Units.AGC:
        img = to_display8(Frame(img, 0.0, Units.KELVIN, 0), span_k=(278.0, 318.0))
    dets = Detector(mode="single").update(Frame(img, 0.0, units, 0))
    best = max((_iou(tuple(b), truth) for b in dets.boxes_xywh), default=0.0)
    assert best >= 0.8, dets.boxes_xywh


def test_a_head_in_front_of_a_hot_window_is_no_glow():
    """A small walker in clothing 3 K over the room, the head seen against a hot window (a gap
    in it): the whole body lies within the window's glow reach and is cool, but the head's pixels
    in front of the window are no glow fading from it.  Found, with the head."""
    rng = np.random.default_rng(7)
    yy, xx = np.mgrid[0:256, 0:320]
    img = np.full((256, 320), 293.0, np.float32)  # a room
    img[60:110, 120:240] = 345.0  # a sunlit window
    img[((xx - 180) / 4.0) ** 2 + ((yy - 101) / 5.0) ** 2 < 1] = 305.0  # head, in front of it
    img[104:110, 178:183] = 296.0  # neck
    img[((xx - 180) / 6.0) ** 2 + ((yy - 116) / 8.0) ** 2 < 1] = 296.0  # body, below the sill
    img[118:132, 175:178] = 296.0  # legs
    img[118:132, 182:185] = 296.0
    img = cv2.GaussianBlur(img, (0, 0), 0.8) + rng.normal(0, 0.05, img.shape).astype(np.float32)
    truth = (175, 96, 10, 36)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    best = max((_iou(tuple(b), truth) for b in dets.boxes_xywh), default=0.0)
    assert best >= 0.8, dets.boxes_xywh


def test_a_lamps_glow_on_a_roof_is_no_person_on_a_large_sensor():
    """At 640×512 the lamp's heated fitting warms the roof of the building under it over twice as
    many pixels as at 320×256 (the glow is an angle, not a pixel): the glow test's near zone
    grows with the image, so the warm roof is the lamp's glow at both sizes.  Every detection is
    someone in the truth."""
    scene = generate("crowd-night", seed=0, frames=16, size=(640, 512), units="kelvin")
    det = Detector(mode="still", fps=scene.fps)
    stray = []
    for f in scene.frames():
        out = det.update(f)
        if f.index < 10:
            continue
        truth = [q["box_xywh"] for q in f.meta["truth"]["people"]]
        stray += [tuple(b) for b, s in zip(out.boxes_xywh, out.scores)
                  if s >= 0.5 and max((_iou(tuple(b), tuple(t)) for t in truth), default=0.0) < 0.1]
    assert stray == [], stray


def test_the_contrast_floor_rises_on_coarse_sensors():
    """A smooth scene's threshold is the 1 K floor at 320×256 and above, and rises with the
    square root of the pixel size below 256 px (coarse pixels mix a texture's patches, so its
    measured spread understates them)."""
    rng = np.random.default_rng(2)
    for (h, w), want in (((256, 320), 1.0), ((512, 640), 1.0), ((120, 160), (256 / 120) ** 0.5)):
        img = (293.0 + rng.normal(0, 0.05, (h, w))).astype(np.float32)
        bg = masks_with_background(img, None)[4]
        assert bg.contrast_k == pytest.approx(want, rel=1e-6), (h, w)


def _stone_and_far_person():
    """A warm stone (9 x 8 px, a corner broken off, 6 K over the ground), a far person standing
    (5 x 16 px: head, body, two legs) and a person entering at the left edge (4 x 5 px of them in
    view): frames of a still camera."""
    rng = np.random.default_rng(4)
    img = np.full((256, 320), 280.0, np.float32)
    img[60:68, 200:209] += 6.0
    img[60:64, 200:204] -= 6.0
    img[100:103, 101:104] = 290.0  # head
    img[103:110, 100:105] = 290.0  # body
    img[110:116, 100:102] = 290.0  # legs
    img[110:116, 103:105] = 290.0
    img[150:155, 0:4] = 290.0
    return [Frame(img + rng.normal(0, 0.05, img.shape).astype(np.float32), t / 30.0, Units.KELVIN, t)
            for t in range(5)]


def _scores_at(dets, x0, y0):
    return [s for (x, y, w, h), s in zip(dets.boxes_xywh, dets.scores) if x <= x0 < x + w and y <= y0 < y + h]


@pytest.mark.parametrize(("mode", "side_view", "stone_counts"),
                         [("still", None, False), ("still", False, True), ("single", None, True)])
def test_a_compact_speck_is_no_person_seen_from_the_side(mode, side_view, stone_counts):
    det = Detector(mode=mode, min_score=0.0, side_view=side_view)
    for f in _stone_and_far_person():
        dets = det.update(f)
    (stone,) = _scores_at(dets, 204, 63)
    assert (stone >= 0.5) == stone_counts
    assert _scores_at(dets, 102, 108)[0] >= 0.5  # the far person, upright
    assert _scores_at(dets, 1, 152)[0] >= 0.5    # cut by the frame: maybe a person entering


def test_motion_does_not_lift_a_faint_patch():
    # A sun-warmed patch (3 K over a 12 C floor) sliding across the view of a still camera (a
    # shadow's edge moving, a panning camera's residue): motion evidence, but neither skin nor
    # clothing.  A clothed person walking beside it is lifted as before.
    rng = np.random.default_rng(8)
    yy, xx = np.mgrid[0:256, 0:320]
    det = Detector(mode="still", min_score=0.0)
    for t in range(8):
        img = np.full((256, 320), 285.0, np.float32)
        img[((xx - 200 - 2 * t) / 8.0) ** 2 + ((yy - 180) / 12.0) ** 2 < 1.0] += 3.0
        img[((xx - 80 - 2 * t) / 8.0) ** 2 + ((yy - 100) / 30.0) ** 2 < 1.0] = 295.0
        dets = det.update(Frame(img + rng.normal(0, 0.05, img.shape).astype(np.float32), t / 30.0, Units.KELVIN, t))
    assert det.mode_now == "still"
    (patch,) = _scores_at(dets, 214, 180)  # (upright: no animal's speed rule caps it)
    assert patch < 0.5
    assert _scores_at(dets, 94, 100)[0] >= 0.5


@pytest.mark.parametrize(("floor_k", "patch_k", "patch_counts"),
                         [(285.0, 2.0, False), (285.0, 3.5, False), (303.0, 2.0, True)])
def test_a_faint_warm_patch_is_no_person_unless_the_room_is_near_skin(floor_k, patch_k, patch_counts):
    # A sun-warmed patch 2 or 3.5 K over a 12 C floor (a sixth of the way to skin) holds neither
    # skin nor clothing; a clothed person (+10 K) does.  In a 30 C room people themselves show
    # only a few kelvin: the rule is off.
    rng = np.random.default_rng(6)
    img = np.full((256, 320), floor_k, np.float32)
    yy, xx = np.mgrid[0:256, 0:320]
    img[((xx - 220) / 9.0) ** 2 + ((yy - 180) / 6.5) ** 2 < 1.0] += patch_k
    img[((xx - 100) / 10.0) ** 2 + ((yy - 120) / 32.0) ** 2 < 1.0] = floor_k + 10.0 if floor_k < 300 else floor_k + 2.5
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single", min_score=0.0).update(Frame(img, 0.0, Units.KELVIN, 0))
    (patch,) = _scores_at(dets, 220, 180)
    assert (patch >= 0.5) == patch_counts
    assert _scores_at(dets, 100, 120)[0] >= 0.5


def test_motion_does_not_lift_a_large_filled_rectangle():
    # A screen warm as clothing, its picture changing from frame to frame (a bright bar sweeping
    # across it): motion evidence, but a filled box of many B_min is no person's outline.
    rng = np.random.default_rng(8)
    det = Detector(mode="still", fps=30.0, min_score=0.0)
    for t in range(20):
        img = np.full((256, 320), 293.0, np.float32)
        img[60:110, 150:250] = 303.0
        x = 150 + (7 * t) % 94
        img[60:110, x:x + 6] = 306.0
        dets = det.update(Frame(img + rng.normal(0, 0.05, img.shape).astype(np.float32), t / 30.0, Units.KELVIN, t))
    (screen,) = _scores_at(dets, 200, 85)
    assert det.motion_frac[0] > 0.0
    assert screen < 0.5
