"""ScanPipeline on synthetic scenes: alarms, ids, store, files, render, errors."""

from __future__ import annotations

import json
import sqlite3

import cv2
import numpy as np
import pytest

from thermscout.boxes import iou
from thermscout.errors import ConfigError, FrameError
from thermscout.scan import ScanConfig, ScanPipeline
from thermscout.store import ALARM_KEYS
from thermscout.synth import decode_rle, generate
from thermscout.types import Detections, Frame, Units

# -- matching detections to the synthetic truth ------------------------------------------------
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


VICTIM_KEYS = {"id", "verdict", "bpm", "breaths_per_min", "confidence", "first_seen_s", "last_seen_s",
               "box", "peak_skin_c"}


@pytest.fixture(scope="module")
def short_frames():
    scene = generate("victim-rubble", seed=1, frames=75)
    return list(scene.frames()), scene.fps


def test_alarm_is_committed_before_anyone_is_told(rubble_run):
    assert rubble_run.committed_when_told and all(rubble_run.committed_when_told)


def test_person_alarm_follows_three_close_detections(rubble_run):
    alarms = rubble_run.pipeline.store.alarms(rubble_run.pipeline.session_id)
    person = [a for a in alarms if a["kind"] == "person"]
    assert person
    by_index = {r.frame.index: r for r in rubble_run.results}
    for a in person:
        assert tuple(a) == ALARM_KEYS
        # k = 3 of n = 5: at least three of the last five frames up to the alarm had a detection there
        hits = 0
        for i in range(a["frame"] - 4, a["frame"] + 1):
            r = by_index.get(i)
            if r is None:
                continue
            if any(coverage(a["box"], b) > 0.3 for b in r.detections.boxes_xywh):
                hits += 1
        assert hits >= 3
        # a warm body: hotter than the air, not hotter than skin gets
        ambient_c = rubble_run.truth["ambient_k"] - 273.15
        assert a["temp_max_c"] is not None and ambient_c + 1.0 < a["temp_max_c"] < 42.0


def test_living_victim_keeps_one_id(rubble_run):
    labels = victim_labels(rubble_run.results)
    living = [vid for vid, c in labels.items() if majority(c) == "person:1"]
    assert len(living) == 1, labels


def test_no_alarm_and_no_victim_for_the_pipe(rubble_run):
    labels = victim_labels(rubble_run.results)
    assert all(majority(c) != "pipe" for c in labels.values()), labels
    truth0 = rubble_run.results[0].frame.meta["truth"]
    for a in rubble_run.pipeline.store.alarms():
        assert label(a["box"], truth0) != "pipe"


def test_victims_json_file_matches_the_api_and_the_issue(rubble_run):
    p = rubble_run.pipeline
    on_disk = json.loads((rubble_run.out / "victims.json").read_text())
    assert on_disk == json.loads(json.dumps(p.victims_json()))
    assert on_disk["victims"], "no victim found"
    for v in on_disk["victims"]:
        assert VICTIM_KEYS <= set(v)
        assert v["verdict"] in ("alive", "no-vital-signs", "undetermined")
        assert len(v["box"]) == 4 and v["first_seen_s"] <= v["last_seen_s"]
        fps = rubble_run.pipeline.fps
        assert v["first_seen_s"] == pytest.approx(v["first_frame"] / fps, abs=1e-3)
        assert v["last_seen_s"] == pytest.approx(v["last_frame"] / fps, abs=1e-3)
    assert on_disk["frames"] == len(rubble_run.results)


def test_database_holds_session_victims_series(rubble_run):
    p = rubble_run.pipeline
    db = sqlite3.connect(rubble_run.out / "events.sqlite")
    assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    status, frames = db.execute("SELECT status, frames FROM sessions WHERE id = ?", (p.session_id,)).fetchone()
    assert status == "complete" and frames == len(rubble_run.results)
    n_victims = db.execute("SELECT COUNT(*) FROM victims WHERE session_id = ?", (p.session_id,)).fetchone()[0]
    assert n_victims == len(p.victims_json()["victims"])
    n_meas = db.execute("SELECT COUNT(*) FROM measurements").fetchone()[0]
    assert n_meas >= 20  # ~1 estimate per second per victim over 30 s
    counts = db.execute("SELECT SUM(frames) FROM counts WHERE session_id = ?", (p.session_id,)).fetchone()[0]
    assert counts == len(rubble_run.results)
    db.close()


