"""Cascade benchmarks.

  speed   training speed: one stage timed at the issue's full size (5,000 positives, 10,000
          negatives), a plain sort-based stump search as the in-process baseline, and the
          extrapolation to a 15-stage cascade; evaluation speed against cv2.CascadeClassifier.
  sweep   PersonVerifier min_hits against sensitivity/precision/F.
  parts   head/hand location inside person boxes of synthetic scenes, ms per person.
  scoring ms per HIT-UAV image: the detector alone, with the person scorer, and with the
          scorer parting groups at their heat peaks.
  verify  person sensitivity / precision / F with and without verification (shipped person
          cascade; HOG + linear SVM baseline trained on the same data) on HIT-UAV test frames
          and synthetic scenes, with ms per frame; window ROC of both classifiers.

Run: .venv/bin/python benchmarks/bench_cascade.py speed|verify|sweep|parts|scoring [--frames N]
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
    if args.full:  # the whole 15-stage training at the size, timed per stage
        from thermscout.cascade.train import train_cascade

        c0, t0 = time.process_time(), time.perf_counter()

        def show(r):
            print(f"  stage {r.index:2d}: {r.n_weak:3d} stumps hit {r.hit_rate:.4f} false alarm "
                  f"{r.false_alarm:.3f} acceptance before {r.acceptance:.2e} {r.seconds:.1f} s wall, "
                  f"{time.process_time() - c0:.0f} s CPU so far", flush=True)

        res = train_cascade(pos, sampler, stages=15, n_neg=10_000, max_features=args.features,
                            rng=0, on_stage=show)
        print(f"full run: {len(res.cascade.stages)} stages ({res.stop_reason}), "
              f"{(time.perf_counter() - t0) / 60:.1f} min wall, "
              f"{(time.process_time() - c0) / 60:.1f} min CPU")
        return
    t0, c0 = time.perf_counter(), time.process_time()
    neg, _, _ = sampler.collect(None, 10_000)
    t_sample, c_sample = time.perf_counter() - t0, time.process_time() - c0
    feats = haar_features(*rec.size, max_features=args.features, rng=0)
    t0, c0 = time.perf_counter(), time.process_time()
    xp, _ = window_stack_values(pos, feats)
    xn, _ = window_stack_values(neg, feats)
    t_feat, c_feat = time.perf_counter() - t0, time.process_time() - c0
    # setup (binning, sparse one-hot) vs per stump: a 1-stump stage and an N-stump stage
    t0, c0 = time.perf_counter(), time.process_time()
    train_stage(xp, xn, max_false_alarm=0.0, max_weak=1)
    t_one, c_one = time.perf_counter() - t0, time.process_time() - c0
    t0, c0 = time.perf_counter(), time.process_time()
    res = train_stage(xp, xn, max_false_alarm=0.0, max_weak=args.stumps)  # exactly `stumps` stumps
    t_stage, c_stage = time.perf_counter() - t0, time.process_time() - c0
    per_stump = (t_stage - t_one) / (res.n_weak - 1)
    cpu_stump = (c_stage - c_one) / (res.n_weak - 1)
    print(f"  stage setup {t_one:.1f} s wall / {c_one:.1f} s CPU; per stump {per_stump:.2f} s wall "
          f"/ {cpu_stump:.2f} s CPU (the machine is shared: CPU time is the unloaded figure)")
    # baseline on a feature subset, scaled to all features
    sub = 200
    x = np.concatenate([xp, xn])[:, :sub].astype(np.float64)
    y = np.r_[np.ones(len(xp)), -np.ones(len(xn))]
    w = np.full(len(y), 1.0 / len(y))
    c0 = time.process_time()
    _plain_stump_search(x, y, w)
    c_plain = (time.process_time() - c0) * len(feats) / sub
    print(f"windows {rec.size[0]}x{rec.size[1]}: {len(pos)} positives, {len(neg)} negatives, "
          f"{len(feats)} features")
    print(f"  negative sampling {t_sample:.1f} s wall / {c_sample:.1f} s CPU, feature matrices "
          f"{t_feat:.1f} s wall / {c_feat:.1f} s CPU")
    print(f"  plain sort-based stump search: {c_plain:.2f} s CPU/stump (extrapolated from {sub} "
          f"features) -> ratio {c_plain / cpu_stump:.1f}x")
    report = REPO / "docs" / "cascade_training.json"
    if report.is_file():
        counts = [s["n_weak"] for s in json.loads(report.read_text())[0]["stages"]]
        # stages beyond the shipped ones: grow like the last observed increments
        step = max(1, (counts[-1] - counts[0]) // max(1, len(counts) - 1))
        while len(counts) < 15:
            counts.append(min(100, counts[-1] + step))
        n_stumps = sum(counts)
        # per stage: setup + feature matrices + sampling, the latter counted 3x because late
        # stages evaluate many more windows per kept negative
        overhead_cpu = c_one + c_feat + 3 * c_sample
        est_cpu = n_stumps * cpu_stump + 15 * overhead_cpu
        print(f"  15-stage estimate: {n_stumps} stumps (shipped person cascade's per-stage counts, "
              f"extended linearly, max 100) x {cpu_stump:.2f} s + 15 x {overhead_cpu:.0f} s "
              f"-> {est_cpu / 60:.1f} min of CPU on one core (plain search: "
              f"{(n_stumps * c_plain + 15 * overhead_cpu) / 60:.0f} min)")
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

    def fit(self, pos: np.ndarray, neg: np.ndarray) -> None:
        # linear SVM by averaged SGD (cv2.ml.SVMSGD; libsvm-style SMO is too slow at 10^4 rows)
        # on standardised HOG features, classes balanced by weighting through repetition
        x = np.concatenate([self.features(pos), self.features(neg)])
        self.mean, self.std = x.mean(0), x.std(0) + 1e-6
        x = (x - self.mean) / self.std
        y = np.r_[np.ones(len(pos)), -np.ones(len(neg))].astype(np.float32)
        reps = max(1, int(round(len(neg) / len(pos))))
        x = np.concatenate([x] + [x[: len(pos)]] * (reps - 1))
        y = np.concatenate([y] + [y[: len(pos)]] * (reps - 1)).reshape(-1, 1)
        svm = cv2.ml.SVMSGD_create()
        svm.setOptimalParameters(cv2.ml.SVMSGD_ASGD, cv2.ml.SVMSGD_SOFT_MARGIN)
        svm.setTermCriteria((cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 10 * len(x), 1e-7))
        svm.train(x.astype(np.float32), cv2.ml.ROW_SAMPLE, y)
        self.svm = svm

    def decision(self, windows: np.ndarray) -> np.ndarray:
        w = self.svm.getWeights().ravel()
        return ((self.features(windows) - self.mean) / self.std) @ w + float(self.svm.getShift())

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
    more, _, _ = sampler.collect(None, 4 * len(pos))
    hard = more[hog.decision(more) > 0][: len(pos)]  # one round of hard-negative mining
    hog.fit(pos, np.concatenate([neg, hard]))
    print(f"HOG+SVM trained on {len(pos)} positives, {len(neg) + len(hard)} "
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


def parts(args) -> None:
    """Head/hand location inside truth person boxes of synthetic scenes (held-back seeds):
    a hit when a located box's centre lies in the truth part box (1 px slack)."""
    from thermscout.cascade import locate_hands, locate_head
    from thermscout.synth import generate

    hits = {"head": [0, 0], "hand": [0, 0]}
    t = 0.0
    n = 0
    for i, name in enumerate(("victim-rubble", "surveillance-still", "patrol-moving")):
        scene = generate(name, seed=9000 + i, frames=args.frames)
        for k, f in enumerate(scene.frames()):
            if k % 10:
                continue
            for p in f.meta["truth"]["people"]:
                if p["box_xywh"][3] < 20:
                    continue
                t0 = time.perf_counter()
                head = locate_head(f, p["box_xywh"])
                hands = locate_hands(f, p["box_xywh"])
                t += time.perf_counter() - t0
                n += 1

                def inside(b, g):
                    cx, cy = b[0] + b[2] / 2, b[1] + b[3] / 2
                    return g[0] - 1 <= cx <= g[0] + g[2] + 1 and g[1] - 1 <= cy <= g[1] + g[3] + 1

                if "head" in p["parts"]:
                    hits["head"][0] += head is not None and inside(head, p["parts"]["head"])
                    hits["head"][1] += 1
                for key in ("hand_left", "hand_right"):
                    if key in p["parts"]:
                        hits["hand"][0] += any(inside(b, p["parts"][key]) for b in hands)
                        hits["hand"][1] += 1
    for key, (h, m) in hits.items():
        print(f"{key}: located {h}/{m} = {h / max(m, 1):.2f}")
    print(f"{1000 * t / max(n, 1):.0f} ms per person box (head + hands), {n} boxes")


