"""ROS station speed: latency from image publication to the victims message, and sustained rate.

    .venv/bin/python benchmarks/bench_ros.py [--seconds 10] [--sizes 320x256,640x512]

Starts its own ``rosmaster --core`` on a free port. This process publishes synthetic thermal
images (``victim-rubble`` scene, mono16 centikelvin) stamped at publication and subscribes to
``/thermscout/victims``; latency = arrival - stamp (one clock). Two peers, each its own process:

- **echo** (baseline): a plain node that turns every image into an empty VictimArray with the
  same header -- the same two ROS hops and (de)serialisation, no processing;
- **station**: ``thermscout ros station --fps 30``, the real pipeline.

Per size: latency p50/p95/p99 at 30 Hz, then the sustained rate when images come as fast as
this process can publish them (victims messages per second that come back).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def echo_node() -> int:
    """The baseline peer: image in, empty VictimArray with the same header out."""
    import rospy
    from sensor_msgs.msg import Image

    from thermscout.ros.msgs import VictimArray
    from thermscout.ros.node import init_node

    init_node("thermscout_bench_echo")
    pub = rospy.Publisher("/thermscout/victims", VictimArray, queue_size=30, tcp_nodelay=True)

    def on_image(msg: Image) -> None:
        out = VictimArray(frame=msg.header.seq, mode="echo")
        out.header = msg.header
        pub.publish(out)

    rospy.Subscriber("/thermal/image_raw", Image, on_image, queue_size=60, tcp_nodelay=True,
                     buff_size=2**24)
    rospy.spin()
    return 0


def scene_frames(size: tuple[int, int], n: int) -> list:
    try:
        from thermscout.synth import generate

        return list(generate("victim-rubble", seed=1, size=size, frames=n, fps=30.0).frames())
    except ImportError:  # synth not installed: a warm body with a pulse on a rubble-temperature field
        from thermscout.types import Frame, Units

        rng = np.random.default_rng(1)
        w, h = size
        out = []
        for i in range(n):
            k = np.float32(293.0) + rng.normal(0, 0.05, (h, w)).astype(np.float32)
            k[h // 3: 2 * h // 3, w // 3: w // 3 + w // 8] = 306.0 + 0.05 * np.sin(2.4 * np.pi * i / 30)
            out.append(Frame(k, i / 30, Units.KELVIN, i))
        return out


class Collector:
    def __init__(self) -> None:
        import rospy

        from thermscout.ros.msgs import VictimArray

        self.lock = threading.Lock()
        self.lat_ms: list[float] = []
        self.sub = rospy.Subscriber("/thermscout/victims", VictimArray, self._on, queue_size=1000,
                                    tcp_nodelay=True)

    def _on(self, msg) -> None:  # type: ignore[no-untyped-def]
        import rospy

        dt = (rospy.Time.now() - msg.header.stamp).to_sec() * 1e3
        with self.lock:
            self.lat_ms.append(dt)

    def take(self) -> list[float]:
        with self.lock:
            out, self.lat_ms = self.lat_ms, []
        return out


def run_peer(cmd: list[str], module, collector: Collector, frames: list, seconds: float,  # type: ignore[no-untyped-def]
             env: dict[str, str]) -> dict[str, float]:
    import rospy

    proc = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        if not module.wait_for_subscribers(timeout_s=60):
            raise RuntimeError(f"peer never subscribed: {' '.join(cmd)}")
        deadline = time.monotonic() + 60
        while collector.sub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        # warm-up: a second of images, results discarded
        n_warm = 30
        module.run(frames[:n_warm], rate_hz=30.0)
        time.sleep(1.0)
        collector.take()
        n = int(seconds * 30)
        seq = [frames[i % len(frames)] for i in range(n)]
        module.run(seq, rate_hz=30.0)
        time.sleep(1.0)
        lat = np.asarray(collector.take())
        # sustained: as fast as we can publish for `seconds`
        t0 = time.monotonic()
        burst = 0
        while time.monotonic() - t0 < seconds:
            module.publish(frames[burst % len(frames)], stamp=rospy.Time.now())
            burst += 1
            time.sleep(0.001)
        pub_s = time.monotonic() - t0
        got = 0
        last_n, quiet_since = -1, time.monotonic()
        while time.monotonic() - quiet_since < 1.5:  # wait for the backlog to settle
            time.sleep(0.1)
            with collector.lock:
                cur = len(collector.lat_ms)
            if cur != last_n:
                last_n, quiet_since = cur, time.monotonic()
        t_end = time.monotonic() - 1.5
        got = len(collector.take())
        return {
            "sent": n, "received": int(lat.size),
            "p50": float(np.percentile(lat, 50)) if lat.size else float("nan"),
            "p95": float(np.percentile(lat, 95)) if lat.size else float("nan"),
            "p99": float(np.percentile(lat, 99)) if lat.size else float("nan"),
            "burst_sent_hz": burst / pub_s, "sustained_hz": got / max(t_end - t0, 1e-9),
        }
    finally:
        proc.terminate()  # the station finishes cleanly on SIGTERM (report, ros_stream.json)
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--sizes", default="320x256,640x512")
    ap.add_argument("--peers", default="echo,station", help="which peers to run (default both)")
    ap.add_argument("--echo-node", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.echo_node:
        return echo_node()

    from thermscout.ros.master import Master, configure_env
    from thermscout.ros.node import init_node
    from thermscout.ros.search_module import SearchModule

    home = tempfile.mkdtemp(prefix="bench-ros-")
    with Master(ros_home=home) as master:
        configure_env(master.uri, ros_home=home)
        init_node("thermscout_bench")
        env = dict(os.environ)
        module = SearchModule(queue_size=1000)
        collector = Collector()
        rows = []
        for spec in args.sizes.split(","):
            w, h = (int(v) for v in spec.lower().split("x"))
            frames = scene_frames((w, h), 150)
            res = {}
            if "echo" in args.peers:
                res["echo"] = run_peer([sys.executable, __file__, "--echo-node"], module,
                                       collector, frames, args.seconds, env)
            if "station" in args.peers:
                out = Path(tempfile.mkdtemp(prefix="bench-station-"))
                res["station"] = run_peer([sys.executable, "-m", "thermscout.cli", "ros",
                                           "station", "--out", str(out), "--fps", "30"],
                                          module, collector, frames, args.seconds, env)
                stream = json.loads((out / "ros_stream.json").read_text())
                res["station"]["ms_per_image"] = stream.get("ms_per_image", {})
            rows.append((spec, res))
    print(f"\nROS latency image -> /thermscout/victims at 30 Hz, {args.seconds:g} s per run "
          f"({os.cpu_count()} cores); sustained = victims msgs/s with images sent flat out")
    print(f"{'size':>8} {'peer':>8} {'recv/sent':>10} {'p50 ms':>8} {'p95 ms':>8} {'p99 ms':>8} "
          f"{'sent Hz':>8} {'sust. Hz':>9}")
    for spec, res in rows:
        for name, r in res.items():
            print(f"{spec:>8} {name:>8} {r['received']:>4}/{r['sent']:<5} {r['p50']:8.2f} "
                  f"{r['p95']:8.2f} {r['p99']:8.2f} {r['burst_sent_hz']:8.0f} {r['sustained_hz']:9.1f}")
        if "station" in res:
            parts = res["station"]["ms_per_image"]
            print(f"{spec:>8} station time per image: " + ", ".join(
                f"{k} {v:.2f} ms" for k, v in parts.items()))
        if "echo" in res and "station" in res:
            p95 = res["station"]["p95"]
            print(f"{spec:>8} station/echo p95 ratio {p95 / res['echo']['p95']:.1f}x; "
                  f"target p95 < 20 ms: {'met' if p95 < 20 else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
