"""One boosted stage: decision stumps chosen by Gentle or Real AdaBoost over binned features.

Split search uses per-feature quantile bins (a weighted histogram per round via ``np.bincount``)
instead of sorting every feature each round; thresholds are bin edges, i.e. feature values of
training samples, so a stump sends each training sample the same way at detection time.
The stage threshold is the positive-score quantile that keeps ``min_hit_rate`` of positives.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from thermscout.cascade.errors import CascadeError
from thermscout.cascade.model import THRESHOLD_EPS, Stage

BOOST_TYPES = ("gentle", "real")


@dataclass(frozen=True)
class StageResult:
    stage: Stage
    hit_rate: float  # on this stage's training positives
    false_alarm: float  # on this stage's training negatives
    n_weak: int


def _bin(values: np.ndarray, n_bins: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Per-feature quantile edges (F, n_bins-1) from a sample, and bins uint8 (F, N)."""
    n = values.shape[0]
    by_feature = np.ascontiguousarray(values.T)  # (F, N): rows contiguous for the loops below
    sample = np.sort(by_feature[:, rng.choice(n, min(n, 4000), replace=False)], axis=1)
    pick = np.rint(np.linspace(0, sample.shape[1] - 1, n_bins + 1)[1:-1]).astype(np.intp)
    edges = np.ascontiguousarray(sample[:, pick], dtype=np.float32)  # (F, nb-1)
    bins = np.empty(by_feature.shape, dtype=np.uint8)
    for f in range(len(by_feature)):
        bins[f] = np.searchsorted(edges[f], by_feature[f], side="right")
    return edges, bins


def _bin_matrix(bins: np.ndarray, n_bins: int) -> sparse.csr_matrix:
    """One-hot bin membership as a sparse (F * n_bins, N) matrix: row f*n_bins+b lists the
    samples whose feature f falls in bin b, so one sparse product gives every histogram."""
    f_total, n = bins.shape
    order = np.argsort(bins, axis=1, kind="stable").astype(np.int32)
    off = (np.arange(f_total, dtype=np.intp) * n_bins)[:, None]
    counts = np.bincount((bins + off).ravel(), minlength=f_total * n_bins)
    indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    data = np.ones(f_total * n, dtype=np.float32)
    return sparse.csr_matrix((data, order.ravel(), indptr), shape=(f_total * n_bins, n))


def train_stage(
    x_pos: np.ndarray,
    x_neg: np.ndarray,
    *,
    min_hit_rate: float = 0.995,
    max_false_alarm: float = 0.5,
    max_weak: int = 100,
    boost: str = "gentle",
    weight_trim: float = 0.95,
    n_bins: int = 64,
    rng: np.random.Generator | int | None = 0,
) -> StageResult:
    """Boost stumps on feature values ``x_pos`` (P, F) and ``x_neg`` (N, F) until the stage
    keeps ``min_hit_rate`` of positives while passing at most ``max_false_alarm`` of negatives."""
    if boost not in BOOST_TYPES:
        raise CascadeError(f"boost must be one of {BOOST_TYPES}, got {boost!r}")
    if len(x_pos) == 0 or len(x_neg) == 0:
        raise CascadeError("a stage needs positive and negative samples")
    gen = np.random.default_rng(rng)
    n_pos = len(x_pos)
    values = np.concatenate([x_pos, x_neg]).astype(np.float32, copy=False)
    y = np.concatenate([np.ones(n_pos), -np.ones(len(x_neg))])
    edges, bins = _bin(values, n_bins, gen)
    onehot = _bin_matrix(bins, n_bins)
    del bins
    # equal total weight per class, as opencv_traincascade
    w = np.where(y > 0, 0.5 / n_pos, 0.5 / len(x_neg))
    score = np.zeros(len(y), dtype=np.float32)
    feats, thrs, lefts, rights = [], [], [], []
    k_keep = int(np.floor((1.0 - min_hit_rate) * n_pos))
    stage_thr = 0.0
    hit = fa = 1.0
    eps = 1e-12
    for _ in range(max_weak):
        # weight trimming: search splits on the samples holding `weight_trim` of the weight
        order = np.argsort(w)[::-1]
        cum = np.cumsum(w[order])
        wt = np.zeros_like(w)
        keep = order[: int(np.searchsorted(cum, weight_trim * cum[-1])) + 1]
        wt[keep] = w[keep]
        hp = (onehot @ np.where(y > 0, wt, 0.0).astype(np.float32)).reshape(-1, n_bins)
        hn = (onehot @ np.where(y < 0, wt, 0.0).astype(np.float32)).reshape(-1, n_bins)
        hp, hn = hp.astype(np.float64), hn.astype(np.float64)
        lp, ln = np.cumsum(hp, 1)[:, :-1], np.cumsum(hn, 1)[:, :-1]  # left side = bins <= k
        rp, rn = hp.sum(1, keepdims=True) - lp, hn.sum(1, keepdims=True) - ln
        if boost == "gentle":
            # least-squares stump: maximise S_L^2/W_L + S_R^2/W_R (S = sum w*y, W = sum w)
            gain = (lp - ln) ** 2 / (lp + ln + eps) + (rp - rn) ** 2 / (rp + rn + eps)
        else:
            # Real AdaBoost: minimise Z = 2 * sum_sides sqrt(W+ W-)
            gain = -(np.sqrt(lp * ln) + np.sqrt(rp * rn))
        # a split at an edge equal to the next edge is empty on one side; drop those
        empty = (lp + ln <= 0) | (rp + rn <= 0)
        gain = np.where(empty, -np.inf, gain)
        f_best, k_best = np.unravel_index(int(np.argmax(gain)), gain.shape)
        thr = edges[f_best, k_best]
        go_left = values[:, f_best] < thr
        wl_p, wl_n = w[go_left & (y > 0)].sum(), w[go_left & (y < 0)].sum()
        wr_p, wr_n = w[~go_left & (y > 0)].sum(), w[~go_left & (y < 0)].sum()
        if boost == "gentle":
            left = (wl_p - wl_n) / (wl_p + wl_n + eps)
            right = (wr_p - wr_n) / (wr_p + wr_n + eps)
        else:
            left = 0.5 * np.log((wl_p + 1e-6) / (wl_n + 1e-6))
            right = 0.5 * np.log((wr_p + 1e-6) / (wr_n + 1e-6))
        left, right = np.float32(left), np.float32(right)
        f_out = np.where(go_left, left, right).astype(np.float32)
        score += f_out  # float32 running sum, as OpenCV evaluates it
        w = w * np.exp(-y * f_out)
        w /= w.sum()
        feats.append(int(f_best))
        thrs.append(thr)
        lefts.append(left)
        rights.append(right)
        stage_thr = float(np.sort(score[:n_pos])[k_keep])
        passed = score >= np.float32(stage_thr) - THRESHOLD_EPS
        hit = float(passed[:n_pos].mean())
        fa = float(passed[n_pos:].mean())
        if fa <= max_false_alarm:
            break
    stage = Stage(
        feature=np.asarray(feats, dtype=np.int64),
        threshold=np.asarray(thrs, dtype=np.float32),
        left=np.asarray(lefts, dtype=np.float32),
        right=np.asarray(rights, dtype=np.float32),
        stage_threshold=stage_thr,
    )
    return StageResult(stage, hit, fa, len(feats))
