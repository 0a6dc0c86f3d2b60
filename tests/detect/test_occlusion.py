"""A person walking past another stays two detections while their blobs touch."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.boxes import iou
from thermscout.detect import Detector
from thermscout.detect.fusion import Blob
from thermscout.detect.occlusion import MergeKeeper
from thermscout.types import Frame, Units

AMBIENT_K, PERSON_K = 293.0, 305.0


def _matches(truth, pred) -> int:
    """One-to-one matches at IoU 0.5, best first."""
    pairs = sorted(((iou(t, p), i, j) for i, t in enumerate(truth) for j, p in enumerate(pred)), reverse=True)
    used_t, used_p = set(), set()
    for v, i, j in pairs:
        if v >= 0.5 and i not in used_t and j not in used_p:
            used_t.add(i)
            used_p.add(j)
    return len(used_t)


def _passing(n: int = 80) -> tuple[list[Frame], list[list[tuple[int, int, int, int]]]]:
    """A walker (1.5 px/frame, 20x60 px) crosses in front of a person standing still (16x48 px);
    per frame the full boxes (standing, walker)."""
    rng = np.random.default_rng(3)
    h, w = 160, 240
    yy, xx = np.mgrid[0:h, 0:w]
    frames, truth = [], []
    for t in range(n):
        f = np.full((h, w), AMBIENT_K, np.float32) + rng.normal(0, 0.05, (h, w)).astype(np.float32)
        boxes = []
        for x0, y0, bw, bh in ((120, 50, 16, 48), (40 + int(1.5 * t), 60, 20, 60)):
            body = ((xx - x0 - (bw - 1) / 2) / (bw / 2)) ** 2 + ((yy - y0 - (bh - 1) / 2) / (bh / 2)) ** 2 < 1.0
            f[body] = PERSON_K
            boxes.append((x0, y0, bw, bh))
        frames.append(Frame(f, t / 30.0, Units.KELVIN, t))
        truth.append(boxes)
    return frames, truth


@pytest.mark.parametrize("keep", [True, False])
def test_touching_people_stay_two(keep: bool) -> None:
    frames, truth = _passing()
    det = Detector(mode="still", fps=30.0, keep_merges=keep)
    touching = found = 0
    for f, boxes in zip(frames, truth):
        d = det.update(f)
        (sx, *_), (wx, *_) = boxes
        overlap = min(sx + 16, wx + 20) - max(sx, wx)  # columns the two share
        if not 2 <= overlap <= 10:  # touching, each at least partly in view
            continue
        touching += 1
        found += _matches(boxes, d.boxes_xywh) == 2
    assert touching >= 8
    if keep:
        assert found >= 0.6 * touching
    else:  # without the merge handling the two make one blob
        assert found <= 0.3 * touching


def _blob(x: int, y: int, w: int, h: int) -> Blob:
    return Blob((x, y, w, h), np.ones((h, w), bool), 0.8)


def test_a_person_cut_in_two_is_not_kept_in_pieces() -> None:
    """Head and legs seen apart (stacked boxes) and then whole: one person, not two."""
    keep = MergeKeeper(30.0)
    for _ in range(10):
        out = keep.apply([_blob(50, 20, 12, 14), _blob(49, 38, 14, 30)], (120, 160))
        assert len(out) == 2
    out = keep.apply([_blob(49, 20, 14, 48)], (120, 160))
    assert [b.box_xywh for b in out] == [(49, 20, 14, 48)]


def test_two_people_side_by_side_are_cut_back_and_released() -> None:
    keep = MergeKeeper(30.0)
    for _ in range(10):
        keep.apply([_blob(20, 30, 12, 40), _blob(60, 30, 12, 40)], (120, 160))
    merged = _merged([(20, 30, 12, 40), (60, 30, 12, 40), (32, 50, 28, 4)])  # joined by their arms
    out = keep.apply([merged], (120, 160))
    assert sorted(b.box_xywh for b in out) == [(20, 30, 12, 40), (60, 30, 12, 40)]
    # a merge that never ends is taken as it is after MAX_MERGED_S
    for _ in range(int(3.0 * 30)):
        out = keep.apply([merged], (120, 160))
    assert [b.box_xywh for b in out] == [(20, 30, 52, 40)]
    # ... and stays taken: the frame it was released in counts as a merge's too, so the memory
    # does not start a new 3 s of cutting the next frame
    for _ in range(int(3.0 * 30)):
        assert [b.box_xywh for b in keep.apply([merged], (120, 160))] == [(20, 30, 52, 40)]


def test_low_score_specks_are_not_remembered_as_people() -> None:
    """Two warm specks (candidates under 0.5) where a person then walks: the person stays whole."""
    keep = MergeKeeper(30.0)
    for _ in range(10):
        keep.apply([Blob((17, 60, 5, 5), np.ones((5, 5), bool), 0.3),
                    Blob((25, 60, 5, 5), np.ones((5, 5), bool), 0.3)], (120, 160))
    out = keep.apply([_blob(16, 40, 14, 48)], (120, 160))
    assert [b.box_xywh for b in out] == [(16, 40, 14, 48)]


def test_remembered_size_resists_a_jump_and_follows_a_lasting_change() -> None:
    keep = MergeKeeper(30.0)
    for _ in range(10):
        keep.apply([_blob(20, 30, 12, 40)], (120, 160))
    keep.apply([_blob(20, 30, 30, 40)], (120, 160))  # one frame touching a neighbour
    (p,) = keep._people
    assert p.box[2] < 18  # still about 12 wide
    for _ in range(30):  # the person raises an arm and keeps it up: the new width lasts
        keep.apply([_blob(20, 30, 17, 40)], (120, 160))
    (p,) = keep._people
    assert abs(p.box[2] - 17) < 1


def _merged(parts: list[tuple[int, int, int, int]]) -> Blob:
    """One blob of filled rectangles (the merge of several people)."""
    x0, y0 = min(p[0] for p in parts), min(p[1] for p in parts)
    x1, y1 = max(p[0] + p[2] for p in parts), max(p[1] + p[3] for p in parts)
    m = np.zeros((y1 - y0, x1 - x0), bool)
    for x, y, w, h in parts:
        m[y - y0:y - y0 + h, x - x0:x - x0 + w] = True
    return Blob((x0, y0, x1 - x0, y1 - y0), m, 1.0)


def test_a_newcomer_in_a_merge_is_kept() -> None:
    """Two people seen apart, then one blob with a third, smaller person standing above them
    (farther away) and an arm sticking out: cut back into the two, the third kept on their own,
    the arm not made a person."""
    keep = MergeKeeper(30.0)
    a, b = (40, 60, 16, 50), (58, 60, 16, 50)
    for _ in range(10):
        keep.apply([_blob(*a), _blob(*b)], (160, 200))
    newcomer, arm = (50, 34, 10, 24), (74, 75, 10, 3)
    out = keep.apply([_merged([a, b, (56, 60, 2, 50), newcomer, arm])], (160, 200))
    boxes = sorted(o.box_xywh for o in out)
    assert len(boxes) == 3
    assert max(iou(bx, newcomer) for bx in boxes) >= 0.9
    assert max(iou(bx, a) for bx in boxes) >= 0.8 and max(iou(bx, b) for bx in boxes) >= 0.8


def _stride_box(t: int) -> tuple[int, int, int, int]:
    """A walker's box at frame ``t``, 1.5 px/frame to the right: 20 px wide with the feet
    together, 32 px at full stride; the front foot swings out while the back one is planted,
    then the back one catches up, so one edge of the box moves at a time."""
    base, phase = 20 + 12 * (t // 8), t % 8
    if phase < 4:
        return base, 40, 20 + 3 * phase, 60
    return base + 3 * (phase - 4), 40, 32 - 3 * (phase - 4), 60


def test_a_striding_walker_is_followed_through_a_merge() -> None:
    """A walker whose box widens and narrows with each stride passes in front of a person
    standing still: the keeper knows the walker's speed and cuts the merge back into both."""
    keep = MergeKeeper(30.0)
    standing = (110, 24, 16, 48)  # farther away: head and shoulders above the walker's head
    cut = merged = 0
    for t in range(70):
        walker = _stride_box(t)
        if walker[0] + walker[2] < standing[0]:  # apart
            out = keep.apply([_blob(*standing), _blob(*walker)], (160, 240))
            continue
        if walker[0] > standing[0] + 4:
            break
        merged += 1
        out = keep.apply([_merged([standing, walker])], (160, 240))
        boxes = [b.box_xywh for b in out]
        cut += _matches([standing, walker], boxes) == 2
    assert merged >= 10
    assert cut >= 0.8 * merged


