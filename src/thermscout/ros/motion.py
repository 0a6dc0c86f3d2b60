"""What the station learns from the stream itself: robot motion from odometry, frame order.

Paper 001 §3.2 picks image differencing when the robot is still and optical flow when it
moves; with ``/odom`` the station knows which, without it the detector estimates it from the
images (``moving=None``). Pure logic, no rospy, so it is tested without a master.
"""

from __future__ import annotations

import bisect
import math
import threading
from dataclasses import dataclass


class OdomMotion:
    """Still / moving from odometry twists, looked up at each image's stamp.

    Moving when the linear speed exceeds ``linear_mps`` or the turn rate ``angular_rps``; an
    image counts as "moving" when any twist of the ``settle_s`` before it did (the platform
    and camera mast sway when the robot brakes). No odometry within ``stale_s`` before the
    image means "unknown" (None), so the image-based estimate takes over. Keyed by stamps,
    not arrival, so images processed late (a backlog) still get the motion of their moment.
    Thread-safe: rospy delivers odometry on its own thread.
    """

    # A 0.03 rad/s turn shifts a 320 px, 50° image by ~0.4 px per frame at 30 fps: already
    # enough to leave edge residue in a frame difference (paper 001 eq. (6), θ = 20).
    def __init__(self, *, linear_mps: float = 0.05, angular_rps: float = 0.03,
                 settle_s: float = 0.5, stale_s: float = 1.0, history_s: float = 120.0) -> None:
        self.linear_mps = linear_mps
        self.angular_rps = angular_rps
        self.settle_s = settle_s
        self.stale_s = stale_s
        self.history_s = history_s
        self._t: list[float] = []
        self._moving: list[bool] = []
        self._lock = threading.Lock()

    def update(self, t_s: float, linear_mps: tuple[float, float, float],
               angular_rps: tuple[float, float, float]) -> None:
        """One odometry twist (m/s, rad/s) stamped ``t_s``."""
        speed = math.sqrt(sum(v * v for v in linear_mps))
        turn = math.sqrt(sum(w * w for w in angular_rps))
        with self._lock:
            i = bisect.bisect_right(self._t, t_s)  # odometry may arrive slightly out of order
            self._t.insert(i, t_s)
            self._moving.insert(i, speed > self.linear_mps or turn > self.angular_rps)
            cut = bisect.bisect_left(self._t, self._t[-1] - self.history_s)
            if cut > len(self._t) // 2:
                del self._t[:cut], self._moving[:cut]

    def moving(self, t_s: float) -> bool | None:
        """True / False from odometry at ``t_s``, None when there is none that fresh."""
        with self._lock:
            hi = bisect.bisect_right(self._t, t_s)
            if hi == 0 or t_s - self._t[hi - 1] > self.stale_s:
                return None
            lo = bisect.bisect_left(self._t, t_s - self.settle_s)
            return any(self._moving[lo:hi])


@dataclass
class StreamStats:
    """Counters of the image stream the station receives."""

    received: int = 0
    processed: int = 0
    dropped: int = 0  # never processed: gaps in the publisher's header.seq (includes overflow)
    out_of_order: int = 0  # stamped no later than an image already processed; skipped
    malformed: int = 0  # wrong step, size mismatch, unknown encoding; skipped
    overflow: int = 0  # of the dropped: the station's own queue was full, oldest image went
    source_restarts: int = 0  # the publisher started over (seq back to a low number)
    master_restarts: int = 0

    def to_dict(self) -> dict[str, int]:
        return dict(self.__dict__)


class FrameOrder:
    """Classifies each image by its publisher ``seq`` and ``stamp``.

    ``check(seq, stamp_s)`` returns "ok", "out-of-order" or "restart" and counts dropped
    frames (seq gaps) in ``stats``. A seq that falls back below ``restart_below`` while the
    stamp moves forward is a restarted publisher (rospy numbers from 0 again), not disorder.
    """

    def __init__(self, stats: StreamStats, *, restart_below: int = 30) -> None:
        self.stats = stats
        self.restart_below = restart_below
        self._seq: int | None = None
        self._stamp_s: float | None = None

    def check(self, seq: int, stamp_s: float) -> str:
        last_seq, last_stamp = self._seq, self._stamp_s
        if last_seq is None or last_stamp is None:
            self._seq, self._stamp_s = seq, stamp_s
            return "ok"
        if stamp_s <= last_stamp:
            self.stats.out_of_order += 1
            if seq == last_seq + 1:  # sent in turn, stamped late: no gap to count later
                self._seq = seq
            return "out-of-order"
        verdict = "ok"
        if seq < last_seq:
            if seq < self.restart_below:
                self.stats.source_restarts += 1
                verdict = "restart"
            # else: a second publisher on the topic, seq is not comparable; count nothing
        elif seq > last_seq + 1:
            self.stats.dropped += seq - last_seq - 1
        self._seq, self._stamp_s = seq, stamp_s
        return verdict
