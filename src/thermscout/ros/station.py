"""The processing station: a ROS node over :class:`thermscout.scan.ScanPipeline`.

Paper 000 §II-A: the station hosts the master, receives the search module's video, runs the
detection and the heartbeat and shows the operator what it found. Subscribes to the search
module's ``/thermal/*`` topics and to ``/odom`` (robot motion picks still/moving, paper 001
§3.2); publishes ``/thermscout/image_color`` (rgb8), ``/thermscout/victims``,
``/thermscout/alarms`` and ``/thermscout/markers``; writes the same ``OUT`` as ``thermscout scan``.

rospy calls the subscriber callbacks from its own threads; they only queue. The images are
processed, in order, by whoever calls :meth:`Station.run` / :meth:`Station.spin_once`.
"""

from __future__ import annotations

import collections
import importlib
import json
import logging
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Temperature
from visualization_msgs.msg import MarkerArray

from thermscout.errors import FrameError
from thermscout.radiometry import c_to_k
from thermscout.ros.convert import array_to_image, image_to_frame
from thermscout.ros.markers import pinhole, victim_markers
from thermscout.ros.motion import FrameOrder, OdomMotion, StreamStats
from thermscout.ros.msgs import Alarm, VictimArray
from thermscout.ros.results import alarm_msg, victim_array_msg
from thermscout.ros.search_module import ThermalTopics
from thermscout.scan import ScanPipeline

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StationTopics(ThermalTopics):
    """The search module's topics the station reads, and those it publishes."""

    color: str = "/thermscout/image_color"
    victims: str = "/thermscout/victims"
    alarms: str = "/thermscout/alarms"
    markers: str = "/thermscout/markers"


class _RateLimitedLog:
    """Logs the first occurrence of each problem, then every ``every``-th."""

    def __init__(self, every: int = 100) -> None:
        self.every = every
        self.counts: collections.Counter[str] = collections.Counter()

    def warn(self, key: str, msg: str, *args: Any) -> None:
        self.counts[key] += 1
        n = self.counts[key]
        if n == 1 or n % self.every == 0:
            log.warning(msg + (f" ({n} so far)" if n > 1 else ""), *args)


def estimate_fps(stamps_s: list[float], *, default: float = 30.0) -> float:
    """Frame rate from image stamps: 1 / median interval, ``default`` when it cannot tell."""
    if len(stamps_s) < 2:
        return default
    dt = np.diff(np.asarray(stamps_s, dtype=np.float64))
    dt = dt[dt > 0]
    if dt.size == 0:
        return default
    fps = 1.0 / float(np.median(dt))
    return round(fps, 2) if 0.5 <= fps <= 1000.0 else default


