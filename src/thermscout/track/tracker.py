"""Multi-person tracker: boxes keep their id through short occlusions and camera motion.

Camera motion is handled as a coordinate transform, as norfair does: tracks live in a
scene-fixed ("absolute") frame, detections are moved into it by the accumulated camera shift,
and predictions are moved back for display. Association is a one-to-one assignment
(Hungarian, ``scipy.optimize.linear_sum_assignment``) on a cost mixing IoU and centre distance.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment

from thermscout.boxes import intersection, iou_matrix
from thermscout.errors import ConfigError
from thermscout.types import Detections


class HitRule(Protocol):
    """The alarm rule a track feeds once per frame (``thermscout.detect.alarm.KOfN``)."""

    def update(self, hit: bool) -> bool: ...


@dataclass
class Track:
    """One tracked warm body. ``victim_id`` is set once the alarm rule has confirmed it."""

    key: int
    box_abs: np.ndarray  # x, y, w, h in scene coordinates (camera motion removed)
    first_seen_s: float
    last_seen_s: float
    rule: HitRule
    victim_id: int | None = None
    velocity_px_s: np.ndarray = field(default_factory=lambda: np.zeros(2))
    hits: int = 1
    score: float = 0.0
    matched: bool = True  # matched a detection in the latest frame
    det_index: int = -1  # row of that detection in the latest frame

    @property
    def confirmed(self) -> bool:
        return self.victim_id is not None


@dataclass(frozen=True)
class TrackUpdate:
    """What one frame did to the tracks."""

    detections: Detections  # the input, ids set to victim ids (-1 while tentative)
    active: list[Track]  # tracks alive after this frame (matched or coasting)
    confirmed_now: list[Track]  # tracks whose alarm rule fired in this frame
    ended: list[Track]  # tracks dropped in this frame


def _union_mask(dets: Detections, rows: list[int], x0: float, y0: float, w: float, h: float) -> np.ndarray:
    """The masks of ``rows`` pasted onto one canvas the size of their union box."""
    assert dets.masks is not None
    out = np.zeros((int(round(h)), int(round(w))), dtype=bool)
    for r in rows:
        m = dets.masks[r]
        ox = int(round(dets.boxes_xywh[r, 0] - x0))
        oy = int(round(dets.boxes_xywh[r, 1] - y0))
        # a merged box may stick out of the canvas (merge_contained keeps the larger box's extent)
        sx, sy = max(0, -ox), max(0, -oy)
        hh = min(m.shape[0], out.shape[0] - oy) - sy
        ww = min(m.shape[1], out.shape[1] - ox) - sx
        if hh > 0 and ww > 0:
            out[oy + sy : oy + sy + hh, ox + sx : ox + sx + ww] |= m[sy : sy + hh, sx : sx + ww]
    return out


def merge_contained(dets: Detections, *, min_inside: float = 0.65) -> Detections:
    """Merge each detection lying mostly (``min_inside`` of its area) inside a larger one into it.

    Paper 000 §III-B suppresses rectangles "totally or partially within other rectangular areas
    considering a factor of overlap of 65 %"; for people this joins a limb or a head the detector
    cut off the body it belongs to. The larger box keeps its extent; masks are united.
    """
    n = len(dets)
    if n < 2:
        return dets
    b = dets.boxes_xywh
    area = b[:, 2] * b[:, 3]
    iw = np.minimum(b[:, None, 0] + b[:, None, 2], b[None, :, 0] + b[None, :, 2]) - np.maximum(b[:, None, 0], b[None, :, 0])
    ih = np.minimum(b[:, None, 1] + b[:, None, 3], b[None, :, 1] + b[None, :, 3]) - np.maximum(b[:, None, 1], b[None, :, 1])
    inside = np.clip(iw, 0, None) * np.clip(ih, 0, None) / np.maximum(area, 1e-9)[:, None]  # [i, j]: i in j
    candidate = (inside >= min_inside) & (area[None, :] > area[:, None])
    if not candidate.any():
        return dets
    owner = np.arange(n)
    for i in np.argsort(area):  # smallest first, each into the largest box containing it
        for j in np.argsort(-area):
            if candidate[i, j] and owner[j] == j:
                owner[i] = j
                break
    if (owner == np.arange(n)).all():
        return dets
    keep = [i for i in range(n) if owner[i] == i]
    boxes, scores, masks = [], [], []
    for k in keep:
        rows = [k] + [i for i in range(n) if owner[i] == k and i != k]
        x0, y0, w, h = b[k]
        boxes.append([x0, y0, w, h])
        scores.append(float(dets.scores[rows].max()))
        if dets.masks is not None:
            masks.append(_union_mask(dets, rows, x0, y0, w, h))
    return Detections.from_lists(boxes, scores, dets.ids[keep], tuple(masks) if dets.masks is not None else None)


def _mask_canvas(dets: Detections, i: int, x0: int, y0: int, w: int, h: int) -> np.ndarray:
    """Detection ``i``'s mask on the window (x0, y0, w, h) of the image."""
    out = np.zeros((h, w), dtype=bool)
    assert dets.masks is not None
    m = dets.masks[i]
    bx, by = int(round(dets.boxes_xywh[i, 0])), int(round(dets.boxes_xywh[i, 1]))
    ox0, oy0 = max(bx, x0), max(by, y0)
    ox1, oy1 = min(bx + m.shape[1], x0 + w), min(by + m.shape[0], y0 + h)
    if ox1 > ox0 and oy1 > oy0:
        out[oy0 - y0 : oy1 - y0, ox0 - x0 : ox1 - x0] = m[oy0 - by : oy1 - by, ox0 - bx : ox1 - bx]
    return out


