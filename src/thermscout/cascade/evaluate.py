"""Held-back evaluation of cascades: window ROC per stage depth, and person detection
sensitivity/precision/F with and without cascade verification."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from thermscout.boxes import iou_matrix
from thermscout.cascade.model import Cascade
from thermscout.cascade.train import NegativeImage, NegativeSampler
from thermscout.types import Detections, Frame


def window_roc(
    cascade: Cascade,
    positives: np.ndarray,
    negatives: Sequence[NegativeImage],
    *,
    n_neg: int = 50_000,
    rng: int = 123,
) -> list[dict]:
    """Hit rate on held-back positive windows and false-alarm rate per negative window when the
    cascade is cut after 1, 2, ... stages (the operating points of the cascade)."""
    sampler = NegativeSampler(negatives, cascade.width, cascade.height, rng=rng, max_share=0.002)
    neg, gate_rate, _ = sampler.collect(None, n_neg)
    d_pos, _ = cascade.evaluate_windows(positives)
    d_neg, _ = cascade.evaluate_windows(neg)
    out = []
    for k in range(1, len(cascade.stages) + 1):
        out.append({
            "stages": k,
            "hit_rate": float((d_pos >= k).mean()),
            "false_alarm": float((d_neg >= k).mean() * gate_rate),
        })
    return out


@dataclass(frozen=True)
class DetScore:
    tp: int
    fp: int
    fn: int
    ms_per_frame: float

    @property
    def sensitivity(self) -> float:
        return self.tp / max(self.tp + self.fn, 1)

    @property
    def precision(self) -> float:
        return self.tp / max(self.tp + self.fp, 1)

    @property
    def f1(self) -> float:
        s, p = self.sensitivity, self.precision
        return 2 * s * p / (s + p) if s + p else 0.0

    def to_dict(self) -> dict:
        return {"tp": self.tp, "fp": self.fp, "fn": self.fn, "sensitivity": self.sensitivity,
                "precision": self.precision, "f1": self.f1, "ms_per_frame": self.ms_per_frame}


def match(truth: np.ndarray, pred: np.ndarray, iou: float) -> tuple[int, int, int]:
    """Greedy one-to-one matching by IoU: (tp, fp, fn)."""
    if len(truth) == 0 or len(pred) == 0:
        return 0, len(pred), len(truth)
    m = iou_matrix(truth, pred)
    tp = 0
    used_t, used_p = set(), set()
    for flat in np.argsort(-m, axis=None):
        t, p = divmod(int(flat), m.shape[1])
        if m[t, p] < iou:
            break
        if t in used_t or p in used_p:
            continue
        used_t.add(t)
        used_p.add(p)
        tp += 1
    return tp, len(pred) - tp, len(truth) - tp


def score_stages(
    frames: Iterable[tuple[Frame, np.ndarray]],
    detect: Callable[[Frame], Detections],
    verifiers: dict[str, Callable | None],
    *,
    iou: float = 0.3,
) -> dict[str, DetScore]:
    """Run ``detect`` on each (frame, truth boxes) and score its candidates after each named
    verifier (None = unverified). Verifier times are added to the detector's per-frame time."""
    counts = {k: [0, 0, 0, 0.0] for k in verifiers}
    n = 0
    for frame, truth in frames:
        t0 = time.perf_counter()
        cand = detect(frame)
        t_det = time.perf_counter() - t0
        n += 1
        for name, ver in verifiers.items():
            t1 = time.perf_counter()
            dets = cand if ver is None else ver(frame, cand)
            dt = time.perf_counter() - t1
            tp, fp, fn = match(np.asarray(truth, float).reshape(-1, 4), dets.boxes_xywh, iou)
            c = counts[name]
            c[0] += tp
            c[1] += fp
            c[2] += fn
            c[3] += t_det + dt
    return {k: DetScore(c[0], c[1], c[2], 1000 * c[3] / max(n, 1)) for k, c in counts.items()}
