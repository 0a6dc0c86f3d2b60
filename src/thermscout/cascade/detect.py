"""thermscout's own evaluation of a cascade over images: multi-scale scanning, person
verification of detector candidates, and head/hand location inside a person box."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from thermscout.boxes import iou_matrix
from thermscout.cascade.data import crop_window, to_gray8, window_box
from thermscout.cascade.errors import CascadeError, ConfigError
from thermscout.cascade.features import integral
from thermscout.cascade.groups import PEAK_DEPTH, peak_parts
from thermscout.cascade.model import Cascade
from thermscout.types import Detections, Frame

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
# PersonScorer: the share of a candidate's windows the person cascade accepts that scores 0.5,
# and the weight of the cascade against the detector's score (both chosen on the HIT-UAV train
# split, docs/cascade.md).
HALF_SHARE = 0.22
SCORE_WEIGHT = 0.8


def model_path(name: str) -> Path:
    """Path of a shipped model ("person", "head", "hand") or of an XML file."""
    p = Path(name)
    if p.suffix == ".xml":
        return p
    path = MODELS_DIR / f"{name}.xml"
    if not path.is_file():
        have = ", ".join(sorted(q.stem for q in MODELS_DIR.glob("*.xml"))) or "none"
        raise CascadeError(f"no shipped cascade {name!r} (shipped: {have})")
    return path


@lru_cache(maxsize=16)
def _load(path: str) -> Cascade:
    from thermscout.cascade.xml import read_cascade

    return read_cascade(path)


def load_model(model: str | Path | Cascade) -> Cascade:
    if isinstance(model, Cascade):
        return model
    return _load(str(model_path(str(model))))


def scan(
    cascade: Cascade,
    img8: np.ndarray,
    *,
    scale_factor: float = 1.1,
    min_height: float | None = None,
    max_height: float | None = None,
    step: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """All windows the cascade accepts: boxes_xywh float (M, 4) in image pixels, scores (M,)
    (last stage sum above its threshold). Scales grow by ``scale_factor`` from the window size
    (or ``min_height``); ``step`` defaults to OpenCV's (2 px below scale 2, then 1 px)."""
    if scale_factor <= 1.0:
        raise ConfigError(f"scale_factor must be > 1, got {scale_factor}")
    h0, w0 = img8.shape
    ww, wh = cascade.size
    s = max(1.0, (min_height or wh) / wh)
    boxes, scores = [], []
    while w0 / s >= ww and h0 / s >= wh and (max_height is None or wh * s <= max_height * 1.0001):
        size = (int(round(w0 / s)), int(round(h0 / s)))
        img = img8 if s == 1.0 else cv2.resize(img8, size, interpolation=cv2.INTER_LINEAR)
        h, w = img.shape
        st = step or (1 if s > 2 else 2)
        ys, xs = np.mgrid[0 : h - wh + 1 : st, 0 : w - ww + 1 : st]
        ys, xs = ys.ravel(), xs.ravel()
        if len(xs):
            ii, sq = integral(img)
            depth, score = cascade.evaluate(ii.reshape(-1), sq.reshape(-1), ys * (w + 1) + xs, w + 1)
            ok = depth == len(cascade.stages)
            sx, sy = w0 / w, h0 / h
            boxes.append(np.stack([xs[ok] * sx, ys[ok] * sy, np.full(ok.sum(), ww * sx),
                                   np.full(ok.sum(), wh * sy)], 1))
            scores.append(score[ok])
        s *= scale_factor
    if not boxes:
        return np.zeros((0, 4)), np.zeros(0, dtype=np.float32)
    return np.concatenate(boxes), np.concatenate(scores)


def group(boxes: np.ndarray, scores: np.ndarray, *, min_neighbors: int = 3, eps: float = 0.2):
    """Merge overlapping hits with OpenCV's groupRectangles; score = best member's score."""
    if len(boxes) == 0 or min_neighbors <= 0:
        return boxes, scores
    rects = [list(map(int, np.rint(b))) for b in boxes]
    merged, _ = cv2.groupRectangles(rects, min_neighbors, eps)
    if len(merged) == 0:
        return np.zeros((0, 4)), np.zeros(0, dtype=np.float32)
    merged = np.asarray(merged, dtype=np.float64).reshape(-1, 4)
    out = np.empty(len(merged), dtype=np.float32)
    for i, m in enumerate(merged):
        out[i] = scores[iou_matrix(boxes, m)[:, 0] > 0.3].max(initial=0.0)
    return merged, out


