"""Crafted thermal scenes with a known answer: a textured room, warm people, a warm pipe."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from thermscout.detect.motion import compensate
from thermscout.types import Frame, Units

AMBIENT_K = 293.0
PERSON_K = 305.0
PIPE_K = 309.0


def make_scene(
    n: int = 12,
    *,
    size: tuple[int, int] = (320, 256),
    pan_px: tuple[float, float] = (0.0, 0.0),
    person_v_px: tuple[float, float] | None = (2.0, 0.0),
    person_xy: tuple[float, float] = (80.0, 120.0),
    pipe: bool = True,
    seed: int = 0,
    fps: float = 30.0,
) -> tuple[list[Frame], list[tuple[float, float, float, float]]]:
    """Frames (kelvin) and the true box of the person in each (empty list entries if none)."""
    w, h = size
    rng = np.random.default_rng(seed)
    big = np.full((h + 200, w + 300), AMBIENT_K, np.float32)
    big += cv2.GaussianBlur(rng.normal(0, 1, big.shape).astype(np.float32), (0, 0), 4) * 4.0
    if pipe:
        big[150:158, 100:420] = PIPE_K  # a warm pipe, part of the (still) scene
    frames, boxes = [], []
    yy, xx = np.mgrid[0:h, 0:w]
    for t in range(n):
        f = compensate(big, pan_px[0] * t, pan_px[1] * t)[100:100 + h, 150:150 + w].copy()
        box = None
        if person_v_px is not None:
            cx = person_xy[0] + person_v_px[0] * t
            cy = person_xy[1] + person_v_px[1] * t
            body = ((xx - cx) / 10.0) ** 2 + ((yy - cy) / 32.0) ** 2 < 1.0
            f[body] = PERSON_K
            ys, xs = np.nonzero(body)
            box = (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1)
        f += rng.normal(0, 0.05, f.shape).astype(np.float32)
        frames.append(Frame(f.astype(np.float32), t / fps, Units.KELVIN, t))
        boxes.append(box)
    return frames, boxes


def to_agc(frames: list[Frame]) -> list[Frame]:
    """The same frames as an 8-bit camera would show them (fixed 15–45 °C span)."""
    out = []
    for f in frames:
        a = np.clip((f.data - 288.15) * (255.0 / 30.0), 0, 255).astype(np.uint8)
        out.append(Frame(a, f.t_s, Units.AGC, f.index))
    return out


def iou(a, b) -> float:
    ax0, ay0, aw, ah = a
    bx0, by0, bw, bh = b
    iw = max(0.0, min(ax0 + aw, bx0 + bw) - max(ax0, bx0))
    ih = max(0.0, min(ay0 + ah, by0 + bh) - max(ay0, by0))
    inter = iw * ih
    return inter / (aw * ah + bw * bh - inter)


@pytest.fixture(name="make_scene")
def make_scene_fixture():
    return make_scene


@pytest.fixture(name="to_agc")
def to_agc_fixture():
    return to_agc


@pytest.fixture(name="iou")
def iou_fixture():
    return iou
