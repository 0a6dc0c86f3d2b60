"""Clip recorder: pre/post buffers hold the right frames; files appear only when complete."""

import cv2
import numpy as np
import pytest

from thermscout.errors import ConfigError
from thermscout.store import ClipRecorder

FPS = 10.0


def render(i: int) -> np.ndarray:
    """Frame i as a picture whose brightness encodes i (survives MJPEG)."""
    img = np.zeros((48, 64, 3), np.uint8)
    img[:] = (i * 5) % 250
    return img


def read_levels(path) -> list[int]:
    cap = cv2.VideoCapture(str(path))
    out = []
    while True:
        ok, img = cap.read()
        if not ok:
            break
        out.append(int(round(float(img.mean()) / 5)))
    cap.release()
    return out


def test_clip_holds_pre_and_post_buffer(tmp_path):
    rec = ClipRecorder(tmp_path / "clips", fps=FPS, render=render, pre_s=1.0, post_s=2.0)
    for i in range(30):
        if i == 20:
            assert rec.start("alarm_0001") == "alarm_0001.avi"
        rec.push(i)
    # 10 frames before the alarm, then 20 from the alarm frame on
    for i in range(30, 45):
        rec.push(i)
    rec.close()
    clip = tmp_path / "clips" / "alarm_0001.avi"
    assert clip.is_file() and not list((tmp_path / "clips").glob("*.part.avi"))
    assert read_levels(clip) == list(range(10, 40))
    assert rec.errors == []


def test_overlapping_clips_and_close_mid_clip(tmp_path):
    rec = ClipRecorder(tmp_path, fps=FPS, render=render, pre_s=0.5, post_s=3.0)
    for i in range(12):
        if i == 6:
            rec.start("a")
        if i == 9:
            rec.start("b")
        rec.push(i)
    assert rec.recording
    rec.close()  # both clips end early, with what they have
    assert read_levels(tmp_path / "a.avi") == list(range(1, 12))
    assert read_levels(tmp_path / "b.avi") == list(range(4, 12))


def test_no_alarm_no_rendering(tmp_path):
    calls = []

    def counting(i):
        calls.append(i)
        return render(i)

    rec = ClipRecorder(tmp_path, fps=FPS, render=counting, pre_s=2.0, post_s=1.0)
    for i in range(100):
        rec.push(i)
    rec.close()
    assert calls == [] and list(tmp_path.iterdir()) == []


def test_bad_options(tmp_path):
    with pytest.raises(ConfigError, match="fps"):
        ClipRecorder(tmp_path, fps=0, render=render)
    with pytest.raises(ConfigError, match="pre_s"):
        ClipRecorder(tmp_path, fps=FPS, render=render, pre_s=-1)


def test_alarms_close_together_share_one_clip(tmp_path):
    rec = ClipRecorder(tmp_path, fps=FPS, render=render, pre_s=0.5, post_s=1.0, max_clip_s=2.5)
    names = []
    for i in range(40):
        if i in (10, 15, 22, 30):
            names.append(rec.start(rec.joinable() or f"clip{i}"))
        rec.push(i)
    rec.close()
    # 10 and 15 share a clip (15 extends it); 22 would push it past 2.5 s, so it opens its own,
    # which 30 extends
    assert names == ["clip10.avi", "clip10.avi", "clip22.avi", "clip22.avi"]
    assert read_levels(tmp_path / "clip10.avi") == list(range(5, 25))
    assert read_levels(tmp_path / "clip22.avi") == list(range(17, 40))


def test_rendering_runs_in_the_writer_once_per_frame_and_a_failure_spoils_one_clip(tmp_path):
    import threading

    threads, calls = set(), []

    def picky(i):
        threads.add(threading.current_thread().name)
        calls.append(i)
        if i == 3:
            raise ValueError("cannot draw frame 3")
        return render(i)

    rec = ClipRecorder(tmp_path, fps=FPS, render=picky, pre_s=0.5, post_s=1.0)
    for i in range(30):
        if i == 2:
            rec.start("a")  # frames 0-11; frame 3 cannot be drawn
        if i == 12:
            rec.start("b")  # frames 7-21
        if i == 18:
            rec.start("c")  # frames 13-27: 18-21 are recorded with b
        rec.push(i)
    rec.close()
    assert threads == {"thermscout-clips"}  # never on the caller's thread
    assert not (tmp_path / "a.avi").exists() and any("frame 3" in e for e in rec.errors)
    assert read_levels(tmp_path / "b.avi") == list(range(7, 22))
    assert read_levels(tmp_path / "c.avi") == list(range(13, 28))
    assert [calls.count(i) for i in range(18, 22)] == [1, 1, 1, 1]  # shared frames drawn once
