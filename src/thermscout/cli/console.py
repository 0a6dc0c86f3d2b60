"""``thermscout console SOURCE``: scan a source and serve the operator console web page.

The page (live false colour, temperatures, victims, alarms, figures 7-9) is served on
127.0.0.1 by default; any other ``--host`` needs a token (``--token`` or a generated one,
printed with the address). The server keeps running after the source ends until Ctrl-C
(``--exit-when-done`` to quit instead).
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

from thermscout.cli.common import StopSignals, add_source_options, open_from_args
from thermscout.errors import ConfigError
from thermscout.radiometry.palette import PALETTES
from thermscout.types import Frame

log = logging.getLogger("thermscout.web")

DEMO_SCENE = "victim-rubble"


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    # Own parser (not the shared parent): SOURCE is optional with --demo.
    p = sub.add_parser("console", help="scan a source and serve the operator console (web page)")
    p.add_argument("source", metavar="SOURCE", nargs="?", default=None,
                   help="frames: a directory, video, .tif/.npy/.npz, FLIR .jpg, ROS bag, or cam:N")
    add_source_options(p)
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1; others need a token)")
    p.add_argument("--port", type=int, default=8080, help="TCP port (default 8080; 0 picks a free one)")
    p.add_argument("--token", default=None, help="access token (generated and printed when --host is not loopback)")
    p.add_argument("--palette", choices=PALETTES, default="iron", help="initial false-colour palette of the page")
    p.add_argument("--out", default="thermscout-console", help="output directory (events.sqlite, clips/, report)")
    p.add_argument("--mode", choices=("auto", "still", "moving", "single"), default="auto",
                   help="detection mode (single: unrelated still images, e.g. HIT-UAV)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="play recordings at this multiple of real time (0: as fast as possible)")
    p.add_argument("--loop", action="store_true", help="restart a recording when it ends (a new scan session each time)")
    p.add_argument("--exit-when-done", action="store_true", help="stop serving when the source ends")
    p.add_argument("--demo", action="store_true", help=f"scan a built-in synthetic '{DEMO_SCENE}' scene")
    p.add_argument("--seed", type=int, default=0, help="random seed of the --demo scene")
    p.add_argument("--frames", type=int, default=None, help="with --demo: number of frames")
    p.add_argument("--no-clips", action="store_true", help="do not record alarm clips")
    p.set_defaults(func=run)


class DemoFrames:
    """A synthetic scene with the bits of a frame source the console loop uses."""

    live = False

    def __init__(self, frames: Iterable[Frame], fps: float) -> None:
        self._frames = frames
        self.fps = fps

    def __iter__(self) -> Iterator[Frame]:
        return iter(self._frames)

    def __enter__(self) -> DemoFrames:
        return self

    def __exit__(self, *exc: Any) -> None:
        return None


def run(args: argparse.Namespace) -> int:
    from thermscout.scan import ScanPipeline

    try:
        from thermscout.web import ConsoleServer
        from thermscout.web.run import run_console
    except ImportError as err:
        raise ConfigError(f"the console needs the web extra (pip install 'thermscout[web]'): {err}") from err

    if args.speed < 0:
        raise ConfigError(f"--speed must be >= 0, got {args.speed}")
    if args.demo and args.source is not None:
        raise ConfigError("give either SOURCE or --demo, not both")
    if not args.demo and args.source is None:
        raise ConfigError("give a SOURCE to watch, or --demo")
    if args.frames is not None and not args.demo:
        raise ConfigError("--frames only applies to --demo")

    if args.demo:
        from thermscout.synth import generate

        def open_frames() -> Any:
            scene = generate(DEMO_SCENE, seed=args.seed, frames=args.frames, fps=args.fps)
            return DemoFrames(scene.frames(), float(scene.fps))

        name = f"demo:{DEMO_SCENE}"
    else:
        def open_frames() -> Any:
            return open_from_args(args)

        name = str(args.source)
    out = Path(args.out)
    config = {"clips": not args.no_clips, "palette": args.palette}

    def make_pipeline(src: Any) -> Any:
        return ScanPipeline(out, fps=float(src.fps), mode=args.mode, config=config, source=name)

    server = ConsoleServer(host=args.host, port=args.port, token=args.token, out_dir=out, palette=args.palette)
    server.start()
    print(f"thermscout console: {server.url}", flush=True)
    if server.generated_token:
        print(f"thermscout console: access token {server.token} (give it as ?token= or 'Authorization: Bearer')", flush=True)
    last: list[Any] = []
    try:
        with StopSignals() as stop:
            n = run_console(server, open_frames, make_pipeline, speed=args.speed, loop=args.loop, stop=stop.event,
                            last=last)
            print(f"thermscout console: {n} frames scanned; results in {out}", flush=True)
            if not args.exit_when_done and not stop.event.is_set():
                print("thermscout console: still serving; Ctrl-C to stop", flush=True)
                while not stop.event.wait(0.5):
                    pass
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()
        for pipeline in last:
            pipeline.store.close()
    sys.stdout.flush()
    return 0
