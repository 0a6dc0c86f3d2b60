"""The search module: the robot's node that acquires thermal video and retransmits it.

Paper 000 §II-A: a mini-computer on the robot reads the camera and sends the video to the
processing station over ROS; a thermometer on the module gives the ambient temperature
(§III). Publishes, all stamped with the same ``frame_id``:

- ``/thermal/image_raw`` sensor_msgs/Image, mono16 centikelvin (radiometric) or mono8 (AGC)
- ``/thermal/camera_info`` sensor_msgs/CameraInfo (uncalibrated unless ``hfov_deg`` is given)
- ``/thermal/ambient_temperature`` sensor_msgs/Temperature, Celsius, about once a second,
  when a thermometer reading exists (``ambient_c`` or the source's ``meta["ambient_k"]``)
- ``/odom`` nav_msgs/Odometry only for synthetic scenes (``odom_from_truth``), standing in
  for the robot base's odometry
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass

import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Temperature

from thermscout.radiometry import k_to_c
from thermscout.ros.convert import frame_to_image
from thermscout.types import Frame

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ThermalTopics:
    image: str = "/thermal/image_raw"
    camera_info: str = "/thermal/camera_info"
    ambient: str = "/thermal/ambient_temperature"
    odom: str = "/odom"


def camera_info(width: int, height: int, *, frame_id: str, stamp: rospy.Time,
                hfov_deg: float | None = None) -> CameraInfo:
    """CameraInfo of an undistorted pinhole of ``hfov_deg``; K all zero (uncalibrated) without."""
    info = CameraInfo()
    info.header.stamp = stamp
    info.header.frame_id = frame_id
    info.width, info.height = int(width), int(height)
    info.distortion_model = "plumb_bob"
    info.D = [0.0] * 5
    if hfov_deg is not None:
        f = 0.5 * width / math.tan(math.radians(hfov_deg) / 2.0)
        cx, cy = (width - 1) / 2.0, (height - 1) / 2.0
        info.K = [f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0]
        info.P = [f, 0.0, cx, 0.0, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    info.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    return info


def flush(publisher: rospy.Publisher, *, timeout_s: float = 2.0) -> None:
    """Wait until the publisher's per-connection send queues are empty (or ``timeout_s``)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        conns = getattr(publisher.impl, "connections", []) if publisher.impl else []
        if not any(getattr(c, "_queue", None) for c in conns):
            return
        time.sleep(0.01)


