"""Box geometry: the plain-float and the matrix forms agree, on known values."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.boxes import inside_fraction, intersection, iou, iou_matrix


def test_known_values_and_forms_agree() -> None:
    a = np.array([[0, 0, 10, 10], [20, 20, 5, 5], [0, 0, 0, 0]], dtype=float)
    b = np.array([[5, 0, 10, 10], [0, 0, 10, 10]], dtype=float)
    m = iou_matrix(a, b)
    assert m[0] == pytest.approx([50 / 150, 1.0])
    assert m[1] == pytest.approx([0.0, 0.0]) and m[2] == pytest.approx([0.0, 0.0])  # apart; empty
    for i in range(2):
        for j in range(2):
            assert iou(a[i], b[j]) == pytest.approx(m[i, j])
    assert intersection(a[0], b[0]) == 50.0
    assert inside_fraction(a[:1], b)[0] == pytest.approx([0.5, 1.0])


def test_union_holds_every_box():
    from thermscout.boxes import union

    assert union(np.array([[2, 3, 4, 5], [10, 1, 2, 2], [0, 6, 1, 1]])) == (0.0, 1.0, 12.0, 7.0)
    assert union([[5, 5, 0, 0]]) == (5.0, 5.0, 0.0, 0.0)


def test_overlap_box_is_where_two_boxes_meet():
    from thermscout.boxes import overlap_box

    a, b = (0, 0, 10, 10), (5, 2, 10, 4)
    assert overlap_box(a, b).tolist() == [5.0, 2.0, 5.0, 4.0]
    assert intersection(overlap_box(a, b), a) == intersection(a, b)
    assert overlap_box(a, (20, 20, 3, 3))[2:].tolist() == [0.0, 0.0]  # apart: empty
