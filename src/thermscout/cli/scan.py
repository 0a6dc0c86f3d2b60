"""``thermscout scan SOURCE --out OUT`` and ``thermscout scan --demo --out OUT``: the victim search.

Frames are read in a thread and handed over through a small queue, so a stalled source is noticed
(``--stall-timeout``) and Ctrl-C / SIGTERM are honoured between frames even while a read blocks;
every way out (end, stall, source error, signal) closes the pipeline, which writes the report.
"""

from __future__ import annotations

import argparse
import logging
import queue
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from thermscout.cli.common import (
    StopSignals,
    add_pose_args,
    add_source_options,
    ground_from_args,
    open_from_args,
    progress,
)
from thermscout.errors import ConfigError, FrameError, SourceError, ThermscoutError
from thermscout.radiometry.palette import PALETTES
from thermscout.types import Frame

log = logging.getLogger("thermscout.scan")

DEMO_SCENE = "victim-rubble"
_END = object()


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    # Own parser (not the shared parent): SOURCE is optional with --demo.
    p = sub.add_parser("scan", help="search a recording or live stream for victims; alarms, database, report")
    p.add_argument("source", metavar="SOURCE", nargs="?", default=None,
                   help="frames: a directory, video, .tif/.npy/.npz, FLIR .jpg, ROS bag, or cam:N")
    add_source_options(p)
    p.add_argument("--out", required=True, help="output directory (events.sqlite, clips/, report.html, victims.json)")
    p.add_argument("--demo", action="store_true", help=f"scan a built-in synthetic '{DEMO_SCENE}' scene")
    p.add_argument("--seed", type=int, default=0, help="random seed of the --demo scene")
    p.add_argument("--frames", type=int, default=None, help="with --demo: number of frames (default: the preset's)")
    p.add_argument("--mode", choices=("auto", "still", "moving"), default="auto",
                   help="detection mode: still camera (differencing), moving (optical flow), or auto")
    p.add_argument("--realtime", action="store_true",
                   help="pace a recording at its fps, dropping frames when the pipeline falls behind")
    p.add_argument("--stall-timeout", type=float, default=None, metavar="S",
                   help="finish when no frame arrives for S seconds (default 10 for recordings, never for live)")
    p.add_argument("--no-clips", action="store_true", help="do not record alarm clips")
    p.add_argument("--palette", choices=PALETTES, default="iron", help="false-colour palette of clips and thumbnails")
    add_pose_args(p)
    p.set_defaults(func=run)


def _put(q: queue.Queue, item: Any, stop: threading.Event) -> bool:
    """Hand ``item`` over unless the consumer has stopped; False once it has."""
    while not stop.is_set():
        try:
            q.put(item, timeout=0.2)
            return True
        except queue.Full:
            continue
    return False


def _reader(frames: Any, q: queue.Queue, stop: threading.Event) -> None:
    try:
        for frame in frames:
            if not _put(q, frame, stop):
                return
        _put(q, _END, stop)
    except BaseException as err:  # handed to the main thread, which logs it and finishes
        _put(q, err, stop)


def _open(args: argparse.Namespace) -> tuple[Any, float, int | None, str, bool, Any]:
    """(frames iterable, fps, count, source name, live, closer)."""
    if args.demo:
        if args.source is not None:
            raise ConfigError("give either SOURCE or --demo, not both")
        from thermscout.synth import generate

        scene = generate(DEMO_SCENE, seed=args.seed, frames=args.frames, fps=args.fps)
        name = f"demo:{DEMO_SCENE} (seed {args.seed}, {scene.n_frames} frames)"
        return scene.frames(), float(scene.fps), scene.n_frames, name, False, None
    if args.source is None:
        raise ConfigError("give a SOURCE to scan, or --demo")
    if args.frames is not None:
        raise ConfigError("--frames only applies to --demo")
    src = open_from_args(args)
    try:
        src.require_temperatures()
    except SourceError:
        src.close()
        raise
    return src, float(src.fps), src.count, str(args.source), bool(src.live), src


