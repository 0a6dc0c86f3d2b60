import json

import cv2
import numpy as np
import pytest

from thermscout.cascade import data
from thermscout.cascade.errors import CascadeError
from thermscout.errors import SourceError


def _write(folder, images):
    folder.mkdir(parents=True, exist_ok=True)
    for i, img in enumerate(images):
        cv2.imwrite(str(folder / f"{i:03d}.png"), img)


def test_crop_folder_sizes(tmp_path):
    rng = np.random.default_rng(0)
    same = [rng.integers(0, 255, (20, 12), dtype=np.uint8) for _ in range(3)]
    _write(tmp_path / "same", same)
    got = data.load_crops(tmp_path / "same")
    assert got.shape == (3, 20, 12) and np.array_equal(got[1], same[1])
    _write(tmp_path / "mixed", same + [rng.integers(0, 255, (30, 15), dtype=np.uint8)])
    with pytest.raises(CascadeError, match="mixed sizes.*--size"):
        data.load_crops(tmp_path / "mixed")
    assert data.load_crops(tmp_path / "mixed", (12, 20)).shape == (4, 20, 12)
    (tmp_path / "empty").mkdir()
    with pytest.raises(SourceError, match="no images"):
        data.load_crops(tmp_path / "empty")


def test_coco_with_hit_uav_annotation_key(tmp_path):
    img = np.full((60, 80), 40, np.uint8)
    img[10:30, 20:28] = 200  # person
    img[40:50, 50:70] = 220  # car
    cv2.imwrite(str(tmp_path / "a.jpg"), img)
    truth = {"images": [{"id": 5, "filename": "a.jpg", "width": 80, "height": 60}],
             "annotation": [{"id": 1, "image_id": 5, "category_id": 0, "bbox": [20, 10, 8, 20]},
                            {"id": 2, "image_id": 5, "category_id": 1, "bbox": [50, 40, 20, 10]},
                            {"id": 3, "image_id": 5, "category_id": 4, "bbox": [0, 0, 5, 5]}]}
    (tmp_path / "t.json").write_text(json.dumps(truth))
    items = data.load_coco(tmp_path / "t.json", tmp_path)
    assert len(items) == 1
    assert items[0].boxes_xywh.tolist() == [[20, 10, 8, 20]]
    assert len(items[0].exclude_xywh) == 2  # the person and DontCare, not the car
    pos = data.positives_from_annotated(items, (12, 20), margin=0.0)
    assert pos.shape == (1, 20, 12)
    # widened to the 12:20 aspect: the bright body sits in the middle columns
    assert pos[0, 5:15, 4:8].mean() > 150 and pos[0, 10, 0] < 120
    neg = data.negatives_from_annotated(items)
    assert neg[0].exclude_xywh.shape == (2, 4)


def test_coco_errors(tmp_path):
    (tmp_path / "x.json").write_text("{}")
    with pytest.raises(SourceError, match="annotation"):
        data.load_coco(tmp_path / "x.json", tmp_path)


def test_augment_keeps_originals_and_varies_copies():
    win = np.zeros((10, 20, 12), np.uint8)
    win[:, 5:15, 2:6] = 200  # asymmetric: a flip moves it
    out = data.augment(win, copies=2, rng=1)
    assert out.shape == (30, 20, 12) and out.dtype == np.uint8
    assert np.array_equal(out[:10], win)
    right = out[10:, 5:15, 7:11].mean(axis=(1, 2)) > 100
    assert 0 < right.sum() < 20  # some copies flipped, some not
    assert not np.array_equal(out[10], out[20])


def test_to_gray8_refuses_wide_arrays():
    with pytest.raises(CascadeError, match="uint8"):
        data.to_gray8(np.zeros((4, 4), np.uint16))


def test_equalised_kelvin_keeps_a_person_in_a_hot_room_above_the_std_gate():
    from thermscout.types import Frame, Units

    rng = np.random.default_rng(0)
    temp_k = (306.0 + rng.normal(0, 0.05, (120, 160))).astype(np.float32)  # 33 C air
    temp_k[10:30, 10:40] = 360.0  # a radiator sets the linear span
    temp_k[60:90, 80:92] = 307.5  # a person 1.5 K above the air
    frame = Frame(temp_k, 0.0, Units.KELVIN)
    win = (slice(55, 95), slice(74, 98))
    lo, hi = float(temp_k.min()), float(temp_k.max())
    linear = data.to_gray8(frame, span_k=(lo, hi))[win]
    equal = data.to_gray8(frame)[win]
    assert linear.std() < 10 < equal.std()
    assert equal[10:30, 8:16].mean() > equal[:4].mean() + 30  # the person is brighter
