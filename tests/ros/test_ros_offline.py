"""Offline processing of recorded bags (no master, no rospy): odometry from the bag picks the mode."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from thermscout.ros.units import kelvin_to_centikelvin_f32

from .scenes import scene_frames

pytest.importorskip("rosbags")


def _write_bag(path: Path, n: int, *, moving_from: int, fps: float = 30.0, storage: str = "ros1") -> None:
    """A bag (ROS 1 ``.bag``, or ROS 2 with ``storage`` "sqlite3" / "mcap"): mono16 centikelvin
    images on /thermal/image_raw and /odom, 1:1 in time."""
    from rosbags.rosbag1 import Writer
    from rosbags.rosbag2 import StoragePlugin
    from rosbags.rosbag2 import Writer as Writer2
    from rosbags.typesys import Stores, get_typestore

    ros1 = storage == "ros1"
    ts = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    T = ts.types
    if ros1:
        writer, ser = Writer(path), ts.serialize_ros1
    else:
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        writer, ser = Writer2(path, version=8, storage_plugin=plugin), ts.serialize_cdr
    with writer as w:
        img_c = w.add_connection("/thermal/image_raw", "sensor_msgs/msg/Image", typestore=ts)
        odo_c = w.add_connection("/odom", "nav_msgs/msg/Odometry", typestore=ts)
        for i, f in enumerate(scene_frames(n, fps=fps)):
            t_ns = 1_700_000_000_000_000_000 + int(i * 1e9 / fps)
            stamp = T["builtin_interfaces/msg/Time"](sec=t_ns // 10**9, nanosec=t_ns % 10**9)
            head = {"seq": i} if ros1 else {}
            header = T["std_msgs/msg/Header"](**head, stamp=stamp, frame_id="thermal_camera")
            ck = kelvin_to_centikelvin_f32(f.data)
            img = T["sensor_msgs/msg/Image"](header=header, height=ck.shape[0], width=ck.shape[1],
                                             encoding="mono16", is_bigendian=0, step=ck.shape[1] * 2,
                                             data=ck.view(np.uint8).reshape(-1))
            vec = T["geometry_msgs/msg/Vector3"]
            twist = T["geometry_msgs/msg/Twist"](
                linear=vec(x=0.5 if i >= moving_from else 0.0, y=0.0, z=0.0), angular=vec(x=0.0, y=0.0, z=0.0))
            odom = T["nav_msgs/msg/Odometry"](
                header=header, child_frame_id="base_link",
                pose=T["geometry_msgs/msg/PoseWithCovariance"](
                    pose=T["geometry_msgs/msg/Pose"](
                        position=T["geometry_msgs/msg/Point"](x=0.0, y=0.0, z=0.0),
                        orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)),
                    covariance=np.zeros(36)),
                twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=np.zeros(36)))
            w.write(odo_c, t_ns - 1_000_000, ser(odom, "nav_msgs/msg/Odometry"))
            w.write(img_c, t_ns, ser(img, "sensor_msgs/msg/Image"))


@pytest.mark.parametrize("storage", ["ros1", "sqlite3", "mcap"])
def test_bag_is_processed_with_its_odometry(tmp_path: Path, storage: str) -> None:
    pytest.importorskip("mcap_ros2")
    from mcap_ros2.reader import read_ros2_messages

    from thermscout.ros.offline import process_bag

    bag = tmp_path / ("run.bag" if storage == "ros1" else "run_ros2")  # ROS 2 bags are folders
    _write_bag(bag, 24, moving_from=12, storage=storage)
    out = tmp_path / "out"
    counts = process_bag(bag, out_dir=out, mcap_path=tmp_path / "results.mcap")
    assert counts["processed"] == 24
    # the robot drives from image 12; the braking/starting sway window adds nothing before it
    assert counts["moving_frames"] == 12
    assert (out / "victims.json").exists() and (out / "events.sqlite").exists()
    modes = [m.ros_msg.mode for m in read_ros2_messages(str(tmp_path / "results.mcap"),
                                                        topics=["/thermscout/victims"])]
    assert modes == ["still"] * 12 + ["moving"] * 12
    assert counts["alarms"] >= 1


def test_bag_without_odometry_leaves_it_to_the_images(tmp_path: Path) -> None:
    from thermscout.ros.offline import process_bag

    bag = tmp_path / "run.bag"
    _write_bag(bag, 8, moving_from=99)
    counts = process_bag(bag, out_dir=tmp_path / "out", odom_topic="/no_such_topic")
    assert counts == {"processed": 8, "alarms": counts["alarms"], "moving_frames": 0}


def test_missing_bag_is_a_source_error(tmp_path: Path) -> None:
    from thermscout.errors import SourceError
    from thermscout.ros.offline import process_bag

    with pytest.raises(SourceError, match="no such file"):
        process_bag(tmp_path / "none.bag", out_dir=tmp_path / "out")


def test_bag_cli_passes_the_camera_pose_on(tmp_path: Path) -> None:
    """A pose under which nobody in view could be a person (200 m up, a 100 px lens): no alarm;
    the same bag without it raises one."""
    import json

    from thermscout.cli import main

    bag = tmp_path / "run.bag"
    _write_bag(bag, 16, moving_from=99)
    assert main(["ros", "bag", str(bag), "--out", str(tmp_path / "plain")]) == 0
    assert main(["ros", "bag", str(bag), "--out", str(tmp_path / "posed"), "--camera-height", "200",
                 "--pitch", "90", "--focal-px", "100"]) == 0
    alarms = {name: json.loads((tmp_path / name / "victims.json").read_text())["alarms"] for name in ("plain", "posed")}
    assert alarms["plain"] >= 1 and alarms["posed"] == 0