def _score01(margin: np.ndarray) -> np.ndarray:
    return (1.0 - np.exp(-np.maximum(margin, 0.0) - 0.5)).astype(np.float64)


def detect(
    model: str | Path | Cascade,
    image: Frame | np.ndarray,
    *,
    scale_factor: float = 1.1,
    min_neighbors: int = 3,
    min_height: float | None = None,
    max_height: float | None = None,
) -> Detections:
    """Multi-scale detection over a whole image, hits grouped as ``detectMultiScale`` does."""
    cascade = load_model(model)
    boxes, scores = scan(cascade, to_gray8(image), scale_factor=scale_factor,
                         min_height=min_height, max_height=max_height)
    boxes, scores = group(boxes, scores, min_neighbors=min_neighbors)
    return Detections.from_lists(boxes, _score01(scores))


def _search_region(
    cascade: Cascade, img8: np.ndarray, box_xywh: Sequence[float], *, margin: float, search: float
) -> tuple[np.ndarray, np.ndarray, float]:
    """The neighbourhood of a candidate resampled so its window-shaped box is the cascade size.
    Returns the region image, its top-left in the frame and frame pixels per region pixel."""
    wb = window_box(box_xywh, cascade.size, margin)
    scale = wb[3] / cascade.height
    reg = np.array([wb[0] - search * wb[2], wb[1] - search * wb[3],
                    wb[2] * (1 + 2 * search), wb[3] * (1 + 2 * search)])
    size = (int(round(reg[2] / scale)), int(round(reg[3] / scale)))
    return crop_window(img8, reg, size), reg[:2], scale


class PersonVerifier:
    """Keeps the candidate person boxes in which the person cascade fires.

    Use as ``Detector(verifier=PersonVerifier())``: called with ``(frame, detections)``, it
    resamples each candidate's neighbourhood so the candidate fills the cascade window, scans
    scales ``scales`` around it, and keeps the candidate when at least ``min_hits`` windows
    whose centre lies inside the candidate are accepted. Boxes, scores, ids and masks of kept
    candidates are passed through unchanged.
    """

    def __init__(
        self,
        model: str | Path | Cascade = "person",
        *,
        margin: float = 0.1,
        search: float = 0.25,
        scales: tuple[float, float] = (0.75, 1.35),
        scale_factor: float = 1.1,
        min_hits: int = 1,
        span_k: tuple[float, float] | None = None,
    ):
        if min_hits < 1:
            raise ConfigError(f"min_hits must be >= 1, got {min_hits}")
        self.cascade = load_model(model)
        self.margin, self.search = margin, search
        self.scales, self.scale_factor = scales, scale_factor
        self.min_hits = min_hits
        self.span_k = span_k

    def hits(self, img8: np.ndarray, box_xywh: Sequence[float]) -> int:
        """Accepted windows whose centre lies inside the candidate ``box_xywh``."""
        return int(self.hit_counts(img8, [box_xywh])[0][0])

    def hit_counts(self, img8: np.ndarray, boxes_xywh: Sequence[Sequence[float]]) -> tuple[np.ndarray, np.ndarray]:
        """(accepted, region) windows per candidate box, int arrays (N,): the windows centred
        inside the box that the cascade accepts, and all the windows of its search region (at
        every scale: a constant of the settings, the region being resampled to a fixed size).

        Every candidate's scaled search regions are stacked into one image, so the cascade runs
        once per frame over all their windows (a scan per region and scale spent most of its time
        in per-call overhead); the counts are those of scanning each region on its own."""
        c = self.cascade
        parts, owners, bases = [], [], []
        rows = 0
        n = len(boxes_xywh)
        region = np.zeros(n, np.int64)
        for k, box in enumerate(boxes_xywh):
            for img, sel, total in self._windows(img8, box):
                ys, xs = sel
                region[k] += total
                parts.append((rows, img))
                bases.append((ys + rows, xs))
                owners.append(np.full(len(xs), k))
                rows += img.shape[0]
        if not parts:
            return np.zeros(n, np.int64), region
        width = max(img.shape[1] for _, img in parts)
        canvas = np.zeros((rows, width), np.uint8)
        for r, img in parts:
            canvas[r:r + img.shape[0], :img.shape[1]] = img
        ii, sq = integral(canvas)
        ys = np.concatenate([b[0] for b in bases])
        xs = np.concatenate([b[1] for b in bases])
        owner = np.concatenate(owners)
        depth, _ = c.evaluate(ii.reshape(-1), sq.reshape(-1), ys * (width + 1) + xs, width + 1)
        ok = depth == len(c.stages)
        return np.bincount(owner[ok], minlength=n), region

    def _windows(self, img8: np.ndarray, box_xywh: Sequence[float]):
        """(scaled region, (ys, xs) of the window origins centred inside the box, the number of
        window origins in the region) per scale."""
        c = self.cascade
        region, origin, px = _search_region(c, img8, box_xywh, margin=self.margin, search=self.search)
        if region.shape[0] < c.height or region.shape[1] < c.width:
            return
        lo, hi = self.scales
        up = max(1.0, 1.0 / lo)
        if up > 1.0:  # scales below 1: enlarge the region instead
            region = cv2.resize(region, (int(round(region.shape[1] * up)),
                                         int(round(region.shape[0] * up))),
                                interpolation=cv2.INTER_LINEAR)
            px /= up
        x, y, w, h = (float(v) for v in box_xywh)
        h0, w0 = region.shape
        ww, wh = c.size
        s = 1.0
        max_height = c.height * hi * up
        while w0 / s >= ww and h0 / s >= wh and wh * s <= max_height * 1.0001:  # as ``scan``
            img = region if s == 1.0 else cv2.resize(region, (int(round(w0 / s)), int(round(h0 / s))),
                                                     interpolation=cv2.INTER_LINEAR)
            sh, sw = img.shape
            sx, sy = w0 / sw, h0 / sh
            ys, xs = np.mgrid[0:sh - wh + 1, 0:sw - ww + 1]
            ys, xs = ys.ravel(), xs.ravel()
            cx = origin[0] + (xs + ww / 2) * sx * px
            cy = origin[1] + (ys + wh / 2) * sy * px
            inside = (cx >= x) & (cx <= x + w) & (cy >= y) & (cy <= y + h)
            yield img, (ys[inside], xs[inside]), len(xs)
            s *= self.scale_factor

    def __call__(self, frame: Frame | np.ndarray, detections: Detections) -> Detections:
        if len(detections) == 0:
            return detections
        img8 = to_gray8(frame, span_k=self.span_k)
        keep = self.hit_counts(img8, detections.boxes_xywh)[0] >= self.min_hits
        return detections[keep]