def test_a_box_that_grows_into_a_neighbour_keeps_its_size() -> None:
    """A standing person's blob takes in the leg of someone walking up beside them: the
    remembered box keeps the standing person's size."""
    keep = MergeKeeper(30.0)
    standing, walker = (100, 30, 16, 48), (70, 40, 22, 60)
    for _ in range(10):
        keep.apply([_blob(*standing), _blob(*walker)], (160, 240))
    for _ in range(6):  # the walker's front leg joins the standing person's blob
        keep.apply([_blob(86, 30, 30, 70), _blob(70, 40, 18, 60)], (160, 240))
    p = min(keep._people, key=lambda q: abs(q.box[0] - 100))
    assert p.box[3] < 52 and p.box[2] < 19


def test_a_head_showing_above_a_passer_by_is_not_swallowed() -> None:
    """A blob that fits the person walking in front (IoU > 0.7) but holds, above them, the head
    and shoulders of someone standing behind: cut into both."""
    keep = MergeKeeper(30.0)
    standing, walker = (100, 34, 16, 48), (150, 50, 24, 60)
    for _ in range(10):
        keep.apply([_blob(*standing), _blob(*walker)], (160, 240))
    walker = (96, 50, 24, 60)
    keep._people[1].box = np.array(walker, float)  # (as if it had walked there)
    out = keep.apply([_merged([standing, walker])], (160, 240))
    assert _matches([standing, walker], [b.box_xywh for b in out]) == 2


