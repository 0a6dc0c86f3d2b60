"""``thermscout ros demo`` as a user runs it: master, search module and station in one command,
all stopped cleanly after the scene."""

from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys

import pytest

from thermscout.ros import missing_ros


def _rosmasters() -> set[int]:
    out = subprocess.run(["pgrep", "-f", "rosmaster"], capture_output=True, text=True).stdout
    return {int(p) for p in out.split()}


def test_demo_runs_the_scene_and_leaves_nothing_running(tmp_path) -> None:
    reason = missing_ros(need_master=True)
    if reason is not None:
        pytest.skip(reason)
    before = _rosmasters()
    out = tmp_path / "out"
    env = {**os.environ, "ROS_HOME": str(tmp_path / "ros_home")}
    p = subprocess.run([sys.executable, "-m", "thermscout.cli", "ros", "demo", "--out", str(out),
                        "--frames", "90"], capture_output=True, text=True, timeout=300, env=env)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "rostopic echo /thermscout/alarms" in p.stdout  # how to watch the alarms
    vj = json.loads((out / "victims.json").read_text())
    assert vj["frames"] >= 80 and vj["victims"]  # (a frame or two may be lost at start-up)
    db = sqlite3.connect(out / "events.sqlite")
    assert db.execute("SELECT status FROM sessions").fetchone()[0] == "complete"
    assert db.execute("SELECT COUNT(*) FROM alarms").fetchone()[0] >= 1
    db.close()
    assert (out / "report.html").is_file()
    assert _rosmasters() <= before  # the demo's master is gone


def test_demo_takes_the_camera_pose(tmp_path) -> None:
    """A pose under which the victim cannot be a person (a drone 60 m up, looking down: people
    are a few pixels there) leaves the demo without alarms: the pose reached the station."""
    reason = missing_ros(need_master=True)
    if reason is not None:
        pytest.skip(reason)
    out = tmp_path / "out"
    env = {**os.environ, "ROS_HOME": str(tmp_path / "ros_home")}
    p = subprocess.run([sys.executable, "-m", "thermscout.cli", "ros", "demo", "--out", str(out),
                        "--frames", "60", "--camera-height", "60", "--pitch", "90", "--focal-px", "360"],
                       capture_output=True, text=True, timeout=300, env=env)
    assert p.returncode == 0, p.stderr[-3000:]
    db = sqlite3.connect(out / "events.sqlite")
    assert db.execute("SELECT COUNT(*) FROM alarms").fetchone()[0] == 0
    assert json.loads((out / "victims.json").read_text())["frames"] >= 50
    db.close()
