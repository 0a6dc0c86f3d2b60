"""A trained cascade: stages of decision stumps over Haar features, and its evaluation.

The decision rule is OpenCV's ``predictOrderedStump``: per stage a float32 sum of
``left if value < threshold else right`` over its stumps; the window is rejected at the first
stage whose sum is below the stage threshold minus OpenCV's ``THRESHOLD_EPS`` (1e-5).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from thermscout.cascade.features import (
    HaarFeatures,
    feature_values,
    integral,
    window_norm,
)

# cascadedetect.cpp: stage.threshold = (float)node["stageThreshold"] - THRESHOLD_EPS
THRESHOLD_EPS = np.float32(1e-5)


@dataclass(frozen=True)
class Stage:
    """Stumps of one stage: ``feature`` int (K,), ``threshold``/``left``/``right`` float32 (K,)."""

    feature: np.ndarray
    threshold: np.ndarray
    left: np.ndarray
    right: np.ndarray
    stage_threshold: float

    def __len__(self) -> int:
        return len(self.feature)


@dataclass(frozen=True)
class Cascade:
    """A Viola-Jones cascade for a ``width`` x ``height`` window."""

    width: int
    height: int
    features: HaarFeatures
    stages: tuple[Stage, ...]
    params: dict[str, Any] = field(default_factory=dict)

    @property
    def size(self) -> tuple[int, int]:
        return (self.width, self.height)

    def evaluate(
        self, ii_flat: np.ndarray, sq_flat: np.ndarray, base: np.ndarray, stride: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """Run windows at flat origins ``base`` through the cascade.

        Returns ``depth`` int (M,): the number of stages passed (``len(stages)`` = accepted,
        -1 = rejected by the std gate) and ``score`` float32 (M,): the last stage sum minus its
        threshold (positive for accepted windows).
        """
        base = np.asarray(base, dtype=np.int64)
        norm, valid = window_norm(ii_flat, sq_flat, base, stride, self.width, self.height)
        depth = np.where(valid, 0, -1)
        score = np.full(len(base), -np.inf, dtype=np.float32)
        alive = np.flatnonzero(valid)
        for s_idx, stage in enumerate(self.stages):
            if len(alive) == 0:
                break
            feats = self.features.subset(stage.feature)
            vals = feature_values(ii_flat, base[alive], stride, feats, norm[alive])
            votes = np.where(vals < stage.threshold, stage.left, stage.right).astype(np.float32)
            total = np.zeros(len(alive), dtype=np.float32)
            for k in range(votes.shape[1]):  # float32 running sum in stump order, as OpenCV
                total += votes[:, k]
            thr = np.float32(stage.stage_threshold) - THRESHOLD_EPS
            passed = total >= thr
            score[alive] = total - thr
            depth[alive[passed]] = s_idx + 1
            alive = alive[passed]
        return depth, score

    def evaluate_windows(self, windows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``evaluate`` for a stack of (N, H, W) uint8 windows of exactly the cascade size."""
        n, h, w = windows.shape
        ii, sq = integral(windows)
        base = np.arange(n, dtype=np.int64) * (h + 1) * (w + 1)
        return self.evaluate(ii.reshape(-1), sq.reshape(-1), base, w + 1)

    def accepts(self, windows: np.ndarray) -> np.ndarray:
        depth, _ = self.evaluate_windows(windows)
        return depth == len(self.stages)