def test_a_person_hidden_bit_by_bit_has_not_moved() -> None:
    """A seated person whose box shrinks from the left, a column a frame, as someone passes in
    front: the remembered velocity stays ~0 (its centre moves, its right edge does not)."""
    keep = MergeKeeper(30.0)
    for _ in range(10):
        keep.apply([_blob(100, 30, 40, 50)], (160, 240))
    for k in range(1, 12):
        keep.apply([_blob(100 + k, 30, 40 - k, 50)], (160, 240))
    (p,) = keep._people
    assert abs(p.vel[0]) < 0.2


SEATED = (100, 40, 40, 60)


def _approached(fps: float, frames: int, x0: float, speed: float, width: int) -> MergeKeeper:
    """A memory that saw a seated person (``SEATED``) and a walker (``width`` × 72 px, from column
    ``x0`` at ``speed`` px/frame) apart for ``frames`` frames of a 160 × 240 view."""
    keep = MergeKeeper(fps)
    for t in range(frames):
        keep.apply([_blob(*SEATED), _blob(int(x0 + speed * t), 30, width, 72)], (160, 240))
    return keep


def test_a_seated_person_half_hidden_by_a_passer_by_keeps_their_box() -> None:
    """A walker reaches a seated person and their blob takes in the seated person's left half
    (legs and lap): the right half still in view is reported with the seated person's whole box,
    and the walker's box stays near the walker's."""
    keep, seated = _approached(30.0, 28, 20, 2, 24), SEATED
    for t in range(28, 34):
        walker = (20 + 2 * t, 30, 24, 72)
        joined = (walker[0], 30, 120 - walker[0], 72)  # the walker and the seated person's left half
        out = [b.box_xywh for b in keep.apply([_blob(*joined), _blob(120, 40, 20, 60)], (160, 240))]
        assert max(iou(b, seated) for b in out) >= 0.9
        assert max(iou(b, walker) for b in out) >= 0.5


