"""Detection metrics against hand-computed answers; MOT and COCO truth; the CLI end to end."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from thermscout.cli import main
from thermscout.errors import ConfigError, SourceError
from thermscout.evaluate.detection import FramePred, evaluate, iou_matrix, load_pred, load_truth

HIT_UAV = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "hit_uav"


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_iou_matrix():
    a = np.array([[0, 0, 10, 10], [100, 100, 5, 5]], float)
    b = np.array([[5, 0, 10, 10]], float)
    assert iou_matrix(a, b)[:, 0] == pytest.approx([50 / 150, 0.0])


def test_counts_rates_and_roc(tmp_path):
    gt = _write(tmp_path / "gt.txt", "1,1,0,0,10,20,1,-1,-1,-1\n2,1,2,0,10,20,1,-1,-1,-1\n2,2,50,50,10,20,1,-1,-1,-1\n")
    pred = _write(tmp_path / "pred.txt", "\n".join([
        "1,-1,0,0,10,20,0.9,-1,-1,-1",   # TP
        "1,-1,80,80,10,20,0.7,-1,-1,-1",  # FP, above the cut
        "2,-1,2,1,10,20,0.8,-1,-1,-1",   # TP
        "2,-1,50,50,10,20,0.3,-1,-1,-1",  # TP, but below the 0.5 cut
        "2,-1,2,0,10,20,0.6,-1,-1,-1",   # duplicate of a matched person: FP
        "3,-1,0,0,5,5,0.2,-1,-1,-1",     # FP on a frame without people
    ]) + "\n")
    r = evaluate(load_truth(gt), load_pred(pred), iou=0.5, score_min=0.5)
    assert (r.tp, r.fp, r.fn) == (2, 2, 1)
    assert r.sensitivity == pytest.approx(2 / 3) and r.precision == pytest.approx(0.5)
    assert r.f_score == pytest.approx(2 * 2 / (2 * 2 + 2 + 1))
    # ROC over the 3 false candidates: scores 0.9 T, 0.8 T, 0.7 F, 0.6 F, 0.3 T, 0.2 F
    assert r.roc_tpr.tolist() == pytest.approx([0, 1 / 3, 2 / 3, 2 / 3, 2 / 3, 1, 1])
    assert r.roc_fpr.tolist() == pytest.approx([0, 0, 0, 1 / 3, 2 / 3, 2 / 3, 1])
    assert r.auc == pytest.approx(2 / 3 * 2 / 3 + 1 / 3 * 1)
    assert r.name == tmp_path.name


def test_ignore_regions_do_not_count(tmp_path):
    gt = _write(tmp_path / "gt.txt", "1,1,0,0,10,20,1,-1,-1,-1\n1,2,40,40,30,30,0,-1,-1,-1\n")
    pred = {1: FramePred(np.array([[45, 45, 10, 10], [200, 200, 5, 5]], float), np.array([0.9, 0.9]))}
    r = evaluate(load_truth(gt), pred, iou=0.5)
    assert (r.tp, r.fp, r.fn) == (0, 1, 1)


def test_min_visibility_reads_mot17s_visibility_column(tmp_path):
    # MOT17 rows: ...,conf,class,visibility; person 2 is a tenth in view
    gt = _write(tmp_path / "gt.txt", "1,1,0,0,10,20,1,1,1.0\n1,2,40,40,30,30,1,1,0.1\n")
    pred = {1: FramePred(np.array([[0, 0, 10, 20], [45, 45, 10, 10]], float), np.array([0.9, 0.9]))}
    r = evaluate(load_truth(gt), pred, iou=0.5)
    assert (r.tp, r.fp, r.fn) == (1, 1, 1)
    r = evaluate(load_truth(gt, min_visibility=0.25), pred, iou=0.5)
    assert (r.tp, r.fp, r.fn) == (1, 0, 0)  # the box inside the ignored person is not counted
    assert (evaluate(load_truth(gt, min_visibility=0.05), pred).fn) == 1


def test_min_visibility_reads_the_synthetic_truth_beside_gt(tmp_path, capsys):
    out = tmp_path / "scene"
    assert main(["synth", "patrol-moving", "--seed", "0", "--frames", "40", "--size", "160x128",
                 "--out", str(out)]) == 0
    truth = json.loads((out / "truth.json").read_text())
    people = [(fr["index"] + 1, p) for fr in truth["frames"] for p in fr["people"]]
    low = [p["visible"] < 0.85 for _, p in people]
    assert 0 < sum(low) < len(low)  # (the scene has people partly out of view)
    pred = _write(tmp_path / "pred.txt", "".join(
        f"{f},-1,{p['box_xywh'][0]},{p['box_xywh'][1]},{p['box_xywh'][2]},{p['box_xywh'][3]},0.9,-1,-1,-1\n"
        for f, p in people if p["visible"] >= 0.85))
    capsys.readouterr()
    for v, fn in ((0.0, sum(low)), (0.85, 0)):
        assert main(["evaluate", "detection", "--truth", str(out / "gt.txt"), "--pred", str(pred),
                     "--min-visibility", str(v), "--json"]) == 0
        row = json.loads(capsys.readouterr().out)[0]
        assert (row["tp"], row["fp"], row["fn"]) == (len(low) - sum(low), 0, fn)
    # without a visibility column or a truth.json beside it: a clear error
    alone = _write(tmp_path / "gt.txt", (out / "gt.txt").read_text())
    with pytest.raises(ConfigError, match="no visibility"):
        load_truth(alone, min_visibility=0.5)
    assert main(["evaluate", "detection", "--truth", str(alone), "--pred", str(pred), "--min-visibility", "0.5"]) == 2
    assert "no visibility" in capsys.readouterr().err
    with pytest.raises(ConfigError, match="in \\[0, 1\\]"):
        load_truth(alone, min_visibility=1.5)


def test_coco_truth_by_file_name(tmp_path):
    doc = {
        "images": [{"id": 7, "filename": "a.jpg"}, {"id": 8, "filename": "b.jpg"}],
        "annotation": [
            {"id": 1, "image_id": 7, "category_id": 0, "bbox": [10, 10, 8, 16]},
            {"id": 2, "image_id": 7, "category_id": 1, "bbox": [50, 50, 40, 20]},
            {"id": 3, "image_id": 8, "category_id": 4, "bbox": [0, 0, 30, 30]},
        ],
        "categories": [{"id": 0, "name": "Person"}, {"id": 1, "name": "Car"}, {"id": 4, "name": "DontCare"}],
    }
    gt = _write(tmp_path / "test.json", json.dumps(doc))
    truth = load_truth(gt)
    assert truth.keyed_by == "file" and len(truth.frames["a.jpg"].boxes_xywh) == 1
    pred = _write(tmp_path / "det.json", json.dumps({"frames": [
        {"frame": 1, "file": "b.jpg", "detections": [{"box_xywh": [2, 2, 8, 8], "score": 0.9}]},
        {"frame": 2, "file": "a.jpg", "detections": [{"box_xywh": [10, 11, 8, 16], "score": 0.8},
                                                     {"box_xywh": [50, 50, 40, 20], "score": 0.7}]},
    ]}))
    r = evaluate(truth, load_pred(pred))
    assert (r.tp, r.fp, r.fn) == (1, 1, 0)  # the car is a false positive; DontCare is ignored
    mot = _write(tmp_path / "pred.txt", "2,-1,10,11,8,16,0.8,-1,-1,-1\n")
    assert evaluate(truth, load_pred(mot, frame_files=["b.jpg", "a.jpg"])).tp == 1
    with pytest.raises(ConfigError, match="no prediction frame matches a truth file name"):
        evaluate(truth, load_pred(mot))
    assert len(load_truth(gt, category="car").frames["a.jpg"].boxes_xywh) == 1
    with pytest.raises(ConfigError, match="needs MOT truth"):
        load_truth(gt, min_visibility=0.5)


@pytest.mark.parametrize(
    ("text", "match"),
    [("1,2,3\n", "at least 6 fields"), ("a,b,c,d,e,f\n", "not a MOT row")],
)
def test_bad_mot_files(tmp_path, text, match):
    with pytest.raises(SourceError, match=match):
        load_truth(_write(tmp_path / "gt.txt", text))


def test_bad_coco_and_missing_files(tmp_path):
    with pytest.raises(SourceError, match="no such truth file"):
        load_truth(tmp_path / "none.txt")
    with pytest.raises(SourceError, match="needs an 'images' list"):
        load_truth(_write(tmp_path / "x.json", "{}"))
    with pytest.raises(ConfigError, match="no category named person"):
        load_truth(_write(tmp_path / "y.json", json.dumps({"images": [], "annotations": [], "categories": []})))
    with pytest.raises(SourceError, match="not a thermscout detect JSON"):
        load_pred(_write(tmp_path / "p.json", "{}"))


def _walking_person(n: int = 10):
    """Kelvin frames of a warm ellipse walking 2 px/frame over a room at 20 °C, and its boxes."""
    rng = np.random.default_rng(0)
    yy, xx = np.mgrid[0:128, 0:160]
    frames, boxes = [], []
    for t in range(n):
        f = (293.0 + rng.normal(0, 0.05, (128, 160))).astype(np.float32)
        body = ((xx - 40 - 2 * t) / 6.0) ** 2 + ((yy - 64) / 20.0) ** 2 < 1.0
        f[body] = 305.0
        ys, xs = np.nonzero(body)
        frames.append(f)
        boxes.append((xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1))
    return frames, boxes


def test_detect_and_evaluate_cli(tmp_path, capsys):
    from thermscout.io import write_frames
    from thermscout.radiometry import kelvin_to_centikelvin

    frames, boxes = _walking_person()
    src = tmp_path / "seq"
    write_frames(src, [kelvin_to_centikelvin(f) for f in frames], fps=30.0, units="centikelvin")
    gt = _write(tmp_path / "gt.txt", "".join(
        f"{i + 1},1,{x},{y},{w},{h},1,-1,-1,-1\n" for i, (x, y, w, h) in enumerate(boxes)))
    pred, js, roc = tmp_path / "pred.txt", tmp_path / "det.json", tmp_path / "roc.png"
    assert main(["detect", str(src), "--mot", str(pred), "--json", str(js), "--mode", "still"]) == 0
    rows = [line.split(",") for line in pred.read_text().splitlines()]
    assert rows and all(len(r) == 10 and r[1] == "-1" for r in rows)
    assert json.loads(js.read_text())["frames"][0]["file"] == "000001.png"
    capsys.readouterr()
    assert main(["evaluate", "detection", "--truth", str(gt), "--pred", str(pred), "--roc", str(roc)]) == 0
    out = capsys.readouterr().out
    # the first two frames are unconfirmed (score under 0.5): 8 of the 10 frames
    assert out.split("True positives")[1].split("\n")[0].split() == ["8"]
    assert roc.stat().st_size > 1000
    assert main(["detect", str(src), "--mot", str(pred), "--mode", "still", "--confirm-frames", "1"]) == 0
    capsys.readouterr()
    assert main(["evaluate", "detection", "--truth", str(gt), "--pred", str(pred)]) == 0
    assert capsys.readouterr().out.split("True positives")[1].split("\n")[0].split() == ["10"]
    # a single image cannot show motion
    one = tmp_path / "one"
    write_frames(one, [kelvin_to_centikelvin(frames[0])], fps=30.0, units="centikelvin")
    assert main(["detect", str(one / "000001.png"), "--units", "centikelvin", "--mot", str(pred), "--mode", "moving"]) == 2
    assert "a single frame shows no motion" in capsys.readouterr().err
    assert main(["evaluate", "detection", "--truth", str(gt), str(gt), "--pred", str(pred)]) == 2


def test_detect_skips_bad_frames_and_keeps_source_numbers(tmp_path, capsys):
    from thermscout.io import write_frames
    from thermscout.radiometry import kelvin_to_centikelvin

    frames, boxes = _walking_person()
    src = tmp_path / "seq"
    write_frames(src, [kelvin_to_centikelvin(f) for f in frames], fps=30.0, units="centikelvin")
    (src / "000004.png").write_bytes(b"not a png")  # a corrupt frame
    arr = np.stack(frames).astype(np.float32)
    arr[6, 5, 5] = np.nan  # a frame with a dead pixel exported as NaN
    np.save(tmp_path / "seq.npy", arr)
    for source, bad in ((src, 4), (tmp_path / "seq.npy", 7)):
        pred = tmp_path / "pred.txt"
        assert main(["detect", str(source), "--confirm-frames", "1", "--units", "kelvin" if source.suffix else "auto",
                     "--mot", str(pred), "--mode", "still"]) == 0
        assert "1 skipped" in capsys.readouterr().out
        rows = [r.split(",") for r in pred.read_text().splitlines()]
        seen = {int(r[0]) for r in rows if float(r[6]) >= 0.5}
        assert bad not in seen and seen == set(range(1, len(frames) + 1)) - {bad}
        for r in rows:  # numbered in source order: each box on its own frame's person
            if float(r[6]) >= 0.5:
                x, y, w, h = boxes[int(r[0]) - 1]
                assert abs(float(r[2]) - x) <= 3 and abs(float(r[3]) - y) <= 3
    # every frame unusable: an error, not an empty result
    np.save(tmp_path / "all_nan.npy", np.full((3, 24, 32), np.nan, np.float32))
    assert main(["detect", str(tmp_path / "all_nan.npy"), "--units", "kelvin", "--mot", str(pred)]) == 2


def test_raw_counts_without_constants_are_one_clear_error(tmp_path, capsys):
    counts = np.full((4, 32, 40), 8000, np.uint16)  # 14-bit sensor counts, no Planck constants
    np.save(tmp_path / "raw.npy", counts)
    for cmd in (["detect", str(tmp_path / "raw.npy"), "--mot", str(tmp_path / "p.txt")],
                ["scan", str(tmp_path / "raw.npy"), "--out", str(tmp_path / "out")]):
        assert main(cmd) == 2
        err = capsys.readouterr().err
        assert "without Planck constants" in err and "skipped frame" not in err
    assert not (tmp_path / "p.txt").exists()


def test_raw_counts_read_with_the_cameras_planck_constants(tmp_path, capsys):
    from thermscout.radiometry.convert import kelvin_to_counts
    from thermscout.types import PlanckCalib

    frames, boxes = _walking_person()
    calib = PlanckCalib(r1=17_000.0, r2=0.05, b=1_430.0, f=1.0, o=-6_000.0)  # not the default constants
    counts = np.round(kelvin_to_counts(np.stack(frames), calib)).astype(np.uint16)
    np.save(tmp_path / "raw.npy", counts)
    planck = "17000,0.05,1430,1,-6000"
    assert main(["info", str(tmp_path / "raw.npy"), "--json", "--planck", planck]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["units"] == "counts"
    assert facts["max_c"] == pytest.approx(305.0 - 273.15, abs=0.1)
    pred = tmp_path / "p.txt"
    assert main(["detect", str(tmp_path / "raw.npy"), "--planck", planck, "--mot", str(pred), "--mode", "still",
                 "--confirm-frames", "1"]) == 0
    rows = [r.split(",") for r in pred.read_text().splitlines() if float(r.split(",")[6]) >= 0.5]
    assert {int(r[0]) for r in rows} == set(range(1, len(frames) + 1))
    for r in rows:
        x, y, w, h = boxes[int(r[0]) - 1]
        assert abs(float(r[2]) - x) <= 3 and abs(float(r[3]) - y) <= 3
    assert main(["detect", str(tmp_path / "raw.npy"), "--planck", "1,2,3", "--mot", str(pred)]) == 2
    assert "five numbers" in capsys.readouterr().err


def test_hit_uav_truth_loads():
    path = HIT_UAV / "annotations" / "test.json"
    if not path.exists():
        pytest.skip(f"HIT-UAV not present at {HIT_UAV}")
    truth = load_truth(path)
    assert len(truth.frames) == 579
    assert sum(len(f.boxes_xywh) for f in truth.frames.values()) == 2611  # persons only


def test_cascade_score_and_box_margin_raise_f_on_hit_uav_images(tmp_path, capsys):
    """The person cascade's share of accepted windows separates HIT-UAV's people from the warm
    patches of their size (cars, roofs) better than heat and size: F rises on test images; and
    so does F at IoU 0.5 with boxes grown to the annotators' convention (``--box-margin``)."""
    split = HIT_UAV / "test"
    if not split.is_dir():
        pytest.skip(f"HIT-UAV not present at {HIT_UAV}")
    truth = json.loads((HIT_UAV / "annotations" / "test.json").read_text())
    images = sorted(truth["images"], key=lambda im: im["filename"])[::12][:40]
    keep = {im["id"] for im in images}
    sub = dict(truth, images=images, annotation=[a for a in truth["annotation"] if a["image_id"] in keep])
    (tmp_path / "imgs").mkdir()
    for im in images:
        (tmp_path / "imgs" / im["filename"]).symlink_to(split / im["filename"])
    gt = _write(tmp_path / "gt.json", json.dumps(sub))
    f = {}
    for tag, flags in (("plain", []), ("cascade", ["--cascade-score"]),
                       ("margin", ["--cascade-score", "--box-margin", "2"])):
        js = tmp_path / f"{tag}.json"
        assert main(["detect", str(tmp_path / "imgs"), "--mode", "single", "--json", str(js), *flags]) == 0
        capsys.readouterr()
        for iou in ("0.3", "0.5"):
            assert main(["evaluate", "detection", "--truth", str(gt), "--pred", str(js), "--iou", iou]) == 0
            f[tag, iou] = float(capsys.readouterr().out.split("F-score")[1].split()[-1])
    assert f["cascade", "0.3"] > f["plain", "0.3"] + 0.1, f
    # HIT-UAV's hand-drawn boxes enclose the person's rim: the blob's box grown by 2 px matches
    # them far better at IoU 0.5, and no worse at 0.3.
    assert f["margin", "0.5"] > f["cascade", "0.5"] + 0.05, f
    assert f["margin", "0.3"] >= f["cascade", "0.3"] - 0.01, f


