"""Tracker: persistent ids through motion, occlusion and camera shift; k-of-n confirmation."""

import numpy as np
import pytest

from thermscout.detect.alarm import KOfN
from thermscout.errors import ConfigError
from thermscout.track import Tracker, iou_matrix
from thermscout.types import Detections

FPS = 30.0


def make_tracker(**kw):
    return Tracker(lambda: KOfN(k=3, n=5), **kw)


def dets(*boxes):
    return Detections.from_lists(list(boxes), [0.9] * len(boxes))


def test_iou_matrix_known_values():
    a = np.array([[0, 0, 10, 10], [100, 100, 5, 5]], float)
    b = np.array([[5, 0, 10, 10], [0, 0, 10, 10]], float)
    got = iou_matrix(a, b)
    assert got[0, 0] == pytest.approx(50 / 150)
    assert got[0, 1] == pytest.approx(1.0)
    assert got[1, 0] == 0.0 and got[1, 1] == 0.0


def test_two_walkers_keep_distinct_ids_and_confirm_on_third_hit():
    tr = make_tracker()
    ids_seen = []
    for i in range(60):
        t = i / FPS
        a = (20 + 1.5 * i, 40, 20, 50)  # walking right
        b = (260 - 1.0 * i, 120, 22, 48)  # walking left, other row
        upd = tr.update(dets(a, b), t_s=t)
        ids_seen.append(tuple(upd.detections.ids))
        if i < 2:
            assert list(upd.detections.ids) == [-1, -1]
        if i == 2:
            assert sorted(x.victim_id for x in upd.confirmed_now) == [1, 2]
    assert set(ids_seen[2:]) == {(1, 2)}


def test_id_survives_short_occlusion_but_not_a_long_one():
    tr = make_tracker(max_age_s=2.0)
    box = lambda i: (50 + 0.8 * i, 60, 24, 60)  # noqa: E731
    for i in range(30):
        upd = tr.update(dets(box(i)), t_s=i / FPS)
    assert list(upd.detections.ids) == [1]
    for i in range(30, 75):  # 1.5 s hidden behind rubble
        upd = tr.update(Detections.empty(), t_s=i / FPS)
        assert len(upd.active) == 1 and not upd.active[0].matched
    upd = tr.update(dets(box(75)), t_s=75 / FPS)
    assert list(upd.detections.ids) == [1]

    for i in range(76, 76 + 90):  # 3 s hidden: longer than max_age_s
        upd = tr.update(Detections.empty(), t_s=i / FPS)
    assert [t.victim_id for t in upd.ended] == [1] or not upd.active
    for i in range(166, 170):
        upd = tr.update(dets(box(i)), t_s=i / FPS)
    assert list(upd.detections.ids) == [2]


@pytest.mark.parametrize("compensate", [True, False])
def test_camera_shift_is_a_coordinate_transform(compensate):
    # The camera swings: the (still) victim jumps 40 px per frame in the image, twice its size.
    tr = make_tracker()
    shift_per_frame = (40.0, -6.0)
    x, y = 30.0, 100.0
    ids = []
    for i in range(6):
        upd = tr.update(dets((x, y, 20, 20)), t_s=i / FPS, camera_shift=shift_per_frame if compensate and i else None)
        ids.append(int(upd.detections.ids[0]))
        x, y = x + shift_per_frame[0], y + shift_per_frame[1]
    if compensate:
        assert ids == [-1, -1, 1, 1, 1, 1]
        # The box is reported back in image coordinates.
        track = upd.active[0]
        assert tr.box_in_image(track)[:2] == pytest.approx([x - 40.0, y + 6.0])
    else:
        assert ids == [-1] * 6  # every frame starts a new tentative track


def test_wrong_sign_of_camera_shift_breaks_tracking():
    # Guards the sign convention: shift = how far the scene moved in the image.
    tr = make_tracker()
    x = 30.0
    ids = []
    for i in range(6):
        upd = tr.update(dets((x, 100, 20, 20)), t_s=i / FPS, camera_shift=(-40.0, 0.0) if i else None)
        ids.append(int(upd.detections.ids[0]))
        x += 40.0
    assert 1 not in ids


def test_flicker_below_k_of_n_never_confirms():
    tr = make_tracker()
    for i in range(60):
        d = dets((100, 100, 20, 40)) if i % 3 == 0 else Detections.empty()
        upd = tr.update(d, t_s=i / FPS)
        assert not upd.confirmed_now
        assert all(x == -1 for x in upd.detections.ids)


def test_crossing_walkers_keep_their_ids():
    tr = make_tracker()
    for i in range(50):
        t = i / FPS
        a = (40 + 4.0 * i, 80, 20, 50)
        b = (236 - 4.0 * i, 84, 20, 50)
        upd = tr.update(dets(a, b), t_s=t)
    # After the crossing, the walker now on the right is still victim 1.
    assert list(upd.detections.ids) == [1, 2]


@pytest.mark.parametrize(
    "kw, match",
    [({"max_age_s": 0}, "max_age_s"), ({"min_iou": 1.5}, "min_iou"), ({"gate_sizes": -1}, "gate_sizes")],
)
def test_bad_options(kw, match):
    with pytest.raises(ConfigError, match=match):
        make_tracker(**kw)


