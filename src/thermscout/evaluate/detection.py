"""Detection accuracy as in paper 001's tables: TP, FP, FN, sensitivity, precision, F, ROC/AUC.

Truth: MOTChallenge text (``frame,id,x,y,w,h,conf,...``, 1-based frames; conf 0 rows are
ignore regions; with ``min_visibility``, so are people seen less than that fraction, from MOT17's
visibility column or the synthetic ``truth.json`` beside ``gt.txt``) or COCO-style JSON
(``annotations`` or HIT-UAV's ``annotation`` key; frames keyed by file name; ``DontCare`` boxes
are ignore regions).  Predictions: MOT text (``frame,id,x,y,w,h,
score,...``) or the JSON written by ``thermscout detect --json`` (which also names each frame's
file, so it matches COCO truth by file name).

Matching is greedy by descending score (as COCO does), each prediction to the unmatched truth box
of highest IoU ≥ ``iou``; an unmatched prediction lying mostly (≥ 50 %) inside an ignore region
is not counted.  Greedy-by-score matching is the same for every score cut, so one pass gives the
whole ROC.  ROC: true positive rate TP/(TP+FN) against false positive rate FP(t)/FP(0), i.e.
over the false candidates the detector put out at its lowest score; the curve ends at the
detector's overall sensitivity, so AUC ≤ that sensitivity (AUC = sensitivity when every false
candidate scores below every true one).
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from thermscout.boxes import inside_fraction, iou_matrix
from thermscout.errors import ConfigError, SourceError

Key = int | str  # a 1-based frame number or a file name


@dataclass(frozen=True)
class FrameTruth:
    boxes_xywh: np.ndarray
    ignore_xywh: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))


@dataclass(frozen=True)
class FramePred:
    boxes_xywh: np.ndarray
    scores: np.ndarray


@dataclass(frozen=True)
class Truth:
    frames: dict[Key, FrameTruth]
    keyed_by: str  # "frame" or "file"
    name: str = ""


@dataclass(frozen=True)
class Result:
    """One sequence's figures.  ``roc_fpr``/``roc_tpr`` from (0, 0) over decreasing scores."""

    name: str
    tp: int
    fp: int
    fn: int
    sensitivity: float
    precision: float
    f_score: float
    auc: float
    ap: float
    roc_fpr: np.ndarray
    roc_tpr: np.ndarray
    iou: float
    score_min: float
    n_frames: int

    def row(self) -> dict[str, float | int | str]:
        return {"name": self.name, "tp": self.tp, "fp": self.fp, "fn": self.fn,
                "sensitivity": self.sensitivity, "precision": self.precision,
                "f_score": self.f_score, "auc": self.auc, "ap": self.ap, "iou": self.iou,
                "score_min": self.score_min, "frames": self.n_frames}


def _read_text(path: Path) -> str:
    try:
        return path.read_text()
    except OSError as err:
        raise SourceError(f"{path}: cannot read ({err.strerror or err})") from err


