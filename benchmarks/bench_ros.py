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
    """Keeps (image stamp, arrival) of every victims message, both on this process's ROS clock."""

    def __init__(self) -> None:
        import rospy

        from thermscout.ros.msgs import VictimArray

        self.lock = threading.Lock()
        self.rows: list[tuple[float, float]] = []
        self.sub = rospy.Subscriber("/thermscout/victims", VictimArray, self._on, queue_size=5000,
                                    tcp_nodelay=True)

    def _on(self, msg) -> None:  # type: ignore[no-untyped-def]
        import rospy

        now = rospy.Time.now().to_sec()
        with self.lock:
            self.rows.append((msg.header.stamp.to_sec(), now))

    def count(self) -> int:
        with self.lock:
            return len(self.rows)

    def between(self, t0: float, t1: float) -> np.ndarray:
        """(stamp, arrival) rows of images stamped in [t0, t1]."""
        with self.lock:
            rows = [r for r in self.rows if t0 <= r[0] <= t1]
        return np.asarray(rows, dtype=np.float64).reshape(-1, 2)

    def settle(self, *, quiet_s: float = 2.0, timeout_s: float = 120.0) -> None:
        """Wait until no victims message came for ``quiet_s`` (the peer's backlog is done)."""
        last, since, start = -1, time.monotonic(), time.monotonic()
        while time.monotonic() - since < quiet_s and time.monotonic() - start < timeout_s:
            time.sleep(0.1)
            n = self.count()
            if n != last:
                last, since = n, time.monotonic()


def run_peer(cmd: list[str], module, collector: Collector, frames: list, seconds: float,  # type: ignore[no-untyped-def]
             env: dict[str, str]) -> dict[str, float]:
    import rospy

    proc = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        if not module.wait_for_subscribers(timeout_s=120):
            raise RuntimeError(f"peer never subscribed: {' '.join(cmd)}")
        # warm-up: images at 5 Hz until results come back (connections made, pipeline warm)
        n0, deadline, i = collector.count(), time.monotonic() + 120, 0
        while collector.count() < n0 + 10 and time.monotonic() < deadline:
            module.publish(frames[i % len(frames)], stamp=rospy.Time.now())
            i += 1
            time.sleep(0.2)
        collector.settle()
        # latency at 30 Hz
        n = int(seconds * 30)
        t0 = rospy.Time.now().to_sec()
        module.run([frames[k % len(frames)] for k in range(n)], rate_hz=30.0)
        t1 = rospy.Time.now().to_sec()
        collector.settle()
        rows = collector.between(t0, t1)
        lat = (rows[:, 1] - rows[:, 0]) * 1e3
        # sustained: images as fast as this process can publish them, for `seconds`
        b0 = rospy.Time.now().to_sec()
        burst, w0 = 0, time.monotonic()
        while time.monotonic() - w0 < seconds:
            module.publish(frames[burst % len(frames)], stamp=rospy.Time.now())
            burst += 1
            time.sleep(0.001)
        b1 = rospy.Time.now().to_sec()
        collector.settle()
        got = collector.between(b0, b1)
        span_s = float(got[:, 1].max() - got[:, 1].min()) if len(got) > 1 else float("nan")
        pct = (lambda q: float(np.percentile(lat, q))) if lat.size else (lambda q: float("nan"))
        return {"sent": n, "received": int(lat.size), "p50": pct(50), "p95": pct(95),
                "p99": pct(99), "burst_sent_hz": burst / (b1 - b0),
                "sustained_hz": (len(got) - 1) / span_s if len(got) > 1 else 0.0}
    finally:
        proc.terminate()  # the station finishes cleanly on SIGTERM (report, ros_stream.json)
        try:
            proc.wait(120)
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