def test_a_body_split_in_two_stays_one_victim():
    tr = make_tracker()
    whole = (20, 40, 200, 80)
    for i in range(10):
        upd = tr.update(dets(whole), t_s=i / FPS)
    assert list(upd.detections.ids) == [1]
    # the detector cuts the raised arm off the body: two pieces inside the body's box
    body, arm = (20, 40, 130, 80), (160, 60, 60, 40)
    masks = (np.ones((80, 130), bool), np.ones((40, 60), bool))
    for i in range(10, 20):
        d = Detections.from_lists([body, arm], [0.9, 0.8], masks=masks)
        upd = tr.update(d, t_s=i / FPS)
        assert list(upd.detections.ids) == [1]
        assert upd.detections.boxes_xywh.tolist() == [[20, 40, 200, 80]]
        m = upd.detections.masks[0]
        assert m.shape == (80, 200) and m[:, :130].all() and m[20:60, 140:200].all() and not m[:, 130:140].any()
    assert len(tr.tracks) == 1


def test_a_second_person_next_to_a_victim_is_not_absorbed():
    tr = make_tracker()
    for i in range(10):
        upd = tr.update(dets((20, 40, 60, 120)), t_s=i / FPS)
    for i in range(10, 20):  # someone walks up beside (outside the victim's box)
        upd = tr.update(dets((20, 40, 60, 120), (90, 45, 55, 115)), t_s=i / FPS)
    assert list(upd.detections.ids) == [1, 2]


def test_a_limb_cut_off_inside_the_body_box_is_merged_from_the_first_frame():
    # The detector returns the body and, separately, the raised arm lying inside the body's box.
    tr = make_tracker()
    body, arm = (6, 59, 230, 174), (181, 96, 55, 137)
    masks = (np.ones((174, 230), bool), np.ones((137, 55), bool))
    for i in range(6):
        upd = tr.update(Detections.from_lists([body, arm], [0.7, 0.9], masks=masks), t_s=i / FPS)
    assert upd.detections.boxes_xywh.tolist() == [list(map(float, body))]
    assert upd.detections.scores.tolist() == [0.9]
    assert list(upd.detections.ids) == [1]


def test_merge_contained_keeps_separate_people():
    from thermscout.track.tracker import merge_contained

    d = dets((0, 0, 50, 100), (40, 0, 50, 100))  # 20 % of each inside the other
    assert len(merge_contained(d)) == 2


def test_pieces_whose_masks_touch_are_one_body():
    from thermscout.track.tracker import join_touching

    body, arm = (21, 59, 160, 170), (181, 95, 55, 138)  # side by side, masks adjacent at x = 180/181
    masks = (np.ones((170, 160), bool), np.ones((138, 55), bool))
    joined = join_touching(Detections.from_lists([body, arm], [0.8, 0.9], masks=masks))
    assert joined.boxes_xywh.tolist() == [[21.0, 59.0, 215.0, 174.0]]
    m = joined.masks[0]
    assert m.shape == (174, 215) and m[:170, :160].all() and m[36:, 160:].all() and not m[170:, :160].any()
    # a one-pixel cold gap is bridged only when asked; a wider one is not
    gap1 = Detections.from_lists([body, (182, 95, 55, 138)], [1, 1], masks=masks)
    gap3 = Detections.from_lists([body, (184, 95, 55, 138)], [1, 1], masks=masks)
    assert len(join_touching(gap1)) == 2  # default: touching only
    assert len(join_touching(gap1, gap_px=1)) == 1 and len(join_touching(gap3, gap_px=1)) == 2
    # boxes that overlap while the masks inside do not touch stay apart
    ring = np.zeros((60, 60), bool)
    ring[:, :10] = True
    apart = join_touching(Detections.from_lists([(0, 0, 60, 60), (30, 10, 20, 20)], [1, 1],
                                                masks=(ring, np.ones((20, 20), bool))))
    assert len(apart) == 2


def test_merge_contained_part_sticking_out_of_the_larger_box():
    """A head box mostly inside the body box but poking out above and left of it (crowd-night
    seed 0 frame 410 raised a broadcast error here): merged, its mask cropped to the body box."""
    from thermscout.track.tracker import merge_contained

    body, head = np.ones((40, 20), bool), np.ones((10, 10), bool)
    d = Detections.from_lists([[10, 20, 20, 40], [9, 18, 10, 10]], [0.9, 0.8], None, (body, head))
    m = merge_contained(d)
    assert len(m) == 1 and m.boxes_xywh[0].tolist() == [10, 20, 20, 40]
    assert m.masks[0].shape == (40, 20) and m.masks[0].all()
    # the part inside the body box is the head's lower right: 8 rows x 9 columns
    body[:] = False
    m = merge_contained(Detections.from_lists([[10, 20, 20, 40], [9, 18, 10, 10]], [0.9, 0.8], None, (body, head)))
    assert m.masks[0].sum() == 8 * 9 and m.masks[0][:8, :9].all()
