"""Speed of the console stream: frames/s and latency to a WebSocket client on loopback.

    .venv/bin/python benchmarks/bench_console.py [--seconds 5] [--size 320x256] [--browser]

Baseline (same process): the per-frame work of the stream alone (display mapping, hottest
point, false colour, JPEG) as frames/s. Then a real server on 127.0.0.1 with a client that
decodes every JPEG (as a page does) and returns one credit per frame:
  1. sources at 30, 60, 120 fps: delivered fps and latency (publish -> decoded at the client);
  2. source as fast as it goes (1 ms pause per frame, as a pipeline leaves the GIL free):
     delivered fps, ratio to the baseline, cost of publish();
  3. the same with a stalled client connected that never reads: the fast client and the
     publisher must not slow down (latest-frame-wins, nothing is queued for the stalled one).
--browser adds headless Chromium (/usr/bin/chromium) at 30 fps: fps and latency of the console
page, against a minimal page that only decodes and draws each frame (the browser's baseline).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import statistics
import threading
import time
from typing import Any

import cv2
import numpy as np
import websockets

from thermscout.types import Frame, Units
from thermscout.web import ConsoleServer
from thermscout.web.state import Published
from thermscout.web.view import make_view, unpack_frame


def scene_frames(size: tuple[int, int], n: int = 60) -> list[Frame]:
    """Synthetic thermal frames (synth package when present, else a noisy warm-body scene)."""
    w, h = size
    try:
        from thermscout.synth import generate

        scene = generate("surveillance-still", seed=0, frames=n, size=size)
        return list(scene.frames())
    except Exception as err:  # the synth package is optional for this benchmark
        print(f"(synth unavailable: {err}; using a generated scene)")
    rng = np.random.default_rng(0)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    out = []
    for i in range(n):
        temp = 294.0 + 2.0 * np.sin(xx / 37.0) * np.cos(yy / 23.0) + rng.normal(0, 0.05, (h, w))
        cx = (40 + 3 * i) % w
        temp[(xx - cx) ** 2 / 180 + (yy - h / 2) ** 2 / 900 < 1] = 306.0
        out.append(Frame(temp.astype(np.float32), i / 30.0, Units.KELVIN, i))
    return out


def baseline_fps(frames: list[Frame], seconds: float) -> tuple[float, float, int]:
    """(frames/s of the per-frame stream work, of cv2.imencode alone, mean JPEG bytes)."""
    n, sizes = 0, []
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        f = frames[n % len(frames)]
        view = make_view(Published(n + 1, f, None, 1, time.time()))
        sizes.append(len(view.jpeg("iron")))
        n += 1
    full = n / (time.perf_counter() - t0)
    img = cv2.applyColorMap(make_view(Published(1, frames[0], None, 1, 0.0)).img8, cv2.COLORMAP_INFERNO)
    m = 0
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds / 2:
        cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 85])
        m += 1
    return full, m / (time.perf_counter() - t0), int(statistics.mean(sizes))


class Publisher(threading.Thread):
    def __init__(self, srv: ConsoleServer, frames: list[Frame], fps: float | None) -> None:
        super().__init__(daemon=True)
        self.srv, self.frames, self.fps = srv, frames, fps
        self.stop_event = threading.Event()
        self.n = 0
        self.cost_s = 0.0

    def run(self) -> None:
        t0 = time.perf_counter()
        while not self.stop_event.is_set():
            f = self.frames[self.n % len(self.frames)]
            frame = Frame(f.data, self.n / 30.0, f.units, self.n, f.calib)
            t = time.perf_counter()
            self.srv.publish_frame(frame)
            self.cost_s += time.perf_counter() - t
            self.n += 1
            if self.fps:
                delay = t0 + self.n / self.fps - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
            else:
                time.sleep(0.001)  # a pipeline spends its time in NumPy/OpenCV, off the GIL


async def client(url: str, seconds: float, *, stalled: bool = False) -> dict[str, Any]:
    lat, n = [], 0
    async with websockets.connect(url, max_size=1 << 24) as ws:
        if stalled:  # connected, never reads, never returns a credit
            await asyncio.sleep(seconds + 1.0)
            return {}
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            msg = await ws.recv()
            if isinstance(msg, str):
                continue
            header, jpeg = unpack_frame(msg)
            cv2.imdecode(np.frombuffer(jpeg, np.uint8), cv2.IMREAD_COLOR)
            lat.append(time.time() * 1000.0 - header["t_pub_ms"])
            n += 1
            await ws.send(json.dumps({"type": "got"}))
        dt = time.perf_counter() - t0
    lat.sort()
    return {"fps": n / dt, "p50_ms": lat[len(lat) // 2], "p95_ms": lat[int(0.95 * (len(lat) - 1))],
            "max_ms": lat[-1], "n": n}


def run_stream(srv: ConsoleServer, frames: list[Frame], fps: float | None, seconds: float,
               stalled: bool = False) -> tuple[dict[str, Any], float, float]:
    url = f"ws://127.0.0.1:{srv.port}/ws"
    pub = Publisher(srv, frames, fps)

    async def go() -> dict[str, Any]:
        tasks = [client(url, seconds)]
        if stalled:
            tasks.append(client(url, seconds, stalled=True))
        return (await asyncio.gather(*tasks))[0]

    t0 = time.perf_counter()
    pub.start()
    try:
        result = asyncio.run(go())
    finally:
        pub.stop_event.set()
        pub.join()
    dt = time.perf_counter() - t0
    return result, pub.n / dt, 1e6 * pub.cost_s / max(1, pub.n)


# The least a page can do per frame (decode the JPEG, draw it, return the credit): the browser
# baseline the console page is compared with, on the same server, in the same browser.
MINIMAL_PAGE = """<canvas id=c width=640 height=512></canvas><script>
window.consoleStats = {framesDrawn: 0, latencies: []};
const g = document.getElementById('c').getContext('2d');
const ws = new WebSocket('ws://' + location.host + '/ws'); ws.binaryType = 'arraybuffer';
ws.onmessage = async (ev) => {
  if (typeof ev.data === 'string') return;
  const n = new DataView(ev.data).getUint32(0, false);
  const h = JSON.parse(new TextDecoder().decode(new Uint8Array(ev.data, 4, n)));
  const bm = await createImageBitmap(new Blob([new Uint8Array(ev.data, 4 + n)], {type: 'image/jpeg'}));
  g.drawImage(bm, 0, 0, 640, 512); bm.close();
  ws.send('{"type":"got"}');
  const st = window.consoleStats; st.framesDrawn++; st.latencies.push(Date.now() - h.t_pub_ms);
};
</script>"""


def run_browser(srv: ConsoleServer, frames: list[Frame], seconds: float) -> dict[str, dict[str, float]]:
    """fps and latency of the console page and of the minimal page, alternating, 2 runs each."""
    from playwright.sync_api import sync_playwright

    args = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync"]
    pub = Publisher(srv, frames, 30.0)
    pub.start()
    results: dict[str, list[tuple[float, list[float]]]] = {"console": [], "minimal": []}
    try:
        with sync_playwright() as p:
            b = p.chromium.launch(executable_path="/usr/bin/chromium", args=args)
            for _ in range(2):
                for kind in ("console", "minimal"):
                    page = b.new_page(viewport={"width": 1400, "height": 900})
                    page.goto(srv.url if kind == "console" else srv.base_url + "/api/status")
                    if kind == "minimal":
                        page.set_content(MINIMAL_PAGE)
                    page.wait_for_function("window.consoleStats.framesDrawn > 10", timeout=30_000)
                    page.evaluate("window.consoleStats.latencies = []")
                    n0, t0 = page.evaluate("window.consoleStats.framesDrawn"), time.perf_counter()
                    time.sleep(seconds / 2)
                    n1, t1 = page.evaluate("window.consoleStats.framesDrawn"), time.perf_counter()
                    results[kind].append(((n1 - n0) / (t1 - t0), page.evaluate("window.consoleStats.latencies")))
                    page.close()
            b.close()
    finally:
        pub.stop_event.set()
        pub.join()
    out = {}
    for kind, runs in results.items():
        lat = sorted(v for _, ls in runs for v in ls)
        out[kind] = {"fps": statistics.mean(f for f, _ in runs), "p50_ms": lat[len(lat) // 2],
                     "p95_ms": lat[int(0.95 * (len(lat) - 1))]}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--size", default="320x256", help="frame size WxH")
    ap.add_argument("--browser", action="store_true", help="also measure headless Chromium")
    args = ap.parse_args()
    size = tuple(int(v) for v in args.size.lower().split("x"))
    frames = scene_frames(size)  # type: ignore[arg-type]
    print(f"frames {size[0]}x{size[1]} {frames[0].units.value}, {args.seconds:.0f} s per run")

    full, enc, nbytes = baseline_fps(frames, args.seconds)
    print(f"baseline  stream work per frame (map+colour+JPEG): {full:7.1f} frames/s   "
          f"cv2.imencode alone: {enc:7.1f} frames/s   JPEG {nbytes / 1024:.1f} KiB")

    with ConsoleServer(port=0) as srv:
        for fps in (30.0, 60.0, 120.0):
            r, rate, cost = run_stream(srv, frames, fps, args.seconds)
            print(f"source {fps:4.0f} fps -> client {r['fps']:6.1f} fps   latency p50 {r['p50_ms']:5.1f} ms  "
                  f"p95 {r['p95_ms']:5.1f} ms  max {r['max_ms']:5.1f} ms   publish() {cost:5.1f} us")
        rmax, ratemax, costmax = run_stream(srv, frames, None, args.seconds)
        print(f"source  max     -> client {rmax['fps']:6.1f} fps (= {rmax['fps'] / full:4.2f} x baseline)   "
              f"published {ratemax:5.0f} frames/s   latency p50 {rmax['p50_ms']:5.1f} ms   publish() {costmax:5.1f} us")
        rslow, rateslow, costslow = run_stream(srv, frames, None, args.seconds, stalled=True)
        print(f"+ stalled client-> client {rslow['fps']:6.1f} fps (= {rslow['fps'] / rmax['fps']:4.2f} x without)   "
              f"published {rateslow:5.0f} frames/s (= {rateslow / ratemax:4.2f} x without)   publish() {costslow:5.1f} us")
        if args.browser:
            rb = run_browser(srv, frames, args.seconds)
            for kind, r in rb.items():
                print(f"chromium 30 fps -> {kind:7s} page {r['fps']:5.1f} fps   latency p50 {r['p50_ms']:5.1f} ms  "
                      f"p95 {r['p95_ms']:5.1f} ms")
            print(f"console page / minimal page: {rb['console']['fps'] / rb['minimal']['fps']:4.2f} x fps")


if __name__ == "__main__":
    main()