def test_from_above_keeps_compact_specks_as_people(tmp_path):
    # Seen from above (a drone), a person is a compact blob: with --from-above the stream keeps
    # one that the side-view rule caps under 0.5.
    rng = np.random.default_rng(8)
    img = np.full((256, 320), 285.0, np.float32)
    img[120:128, 150:159] = 297.0
    img[120:124, 150:154] = 285.0  # a corner cut off: no filled rectangle
    frames = np.stack([img + rng.normal(0, 0.05, img.shape).astype(np.float32) for _ in range(6)])
    np.save(tmp_path / "k.npy", frames)
    found = {}
    for flag in ([], ["--from-above"]):
        pred = tmp_path / f"p{len(flag)}.txt"
        assert main(["detect", str(tmp_path / "k.npy"), "--units", "kelvin", "--mode", "still", "--mot", str(pred), *flag]) == 0
        found[bool(flag)] = sum(float(r.split(",")[6]) >= 0.5 for r in pred.read_text().splitlines())
    assert found == {False: 0, True: 4}  # (the first two frames unconfirmed)


def test_split_depth_needs_the_cascade_scorer(tmp_path, capsys):
    np.save(tmp_path / "k.npy", np.full((2, 64, 80), 290.0, np.float32))
    pred = tmp_path / "p.txt"
    assert main(["detect", str(tmp_path / "k.npy"), "--units", "kelvin", "--mot", str(pred), "--split-depth", "5"]) == 2
    assert "--split-depth needs --cascade-score" in capsys.readouterr().err
    assert main(["detect", str(tmp_path / "k.npy"), "--units", "kelvin", "--mode", "single", "--mot", str(pred),
                 "--cascade-score", "--split-depth", "-1"]) == 2
    assert "split_depth must be > 0" in capsys.readouterr().err
