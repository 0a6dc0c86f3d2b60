"""``thermscout scan`` as a user runs it: demo, kill -9, signals, corrupt / short / stalled sources."""

from __future__ import annotations

import json
import re
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import cv2
import pytest

from thermscout.cli import main
from thermscout.cli.scan import scan_frames
from thermscout.scan import ScanPipeline
from thermscout.synth import generate, write_scene

THERMSCOUT = [sys.executable, "-m", "thermscout.cli"]
ALARM_RE = re.compile(r"ALARM (\d+) ")


def start_scan(*args: str) -> subprocess.Popen:
    return subprocess.Popen([*THERMSCOUT, "scan", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def read_until_alarm(proc: subprocess.Popen, n: int = 1, timeout_s: float = 120.0) -> tuple[list[int], list[str]]:
    """Read the scan's stderr until ``n`` alarms were reported (each is flushed after its commit)."""
    ids, lines = [], []
    deadline = time.monotonic() + timeout_s
    while len(ids) < n and time.monotonic() < deadline:
        line = proc.stderr.readline()
        if not line:
            break
        lines.append(line)
        m = ALARM_RE.search(line)
        if m:
            ids.append(int(m.group(1)))
    return ids, lines


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    """A 45-frame victim-rubble recording as 16-bit centikelvin PNGs with its sidecar."""
    out = tmp_path_factory.mktemp("rec") / "rubble"
    write_scene(generate("victim-rubble", seed=2, frames=45), out)
    return out


def test_demo_writes_everything(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([*THERMSCOUT, "scan", "--demo", "--frames", "40", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "verdict" in r.stdout and "session 1 complete: 40 frames" in r.stdout
    assert ALARM_RE.search(r.stderr)
    for name in ("events.sqlite", "report.html", "victims.json"):
        assert (out / name).is_file()
    vj = json.loads((out / "victims.json").read_text())
    assert vj["frames"] == 40 and vj["victims"]


def test_kill_9_keeps_every_reported_alarm(tmp_path):
    out = tmp_path / "out"
    proc = start_scan("--demo", "--out", str(out))
    with proc:
        ids, _ = read_until_alarm(proc, 1)
        assert ids, "the scan reported no alarm"
        time.sleep(1.0)  # let it run on: the kill lands mid-scan, between or inside writes
        assert proc.poll() is None, "the scan ended before it could be killed"
        proc.send_signal(signal.SIGKILL)
        rest = proc.stderr.read()
        ids += [int(m.group(1)) for m in ALARM_RE.finditer(rest)]
        proc.wait()
    assert proc.returncode == -signal.SIGKILL
    db = sqlite3.connect(out / "events.sqlite")
    assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    stored = {row[0] for row in db.execute("SELECT id FROM alarms")}
    status = db.execute("SELECT status FROM sessions").fetchone()[0]
    db.close()
    assert set(ids) <= stored
    assert status == "running"  # killed: never closed, yet readable
    # a new scan on the same OUT closes the killed session as interrupted and starts session 2
    r = subprocess.run([*THERMSCOUT, "scan", "--demo", "--frames", "10", "--no-clips", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "marked interrupted" in r.stderr
    db = sqlite3.connect(out / "events.sqlite")
    rows = db.execute("SELECT status, ended_at FROM sessions ORDER BY id").fetchall()
    assert [s for s, _ in rows] == ["interrupted", "complete"]
    assert rows[0][1] is not None  # ended at its last alarm
    assert stored <= {row[0] for row in db.execute("SELECT id FROM alarms")}
    db.close()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_signal_finishes_cleanly_with_report(tmp_path, sig):
    out = tmp_path / "out"
    proc = start_scan("--demo", "--out", str(out))
    with proc:
        ids, _ = read_until_alarm(proc, 1)
        assert ids and proc.poll() is None
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 0, stderr
    assert "finishing and writing the report" in stderr
    assert "interrupted" in stdout
    assert (out / "report.html").is_file()
    vj = json.loads((out / "victims.json").read_text())
    assert 0 < vj["frames"] < 900
    db = sqlite3.connect(out / "events.sqlite")
    assert db.execute("SELECT status FROM sessions").fetchone()[0] == "interrupted"
    db.close()


def test_corrupt_frame_is_logged_and_skipped(recording, tmp_path):
    bad = tmp_path / "bad"
    bad.mkdir()
    for p in recording.iterdir():
        (bad / p.name).write_bytes(p.read_bytes())
    (bad / "000020.png").write_bytes(b"\x89PNG\r\n\x1a\n this frame was cut short")
    out = tmp_path / "out"
    r = subprocess.run([*THERMSCOUT, "scan", str(bad), "--no-clips", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "skipped frame" in r.stderr and "000020.png" in r.stderr
    vj = json.loads((out / "victims.json").read_text())
    assert vj["frames"] == 44 and vj["skipped_frames"] == 1
    assert "frames skipped (unreadable)</td><td>1<" in (out / "report.html").read_text()


def test_video_that_ends_early_still_gets_a_report(tmp_path):
    scene = generate("victim-rubble", seed=3, frames=60, units="agc")
    video = tmp_path / "cut.avi"
    vw = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 30.0, scene.size)
    for f in scene.frames():
        vw.write(cv2.cvtColor(f.data, cv2.COLOR_GRAY2BGR))
    vw.release()
    data = video.read_bytes()
    video.write_bytes(data[: len(data) * 6 // 10])  # the recorder died mid-file
    out = tmp_path / "out"
    r = subprocess.run([*THERMSCOUT, "scan", str(video), "--units", "agc", "--no-clips", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    vj = json.loads((out / "victims.json").read_text())
    assert 0 < vj["frames"] < 60
    assert (out / "report.html").is_file()


def test_stalled_source_finishes_with_report(tmp_path):
    frames = list(generate("victim-rubble", seed=4, frames=20).frames())
    release = threading.Event()

    def stalling():
        yield from frames
        release.wait(60)  # the camera stops delivering, the read blocks

    p = ScanPipeline(tmp_path, fps=30.0, config={"clips": False})
    try:
        summary = scan_frames(p, stalling(), count=None, stall_s=1.0)
    finally:
        release.set()
        p.store.close()
    assert summary.status == "stalled" and summary.frames == 20
    assert (tmp_path / "report.html").is_file()
    assert json.loads((tmp_path / "victims.json").read_text())["frames"] == 20


def test_realtime_drops_frames_it_cannot_keep_up_with(recording, tmp_path):
    out = tmp_path / "out"
    # 45 frames claimed at 3000 fps: 15 ms of stream, far faster than any pipeline
    r = subprocess.run([*THERMSCOUT, "scan", str(recording), "--fps", "3000", "--realtime", "--no-clips",
                        "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    vj = json.loads((out / "victims.json").read_text())
    assert vj["dropped_frames"] > 0 and vj["frames"] + vj["dropped_frames"] == 45
    assert "dropped" in r.stderr


@pytest.mark.parametrize(
    "argv, match",
    [
        (["scan", "--out", "{out}"], "give a SOURCE"),
        (["scan", "x.npy", "--demo", "--out", "{out}"], "either SOURCE or --demo"),
        (["scan", "/no/such/dir", "--out", "{out}"], "no such file"),
        (["scan", "--demo", "--frames", "0", "--out", "{out}"], ""),
        (["scan", "--demo", "--out", "{out}", "--focal-px", "400"], "needs a camera pose"),
        (["scan", "--demo", "--out", "{out}", "--pitch", "10", "--camera-height", "0.5"], "needs --focal-px"),
        (["scan", "--demo", "--out", "{out}", "--pitch", "100", "--camera-height", "0.5", "--focal-px", "400"], "pitch_deg"),
    ],
)
def test_user_errors_are_one_line(tmp_path, capsys, argv, match):
    code = main([a.replace("{out}", str(tmp_path / "o")) for a in argv])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("thermscout: error:") and match in err and "Traceback" not in err
