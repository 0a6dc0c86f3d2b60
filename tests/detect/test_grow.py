"""Hysteresis growth, bridge breaking, side-by-side split and hot-object glow, on crafted scenes."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.boxes import iou
from thermscout.detect import Detector
from thermscout.detect.split import split_columns
from thermscout.types import Frame, Units

AMBIENT_K = 293.0
H, W = 256, 320


def _room(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return (AMBIENT_K + rng.normal(0, 0.05, (H, W))).astype(np.float32)


def _ellipse(cx: float, cy: float, rx: float, ry: float) -> np.ndarray:
    yy, xx = np.mgrid[0:H, 0:W]
    return ((xx - cx) / rx) ** 2 + ((yy - cy) / ry) ** 2 < 1.0


def _single(t: np.ndarray, **kw: object) -> np.ndarray:
    det = Detector(mode="single", **kw)
    return det.update(Frame(t, 0.0, Units.KELVIN)).boxes_xywh


def test_blob_grows_over_the_blurred_edge_of_the_body():
    t = _room()
    body = np.zeros((H, W), np.float32)
    body[_ellipse(100, 120, 10, 40)] = 4.0  # a clothed body 4 K over the room, edges blurred by the optics
    t += cv2.GaussianBlur(body, (0, 0), 3.0)
    grown = _single(t)
    plain = _single(t, grow=False)
    assert len(grown) == 1 and len(plain) == 1
    assert grown[0][2] > plain[0][2] and grown[0][3] >= plain[0][3]
    x, y, w, h = grown[0]
    assert x <= 90 and y <= 82 and x + w >= 110 and y + h >= 159  # the sharp body (90…110, 80…160)


def test_box_edges_lie_where_the_body_half_covers_a_pixel():
    """A body drawn with its true coverage of each pixel (8x supersampled, no blur): the box
    holds the pixels the body covers by more than half, as synthetic truth boxes do, on every
    side (the watershed's line along the edge, left to neither side, cost a pixel)."""
    s = 8
    yy, xx = np.mgrid[0:H * s, 0:W * s]
    errors = []
    for seed in range(6):
        rng = np.random.default_rng(seed)
        cx, cy = 150 + rng.uniform(0, 1), 120 + rng.uniform(0, 1)
        inside = (((xx + 0.5) / s - cx) / 9.3) ** 2 + (((yy + 0.5) / s - cy) / 37.7) ** 2 < 1
        alpha = cv2.resize(inside.astype(np.float32), (W, H), interpolation=cv2.INTER_AREA)
        rows, cols = np.flatnonzero((alpha > 0.5).any(axis=1)), np.flatnonzero((alpha > 0.5).any(axis=0))
        t = (AMBIENT_K + 8.0 * alpha + rng.normal(0, 0.05, (H, W))).astype(np.float32)
        boxes = _single(t)
        assert len(boxes) == 1
        x, y, w, h = (int(v) for v in boxes[0])
        errors += [x - cols[0], y - rows[0], x + w - 1 - cols[-1], y + h - 1 - rows[-1]]
    errors = np.abs(errors)
    assert errors.max() <= 1 and errors.sum() <= 3, errors


def test_a_thin_bridge_does_not_join_two_bodies():
    t = _room()
    t[_ellipse(80, 120, 10, 35)] = AMBIENT_K + 6.0
    t[_ellipse(130, 120, 10, 35)] = AMBIENT_K + 6.0
    t[120, 88:123] = AMBIENT_K + 6.0  # one-pixel arm touching the other body
    assert len(_single(t, split=False)) == 2
    assert len(_single(t, split=False, grow=False)) == 1


def test_side_by_side_people_are_split_at_the_dip_between_heads():
    m = np.zeros((80, 44), bool)
    m[12:80, 2:42] = True  # two shoulders-to-feet bodies overlapping: every column full
    m[0:12, 6:16] = True  # head of the left person
    m[0:12, 28:38] = True  # head of the right person
    cuts = split_columns(m.astype(np.uint8))
    assert len(cuts) == 1 and 16 <= cuts[0] <= 28
    one = np.zeros((80, 30), bool)
    one[12:80, 2:28] = True
    one[0:12, 10:20] = True  # one head: nothing to cut
    assert split_columns(one.astype(np.uint8)) == []


def test_a_small_pair_side_by_side_is_split_too():
    """Two far people 14 px tall side by side (a 160×120 sensor's crowd): their heads, 4 px wide,
    stand 3 px above the shoulders with a gap between; split like a near pair.  One such person
    alone is kept whole."""
    m = np.zeros((14, 12), bool)
    m[3:14, 0:12] = True  # shoulders to feet, overlapping
    m[0:3, 1:4] = True  # heads
    m[0:3, 7:11] = True
    cuts = split_columns(m.astype(np.uint8))
    assert len(cuts) == 1 and 4 <= cuts[0] <= 7, cuts
    one = np.zeros((14, 7), bool)
    one[3:14, 0:7] = True
    one[0:3, 2:5] = True
    assert split_columns(one.astype(np.uint8)) == []


def test_people_of_different_height_are_split_by_their_warm_faces():
    # the left person's crown (row 8) is only a few pixels above the right one's shoulders
    # (row 11): too shallow a dip for the outline alone
    m = np.zeros((80, 40), bool)
    m[11:80, 18:38] = True   # right person, shoulders to feet
    m[0:11, 23:33] = True    # right head
    m[13:80, 2:22] = True    # left person, shoulders to feet
    m[8:13, 7:17] = True     # left head
    heat = np.where(m, 302.0, 293.0).astype(np.float32)  # clothing
    heat[0:13, 23:33] = 306.0                           # faces
    heat[8:15, 7:17] = 306.0
    assert split_columns(m.astype(np.uint8)) == []
    cuts = split_columns(m.astype(np.uint8), heat)
    assert len(cuts) == 1 and 16 <= cuts[0] <= 23
    warm_shoulder = heat.copy()
    warm_shoulder[11:19, 17:23] = 306.0  # skin between the two: no clothing-cool gap
    assert split_columns(m.astype(np.uint8), warm_shoulder) == []


def _outline_blob(top: list[int], faces, face_k: float) -> tuple[np.ndarray, np.ndarray]:
    """(mask, heat) of a blob whose outline stands ``top[c]`` px high on column c: clothing at
    302 K, the top 8 px of the ``faces`` columns at ``face_k``."""
    h = max(top)
    first = h - np.array(top)
    m = np.arange(h)[:, None] >= first[None, :]
    heat = np.where(m, 302.0, 293.0).astype(np.float32)
    for c in faces:
        heat[first[c]:first[c] + 8, c] = face_k
    return m, heat


def _cuts_by_faces(top: list[int], faces, face_k: float) -> list[int]:
    """``split_columns`` of such a blob with its heat (checked to cut nothing without it)."""
    m, heat = _outline_blob(top, faces, face_k)
    assert split_columns(m.astype(np.uint8)) == []
    return split_columns(m.astype(np.uint8), heat)


def test_a_head_level_with_a_neighbours_shoulders_is_split_by_the_faces():
    """The nearer person's crown is level with the farther one's shoulders: no dip in the outline
    at all, but two faces with clothing between.  A hand held out is as warm as a face, but not
    at the top of the blob: one person."""
    # Column heights of such a blob's outline (61 px tall): the nearer head at columns 6-10, the
    # farther one's shoulders at 11-18 as high, their head at 19-25.
    top = [32, 38, 42, 43, 43, 42, 48, 50, 51, 51, 51, 50, 50, 50, 51, 52, 52, 52, 53, 59, 60,
           61, 61, 61, 61, 59, 53, 52, 52, 51, 51, 47, 34]
    cuts = _cuts_by_faces(top, [*range(6, 11), *range(19, 26)], 306.0)
    assert len(cuts) == 1 and 11 <= cuts[0] <= 18
    walker = np.zeros((34, 21), bool)  # a far walker, the front hand held out at the chest
    walker[0:7, 7:11] = True    # head
    walker[6:21, 5:14] = True   # trunk
    walker[10:18, 14:20] = True  # front arm, the hand at its end
    walker[20:34, 1:7] = True   # back leg
    walker[20:34, 13:17] = True  # front leg
    heat = np.where(walker, 300.0, 293.0).astype(np.float32)
    heat[0:8, 7:11] = 305.5
    heat[10:18, 16:20] = 304.0
    assert split_columns(walker.astype(np.uint8), heat) == []


def test_a_cut_goes_to_the_cool_gap_not_to_the_edge_of_a_face():
    """Two people standing side by side, the nearer one's head level with the farther one's
    shoulder: the outline's lowest point lies right at the edge of the nearer face, the
    clothing-cool gap between the faces a column or two on.  The cut is made in that gap."""
    # Column heights of such a blob's outline (60 px tall, from a rendered street scene): the
    # nearer face at columns 7-11, the outline's lowest at 12-13, the farther face at 20-24.
    top = [31, 39, 41, 41, 41, 42, 47, 49, 49, 50, 49, 49, 48, 48, 49, 50, 51, 51, 52, 57, 59,
           59, 60, 59, 59, 58, 52, 51, 51, 50, 49, 45, 33]
    cuts = _cuts_by_faces(top, [*range(7, 12), *range(20, 25)], 305.0)
    assert len(cuts) == 1 and 13 <= cuts[0] <= 19
    # skin all the way between the faces: one person's warm shoulders
    assert _cuts_by_faces(top, range(7, 25), 305.0) == []


def test_people_at_different_depths_are_split_where_both_fill_the_column():
    """A near person's crown just above a farther one's shoulders, beside them: the columns
    where the two overlap hold the far one's shoulder and the near one's legs, a pixel more
    than the near one's fullest column.  The faces still tell them apart."""
    m = np.zeros((61, 32), bool)
    m[18:61, 1:15] = True    # near person, shoulders to feet
    m[50:61, 6:11] = False   # ... the gap between their legs, under the head
    m[10:18, 6:11] = True    # near head
    m[11:56, 11:32] = True   # far person, shoulders to feet (higher: farther away)
    m[0:11, 19:26] = True    # far head
    heat = np.where(m, 302.0, 293.0).astype(np.float32)  # clothing
    heat[10:18, 6:11] = 306.0                            # faces
    heat[0:9, 19:26] = 306.0
    cuts = split_columns(m.astype(np.uint8), heat)
    assert len(cuts) == 1 and 11 <= cuts[0] <= 19


def test_a_hand_held_at_shoulder_height_is_not_a_second_face():
    """One person, a hand held out at the height of their shoulder: warm skin at the head and
    at the hand, clothing between, but the outline runs flat from the shoulder to the hand (no
    dip, however shallow, before a second crown): one person."""
    m = np.zeros((61, 34), bool)
    m[12:61, 2:24] = True    # shoulders to feet
    m[50:61, 11:15] = False  # between the legs
    m[0:12, 9:17] = True     # head
    m[12:20, 24:33] = True   # the arm held out, the hand at its end
    heat = np.where(m, 302.0, 293.0).astype(np.float32)  # clothing
    heat[0:10, 9:17] = 306.0   # face
    heat[12:20, 29:33] = 305.5  # hand
    assert split_columns(m.astype(np.uint8), heat) == []


def test_a_neck_crossing_a_hot_edge_keeps_head_and_body_one_person():
    t = _room(5)
    t[120:180, 100:220] = 340.0                 # a hot engine
    t[_ellipse(160, 106, 7, 7)] = 306.0         # the head above its top edge
    t[110:126, 157:164] = 305.0                 # the neck, crossing the edge
    t[124:210, 148:172] = 303.0                 # the body in front of the engine
    boxes = _single(t, min_score=0.0)
    person = [tuple(int(v) for v in b) for b in boxes if 140 < b[0] < 160]
    assert len(person) == 1, boxes              # the glow band alone would cut the neck
    x, y, w, h = person[0]
    assert y <= 101 and y + h >= 208 and x <= 149 and x + w >= 171  # head to feet


def test_person_in_front_of_a_hot_object_is_found_and_the_glow_is_not():
    t = _room()
    t[60:110, 150:250] = 340.0  # a hot screen
    t[59:61, 149:251] = AMBIENT_K + 3.0  # its blurred rim
    t[109:111, 149:251] = AMBIENT_K + 3.0
    body = _ellipse(160, 120, 10, 35)
    t[body] = AMBIENT_K + 8.0  # a person standing just in front of its lower edge
    boxes = _single(t)
    assert len(boxes) == 1
    x, y, w, h = boxes[0]
    # The band next to the hot pixels is taken for glow: the box loses a few rows at the top.
    assert abs(x - 150) <= 2 and abs(y - 85) <= 6 and h >= 60


def test_person_mostly_in_front_of_a_hot_engine_is_not_its_glow():
    """Most of the body lies within the engine's glow reach, and the side facing it is warmed by
    it, as glow would be; but the body keeps its warmth away from it, and glow does not."""
    t = _room()
    t[60:110, 150:250] = 345.0  # a hot engine block
    body = _ellipse(200, 105, 10, 35)  # standing in front of it, legs below it
    hot = np.zeros(t.shape, np.uint8)
    hot[60:110, 150:250] = 1
    hot[body] = 0
    d = cv2.distanceTransform(1 - hot, cv2.DIST_L2, 3)
    t[body] = AMBIENT_K + 8.0 + 10.0 * np.exp(-d[body] / 6.0)
    boxes = _single(t)
    assert len(boxes) == 1
    x, y, w, h = boxes[0]
    assert abs(x + w / 2 - 200) <= 3 and w <= 30 and y + h >= 135 and h >= 40


def test_a_far_walker_under_a_hot_pipe_is_not_its_glow():
    """Most of a far walker lies within a hot pipe's glow reach and their face, next to it, is
    far warmer than their clothing, so the blob's warmth falls off away from the pipe as glow
    does; but the clothing keeps 5 K over the room, and glow fades to the threshold."""
    t = _room()
    t[48:52, 40:280] = 330.0                     # a hot pipe
    t[_ellipse(160, 57, 3.5, 3)] = 306.0         # the face, just under it
    t[_ellipse(160, 66.5, 5.5, 7.5)] = 298.0     # clothing
    boxes = _single(t)
    assert len(boxes) == 1, boxes
    x, y, w, h = boxes[0]
    assert abs(x + w / 2 - 160) <= 2 and y <= 57 and y + h >= 73


def _rises_again(d: np.ndarray, c: np.ndarray, reach: int) -> bool:
    """The glow test's rise rule, ring by ring: a 1 px ring (from GLOW_BAND_PX + 2 out, of at
    least GLOW_RING_FRAC of the blob and GLOW_RING_PX pixels) GLOW_RISE times as warm as a nearer
    ring and past GLOW_BODY."""
    from thermscout.detect import static as st

    means = []
    for k in range(st.GLOW_BAND_PX + 2, reach + 1):
        ring = (d >= max(k, st.GLOW_BAND_PX + 2)) & (d < k + 1) & (d <= reach)
        if ring.sum() >= max(st.GLOW_RING_PX, st.GLOW_RING_FRAC * d.size):
            means.append(float(c[ring].mean()))
    return any(m >= st.GLOW_RISE * min(means[:j + 1]) and m >= st.GLOW_BODY for j, m in enumerate(means))


def test_a_body_beside_a_hot_spot_is_not_its_glow_where_its_warmth_rises_again():
    """A blob lying all within a hot window's glow reach, warmer on the side facing it: glow when
    its warmth only falls away from the window; a walker beside the window when it rises again
    further out (their blurred near edge, then their body) — the glow fades, a body does not."""
    from thermscout.detect import static as st

    hh, ww = 256, 320
    hot = np.zeros((hh, ww), bool)
    hot[40:200, 200:260] = True  # the window
    dist = cv2.distanceTransform(cv2.compare(hot.view(np.uint8), 0, cv2.CMP_EQ), cv2.DIST_L2, 3)
    mask = np.zeros((hh, ww), np.uint8)
    mask[80:160, 184:196] = 1  # 4 to 16 px from the window
    n, labels, stats = cv2.connectedComponentsWithStats(mask, connectivity=8)[:3]
    reach = st.glow_reach((hh, ww))
    glow = (1.0 + 8.0 * np.exp(-(dist - 4.0) / 3.0)).astype(np.float32)
    body = np.where(dist < 6.5, 4.0, np.where(dist <= 10.5, 5.5, 3.0)).astype(np.float32)
    assert st._is_glow(labels, glow, hot, 1, stats[1], reach)
    assert not st._is_glow(labels, body, hot, 1, stats[1], reach)


def test_glow_test_on_blob_boxes_matches_the_full_frame_distances():
    """The glow test reads distances in each blob's neighbourhood only: the same verdicts as
    from the distance transform of the whole frame."""
    from thermscout.detect import static as st

    rng = np.random.default_rng(7)
    hh, ww = 120, 160
    for trial in range(20):
        hot = np.zeros((hh, ww), bool)
        r = int(rng.integers(10, 110))
        hot[r:r + 3, int(rng.integers(0, 40)):int(rng.integers(100, 160))] = True  # a pipe
        mask = np.zeros((hh, ww), np.uint8)
        for _ in range(6):
            cy, cx = rng.integers(5, hh - 5), rng.integers(5, ww - 5)
            ry, rx = rng.integers(3, 30), rng.integers(3, 12)
            cv2.ellipse(mask, (int(cx), int(cy)), (int(rx), int(ry)), 0, 0, 360, 255, -1)
        mask[hot] = 0
        n, labels, stats = cv2.connectedComponentsWithStats(mask, connectivity=8)[:3]
        contrast = rng.uniform(0.5, 3.0, (hh, ww)).astype(np.float32)
        contrast[:, ww // 2:] *= 2.0  # (far parts past GLOW_BODY in some blobs)
        dist = cv2.distanceTransform(cv2.compare(hot.view(np.uint8), 0, cv2.CMP_EQ), cv2.DIST_L2, 3)
        reach = 15
        for i in range(1, n):
            on = labels == i
            d, c = dist[on], contrast[on]
            near = d <= st.GLOW_FAR_PX
            want = bool((d <= reach).sum() >= 0.5 * d.size and not _rises_again(d, c, reach) and (
                (~near).sum() < st.GLOW_MIN_FAR * d.size
                or (c[near].sum() / max(near.sum(), 1) >= st.GLOW_DECAY * c[~near].sum() / max((~near).sum(), 1)
                    and c[~near].sum() / max((~near).sum(), 1) < st.GLOW_BODY)))
            assert st._is_glow(labels, contrast, hot, i, stats[i], reach) == want, (trial, i)


@pytest.mark.parametrize(("panel_k", "panel_counts"), [(1.6, False), (6.0, True)])
def test_a_warm_panel_a_person_touches_is_cut_off_as_background(panel_k, panel_counts):
    # A person (+10 K over a 12 C room) rests an arm on a wall panel 1.6 K warm: one blob.  Cut
    # from the panel beside their warm core (the arm with it), then at the dip between the arm
    # and the head: the arm's part is mostly panel, under a tenth of the way to skin: warm
    # background, not a second person.  At +6 K the panel could be one.
    rng = np.random.default_rng(3)
    img = np.full((H, W), 285.0, np.float32)
    img[86:153, 112:134] += panel_k
    img[108:115, 133:146] = 295.0
    img[_ellipse(152, 124, 10, 30)] = 295.0
    img[_ellipse(152, 92, 5, 6)] = 297.0
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    boxes = [tuple(int(v) for v in b) for b, s in zip(dets.boxes_xywh, dets.scores) if s >= 0.5]
    person = [b for b in boxes if iou(b, (143, 87, 19, 67)) >= 0.65]  # (with the arm or without)
    assert len(person) == 1
    assert (len(boxes) == 2) == panel_counts


def test_a_faint_strip_at_a_walkers_feet_is_cut_off():
    # The street under a parked car, 1.5 K warmer than the rest for 4 rows, runs 30 px from the
    # feet of someone (+10 K) walking past: one blob, a tenth of whose pixels are the strip.  The
    # box is the person's, not 50 px wide.
    rng = np.random.default_rng(5)
    img = np.full((H, W), 285.0, np.float32)
    img[_ellipse(160, 130, 10, 32)] = 295.0
    img[_ellipse(160, 96, 5, 6)] = 297.0
    img[156:160, 120:158] += 1.5
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    boxes = [tuple(int(v) for v in b) for b, s in zip(dets.boxes_xywh, dets.scores) if s >= 0.5]
    assert len(boxes) == 1
    assert iou(boxes[0], (151, 90, 19, 72)) >= 0.8 and boxes[0][0] > 140, boxes
    # Someone standing at the strip's far end, joined through it: warm, no background to cut.
    img[_ellipse(120, 132, 8, 26)] = 294.0
    img[_ellipse(120, 102, 4, 5)] = 296.0
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    boxes = [tuple(int(v) for v in b) for b, s in zip(dets.boxes_xywh, dets.scores) if s >= 0.5]
    assert any(iou(b, (112, 97, 17, 61)) >= 0.7 for b in boxes), boxes


def test_a_person_in_front_of_a_warm_panel_is_cut_from_it():
    # A wall panel 1.6 K over a 12 C room (under a tenth of the way to skin) with a person (+10 K)
    # standing in front of its right end: one blob, 110 px wide.  The person's warm core is
    # upright, the faint pixels beside and above it are the panel's: the box is the person's.
    # A lying person whose warm torso is wider than tall keeps their cooler legs.
    rng = np.random.default_rng(4)
    img = np.full((H, W), 285.0, np.float32)
    img[70:130, 60:170] += 1.6
    img[_ellipse(160, 130, 10, 32)] = 295.0
    img[_ellipse(160, 96, 5, 6)] = 297.0
    img[200:212, 200:240] = 295.0  # the lying person's torso, their head beyond it
    img[202:210, 240:250] = 297.0
    img[201:211, 150:200] = 285.0 + 1.6  # ... and legs in cool clothing
    img += rng.normal(0, 0.05, img.shape).astype(np.float32)
    dets = Detector(mode="single").update(Frame(img, 0.0, Units.KELVIN, 0))
    boxes = sorted(tuple(int(v) for v in b) for b, s in zip(dets.boxes_xywh, dets.scores) if s >= 0.5)
    assert len(boxes) == 2
    standing, lying = boxes
    assert iou(standing, (151, 90, 19, 72)) >= 0.8 and standing[0] > 140
    assert lying == (150, 200, 100, 12)