class PersonScorer(PersonVerifier):
    """Scores the candidate person boxes by the person cascade instead of keeping or dropping
    them: the new score blends the share ``f`` of the windows centred on a candidate that the
    cascade accepts with the detector's own score ``s``,
    ``weight · min(1, f / (2 · half_share)) + (1 − weight) · s``, so a candidate the cascade
    accepts at ``half_share`` of its windows scores about 0.5 whatever its heat said.  Among warm
    blobs of a person's size (aerial views: cars, roofs, road edges) that share tells people
    apart better than contrast and size do (docs/cascade.md).

    A candidate with two or more heat peaks ``split_depth`` levels deep in the cascade's 8-bit
    image (a group seen as one blob, ``groups.peak_parts``; None: never) gives way to its parts
    when the cascade accepts a larger share of their windows, on average, than of its own; each
    part keeps the candidate's id and detector score.  Otherwise boxes, ids and masks pass through;
    ``Detector(verifier=PersonScorer())`` then drops what falls under its ``min_score``."""

    def __init__(self, model: str | Path | Cascade = "person", *, half_share: float = HALF_SHARE,
                 weight: float = SCORE_WEIGHT, split_depth: float | None = PEAK_DEPTH, **options):
        super().__init__(model, **options)
        if not 0.0 < half_share <= 0.5:
            raise ConfigError(f"half_share must be in (0, 0.5], got {half_share}")
        if not 0.0 <= weight <= 1.0:
            raise ConfigError(f"weight must be in [0, 1], got {weight}")
        if split_depth is not None and not split_depth > 0:
            raise ConfigError(f"split_depth must be > 0 or None, got {split_depth}")
        self.half_share, self.weight, self.split_depth = half_share, weight, split_depth

    def __call__(self, frame: Frame | np.ndarray, detections: Detections) -> Detections:
        n = len(detections)
        if n == 0:
            return detections
        img8 = to_gray8(frame, span_k=self.span_k)
        groups: list[list] = [[] for _ in range(n)]
        if self.split_depth is not None and detections.masks is not None:
            groups = [peak_parts(img8, b, m, depth=self.split_depth)
                      for b, m in zip(detections.boxes_xywh, detections.masks)]
        boxes = [*detections.boxes_xywh, *(box for g in groups for box, _ in g)]
        accepted, scanned = self.hit_counts(img8, boxes)
        share = accepted / np.maximum(scanned, 1)
        cascade = np.minimum(share / (2.0 * self.half_share), 1.0)
        scores = self.weight * cascade[:n] + (1.0 - self.weight) * detections.scores
        if not any(groups):
            return Detections(detections.boxes_xywh, scores, detections.ids, detections.masks)
        out_boxes, out_scores, out_ids, out_masks = [], [], [], []
        at = n  # the first part's row in ``share``
        for i, parts in enumerate(groups):
            mine = slice(at, at + len(parts))
            at += len(parts)
            if parts and share[mine].mean() > share[i]:
                out_boxes += [box for box, _ in parts]
                out_masks += [mask for _, mask in parts]
                out_scores += list(self.weight * cascade[mine] + (1.0 - self.weight) * detections.scores[i])
                out_ids += [detections.ids[i]] * len(parts)
            else:
                out_boxes.append(detections.boxes_xywh[i])
                out_masks.append(detections.masks[i])
                out_scores.append(scores[i])
                out_ids.append(detections.ids[i])
        return Detections.from_lists(out_boxes, out_scores, out_ids, tuple(out_masks))


