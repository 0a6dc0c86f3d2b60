import numpy as np
import pytest

from thermscout.cascade.errors import CascadeError
from thermscout.cascade.features import (
    feature_values,
    haar_features,
    integral,
    window_norm,
    window_stack_values,
)


def brute(window: np.ndarray, rects: np.ndarray, weights: np.ndarray) -> float:
    total = 0.0
    for (x, y, w, h), wt in zip(rects, weights):
        total += float(wt) * float(window[y : y + h, x : x + w].astype(np.int64).sum())
    return total


def test_integral_features_equal_brute_force_sums():
    rng = np.random.default_rng(0)
    windows = rng.integers(0, 256, (20, 20, 12)).astype(np.uint8)
    feats = haar_features(12, 20, mode="core", max_features=300, rng=3)
    vals, valid = window_stack_values(windows, feats)
    inner = windows[:, 1:-1, 1:-1].astype(np.float64)
    area = inner[0].size
    std = inner.reshape(len(windows), -1).std(axis=1)
    assert valid.all()  # uniform noise has std ~74 > 10
    for i in range(len(windows)):
        want = np.array([brute(windows[i], feats.rects[f], feats.weights[f]) for f in range(len(feats))])
        np.testing.assert_allclose(vals[i], want / (area * std[i]), rtol=2e-6, atol=1e-9)


def test_stack_and_image_evaluation_agree_exactly():
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (40, 50)).astype(np.uint8)
    feats = haar_features(12, 20, max_features=500, rng=1)
    ys, xs = np.mgrid[0:21:3, 0:39:5]
    ys, xs = ys.ravel(), xs.ravel()
    ii, sq = integral(image)
    base = ys * 51 + xs
    norm, _ = window_norm(ii.ravel(), sq.ravel(), base, 51, 12, 20)
    from_image = feature_values(ii.ravel(), base, 51, feats, norm)
    crops = np.stack([image[y : y + 20, x : x + 12] for y, x in zip(ys, xs)])
    from_stack, _ = window_stack_values(crops, feats)
    assert np.array_equal(from_image, from_stack)


def test_features_are_zero_on_flat_patches_and_inside_the_window():
    feats = haar_features(10, 14, mode="core")
    areas = feats.rects[:, :, 2] * feats.rects[:, :, 3]
    assert np.all((areas * feats.weights).sum(axis=1) == 0)
    x, y, w, h = (feats.rects[:, :, i] for i in range(4))
    used = feats.weights != 0
    assert np.all((x + w <= 10)[used]) and np.all((y + h <= 14)[used])


def test_std_gate_follows_opencv():
    flat = np.full((1, 12, 12), 100, np.uint8)
    low = (100 + (np.indices((12, 12)).sum(0) % 2) * 8).astype(np.uint8)[None]  # std 4
    high = (100 + (np.indices((12, 12)).sum(0) % 2) * 60).astype(np.uint8)[None]  # std 30
    feats = haar_features(12, 12, max_features=10)
    for win, ok in ((flat, False), (low, False), (high, True)):
        _, valid = window_stack_values(win, feats)
        assert bool(valid[0]) is ok


@pytest.mark.parametrize("dtype", [np.uint16, np.float32])
def test_non_8bit_windows_are_refused(dtype):
    with pytest.raises(CascadeError, match="8-bit"):
        integral(np.zeros((2, 12, 12), dtype))


def test_bad_feature_options():
    with pytest.raises(CascadeError, match="mode"):
        haar_features(12, 12, mode="tilted")
    with pytest.raises(CascadeError, match="at least 3x3"):
        haar_features(2, 12)
