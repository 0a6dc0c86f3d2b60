"""ROI signal pieces: equalisation (eq. 4-5), frozen frames, sub-pixel following."""

import cv2
import numpy as np
import pytest

from thermscout.errors import UnitsError
from thermscout.types import Frame, Units, is_frozen
from thermscout.vitals.signal import PatchFollower, equalize, subpixel_mean, working_image


def test_equalize_uint8_follows_eq_4_5():
    img = np.random.default_rng(0).integers(60, 120, (50, 50)).astype(np.uint8)
    eq = equalize(img)
    # eq. (4)-(5): the level map is the cumulative histogram, so it is monotonic and the output
    # histogram is spread over the whole range
    order = np.argsort(img.ravel(), kind="stable")
    assert (np.diff(eq.ravel()[order]) >= 0).all()
    assert eq.min() == 0 and eq.max() == 255
    cdf = np.cumsum(np.bincount(img.ravel(), minlength=256)) / img.size
    k = int(np.median(img))
    assert eq[img == k][0] / 255 == pytest.approx(cdf[k], abs=0.03)


def test_equalize_kelvin_maps_to_levels():
    img = (300 + np.random.default_rng(1).standard_normal((40, 40))).astype(np.float32)
    eq = equalize(img)
    assert eq.dtype == np.float32 and eq.max() <= 255 and eq.min() >= 0


def test_frozen_detection():
    a = np.random.default_rng(2).standard_normal((8, 8)).astype(np.float32)
    assert is_frozen(a, a.copy())
    assert not is_frozen(a, a + 1e-3)
    assert not is_frozen(None, a)


def test_working_image_units():
    k = Frame(np.full((4, 4), 300.0, np.float32), 0.0, Units.KELVIN)
    assert working_image(k)[0, 0] == 300.0
    agc = Frame(np.full((4, 4), 7, np.uint8), 0.0, Units.AGC)
    assert working_image(agc).dtype == np.float32
    with pytest.raises(UnitsError, match="calibration"):
        working_image(Frame(np.zeros((4, 4), np.uint16), 0.0, Units.COUNTS))


def texture(shift=(0.0, 0.0), size=80):
    gen = np.random.default_rng(3)
    base = cv2.GaussianBlur(gen.standard_normal((size, size)).astype(np.float32), (0, 0), 2.5) * 5
    m = np.float32([[1, 0, shift[0]], [0, 1, shift[1]]])
    return cv2.warpAffine(base, m, (size, size), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT)


@pytest.mark.parametrize("shift", [(0.3, -0.2), (-0.45, 0.1), (1.7, 2.2)])
def test_follower_recovers_subpixel_shift(shift):
    f = PatchFollower(texture(), (25, 25, 30, 30))
    coarse = (round(shift[0]), round(shift[1]))
    got = f.update(texture(shift), coarse)
    assert got == pytest.approx(shift, abs=0.05)


def test_subpixel_mean_moves_with_the_content():
    img = np.tile(np.arange(20, dtype=np.float32), (20, 1))  # value = x
    assert subpixel_mean(img, (5, 5, 4, 4)) == pytest.approx(6.5)
    assert subpixel_mean(img, (5, 5, 4, 4), (0.5, 0.0)) == pytest.approx(7.0)
