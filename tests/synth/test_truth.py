"""Ground truth consistency: masks, boxes, parts, ids, entering and leaving the view."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.synth import (
    MIN_VISIBLE_PX,
    SynthError,
    decode_rle,
    encode_rle,
    generate,
    mot_lines,
    person_mask,
)


@pytest.fixture(scope="module")
def hall():
    # 10 fps over 12 s: walkers cross the whole view in that time
    scene = generate("surveillance-still", seed=1, frames=120, fps=10.0, size=(200, 160))
    return scene, scene.truth, np.stack(list(scene.scene_k()))


def _inside(inner, outer):
    x, y, w, h = inner
    ox, oy, ow, oh = outer
    return x >= ox and y >= oy and x + w <= ox + ow and y + h <= oy + oh


def test_masks_fill_their_boxes_and_never_overlap(hall):
    scene, truth, _ = hall
    w, h = scene.size
    n_entries = 0
    for fr in truth["frames"]:
        claimed = np.zeros((h, w), np.int32)
        for p in fr["people"]:
            x, y, bw, bh = p["box_xywh"]
            assert 0 <= x and 0 <= y and x + bw <= w and y + bh <= h
            m = decode_rle(p["mask"])
            assert m.shape == (bh, bw)
            # the box is the tight bounding box of the visible mask
            assert m[0].any() and m[-1].any() and m[:, 0].any() and m[:, -1].any()
            assert m.sum() >= MIN_VISIBLE_PX
            assert 0 < p["visible"] <= 1
            assert _inside(p["box_xywh"], p["full_box_xywh"])
            for part in p["parts"].values():
                assert _inside(part, p["box_xywh"])
            claimed += person_mask(p, (h, w))
            n_entries += 1
        assert claimed.max() <= 1  # a pixel shows at most one person
    assert n_entries > 200


def test_masks_lie_on_warm_bodies(hall):
    _, truth, scene_k = hall
    amb = truth["ambient_k"]
    for fr in truth["frames"][::10]:
        if fr["ffc"]:  # frozen: the image (and its truth) still shows an earlier instant
            continue
        img = scene_k[fr["index"]]
        for p in fr["people"]:
            m = person_mask(p, img.shape)
            # clothing and skin are warmer than the air (26-35.5 C in a 19-23 C hall)
            assert img[m].mean() > amb + 2.0, (fr["index"], p["id"])


def test_people_enter_and_leave_and_keep_their_ids(hall):
    scene, truth, _ = hall
    seen = {}
    for fr in truth["frames"]:
        for p in fr["people"]:
            seen.setdefault(p["id"], []).append(fr["index"])
    ids = {int(k) for k in truth["people"]}
    assert set(seen) <= ids
    first = {k: v[0] for k, v in seen.items()}
    last = {k: v[-1] for k, v in seen.items()}
    assert any(f > 0 for f in first.values()), "someone enters after the start"
    assert any(v < scene.n_frames - 1 for v in last.values()), "someone leaves before the end"
    # ids are persistent: consecutive boxes of one id move by at most a walker's step
    max_step_px = 2.0 * truth["focal_px"] / 6.0 / truth["fps"] * 3  # 2 m/s at >= 6 m, x3 slack
    # an FFC freezes the image and its truth; the step after the freeze catches up
    frozen = {fr["index"] for fr in truth["frames"] if fr["ffc"]}
    frozen |= {i + 1 for i in frozen}
    for pid in seen:
        boxes = {fr["index"]: p["full_box_xywh"] for fr in truth["frames"] for p in fr["people"]
                 if p["id"] == pid}
        for i in sorted(boxes)[1:]:
            if i - 1 in boxes and i not in frozen:
                a, b = np.asarray(boxes[i - 1], float), np.asarray(boxes[i], float)
                # bottom centre (feet) of the whole body, occluded parts included
                da = np.array([a[0] + a[2] / 2, a[1] + a[3]])
                db = np.array([b[0] + b[2] / 2, b[1] + b[3]])
                edge = a[0] <= 0 or b[0] <= 0 or a[0] + a[2] >= scene.size[0] or \
                    b[0] + b[2] >= scene.size[0]
                if not edge:
                    assert np.hypot(*(db - da)) < max_step_px, (pid, i)


def test_person_absent_from_truth_is_absent_from_the_image(hall):
    """Where a walker has left the truth, the pixels it occupied before hold no body heat."""
    scene, truth, scene_k = hall
    by_frame = {fr["index"]: {p["id"]: p for p in fr["people"]} for fr in truth["frames"]}
    checked = 0
    for pid in (int(k) for k in truth["people"]):
        frames_in = [i for i in by_frame if pid in by_frame[i]]
        if not frames_in or frames_in[-1] >= scene.n_frames - 2:
            continue
        last = frames_in[-1]
        gone = last + 2
        if truth["frames"][last]["ffc"] or truth["frames"][gone]["ffc"]:
            continue
        if any(pid in by_frame[j] for j in range(gone, scene.n_frames)):
            continue
        m = person_mask(by_frame[last][pid], scene_k[0].shape)
        others = np.zeros_like(m)
        for p in by_frame[gone].values():
            others |= person_mask(p, m.shape)
        free = m & ~others
        if free.sum() < 5:
            continue
        assert scene_k[gone][free].mean() < scene_k[last][free].mean() - 1.0
        checked += 1
    assert checked >= 1


def test_mot_lines_match_truth(hall):
    _, truth, _ = hall
    lines = mot_lines(truth)
    n = sum(len(fr["people"]) for fr in truth["frames"])
    assert len(lines) == n
    f, pid, x, y, w, h, c, a, b, d = lines[0].split(",")
    fr0 = next(fr for fr in truth["frames"] if fr["people"])
    assert int(f) == fr0["index"] + 1 and int(pid) == fr0["people"][0]["id"]
    assert [int(x), int(y), int(w), int(h)] == fr0["people"][0]["box_xywh"]
    assert (c, a, b, d) == ("1", "-1", "-1", "-1")


@pytest.mark.parametrize(("scenario", "seed"), [("vitals-closeup", 2), ("victim-rubble", 0)])
def test_body_parts_and_arteries_of_a_close_subject(scenario, seed):
    scene = generate(scenario, seed=seed, frames=3)
    p = next(q for q in scene.truth["frames"][0]["people"] if q["alive"])
    parts, art = p["parts"], p["arteries"]
    assert {"head", "face", "neck", "chest"} <= set(parts)
    assert {"carotid", "temporal"} <= set(art)
    assert _inside(art["carotid"], parts["neck"])
    assert _inside(art["temporal"], parts["face"]) and _inside(parts["face"], parts["head"])
    if "radial" in art:
        assert _inside(art["radial"], parts.get("hand_left", [0, 0, 0, 0])) or \
            _inside(art["radial"], parts.get("hand_right", [0, 0, 0, 0]))
    # close enough that each artery ROI spans tens of pixels
    for box in art.values():
        assert box[2] * box[3] >= 25
    assert p["alive"] and p["heart_rate_bpm"] is not None


def test_victim_rubble_has_a_buried_living_victim_a_dead_body_and_a_pipe():
    scene = generate("victim-rubble", seed=0, frames=2)
    truth = scene.truth
    people = truth["people"]
    alive = [p for p in people.values() if p["alive"]]
    dead = [p for p in people.values() if not p["alive"]]
    assert len(alive) == 1 and len(dead) == 1
    assert alive[0]["pose"] == "buried" and 60 <= np.mean(alive[0]["heart_rate_bpm"]) <= 100
    assert dead[0]["heart_rate_bpm"] is None and dead[0]["breath_rate_bpm"] is None
    assert dead[0]["skin_k"] > truth["ambient_k"] + 3.0  # still looks like a person
    fr = truth["frames"][0]
    victim = next(p for p in fr["people"] if p["alive"])
    assert 0.1 < victim["visible"] < 0.8  # partly buried
    assert {"head", "neck", "chest"} <= set(victim["parts"])
    assert "hand_left" in victim["parts"] or "hand_right" in victim["parts"]
    assert {"carotid", "temporal", "radial"} <= set(victim["arteries"])
    assert [n["kind"] for n in fr["negatives"]] == ["pipe"]
    assert 0.03 <= truth["pulse_amplitude_k"] <= 0.08
    assert truth["netd_k"] == pytest.approx(0.05)
    assert scene.n_frames == 2 and generate("victim-rubble").n_frames == 900


def test_rle_round_trip_and_errors():
    rng = np.random.default_rng(0)
    for shape in ((1, 1), (3, 7), (20, 5)):
        m = rng.uniform(size=shape) > 0.5
        m[0, 0] = True
        assert np.array_equal(decode_rle(encode_rle(m)), m)
        m[0, 0] = False
        assert np.array_equal(decode_rle(encode_rle(m)), m)
    with pytest.raises(SynthError, match="sum to"):
        decode_rle({"size": [2, 2], "rle": [1, 2]})
    with pytest.raises(SynthError, match="not a run-length mask"):
        decode_rle({"rle": [4]})
