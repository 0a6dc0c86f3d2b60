"""Viola-Jones cascade training: one boosted stage after another, with the negatives of each
stage bootstrapped from the negative images as the windows the cascade so far still accepts."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np

from thermscout.cascade.boost import train_stage
from thermscout.cascade.errors import CascadeError, ConfigError
from thermscout.cascade.features import haar_features, integral, window_norm, window_stack_values
from thermscout.cascade.model import THRESHOLD_EPS, Cascade, Stage

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class NegativeImage:
    """An 8-bit image with no target except inside ``exclude_xywh`` (K, 4), never sampled."""

    image: np.ndarray
    exclude_xywh: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))


@dataclass(frozen=True)
class StageReport:
    index: int
    n_weak: int
    n_pos: int
    n_neg: int
    hit_rate: float  # training positives kept by this stage
    false_alarm: float  # training negatives passed by this stage
    acceptance: float  # share of sampled negative windows the cascade before this stage passed
    seconds: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class TrainResult:
    cascade: Cascade
    stages: list[StageReport]
    stop_reason: str
    n_positives: int  # usable positives (std gate passed)
    final_acceptance: float  # negative windows accepted by the whole cascade


def _check_positives(positives: np.ndarray | Sequence[np.ndarray]) -> np.ndarray:
    if len(positives) == 0:
        raise CascadeError("no positive windows to train on")
    sizes = {tuple(np.shape(p)) for p in positives}
    if len(sizes) > 1:
        shown = ", ".join(f"{s[1]}x{s[0]}" if len(s) == 2 else str(s) for s in sorted(sizes)[:5])
        raise CascadeError(f"positive windows must all be one size, got {shown}")
    arr = np.asarray(positives)
    if arr.ndim != 3:
        raise CascadeError(f"positive windows must be 2-D grey images, got shape {arr.shape[1:]}")
    if arr.dtype != np.uint8:
        raise CascadeError(f"positive windows must be uint8, got {arr.dtype}")
    return arr


def _check_negatives(negatives: Sequence[NegativeImage], width: int, height: int) -> None:
    if len(negatives) == 0:
        raise CascadeError("no negative images to sample background windows from")
    small = [i for i, n in enumerate(negatives) if n.image.shape[0] < height or n.image.shape[1] < width]
    if small:
        shape = negatives[small[0]].image.shape
        raise CascadeError(
            f"{len(small)} negative image(s) are smaller than the {width}x{height} window "
            f"(first: #{small[0]}, {shape[1]}x{shape[0]})"
        )
    for n in negatives:
        if n.image.dtype != np.uint8 or n.image.ndim != 2:
            raise CascadeError("negative images must be 2-D uint8")


class NegativeSampler:
    """Draws random windows at random scales from negative images, keeping those a cascade
    accepts (the hard negatives of the next stage)."""

    def __init__(
        self,
        negatives: Sequence[NegativeImage],
        width: int,
        height: int,
        *,
        scale_factor: float = 1.25,
        max_scale: float = 8.0,
        per_draw: int = 3000,
        max_share: float = 0.005,
        exclude_overlap: float = 0.2,
        rng: np.random.Generator | int | None = 0,
    ):
        _check_negatives(negatives, width, height)
        self.negatives = list(negatives)
        self.width, self.height = width, height
        self.scale_factor, self.max_scale = scale_factor, max_scale
        self.per_draw = per_draw
        self.max_share = max_share  # at most this share of a collection from one draw
        self.exclude_overlap = exclude_overlap
        self.rng = np.random.default_rng(rng)

    def _levels(self, shape: tuple[int, int]) -> list[float]:
        h, w = shape
        out, s = [], 1.0
        while w / s >= self.width and h / s >= self.height and s <= self.max_scale:
            out.append(s)
            s *= self.scale_factor
        return out

    def _draw(self, cascade: Cascade | None, cap: int) -> tuple[np.ndarray, float]:
        neg = self.negatives[int(self.rng.integers(len(self.negatives)))]
        levels = self._levels(neg.image.shape)
        s = levels[int(self.rng.integers(len(levels)))]
        h0, w0 = neg.image.shape
        size = (max(self.width, int(round(w0 / s))), max(self.height, int(round(h0 / s))))
        img = neg.image if s == 1.0 else cv2.resize(neg.image, size, interpolation=cv2.INTER_LINEAR)
        h, w = img.shape
        n_pos = (h - self.height + 1) * (w - self.width + 1)
        m = min(self.per_draw, n_pos)
        flat = self.rng.choice(n_pos, m, replace=False)
        ys, xs = np.divmod(flat, w - self.width + 1)
        if len(neg.exclude_xywh):
            sx, sy = w0 / w, h0 / h
            bx = np.stack([xs * sx, ys * sy, np.full(len(xs), self.width * sx),
                           np.full(len(xs), self.height * sy)], 1)
            keep = ~_overlaps(bx, neg.exclude_xywh, self.exclude_overlap)
            xs, ys = xs[keep], ys[keep]
        ii, sq = integral(img)
        base = ys.astype(np.int64) * (w + 1) + xs
        if cascade is None:
            _, ok = window_norm(ii.reshape(-1), sq.reshape(-1), base, w + 1, self.width, self.height)
        else:
            depth, _ = cascade.evaluate(ii.reshape(-1), sq.reshape(-1), base, w + 1)
            ok = depth == len(cascade.stages)
        idx = np.flatnonzero(ok)
        tried = float(len(xs))
        if len(idx) > cap:  # keep a random few so no image dominates; count tries pro rata
            tried *= cap / len(idx)
            idx = self.rng.choice(idx, cap, replace=False)
        if len(idx) == 0:
            return np.zeros((0, self.height, self.width), np.uint8), tried
        rows = ys[idx, None] + np.arange(self.height)[None, :]
        cols = xs[idx, None] + np.arange(self.width)[None, :]
        crops = img[rows[:, :, None], cols[:, None, :]]
        return crops, tried

    def collect(
        self, cascade: Cascade | None, n: int, *, max_windows: int = 20_000_000
    ) -> tuple[np.ndarray, float, int]:
        """Up to ``n`` accepted windows (n, H, W), the acceptance ratio and windows tried.
        No single draw (one image at one scale) contributes more than ``max_share`` of ``n``."""
        got: list[np.ndarray] = []
        n_got, tried = 0, 0.0
        cap = max(1, int(np.ceil(n * self.max_share)))
        while n_got < n and tried < max_windows:
            crops, t = self._draw(cascade, cap)
            tried += t
            if len(crops):
                got.append(crops)
                n_got += len(crops)
        windows = np.concatenate(got)[:n] if got else np.zeros((0, self.height, self.width), np.uint8)
        return windows, n_got / max(tried, 1.0), int(tried)


def _overlaps(boxes: np.ndarray, exclude: np.ndarray, share: float) -> np.ndarray:
    """True where a window covers more than ``share`` of any excluded box."""
    x0 = np.maximum(boxes[:, None, 0], exclude[None, :, 0])
    y0 = np.maximum(boxes[:, None, 1], exclude[None, :, 1])
    x1 = np.minimum(boxes[:, None, 0] + boxes[:, None, 2], exclude[None, :, 0] + exclude[None, :, 2])
    y1 = np.minimum(boxes[:, None, 1] + boxes[:, None, 3], exclude[None, :, 1] + exclude[None, :, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    area = np.maximum(exclude[None, :, 2] * exclude[None, :, 3], 1.0)
    return (inter > share * area).any(1)


def train_cascade(
    positives: np.ndarray | Sequence[np.ndarray],
    negatives: Sequence[NegativeImage] | NegativeSampler,
    *,
    stages: int = 15,
    min_hit_rate: float = 0.995,
    max_false_alarm: float = 0.5,
    n_neg: int | None = None,
    boost: str = "gentle",
    max_weak: int = 100,
    max_features: int | None = 6000,
    mode: str = "basic",
    weight_trim: float = 0.95,
    n_bins: int = 64,
    max_windows: int = 20_000_000,
    rng: np.random.Generator | int | None = 0,
    on_stage: Callable[[StageReport], None] | None = None,
) -> TrainResult:
    """Train a cascade on ``positives`` (N, H, W) uint8 windows against ``negatives``.

    Each stage trains on the positives the cascade so far keeps and on ``n_neg`` negative
    windows (default: twice the positives) that it still accepts. Training stops after
    ``stages`` stages, when the cascade's false-alarm rate reaches ``max_false_alarm**stages``,
    or when the negative images yield too few accepted windows.
    """
    if not 0.5 < min_hit_rate <= 1.0:
        raise ConfigError(f"min_hit_rate must be in (0.5, 1], got {min_hit_rate}")
    if not 0.0 < max_false_alarm < 1.0:
        raise ConfigError(f"max_false_alarm must be in (0, 1), got {max_false_alarm}")
    if stages < 1:
        raise ConfigError(f"stages must be >= 1, got {stages}")
    pos = _check_positives(positives)
    _, height, width = pos.shape
    gen = np.random.default_rng(rng)
    sampler = (
        negatives
        if isinstance(negatives, NegativeSampler)
        else NegativeSampler(negatives, width, height, rng=gen)
    )
    if (sampler.width, sampler.height) != (width, height):
        raise CascadeError(
            f"negative sampler window {sampler.width}x{sampler.height} differs from the "
            f"positives' {width}x{height}"
        )
    pool = haar_features(width, height, mode=mode, max_features=max_features, rng=gen)
    x_pos_all, usable = window_stack_values(pos, pool)
    if not usable.any():
        raise CascadeError(
            "no positive window has grey-level std > 10, which OpenCV's evaluator requires"
        )
    if not usable.all():
        log.warning("dropping %d flat positive windows (std <= 10)", int((~usable).sum()))
    x_pos = x_pos_all[usable]
    n_positives = len(x_pos)
    n_neg = n_neg or 2 * n_positives
    target_fa = max_false_alarm**stages
    trained: list[Stage] = []
    reports: list[StageReport] = []
    acceptance = 1.0
    stop = f"reached {stages} stages"
    for s_idx in range(stages):
        t0 = time.perf_counter()
        current = _compact(width, height, pool, trained, {}) if trained else None
        neg, acceptance, _ = sampler.collect(current, n_neg, max_windows=max_windows)
        if trained and acceptance <= target_fa:
            stop = f"false-alarm rate {acceptance:.2e} reached the target {target_fa:.2e}"
            break
        if len(neg) < max(20, n_neg // 20):
            stop = f"only {len(neg)} negative windows left after {s_idx} stages"
            break
        x_neg, _ = window_stack_values(neg, pool)
        res = train_stage(
            x_pos, x_neg, min_hit_rate=min_hit_rate, max_false_alarm=max_false_alarm,
            max_weak=max_weak, boost=boost, weight_trim=weight_trim, n_bins=n_bins, rng=gen,
        )
        trained.append(res.stage)
        keep = _stage_pass(res.stage, x_pos)
        x_pos = x_pos[keep]
        rep = StageReport(
            index=s_idx, n_weak=res.n_weak, n_pos=int(len(keep)), n_neg=int(len(neg)),
            hit_rate=res.hit_rate, false_alarm=res.false_alarm, acceptance=acceptance,
            seconds=time.perf_counter() - t0,
        )
        reports.append(rep)
        if on_stage is not None:
            on_stage(rep)
        if len(x_pos) == 0:
            stop = "no positives left"
            break
    if not trained:
        raise CascadeError(f"no stage could be trained: {stop}")
    params = {
        "boostType": {"gentle": "GAB", "real": "RAB"}[boost],
        "minHitRate": min_hit_rate,
        "maxFalseAlarm": max_false_alarm,
        "weightTrimRate": weight_trim,
        "maxDepth": 1,
        "maxWeakCount": max_weak,
        "mode": mode.upper(),
    }
    cascade = _compact(width, height, pool, trained, params)
    final = acceptance
    if len(trained) == len(reports) and stop.startswith("reached"):
        _, final, _ = sampler.collect(cascade, n_neg, max_windows=min(max_windows, 5_000_000))
    return TrainResult(cascade, reports, stop, n_positives, final)


def _stage_pass(stage: Stage, x: np.ndarray) -> np.ndarray:
    total = np.zeros(len(x), dtype=np.float32)
    for k in range(len(stage)):
        v = x[:, stage.feature[k]]
        total += np.where(v < stage.threshold[k], stage.left[k], stage.right[k]).astype(np.float32)
    return total >= np.float32(stage.stage_threshold) - THRESHOLD_EPS


def _compact(width: int, height: int, pool, stages: list[Stage], params: dict) -> Cascade:
    """A cascade holding only the features its stumps use, re-indexed."""
    used = np.unique(np.concatenate([s.feature for s in stages]))
    remap = {int(f): i for i, f in enumerate(used)}
    new = tuple(
        Stage(
            np.array([remap[int(f)] for f in s.feature], dtype=np.int64),
            s.threshold, s.left, s.right, s.stage_threshold,
        )
        for s in stages
    )
    return Cascade(width, height, pool.subset(used), new, dict(params))
