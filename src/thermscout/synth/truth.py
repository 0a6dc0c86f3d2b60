"""Ground truth: masks as run lengths, the MOTChallenge ``gt.txt``, reading ``truth.json`` back."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from thermscout.synth.errors import SynthError

TRUTH_FORMAT = "thermscout-synth-truth/1"
# A person enters a frame's truth with at least this many visible pixels; fewer cannot be
# told from noise at any resolution (about 5 x 5 px, the size of a 1.7 m person at ~120 m
# with a 320-px, 48-degree camera).
MIN_VISIBLE_PX = 25


def encode_rle(mask: np.ndarray) -> dict[str, Any]:
    """Row-major run lengths of a boolean (h, w) mask, starting with a run of False."""
    flat = np.asarray(mask, dtype=bool).ravel()
    change = np.flatnonzero(np.diff(flat.astype(np.int8))) + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    runs = np.diff(bounds).tolist()
    if flat.size and flat[0]:
        runs = [0] + runs
    return {"size": [int(mask.shape[0]), int(mask.shape[1])], "rle": runs}


def decode_rle(mask: dict[str, Any]) -> np.ndarray:
    """Inverse of :func:`encode_rle`: a boolean (h, w) array."""
    try:
        h, w = (int(v) for v in mask["size"])
        runs = np.asarray(mask["rle"], dtype=np.int64)
    except (KeyError, TypeError, ValueError) as err:
        raise SynthError(f"not a run-length mask: {err}") from err
    if runs.sum() != h * w or (runs < 0).any():
        raise SynthError(f"run lengths sum to {int(runs.sum())}, mask is {h}x{w}")
    values = (np.arange(len(runs)) % 2).astype(bool)
    return np.repeat(values, runs).reshape(h, w)


def bbox_xywh(mask: np.ndarray, x0: int = 0, y0: int = 0) -> list[int] | None:
    """Bounding box of the True pixels, offset by (x0, y0); None when there are none."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(mask.any(axis=0))
    return [int(x0 + cols[0]), int(y0 + rows[0]), int(cols[-1] - cols[0] + 1),
            int(rows[-1] - rows[0] + 1)]


def solid_box(mask: np.ndarray, x0: int = 0, y0: int = 0) -> list[int] | None:
    """The bounding box of ``mask``, shrunk side by side until every pixel in it is True
    (an ROI box that holds nothing but the region); offset by (x0, y0)."""
    box = bbox_xywh(mask)
    if box is None:
        return None
    bx, by, bw, bh = box
    left, t, r, b = bx, by, bx + bw, by + bh
    while r > left and b > t:
        sub = mask[t:b, left:r]
        if sub.all():
            return [int(x0 + left), int(y0 + t), int(r - left), int(b - t)]
        bad = ((~sub[0]).sum(), (~sub[-1]).sum(), (~sub[:, 0]).sum(), (~sub[:, -1]).sum())
        k = int(np.argmax(bad))
        if k == 0:
            t += 1
        elif k == 1:
            b -= 1
        elif k == 2:
            left += 1
        else:
            r -= 1
    return None


def mot_lines(truth: dict[str, Any]) -> list[str]:
    """MOTChallenge ground truth rows ``frame,id,x,y,w,h,1,-1,-1,-1`` (frame 1-based)."""
    lines = []
    for fr in truth["frames"]:
        for p in fr["people"]:
            x, y, w, h = p["box_xywh"]
            lines.append(f"{fr['index'] + 1},{p['id']},{x},{y},{w},{h},1,-1,-1,-1")
    return lines


def load_truth(path: str | Path) -> dict[str, Any]:
    """Read a ``truth.json`` (or the directory holding it)."""
    p = Path(path)
    if p.is_dir():
        p = p / "truth.json"
    try:
        truth = json.loads(p.read_text())
    except OSError as err:
        raise SynthError(f"{p}: cannot read truth: {err}") from err
    except json.JSONDecodeError as err:
        raise SynthError(f"{p}: not JSON: {err}") from err
    if not isinstance(truth, dict) or truth.get("format") != TRUTH_FORMAT:
        raise SynthError(f"{p}: not a {TRUTH_FORMAT} file")
    return truth


def person_mask(entry: dict[str, Any], shape: tuple[int, int]) -> np.ndarray:
    """A frame-sized boolean mask from one person entry of a frame's truth."""
    out = np.zeros(shape, bool)
    x, y, w, h = entry["box_xywh"]
    out[y:y + h, x:x + w] = decode_rle(entry["mask"])
    return out