def test_report_is_self_contained(rubble_run):
    text = (rubble_run.out / "report.html").read_text()
    assert "data:image/png;base64," in text
    assert "src='http" not in text and 'src="http' not in text
    for heading in ("Summary", "Victims", "Heart-rate trends", "Detections over time", "Alarms"):
        assert f"<h2>{heading}</h2>" in text
    for v in rubble_run.pipeline.victims_json()["victims"]:
        assert f"<td>{v['id']}</td>" in text


def test_alarm_clip_and_snapshot_are_written(rubble_run):
    p = rubble_run.pipeline
    cfg = p.config
    total = len(rubble_run.results)
    by_clip: dict[str, list[int]] = {}
    for a in p.store.alarms(p.session_id):
        assert (rubble_run.out / a["snapshot"]).is_file()
        by_clip.setdefault(a["clip"], []).append(a["frame"])
    assert by_clip
    for clip, alarm_frames in by_clip.items():
        assert (rubble_run.out / clip).is_file(), clip
        cap = cv2.VideoCapture(str(rubble_run.out / clip))
        n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
        cap.release()
        # pre-buffer before the first alarm of the clip, post-buffer after its last one
        first, last = min(alarm_frames), max(alarm_frames)
        pre = min(first, round(cfg.clip_pre_s * p.fps))
        end = min(total, last + round(cfg.clip_post_s * p.fps))
        assert n == pre + end - first
    assert not list((rubble_run.out / "clips").glob("*.part.avi"))


def test_render_draws_victims_in_their_verdict_colour(rubble_run):
    from thermscout.scan.pipeline import VERDICT_BGR

    p = rubble_run.pipeline
    r = next(r for r in reversed(rubble_run.results) if any(v.visible for v in r.victims))
    img = p.render(r)
    h, w = r.frame.shape
    assert img.dtype == np.uint8 and img.shape[0] == h and img.shape[1] > w
    v = next(v for v in r.victims if v.visible)
    x, y, bw, bh = (int(round(b)) for b in v.box_xywh)
    edge = img[min(y + bh, h - 1), x + bw // 2]
    assert tuple(int(c) for c in edge) == VERDICT_BGR[v.verdict]
    # the same result rendered again (the clip writer and a shell both do) is drawn once, and
    # each caller gets its own array
    drawn = []
    draw = p._draw
    p._draw = lambda res, palette: drawn.append(palette) or draw(res, palette)
    try:
        again = p.render(r)
        img[:] = 0
        third = p.render(r)
        other = p.render(r, palette="white-hot")
    finally:
        del p._draw
    assert drawn == ["white-hot"]
    assert again is not third and np.array_equal(again, third) and again.any()
    assert not np.array_equal(other, again)


def test_rerun_on_same_out_starts_a_new_session(short_frames, tmp_path):
    frames, fps = short_frames
    for _ in range(2):
        with ScanPipeline(tmp_path, fps=fps, config={"clips": False, "report": False}) as p:
            for f in frames:
                p.process(f)
    with ScanPipeline(tmp_path, fps=fps, config={"clips": False, "report": False}) as p3:
        assert p3.session_id == 3
        sessions = p3.store.sessions()
        assert [s["status"] for s in sessions] == ["complete", "complete", "running"]
        per = [len(p3.store.alarms(s["id"])) for s in sessions[:2]]
        assert per[0] == per[1] >= 1  # same frames, same alarms, first session intact


def test_two_scans_never_write_one_folder(short_frames, tmp_path):
    frames, fps = short_frames
    with ScanPipeline(tmp_path, fps=fps, config={"clips": False, "report": False}) as p:
        with pytest.raises(ConfigError, match="another scan is writing"):
            ScanPipeline(tmp_path, fps=fps)
        p.process(frames[0])
    # closed: the folder is free again, and nothing was left running
    with ScanPipeline(tmp_path, fps=fps, config={"clips": False, "report": False}) as p2:
        assert [s["status"] for s in p2.store.sessions()] == ["complete", "running"]


def test_bad_frame_raises_and_the_scan_goes_on(short_frames, tmp_path):
    frames, fps = short_frames
    with ScanPipeline(tmp_path, fps=fps, config={"clips": False}) as p:
        for f in frames[:10]:
            p.process(f)
        odd = Frame(np.full((100, 120), 295.0, np.float32), frames[10].t_s, Units.KELVIN, 10)
        with pytest.raises(FrameError):
            p.process(odd)
        p.note_skipped()
        for f in frames[11:]:
            p.process(f)
        s = p.close()
    assert s.frames == len(frames) - 1 and s.skipped_frames == 1


def test_close_is_idempotent_and_final(short_frames, tmp_path):
    frames, fps = short_frames
    p = ScanPipeline(tmp_path, fps=fps, config={"clips": False})
    for f in frames[:5]:
        p.process(f)
    s1 = p.close()
    assert p.close() is s1
    with pytest.raises(ConfigError, match="closed"):
        p.process(frames[5])
    assert (tmp_path / "report.html").is_file() and (tmp_path / "victims.json").is_file()
    assert p.store.alarms() is not None  # still readable after close
    p.store.close()


def test_agc_frames_scan_without_temperatures(short_frames, tmp_path):
    frames, fps = short_frames
    scene = generate("victim-rubble", seed=1, frames=20, units="agc")
    with ScanPipeline(tmp_path, fps=fps, config={"clips": False, "report": False}) as p:
        for f in scene.frames():
            assert f.units is Units.AGC
            p.process(f)
        alarms = p.store.alarms()
    assert alarms and all(a["temp_max_c"] is None for a in alarms)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"config": {"alarm_k": 6, "alarm_n": 5}}, "k <= n"),
        ({"config": {"no_such": 1}}, "unknown scan options"),
        ({"config": {"palette": "sepia"}}, "palette"),
        ({"config": {"max_age_s": 0}}, "max_age_s"),
        ({"fps": 0}, "fps"),
        ({"mode": "sideways"}, "mode"),
        ({"config": {"clip_pre_s": -1.0}}, "pre_s"),
        ({"config": {"detect_max_width": 10}}, "detect_max_width"),
    ],
)
def test_bad_options(tmp_path, kw, match):
    args = {"fps": 30.0, **kw}
    with pytest.raises(ConfigError, match=match):
        ScanPipeline(tmp_path, **args)
    assert not (tmp_path / "events.sqlite").exists()  # refused before any session was recorded