def verify_people(frame: Frame | np.ndarray, detections: Detections, **options) -> Detections:
    """``PersonVerifier(**options)(frame, detections)`` with the shipped person cascade."""
    return PersonVerifier(**options)(frame, detections)


class PartLocator:
    """Finds a body part (shipped "head" or "hand" cascade) inside a person box.

    ``locate(frame, person_box_xywh)`` scans part sizes between ``rel_size`` of the person
    box height and returns boxes_xywh (K, 4) in frame pixels with scores (K,) in [0, 1],
    best first, at most ``max_parts``.
    """

    def __init__(
        self,
        model: str | Path | Cascade,
        *,
        rel_size: tuple[float, float] = (0.1, 0.45),
        max_parts: int = 1,
        min_neighbors: int = 2,
        min_window_px: float = 6.0,
        scale_factor: float = 1.15,
        step: int | None = 2,
        span_k: tuple[float, float] | None = None,
    ):
        self.cascade = load_model(model)
        self.rel_size, self.max_parts = rel_size, max_parts
        self.scale_factor, self.step = scale_factor, step
        self.min_neighbors = min_neighbors
        self.min_window_px = min_window_px
        self.span_k = span_k

    def locate(self, frame: Frame | np.ndarray, person_box_xywh: Sequence[float]):
        img8 = to_gray8(frame, span_k=self.span_k)
        c = self.cascade
        x, y, w, h = (float(v) for v in person_box_xywh)
        pad = 0.1 * max(w, h)
        reg = np.array([x - pad, y - pad, w + 2 * pad, h + 2 * pad])
        smallest = max(self.rel_size[0] * h, self.min_window_px)
        up = c.height / smallest  # the smallest part fills the window
        size = (max(c.width, int(round(reg[2] * up))), max(c.height, int(round(reg[3] * up))))
        region = crop_window(img8, reg, size)
        px_x, px_y = reg[2] / size[0], reg[3] / size[1]
        boxes, scores = scan(c, region, scale_factor=self.scale_factor, step=self.step,
                             max_height=max(c.height, self.rel_size[1] * h / px_y))
        boxes, scores = group(boxes, scores, min_neighbors=self.min_neighbors)
        order = np.argsort(-scores)[: self.max_parts]
        boxes = boxes[order]
        out = np.stack([reg[0] + boxes[:, 0] * px_x, reg[1] + boxes[:, 1] * px_y,
                        boxes[:, 2] * px_x, boxes[:, 3] * px_y], 1) if len(boxes) else np.zeros((0, 4))
        return out, _score01(scores[order])


def locate_head(frame: Frame | np.ndarray, person_box_xywh: Sequence[float]) -> np.ndarray | None:
    """The most likely head box (x, y, w, h) in a person box, or None."""
    boxes, _ = _locator("head", 1).locate(frame, person_box_xywh)
    return boxes[0] if len(boxes) else None


def locate_hands(frame: Frame | np.ndarray, person_box_xywh: Sequence[float]) -> np.ndarray:
    """Up to two hand boxes (K, 4) in a person box, best first."""
    boxes, _ = _locator("hand", 2).locate(frame, person_box_xywh)
    return boxes


@lru_cache(maxsize=4)
def _locator(name: str, max_parts: int) -> PartLocator:
    rel = (0.1, 0.45) if name == "head" else (0.06, 0.3)
    return PartLocator(name, rel_size=rel, max_parts=max_parts)
