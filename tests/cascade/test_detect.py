import numpy as np
import pytest

from thermscout.cascade.detect import PartLocator, PersonVerifier, detect, load_model
from thermscout.cascade.errors import CascadeError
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
