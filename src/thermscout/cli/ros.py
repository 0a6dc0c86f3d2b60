"""``thermscout ros ...``: the search module and processing station as ROS 1 nodes.

Nothing here imports rospy at parse time; without ROS the commands fail with one line.
"""

from __future__ import annotations

import argparse
import itertools
import logging
from pathlib import Path
from typing import Any

from thermscout.cli.common import (
    add_pose_args,
    add_source_options,
    calib_from_args,
    ground_from_args,
    open_from_args,
)
from thermscout.errors import ConfigError
from thermscout.types import Frame

log = logging.getLogger("thermscout")

MODES = ("auto", "still", "moving", "single")


def register(subparsers: argparse._SubParsersAction, source_parent: argparse.ArgumentParser) -> None:
    p = subparsers.add_parser("ros", help="run the search module / processing station as ROS nodes",
                              description="The robot's search module and the processing station "
                              "as ROS 1 nodes (paper 000 §II-A), and offline bag processing.")
    sub = p.add_subparsers(dest="ros_command", metavar="ROS_COMMAND")
    p.set_defaults(func=lambda _a: (p.print_help(), 2)[1])

    sm = sub.add_parser(
        "search-module", help="publish a thermal source on /thermal/* (the robot's node)",
        description="Publish SOURCE as /thermal/image_raw (mono16 centikelvin when radiometric, "
        "else mono8), /thermal/camera_info and /thermal/ambient_temperature.",
    )
    sm.add_argument("source", metavar="SOURCE",
                    help="any thermscout source (camera cam:N, recording, bag), or synth:SCENARIO")
    add_source_options(sm)
    sm.add_argument("--rate", type=float, default=None, metavar="HZ",
                    help="publication rate (default: the source's fps; a live camera paces itself)")
    sm.add_argument("--ambient-c", type=float, default=None, metavar="C",
                    help="the module thermometer's ambient temperature, Celsius")
    sm.add_argument("--frame-id", default="thermal_camera", help="header frame_id")
    sm.add_argument("--hfov-deg", type=float, default=None,
                    help="horizontal field of view, for camera_info (default: uncalibrated)")
    sm.add_argument("--loop", action="store_true", help="replay a recording forever")
    sm.add_argument("--max-frames", type=int, default=None, metavar="N",
                    help="stop after N images (a synth scene is generated with N frames)")
    sm.add_argument("--wait-subscribers", type=float, default=0.0, metavar="S",
                    help="wait up to S seconds for a subscriber before the first image")
    sm.add_argument("--master", default=None, metavar="URI", help="ROS master (default $ROS_MASTER_URI)")
    sm.add_argument("--seed", type=int, default=0, help="seed of a synth:SCENARIO source")
    sm.add_argument("--publish-odom", action="store_true",
                    help="synth:SCENARIO only: publish /odom from the scene's camera motion")
    sm.set_defaults(func=_search_module)

    st = sub.add_parser(
        "station", help="run the processing station node until interrupted",
        description="Subscribe to /thermal/* and /odom, run the scan pipeline, publish "
        "/thermscout/{image_color,victims,alarms,markers}, write OUT like `thermscout scan`.",
    )
    _station_options(st)
    add_pose_args(st)
    st.add_argument("--start-master", action="store_true",
                    help="start a ROS master when none answers (the station hosts it)")
    st.add_argument("--master", default=None, metavar="URI", help="ROS master (default $ROS_MASTER_URI)")
    st.add_argument("--ros-home", default=None, help="ROS_HOME for logs (default $ROS_HOME or ~/.ros)")
    st.add_argument("--fps", type=float, default=None,
                    help="frame rate of the images (default: from their stamps)")
    st.add_argument("--console", default=None, metavar="[HOST:]PORT",
                    help="serve the operator console beside the station")
    st.add_argument("--console-token", default=None, help="access token of the console")
    st.add_argument("--queue-s", type=float, default=2.0, metavar="S",
                    help="seconds of images held while the pipeline is busy (default 2)")
    st.set_defaults(func=_station)

    dm = sub.add_parser(
        "demo", help="master + search module replaying a synthetic scene + station",
        description="Start a master, a search module replaying the scene and the station; stop "
        "them all after the scene. Watch with: rostopic echo /thermscout/alarms",
    )
    _station_options(dm)
    dm.add_argument("--scenario", default="victim-rubble", help="synthetic scene (default victim-rubble)")
    dm.add_argument("--frames", type=int, default=None, help="number of frames (default: the preset's)")
    dm.add_argument("--seed", type=int, default=0)
    dm.add_argument("--port", type=int, default=None, help="master port (default: a free one)")
    dm.add_argument("--console", default=None, metavar="[HOST:]PORT", help="serve the operator console")
    add_pose_args(dm)
    dm.set_defaults(func=_demo)

    bg = sub.add_parser(
        "bag", parents=[source_parent],
        help="process a recorded bag offline (ROS 1 .bag, ROS 2 .db3/.mcap) like the station",
        description="Run the station's processing on a recorded bag without a master; robot "
        "motion comes from the bag's odometry topic when it has one.",
    )
    _station_options(bg)
    add_pose_args(bg)
    bg.add_argument("--odom-topic", default="/odom", help="nav_msgs/Odometry topic in the bag")
    bg.set_defaults(func=_bag)

    mp = sub.add_parser("msg-path", help="print the directory to put on PYTHONPATH for thermscout_msgs")
    mp.set_defaults(func=_msg_path)


