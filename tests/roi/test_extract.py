"""ROI extraction of paper 000 §III-B: threshold interval, region sizes, NMS at 65 %."""

import numpy as np
import pytest

from thermscout.errors import ConfigError
from thermscout.roi import extract_rois, nms, square_roi, threshold_regions


def test_nms_keeps_the_right_boxes():
    boxes = np.array([
        [0, 0, 20, 20],    # 0: best
        [2, 2, 10, 10],    # 1: wholly inside 0 -> dropped (IoU would keep it: 0.25)
        [15, 0, 20, 20],   # 2: 25 % of it inside 0 -> kept
        [50, 50, 10, 10],  # 3: apart -> kept
        [48, 50, 10, 10],  # 4: 80 % inside 3 -> dropped
        [6, 0, 20, 20],    # 5: 70 % inside 0 -> dropped
    ], float)
    scores = np.array([0.9, 0.8, 0.7, 0.6, 0.5, 0.4])
    assert nms(boxes, scores).tolist() == [0, 2, 3]
    # just under the 65 % overlap a box survives
    assert nms(boxes[[0, 5]], scores[[0, 5]], overlap=0.71).tolist() == [0, 1]


def test_nms_orders_by_score():
    boxes = np.array([[0, 0, 10, 10], [30, 30, 10, 10]], float)
    assert nms(boxes, np.array([0.1, 0.9])).tolist() == [1, 0]


def blobs():
    img = np.full((120, 120), 300.0, np.float32)
    img[5:12, 5:12] = 307.0      # 49 px: too small
    img[30:50, 30:50] = 307.0    # 400 px: kept
    img[60:110, 60:110] = 307.0  # 2500 px: too large
    img[30:50, 80:100] = 305.0   # 400 px but outside [T2 - 0.5, T2]
    return img


def test_threshold_interval_and_area_limits():
    regs = threshold_regions(blobs(), band=0.5)
    assert len(regs) == 1
    x, y, w, h = regs[0].box_xywh
    # the 5x5 Gaussian softens the edges: the region may lose its outermost ring
    assert abs(x - 30) <= 1 and abs(y - 30) <= 1 and 320 <= regs[0].area_px <= 440


def test_wider_band_takes_the_cooler_blob_too():
    regs = threshold_regions(blobs(), band=2.5)
    xs = sorted(r.box_xywh[0] for r in regs)
    assert len(xs) == 2 and abs(xs[0] - 30) <= 1 and abs(xs[1] - 80) <= 1


@pytest.mark.parametrize("size", [10, 30, 60])
def test_paper_roi_sizes(size):
    rois = extract_rois(blobs(), band=0.5, size_px=size)
    assert len(rois) == 1
    x, y, w, h = rois[0]
    assert w == h == size and 0 <= x <= 120 - size and 0 <= y <= 120 - size


def test_square_roi_is_clipped_into_the_image():
    assert square_roi((2, 2), 10, (50, 50)) == (0, 0, 10, 10)
    assert square_roi((49, 49), 60, (50, 50)) == (0, 0, 50, 50)


def test_bad_parameters():
    with pytest.raises(ConfigError, match="band"):
        threshold_regions(blobs(), band=0)
    with pytest.raises(ConfigError, match="min_area_px"):
        threshold_regions(blobs(), band=1, min_area_px=10, max_area_px=5)
