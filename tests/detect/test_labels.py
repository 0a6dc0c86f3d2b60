"""Connected components with stats from the nonzero pixels equal OpenCV's own."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.detect.labels import components_with_stats


def _opencv(mask: np.ndarray):
    n, labels, stats, _ = cv2.connectedComponentsWithStatsWithAlgorithm(mask, 8, cv2.CV_32S, cv2.CCL_BBDT)
    return n, labels, stats


def _same(mask: np.ndarray) -> bool:
    (n, lab, st), (n2, lab2, st2) = components_with_stats(mask), _opencv(mask)
    return n == n2 and np.array_equal(lab, lab2) and np.array_equal(st, st2)


def test_random_masks_give_opencvs_labels_and_stats() -> None:
    rng = np.random.default_rng(7)
    for _ in range(300):
        h, w = (int(v) for v in rng.integers(1, 70, 2))
        m = ((rng.random((h, w)) < rng.random()) * 255).astype(np.uint8)
        if rng.random() < 0.4:  # blobs rather than specks
            m = cv2.dilate(m, np.ones((3, 3), np.uint8))
        assert _same(m)
        if h > 1 and w > 1:  # a view into a larger mask (the detector labels a box of it)
            assert _same(m[1:, 1:])


@pytest.mark.parametrize("case", ["empty", "full", "one pixel", "background off one side"])
def test_edge_cases_give_opencvs_labels_and_stats(case: str) -> None:
    m = np.zeros((12, 16), np.uint8)
    if case == "full":
        m[:] = 255
    elif case == "one pixel":
        m[5, 7] = 255
    elif case == "background off one side":
        m[:, :4] = 255  # the first column holds no zero: the background's box is narrower
        m[2:5, 8:11] = 255
    assert _same(m)
    n, _, st = components_with_stats(m)
    assert n == {"empty": 1, "full": 2, "one pixel": 2, "background off one side": 3}[case]
    if case == "one pixel":
        assert st[1].tolist() == [7, 5, 1, 1, 1]
