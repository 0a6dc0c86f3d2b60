"""Drive a frame source through the scan pipeline into a console (``thermscout console``).

Recordings are played at their own frame rate (``speed`` times faster; 0 = as fast as
possible) and may loop; a live source that fails or ends is reopened, and the page shows
"waiting" meanwhile. Every (re)start is a new pipeline, i.e. a new scan session in the same
output folder and event database.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from thermscout.errors import FrameError, SourceError
from thermscout.io import FrameSource
from thermscout.types import Frame
from thermscout.web.server import ConsoleServer

log = logging.getLogger("thermscout.web")


def paced(frames: Iterable[Frame], *, speed: float, stop: threading.Event) -> Iterator[Frame]:
    """Yield ``frames`` no sooner than their timestamps allow (``speed`` x real time)."""
    t0_wall: float | None = None
    t0_s = 0.0
    for frame in frames:
        if stop.is_set():
            return
        if speed > 0:
            if t0_wall is None:
                t0_wall, t0_s = time.monotonic(), float(frame.t_s)
            due = t0_wall + (float(frame.t_s) - t0_s) / speed
            delay = due - time.monotonic()
            if delay > 0 and stop.wait(delay):
                return
        yield frame


def run_console(
    server: ConsoleServer,
    open_frames: Callable[[], FrameSource],
    make_pipeline: Callable[[FrameSource], Any],
    *,
    speed: float = 1.0,
    loop: bool = False,
    reconnect_s: float = 2.0,
    stop: threading.Event | None = None,
    last: list[Any] | None = None,
) -> int:
    """Feed ``server`` until the source is done (or ``stop`` is set); return frames processed.

    ``open_frames()`` opens the source (it may raise ``SourceError``); ``make_pipeline(src)``
    builds a ``ScanPipeline`` for it. The server keeps serving after this returns; the last
    pipeline (closed, its store still open for acknowledgements) is left in ``last``.
    """
    stop = stop or threading.Event()
    total = 0
    was_live = False
    previous: list[Any] = [] if last is None else last
    while not stop.is_set():
        try:
            src = open_frames()
        except SourceError as err:
            if not (loop or was_live):
                raise
            server.set_status("waiting", str(err))
            log.warning("source unavailable, retrying in %.0f s: %s", reconnect_s, err)
            stop.wait(reconnect_s)
            continue
        was_live = bool(getattr(src, "live", False))
        n, failed = _run_once(server, src, make_pipeline, speed=0.0 if was_live else speed, stop=stop,
                              previous=previous)
        total += n
        if stop.is_set():
            break
        if was_live:
            server.set_status("waiting", f"source stopped ({failed or 'no more frames'}); reconnecting")
            stop.wait(reconnect_s)
            continue
        server.set_status("ended", failed or f"{n} frames")
        if not loop:
            break
        if n == 0:  # an empty recording: do not spin
            stop.wait(reconnect_s)
    return total


def _run_once(
    server: ConsoleServer,
    src: FrameSource,
    make_pipeline: Callable[[FrameSource], Any],
    *,
    speed: float,
    stop: threading.Event,
    previous: list[Any],
) -> tuple[int, str]:
    n = 0
    failed = ""
    with src:
        pipeline = make_pipeline(src)
        try:
            for frame in paced(src, speed=speed, stop=stop):
                try:
                    result = pipeline.process(frame)
                except FrameError as err:
                    log.warning("skipped frame %d: %s", frame.index, err)
                    pipeline.note_skipped()
                    continue
                server.publish(result, pipeline)
                n += 1
                if n == 1:  # the page now shows this scan: release the previous one's database
                    while previous:
                        previous.pop().store.close()
                    previous.append(pipeline)
        except SourceError as err:  # a camera unplugged or a file cut short
            failed = str(err)
            log.warning("source failed after %d frames: %s", n, err)
        finally:
            pipeline.close(status="interrupted" if stop.is_set() else ("source-error" if failed else "complete"))
            server.refresh_victims()
            if n == 0:
                pipeline.store.close()
    return n, failed
