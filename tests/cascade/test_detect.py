import cv2
import numpy as np
import pytest

from thermscout.cascade.detect import PartLocator, PersonScorer, PersonVerifier, detect, load_model
from thermscout.cascade.errors import CascadeError, ConfigError
from thermscout.types import Detections, Frame, Units

from .conftest import squares


def _scene(rng):
    img = np.clip(rng.normal(60, 12, (80, 120)), 0, 255).astype(np.uint8)
    sq = squares(1, rng)[0]
    img[20:32, 30:42] = sq  # a target at (30, 20, 12, 12)
    img[40:43, 70:100] += 120  # a hot pipe
    return img


def test_verifier_keeps_targets_and_rejects_the_pipe(tiny_task):
    cascade = tiny_task[0].cascade
    rng = np.random.default_rng(3)
    img = _scene(rng)
    masks = (np.ones((10, 10), bool), np.ones((5, 30), bool), np.ones((10, 10), bool))
    cand = Detections.from_lists([[31, 21, 10, 10], [70, 39, 30, 5], [90, 60, 10, 10]],
                                 [0.9, 0.8, 0.7], masks=masks)
    ver = PersonVerifier(cascade)
    kept = ver(Frame(img, 0.0, Units.AGC), cand)
    assert kept.boxes_xywh.tolist() == [[31, 21, 10, 10]]
    assert kept.scores.tolist() == [0.9] and kept.masks[0].shape == (10, 10)
    assert len(ver(img, Detections.empty())) == 0


def test_verifier_on_kelvin_frames(tiny_task):
    cascade = tiny_task[0].cascade
    img = _scene(np.random.default_rng(3))
    temp_k = (290.0 + img.astype(np.float32) / 20.0).astype(np.float32)
    kept = PersonVerifier(cascade, span_k=(290.0, 290.0 + 255 / 20))(
        Frame(temp_k, 0.0, Units.KELVIN), Detections.from_lists([[31, 21, 10, 10]], [1.0]))
    assert len(kept) == 1


def test_detect_and_part_locator(tiny_task):
    cascade = tiny_task[0].cascade
    img = _scene(np.random.default_rng(3))
    dets = detect(cascade, img, min_neighbors=2)
    assert len(dets) >= 1
    best = dets.boxes_xywh[np.argmax(dets.scores)]
    assert abs(best[0] - 30) <= 4 and abs(best[1] - 20) <= 4
    assert np.all((dets.scores > 0) & (dets.scores <= 1))
    # the "part" is the square inside a larger "person" box
    boxes, scores = PartLocator(cascade, rel_size=(0.2, 0.5)).locate(img, [20, 10, 32, 40])
    assert len(boxes) == 1
    cx, cy = boxes[0, 0] + boxes[0, 2] / 2, boxes[0, 1] + boxes[0, 3] / 2
    assert abs(cx - 36) <= 4 and abs(cy - 26) <= 4


def test_unknown_model_name():
    with pytest.raises(CascadeError, match="no shipped cascade 'dragon'"):
        load_model("dragon")


@pytest.mark.parametrize("name", ["person", "head", "hand"])
def test_shipped_models_load_in_opencv(name):
    import cv2

    from thermscout.cascade.detect import model_path

    path = model_path(name)
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty()
    c = load_model(name)
    assert cc.getOriginalWindowSize() == (c.width, c.height) and len(c.stages) >= 2


def _hits_one_by_one(ver, img, box):
    """The accepted windows centred in ``box``: each region and scale scanned on its own."""
    from thermscout.cascade.detect import _search_region, scan

    c = ver.cascade
    region, origin, px = _search_region(c, img, box, margin=ver.margin, search=ver.search)
    up = max(1.0, 1.0 / ver.scales[0])
    region = cv2.resize(region, (int(round(region.shape[1] * up)), int(round(region.shape[0] * up))),
                        interpolation=cv2.INTER_LINEAR)
    boxes, _ = scan(c, region, scale_factor=ver.scale_factor, step=1, min_height=c.height,
                    max_height=c.height * ver.scales[1] * up)
    cx = origin[0] + (boxes[:, 0] + boxes[:, 2] / 2) * px / up
    cy = origin[1] + (boxes[:, 1] + boxes[:, 3] / 2) * px / up
    x, y, w, h = box
    return int(((cx >= x) & (cx <= x + w) & (cy >= y) & (cy <= y + h)).sum())


def test_hit_counts_in_one_pass_equal_one_scan_per_candidate(tiny_task):
    cascade = tiny_task[0].cascade
    img = _scene(np.random.default_rng(3))
    ver = PersonVerifier(cascade)
    boxes = [[31, 21, 10, 10], [70, 39, 30, 5], [90, 60, 10, 10], [0, 0, 6, 9], [112, 70, 8, 10],
             [28, 18, 16, 14]]
    accepted, region = ver.hit_counts(img, boxes)
    assert accepted.tolist() == [_hits_one_by_one(ver, img, b) for b in boxes]
    assert accepted[0] > 0 and accepted[1] == 0
    assert len(set(region.tolist())) == 1 and region[0] >= accepted.max()
    assert ver.hits(img, boxes[0]) == accepted[0]