def sweep(args) -> None:
    """PersonVerifier's min_hits (windows accepted inside a candidate) against F."""
    from thermscout.cascade.evaluate import match
    from thermscout.detect import Detector
    from thermscout.synth import generate

    ver = PersonVerifier()
    ks = (1, 2, 4, 8, 16, 32)

    def run(name, pairs, detect):
        tally = {k: [0, 0, 0] for k in (0,) + ks}
        for frame, truth in pairs:
            cand = detect(frame)
            img8 = to_gray8(frame)
            hits = np.array([ver.hits(img8, b) for b in cand.boxes_xywh], dtype=int)
            truth = np.asarray(truth, float).reshape(-1, 4)
            for k in tally:
                r = match(truth, cand.boxes_xywh[hits >= k] if k else cand.boxes_xywh, 0.3)
                tally[k] = [a + b for a, b in zip(tally[k], r)]
        print(f"{name}:")
        for k, (tp, fp, fn) in tally.items():
            sens, prec = tp / max(tp + fn, 1), tp / max(tp + fp, 1)
            f = 2 * sens * prec / max(sens + prec, 1e-9)
            print(f"  min_hits {k:2d}{' (off)' if k == 0 else '      '} sens {sens:.3f} "
                  f"prec {prec:.3f} F {f:.3f} (tp {tp} fp {fp} fn {fn})")

    run("hit_uav_test", _hit_uav_frames(args.frames), lambda f: Detector(mode="single").update(f))
    for scen in ("patrol-moving", "warm-room"):
        scene = generate(scen, seed=777, frames=args.synth_frames)
        det = Detector(mode="auto", fps=scene.fps)
        pairs = ((f, [p["box_xywh"] for p in f.meta["truth"]["people"]]) for f in scene.frames())
        run(scen, pairs, det.update)