class SearchModule:
    """Publishes Frames as the robot's thermal camera topics (the rospy node must exist)."""

    def __init__(self, *, frame_id: str = "thermal_camera", topics: ThermalTopics = ThermalTopics(),
                 ambient_c: float | None = None, ambient_period_s: float = 1.0,
                 hfov_deg: float | None = None, queue_size: int = 30,
                 odom_from_truth: bool = False) -> None:
        self.frame_id = frame_id
        self.topics = topics
        self.ambient_c = ambient_c
        self.ambient_period_s = ambient_period_s
        self.hfov_deg = hfov_deg
        self.published = 0
        self._last_ambient = -math.inf
        self.image_pub = rospy.Publisher(topics.image, Image, queue_size=queue_size,
                                         tcp_nodelay=True)
        self.info_pub = rospy.Publisher(topics.camera_info, CameraInfo, queue_size=queue_size)
        self.ambient_pub = rospy.Publisher(topics.ambient, Temperature, queue_size=2, latch=True)
        self.odom_pub = (rospy.Publisher(topics.odom, Odometry, queue_size=queue_size)
                         if odom_from_truth else None)
        self._last_t_s: float | None = None

    def wait_for_subscribers(self, *, timeout_s: float) -> bool:
        """Wait until something subscribes to the image topic; False after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        while self.image_pub.get_num_connections() == 0:
            if time.monotonic() > deadline or rospy.is_shutdown():
                return False
            time.sleep(0.02)
        return True

    def publish(self, frame: Frame, *, stamp: rospy.Time | None = None) -> Image:
        """Publish one frame now (image, camera info, ambient when due); returns the image."""
        stamp = stamp or rospy.Time.now()
        msg = frame_to_image(frame, stamp=stamp, frame_id=self.frame_id)
        self.image_pub.publish(msg)
        self.info_pub.publish(camera_info(msg.width, msg.height, frame_id=self.frame_id,
                                          stamp=stamp, hfov_deg=self.hfov_deg))
        ambient_c = self.ambient_c
        if ambient_c is None and "ambient_k" in frame.meta:
            ambient_c = float(k_to_c(frame.meta["ambient_k"]))
        now = time.monotonic()
        if ambient_c is not None and now - self._last_ambient >= self.ambient_period_s:
            t = Temperature()
            t.header.stamp, t.header.frame_id = stamp, self.frame_id
            t.temperature = float(ambient_c)
            t.variance = 0.25  # a ±0.5 °C thermometer
            self.ambient_pub.publish(t)
            self._last_ambient = now
        if self.odom_pub is not None:
            self._publish_odometry(frame, msg.width, stamp)
        self.published += 1
        return msg

    def _publish_odometry(self, frame: Frame, width: int, stamp: rospy.Time) -> None:
        """Odometry of a synthetic scene's robot, from its camera motion (``meta["truth"]``).

        A horizontal image shift of dx px per frame through a pinhole of focal length f px is a
        yaw rate of dx / f rad per frame; a drive with no shift still counts as motion.
        """
        truth = frame.meta.get("truth")
        dt_s = frame.t_s - self._last_t_s if self._last_t_s is not None else 0.0
        self._last_t_s = frame.t_s
        if not truth or dt_s <= 0:
            return
        f_px = 0.5 * width / math.tan(math.radians(self.hfov_deg or 50.0) / 2.0)
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = stamp, "odom"
        odom.child_frame_id = "base_link"
        odom.twist.twist.angular.z = -float(truth.get("shift_xy", (0.0, 0.0))[0]) / f_px / dt_s
        if truth.get("moving") and abs(odom.twist.twist.angular.z) < 1e-6:
            odom.twist.twist.linear.x = 0.3
        self.odom_pub.publish(odom)

    def run(self, frames: Iterable[Frame], *, rate_hz: float | None,
            stop: threading.Event | None = None, stamp_from_frames: bool = False) -> int:
        """Publish ``frames`` at ``rate_hz`` (None: as fast as the source yields, e.g. a camera).

        Images are stamped when published, or with ``stamp_from_frames`` (replays) at the first
        one's publication time plus each frame's ``t_s``, keeping the recording's own timing.
        Returns the number published. Stops early when ``stop`` is set or rospy shuts down.
        """
        period_s = 1.0 / rate_hz if rate_hz else 0.0
        n = 0
        next_t = time.monotonic()
        t0: tuple[float, float] | None = None  # (ROS time, frame t_s) of the first image
        for frame in frames:
            if (stop is not None and stop.is_set()) or rospy.is_shutdown():
                break
            if period_s:
                delay = next_t - time.monotonic()
                if delay > 0 and stop is not None:
                    if stop.wait(delay):
                        break
                elif delay > 0:
                    time.sleep(delay)
                next_t = max(next_t + period_s, time.monotonic() - period_s)
            stamp = None
            if stamp_from_frames:
                if t0 is None:
                    t0 = (rospy.Time.now().to_sec(), frame.t_s)
                stamp = rospy.Time.from_sec(t0[0] + (frame.t_s - t0[1]))
            self.publish(frame, stamp=stamp)
            n += 1
        flush(self.image_pub)
        return n

    def close(self) -> None:
        for pub in (self.image_pub, self.info_pub, self.ambient_pub, self.odom_pub):
            if pub is not None:
                pub.unregister()