def _station_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--mode", choices=MODES, default="auto", help="detection mode (default auto)")
    p.add_argument("--mcap", default=None, type=Path, metavar="OUT.mcap",
                   help="also write images and victims as ROS 2 messages to an MCAP file")
    p.add_argument("--palette", default="iron", help="false-colour palette of image_color")


def _require(*, need_master: bool = False) -> None:
    from thermscout.ros import require_ros

    require_ros(need_master=need_master)


def _frames_of(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    """(frames iterator factory, fps, live) of the search module's SOURCE."""
    if args.source.startswith("synth:"):
        from thermscout.synth import generate

        scene = generate(args.source[len("synth:"):], seed=args.seed, fps=args.fps,
                         frames=args.max_frames)
        return scene.frames, float(scene.fps), False
    src = open_from_args(args)
    unused = [src]  # the first replay reads it; --loop reopens SOURCE for each further one

    def frames():  # type: ignore[no-untyped-def]
        with unused.pop() if unused else open_from_args(args) as s:
            yield from itertools.islice(s, args.max_frames)

    return frames, float(src.fps), bool(src.live)


def _search_module(args: argparse.Namespace) -> int:
    _require()
    from thermscout.ros.runner import run_search_module

    if args.rate is not None and args.rate <= 0:
        raise ConfigError(f"--rate must be positive, got {args.rate}")
    if args.publish_odom and not args.source.startswith("synth:"):
        raise ConfigError("--publish-odom needs a synth:SCENARIO source (a robot has its own /odom)")
    if args.max_frames is not None and args.max_frames <= 0:
        raise ConfigError(f"--max-frames must be positive, got {args.max_frames}")
    make, fps, live = _frames_of(args)
    rate = args.rate if args.rate is not None else (None if live else fps)

    def stream():  # type: ignore[no-untyped-def]
        index = 0
        while True:
            n = 0
            for f in make():
                n += 1
                if args.loop:  # keep indices and times rising across replays
                    f = Frame(f.data, index / fps, f.units, index, f.calib, f.meta)
                index += 1
                yield f
            if not args.loop or n == 0:
                return

    run_search_module(stream(), rate_hz=rate, uri=args.master, ambient_c=args.ambient_c,
                      frame_id=args.frame_id, hfov_deg=args.hfov_deg,
                      wait_subscribers_s=args.wait_subscribers, replay=not live,
                      odom_from_truth=args.publish_odom)
    return 0


def _console(spec: str | None, token: str | None = None):  # type: ignore[no-untyped-def]
    if spec is None:
        return None
    from thermscout.web import ConsoleServer

    host, _, port = spec.rpartition(":")
    try:
        port_n = int(port)
    except ValueError as err:
        raise ConfigError(f"--console wants [HOST:]PORT, got {spec!r}") from err
    srv = ConsoleServer(host=host or "127.0.0.1", port=port_n, token=token)
    srv.start()
    print(f"console: {srv.url}", flush=True)
    return srv


def _station(args: argparse.Namespace) -> int:
    _require(need_master=args.start_master)
    from thermscout.ros.runner import run_station

    console = _console(args.console, args.console_token)
    try:
        station = run_station(args.out, uri=args.master, start_master=args.start_master,
                              ros_home=args.ros_home, fps=args.fps, mode=args.mode,
                              mcap_path=args.mcap, console=console, palette=args.palette,
                              queue_s=args.queue_s, config=_pose_config(args))
    finally:
        if console is not None:
            console.stop()
    _print_summary(args.out, station)
    return 0


def _print_summary(out: Path, station) -> None:  # type: ignore[no-untyped-def]
    s = station.stats
    print(f"{s.processed} images processed ({s.dropped} dropped, {s.out_of_order} out of order, "
          f"{s.malformed} malformed), {station.alarms_published} alarms; results in {out}")


def _demo(args: argparse.Namespace) -> int:
    _require(need_master=True)
    from thermscout.ros.demo import run_demo

    console = _console(args.console)
    try:
        station = run_demo(args.out, scenario=args.scenario, frames=args.frames, seed=args.seed,
                           port=args.port, mode=args.mode, mcap_path=args.mcap,
                           palette=args.palette, console=console, config=_pose_config(args))
    finally:
        if console is not None:
            console.stop()
    _print_summary(args.out, station)
    return 0


def _bag(args: argparse.Namespace) -> int:
    from thermscout.ros.offline import process_bag

    result = process_bag(args.source, out_dir=args.out, fps=args.fps, units=args.units,
                         topic=args.topic, mode=args.mode, mcap_path=args.mcap,
                         palette=args.palette, odom_topic=args.odom_topic, config=_pose_config(args),
                         calib=calib_from_args(args))
    print(f"{result['processed']} images processed, {result['alarms']} alarms "
          f"({result['moving_frames']} moving by odometry); results in {args.out}")
    return 0


def _pose_config(args: argparse.Namespace) -> dict[str, Any] | None:
    """ScanConfig options of a camera pose (a scale prior), or None."""
    ground = ground_from_args(args)
    return None if ground is None else {"detector": {"ground": ground}}


def _msg_path(_args: argparse.Namespace) -> int:
    from thermscout.ros.genmsg import GEN_DIR

    print(GEN_DIR)
    return 0