def test_config_from_dataclass_round_trips():
    cfg = ScanConfig(alarm_k=2, alarm_n=4)
    assert ScanConfig.from_any(cfg) is cfg
    assert ScanConfig.from_any({"alarm_k": 2, "alarm_n": 4}) == cfg


# -- the correctness bar (README): victim-rubble, seed 0, the whole 30 s preset ---------------------


def test_living_victim_is_alive_with_heart_rate_within_3_bpm(rubble_run):
    labels = victim_labels(rubble_run.results)
    living = [vid for vid, c in labels.items() if majority(c) == "person:1"]
    assert len(living) == 1, labels
    v = next(v for v in rubble_run.pipeline.victims_json()["victims"] if v["id"] == living[0])
    assert v["verdict"] == "alive", v
    # the reported rate summarises the last estimates, each over the ~20 s window before it
    hr = rubble_run.truth["people"]["1"]["heart_rate_bpm"]
    last = v["last_frame"]
    window = int(round(rubble_run.pipeline.config.vitals_window_s * rubble_run.pipeline.fps))
    truth_bpm = float(np.mean(hr[max(0, last - window):last + 1]))
    assert v["bpm"] is not None and abs(v["bpm"] - truth_bpm) <= 3.0, (v["bpm"], truth_bpm)


def test_dead_body_and_pipe_are_never_alive(rubble_run):
    labels = victim_labels(rubble_run.results)
    not_alive = {vid for vid, c in labels.items() if majority(c) in ("person:2", "pipe", "background")}
    for r in rubble_run.results:
        for v in r.victims:
            if v.id in not_alive:
                assert v.verdict != "alive", (r.frame.index, v)
    for ev in rubble_run.events:
        if ev["type"] == "verdict" and ev["victim"]["id"] in not_alive:
            assert ev["victim"]["verdict"] != "alive", ev


def test_blobs_hotter_than_a_body_are_not_people(tmp_path):
    temp = np.full((120, 160), 293.0, np.float32)
    temp[10:110, 120:130] = 318.0  # a 45 C pipe
    temp[40:100, 30:60] = 303.0  # a clothed body at 30 C
    temp[40:50, 40:50] = 307.0  # its face
    frame = Frame(temp, 0.0, Units.KELVIN, 0)
    dets = Detections.from_lists([[120, 10, 10, 100], [30, 40, 30, 60]], [1.0, 1.0],
                                 masks=(np.ones((100, 10), bool), np.ones((60, 30), bool)))
    with ScanPipeline(tmp_path, fps=30.0, config={"report": False}) as p:
        kept = p._plausible(frame, dets)
        assert kept.boxes_xywh.tolist() == [[30, 40, 30, 60]]
    with ScanPipeline(tmp_path, fps=30.0, config={"report": False, "max_body_median_c": None}) as p:
        assert len(p._plausible(frame, dets)) == 2


