"""Match scan detections to the synthetic ground truth of their frame."""

from __future__ import annotations

import numpy as np

from thermscout.synth import decode_rle


def coverage(det_xywh, box_xywh, mask=None) -> float:
    """Fraction of the detection box covered by a truth box (or by its mask pixels)."""
    x, y, w, h = (float(v) for v in det_xywh)
    bx, by, bw, bh = (float(v) for v in box_xywh)
    x0, y0 = max(x, bx), max(y, by)
    x1, y1 = min(x + w, bx + bw), min(y + h, by + bh)
    if x1 <= x0 or y1 <= y0 or w * h <= 0:
        return 0.0
    if mask is None:
        return (x1 - x0) * (y1 - y0) / (w * h)
    m = decode_rle(mask)
    sub = m[int(y0 - by):int(np.ceil(y1 - by)), int(x0 - bx):int(np.ceil(x1 - bx))]
    return float(sub.sum()) / (w * h)


def label(det_xywh, frame_truth, *, min_cover: float = 0.15) -> str | None:
    """``"person:<id>"``, ``"<kind>"`` of a negative (e.g. ``"pipe"``), or None."""
    best, best_c = None, min_cover
    for p in frame_truth["people"]:
        c = coverage(det_xywh, p["box_xywh"], p.get("mask"))
        if c > best_c:
            best, best_c = f"person:{p['id']}", c
    for n in frame_truth["negatives"]:
        c = coverage(det_xywh, n["box_xywh"])
        if c > best_c:
            best, best_c = n["kind"], c
    return best


def victim_labels(results) -> dict[int, dict[str, int]]:
    """victim id -> {truth label: frames}."""
    out: dict[int, dict[str, int]] = {}
    for r in results:
        truth = r.frame.meta["truth"]
        for i, vid in enumerate(r.detections.ids):
            if vid < 0:
                continue
            lab = label(r.detections.boxes_xywh[i], truth) or "background"
            out.setdefault(int(vid), {}).setdefault(lab, 0)
            out[int(vid)][lab] += 1
    return out


def majority(counts: dict[str, int]) -> str:
    return max(counts, key=counts.get)
