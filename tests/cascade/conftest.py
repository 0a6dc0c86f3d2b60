"""A tiny synthetic task: bright squares on noise (positives) against noise images."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.cascade.train import NegativeImage, train_cascade

SIZE = (12, 12)


def squares(n: int, rng: np.random.Generator, size=SIZE) -> np.ndarray:
    w, h = size
    out = rng.normal(60, 12, (n, h, w))
    for i in range(n):
        s = int(rng.integers(6, 9))
        x, y = rng.integers(2, w - s - 1), rng.integers(2, h - s - 1)
        out[i, y : y + s, x : x + s] += rng.uniform(90, 150)
    return np.clip(out, 0, 255).astype(np.uint8)


def noise_images(n: int, rng: np.random.Generator, shape=(96, 128)) -> list[NegativeImage]:
    imgs = []
    for _ in range(n):
        base = rng.normal(90, rng.uniform(15, 40), shape)
        # smooth blobs and edges so the background is not just white noise
        yy, xx = np.mgrid[: shape[0], : shape[1]]
        for _ in range(6):
            cx, cy, r = rng.uniform(0, shape[1]), rng.uniform(0, shape[0]), rng.uniform(2, 12)
            base += rng.uniform(-60, 120) * np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * r * r))
        for _ in range(60):  # bright rectangles of every shape except the positives' squares
            w, h = int(rng.integers(2, 15)), int(rng.integers(2, 15))
            if 5 <= w <= 9 and 5 <= h <= 9:
                continue
            x, y = rng.integers(0, shape[1] - w), rng.integers(0, shape[0] - h)
            base[y : y + h, x : x + w] += rng.uniform(90, 150)
        imgs.append(NegativeImage(np.clip(base, 0, 255).astype(np.uint8)))
    return imgs


@pytest.fixture(scope="session")
def tiny_task():
    rng = np.random.default_rng(7)
    train_pos = squares(400, rng)
    negs = noise_images(12, rng)
    res = train_cascade(train_pos, negs, stages=8, min_hit_rate=0.99, max_false_alarm=0.5,
                        n_neg=800, max_features=1200, rng=1)
    held_pos = squares(400, np.random.default_rng(99))
    held_negs = noise_images(6, np.random.default_rng(98))
    return res, held_pos, held_negs