def test_scorer_ranks_the_target_over_the_pipe_whatever_their_heat_score(tiny_task):
    cascade = tiny_task[0].cascade
    img = _scene(np.random.default_rng(3))
    cand = Detections.from_lists([[31, 21, 10, 10], [70, 39, 30, 5]], [0.2, 0.9],
                                 masks=(np.ones((10, 10), bool), np.ones((5, 30), bool)))
    # (the tiny cascade accepts fewer of a target's windows than the shipped one does of a person's)
    out = PersonScorer(cascade, half_share=0.05)(Frame(img, 0.0, Units.AGC), cand)
    assert out.scores[0] > 0.5 > out.scores[1]
    assert out.boxes_xywh.tolist() == cand.boxes_xywh.tolist() and out.masks[1].shape == (5, 30)
    accepted, region = PersonScorer(cascade).hit_counts(img, cand.boxes_xywh)
    full = np.minimum(accepted / region / (2 * 0.1), 1.0)
    only = PersonScorer(cascade, half_share=0.1, weight=1.0)(img, cand)
    assert np.allclose(only.scores, full)
    assert np.allclose(PersonScorer(cascade, weight=0.0)(img, cand).scores, cand.scores)
    with pytest.raises(ConfigError, match="half_share"):
        PersonScorer(cascade, half_share=0.0)


def test_scorer_parts_a_group_where_the_cascade_prefers_the_parts(tiny_task):
    cascade = tiny_task[0].cascade
    img = np.clip(np.random.default_rng(5).normal(60, 12, (80, 120)), 0, 255).astype(np.int32)
    img[30:38, 40:48] += 130  # two targets joined by a cooler bridge: one blob, not square
    img[30:38, 52:60] += 130
    img[32:36, 48:52] += 90
    img[30:38, 80:88] += 130  # one target with a cooler column through it
    img[30:38, 83:85] -= 50
    img = np.clip(img, 0, 255).astype(np.uint8)
    pair = np.zeros((8, 20), bool)
    pair[:, :8] = pair[:, 12:] = pair[2:6, 8:12] = True
    cand = Detections.from_lists([[40, 30, 20, 8], [80, 30, 8, 8]], [0.6, 0.6], ids=[0, 1],
                                 masks=(pair, np.ones((8, 8), bool)))
    out = PersonScorer(cascade, half_share=0.05)(Frame(img, 0.0, Units.AGC), cand)
    assert out.ids.tolist() == [0, 0, 1]
    (a, b, whole) = out.boxes_xywh.tolist()
    assert a[0] == 40 and 48 <= a[0] + a[2] <= 51 and 50 <= b[0] <= 52 and b[0] + b[2] == 60
    assert whole == [80, 30, 8, 8]  # its two thin parts are less like a target than it is
    assert min(out.scores[:2]) > 0.5 and [m.shape for m in out.masks[:2]] == [(a[3], a[2]), (b[3], b[2])]
    kept = PersonScorer(cascade, half_share=0.05, split_depth=None)(Frame(img, 0.0, Units.AGC), cand)
    assert kept.boxes_xywh.tolist() == cand.boxes_xywh.tolist() and kept.scores[0] < min(out.scores[:2])
    # the detector sees the pair as one blob and takes the parts, each with its motion share
    from thermscout.detect import Detector

    assert [40, 30, 20, 8] in Detector(mode="single").update(img).boxes_xywh.tolist()
    det = Detector(mode="single", box_margin=1, verifier=PersonScorer(cascade, half_share=0.05))
    got = det.update(img).boxes_xywh.tolist()
    assert [39, 29, 12, 10] in got and [50, 29, 11, 10] in got and len(det.motion_frac) == len(got)
    with pytest.raises(ConfigError, match="split_depth"):
        PersonScorer(cascade, split_depth=0.0)


def test_detector_drops_what_a_verifier_scores_under_min_score():
    from thermscout.detect import Detector

    img = np.clip(np.random.default_rng(1).normal(40, 3, (96, 128)), 0, 255).astype(np.uint8)
    cv2.ellipse(img, (56, 45), (6, 15), 0, 0, 360, 160, -1)  # one warm upright body
    halve = lambda frame, dets: Detections(dets.boxes_xywh, dets.scores / 2, dets.ids, dets.masks)  # noqa: E731
    plain = Detector(mode="single").update(img)
    assert len(plain) == 1 and plain.scores[0] >= 0.5
    assert len(Detector(mode="single", verifier=halve).update(img)) == 0
    low = Detector(mode="single", min_score=0.2, verifier=halve).update(img)
    assert np.allclose(low.scores, plain.scores / 2)
