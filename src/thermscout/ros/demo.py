"""One-command demo: a master, a search module replaying a synthetic scene, and the station.

The search module runs as its own process (its own node, as on the robot); the station runs
in this one. Everything stops once the scene has been published and processed.
"""

from __future__ import annotations

import contextlib
import logging
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from thermscout.ros.errors import RosError
from thermscout.ros.master import Master, configure_env
from thermscout.ros.runner import run_station, stop_on_signals

log = logging.getLogger(__name__)


def search_module_command(source: str, uri: str, *, seed: int = 0, frames: int | None = None,
                          wait_subscribers_s: float = 30.0, extra: list[str] | None = None) -> list[str]:
    cmd = [sys.executable, "-m", "thermscout.cli", "ros", "search-module", source,
           "--master", uri, "--seed", str(seed), "--wait-subscribers", str(wait_subscribers_s)]
    if frames is not None:
        cmd += ["--max-frames", str(frames)]
    return cmd + list(extra or [])


def run_demo(out_dir: str | Path, *, scenario: str = "victim-rubble", frames: int | None = None,
             seed: int = 0, port: int | None = None, mode: str = "auto",
             mcap_path: str | Path | None = None, palette: str = "iron", console: Any = None,
             idle_s: float = 1.0, queue_s: float = 60.0, config: Any = None) -> Any:
    """Run the demo; returns the closed Station. ``idle_s``: quiet time after the module ends;
    ``config``: the station's ScanConfig options (e.g. a camera pose).

    The station holds up to ``queue_s`` of images, so a machine slower than the scene's frame
    rate still processes all of it (later than real time) rather than dropping frames.
    """
    with contextlib.ExitStack() as stack:
        home = os.environ.get("ROS_HOME") or stack.enter_context(
            tempfile.TemporaryDirectory(prefix="thermscout-ros-"))
        master = stack.enter_context(Master(port, ros_home=home))
        configure_env(master.uri, ros_home=home)
        print(f"ROS master at {master.uri}; watch alarms with: ROS_MASTER_URI={master.uri} "
              f"PYTHONPATH={Path(__file__).resolve().parent / 'gen'} rostopic echo "
              "/thermscout/alarms", flush=True)
        log_path = Path(home) / "search_module.log"
        log_file = stack.enter_context(open(log_path, "wb"))
        proc = subprocess.Popen(
            search_module_command(f"synth:{scenario}", master.uri, seed=seed, frames=frames,
                                  extra=["--publish-odom"]),
            env=dict(os.environ), stdin=subprocess.DEVNULL, stdout=log_file, stderr=log_file,
        )
        stack.callback(_stop_process, proc)
        last = {"received": -1, "t": time.monotonic()}

        def finished(station: Any) -> bool:
            if station.stats.received != last["received"]:
                last["received"], last["t"] = station.stats.received, time.monotonic()
            return (proc.poll() is not None and station.pending() == 0
                    and time.monotonic() - last["t"] > idle_s)

        stop = stack.enter_context(stop_on_signals())
        station = run_station(out_dir, uri=master.uri, mode=mode, mcap_path=mcap_path,
                              palette=palette, console=console, queue_s=queue_s, stop=stop,
                              until=finished, config=config)
        code = proc.wait()
        err = log_path.read_text(errors="replace").strip()
        if code != 0 and not stop.is_set():
            last_line = err.splitlines()[-1] if err else f"exit code {code}"
            raise RosError(f"the search module failed: {last_line}")
        return station


def _stop_process(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(5.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