def scoring(args) -> None:
    """ms per HIT-UAV test image: the heat detector alone (the baseline), with the person scorer
    keeping candidates whole, and with it parting groups at their heat peaks; interleaved runs,
    each setting's best of ``--repeats``."""
    from thermscout.cascade import PersonScorer
    from thermscout.detect import Detector
    from thermscout.io import open_source

    frames = [f for _, f in zip(range(args.frames), open_source(str(HIT_UAV / "test")))]
    settings = {"detector alone": None, "scorer, whole": PersonScorer(split_depth=None),
                "scorer, parting groups": PersonScorer()}
    best = {k: np.inf for k in settings}
    found = {}
    for _ in range(args.repeats):
        for name, scorer in settings.items():
            det = Detector(mode="single", min_score=0.1, box_margin=2, verifier=scorer)
            t0, n = time.perf_counter(), 0
            for f in frames:
                n += len(det.update(f))
            best[name] = min(best[name], (time.perf_counter() - t0) / len(frames))
            found[name] = n
    base = best["detector alone"]
    for name, t in best.items():
        print(f"{name:24s} {1000 * t:6.1f} ms/image  {t / base:4.2f}x the detector alone  "
              f"({found[name]} candidates from score 0.1 in {len(frames)} images)")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    s = sub.add_parser("speed")
    s.add_argument("--stumps", type=int, default=20)
    s.add_argument("--features", type=int, default=6000)
    s.add_argument("--full", action="store_true", help="train all 15 stages (about 10 min)")
    v = sub.add_parser("verify")
    v.add_argument("--frames", type=int, default=150, help="HIT-UAV test frames")
    v.add_argument("--synth-frames", type=int, default=150, help="frames per synthetic scene")
    v.add_argument("--save", action="store_true", help="write benchmarks/cascade_verify.json")
    sw = sub.add_parser("sweep")
    sw.add_argument("--frames", type=int, default=80)
    sw.add_argument("--synth-frames", type=int, default=100)
    pa = sub.add_parser("parts")
    pa.add_argument("--frames", type=int, default=60)
    sc = sub.add_parser("scoring")
    sc.add_argument("--frames", type=int, default=150, help="HIT-UAV test images")
    sc.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    {"speed": speed, "verify": verify, "parts": parts, "sweep": sweep, "scoring": scoring}[args.what](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