def test_a_person_seen_smaller_with_no_one_in_front_is_not_widened() -> None:
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(100, 40, 40, 60)], (160, 240))
    out = keep.apply([_blob(120, 40, 20, 60)], (160, 240))
    assert [b.box_xywh for b in out] == [(120, 40, 20, 60)]


def test_a_part_beside_someone_unknown_is_not_widened() -> None:
    """The rest of the remembered box is covered by a blob no one has seen before (two people
    who walked in as one blob coming apart): the part is reported as it is."""
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(100, 40, 40, 60)], (160, 240))
    out = keep.apply([_blob(120, 40, 20, 60), _blob(96, 30, 24, 72)], (160, 240))
    assert sorted(b.box_xywh for b in out) == [(96, 30, 24, 72), (120, 40, 20, 60)]


def test_a_far_person_standing_above_a_near_ones_head_is_kept() -> None:
    """Someone far away whose feet touch the head of someone near (one blob): both were seen
    apart and both are whole people (not a head and legs cut apart), so the blob is cut into both."""
    keep = MergeKeeper(30.0)
    far, near = (50, 20, 10, 24), (46, 44, 18, 56)
    for _ in range(10):
        keep.apply([_blob(*far), _blob(*near)], (160, 240))
    out = keep.apply([_merged([far, near])], (160, 240))
    boxes = [b.box_xywh for b in out]
    assert max(iou(b, far) for b in boxes) >= 0.8 and max(iou(b, near) for b in boxes) >= 0.8


def test_a_merge_of_people_seen_at_different_times_is_released() -> None:
    """Four people side by side (two of them already merged for 1 s) in one blob that never
    ends: taken as it is once everyone's MAX_MERGED_S is spent.  (The two that ran out first
    were cut off as leftovers of the others' cut and, seen "on their own" there, started another
    3 s: the cut went on for good.)"""
    keep = MergeKeeper(30.0)
    people = [(100 + 14 * k, 100, 12, 40) for k in range(4)]
    for _ in range(10):
        keep.apply([_blob(*p) for p in people], (256, 320))
    for _ in range(30):
        keep.apply([_merged(people[:2]), _blob(*people[2]), _blob(*people[3])], (256, 320))
    whole = _merged(people)
    counts = [len(keep.apply([whole], (256, 320))) for _ in range(400)]
    assert counts[:30] == [4] * 30  # cut back into the four
    assert counts[int(3.0 * 30) + 10:] == [1] * (400 - int(3.0 * 30) - 10)


def test_a_seated_persons_box_does_not_take_another_shape_at_once() -> None:
    """A blob of the seated person's area but another shape (the seated person's right half and
    the legs of a walker standing above it) is not the seated person's new box; a walker's box
    that changes shape as much is followed."""
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(100, 60, 34, 61)], (200, 240))
    keep.apply([_blob(114, 30, 22, 95)], (200, 240))  # IoU 0.41 with the seated box
    (p,) = keep._people
    assert p.box[2] > 30 and p.box[3] < 70  # (follows only slowly, as after a jump in size)
    keep = MergeKeeper(30.0)
    for t in range(15):
        keep.apply([_blob(20 + 2 * t, 30, 24, 72)], (200, 240))
    keep.apply([_blob(54, 30, 16, 108)], (200, 240))
    (p,) = keep._people
    assert tuple(p.box) == (54, 30, 16, 108)


def test_a_person_who_stood_still_is_remembered_while_hidden() -> None:
    """Unseen for 1 s (passers-by in front), a seated person is still remembered; a walker unseen
    for 4 frames is gone."""
    keep = MergeKeeper(30.0)
    for t in range(15):
        keep.apply([_blob(100, 60, 34, 61), _blob(20 + 2 * t, 30, 24, 72)], (200, 240))
    for _ in range(4):
        keep.apply([], (200, 240))
    assert [tuple(p.box[2:]) for p in keep._people] == [(34, 61)]
    for _ in range(26):  # 30 frames in all
        keep.apply([], (200, 240))
    (p,) = keep._people
    assert tuple(p.box) == (100, 60, 34, 61)
    keep.apply([], (200, 240))  # past HIDDEN_STILL_S
    assert keep._people == []


