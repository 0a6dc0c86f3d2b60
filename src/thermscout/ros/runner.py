"""Running the nodes as programs: signals, the master, the node, and clean shutdown."""

from __future__ import annotations

import contextlib
import logging
import signal
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

from thermscout.ros.master import configure_env, ensure_master
from thermscout.ros.node import MasterWatch, init_node, shutdown_node
from thermscout.types import Frame

log = logging.getLogger(__name__)


@contextlib.contextmanager
def stop_on_signals() -> Iterator[threading.Event]:
    """An Event set by the first SIGINT/SIGTERM; a second one raises KeyboardInterrupt.

    Outside the main thread (where signals cannot be caught) the Event is only set by callers.
    """
    stop = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handler(signum: int, _frame: Any) -> None:
        if stop.is_set():
            raise KeyboardInterrupt
        log.info("%s: finishing (again to abort)", signal.Signals(signum).name)
        stop.set()

    previous = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield stop
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def run_search_module(frames: Iterable[Frame], *, rate_hz: float | None, uri: str | None = None,
                      ambient_c: float | None = None, frame_id: str = "thermal_camera",
                      hfov_deg: float | None = None, wait_subscribers_s: float = 0.0,
                      node_name: str = "thermscout_search_module",
                      stop: threading.Event | None = None, replay: bool = False,
                      odom_from_truth: bool = False) -> int:
    """Publish ``frames`` as the search module node; the number published."""
    from thermscout.ros.search_module import SearchModule

    uri = configure_env(uri)
    init_node(node_name, uri=uri)
    watch = MasterWatch(uri).start()
    module = SearchModule(frame_id=frame_id, ambient_c=ambient_c, hfov_deg=hfov_deg,
                          odom_from_truth=odom_from_truth)
    try:
        if wait_subscribers_s > 0 and not module.wait_for_subscribers(timeout_s=wait_subscribers_s):
            log.warning("nobody subscribed to %s within %g s; publishing anyway",
                        module.topics.image, wait_subscribers_s)
        with contextlib.ExitStack() as stack:
            if stop is None:
                stop = stack.enter_context(stop_on_signals())
            n = module.run(frames, rate_hz=rate_hz, stop=stop, stamp_from_frames=replay)
        log.info("search module published %d images", n)
        return n
    finally:
        module.close()
        watch.stop()
        shutdown_node("search module done")


def run_station(out_dir: str | Path, *, uri: str | None = None, start_master: bool = False,
                ros_home: str | Path | None = None, fps: float | None = None, mode: str = "auto",
                config: Any = None, mcap_path: str | Path | None = None, console: Any = None,
                palette: str = "iron", queue_s: float = 2.0, stop: threading.Event | None = None,
                until: Callable[[Any], bool] | None = None,
                node_name: str = "thermscout_station") -> Any:
    """Run the processing station until a signal, ``stop``, or ``until(station)`` is true.

    Returns the Station (closed: report, victims.json and ros_stream.json written).
    """
    from thermscout.ros.mcap_out import McapResults
    from thermscout.ros.station import Station

    uri = configure_env(uri, ros_home=ros_home)
    hosted = ensure_master(uri, start=start_master, ros_home=ros_home)
    mcap = None
    watch = None
    station = None
    try:
        init_node(node_name, uri=uri)
        watch = MasterWatch(uri, hosted=hosted).start()
        mcap = McapResults(mcap_path) if mcap_path else None
        station = Station(out_dir, fps=fps, mode=mode, config=config, palette=palette,
                          queue_s=queue_s, mcap=mcap, console=console)
        log.info("station listening on %s (master %s); results in %s", station.topics.image,
                 uri, out_dir)
        with contextlib.ExitStack() as stack:
            if stop is None:
                stop = stack.enter_context(stop_on_signals())
            while not stop.is_set():
                station.spin_once(0.1)
                if until is not None and until(station):
                    break
        return station
    finally:
        if station is not None:
            if watch is not None:
                station.stats.master_restarts = watch.restarts
            station.close()
            log.info("station stopped: %s", station.stats.to_dict())
        if mcap is not None:
            mcap.close()
        if watch is not None:
            watch.stop()
        shutdown_node("station done")
        if hosted is not None:
            time.sleep(0.05)
            hosted.stop()
