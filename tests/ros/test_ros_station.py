"""The station's subscription side on a real master: what it counts, skips and publishes.

Search module, station and a test subscriber share this process's node (rospy allows one per
process); images still travel over TCPROS through the master's registrations.
"""

from __future__ import annotations

import time

import pytest

from .helpers import Inbox, connect, publish, pump
from .scenes import scene_frames

pytestmark = pytest.mark.usefixtures("ros_master")


def test_malformed_and_late_images_are_skipped_and_counted(tmp_path) -> None:
    import rospy

    from thermscout.ros.convert import array_to_image
    from thermscout.ros.msgs import VictimArray
    from thermscout.ros.search_module import SearchModule
    from thermscout.ros.station import Station

    station = Station(tmp_path / "out", fps=30.0)
    module = SearchModule()
    victims = Inbox("/thermscout/victims", VictimArray)
    try:
        connect(station, module, victims)
        frames = scene_frames(12)
        t0 = rospy.Time.now().to_sec()
        publish(module, frames[:6], stamp0=t0)
        bad = array_to_image(frames[0].data.astype("uint16"), "mono16",
                             stamp=rospy.Time.from_sec(t0 + 0.21))
        bad.step = 3  # shorter than a row
        module.image_pub.publish(bad)
        unknown = array_to_image(frames[0].data.astype("uint16"), "mono16",
                                 stamp=rospy.Time.from_sec(t0 + 0.22))
        unknown.encoding = "yuv422"
        module.image_pub.publish(unknown)
        late = array_to_image(frames[0].data.astype("uint16"), "mono16",
                              stamp=rospy.Time.from_sec(t0 + 0.05))  # before images already sent
        module.image_pub.publish(late)
        publish(module, frames[6:], stamp0=t0 + 0.3)
        pump(station, lambda: station.stats.processed + station.stats.malformed
              + station.stats.out_of_order >= 15)
        pump(station, lambda: len(victims.messages) >= 12)
    finally:
        station.close()
        module.close()
        victims.close()
    s = station.stats
    assert (s.received, s.processed, s.malformed, s.out_of_order, s.dropped) == (15, 12, 2, 1, 0)
    # one VictimArray per processed image, carrying the image's stamp and frame_id
    assert len(victims.messages) == 12
    assert victims.messages[0].header.stamp.to_sec() == pytest.approx(t0, abs=1e-6)
    assert victims.messages[-1].header.frame_id == "thermal_camera"
    assert [m.frame for m in victims.messages] == list(range(12))
    assert (tmp_path / "out" / "victims.json").exists()
    assert (tmp_path / "out" / "ros_stream.json").exists()


def test_odometry_switches_the_detection_mode(tmp_path) -> None:
    import rospy
    from nav_msgs.msg import Odometry

    from thermscout.ros.msgs import VictimArray
    from thermscout.ros.search_module import SearchModule
    from thermscout.ros.station import Station

    station = Station(tmp_path / "out", fps=30.0, mode="auto")
    module = SearchModule()
    victims = Inbox("/thermscout/victims", VictimArray)
    odom_pub = rospy.Publisher("/odom", Odometry, queue_size=10)
    try:
        connect(station, module, victims)
        deadline = time.monotonic() + 10
        while odom_pub.get_num_connections() == 0:
            assert time.monotonic() < deadline
            time.sleep(0.02)
        frames = iter(scene_frames(24))

        def odom(speed: float) -> None:
            msg = Odometry()
            msg.header.stamp = rospy.Time.now()
            msg.twist.twist.linear.x = speed
            odom_pub.publish(msg)

        for speed in (0.0, 0.4, 0.0):
            # odometry of the new phase first, for longer than the braking sway (settle_s)
            t_end = time.monotonic() + station.odom.settle_s + 0.3
            while time.monotonic() < t_end:
                odom(speed)
                time.sleep(0.02)
            assert station.odom.moving(rospy.Time.now().to_sec()) is (speed > 0)
            for _ in range(8):
                odom(speed)
                module.publish(next(frames), stamp=rospy.Time.now())
                time.sleep(1 / 30)
        pump(station, lambda: len(victims.messages) >= 24)
    finally:
        station.close()
        module.close()
        victims.close()
        odom_pub.unregister()
    modes = [m.mode for m in victims.messages]
    assert modes[:8] == ["still"] * 8
    assert modes[8:16] == ["moving"] * 8
    assert modes[16:] == ["still"] * 8


def test_frame_rate_from_stamps_and_no_odometry(tmp_path) -> None:
    import rospy

    from thermscout.ros.search_module import SearchModule
    from thermscout.ros.station import Station

    station = Station(tmp_path / "out", fps=None, fps_probe=6)
    module = SearchModule()
    try:
        connect(station, module)
        publish(module, scene_frames(10, fps=9.0), stamp0=rospy.Time.now().to_sec(), fps=9.0)
        pump(station, lambda: station.stats.processed >= 10)
        assert station.odom.moving(time.monotonic()) is None  # no /odom at all
    finally:
        station.close()
        module.close()
    assert station.fps == pytest.approx(9.0)  # estimated from the stamps
    assert station.pipeline.fps == pytest.approx(9.0)
    assert station.last_mode in ("still", "moving")  # the detector's own image-based estimate


def test_console_runs_beside_the_station(tmp_path) -> None:
    pytest.importorskip("uvicorn")
    import httpx
    import rospy

    from thermscout.ros.search_module import SearchModule
    from thermscout.ros.station import Station
    from thermscout.web import ConsoleServer

    console = ConsoleServer(host="127.0.0.1", port=0).start()
    station = Station(tmp_path / "out", fps=30.0, console=console)
    module = SearchModule()
    try:
        assert httpx.get(console.base_url + "/api/status", timeout=10).json()["status"] == "waiting"
        connect(station, module)
        publish(module, scene_frames(8), stamp0=rospy.Time.now().to_sec())
        pump(station, lambda: station.stats.processed >= 8)
        status = httpx.get(console.base_url + "/api/status", timeout=10).json()
        assert status["status"] == "running"
        victims = httpx.get(console.base_url + "/api/victims", timeout=10).json()
        alarms = httpx.get(console.base_url + "/api/alarms", timeout=10).json()
        assert alarms, "the warm body raised no alarm"
        ack = httpx.post(f"{console.base_url}/api/alarms/{alarms[0]['id']}/ack", timeout=10)
        assert ack.status_code == 200
    finally:
        station.close()
        module.close()
        console.stop()
    # the console serves the station's own pipeline: its victims, its alarms, acks in its database
    assert [v["id"] for v in victims["victims"]] == [
        v["id"] for v in station.pipeline.victims_json()["victims"]]
    stored = {a["id"]: a for a in station.pipeline.store.alarms()}
    assert {a["id"] for a in alarms} == set(stored)
    assert stored[alarms[0]["id"]]["acked_at"] is not None