@pytest.mark.parametrize("far_speed", [-1.2, 2.0])
def test_a_far_walker_crossing_behind_a_near_one_is_not_taken_for_their_part(far_speed: float) -> None:
    """A far walker whose box lies almost all inside a near walker's (only the head shows above)
    is a second person when they walk the other way, and the merge is cut into both; a box as
    nested that moves with the near walker is a part of them (a hand, a fragment)."""
    keep = MergeKeeper(30.0)
    for t in range(15):  # seen apart, each at their own speed
        keep.apply([_blob(int(round(250 + far_speed * t)), 20, 22, 44), _blob(30 + 2 * t, 26, 42, 90)], (160, 320))
    far, near = keep._people
    far.box[:2] = (150, 20)  # (as if they had walked there)
    near.box[:2] = (131, 26)
    out = [b.box_xywh for b in keep.apply([_merged([(150, 20, 22, 44), (140, 26, 50, 90)])], (160, 320))]
    if far_speed < 0:
        assert max(iou(b, (150, 20, 22, 44)) for b in out) >= 0.8 and len(out) == 2
    else:
        assert out == [(140, 20, 50, 96)]


def test_a_walker_who_speeds_up_in_a_merge_is_kept_within_it() -> None:
    """A near walker overtakes a far one and quickens as they merge: their remembered box keeps
    to the blob's leading edge, which is theirs, instead of lagging at the old speed."""
    keep = MergeKeeper(30.0)
    for t in range(48):
        far = (int(round(200 - 1.0 * t)), 40, 12, 40)
        near = (int(round(230 - 1.5 * t if t < 36 else 176 - 1.8 * (t - 36))), 30, 20, 60)
        blobs = [_blob(*far), _blob(*near)] if near[0] > far[0] + far[2] else [_merged([far, near])]
        out = [o.box_xywh for o in keep.apply(blobs, (120, 320))]
        if t >= 36:
            assert len(blobs) == 1 and len(out) == 2
            assert max(iou(o, near) for o in out) >= 0.9  # (0.75 at the old speed)
            assert max(iou(o, far) for o in out) >= 0.9


def test_a_walker_is_followed_across_frames_the_camera_repeated() -> None:
    """After 11 repeated frames (an FFC) a walker is where their speed took them: the same
    remembered person, not a new one beside a stale memory."""
    keep = MergeKeeper(30.0)
    for t in range(15):
        keep.apply([_blob(20 + 2 * t, 30, 12, 40)], (120, 320))
    keep.apply([_blob(20 + 2 * 26, 30, 12, 40)], (120, 320), gap=11)
    (p,) = keep._people
    assert p.age == 16 and abs(p.box[0] - 72) < 1


def test_a_seated_person_half_behind_one_walker_and_joined_by_another_keeps_their_box() -> None:
    """A walker in front hides the left half of a seated person, and the right half joins the
    blob of someone walking behind them: the seated person is not swallowed by either blob (the
    part in view lies in the joined blob) and is reported with their remembered box."""
    keep = MergeKeeper(30.0)
    seated = (114, 127, 37, 63)
    for t in range(20):  # the two walkers come closer, apart from the seated person
        near, far = (int(round(68 + 1.5 * t)), 116, 28, 88), (168 - t, 100, 21, 52)
        keep.apply([_blob(*seated), _blob(*near), _blob(*far)], (256, 320))
    near, far = (98, 116, 33, 86), (148, 100, 21, 52)
    out = [b.box_xywh for b in keep.apply([_blob(*near), _merged([(131, 127, 20, 45), far])], (256, 320))]
    assert len(out) == 3
    assert max(iou(b, seated) for b in out) >= 0.9
    assert max(iou(b, far) for b in out) >= 0.8 and max(iou(b, near) for b in out) >= 0.9


