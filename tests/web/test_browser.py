"""The console page in a real headless Chromium: frames, readouts, alarms, clips, figures, restarts."""

from __future__ import annotations

import os
import re
import sqlite3
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import pytest

from thermscout.radiometry import ZERO_C_K
from thermscout.web import ConsoleServer

from .conftest import H, W, known_frame, known_kelvin

SHOTS_ENV = "THERMSCOUT_SCREENSHOTS"  # set to a folder to keep the screenshots for a look


class Feeder:
    """Publishes frames from a thread at ``fps`` until stopped (like a source would)."""

    def __init__(self, publish: Callable[[int], Any], fps: float = 30.0, limit: int | None = None) -> None:
        self.publish, self.fps, self.limit = publish, fps, limit
        self.stop_event = threading.Event()
        self.count = 0
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self.run, daemon=True)

    def run(self) -> None:
        try:
            while not self.stop_event.is_set() and (self.limit is None or self.count < self.limit):
                self.publish(self.count)
                self.count += 1
                self.stop_event.wait(1.0 / self.fps)
        except BaseException as err:  # reported by the test
            self.error = err

    def __enter__(self) -> Feeder:
        self.thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.stop()

    def stop(self) -> None:
        self.stop_event.set()
        self.join()

    def join(self) -> None:
        self.thread.join(timeout=300)
        if self.error is not None:
            raise self.error


def pixel_to_page(page: Any, x: int, y: int) -> tuple[float, float]:
    box = page.locator("#video").bounding_box()
    return box["x"] + (x + 0.5) * box["width"] / W, box["y"] + (y + 0.5) * box["height"] / H


def frames_drawn(page: Any) -> int:
    return int(page.evaluate("window.consoleStats.framesDrawn"))


def screenshot(page: Any, folder: Path, name: str) -> Path:
    folder = Path(os.environ.get(SHOTS_ENV, folder))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    page.screenshot(path=str(path), full_page=True)
    img = cv2.imread(str(path))
    assert img is not None and img.shape[0] > 400 and img.shape[1] > 1000
    return path


def test_live_view_cursor_temperature_box_and_palette(browser: Any, server: ConsoleServer, tmp_path: Path) -> None:
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    with Feeder(lambda i: server.publish_frame(known_frame(i))) as feed:
        page.goto(server.url)
        page.wait_for_function("window.consoleStats.framesDrawn >= 15", timeout=30_000)
        assert page.locator("#source").inner_text() == "live"
        # Palette switch: frames keep coming.
        page.select_option("#palette", "rainbow")
        n0 = frames_drawn(page)
        page.wait_for_function(f"window.consoleStats.framesDrawn >= {n0 + 5}", timeout=30_000)
    last = known_frame(feed.count - 1)  # the frame the page shows from now on
    page.wait_for_function(f"window.consoleStats.lastSeq === {feed.count}", timeout=30_000)

    # Temperature under the cursor, within 0.1 °C of the pixel's known value.
    for x, y in [(77, 201), (160, 120), (5, 250)]:
        page.mouse.move(*pixel_to_page(page, x, y))
        page.wait_for_function(
            f"document.getElementById('cursor-readout').dataset.x === '{x}' && "
            f"document.getElementById('cursor-readout').dataset.y === '{y}'", timeout=10_000)
        shown = float(page.locator("#cursor-readout").get_attribute("data-temp-c"))
        assert shown == pytest.approx(float(last.data[y, x]) - ZERO_C_K, abs=0.1)
        assert f"{shown:.2f} °C" in page.locator("#cursor-readout").inner_text()

    # A box drawn with the mouse: min / mean / max of those pixels.
    page.mouse.move(*pixel_to_page(page, 140, 90))
    page.mouse.down()
    page.mouse.move(*pixel_to_page(page, 189, 149), steps=5)
    page.mouse.up()
    page.wait_for_function("document.getElementById('box-readout').textContent.includes('max')", timeout=10_000)
    text = page.locator("#box-readout").inner_text()
    lo, mean, hi = (float(v) for v in re.findall(r"(?:min|mean|max) (-?\d+\.\d+)", text))
    crop = last.data[90:150, 140:190] - ZERO_C_K
    assert lo == pytest.approx(crop.min(), abs=0.01)
    assert mean == pytest.approx(crop.mean(), abs=0.01)
    assert hi == pytest.approx(crop.max(), abs=0.01)
    assert "36.00 °C at (" in page.locator("#hot-readout").inner_text()
    labels = page.evaluate("document.getElementById('colorbar').toDataURL().length")
    assert labels > 1000  # the colour bar was drawn
    screenshot(page, tmp_path, "console_live.png")
    assert errors == []
    page.close()


