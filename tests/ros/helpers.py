"""Helpers of the ROS tests: a recording subscriber and loops that drive the station."""

from __future__ import annotations

import threading
import time


class Inbox:
    """A test subscriber that keeps every message of one topic."""

    def __init__(self, topic: str, cls: type) -> None:
        import rospy

        self.messages: list = []
        self._lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, cls, self._on, queue_size=1000)

    def _on(self, msg) -> None:  # type: ignore[no-untyped-def]
        with self._lock:
            self.messages.append(msg)

    def wait_connected(self, timeout_s: float = 10.0) -> None:
        deadline = time.monotonic() + timeout_s
        while self.sub.get_num_connections() == 0:
            assert time.monotonic() < deadline, "subscriber never connected"
            time.sleep(0.02)

    def close(self) -> None:
        self.sub.unregister()


def connect(station, module, *inboxes) -> None:  # type: ignore[no-untyped-def]
    assert module.wait_for_subscribers(timeout_s=10.0)
    for box in inboxes:
        box.wait_connected()


def pump(station, until, timeout_s: float = 30.0) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not until():
        assert time.monotonic() < deadline, f"timed out; stats {station.stats}"
        station.spin_once(0.05)


def publish(module, frames, *, stamp0: float, fps: float = 30.0) -> None:  # type: ignore[no-untyped-def]
    import rospy

    for i, f in enumerate(frames):
        module.publish(f, stamp=rospy.Time.from_sec(stamp0 + i / fps))