def test_a_near_walker_cut_off_by_the_bottom_edge_is_kept_apart_from_a_far_one() -> None:
    """A near walker whose feet the frame's bottom edge cuts off passes below a far walker, their
    blobs one: cut back into both (only the left and right edges make people come in pieces)."""
    keep = MergeKeeper(30.0)
    for t in range(20):
        far, near = (int(round(211 - 0.7 * t)), 165, 22, 45), (int(round(142 + 1.3 * t)), 187, 29, 69)
        keep.apply([_blob(*far), _blob(*near)], (256, 320))
    far, near = (197, 165, 22, 45), (168, 187, 29, 69)
    out = [b.box_xywh for b in keep.apply([_merged([far, near])], (256, 320))]
    assert _matches([far, near], out) == 2


@pytest.mark.parametrize("case", ["walker", "standing", "animal"])
def test_a_walker_joined_by_someone_unremembered_is_cut_from_them(case: str) -> None:
    """A far walker seen on their own, then one blob with a near person below their feet whom no
    one remembered (they came out from behind others): cut into both.  Someone who stands still
    is not cut from what joins them below (a passer-by's legs in front of them), nor a walker
    from a low, wide warm shape beside them (an animal)."""
    keep = MergeKeeper(30.0)
    speed = 0.0 if case == "standing" else 1.0
    for t in range(20):
        keep.apply([_blob(int(round(100 + speed * t)), 40, 11, 26)], (256, 320))
    far = (int(round(100 + speed * 20)), 40, 11, 26)
    other = (far[0] + far[2], 50, 14, 18) if case == "animal" else (110, 66, 21, 51)
    out = [b.box_xywh for b in keep.apply([_merged([far, other])], (256, 320))]
    if case == "walker":
        assert len(out) == 2 and _matches([far, other], out) == 2
    else:
        assert len(out) == 1


@pytest.mark.parametrize("w, h, lengths_per_s, still, animal", [
    (34, 24, 1.6, True, True),     # a dog trotting past
    (34, 24, 0.3, True, False),    # a person crawling
    (34, 24, 1.6, False, False),   # the camera moves: the box's motion is not its own
    (20, 50, 2.0, True, False),    # a walker
])
def test_a_wide_box_trotting_past_a_still_camera_is_no_person(w: int, h: int, lengths_per_s: float,
                                                               still: bool, animal: bool) -> None:
    """Wider than tall and faster than a person crawls (lengths of the box a second): an animal,
    scored under the operating point once its trail is full."""
    keep = MergeKeeper(30.0)
    step = lengths_per_s * max(w, h) / 30.0
    scores = [keep.apply([_blob(int(round(40 + step * t)), 100, w, h)], (256, 320), still=still)[0].score
              for t in range(30)]
    assert scores[0] == 0.8  # (not before the trail shows the speed)
    assert (scores[-1] < 0.5) == animal


def test_an_animal_stays_one_while_it_leaves_the_view() -> None:
    """Once seen trotting past, a box stays an animal while the frame's edge cuts it (one edge
    of its box stands still there, so its box no longer shows the speed)."""
    keep = MergeKeeper(30.0)
    for t in range(45):
        x = int(round(60 - 1.8 * t))
        box = (x, 100, 34, 24) if x > 0 else (0, 100, 34 + x, 24)  # then at the left edge, going out
        out = keep.apply([_blob(*box)], (256, 320), still=True)
        if t >= 20:
            assert out[0].score < 0.5, box


def test_a_head_and_shoulders_walking_past_is_no_animal() -> None:
    """A walker seen only by head and shoulders (above a wall: a box wider than tall at walking
    speed) is no animal: their outline rises to a head in its middle."""
    keep = MergeKeeper(30.0)
    for t in range(30):
        x = int(round(40 + 2.0 * t))
        blob = _merged([(x, 110, 34, 14), (x + 11, 100, 12, 10)])  # shoulders, head between them
        out = keep.apply([blob], (256, 320), still=True)
    assert out[0].score >= 0.5