def test_alarm_banner_acknowledge_victims_figures_and_clip(browser: Any, tmp_path: Path) -> None:
    from thermscout.scan import ScanPipeline
    from thermscout.synth import generate

    out = tmp_path / "scan"
    # 10 fps keeps the test short: the vitals monitor needs ~5 s of stream for figures 7-9.
    scene = generate("victim-rubble", seed=0, frames=80, fps=10.0)
    pipeline = ScanPipeline(out, fps=scene.fps, config={"clip_pre_s": 0.2, "clip_post_s": 0.3, "report": False})
    frames = iter(scene.frames())
    server = ConsoleServer(port=0).start()
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(server.url)

        def step(_: int) -> None:
            server.publish(pipeline.process(next(frames)), pipeline)

        feed = Feeder(step, fps=30.0, limit=scene.n_frames).__enter__()
        # The banner appears while the scan runs; the operator acknowledges it.
        banner = page.locator("#banners .banner").first
        banner.wait_for(timeout=60_000)
        alarm_id = int(banner.get_attribute("data-id"))
        assert "Alarm" in banner.inner_text() and "victim #" in banner.inner_text()
        banner.locator("button.ack").click()
        page.locator(f'#banners .banner[data-id="{alarm_id}"]').wait_for(state="detached", timeout=10_000)
        feed.join()
        pipeline.close()
        server.refresh_victims()
        server.set_status("ended", f"{feed.count} frames")

        with sqlite3.connect(out / "events.sqlite") as db:
            acked_at = db.execute("SELECT acked_at FROM alarms WHERE id = ?", (alarm_id,)).fetchone()[0]
        assert acked_at is not None
        assert page.locator(f'#alarm-log li[data-id="{alarm_id}"] .state').inner_text() == "acknowledged"

        # The victims list matches victims.json; the thumbnail loaded.
        victims = pipeline.victims_json()["victims"]
        page.wait_for_function(
            f"document.querySelectorAll('#victims tbody tr').length === {len(victims)}", timeout=10_000)
        first = page.locator("#victims tbody tr").first
        assert first.locator(".vid").inner_text() == f"#{victims[0]['id']}"
        assert first.locator(".verdict").inner_text() == victims[0]["verdict"]
        page.wait_for_function("document.querySelector('#victims tbody img').naturalWidth > 0", timeout=10_000)

        # Figures 7-9 of the selected victim.
        first.click()
        page.wait_for_function("Number(document.getElementById('figures').dataset.samples || 0) > 5 && "
                               "Number(document.getElementById('figures').dataset.spectrum || 0) > 5", timeout=20_000)
        assert page.locator("#figures-title").inner_text() == f"Vital signs of victim #{victims[0]['id']}"

        # The alarm's clip plays in the page (frames from the output folder's MJPEG file).
        alarm = next(a for a in pipeline.store.alarms() if a["id"] == alarm_id)
        assert alarm["clip"] and (out / alarm["clip"]).exists()
        page.locator(f'#alarm-log li[data-id="{alarm_id}"] button.play').click()
        page.wait_for_function("Number(document.getElementById('player').dataset.shown || 0) >= 3", timeout=20_000)
        cap = cv2.VideoCapture(str(out / alarm["clip"]))
        n_clip = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
        cap.release()
        assert int(page.locator("#player").get_attribute("data-frames")) == n_clip
        assert page.locator("#source").inner_text().startswith("source ended")
        screenshot(page, tmp_path, "console_alarm.png")
        assert errors == []
    finally:
        page.close()
        server.stop()
        pipeline.close()
        pipeline.store.close()


def test_pages_survive_a_station_restart_and_watch_together(browser: Any) -> None:
    first = ConsoleServer(port=0).start()
    port = first.port
    pages = [browser.new_page(), browser.new_page()]
    try:
        with Feeder(lambda i: first.publish_frame(known_frame(i))):
            for page in pages:
                page.goto(first.url)
            for page in pages:
                page.wait_for_function("window.consoleStats.framesDrawn >= 10", timeout=30_000)
        first.set_status("ended", "source finished")
        for page in pages:
            page.wait_for_function("document.getElementById('source').textContent.startsWith('source ended')",
                                   timeout=10_000)
        first.stop()
        for page in pages:
            page.wait_for_function("window.consoleStats.connected === false", timeout=10_000)
        counts = [frames_drawn(p) for p in pages]

        second = ConsoleServer(port=port).start()  # the station comes back on the same address
        try:
            hot = known_kelvin()
            hot[10:20, 10:20] = 315.0  # a different scene: 41.85 °C hottest
            from thermscout.types import Frame, Units

            with Feeder(lambda i: second.publish_frame(Frame(hot, i / 30, Units.KELVIN, i))):
                for page, n in zip(pages, counts):
                    page.wait_for_function(f"window.consoleStats.framesDrawn >= {n + 10}", timeout=30_000)
                    assert page.evaluate("window.consoleStats.connected") is True
            for page in pages:
                page.wait_for_function(
                    "document.getElementById('hot-readout').textContent.startsWith('41.85')", timeout=10_000)
            assert second.state.n_clients == 2
        finally:
            second.stop()
    finally:
        for page in pages:
            page.close()
        first.stop()


def test_page_works_through_a_token(browser: Any) -> None:
    with ConsoleServer(port=0, token="operator-token-1234") as srv:
        page = browser.new_page()
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        with Feeder(lambda i: srv.publish_frame(known_frame(i))):
            page.goto(srv.url)
            page.wait_for_function("window.consoleStats.framesDrawn >= 5", timeout=30_000)
            assert page.locator("#palette option").count() == 5  # /api/palettes with the token
        page.goto(srv.base_url + "/")  # without it: refused
        assert "missing or wrong token" in page.content()
        page.close()
        assert errors == []