def _mot_rows(path: Path) -> np.ndarray:
    rows = []
    for n, line in enumerate(_read_text(path).splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = re.split(r"[,\s]+", line)
        try:
            vals = [float(p) for p in parts[:9]]
        except ValueError:
            raise SourceError(f"{path}:{n}: not a MOT row (frame,id,x,y,w,h,score,...): {line[:60]!r}") from None
        if len(vals) < 6:
            raise SourceError(f"{path}:{n}: a MOT row needs at least 6 fields, got {len(vals)}")
        if len(vals) == 6:
            vals.append(1.0)
        rows.append(vals + [-1.0] * (9 - len(vals)))  # (MOT17: class, visibility)
    return np.array(rows, dtype=np.float64).reshape(-1, 9)


def load_truth(path: str | Path, *, category: int | str | None = None, min_visibility: float = 0.0) -> Truth:
    """Truth of one sequence or image collection (see module docstring).

    ``category``: for COCO JSON, the category id or name counted as a person (default: the
    category named person, case-insensitive).  ``min_visibility`` (MOT truth): people seen less
    than this fraction (out of the frame or hidden) become ignore regions, as pedestrian benchmarks
    leave out heavily truncated people; the fraction is MOT17's column 9, or, where that is -1,
    the ``visible`` of the synthetic ``truth.json`` beside the file.
    """
    if not 0.0 <= min_visibility <= 1.0:
        raise ConfigError(f"min_visibility must be in [0, 1], got {min_visibility}")
    path = Path(path)
    if not path.exists():
        raise SourceError(f"{path}: no such truth file")
    if path.suffix.lower() == ".json":
        if min_visibility > 0:
            raise ConfigError(f"{path}: min_visibility needs MOT truth (gt.txt), not COCO JSON")
        return _coco_truth(path, category)
    rows = _mot_rows(path)
    seen = _visibility(path, rows) if min_visibility > 0 else np.ones(len(rows))
    frames: dict[Key, list[np.ndarray]] = {}
    ignores: dict[Key, list[np.ndarray]] = {}
    for r, v in zip(rows, seen):
        target = ignores if r[6] == 0 or v < min_visibility else frames
        target.setdefault(int(r[0]), []).append(r[2:6])
        frames.setdefault(int(r[0]), [])
    out = {
        k: FrameTruth(np.array(v).reshape(-1, 4), np.array(ignores.get(k, [])).reshape(-1, 4))
        for k, v in frames.items()
    }
    return Truth(out, "frame", _seq_name(path))


def _visibility(path: Path, rows: np.ndarray) -> np.ndarray:
    """Per MOT row: the visible fraction (column 9, else the synthetic truth beside the file)."""
    vis = rows[:, 8].copy()
    missing = vis < 0
    if not missing.any():
        return vis
    side = path.parent / "truth.json"
    if not side.is_file():
        raise ConfigError(f"{path}: no visibility (MOT17 column 9) and no truth.json beside it")
    from thermscout.synth.errors import SynthError
    from thermscout.synth.truth import load_truth as load_synth

    try:
        synth = load_synth(side)
        known = {(fr["index"] + 1, p["id"]): float(p["visible"]) for fr in synth["frames"] for p in fr["people"]}
    except (SynthError, KeyError, TypeError) as err:
        raise ConfigError(f"{side}: no visibility to read ({err})") from err
    for i in np.flatnonzero(missing):
        key = (int(rows[i, 0]), int(rows[i, 1]))
        if key not in known:
            raise ConfigError(f"{side}: no person {key[1]} in frame {key[0]} of {path.name}")
        vis[i] = known[key]
    return vis


def _seq_name(path: Path) -> str:
    return path.parent.name if path.stem in ("gt", "truth", "pred", "det") else path.stem


def _coco_truth(path: Path, category: int | str | None) -> Truth:
    try:
        doc = json.loads(_read_text(path))
    except json.JSONDecodeError as err:
        raise SourceError(f"{path}: not JSON ({err})") from err
    if not isinstance(doc, dict) or "images" not in doc:
        raise SourceError(f"{path}: COCO truth needs an 'images' list")
    anns = doc.get("annotations", doc.get("annotation"))
    if anns is None:
        raise SourceError(f"{path}: COCO truth needs an 'annotations' (or 'annotation') list")
    cats = {c["id"]: str(c.get("name", "")) for c in doc.get("categories", [])}
    if category is None:
        person = [i for i, n in cats.items() if n.lower() == "person"]
        if not person:
            raise ConfigError(f"{path}: no category named person; give the category id")
        cat = person[0]
    elif isinstance(category, str) and not category.lstrip("-").isdigit():
        named = [i for i, n in cats.items() if n.lower() == category.lower()]
        if not named:
            raise ConfigError(f"{path}: no category named {category!r} (have {sorted(cats.values())})")
        cat = named[0]
    else:
        cat = int(category)
    dontcare = {i for i, n in cats.items() if n.lower() in ("dontcare", "dont_care", "ignore")}
    names = {}
    for im in doc["images"]:
        name = im.get("file_name", im.get("filename"))
        if name is None:
            raise SourceError(f"{path}: image {im.get('id')} has no file_name")
        names[im["id"]] = Path(name).name
    boxes: dict[Key, list] = {n: [] for n in names.values()}
    ignore: dict[Key, list] = {n: [] for n in names.values()}
    for a in anns:
        name = names.get(a["image_id"])
        if name is None:
            continue
        if a["category_id"] == cat and not a.get("iscrowd", 0):
            boxes[name].append(a["bbox"])
        elif a["category_id"] in dontcare or (a["category_id"] == cat and a.get("iscrowd", 0)):
            ignore[name].append(a["bbox"])
    frames = {
        k: FrameTruth(np.array(v, dtype=np.float64).reshape(-1, 4), np.array(ignore[k], dtype=np.float64).reshape(-1, 4))
        for k, v in boxes.items()
    }
    return Truth(frames, "file", path.stem)


def load_pred(path: str | Path, *, frame_files: list[str] | None = None) -> dict[Key, FramePred]:
    """Predictions keyed by frame number (MOT) or file name (our JSON, or MOT + ``frame_files``).

    ``frame_files``: the source's file names in frame order, to key MOT rows by file name.
    """
    path = Path(path)
    if not path.exists():
        raise SourceError(f"{path}: no such prediction file")
    out: dict[Key, FramePred] = {}
    if path.suffix.lower() == ".json":
        try:
            doc = json.loads(_read_text(path))
            for fr in doc["frames"]:
                key: Key = Path(fr["file"]).name if fr.get("file") else int(fr["frame"])
                dets = fr.get("detections", [])
                out[key] = FramePred(
                    np.array([d["box_xywh"] for d in dets], dtype=np.float64).reshape(-1, 4),
                    np.array([d["score"] for d in dets], dtype=np.float64),
                )
        except (json.JSONDecodeError, KeyError, TypeError) as err:
            raise SourceError(f"{path}: not a thermscout detect JSON ({err})") from err
        return out
    rows = _mot_rows(path)
    for f in (int(v) for v in np.unique(rows[:, 0])):
        r = rows[rows[:, 0] == f]
        key: Key = f
        if frame_files is not None:
            if not 1 <= f <= len(frame_files):
                raise SourceError(f"{path}: frame {f} is beyond the {len(frame_files)} frame files")
            key = Path(frame_files[f - 1]).name
        out[key] = FramePred(r[:, 2:6].copy(), r[:, 6].copy())
    return out


def match_frame(truth: FrameTruth, pred: FramePred, *, iou: float) -> tuple[np.ndarray, np.ndarray]:
    """(scores, is_tp) of the counted predictions of one frame; ignored ones are left out."""
    if len(pred.scores) == 0:
        return np.zeros(0), np.zeros(0, dtype=bool)
    order = np.argsort(-pred.scores, kind="stable")
    boxes, scores = pred.boxes_xywh[order], pred.scores[order]
    is_tp = np.zeros(len(scores), dtype=bool)
    if len(truth.boxes_xywh):
        m = iou_matrix(boxes, truth.boxes_xywh)
        taken = np.zeros(len(truth.boxes_xywh), dtype=bool)
        for i in range(len(scores)):
            row = np.where(taken, -1.0, m[i])
            j = int(row.argmax())
            if row[j] >= iou:
                taken[j] = True
                is_tp[i] = True
    counted = np.ones(len(scores), dtype=bool)
    if len(truth.ignore_xywh):
        inside = inside_fraction(boxes, truth.ignore_xywh).max(axis=1) >= 0.5
        counted = is_tp | ~inside
    return scores[counted], is_tp[counted]


def evaluate(
    truth: Truth,
    pred: Mapping[Key, FramePred],
    *,
    iou: float = 0.5,
    score_min: float = 0.5,
    name: str | None = None,
) -> Result:
    """Figures of ``pred`` against ``truth`` (frames in ``pred`` that truth lacks: see below).

    Frame-numbered truth (MOT) lists only frames with people, so predictions on other frames
    count as false positives.  File-keyed truth (COCO) lists every image; predictions on files
    it does not list are left out.
    """
    if not 0.0 < iou <= 1.0:
        raise ConfigError(f"iou must be in (0, 1], got {iou}")
    keys = set(truth.frames)
    if truth.keyed_by == "frame":
        keys |= {k for k in pred if isinstance(k, int)}
    elif not any(k in truth.frames for k in pred) and pred:
        raise ConfigError(
            "no prediction frame matches a truth file name; give predictions as "
            "thermscout detect --json output or MOT with --frames DIR"
        )
    empty_t = FrameTruth(np.zeros((0, 4)))
    empty_p = FramePred(np.zeros((0, 4)), np.zeros(0))
    all_scores, all_tp = [], []
    n_truth = 0
    for k in keys:
        t = truth.frames.get(k, empty_t)
        n_truth += len(t.boxes_xywh)
        s, tp = match_frame(t, pred.get(k, empty_p), iou=iou)
        all_scores.append(s)
        all_tp.append(tp)
    scores = np.concatenate(all_scores) if all_scores else np.zeros(0)
    tps = np.concatenate(all_tp) if all_tp else np.zeros(0, dtype=bool)
    sel = scores >= score_min
    tp = int(tps[sel].sum())
    fp = int((~tps[sel]).sum())
    fn = n_truth - tp
    sens = tp / n_truth if n_truth else float("nan")
    prec = tp / (tp + fp) if tp + fp else float("nan")
    f = 2 * tp / (2 * tp + fp + fn) if (2 * tp + fp + fn) else float("nan")
    fpr, tpr, auc, ap = _curves(scores, tps, n_truth)
    return Result(name if name is not None else truth.name, tp, fp, fn, sens, prec, f, auc, ap,
                  fpr, tpr, iou, score_min, len(keys))


def _curves(scores: np.ndarray, tps: np.ndarray, n_truth: int) -> tuple[np.ndarray, np.ndarray, float, float]:
    order = np.argsort(-scores, kind="stable")
    s, t = scores[order], tps[order]
    ctp = np.cumsum(t)
    cfp = np.cumsum(~t)
    # one point per distinct score (ties move together)
    last = np.r_[np.flatnonzero(np.diff(s) != 0), len(s) - 1] if len(s) else np.zeros(0, dtype=int)
    ctp, cfp = ctp[last], cfp[last]
    n_fp = cfp[-1] if len(cfp) else 0
    tpr = np.r_[0.0, ctp / n_truth] if n_truth else np.r_[0.0, np.zeros(len(ctp))]
    fpr = np.r_[0.0, cfp / n_fp] if n_fp else np.r_[0.0, np.zeros(len(cfp))]
    if n_fp == 0:
        auc = float(tpr[-1])  # no false candidates at all: the ranking is perfect
        fpr = np.r_[fpr, 1.0]
        tpr = np.r_[tpr, tpr[-1]]
    else:
        auc = float(np.trapezoid(tpr, fpr))
    prec = ctp / np.maximum(ctp + cfp, 1)
    rec = ctp / n_truth if n_truth else np.zeros(len(ctp))
    ap = float(np.sum(np.diff(np.r_[0.0, rec]) * prec)) if len(rec) else 0.0
    return fpr, tpr, auc, ap


def format_table(results: list[Result]) -> str:
    """The rows of paper 001's tables, one column per sequence."""
    names = [r.name or f"seq{i + 1}" for i, r in enumerate(results)]
    width = max(12, *(len(n) + 2 for n in names))
    rows = [("", names)]
    rows += [
        ("True positives", [str(r.tp) for r in results]),
        ("False positives", [str(r.fp) for r in results]),
        ("False negatives", [str(r.fn) for r in results]),
        ("Sensitivity", [f"{r.sensitivity:.4f}" for r in results]),
        ("Precision", [f"{r.precision:.4f}" for r in results]),
        ("F-score", [f"{r.f_score:.4f}" for r in results]),
        ("AUC", [f"{r.auc:.4f}" for r in results]),
        ("AP", [f"{r.ap:.4f}" for r in results]),
    ]
    return "\n".join(f"{label:<16}" + "".join(f"{v:>{width}}" for v in vals) for label, vals in rows)


def plot_roc(results: list[Result], path: str | Path) -> Path:
    """Write the ROC curves of ``results`` to a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4.5), dpi=100)
    for r in results:
        ax.plot(r.roc_fpr, r.roc_tpr, marker=".", label=f"{r.name} (AUC {r.auc:.3f})")
    ax.plot([0, 1], [0, 1], color="0.7", lw=0.8, ls="--")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("false positive rate (of the detector's false candidates)")
    ax.set_ylabel("sensitivity")
    ax.set_title(f"ROC, IoU {results[0].iou:g}" if results else "ROC")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path
