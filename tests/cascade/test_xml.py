import cv2
import numpy as np
import pytest

from thermscout.cascade.detect import scan
from thermscout.cascade.errors import CascadeError
from thermscout.cascade.train import NegativeSampler
from thermscout.cascade.xml import read_cascade, to_xml, write_cascade


@pytest.fixture(scope="module")
def saved(tiny_task, tmp_path_factory):
    res = tiny_task[0]
    path = write_cascade(res.cascade, tmp_path_factory.mktemp("xml") / "squares.xml")
    return res.cascade, path


def test_round_trip_keeps_every_number(saved):
    cascade, path = saved
    back = read_cascade(path)
    assert (back.width, back.height) == (cascade.width, cascade.height)
    assert np.array_equal(back.features.rects, cascade.features.rects)
    assert np.array_equal(back.features.weights, cascade.features.weights)
    for a, b in zip(cascade.stages, back.stages):
        assert np.array_equal(a.feature, b.feature)
        for name in ("threshold", "left", "right"):
            assert np.array_equal(getattr(a, name), getattr(b, name))
        assert np.float32(a.stage_threshold) == np.float32(b.stage_threshold)
    assert to_xml(back) == to_xml(cascade)


def test_opencv_loads_it_and_decides_like_thermscout(saved, tiny_task):
    cascade, path = saved
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty()
    assert cc.getOriginalWindowSize() == (cascade.width, cascade.height)
    _, held_pos, held_negs = tiny_task
    sampler = NegativeSampler(held_negs, 12, 12, rng=11)
    hard, _, _ = sampler.collect(cascade.__class__(12, 12, cascade.features, cascade.stages[:1]), 300)
    rng = np.random.default_rng(0)
    flat = np.clip(rng.normal(100, 4, (20, 12, 12)), 0, 255).astype(np.uint8)  # std gate
    windows = np.concatenate([held_pos[:300], hard, flat])
    ours = cascade.accepts(windows)
    theirs = np.array([len(cc.detectMultiScale(w, scaleFactor=1.1, minNeighbors=0)) > 0
                       for w in windows])
    assert 0.2 < ours.mean() < 0.8  # both decisions well represented
    assert np.array_equal(ours, theirs)


def test_one_scale_hits_match_opencv(saved, tiny_task):
    cascade, path = saved
    cc = cv2.CascadeClassifier(str(path))
    img = tiny_task[2][0].image.copy()
    rng = np.random.default_rng(4)
    from .conftest import squares

    for sq in squares(8, rng):  # plant a few targets
        # OpenCV visits even rows and, after rejections, every 4th column
        y, x = 2 * rng.integers(0, (img.shape[0] - 12) // 2), 4 * rng.integers(0, (img.shape[1] - 12) // 4)
        img[y : y + 12, x : x + 12] = sq
    theirs = cc.detectMultiScale(img, scaleFactor=1.5, minNeighbors=0, maxSize=(12, 12))
    boxes, _ = scan(cascade, img, max_height=12)
    ours = {tuple(int(v) for v in b) for b in boxes}
    theirs = {tuple(int(v) for v in b) for b in theirs}
    assert len(theirs) >= 5
    # OpenCV skips the next position after a first-stage rejection; every hit it reports
    # is one of ours, and ours at its evaluated positions agree
    assert theirs <= ours


def test_bad_xml(tmp_path):
    p = tmp_path / "bad.xml"
    p.write_text("<opencv_storage><cascade><stageType>BOOST</stageType>"
                 "<featureType>LBP</featureType></cascade></opencv_storage>")
    with pytest.raises(CascadeError, match="featureType must be HAAR"):
        read_cascade(p)
    p.write_text("not xml <")
    with pytest.raises(CascadeError, match="not valid XML"):
        read_cascade(p)
    with pytest.raises(OSError, match="cannot read cascade"):
        read_cascade(tmp_path / "missing.xml")


def test_opencv_frontal_face_cascade_reads():
    face = read_cascade(cv2.data.haarcascades + "haarcascade_frontalface_default.xml")
    assert (face.width, face.height, len(face.stages)) == (24, 24, 25)