class Station:
    """Runs the scan pipeline on the search module's images (the rospy node must exist).

    ``fps=None`` estimates the frame rate from the first ``fps_probe`` image stamps. ``queue_s``
    seconds of images are buffered while the pipeline is busy; beyond that the oldest go
    (counted in ``stats.overflow``). ``mcap`` (a :class:`McapResults`) and ``console`` (a
    :class:`thermscout.web.ConsoleServer`) receive every processed image.
    """

    def __init__(self, out_dir: str | Path, *, fps: float | None = None, mode: str = "auto",
                 config: Any = None, topics: StationTopics = StationTopics(),
                 palette: str = "iron", mono16_scale: float = 100.0, queue_s: float = 2.0,
                 odom: OdomMotion | None = None, fps_probe: int = 8, mcap: Any = None,
                 console: Any = None, on_alarm: Any = None) -> None:
        self.out_dir = Path(out_dir)
        self.fps = fps
        self.mode = mode
        self.config = config
        self.topics = topics
        self.palette = palette
        self.mono16_scale = mono16_scale
        self.queue_s = queue_s
        self.odom = odom or OdomMotion()
        self.fps_probe = fps_probe
        self.mcap = mcap
        self.console = console
        self.on_alarm = on_alarm
        self.stats = StreamStats()
        self.order = FrameOrder(self.stats)
        self.pipeline: Any = None
        self.summary: Any = None
        self.ambient_k: float | None = None
        self.camera_k: list[float] | None = None
        self.last_mode: str | None = None
        self.alarms_published = 0
        self._first_stamp_s: float | None = None
        self._probe: list[Any] = []
        self._queue: collections.deque[Any] = collections.deque(maxlen=self._queue_len(fps))
        self._cond = threading.Condition()
        self._closed = False
        self._bad = _RateLimitedLog()
        self._last_status = time.monotonic()
        self._seconds: collections.Counter[str] = collections.Counter()  # per stage, summed

        # Build the pipeline (or at least import what it needs, seconds on a busy machine)
        # before subscribing, so the first images do not pile up behind it.
        if fps is not None:
            self._start_pipeline()
        else:
            for name in ("thermscout.detect", "thermscout.vitals", "thermscout.track"):
                importlib.import_module(name)

        self.color_pub = rospy.Publisher(topics.color, Image, queue_size=5)
        self.victims_pub = rospy.Publisher(topics.victims, VictimArray, queue_size=30,
                                           tcp_nodelay=True)
        # latched: an operator tool that connects late still gets the latest alarm
        self.alarms_pub = rospy.Publisher(topics.alarms, Alarm, queue_size=100, latch=True)
        self.markers_pub = rospy.Publisher(topics.markers, MarkerArray, queue_size=5)
        self._subs = [
            rospy.Subscriber(topics.image, Image, self._on_image, queue_size=self._queue.maxlen,
                             tcp_nodelay=True, buff_size=2**24),
            rospy.Subscriber(topics.camera_info, CameraInfo, self._on_info, queue_size=2),
            rospy.Subscriber(topics.ambient, Temperature, self._on_ambient, queue_size=2),
            rospy.Subscriber(topics.odom, Odometry, self._on_odom, queue_size=50),
        ]
        self._status("waiting", f"for images on {topics.image}")

    def _status(self, status: str, detail: str = "") -> None:
        if self.console is not None:
            self.console.set_status(status, detail)

    def _queue_len(self, fps: float | None) -> int:
        return max(4, int(round(self.queue_s * (fps or 30.0))))

    # ---- rospy callback threads: record and queue only ----
    def _on_image(self, msg: Image) -> None:
        with self._cond:
            if self._closed:
                return
            self.stats.received += 1
            if len(self._queue) == self._queue.maxlen:
                self.stats.overflow += 1
            self._queue.append(msg)
            self._cond.notify()

    def _on_info(self, msg: CameraInfo) -> None:
        self.camera_k = list(msg.K)

    def _on_ambient(self, msg: Temperature) -> None:
        self.ambient_k = float(c_to_k(msg.temperature))

    def _on_odom(self, msg: Odometry) -> None:
        lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
        stamp = msg.header.stamp if not msg.header.stamp.is_zero() else rospy.Time.now()
        self.odom.update(stamp.to_sec(), (lin.x, lin.y, lin.z), (ang.x, ang.y, ang.z))

    # ---- processing thread ----
    def pending(self) -> int:
        with self._cond:
            return len(self._queue) + len(self._probe)

    def spin_once(self, timeout_s: float = 0.1) -> bool:
        """Process one queued image (waiting up to ``timeout_s``); False when none came."""
        with self._cond:
            if not self._queue:
                self._cond.wait(timeout_s)
            if not self._queue:
                return False
            msg = self._queue.popleft()
        self._handle(msg)
        self._maybe_log_status()
        return True

    def run(self, stop: threading.Event) -> None:
        """Process images until ``stop`` is set or rospy shuts down."""
        while not stop.is_set() and not rospy.is_shutdown():
            self.spin_once(0.1)

    def _handle(self, msg: Image) -> None:
        stamp_s = msg.header.stamp.to_sec()
        verdict = self.order.check(int(msg.header.seq), stamp_s)
        if verdict == "out-of-order":
            self._bad.warn("order", "skipped an image stamped before one already processed")
            return
        if verdict == "restart":
            log.warning("the search module started over (image seq %d)", msg.header.seq)
            self._status("running", "the search module restarted")
        if self.pipeline is None:
            self._probe.append(msg)
            if self.fps is None and len(self._probe) < self.fps_probe:
                return
            self._start_pipeline()
            probe, self._probe = self._probe, []
            for m in probe:
                self._process(m)
            return
        self._process(msg)

    def _start_pipeline(self) -> None:
        if self.fps is None:
            self.fps = estimate_fps([m.header.stamp.to_sec() for m in self._probe])
            how = "from image stamps" if len(self._probe) > 1 else "default, too few images"
            log.info("frame rate %.2f fps (%s)", self.fps, how)
        self.pipeline = ScanPipeline(self.out_dir, fps=self.fps, mode=self.mode,
                                     config=self.config, source=f"ros:{self.topics.image}")
        with self._cond:  # hold queue_s seconds at the real rate
            self._queue = collections.deque(self._queue, maxlen=self._queue_len(self.fps))

    def _process(self, msg: Image) -> None:
        t_start = time.perf_counter()
        stamp_s = msg.header.stamp.to_sec()
        if self._first_stamp_s is None:
            self._first_stamp_s = stamp_s
        meta: dict[str, Any] = {"stamp_s": stamp_s, "seq": int(msg.header.seq)}
        if self.ambient_k is not None:
            meta["ambient_k"] = self.ambient_k
        try:
            frame = image_to_frame(msg, t_s=stamp_s - self._first_stamp_s,
                                   index=self.stats.processed, mono16_scale=self.mono16_scale,
                                   meta=meta)
        except FrameError as err:
            self.stats.malformed += 1
            self._bad.warn(f"image:{type(err).__name__}", "skipped a malformed image: %s", err)
            return
        moving = self.odom.moving(stamp_s)
        t_conv = time.perf_counter()
        try:
            result = self.pipeline.process(frame, moving=moving)
        except FrameError as err:  # e.g. the image size changed mid-stream
            self.stats.malformed += 1
            self._bad.warn(f"frame:{type(err).__name__}", "skipped an image: %s", err)
            return
        self.stats.processed += 1
        if self.stats.processed == 1:
            self._status("running", f"images from {self.topics.image}")
        self.last_mode = result.mode
        t_pipe = time.perf_counter()
        self._publish(msg, frame, result)
        t_end = time.perf_counter()
        self._seconds["convert"] += t_conv - t_start
        self._seconds["pipeline"] += t_pipe - t_conv
        self._seconds["publish"] += t_end - t_pipe

    def _publish(self, msg: Image, frame: Any, result: Any) -> None:
        header = msg.header
        size = {"width": int(msg.width), "height": int(msg.height)}
        victims = [v.to_dict() for v in result.victims]
        self.victims_pub.publish(
            victim_array_msg(victims, header, frame=frame.index, mode=result.mode, **size)
        )
        alarms = [a.to_dict() for a in result.new_alarms]
        for a in alarms:
            self.alarms_pub.publish(alarm_msg(a, header, **size))
            self.alarms_published += 1
            log.warning("ALARM %d: %s, victim %s, box %s", a["id"], a.get("kind"),
                        a.get("victim_id"), a.get("box"))
            if self.on_alarm is not None:
                self.on_alarm(a)
        if self.markers_pub.get_num_connections():
            camera = pinhole(size["width"], size["height"], self.camera_k)
            self.markers_pub.publish(victim_markers(victims, header, camera=camera))
        color = None
        if self.color_pub.get_num_connections() or self.mcap is not None:
            color = self.pipeline.render(result, palette=self.palette)
            if self.color_pub.get_num_connections():
                rgb = np.ascontiguousarray(color[:, :, ::-1])
                self.color_pub.publish(array_to_image(rgb, "rgb8", stamp=header.stamp,
                                                      frame_id=header.frame_id))
        if self.mcap is not None:
            self.mcap.write(header.stamp.to_nsec(), frame_id=header.frame_id, frame=frame,
                            color_bgr=color, victims=victims, alarms=alarms,
                            frame_index=frame.index, mode=result.mode)
        if self.console is not None:
            self.console.publish(result, self.pipeline)

    def _maybe_log_status(self, every_s: float = 10.0) -> None:
        now = time.monotonic()
        if now - self._last_status < every_s:
            return
        self._last_status = now
        s = self.stats
        n_victims = len(self.pipeline.victims_json().get("victims", [])) if self.pipeline else 0
        log.info("station: %d images processed, %d dropped, %d out of order, %d malformed, "
                 "%d victims, %d alarms, mode %s", s.processed, s.dropped, s.out_of_order,
                 s.malformed, n_victims, self.alarms_published, self.last_mode)

    def close(self, *, drain: bool = True) -> Any:
        """Stop listening, process what is queued (``drain``), close the pipeline; its Summary.

        Writes ``OUT/report.html``, ``OUT/victims.json`` and ``OUT/ros_stream.json``
        (the stream counters). Idempotent.
        """
        with self._cond:
            if self._closed:
                return self.summary
            self._closed = True
        for sub in self._subs:
            sub.unregister()
        if drain:
            while True:
                with self._cond:
                    if not self._queue:
                        break
                    msg = self._queue.popleft()
                self._handle(msg)
        with self._cond:
            self._queue.clear()
        if self.pipeline is None:  # fewer images than the fps probe, or none at all
            self._start_pipeline()
            probe, self._probe = self._probe, []
            for m in probe:
                self._process(m)
        try:
            self.summary = self.pipeline.close()
            if self.console is not None:
                self.console.refresh_victims()
            self._status("ended", "station stopped")
        finally:
            for pub in (self.color_pub, self.victims_pub, self.alarms_pub, self.markers_pub):
                pub.unregister()
        self.write_stats()
        return self.summary

    def write_stats(self) -> Path:
        path = self.out_dir / "ros_stream.json"
        n = max(1, self.stats.processed)
        info = {"fps": self.fps, "alarms_published": self.alarms_published, **self.stats.to_dict(),
                "ms_per_image": {k: round(v / n * 1e3, 3) for k, v in self._seconds.items()}}
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(info, indent=2) + "\n")
        return path