def test_no_alarm_for_the_pipe_beside_a_person(tmp_path):
    scene = generate("vitals-closeup", seed=0, frames=20)
    with ScanPipeline(tmp_path, fps=scene.fps, config={"clips": False, "report": False}) as p:
        results = [p.process(f) for f in scene.frames()]
        alarms = p.store.alarms()
    truth0 = results[0].frame.meta["truth"]
    assert alarms and all(label(a["box"], truth0) == "person:1" for a in alarms)


def test_large_frames_are_searched_reduced_and_answered_at_full_size(tmp_path):
    """640x512 frames: people found on the 320x256 reduction, boxes and masks at 640x512, the
    same people as at full size."""
    frames = list(generate("victim-rubble", seed=0, size=(640, 512), frames=40, fps=30.0).frames())
    runs = {}
    for name, limit in (("reduced", 400), ("full", None)):
        p = ScanPipeline(tmp_path / name, fps=30.0, config={"clips": False, "detect_max_width": limit})
        runs[name] = [p.process(f).detections for f in frames]
        p.close()
    assert runs["reduced"][-1].boxes_xywh.max() > 320  # full-size coordinates
    matched = 0
    for red, full in zip(runs["reduced"], runs["full"]):
        for b, m in zip(red.boxes_xywh, red.masks):
            assert m.shape == (int(round(b[3])), int(round(b[2])))
            assert b[0] + b[2] <= 640 and b[1] + b[3] <= 512
        for b in full.boxes_xywh:
            ious = [iou(b, r) for r in red.boxes_xywh]
            matched += bool(ious) and max(ious) >= 0.8
    assert matched >= 0.9 * sum(len(f) for f in runs["full"])



def test_scale_prior_holds_on_reduced_frames(tmp_path):
    """A camera pose (scale prior) gives the same verdicts when 640x512 frames are searched at
    half size: the reduced image is seen through a lens of half the focal length."""
    from thermscout.detect import GroundView

    rng = np.random.default_rng(4)
    img = 90 + cv2.GaussianBlur(rng.normal(0, 1, (512, 640)).astype(np.float32), (0, 0), 3) * 20
    yy, xx = np.mgrid[0:512, 0:640]
    img[((xx - 200) / 3.5) ** 2 + ((yy - 256) / 5.5) ** 2 < 1] = 200  # person-sized
    img[((xx - 420) / 9.0) ** 2 + ((yy - 250) / 18.0) ** 2 < 1] = 200  # car-sized, 100 m below
    frame = Frame(np.clip(img, 0, 255).astype(np.uint8), 0.0, Units.AGC)
    view = GroundView(100.0, 90.0, 1471.0)
    for limit in (None, 400):
        p = ScanPipeline(tmp_path / str(limit), fps=30.0, mode="still", config={
            "clips": False, "detect_max_width": limit,
            "detector": {"ground": view, "min_area_frac": 1 / 20000, "min_score": 0.0}})
        d = p.process(frame).detections
        p.close()
        near = {name: max((s for b, s in zip(d.boxes_xywh, d.scores) if abs(b[0] + b[2] / 2 - cx) < 8), default=0.0)
                for name, cx in (("person", 200), ("car", 420))}
        assert near["person"] >= 0.5 and 0.0 < near["car"] <= 0.3, (limit, near)


def test_frames_a_camera_repeats_raise_no_alarm(tmp_path):
    """A person seen once and then frozen on screen (the camera's shutter closed for a flat-field
    correction) is not three close detections: the alarm waits for new images."""
    frames = list(generate("vitals-closeup", seed=0, frames=6).frames())
    seq = [frames[0]] * 5 + frames[1:4]
    with ScanPipeline(tmp_path, fps=30.0, config={"clips": False, "report": False}) as p:
        counts = []
        for f in seq:
            p.process(f)
            counts.append(len(p.store.alarms()))
    assert counts[:5] == [0] * 5  # one image, shown five times
    assert counts[-1] >= 1 and counts.index(counts[-1]) >= 6  # two new images later
