import numpy as np

from thermscout.cascade.groups import peak_parts


def _pair(bridge: int) -> tuple[np.ndarray, np.ndarray]:
    """Two warm heads (190 levels) 4 px apart, joined by a bridge of ``bridge`` levels, on 60."""
    img = np.full((40, 60), 60, np.uint8)
    img[10:20, 10:20] = 190
    img[10:20, 24:34] = 190
    img[12:18, 20:24] = bridge
    mask = img[10:20, 10:34] > 100
    return img, mask


def test_two_peaks_over_a_cool_bridge_are_two_parts():
    img, mask = _pair(130)
    parts = peak_parts(img, [10, 10, 24, 10], mask, depth=20)
    assert len(parts) == 2
    (a, ma), (b, mb) = sorted(parts, key=lambda p: p[0][0])
    assert a[0] == 10 and a[1] == 10 and a[3] == 10 and 20 <= a[0] + a[2] <= 23  # the left head, whole
    assert 21 <= b[0] <= 24 and b[0] + b[2] == 34 and b[3] == 10
    assert ma.shape == (a[3], a[2]) and mb.shape == (b[3], b[2]) and ma.all(axis=0).any()
    assert ma.sum() + mb.sum() >= mask.sum() - 12  # (only the line across the 6-row bridge is left out)


def test_one_peak_or_a_shallow_saddle_is_one_blob():
    img, mask = _pair(180)  # the saddle 10 levels under the heads
    assert peak_parts(img, [10, 10, 24, 10], mask, depth=20) == []
    assert len(peak_parts(img, [10, 10, 24, 10], mask, depth=5)) == 2
    img = np.full((40, 60), 60, np.uint8)
    yy, xx = np.mgrid[0:40, 0:60]
    img[:] = np.clip(60 + 140 * np.exp(-((xx - 30) ** 2 + (yy - 20) ** 2) / 60.0), 0, 255)
    mask = img[10:30, 20:40] > 100
    assert peak_parts(img, [20, 10, 20, 20], mask) == []
    # a box that does not fit its mask or the image: no parts
    assert peak_parts(img, [50, 30, 20, 20], np.ones((20, 20), bool)) == []
    assert peak_parts(img, [20, 10, 20, 20], np.ones((5, 5), bool)) == []