def run(args: argparse.Namespace) -> int:
    from thermscout.scan import ScanPipeline

    if args.stall_timeout is not None and args.stall_timeout < 0:
        raise ConfigError(f"--stall-timeout must be >= 0, got {args.stall_timeout}")
    frames, fps, count, name, live, src = _open(args)
    stall_s = args.stall_timeout if args.stall_timeout is not None else (0.0 if live else 10.0)
    config: dict[str, Any] = {"clips": not args.no_clips, "palette": args.palette}
    ground = ground_from_args(args)
    if ground is not None:
        config["detector"] = {"ground": ground}
    try:
        pipeline = ScanPipeline(Path(args.out), fps=fps, mode=args.mode, config=config, source=name)
    except BaseException:
        if src is not None:
            src.close()
        raise
    try:
        summary = scan_frames(pipeline, frames, count=count, live=live, source=src, stall_s=stall_s,
                              realtime=args.realtime)
    finally:
        pipeline.store.close()
        if src is not None:
            try:
                src.close()
            except (SourceError, OSError) as err:
                log.debug("closing the source: %s", err)
    print(summary.table())
    print(f"report: {summary.report}\nvictims: {summary.victims_json}\nevents: {pipeline.store.path}")
    sys.stdout.flush()
    return 0


def scan_frames(
    pipeline: Any,
    frames: Any,
    *,
    count: int | None = None,
    live: bool = False,
    source: Any = None,
    stall_s: float = 10.0,
    realtime: bool = False,
) -> Any:
    """Feed ``frames`` to ``pipeline`` until they end, stall for ``stall_s`` (0: never), fail, or a
    signal arrives; then close the pipeline (report, victims.json) and return its ``Summary``.

    ``source.skipped`` (frames the reader logged and skipped) is carried into the summary."""
    fps = pipeline.fps
    status = "complete"
    q: queue.Queue = queue.Queue(maxsize=8)
    reader_stop = threading.Event()
    dropped = 0
    skipped_seen = 0

    def carry_skipped() -> None:
        nonlocal skipped_seen
        n = int(getattr(source, "skipped", 0) or 0)
        if n != skipped_seen:
            pipeline.note_skipped(n - skipped_seen)
            skipped_seen = n

    with StopSignals() as stop:
        thread = threading.Thread(target=_reader, args=(frames, q, reader_stop), name="thermscout-reader", daemon=True)
        thread.start()

        def incoming() -> Iterator[Frame]:
            nonlocal status
            waited = 0.0
            while not stop.event.is_set():
                try:
                    item = q.get(timeout=0.2)
                except queue.Empty:
                    waited += 0.2
                    if stall_s and waited >= stall_s:
                        log.error("source stalled: no frame for %.1f s; finishing", waited)
                        status = "stalled"
                        return
                    continue
                waited = 0.0
                if item is _END:
                    return
                if isinstance(item, BaseException):
                    if isinstance(item, ThermscoutError | OSError):
                        log.error("source failed: %s; finishing with what was read", item)
                        status = "source-error"
                        return
                    raise item
                yield item
            status = "interrupted"
            log.warning("%s received: finishing and writing the report", stop.why or "stop")

        wall0: float | None = None
        t0 = 0.0
        try:
            for frame in progress(incoming(), total=count, desc="scan"):
                if realtime and not live:
                    if wall0 is None:
                        wall0, t0 = time.monotonic(), frame.t_s
                    lag = time.monotonic() - (wall0 + (frame.t_s - t0))
                    if lag > 1.0 / fps:  # behind by more than a frame: drop this one
                        dropped += 1
                        continue
                    if lag < 0:
                        time.sleep(-lag)
                try:
                    pipeline.process(frame)
                except FrameError as err:
                    log.warning("skipped frame %d: %s", frame.index, err)
                    pipeline.note_skipped()
                carry_skipped()
        except KeyboardInterrupt:
            status = "interrupted"
            log.warning("interrupted twice: finishing now")
        finally:
            reader_stop.set()
            # Let the reader leave the source before the caller closes it (a read that blocks
            # on a stalled live source is abandoned: the thread is a daemon).
            thread.join(timeout=2.0)
            carry_skipped()
            if dropped:
                log.info("--realtime dropped %d frames the pipeline could not keep up with", dropped)
            pipeline.dropped_frames = dropped
            summary = pipeline.close(status=status)
    return summary