def test_a_seated_person_losing_columns_to_a_walker_in_front_keeps_their_box() -> None:
    """A walker comes in front of a seated person from the left and their blob takes the seated
    person's left edge a column a frame, each step too small to be a jump in size: the seated
    person keeps their box, the walker theirs."""
    keep, seated = _approached(30.0, 20, 40, 2, 20), SEATED
    for k in range(1, 13):
        walker = (80 + 2 * k, 30, 20, 72)
        cut = walker[0] + walker[2]  # the walker's blob reaches past the seated person's left edge
        out = [b.box_xywh for b in keep.apply([_blob(*walker), _blob(cut, 40, 140 - cut, 60)], (160, 240))]
        assert max(iou(b, seated) for b in out) >= 0.9  # (followed: 0.6 at the end)
        assert max(iou(b, walker) for b in out) >= 0.9


def test_a_blob_of_two_coming_apart_is_not_held_to_its_old_box() -> None:
    """Two people standing side by side, seen as one blob for a while, come apart: the memory of
    the one blob follows the half it is matched to (the other half is no one remembered)."""
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(42, 85, 18, 27)], (120, 160))
    for _ in range(4):
        out = sorted(b.box_xywh for b in keep.apply([_blob(42, 87, 9, 25), _blob(51, 85, 9, 26)], (120, 160)))
        assert out == [(42, 87, 9, 25), (51, 85, 9, 26)]


def test_a_walker_fully_in_front_of_a_seated_person_is_not_taken_for_them() -> None:
    """A walker crosses in front of a seated person; while in front, their blob is the seated
    person's box and the walker's head above it (it fits the seated box at IoU 0.75): both are
    reported, the walker at their predicted box."""
    keep = MergeKeeper(15.0)
    seated = (57, 62, 19, 31)
    checked = 0
    for t in range(44):  # 1 px/frame, seen apart until they reach the seated person
        walker = (20 + t, 56, 14, 37)
        apart = walker[0] + walker[2] < seated[0]
        blobs = [_blob(*seated), _blob(*walker)] if apart else [_merged([seated, walker])]
        out = [b.box_xywh for b in keep.apply(blobs, (120, 160))]
        if walker[0] >= seated[0]:
            assert len(out) == 2
            assert max(iou(b, seated) for b in out) >= 0.9
            assert max(iou(b, walker) for b in out) >= 0.8
            checked += 1
    assert checked >= 3


def test_a_walker_leaving_a_seated_person_keeps_to_the_blobs_leading_edge() -> None:
    """A walker seen at 1 px/frame quickens to 2 px/frame while merged with a seated person: once
    past the seated person's far side, the blob's edge there is the walker's, and their box keeps
    to it instead of lagging at the old speed."""
    keep, seated = _approached(15.0, 30, 50, 1, 20), SEATED  # seen apart at 1 px/frame
    x = 80.0
    checked = 0
    while x + 20 < 160:
        walker = (int(x), 30, 20, 72)
        blobs = [_merged([seated, walker])] if walker[0] < 140 else [_blob(*seated), _blob(*walker)]
        out = [b.box_xywh for b in keep.apply(blobs, (160, 240))]
        if len(blobs) == 1 and walker[0] + walker[2] >= 150:
            assert max(iou(b, walker) for b in out) >= 0.8  # (lagging: under 0.5)
            checked += 1
        x += 2.0
    assert checked >= 3


