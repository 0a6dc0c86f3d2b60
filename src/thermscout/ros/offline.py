"""Offline processing of a recorded bag, the station's work without a master (no rospy needed).

Images come through the foundation's bag source; the bag's ``nav_msgs/Odometry`` topic, when it
has one, picks still/moving per image exactly as ``/odom`` does live (same :class:`OdomMotion`,
on the bag's log times). ``--mcap`` writes the results as ROS 2 messages.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from thermscout.errors import SourceError
from thermscout.io import open_source
from thermscout.io.rosbag import BAG_SUFFIXES, _bag_paths
from thermscout.ros.motion import OdomMotion
from thermscout.types import PlanckCalib

log = logging.getLogger(__name__)

ODOM_TYPES = {"nav_msgs/msg/Odometry", "nav_msgs/Odometry"}


def odometry_twists(path: Path, topic: str) -> list[tuple[int, tuple[float, float, float],
                                                          tuple[float, float, float]]]:
    """(log time ns, linear m/s, angular rad/s) of every odometry message on ``topic``."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    out = []
    with AnyReader([_bag_paths(path)], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as r:
        conns = [c for c in r.connections if c.topic == topic and c.msgtype in ODOM_TYPES]
        if not conns:  # (an empty list would make rosbags read every topic)
            return out
        for conn, t_ns, raw in r.messages(connections=conns):
            tw = r.deserialize(raw, conn.msgtype).twist.twist
            out.append((int(t_ns), (tw.linear.x, tw.linear.y, tw.linear.z),
                        (tw.angular.x, tw.angular.y, tw.angular.z)))
    return out


def _is_bag(path: Path) -> bool:
    return path.suffix.lower() in BAG_SUFFIXES or (path.is_dir() and (path / "metadata.yaml").exists())


def _moving_flags(frames: Any, twists: list[Any], motion: OdomMotion) -> Iterator[tuple[Any, bool | None]]:
    i = 0
    for frame in frames:
        t_ns = frame.meta.get("stamp_ns")
        if t_ns is None or not twists:
            yield frame, None
            continue
        while i < len(twists) and twists[i][0] <= t_ns:
            motion.update(twists[i][0] * 1e-9, twists[i][1], twists[i][2])
            i += 1
        yield frame, motion.moving(t_ns * 1e-9)


def process_bag(source: str | Path, *, out_dir: Path, fps: float | None = None,
                units: str = "auto", topic: str | None = None, mode: str = "auto",
                mcap_path: Path | None = None, palette: str = "iron",
                odom_topic: str = "/odom", config: dict[str, Any] | None = None,
                calib: PlanckCalib | None = None) -> dict[str, Any]:
    """Run the scan pipeline over ``source`` (a bag, or any thermscout source); what it did.
    ``config``: ScanConfig options (e.g. ``{"detector": {"ground": GroundView(...)}}``);
    ``calib``: Planck constants for raw counts.  Unreadable images are logged and skipped."""
    from thermscout.ros.mcap_out import McapResults
    from thermscout.scan import ScanPipeline

    path = Path(source)
    counts = {"processed": 0, "alarms": 0, "moving_frames": 0}
    with open_source(source, fps=fps, units=units, topic=topic, on_error="skip", calib=calib) as src:
        src.require_temperatures()
        try:
            twists = odometry_twists(path, odom_topic) if _is_bag(path) else []
        except Exception as err:  # rosbags has its own error types for damaged bags
            raise SourceError(f"{path}: cannot read odometry from {odom_topic}: {err}") from err
        if twists:
            log.info("%d odometry messages on %s pick still/moving", len(twists), odom_topic)
        pipeline = ScanPipeline(out_dir, fps=src.fps, mode=mode, source=str(path), config=config)
        mcap = McapResults(mcap_path) if mcap_path else None
        try:
            for frame, moving in _moving_flags(src, twists, OdomMotion()):
                result = pipeline.process(frame, moving=moving)
                counts["processed"] += 1
                counts["moving_frames"] += bool(moving)
                alarms = [a.to_dict() for a in result.new_alarms]
                counts["alarms"] += len(alarms)
                if mcap is not None:
                    t_ns = int(frame.meta.get("stamp_ns") or round(frame.t_s * 1e9))
                    mcap.write(t_ns, frame_id=str(frame.meta.get("frame_id", "thermal_camera")),
                               frame=frame, color_bgr=pipeline.render(result, palette=palette),
                               victims=[v.to_dict() for v in result.victims], alarms=alarms,
                               frame_index=frame.index, mode=result.mode)
        finally:
            pipeline.close()
            if mcap is not None:
                mcap.close()
    return counts
