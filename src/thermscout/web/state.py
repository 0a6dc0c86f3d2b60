"""What the console shows, shared between the thread that runs the pipeline and the web server.

``publish`` is called by whoever runs the pipeline: it only stores references and wakes the
server's event loop, so a slow browser can never slow the pipeline. Everything costly (false
colour, JPEG, hottest point) is done later, once per frame, by the server when a client wants it.
"""

from __future__ import annotations

import asyncio
import logging
import math
import secrets
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from thermscout.errors import ConfigError
from thermscout.types import Frame

log = logging.getLogger("thermscout.web")

STATUSES = ("waiting", "running", "ended")


@dataclass(frozen=True, eq=False)
class Published:
    """One published frame: ``seq`` counts frames published to this console (from 1)."""

    seq: int
    frame: Frame
    result: Any | None
    session: int
    t_wall: float


@dataclass
class VictimTrack:
    """What the console remembers of one victim: its latest entry, heart-rate trend, last view."""

    entry: dict[str, Any]
    trend: deque[tuple[float, float]]
    frame: Frame | None = None
    box_xywh: tuple[float, float, float, float] | None = None
    seq: int = 0


@dataclass(eq=False)
class Client:
    """One open WebSocket: its wake-up event, pending events and view settings."""

    palette: str
    credits: int
    wake: asyncio.Event = field(default_factory=asyncio.Event)
    events: deque[dict[str, Any]] = field(default_factory=deque)
    probe_xy: tuple[int, int] | None = None
    box_xywh: tuple[int, int, int, int] | None = None
    probe_dirty: bool = False
    selected: int | None = None
    base_seq: int = 0  # the newest frame when the page connected (frames before it are not "dropped")
    last_seq: int = 0  # the last frame sent
    resend: bool = False
    victims_version: int = -1
    t_victims: float = 0.0
    t_vitals: float = 0.0
    dropped: int = 0
    sent: int = 0


def clean_json(value: Any) -> Any:
    """``value`` with NaN/inf floats as None and NumPy scalars as Python numbers (strict JSON)."""
    if isinstance(value, dict):
        return {str(k): clean_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean_json(v) for v in value]
    if hasattr(value, "item") and callable(value.item) and getattr(value, "ndim", 1) == 0:
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Path):
        return str(value)
    return value


def victims_list(victims_json: dict[str, Any] | None) -> list[dict[str, Any]]:
    if not victims_json:
        return []
    items = victims_json.get("victims", [])
    return [v for v in items if isinstance(v, dict)]


