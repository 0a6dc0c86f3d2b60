"""A still camera's person heights learned from walkers, and the cut of a far person from a near one."""

from __future__ import annotations

import numpy as np
import pytest

from thermscout.boxes import iou
from thermscout.detect import Detector
from thermscout.detect.fusion import Blob
from thermscout.detect.heights import HeightModel
from thermscout.detect.occlusion import MergeKeeper
from thermscout.types import Frame, Units

SHAPE = (256, 320)
K, V0 = 0.45, 100.0  # the ground of these tests: h = K (foot - V0)


def _box(x: float, foot: float, k: float = K, v0: float = V0) -> tuple[int, int, int, int]:
    """The box of a standing person whose feet are at row ``foot`` (a third as wide as tall)."""
    h = int(round(k * (foot - v0)))
    return int(round(x)), int(round(foot)) - h, max(1, h // 3), h


def _taught(k: float = K, v0: float = V0, feet: tuple[float, float] = (150.0, 240.0), seed: int = 0) -> HeightModel:
    """A model fed walkers at feet rows across ``feet`` for 200 frames: 3 % spread of heights,
    and a quarter of the samples wrong (merged pairs 1.5x as tall, hidden feet 0.6x)."""
    rng = np.random.default_rng(seed)
    model = HeightModel()
    for _ in range(200):
        boxes = []
        for foot in rng.uniform(*feet, size=3):
            x, y, w, h = _box(rng.uniform(20, 280), foot, k, v0)
            h2 = h * rng.normal(1.0, 0.03) * rng.choice([1.0, 1.5, 0.6], p=[0.75, 0.125, 0.125])
            boxes.append(np.array([x, y + h - h2, w, h2]))
        model.learn(boxes, SHAPE)
    return model


def test_the_fit_recovers_the_ground_from_walkers_with_wrong_samples_among_them() -> None:
    model = _taught()
    assert model.fit is not None
    k, v0 = model.fit
    assert abs(k - K) < 0.02 and abs(v0 - V0) < 3.0
    assert abs(model.height(200.0) - K * 100.0) < 1.5
    # a person whose head is at row 144 stands with their feet at 180: 36 px tall
    assert abs(model.height_below(144.0) - 36.0) < 1.5


@pytest.mark.parametrize("case", ["one row", "head height", "too few"])
def test_no_fit_without_rows_to_span_or_with_the_camera_at_head_height(case: str) -> None:
    """Walkers all at one distance give no slope; a camera at head height (heads on one row)
    sees no one above another; a few dozen samples are no fit yet."""
    if case == "one row":
        model = _taught(feet=(200.0, 204.0))
    elif case == "head height":
        model = _taught(k=0.95, v0=60.0)
    else:
        model = HeightModel()
        for t in range(40):
            model.learn([np.array(_box(100 + t, 150 + 2 * t), float)], SHAPE)
    assert model.fit is None
    assert model.height(200.0) is None


def _blob(boxes: list[tuple[int, int, int, int]]) -> Blob:
    """One blob of ellipses filling ``boxes`` (people merged in the image)."""
    x0, y0 = min(b[0] for b in boxes), min(b[1] for b in boxes)
    x1, y1 = max(b[0] + b[2] for b in boxes), max(b[1] + b[3] for b in boxes)
    yy, xx = np.mgrid[y0:y1, x0:x1]
    m = np.zeros((y1 - y0, x1 - x0), bool)
    for x, y, w, h in boxes:
        m |= ((xx - x - (w - 1) / 2) / (w / 2)) ** 2 + ((yy - y - (h - 1) / 2) / (h / 2)) ** 2 <= 1.0
    return Blob((x0, y0, x1 - x0, y1 - y0), m, 1.0)


def test_a_far_person_above_a_near_ones_head_is_cut_from_them() -> None:
    model = _taught()
    near, far = _box(100, 220), _box(103, 180)  # far: feet hidden behind the near one
    parts = model.cut(_blob([near, far]), SHAPE)
    assert parts is not None and len(parts) == 2
    got = [p.box_xywh for p in parts]
    assert max(iou(far, g) for g in got) >= 0.7 and max(iou(near, g) for g in got) >= 0.7


def test_a_far_walker_seen_by_head_and_chest_above_a_near_one_gets_a_walkers_width() -> None:
    """Above the near one's head only the far walker's head and chest show (8 px wide); their
    striding arms and legs, 16 px wide, lie in the rows they share with the near one.  The far
    box is as wide as the walkers the model learned from (a third of their height), not the
    chest's width."""
    model = _taught()
    near, far = _box(98, 222), (100, 144, 16, 36)
    parts = model.cut(_blob([near, (105, 144, 6, 8), (104, 150, 8, 18), (100, 167, 16, 13)]), SHAPE)
    assert parts is not None and len(parts) == 2
    got = [p.box_xywh for p in parts]
    assert max(iou(far, g) for g in got) >= 0.7 and max(iou(near, g) for g in got) >= 0.9, got


@pytest.mark.parametrize("case", ["alone", "arms up", "lying", "bottom edge", "no fit"])
def test_one_person_is_not_cut(case: str) -> None:
    """A person of the expected height, one with raised arms (1.2x as tall), one lying (wider
    than tall): kept whole; so is a far-and-near pair cut by the frame's bottom edge (the feet
    are out of view), and any blob before the model has a fit."""
    model = HeightModel() if case == "no fit" else _taught()
    x, y, w, h = _box(100, 220)
    if case == "alone" or case == "no fit":
        blob = _blob([(x, y, w, h)] if case == "alone" else [_box(100, 220), _box(103, 180)])
    elif case == "arms up":
        blob = _blob([(x, y, w, h), (x + 1, y - int(0.2 * h), 2, int(0.4 * h)), (x + w - 3, y - int(0.2 * h), 2, int(0.4 * h))])
    elif case == "lying":
        blob = _blob([(x - 30, 220 - 14, 60, 14)])
    else:
        blob = _blob([_box(100, 256), _box(103, 200)])  # (cut were it clear of the edge)
    assert model.cut(blob, SHAPE) is None


def _stream(n: int, pair_from: int) -> tuple[list[Frame], list[tuple[int, int, int, int]]]:
    """Walkers crossing a still camera's view alone at two distances; from frame ``pair_from`` a
    far and a near person walk in together, the far one's head above the near one's (one blob
    from the first frame).  Returns the frames and the pair's boxes in the last frame."""
    rng = np.random.default_rng(5)
    h, w = SHAPE
    yy, xx = np.mgrid[0:h, 0:w]
    frames = []
    pair: list[tuple[int, int, int, int]] = []
    for t in range(n):
        f = np.full((h, w), 288.0, np.float32) + rng.normal(0, 0.05, (h, w)).astype(np.float32)
        people = [_box(20 + 1.5 * t, 170), _box(290 - 1.2 * t, 235)]
        if t >= pair_from:
            s = t - pair_from
            pair = [_box(40 + 1.4 * s, 186), _box(36 + 1.4 * s, 225)]
            people += pair
        for x, y, bw, bh in people:
            body = ((xx - x - (bw - 1) / 2) / (bw / 2)) ** 2 + ((yy - y - (bh - 1) / 2) / (bh / 2)) ** 2 <= 1.0
            f[body] = 304.0
        frames.append(Frame(f, t / 30.0, Units.KELVIN, t))
    return frames, pair


def test_a_pair_walking_in_one_above_the_other_is_found_as_two() -> None:
    """The detector learns the ground from the walkers, then reports the pair that never showed
    apart as two people."""
    frames, pair = _stream(200, 150)
    det = Detector(mode="still", fps=30.0)
    for f in frames:
        out = det.update(f)
    assert det._heights.fit is not None
    got = [tuple(b) for b, s in zip(out.boxes_xywh, out.scores) if s >= 0.5]
    assert all(max(iou(p, g) for g in got) >= 0.5 for p in pair), (pair, got)


def test_the_papers_fusion_learns_no_heights() -> None:
    """The paper's fusion reports motion regions, whose boxes do not follow the ground."""
    frames, _ = _stream(160, 150)
    det = Detector(mode="still", fps=30.0, paper_fusion=True)
    for f in frames:
        det.update(f)
    assert det._heights.fit is None


def _rects(parts: list[tuple[int, int, int, int]], score: float = 1.0) -> Blob:
    """One blob of filled rectangles."""
    x0, y0 = min(p[0] for p in parts), min(p[1] for p in parts)
    x1, y1 = max(p[0] + p[2] for p in parts), max(p[1] + p[3] for p in parts)
    m = np.zeros((y1 - y0, x1 - x0), bool)
    for x, y, w, h in parts:
        m[y - y0:y - y0 + h, x - x0:x - x0 + w] = True
    return Blob((x0, y0, x1 - x0, y1 - y0), m, score)


@pytest.mark.parametrize("learned", [True, False])
def test_a_near_person_under_a_far_walker_comes_out_whole_not_as_legs(learned: bool) -> None:
    """A far walker the memory knows meets a nearer person whose head and shoulders lie within
    the walker's box: what the walker's box leaves is the near one's legs.  With the ground's
    heights the near person is reported to the height a person standing there has."""
    model = _taught() if learned else None
    keep = MergeKeeper(30.0)
    for t in range(12):  # the far walker alone, feet at row 195 (43 px tall), 2 px a frame
        keep.apply([_rects([(60 + 2 * t, 152, 20, 43)])], SHAPE, still=True, heights=model)
    far, near = (84, 152, 20, 43), (84, 174, 22, 61)  # near: feet at 235, 61 px tall
    torso, legs = (87, 174, 16, 21), (84, 195, 22, 40)  # (the torso within the walker's columns)
    out = keep.apply([_rects([far, torso, legs])], SHAPE, still=True, heights=model)
    boxes = [o.box_xywh for o in out]
    assert max(iou(b, far) for b in boxes) >= 0.8, boxes
    best = max(iou(b, near) for b in boxes)
    assert (best >= 0.8) if learned else (best < 0.7), boxes


@pytest.mark.parametrize("case", ["whole", "no fit", "feet hidden"])
def test_a_walker_seen_whole_does_not_reach_lower_at_once(case: str) -> None:
    """A walker whose trail shows them whole (as tall as the ground says at their feet' row)
    meets the head of someone nearer at their knees: they are reported down to their feet.
    Without the ground's heights, or for a walker seen short for their row (feet hidden: the
    legs may come into view), the blob is left whole."""
    model = None if case == "no fit" else _taught()
    tall = 43 if case != "feet hidden" else 26  # feet at row 195: 43 px whole
    keep = MergeKeeper(30.0)
    for t in range(14):
        keep.apply([_rects([(60 + 2 * t, 195 - tall, 14, tall)])], SHAPE, still=True, heights=model)
    walker = (88, 195 - tall, 14, tall)
    out = keep.apply([_rects([walker, (90, 195, 10, 12)])], SHAPE, still=True, heights=model)
    boxes = [o.box_xywh for o in out]
    if case == "whole":
        assert boxes == [walker]
    else:
        assert boxes == [(88, 195 - tall, 14, tall + 12)]


@pytest.mark.parametrize("foot", [60, 150])
def test_a_still_warm_patch_above_the_horizon_is_no_one(foot: int) -> None:
    """Once the walkers have taught the ground (horizon at row 100), a motionless warm figure of
    a person's size that ends above the horizon (a lit window on a facade) scores under the
    operating point; the same figure standing on the ground (feet at row 150) is a person."""
    frames, _ = _stream(160, 10_000)
    x, _, w, h = _box(300, 150)
    patch = (x, foot - h, w, h)
    yy, xx = np.mgrid[0:SHAPE[0], 0:SHAPE[1]]
    body = ((xx - x - (w - 1) / 2) / (w / 2)) ** 2 + ((yy - patch[1] - (h - 1) / 2) / (h / 2)) ** 2 <= 1.0
    det = Detector(mode="still", fps=30.0)
    scores = []
    for f in frames:
        data = f.data.copy()
        data[body] = 304.0
        out = det.update(Frame(data, f.t_s, f.units, f.index))
        scores.append(max([s for b, s in zip(out.boxes_xywh, out.scores) if iou(tuple(b), patch) >= 0.5] + [0.0]))
    assert det._heights.fit is not None
    if foot < 100:
        assert max(scores[-20:]) < 0.5
    else:
        assert min(scores[-20:]) >= 0.5


def test_a_walker_over_someone_coming_in_at_the_edge_keeps_them() -> None:
    """The part below a walker's feet is someone remembered whom the memory does not keep apart
    yet (at the frame's edge): the blob is not cut at the walker's feet, and both are found."""
    model = _taught()
    keep = MergeKeeper(30.0)
    edge = (0, 186, 16, 54)
    for t in range(14):
        keep.apply([_rects([(22 - t, 152, 14, 43)]), _rects([edge])], SHAPE, still=True, heights=model)
    walker = (8, 152, 14, 43)
    out = keep.apply([_rects([walker, edge])], SHAPE, still=True, heights=model)
    boxes = [o.box_xywh for o in out]
    assert max(iou(b, walker) for b in boxes) >= 0.8 and max(iou(b, edge) for b in boxes) >= 0.5, boxes


def test_a_walker_over_a_near_person_the_ground_shows_whole_keeps_them() -> None:
    """A far walker seen whole (feet at row 194) and a near person below them (feet at 230) make
    one blob too tall for its bottom row, too small for a walker's newcomer: the ground's heights
    cut it into the two, and the walker's feet do not cut the near one off."""
    model = _taught()
    keep = MergeKeeper(30.0)
    for t in range(14):
        keep.apply([_blob([(58 + 2 * t, 152, 20, 42)])], SHAPE, still=True, heights=model)
    far, near = (86, 152, 20, 42), _box(87, 230)
    boxes = [o.box_xywh for o in keep.apply([_blob([far, near])], SHAPE, still=True, heights=model)]
    assert max(iou(b, far) for b in boxes) >= 0.8 and max(iou(b, near) for b in boxes) >= 0.8, boxes