def join_touching(dets: Detections, *, gap_px: int = 0) -> Detections:
    """Join detections whose masks touch (8-connected, or with at most ``gap_px`` empty pixels between).

    One connected warm region is one body, the blob convention of paper 001 §3.1; a detector that
    cuts it (an arm raised over rubble, a cold belt) would otherwise make two victims of one
    person. People in contact are joined too: a thermal silhouette cannot tell them apart.
    """
    n = len(dets)
    if n < 2 or dets.masks is None:
        return dets
    b = dets.boxes_xywh
    parent = list(range(n))

    def root(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    kernel = np.ones((2 * gap_px + 3, 2 * gap_px + 3), np.uint8)  # reach gap_px + 1
    for i in range(n):
        for j in range(i + 1, n):
            x0 = int(np.floor(max(b[i, 0], b[j, 0]))) - gap_px - 1
            y0 = int(np.floor(max(b[i, 1], b[j, 1]))) - gap_px - 1
            x1 = int(np.ceil(min(b[i, 0] + b[i, 2], b[j, 0] + b[j, 2]))) + gap_px + 1
            y1 = int(np.ceil(min(b[i, 1] + b[i, 3], b[j, 1] + b[j, 3]))) + gap_px + 1
            if x1 <= x0 or y1 <= y0 or root(i) == root(j):
                continue  # boxes too far apart to touch, or already joined
            mi = _mask_canvas(dets, i, x0, y0, x1 - x0, y1 - y0)
            mj = _mask_canvas(dets, j, x0, y0, x1 - x0, y1 - y0)
            if mi.any() and mj.any() and (cv2.dilate(mi.view(np.uint8), kernel).view(bool) & mj).any():
                parent[root(j)] = root(i)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(root(i), []).append(i)
    if len(groups) == n:
        return dets
    boxes, scores, masks, ids = [], [], [], []
    for rows in sorted(groups.values()):
        bb = b[rows]
        x0f, y0f = bb[:, 0].min(), bb[:, 1].min()
        w, h = (bb[:, 0] + bb[:, 2]).max() - x0f, (bb[:, 1] + bb[:, 3]).max() - y0f
        boxes.append([x0f, y0f, w, h])
        scores.append(float(dets.scores[rows].max()))
        masks.append(_union_mask(dets, rows, x0f, y0f, w, h))
        ids.append(int(dets.ids[rows[0]]))
    return Detections.from_lists(boxes, scores, ids, tuple(masks))


def _centres(xywh: np.ndarray) -> np.ndarray:
    return xywh[:, :2] + 0.5 * xywh[:, 2:4]


class Tracker:
    """Give detections persistent ids.

    ``rule_factory`` makes the per-track alarm rule (k-of-n); a track is confirmed, and gets the
    next victim id, the first time its rule fires. A track not matched for ``max_age_s`` seconds
    is dropped; while unmatched it coasts on its (damped) velocity in scene coordinates, and the
    gate for re-association widens with the time it has been unseen.
    """

    def __init__(
        self,
        rule_factory: Callable[[], HitRule],
        *,
        max_age_s: float = 5.0,
        min_iou: float = 0.1,
        gate_sizes: float = 1.0,
        gate_growth_per_s: float = 0.5,
        max_speed_px_s: float = 200.0,
        velocity_smoothing: float = 0.3,
        max_size_ratio: float = 2.0,
        fragment_cover: float = 0.8,
        split_area_frac: float = 0.85,
        merge_inside: float | None = 0.65,
        join_gap_px: int | None = 0,
    ) -> None:
        if max_age_s <= 0:
            raise ConfigError(f"max_age_s must be positive, got {max_age_s}")
        if not 0 <= min_iou < 1:
            raise ConfigError(f"min_iou must be in [0, 1), got {min_iou}")
        if gate_sizes <= 0:
            raise ConfigError(f"gate_sizes must be positive, got {gate_sizes}")
        if max_size_ratio < 1:
            raise ConfigError(f"max_size_ratio must be >= 1, got {max_size_ratio}")
        self.rule_factory = rule_factory
        self.max_age_s = max_age_s
        self.min_iou = min_iou
        self.gate_sizes = gate_sizes
        self.gate_growth_per_s = gate_growth_per_s
        self.max_speed_px_s = max_speed_px_s
        self.velocity_smoothing = velocity_smoothing
        self.max_size_ratio = max_size_ratio
        self.fragment_cover = fragment_cover
        self.split_area_frac = split_area_frac
        self.merge_inside = merge_inside
        self.join_gap_px = join_gap_px
        self.tracks: list[Track] = []
        self.offset_px = np.zeros(2)  # accumulated camera shift: image = scene + offset
        self._next_key = 1
        self._next_victim = 1
        self._last_t_s: float | None = None

    # -- coordinate transform (camera motion) ------------------------------------------------
    def to_image(self, box_abs: np.ndarray) -> np.ndarray:
        out = np.array(box_abs, dtype=np.float64, copy=True)
        out[..., :2] += self.offset_px
        return out

    def to_scene(self, boxes_img: np.ndarray) -> np.ndarray:
        out = np.array(boxes_img, dtype=np.float64, copy=True)
        out[..., :2] -= self.offset_px
        return out

    def _predicted_abs(self, track: Track, t_s: float) -> np.ndarray:
        dt = max(0.0, t_s - track.last_seen_s)
        # Damped coast: a hidden person is assumed to slow down rather than keep going forever.
        tau = 1.0
        travel = track.velocity_px_s * tau * (1.0 - np.exp(-dt / tau))
        box = track.box_abs.copy()
        box[:2] += travel
        return box

    # -- association -----------------------------------------------------------------------
    def _cost(self, pred_abs: np.ndarray, det_abs: np.ndarray, unseen_s: np.ndarray) -> np.ndarray:
        """Assignment cost: ``1 - IoU`` for overlapping boxes; otherwise ``1 + distance`` (in box
        sizes) for boxes of similar size inside the gate; infinite (never) for the rest."""
        iou = iou_matrix(pred_abs, det_abs)
        size_t = np.sqrt(pred_abs[:, 2] * pred_abs[:, 3])[:, None]
        size_d = np.sqrt(det_abs[:, 2] * det_abs[:, 3])[None, :]
        ratio = np.maximum(size_t, size_d) / np.maximum(np.minimum(size_t, size_d), 1e-6)
        dist = np.linalg.norm(_centres(pred_abs)[:, None, :] - _centres(det_abs)[None, :, :], axis=2)
        dist_norm = dist / np.maximum(0.5 * (size_t + size_d), 1.0)
        gate = self.gate_sizes * (1.0 + self.gate_growth_per_s * unseen_s)[:, None]
        overlap = iou >= max(self.min_iou, 1e-9)
        near = (dist_norm <= gate) & (ratio <= self.max_size_ratio)
        cost = np.where(overlap, 1.0 - iou, 1.0 + dist_norm)
        return np.where(overlap | near, cost, np.inf)

    def update(
        self,
        detections: Detections,
        *,
        t_s: float,
        camera_shift: tuple[float, float] | None = None,
    ) -> TrackUpdate:
        """Associate this frame's ``detections`` (image coordinates) taken at ``t_s``.

        ``camera_shift`` is how far the scene moved in the image since the previous frame
        (a static point at p is now at p + shift), as ``Detector.camera_shift`` reports it.
        """
        if camera_shift is not None:
            shift = np.asarray(camera_shift, dtype=np.float64).reshape(2)
            if np.isfinite(shift).all():
                self.offset_px += shift
        self._last_t_s = t_s
        if self.join_gap_px is not None:
            detections = join_touching(detections, gap_px=self.join_gap_px)
        if self.merge_inside is not None:
            detections = merge_contained(detections, min_inside=self.merge_inside)
        n_det = len(detections)
        det_abs = self.to_scene(detections.boxes_xywh) if n_det else np.zeros((0, 4))
        matches: dict[int, int] = {}  # track position -> detection row
        pred = np.zeros((0, 4))
        if self.tracks and n_det:
            pred = np.stack([self._predicted_abs(tr, t_s) for tr in self.tracks])
            unseen = np.array([t_s - tr.last_seen_s for tr in self.tracks])
            cost = self._cost(pred, det_abs, unseen)
            finite = np.isfinite(cost)
            if finite.any():
                big = 1e6
                rows, cols = linear_sum_assignment(np.where(finite, cost, big))
                matches = {int(r): int(c) for r, c in zip(rows, cols) if finite[r, c]}

        if matches and len(matches) < n_det:
            detections, det_abs, matches = self._absorb_fragments(detections, det_abs, matches, pred)
            n_det = len(detections)

        confirmed_now: list[Track] = []
        for pos, tr in enumerate(self.tracks):
            row = matches.get(pos)
            tr.matched = row is not None
            tr.det_index = -1 if row is None else row
            if row is not None:
                dt = t_s - tr.last_seen_s
                new_box = det_abs[row]
                if dt > 0:
                    v = (_centres(new_box[None])[0] - _centres(tr.box_abs[None])[0]) / dt
                    speed = float(np.linalg.norm(v))
                    if speed > self.max_speed_px_s:
                        v *= self.max_speed_px_s / speed
                    a = self.velocity_smoothing
                    tr.velocity_px_s = (1 - a) * tr.velocity_px_s + a * v
                tr.box_abs = new_box.copy()
                tr.last_seen_s = t_s
                tr.hits += 1
                tr.score = float(detections.scores[row])
            if tr.rule.update(row is not None) and not tr.confirmed:
                tr.victim_id = self._next_victim
                self._next_victim += 1
                confirmed_now.append(tr)

        ended = [tr for tr in self.tracks if t_s - tr.last_seen_s > self.max_age_s]
        self.tracks = [tr for tr in self.tracks if t_s - tr.last_seen_s <= self.max_age_s]

        used = set(matches.values())
        for row in range(n_det):
            if row in used:
                continue
            tr = Track(
                key=self._next_key,
                box_abs=det_abs[row].copy(),
                first_seen_s=t_s,
                last_seen_s=t_s,
                rule=self.rule_factory(),
                score=float(detections.scores[row]),
                det_index=row,
            )
            self._next_key += 1
            if tr.rule.update(True):
                tr.victim_id = self._next_victim
                self._next_victim += 1
                confirmed_now.append(tr)
            self.tracks.append(tr)

        ids = np.full(n_det, -1, dtype=np.int64)
        for tr in self.tracks:
            if tr.matched and tr.det_index >= 0 and tr.victim_id is not None:
                ids[tr.det_index] = tr.victim_id
        out = Detections(detections.boxes_xywh, detections.scores, ids, detections.masks)
        return TrackUpdate(out, list(self.tracks), confirmed_now, ended)

    def _absorb_fragments(
        self, dets: Detections, det_abs: np.ndarray, matches: dict[int, int], pred: np.ndarray
    ) -> tuple[Detections, np.ndarray, dict[int, int]]:
        """Join the pieces of a body the detector split (a colder gap, an arm over rubble).

        An unmatched detection lying mostly inside the predicted box of a track whose matched
        detection shrank (below ``split_area_frac`` of that box) is a fragment of the same body:
        it is merged into the track's detection (union box, union mask) instead of starting a
        new track.
        """
        area = det_abs[:, 2] * det_abs[:, 3]
        groups: dict[int, list[int]] = {row: [row] for row in matches.values()}
        for row in range(len(dets)):
            if row in groups or area[row] <= 0:
                continue
            best, best_cover = None, self.fragment_cover
            for pos, main in matches.items():
                prev = pred[pos]
                if area[main] >= self.split_area_frac * prev[2] * prev[3]:
                    continue
                cover = intersection(det_abs[row], prev) / area[row]
                if cover >= best_cover:
                    best, best_cover = main, cover
            if best is not None:
                groups[best].append(row)
        if all(len(g) == 1 for g in groups.values()):
            return dets, det_abs, matches
        absorbed = {r for g in groups.values() for r in g[1:]}
        order = [r for r in range(len(dets)) if r not in absorbed]
        boxes, scores, masks = [], [], []
        for r in order:
            rows = groups.get(r, [r])
            b = dets.boxes_xywh[rows]
            x0, y0 = b[:, 0].min(), b[:, 1].min()
            x1, y1 = (b[:, 0] + b[:, 2]).max(), (b[:, 1] + b[:, 3]).max()
            boxes.append([x0, y0, x1 - x0, y1 - y0])
            scores.append(float(dets.scores[rows].max()))
            if dets.masks is not None:
                masks.append(_union_mask(dets, rows, x0, y0, x1 - x0, y1 - y0))
        merged = Detections.from_lists(boxes, scores, dets.ids[order], tuple(masks) if dets.masks is not None else None)
        new_index = {r: i for i, r in enumerate(order)}
        return merged, self.to_scene(merged.boxes_xywh), {p: new_index[r] for p, r in matches.items()}

    def box_in_image(self, track: Track) -> np.ndarray:
        """The track's box in the current image (predicted while it is unseen)."""
        t = self._last_t_s if self._last_t_s is not None else track.last_seen_s
        return self.to_image(self._predicted_abs(track, t))
