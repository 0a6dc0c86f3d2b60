"""Cascade benchmarks.

  speed   training speed: one stage timed at the issue's full size (5,000 positives, 10,000
          negatives), a plain sort-based stump search as the in-process baseline, and the
          extrapolation to a 15-stage cascade; evaluation speed against cv2.CascadeClassifier.
  verify  person sensitivity / precision / F with and without verification (shipped person
          cascade; HOG + linear SVM baseline trained on the same data) on HIT-UAV test frames
          and synthetic scenes, with ms per frame; window ROC of both classifiers.

Run: .venv/bin/python benchmarks/bench_cascade.py speed|verify [--frames N]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

from thermscout.cascade import PersonVerifier, load_model, model_path
from thermscout.cascade.boost import train_stage
from thermscout.cascade.data import crop_window, load_coco, to_gray8, window_box
from thermscout.cascade.evaluate import score_stages
from thermscout.cascade.features import haar_features, window_stack_values
from thermscout.cascade.shipped import RECIPES, training_data
from thermscout.cascade.train import NegativeSampler
from thermscout.types import Frame, Units

REPO = Path(__file__).resolve().parents[1]
HIT_UAV = (REPO / ".." / "shared" / "data" / "hit_uav").resolve()


def _plain_stump_search(x: np.ndarray, y: np.ndarray, w: np.ndarray) -> tuple[int, float]:
    """Baseline: exact Gentle-AdaBoost stump search by sorting every feature (no binning)."""
    best = (-np.inf, 0, 0.0)
    for f in range(x.shape[1]):
        order = np.argsort(x[:, f], kind="stable")
        wy = np.cumsum((w * y)[order])
        ww = np.cumsum(w[order])
        sl, wl = wy[:-1], ww[:-1]
        sr, wr = wy[-1] - sl, ww[-1] - wl
        gain = sl**2 / (wl + 1e-12) + sr**2 / (wr + 1e-12)
        k = int(np.argmax(gain))
        if gain[k] > best[0]:
            best = (gain[k], f, float(x[order[k], f]))
    return best[1], best[2]


def speed(args) -> None:
    rec = RECIPES["person"]
    print("loading person windows (HIT-UAV + synthetic) ...", flush=True)
    pos, negs, _, _ = training_data(rec, data_root=HIT_UAV, seed=0, scale=1.0)
    rng = np.random.default_rng(0)
    pos = pos[rng.choice(len(pos), min(5000, len(pos)), replace=False)]
    sampler = NegativeSampler(negs, *rec.size, rng=1, max_share=0.002)
    t0 = time.perf_counter()
    neg, _, _ = sampler.collect(None, 10_000)
    t_sample = time.perf_counter() - t0
    feats = haar_features(*rec.size, max_features=args.features, rng=0)
    t0 = time.perf_counter()
    xp, _ = window_stack_values(pos, feats)
    xn, _ = window_stack_values(neg, feats)
    t_feat = time.perf_counter() - t0
    t0 = time.perf_counter()
    res = train_stage(xp, xn, max_false_alarm=0.0, max_weak=args.stumps)  # exactly `stumps` stumps
    t_stage = time.perf_counter() - t0
    per_stump = t_stage / res.n_weak
    # baseline on a feature subset, scaled to all features
    sub = 200
    x = np.concatenate([xp, xn])[:, :sub].astype(np.float64)
    y = np.r_[np.ones(len(xp)), -np.ones(len(xn))]
    w = np.full(len(y), 1.0 / len(y))
    t0 = time.perf_counter()
    _plain_stump_search(x, y, w)
    t_plain = (time.perf_counter() - t0) * len(feats) / sub
    print(f"windows {rec.size[0]}x{rec.size[1]}: {len(pos)} positives, {len(neg)} negatives, "
          f"{len(feats)} features")
    print(f"  negative sampling {t_sample:.1f} s, feature matrices {t_feat:.1f} s")
    print(f"  stage of {res.n_weak} stumps: {t_stage:.1f} s = {per_stump:.2f} s/stump "
          f"(binned sparse-histogram search)")
    print(f"  plain sort-based stump search: {t_plain:.2f} s/stump (extrapolated from {sub} "
          f"features) -> ratio {t_plain / per_stump:.1f}x")
    report = REPO / "docs" / "cascade_training.json"
    if report.is_file():
        counts = [s["n_weak"] for s in json.loads(report.read_text())[0]["stages"]]
        # stages beyond the shipped ones: grow like the last observed increments
        step = max(1, (counts[-1] - counts[0]) // max(1, len(counts) - 1))
        while len(counts) < 15:
            counts.append(min(100, counts[-1] + step))
        n_stumps = sum(counts)
        overhead = t_sample * 3 + t_feat  # later stages sample more windows per kept negative
        est = n_stumps * per_stump + 15 * overhead
        print(f"  15-stage estimate: {n_stumps} stumps (shipped person cascade's per-stage counts, "
              f"extended linearly, max 100) -> {est / 60:.1f} min "
              f"(plain search: {(n_stumps * t_plain + 15 * overhead) / 60:.1f} min)")
    # evaluation speed: thermscout scan vs cv2 detectMultiScale on a HIT-UAV frame
    from thermscout.cascade.detect import scan

    img = cv2.imread(str(sorted((HIT_UAV / "test").glob("*.jpg"))[0]), cv2.IMREAD_GRAYSCALE)
    c = load_model("person")
    cc = cv2.CascadeClassifier(str(model_path("person")))
    t0 = time.perf_counter()
    boxes, _ = scan(c, img, scale_factor=1.2)
    t_ours = time.perf_counter() - t0
    t0 = time.perf_counter()
    theirs = cc.detectMultiScale(img, scaleFactor=1.2, minNeighbors=0)
    t_cv = time.perf_counter() - t0
    print(f"full-frame scan 640x512, scale 1.2: thermscout {1000 * t_ours:.0f} ms "
          f"({len(boxes)} hits), OpenCV {1000 * t_cv:.0f} ms ({len(theirs)} hits), "
          f"ratio {t_ours / max(t_cv, 1e-9):.1f}x")


class HogSvm:
    """Baseline person classifier: HOG (cv2.HOGDescriptor) + linear SVM (cv2.ml.SVM)."""

    WIN = (24, 40)  # the cascade's 12x20 window at 2x, so 4x4-pixel cells fit

    def __init__(self):
        self.hog = cv2.HOGDescriptor(self.WIN, (8, 8), (4, 4), (4, 4), 9)
        self.svm = None

    def features(self, windows: np.ndarray) -> np.ndarray:
        out = [self.hog.compute(cv2.resize(w, self.WIN, interpolation=cv2.INTER_LINEAR)).ravel()
               for w in windows]
        return np.asarray(out, dtype=np.float32)

    def fit(self, pos: np.ndarray, neg: np.ndarray, *, c: float = 0.01) -> None:
        x = np.concatenate([self.features(pos), self.features(neg)])
        y = np.r_[np.ones(len(pos)), -np.ones(len(neg))].astype(np.int32)
        svm = cv2.ml.SVM_create()
        svm.setType(cv2.ml.SVM_C_SVC)
        svm.setKernel(cv2.ml.SVM_LINEAR)
        svm.setC(c)
        svm.setTermCriteria((cv2.TERM_CRITERIA_MAX_ITER + cv2.TERM_CRITERIA_EPS, 2000, 1e-4))
        svm.train(x, cv2.ml.ROW_SAMPLE, y)
        self.svm = svm

    def decision(self, windows: np.ndarray) -> np.ndarray:
        _, raw = self.svm.predict(self.features(windows), flags=cv2.ml.STAT_MODEL_RAW_OUTPUT)
        return -raw.ravel()  # OpenCV's raw output is negative for the +1 class

    def verifier(self, size, threshold: float = 0.0):
        def verify(frame, dets):
            if len(dets) == 0:
                return dets
            img8 = to_gray8(frame)
            keep = []
            for b in dets.boxes_xywh:
                crops = []
                for s in (0.85, 1.0, 1.2):  # a small search like the cascade verifier's
                    for dx in (-0.15, 0.0, 0.15):
                        for dy in (-0.15, 0.0, 0.15):
                            wb = window_box(b, size, 0.1)
                            wb = np.array([wb[0] + dx * wb[2] + wb[2] * (1 - s) / 2,
                                           wb[1] + dy * wb[3] + wb[3] * (1 - s) / 2,
                                           wb[2] * s, wb[3] * s])
                            crops.append(crop_window(img8, wb, size))
                keep.append(self.decision(np.stack(crops)).max() > threshold)
            return dets[np.asarray(keep)]
        return verify


def _hit_uav_frames(n: int):
    items = load_coco(HIT_UAV / "annotations" / "test.json", HIT_UAV / "test")
    rng = np.random.default_rng(42)
    for i in np.sort(rng.choice(len(items), min(n, len(items)), replace=False)):
        yield Frame(items[i].image(), 0.0, Units.AGC), items[i].boxes_xywh


def verify(args) -> None:
    from thermscout.detect import Detector
    from thermscout.synth import generate

    rec = RECIPES["person"]
    pos, negs, _, held = training_data(rec, data_root=HIT_UAV, seed=0, scale=1.0)
    sampler = NegativeSampler(negs, *rec.size, rng=3, max_share=0.002)
    cascade = load_model("person")
    neg, _, _ = sampler.collect(None, 2 * len(pos))
    t0 = time.perf_counter()
    hog = HogSvm()
    hog.fit(pos, neg)
    hard = neg[hog.decision(neg) > -0.5]  # one round of hard-negative mining, like bootstrapping
    more, _, _ = sampler.collect(None, 4 * len(pos))
    more = more[hog.decision(more) > -0.5]
    hog.fit(pos, np.concatenate([neg, hard, more]))
    print(f"HOG+SVM trained on {len(pos)} positives, {len(neg) + len(hard) + len(more)} "
          f"negatives in {time.perf_counter() - t0:.0f} s")
    results = {"window_roc": {}, "frames": {}}
    for key, (hp, hn) in held.items():
        s2 = NegativeSampler(hn, *rec.size, rng=9, max_share=0.002)
        wn, gate, _ = s2.collect(None, 20_000)
        d_pos, _ = cascade.evaluate_windows(hp)
        d_neg, _ = cascade.evaluate_windows(wn)
        hit_c = float((d_pos == len(cascade.stages)).mean())
        fa_c = float((d_neg == len(cascade.stages)).mean())
        sp, sn = hog.decision(hp), hog.decision(wn)
        thr = np.quantile(sp, 1 - hit_c)  # HOG at the cascade's hit rate
        fa_h = float((sn >= thr).mean())
        fa_h0 = float((sn > 0).mean())
        results["window_roc"][key] = {"cascade_hit": hit_c, "cascade_fa": fa_c,
                                      "hog_fa_at_cascade_hit": fa_h, "hog_hit_at_0": float((sp > 0).mean()),
                                      "hog_fa_at_0": fa_h0, "n_pos": len(hp), "n_neg": len(wn)}
        print(f"windows {key}: cascade hit {hit_c:.3f} FA {fa_c:.4f} | HOG+SVM at that hit FA "
              f"{fa_h:.4f}; HOG at 0: hit {(sp > 0).mean():.3f} FA {fa_h0:.4f} (std-gated windows)")
    verifiers = {"none": None, "cascade": PersonVerifier(), "hog_svm": hog.verifier(rec.size)}

    def detect_single(frame):
        return Detector(mode="single").update(frame)

    res = score_stages(_hit_uav_frames(args.frames), detect_single, verifiers)
    results["frames"]["hit_uav_test"] = {k: v.to_dict() for k, v in res.items()}
    sums = {k: v.to_dict() for k, v in res.items()}
    for scen in ("surveillance-still", "patrol-moving", "crowd-night", "warm-room"):
        scene = generate(scen, seed=777, frames=args.synth_frames)
        det = Detector(mode="auto", fps=scene.fps)

        def frames(scene=scene):
            for f in scene.frames():
                yield f, [p["box_xywh"] for p in f.meta["truth"]["people"]]

        r = score_stages(frames(), det.update, verifiers)
        results["frames"][scen] = {k: v.to_dict() for k, v in r.items()}
    for name, table in results["frames"].items():
        print(f"{name}:")
        for k, v in table.items():
            print(f"  {k:8s} sens {v['sensitivity']:.3f} prec {v['precision']:.3f} F {v['f1']:.3f} "
                  f"(tp {v['tp']} fp {v['fp']} fn {v['fn']}) {v['ms_per_frame']:.1f} ms/frame")
    out = REPO / "benchmarks" / "cascade_verify.json"
    if args.save:
        out.write_text(json.dumps(results, indent=1))
        print(f"saved {out}")
    del sums


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    s = sub.add_parser("speed")
    s.add_argument("--stumps", type=int, default=20)
    s.add_argument("--features", type=int, default=6000)
    v = sub.add_parser("verify")
    v.add_argument("--frames", type=int, default=150, help="HIT-UAV test frames")
    v.add_argument("--synth-frames", type=int, default=150, help="frames per synthetic scene")
    v.add_argument("--save", action="store_true", help="write benchmarks/cascade_verify.json")
    args = p.parse_args()
    {"speed": speed, "verify": verify}[args.what](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
