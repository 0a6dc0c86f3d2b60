"""Heart-rate accuracy against synthetic (or any) truth: MAE, RMSE, Pearson r, share within 5 bpm.

A case is a sequence of frames and a truth dict in the ``thermscout-synth-truth/1`` layout
(per-frame people with ``box_xywh``, ``mask``, ``arteries`` and ``heart_rate_bpm``). Every
living person is followed by one ``VitalsMonitor`` per (method, ROI mode): ``given`` reads the
truth artery box of the first frame (carotid, else temporal, else radial), ``auto`` gets only
the person's box and mask, as from a detector (``paper``: the same, with the ROI picked by the
paper's warmest-band threshold instead of the pulse map). Each once-a-second estimate made over a full
window is compared with the mean true rate over the samples it used. Dead people and warm
objects must give null: their share of non-null estimates is the false-positive rate.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from thermscout.errors import SourceError
from thermscout.types import Frame
from thermscout.vitals.monitor import VitalsMonitor
from thermscout.vitals.rate import pow2_length

METHODS = ("paper", "baseline")
ROI_MODES = ("given", "auto")
ALL_ROI_MODES = ("given", "auto", "paper")  # paper: §III-B threshold ROI on the located parts
ARTERY_ORDER = ("carotid", "temporal", "radial")


@dataclass
class Case:
    """``frames`` an iterable of Frame; ``truth`` the truth.json dict; ``name`` for reports."""

    name: str
    frames: Iterable[Frame]
    truth: dict


@dataclass
class Tally:
    """Estimates of one (method, ROI mode): pairs for the living, counts for the pulse-less."""

    est: list[float] = field(default_factory=list)
    true: list[float] = field(default_factory=list)
    peak_est: list[float] = field(default_factory=list)  # gate ignored
    peak_true: list[float] = field(default_factory=list)
    nulls: int = 0
    negatives: int = 0
    false_pos: int = 0

    def metrics(self) -> dict:
        e, t = np.asarray(self.est), np.asarray(self.true)
        err = e - t
        n_live = len(e) + self.nulls
        out = {
            "n": int(len(e)),
            "coverage": float(len(e) / n_live) if n_live else float("nan"),
            "mae": float(np.abs(err).mean()) if len(e) else float("nan"),
            "rmse": float(np.sqrt((err**2).mean())) if len(e) else float("nan"),
            "pearson_r": float(np.corrcoef(e, t)[0, 1]) if len(e) > 2 and e.std() > 0 and t.std() > 0
            else float("nan"),
            "within_5": float((np.abs(err) <= 5).mean()) if len(e) else float("nan"),
            "negatives": int(self.negatives),
            "false_positive_rate": float(self.false_pos / self.negatives) if self.negatives
            else float("nan"),
        }
        pe, pt = np.asarray(self.peak_est), np.asarray(self.peak_true)
        out["mae_ungated"] = float(np.abs(pe - pt).mean()) if len(pe) else float("nan")
        return out


def _decode_mask(p: dict) -> np.ndarray | None:
    m = p.get("mask")
    if not m:
        return None
    h, w = (int(v) for v in m["size"])
    runs = np.asarray(m["rle"], dtype=np.int64)
    flat = np.zeros(h * w, bool)
    pos = 0
    for i, r in enumerate(runs):
        if i % 2:
            flat[pos : pos + r] = True
        pos += r
    return flat.reshape(h, w)


def evaluate_cases(
    cases: Iterable[Case],
    *,
    methods: tuple[str, ...] = METHODS,
    roi_modes: tuple[str, ...] = ROI_MODES,
    window_s: float = 20.0,
    equalize: bool = False,
) -> dict[str, dict]:
    """Metrics per "method/roi_mode" over all cases."""
    tallies = {f"{m}/{r}": Tally() for m in methods for r in roi_modes}
    for case in cases:
        _run_case(case, tallies, methods, roi_modes, window_s, equalize)
    return {k: t.metrics() for k, t in tallies.items()}


def _run_case(case, tallies, methods, roi_modes, window_s, equalize) -> None:
    truth = case.truth
    fps = float(truth["fps"])
    alive = {str(k): bool(v["alive"]) for k, v in truth.get("people", {}).items()}
    hr_series = {str(k): v.get("heart_rate_bpm") for k, v in truth.get("people", {}).items()}
    monitors: dict[tuple[str, str, str], VitalsMonitor] = {}
    frame_index: dict[str, list[int]] = {}  # frames each subject was sampled in
    counted: dict[tuple[str, str, str], int] = {}
    full = pow2_length(int(round(window_s * fps)))
    for frame in case.frames:
        ft = truth["frames"][frame.index]
        subjects = []
        for p in ft.get("people", []):
            subjects.append((f"p{p['id']}", p["box_xywh"], _decode_mask(p), p.get("arteries", {}),
                             alive.get(str(p["id"]), False)))
        for k, ng in enumerate(ft.get("negatives", [])):
            subjects.append((f"n{k}{ng['kind']}", ng["box_xywh"], None, {}, False))
        for sid, box, mask, arteries, is_alive in subjects:
            frame_index.setdefault(sid, []).append(frame.index)
            for method in methods:
                for mode in roi_modes:
                    key = (sid, method, mode)
                    if key not in monitors:
                        roi = next((arteries[a] for a in ARTERY_ORDER if a in arteries), None)
                        if mode == "given" and roi is None:
                            continue
                        monitors[key] = VitalsMonitor(
                            fps, window_s=window_s, method=method, equalize=equalize,
                            roi_xywh=roi if mode == "given" else None, keep_debug=False,
                            roi_select="paper" if mode == "paper" else "pulse-map")
                    mon = monitors[key]
                    before = len(mon.series)
                    mon.update(frame, box, mask)
                    if len(mon.series) == before or mon.last_heart is None:
                        continue
                    if mon.last_heart.n_samples < full:
                        continue  # only full windows
                    tally = tallies[f"{method}/{mode}"]
                    hr = mon.last_heart
                    counted[key] = counted.get(key, 0) + 1
                    if is_alive and hr_series.get(sid[1:]) is not None:
                        idx = frame_index[sid][-hr.n_samples:]
                        true = float(np.mean(np.asarray(hr_series[sid[1:]])[idx]))
                        if hr.rate_per_min is None:
                            tally.nulls += 1
                        else:
                            tally.est.append(hr.rate_per_min)
                            tally.true.append(true)
                        if hr.peak_per_min is not None:
                            tally.peak_est.append(hr.peak_per_min)
                            tally.peak_true.append(true)
                    elif not is_alive:
                        tally.negatives += 1
                        tally.false_pos += hr.rate_per_min is not None


def synth_cases(
    scenario: str, seeds: Iterable[int], *, frames: int | None = None, units: str = "centikelvin",
) -> Iterator[Case]:
    """Cases generated on the fly with ``thermscout.synth``."""
    from thermscout.synth import generate

    for seed in seeds:
        scene = generate(scenario, seed=int(seed), frames=frames, units=units)
        yield Case(f"{scenario}#{seed}", scene.frames(), scene.truth)


def folder_cases(dirs: Iterable[str | Path], *, units: str = "auto") -> Iterator[Case]:
    """Cases from folders holding frames plus ``truth.json`` (as ``write_scene`` writes)."""
    from thermscout.io import open_source

    for d in dirs:
        path = Path(d)
        tp = path / "truth.json"
        if not tp.is_file():
            raise SourceError(f"{path}: no truth.json")
        try:
            truth = json.loads(tp.read_text())
        except (OSError, ValueError) as err:
            raise SourceError(f"{tp}: unreadable truth ({err})") from err

        def frames(path=path, truth=truth):
            with open_source(str(path), fps=float(truth["fps"]), units=units) as src:
                yield from src

        yield Case(str(path), frames(), truth)


def format_table(results: dict[str, dict]) -> str:
    """Fixed-width table of ``evaluate_cases`` results."""
    head = (f"{'method/roi':16s} {'n':>5s} {'cover':>6s} {'MAE':>6s} {'RMSE':>6s} {'r':>6s} "
            f"{'<=5bpm':>7s} {'MAEall':>7s} {'neg':>5s} {'FPR':>6s}")
    lines = [head]
    for k, m in results.items():
        lines.append(
            f"{k:16s} {m['n']:5d} {m['coverage']:6.2f} {m['mae']:6.2f} {m['rmse']:6.2f} "
            f"{m['pearson_r']:6.3f} {m['within_5']:7.2f} {m['mae_ungated']:7.2f} "
            f"{m['negatives']:5d} {m['false_positive_rate']:6.3f}")
    return "\n".join(lines)


def evaluate_parts(cases: Iterable[Case], *, every: int = 30) -> dict[str, dict]:
    """Body-part locator against truth part boxes, every ``every``-th frame: per part the share
    of located boxes whose centre falls in the true box (``hit``) and of true parts that were
    located at all (``found``). Hands match either true hand."""
    from thermscout.roi.parts import locate_parts
    from thermscout.vitals.signal import working_image

    names = ("head", "neck", "chest", "hand")
    tally = {n: {"true": 0, "found": 0, "hit": 0} for n in names}
    for case in cases:
        for frame in case.frames:
            if frame.index % every:
                continue
            img = working_image(frame)
            for p in case.truth["frames"][frame.index].get("people", []):
                truth_parts = p.get("parts", {})
                got = locate_parts(img, p["box_xywh"], _decode_mask(p)).as_dict()
                for n in names:
                    tb = [v for k, v in truth_parts.items() if k == n or (n == "hand" and
                          k.startswith("hand"))]
                    pb = [v for k, v in got.items() if k == n or (n == "hand" and
                          k.startswith("hand"))]
                    if not tb:
                        continue
                    tally[n]["true"] += len(tb)
                    tally[n]["found"] += min(len(pb), len(tb))
                    for b in pb[: len(tb)]:
                        cx, cy = b[0] + b[2] / 2, b[1] + b[3] / 2
                        tally[n]["hit"] += any(t[0] <= cx <= t[0] + t[2] and t[1] <= cy <= t[1] + t[3]
                                               for t in tb)
    return {n: {"true": v["true"], "found": v["found"] / v["true"] if v["true"] else float("nan"),
                "hit": v["hit"] / v["true"] if v["true"] else float("nan")}
            for n, v in tally.items()}


def compare_equalisation(cases: Iterable[Case], *, arteries=("carotid", "temporal"),
                         window_s: float = 20.0) -> list[dict]:
    """Pulse SNR and peak error of the plain mean vs. the equalised mean (paper eq. 4-5) in the
    truth artery ROIs of each living person, over the last window of each case."""
    rows = []
    for case in cases:
        frames = list(case.frames)
        truth = case.truth
        fps = float(truth["fps"])
        for pid, person in truth.get("people", {}).items():
            if not person.get("alive") or person.get("heart_rate_bpm") is None:
                continue
            first = next((p for f in truth["frames"] for p in f["people"] if str(p["id"]) == pid), None)
            if first is None:
                continue
            for name in arteries:
                roi = first.get("arteries", {}).get(name)
                if roi is None:
                    continue
                row = {"case": case.name, "person": pid, "artery": name}
                for eq in (False, True):
                    mon = VitalsMonitor(fps, window_s=window_s, roi_xywh=roi, equalize=eq,
                                        keep_debug=False)
                    for fr in frames:
                        p = next((q for q in truth["frames"][fr.index]["people"]
                                  if str(q["id"]) == pid), None)
                        if p is not None:
                            mon.update(fr, p["box_xywh"])
                    mon.refresh()
                    h = mon.last_heart
                    true = float(np.mean(np.asarray(person["heart_rate_bpm"])[-h.n_samples:]))
                    key = "equalised" if eq else "plain"
                    row[f"{key}_snr_db"] = h.snr_db
                    row[f"{key}_err_bpm"] = abs(h.peak_per_min - true) if h.peak_per_min else None
                rows.append(row)
    return rows