def test_a_standing_person_does_not_reach_lower_at_once() -> None:
    """Someone nearer passing in front of a person standing still makes their blob reach half
    their height below their feet: the person is reported down to their feet, for at most
    MAX_MERGED_S. A walker's blob, or a standing person's that falls sideways, is left whole."""
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(100, 40, 20, 60)], (200, 240))
    out = keep.apply([_blob(95, 40, 30, 90)], (200, 240))  # a nearer passer-by's head at their knees
    assert [b.box_xywh for b in out] == [(95, 40, 30, 60)]
    for _ in range(keep.max_merged):
        out = keep.apply([_blob(95, 40, 30, 90)], (200, 240))
    assert [b.box_xywh for b in out] == [(95, 40, 30, 90)]  # a merge that lasts is taken as it is
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(100, 40, 20, 60)], (200, 240))
    out = keep.apply([_blob(70, 80, 62, 22)], (200, 240))  # fallen: wide, feet about where they were
    assert [b.box_xywh for b in out] == [(70, 80, 62, 22)]
    keep = MergeKeeper(30.0)
    for t in range(15):
        keep.apply([_blob(20 + 2 * t, 40, 20, 60)], (200, 240))
    out = keep.apply([_blob(47, 40, 30, 90)], (200, 240))
    assert [b.box_xywh for b in out] == [(47, 40, 30, 90)]


def test_a_person_who_stood_still_stays_put_while_hidden() -> None:
    """A seated person whose box drifted a pixel or two over the trail (under STILL_FRAC: they
    stand still) is remembered where they were last seen, not carried on at that drift."""
    keep = MergeKeeper(30.0)
    for t in range(15):
        keep.apply([_blob(100 + t // 5, 60, 20, 50)], (200, 240))
    (p,) = keep._people
    assert p.vel[0] > 0.1  # the drift, learnt as a velocity
    for _ in range(25):
        keep.apply([], (200, 240))
    (p,) = keep._people
    assert p.box[0] == 102


@pytest.mark.parametrize("case", ["still", "pan-away", "pan-towards"])
def test_someone_walking_in_at_the_edge_over_a_person_lying_there_is_cut_from_them(case: str) -> None:
    """A person lying half out of view at the right edge, seen on their own, then joined in one
    blob by a walker coming in at that edge behind them (a sliver first, then head and shoulders
    above, legs hidden behind the lying person): cut into the two once the walker shows as a
    person, while the walker stays in the blob (also once clear of the edge), the held box carried
    by the camera's motion.  Not while the view turns towards that edge: what shows there is
    more of whoever lies there."""
    keep = MergeKeeper(30.0)
    shape = (256, 320)
    dx = {"still": 0.0, "pan-away": 0.5, "pan-towards": -0.5}[case]
    lying = (250, 100, 70, 40)
    for _ in range(15):
        keep.apply([_blob(*lying)], shape, shift=(0.0, 0.0))
    held = 0
    for t in range(40):
        off = int(round(dx * (t + 1)))
        x0 = lying[0] + off  # (its right side stays at the edge: the rest lies beyond it)
        body = (x0, lying[1], 320 - x0, lying[3])
        wx = max(318 - 2 * t, 280)  # in at the edge, 2 px a frame, then clear of it
        walker = (wx, 50, min(18, 320 - wx), 75)
        out = [b.box_xywh for b in keep.apply([_merged([body, walker])], shape, shift=(dx, 0.0))]
        if len(out) == 2 and _matches([body, walker], out) == 2:
            held += 1
    if case == "pan-towards":
        assert held == 0
    else:
        assert held >= 30  # (from when the walker is 6 px wide: a person's shape, not a sliver)
        (edge,) = [p.edge for p in keep._people if p.edge is not None]
        assert abs(edge[0] - body[0]) <= 1 and edge[0] + edge[2] == 320  # carried, against the edge


@pytest.mark.parametrize("frames_up", [5, 30])
def test_someone_at_the_edge_standing_up_is_not_cut_in_two(frames_up: int) -> None:
    """Someone seated half out of view at the right edge stands up (their box rises from 50 to
    100 px, quickly or over a second): what rises above their old box rose at their width, so it
    is no one walking in, and they stay one."""
    keep = MergeKeeper(30.0)
    for _ in range(15):
        keep.apply([_blob(280, 150, 40, 50)], (256, 320), shift=(0.0, 0.0))
    for t in range(1, 60):
        f = min(t / frames_up, 1.0)
        h, w = int(round(50 + 50 * f)), int(round(40 - 10 * f))
        out = keep.apply([_blob(320 - w, 200 - h, w, h)], (256, 320), shift=(0.0, 0.0))
        assert len(out) == 1
