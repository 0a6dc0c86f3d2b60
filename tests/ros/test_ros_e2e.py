"""End to end with separate nodes: search module and station as their own processes, and the
station surviving a search module restart and a master restart."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from .scenes import scene_frames
from .helpers import Inbox, pump

pytestmark = pytest.mark.usefixtures("ros_master")


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "thermscout.cli", *args]


def _wait(pred, timeout_s: float, what: str) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not pred():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.05)


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.kill()
        proc.wait()


def test_alarm_reaches_a_subscriber_and_the_database(tmp_path) -> None:
    from thermscout.ros.msgs import Alarm, VictimArray
    from thermscout.store import EventStore

    out = tmp_path / "out"
    alarms = Inbox("/thermscout/alarms", Alarm)
    victims = Inbox("/thermscout/victims", VictimArray)
    station = subprocess.Popen(_cli("ros", "station", "--out", str(out), "--fps", "30"),
                               env=dict(os.environ), stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    module = None
    try:
        _wait(lambda: alarms.sub.get_num_connections() > 0 or station.poll() is not None,
              90, "the station to advertise /thermscout/alarms")
        assert station.poll() is None, station.stderr.read()
        module = subprocess.run(
            _cli("ros", "search-module", "synth:victim-rubble", "--max-frames", "30",
                 "--ambient-c", "21.5", "--wait-subscribers", "60"),
            env=dict(os.environ), capture_output=True, text=True, timeout=180)
        assert module.returncode == 0, module.stderr
        _wait(lambda: len(victims.messages) >= 30, 90, "30 victims messages")
        assert alarms.messages, "no alarm received"
        station.send_signal(signal.SIGINT)
        stdout, stderr = station.communicate(timeout=60)
    finally:
        _stop(station)
        alarms.close()
        victims.close()
    assert station.returncode == 0, stderr
    assert "30 images processed (0 dropped" in stdout
    first = alarms.messages[0]
    assert first.kind == "person" and first.box.width > 0 and first.header.frame_id == "thermal_camera"
    # the same alarm, by id, in the station's database
    rows = {a["id"]: a for a in EventStore(out / "events.sqlite").alarms()}
    assert first.id in rows and rows[first.id]["victim_id"] == first.victim_id
    # SIGINT left complete results
    report = json.loads((out / "victims.json").read_text())
    assert any(v["id"] == first.victim_id for v in report["victims"])
    assert (out / "report.html").stat().st_size > 0
    stream = json.loads((out / "ros_stream.json").read_text())
    assert stream["processed"] == 30 and stream["malformed"] == 0


def test_station_survives_search_module_restart_and_master_restart(tmp_path, ros_master) -> None:
    from thermscout.io import write_frames
    from thermscout.radiometry import kelvin_to_centikelvin
    from thermscout.ros.master import master_pid
    from thermscout.ros.node import MasterWatch
    from thermscout.ros.search_module import SearchModule
    from thermscout.ros.station import Station

    frames = scene_frames(10)
    src = tmp_path / "frames"
    write_frames(src, (kelvin_to_centikelvin(f.data) for f in frames), fps=30.0, units="centikelvin")
    module_cmd = _cli("ros", "search-module", str(src), "--wait-subscribers", "60")
    station = Station(tmp_path / "out", fps=30.0)
    watch = MasterWatch(ros_master.uri, period_s=0.2).start()
    try:
        # 1. a search module (here on this process's node) publishes, then stops
        module = SearchModule()
        assert module.wait_for_subscribers(timeout_s=30)
        module.run(frames, rate_hz=30.0, stamp_from_frames=True)
        module.close()
        pump(station, lambda: station.stats.processed >= 10, timeout_s=60)
        # 2. the master restarts; the station's node registers its topics again
        old_pid = master_pid(ros_master.uri)
        ros_master.restart()
        assert master_pid(ros_master.uri) != old_pid
        _wait(lambda: watch.restarts == 1, 20, "re-registration")
        # 3. a new search module process, which only knows the new master, reaches the station
        second = subprocess.run(module_cmd, env=dict(os.environ), capture_output=True, text=True,
                                timeout=120)
        assert second.returncode == 0, second.stderr
        pump(station, lambda: station.stats.processed >= 20, timeout_s=60)
    finally:
        watch.stop()
        station.close()
    s = station.stats
    assert s.processed == 20 and s.source_restarts == 1 and s.dropped == 0
    assert s.out_of_order == 0
    assert np.isfinite(station.fps)