class ConsoleState:
    """Latest frame, victims, alarms and status of one console, safe to use from two threads.

    ``recent`` frames are kept so that a temperature asked for a frame the page is showing is
    read from that frame, not a newer one. ``trend_dt_s`` spaces the heart-rate trend points.
    """

    def __init__(
        self,
        *,
        recent: int = 64,
        trend_points: int = 600,
        trend_dt_s: float = 0.5,
        victims_every_s: float = 0.25,
        vitals_every_s: float = 0.5,
        vitals_interest_s: float = 5.0,
        credits: int = 2,
        palette: str = "iron",
    ) -> None:
        self._lock = threading.RLock()
        self.boot = secrets.token_hex(4)  # tells a reconnecting page that the server restarted
        self._recent: deque[Published] = deque(maxlen=recent)
        self._trend_points = trend_points
        self._trend_dt_s = trend_dt_s
        self._victims_every_s = victims_every_s
        self._vitals_every_s = vitals_every_s
        self._vitals_interest_s = vitals_interest_s
        self.credits = credits
        self.palette = palette
        self.latest: Published | None = None
        self.pipeline: Any | None = None
        self.session = 0
        self.status = "waiting"
        self.detail = ""
        self.out_dir: Path | None = None
        self.fps_in = 0.0
        self.victims_version = 0
        self._seq = 0
        self._t_last: float | None = None
        self._victims: dict[int, VictimTrack] = {}
        self._victims_json: dict[str, Any] | None = None
        self._t_victims_json = 0.0
        self._clients: set[Client] = set()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._wake_pending = False
        self._vitals_wanted: dict[int, float] = {}  # victim id -> monotonic time last asked for
        self._vitals: dict[int, tuple[float, float, dict[str, Any]]] = {}  # id -> (monotonic, t_s, debug)

    # -- publishing side (any thread) -------------------------------------------------------

    def publish(self, result: Any, pipeline: Any | None = None) -> int:
        """Record a ``FrameResult`` of ``pipeline``; return its sequence number."""
        events: list[dict[str, Any]] = []
        now = time.time()
        with self._lock:
            if pipeline is not self.pipeline:
                events.append(self._new_session(pipeline))
            pub = self._store(result.frame, result, now)
            for victim in getattr(result, "victims", ()) or ():
                self._track_victim(clean_json(victim.to_dict()), pub)
            for alarm in getattr(result, "new_alarms", ()) or ():
                events.append({"type": "alarm", "alarm": clean_json(alarm.to_dict())})
            refresh_victims = pipeline is not None and (
                bool(events) or now - self._t_victims_json >= self._victims_every_s)
            wanted = dict(self._vitals_wanted) if pipeline is not None else {}
            if self.status != "running":
                self.status, self.detail = "running", ""
                events.append(self.status_event())
        # The pipeline is read here, in the thread that runs it, so the server thread never
        # sees its state half-changed; the lock is not held meanwhile.
        if refresh_victims:
            self._refresh_victims_json(pipeline, now)
        if wanted:
            self._refresh_vitals(pipeline, pub, wanted)
        self._wake(events)
        return pub.seq

    def publish_frame(self, frame: Frame) -> int:
        """Record a bare frame (a view-only console, no pipeline)."""
        events: list[dict[str, Any]] = []
        with self._lock:
            if self.pipeline is not None:
                events.append(self._new_session(None))
            pub = self._store(frame, None, time.time())
            if self.status != "running":
                self.status, self.detail = "running", ""
                events.append(self.status_event())
        self._wake(events)
        return pub.seq

    def set_status(self, status: str, detail: str = "") -> None:
        if status not in STATUSES:
            raise ConfigError(f"status must be one of {STATUSES}, got {status!r}")
        with self._lock:
            self.status, self.detail = status, str(detail)
            event = self.status_event()
            pipeline = self.pipeline
        if pipeline is not None and status == "ended":
            self._refresh_victims_json(pipeline, time.time())
        self._wake([event])

    def refresh_victims(self) -> None:
        """Re-read ``victims_json()`` now (call from the pipeline thread, e.g. after ``close()``)."""
        pipeline = self.pipeline
        if pipeline is not None:
            self._refresh_victims_json(pipeline, time.time())
        self._wake([])

    def _store(self, frame: Frame, result: Any | None, now: float) -> Published:
        if not isinstance(frame, Frame):
            raise TypeError(f"publish needs a thermscout Frame, got {type(frame).__name__}")
        self._seq += 1
        pub = Published(self._seq, frame, result, self.session, now)
        if self._t_last is not None and now > self._t_last:
            rate = 1.0 / (now - self._t_last)
            self.fps_in = rate if self.fps_in == 0.0 else 0.9 * self.fps_in + 0.1 * rate
        self._t_last = now
        self.latest = pub
        self._recent.append(pub)
        return pub

    def _new_session(self, pipeline: Any | None) -> dict[str, Any]:
        self.pipeline = pipeline
        self.session += 1
        self._victims.clear()
        self._vitals.clear()
        self._vitals_wanted.clear()
        self._victims_json = None
        self.victims_version += 1
        self._recent.clear()
        self.latest = None
        self.fps_in = 0.0
        self._t_last = None
        out_dir = getattr(pipeline, "out_dir", None)
        if out_dir is not None:
            self.out_dir = Path(out_dir)
        return {"type": "session", "session": self.session}

    def _track_victim(self, entry: dict[str, Any], pub: Published) -> None:
        vid = int(entry["id"])
        track = self._victims.get(vid)
        if track is None:
            track = VictimTrack(entry, deque(maxlen=self._trend_points))
            self._victims[vid] = track
        track.entry = entry
        box = entry.get("box")
        if box is not None and len(box) == 4:
            track.frame, track.box_xywh, track.seq = pub.frame, tuple(float(b) for b in box), pub.seq
        bpm = entry.get("bpm")
        t_s = float(pub.frame.t_s)
        if bpm is not None and (not track.trend or t_s - track.trend[-1][0] >= self._trend_dt_s):
            track.trend.append((t_s, float(bpm)))
        self.victims_version += 1

    def _refresh_vitals(self, pipeline: Any, pub: Published, wanted: dict[int, float]) -> None:
        """Ask the pipeline for the debug arrays of victims a page is looking at (figures 7-9)."""
        now = time.monotonic()
        for vid, t_asked in wanted.items():
            if now - t_asked > self._vitals_interest_s:
                with self._lock:
                    self._vitals_wanted.pop(vid, None)
                continue
            got = self._vitals.get(vid)
            if got is not None and now - got[0] < self._vitals_every_s:
                continue
            try:
                debug = pipeline.vitals_debug(vid)
            except Exception as err:  # a pipeline bug must not stop the stream
                log.warning("vitals_debug(%d) failed: %s", vid, err)
                debug = None
            if debug:
                with self._lock:
                    if self.pipeline is pipeline:
                        self._vitals[vid] = (now, float(pub.frame.t_s), debug)

    def _refresh_victims_json(self, pipeline: Any, now: float) -> None:
        try:
            data = clean_json(pipeline.victims_json())
        except Exception as err:  # a pipeline bug must not stop the stream; show it in the log
            log.warning("victims_json() failed: %s", err)
            return
        with self._lock:
            if self.pipeline is pipeline:
                self._victims_json = data
                self._t_victims_json = now
                self.victims_version += 1

    # -- reading side (server thread) -------------------------------------------------------

    def frame_by_seq(self, seq: int | None) -> Published | None:
        """The published frame ``seq`` if still kept, else the latest."""
        with self._lock:
            if seq is not None:
                for pub in reversed(self._recent):
                    if pub.seq == seq:
                        return pub
            return self.latest

    def victims_json(self) -> dict[str, Any]:
        with self._lock:
            if self._victims_json is not None:
                return self._victims_json
            return {"victims": [dict(t.entry) for t in self._victims.values()]}

    def victims_payload(self) -> list[dict[str, Any]]:
        """The victims list for the page: victims.json entries plus trend points."""
        with self._lock:
            items = victims_list(self.victims_json())
            out = []
            for entry in items:
                vid = int(entry.get("id", -1))
                track = self._victims.get(vid)
                item = dict(entry)
                item["trend"] = [[t, b] for t, b in track.trend] if track else []
                item["has_thumb"] = bool(track and track.frame is not None)
                out.append(item)
            return out

    def want_vitals(self, victim_id: int) -> None:
        """Note that a page shows figures 7-9 of ``victim_id`` (kept fresh for a few seconds)."""
        with self._lock:
            self._vitals_wanted[int(victim_id)] = time.monotonic()
            if self.status == "ended" and self.pipeline is not None and int(victim_id) not in self._vitals:
                # Nothing runs the pipeline any more, so reading it from here is safe.
                latest = self.latest
                try:
                    debug = self.pipeline.vitals_debug(int(victim_id))
                except Exception as err:  # a closed or failing pipeline: no figures, no crash
                    log.warning("vitals_debug(%d) failed: %s", victim_id, err)
                    debug = None
                if debug:
                    t_s = float(latest.frame.t_s) if latest is not None else 0.0
                    self._vitals[int(victim_id)] = (time.monotonic(), t_s, debug)

    def vitals(self, victim_id: int) -> tuple[float, dict[str, Any]] | None:
        """(t_s, debug dict) of the last figures 7-9 data of ``victim_id``, or None."""
        with self._lock:
            got = self._vitals.get(int(victim_id))
            return None if got is None else (got[1], got[2])

    def victim_track(self, victim_id: int) -> VictimTrack | None:
        with self._lock:
            return self._victims.get(victim_id)

    def note_ack(self, alarm_id: int, acked_at: Any) -> None:
        """Tell every open page that an alarm was acknowledged."""
        self._wake([{"type": "ack", "id": alarm_id, "acked_at": acked_at}])

    def status_event(self) -> dict[str, Any]:
        return {"type": "status", "status": self.status, "detail": self.detail, "session": self.session}

    def hello(self) -> dict[str, Any]:
        with self._lock:
            latest = self.latest
            return {
                "type": "hello",
                "boot": self.boot,
                "session": self.session,
                "status": self.status,
                "detail": self.detail,
                "palette": self.palette,
                "has_pipeline": self.pipeline is not None,
                "size": None if latest is None else [latest.frame.shape[1], latest.frame.shape[0]],
            }

    # -- clients and wake-ups ---------------------------------------------------------------

    def attach_loop(self, loop: asyncio.AbstractEventLoop | None) -> None:
        with self._lock:
            self._loop = loop
            self._wake_pending = False

    def add_client(self, client: Client) -> None:
        with self._lock:
            self._clients.add(client)

    def remove_client(self, client: Client) -> None:
        with self._lock:
            self._clients.discard(client)

    @property
    def n_clients(self) -> int:
        with self._lock:
            return len(self._clients)

    def _wake(self, events: list[dict[str, Any]]) -> None:
        """Queue ``events`` for every client and wake their senders (coalesced, never blocks)."""
        with self._lock:
            for client in self._clients:
                client.events.extend(events)
            loop = self._loop
            if loop is None or self._wake_pending:
                return
            self._wake_pending = True
        try:
            loop.call_soon_threadsafe(self._wake_all)
        except RuntimeError:  # loop closed while stopping
            with self._lock:
                self._wake_pending = False

    def _wake_all(self) -> None:
        with self._lock:
            self._wake_pending = False
            clients = list(self._clients)
        for client in clients:
            # A page with no credit left is not woken for frames (it wakes itself when it
            # returns one); pending events always wake it.
            if client.credits > 0 or client.events or client.probe_dirty:
                client.wake.set()
