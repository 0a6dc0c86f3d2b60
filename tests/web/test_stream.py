"""The live stream over a real WebSocket: frames, probes, latest-frame-wins, several clients."""

from __future__ import annotations

import asyncio
import json

import cv2
import httpx
import numpy as np
import pytest
import websockets

from thermscout.radiometry import ZERO_C_K, robust_span_k, to_display8
from thermscout.radiometry.palette import colorize
from thermscout.types import Frame, Units
from thermscout.web import ConsoleServer
from thermscout.web.view import unpack_frame

from .conftest import H, W, known_frame, known_kelvin


def ws_url(srv: ConsoleServer) -> str:
    return f"ws://127.0.0.1:{srv.port}/ws"


async def next_frame(ws: websockets.ClientConnection, timeout: float = 10.0) -> tuple[dict, bytes]:
    while True:
        msg = await asyncio.wait_for(ws.recv(), timeout)
        if isinstance(msg, bytes):
            return unpack_frame(msg)


async def next_event(ws: websockets.ClientConnection, kind: str, timeout: float = 10.0) -> dict:
    while True:
        msg = await asyncio.wait_for(ws.recv(), timeout)
        if isinstance(msg, str) and json.loads(msg)["type"] == kind:
            return json.loads(msg)


def test_frame_message_carries_the_picture_and_its_facts(server: ConsoleServer) -> None:
    frame = known_frame(3)
    seq = server.publish_frame(frame)

    async def go() -> tuple[dict, bytes]:
        async with websockets.connect(ws_url(server)) as ws:
            return await next_frame(ws)

    header, jpeg = asyncio.run(go())
    assert header["seq"] == seq and header["index"] == 3
    assert (header["w"], header["h"]) == (W, H)
    lo, hi = robust_span_k(frame.data)
    assert header["span_c"] == pytest.approx([lo - ZERO_C_K, hi - ZERO_C_K], abs=0.01)
    # Hottest point: inside the 36 °C block.
    assert 150 <= header["hot"]["x"] < 180 and 100 <= header["hot"]["y"] < 140
    assert header["hot"]["temp_c"] == pytest.approx(36.0, abs=0.01)
    # The JPEG is the frame in the iron palette (JPEG error only).
    img = cv2.imdecode(np.frombuffer(jpeg, np.uint8), cv2.IMREAD_COLOR)
    want = colorize(to_display8(frame, span_k=(lo, hi)), "iron")
    assert img.shape == want.shape
    assert np.abs(img.astype(int) - want).mean() < 4.0


def test_probe_and_box_read_the_frame_the_page_shows(server: ConsoleServer) -> None:
    temp_k = known_kelvin()
    server.publish_frame(Frame(temp_k, 0.0, Units.KELVIN))

    async def go() -> tuple[dict, dict]:
        async with websockets.connect(ws_url(server)) as ws:
            await next_frame(ws)
            await ws.send(json.dumps({"type": "probe", "x": 77, "y": 201}))
            probe = await next_event(ws, "probe")
            await ws.send(json.dumps({"type": "box", "xywh": [140, 90, 50, 60]}))
            box = await next_event(ws, "probe")
            return probe, box

    probe, box = asyncio.run(go())
    assert (probe["x"], probe["y"]) == (77, 201)
    assert probe["temp_c"] == pytest.approx(temp_k[201, 77] - ZERO_C_K, abs=1e-3)
    crop = temp_k[90:150, 140:190]
    assert box["box"]["min"] == pytest.approx(crop.min() - ZERO_C_K, abs=1e-3)
    assert box["box"]["mean"] == pytest.approx(crop.mean() - ZERO_C_K, abs=1e-3)
    assert box["box"]["max"] == pytest.approx(crop.max() - ZERO_C_K, abs=1e-3)
    # The REST API agrees.
    r = httpx.get(server.base_url + "/api/temperature", params={"x": 77, "y": 201}).json()
    assert r["temp_c"] == pytest.approx(probe["temp_c"], abs=1e-3)
    r = httpx.get(server.base_url + "/api/box", params={"x": 140, "y": 90, "w": 50, "h": 60}).json()
    assert r["max"] == pytest.approx(box["box"]["max"], abs=1e-3)


def test_temperature_is_read_from_the_frame_asked_for(server: ConsoleServer) -> None:
    first = server.publish_frame(Frame(np.full((H, W), 300.0, np.float32), 0.0, Units.KELVIN))
    server.publish_frame(Frame(np.full((H, W), 310.0, np.float32), 0.1, Units.KELVIN, 1))
    base = server.base_url + "/api/temperature"
    assert httpx.get(base, params={"x": 5, "y": 5}).json()["temp_k"] == pytest.approx(310.0)
    old = httpx.get(base, params={"x": 5, "y": 5, "seq": first}).json()
    assert old["seq"] == first and old["temp_k"] == pytest.approx(300.0)


def test_slow_client_gets_the_newest_frame_not_a_queue(server: ConsoleServer) -> None:
    """A page that has not drawn its frames gets nothing more; when it catches up it gets the newest."""
    credits = server.state.credits

    async def go() -> tuple[list[int], dict, int]:
        async with websockets.connect(ws_url(server)) as ws:
            await next_event(ws, "hello")
            for i in range(60):  # the page never acknowledges any of these
                server.publish_frame(known_frame(i))
            seen = []
            with pytest.raises(TimeoutError):
                while True:
                    header, _ = await next_frame(ws, timeout=1.5)
                    seen.append(header["seq"])
            await ws.send(json.dumps({"type": "got"}))
            header, _ = await next_frame(ws)
            return seen, header, server.state.n_clients

    seen, caught_up, clients = asyncio.run(go())
    assert 1 <= len(seen) <= credits  # never more than the credit window in flight
    assert caught_up["seq"] == 60  # the newest, not the next queued one
    assert caught_up["dropped"] == 60 - len(seen) - 1  # every frame it did not get is counted
    assert clients == 1


def test_several_clients_and_palettes_at_once(server: ConsoleServer) -> None:
    server.publish_frame(known_frame())

    async def one(palette: str) -> tuple[dict, bytes]:
        async with websockets.connect(ws_url(server)) as ws:
            await next_frame(ws)
            await ws.send(json.dumps({"type": "palette", "palette": palette}))
            await ws.send(json.dumps({"type": "got"}))
            return await next_frame(ws)  # the current frame again, in the new palette

    async def all_of() -> list[tuple[dict, bytes]]:
        return await asyncio.gather(one("iron"), one("white-hot"), one("black-hot"))

    results = asyncio.run(all_of())
    imgs = [cv2.imdecode(np.frombuffer(j, np.uint8), cv2.IMREAD_COLOR).astype(int) for _, j in results]
    assert all(h["seq"] == 1 for h, _ in results)
    # white-hot and black-hot are each other's negative; iron is neither.
    assert np.abs(imgs[1] + imgs[2] - 255).mean() < 6.0
    assert np.abs(imgs[0] - imgs[1]).mean() > 20.0


def test_status_events_reach_open_pages(server: ConsoleServer) -> None:
    async def go() -> list[dict]:
        async with websockets.connect(ws_url(server)) as ws:
            await next_event(ws, "hello")
            server.set_status("ended", "42 frames")
            ended = await next_event(ws, "status")
            server.publish_frame(known_frame())
            running = await next_event(ws, "status")
            return [ended, running]

    ended, running = asyncio.run(go())
    assert (ended["status"], ended["detail"]) == ("ended", "42 frames")
    assert running["status"] == "running"
    with pytest.raises(ValueError, match="status"):
        server.set_status("exploded")


def test_agc_frames_show_levels_not_temperatures(server: ConsoleServer) -> None:
    img8 = np.tile(np.arange(W, dtype=np.uint8)[None, :], (H, 1))
    server.publish_frame(Frame(img8, 0.0, Units.AGC))
    r = httpx.get(server.base_url + "/api/temperature", params={"x": 10, "y": 10})
    assert r.status_code == 409 and "AGC" in r.json()["detail"]

    async def go() -> dict:
        async with websockets.connect(ws_url(server)) as ws:
            header, _ = await next_frame(ws)
            await ws.send(json.dumps({"type": "probe", "x": 200, "y": 5}))
            return header | {"probe_reply": await next_event(ws, "probe")}

    got = asyncio.run(go())
    assert got["span_c"] is None and got["units"] == "level"
    assert got["probe_reply"]["level"] == 200 and "temp_c" not in got["probe_reply"]
    png = httpx.get(server.base_url + "/api/frame.png", params={"palette": "white-hot"})
    assert png.status_code == 200 and png.headers["content-type"] == "image/png"
    decoded = cv2.imdecode(np.frombuffer(png.content, np.uint8), cv2.IMREAD_GRAYSCALE)
    assert decoded.shape == (H, W) and np.array_equal(decoded[0], img8[0])


def test_a_new_scan_session_resets_the_page_state(server: ConsoleServer, tmp_path) -> None:
    """The source restarting (a new pipeline) is announced; victims and alarms follow the new scan."""
    from thermscout.scan import ScanPipeline
    from thermscout.synth import generate

    frames = list(generate("victim-rubble", seed=1, frames=4, fps=10.0).frames())
    cfg = {"clips": False, "report": False}
    first = ScanPipeline(tmp_path / "a", fps=10.0, config=cfg)
    second = ScanPipeline(tmp_path / "b", fps=10.0, config=cfg)
    try:
        async def go() -> tuple[dict, dict, list]:
            async with websockets.connect(ws_url(server)) as ws:
                await next_event(ws, "hello")
                for f in frames:
                    server.publish(first.process(f), first)
                one = await next_event(ws, "session")
                alarms_a = httpx.get(server.base_url + "/api/alarms").json()
                for f in frames[:2]:
                    server.publish(second.process(f), second)
                two = await next_event(ws, "session")
                for _ in range(server.state.credits):  # frames skipped while waiting for the event
                    await ws.send(json.dumps({"type": "got"}))
                header, _ = await next_frame(ws)
                while header["session"] != two["session"]:
                    await ws.send(json.dumps({"type": "got"}))
                    header, _ = await next_frame(ws)
                return one, two, alarms_a

        one, two, alarms_a = asyncio.run(go())
        assert two["session"] == one["session"] + 1
        assert alarms_a and all(a["session_id"] == first.session_id for a in alarms_a)
        assert alarms_a[0]["clip_url"] is None  # clips are off in this scan
        assert server.state.out_dir == tmp_path / "b"
        server.refresh_victims()  # during a scan the list is re-read 4 times a second
        assert httpx.get(server.base_url + "/api/victims").json() == second.victims_json()
        assert server.state.frame_by_seq(1).session == two["session"]  # old frames are gone
    finally:
        for p in (first, second):
            p.close()
            p.store.close()


def test_alarms_of_a_closed_store_are_a_clear_http_error(server: ConsoleServer, tmp_path) -> None:
    """A page asking in the moment a replaced scan's store is closed gets 503, not a crash."""
    from thermscout.scan import ScanPipeline
    from thermscout.synth import generate

    frames = list(generate("victim-rubble", seed=1, frames=4, fps=10.0).frames())
    pipeline = ScanPipeline(tmp_path / "a", fps=10.0, config={"clips": False, "report": False})
    try:
        for f in frames:
            server.publish(pipeline.process(f), pipeline)
        alarms = httpx.get(server.base_url + "/api/alarms").json()
        assert alarms
        pipeline.close()
        pipeline.store.close()
        r = httpx.get(server.base_url + "/api/alarms")
        assert r.status_code == 503 and "closed" in r.json()["detail"]
        r = httpx.post(server.base_url + f"/api/alarms/{alarms[0]['id']}/ack")
        assert r.status_code == 503
    finally:
        pipeline.close()
        pipeline.store.close()


def test_victims_trend_and_overlay_boxes_from_frame_results(server: ConsoleServer) -> None:
    """What a scan reports per frame becomes the overlay boxes, the list and the heart-rate trend."""
    import thermscout.scan.results as results_mod
    from thermscout.types import Detections

    def result(i: int) -> object:
        t_s = i / 10.0
        victim = results_mod.Victim(
            id=5, verdict="alive", confidence=0.9, bpm=70.0 + t_s, bpm_confidence=0.8,
            breaths_per_min=14.0, breath_confidence=0.7, first_seen_s=0.0, last_seen_s=t_s,
            first_frame=0, last_frame=i, box_xywh=(140.0, 90.0, 50.0, 60.0), peak_skin_c=36.0, visible=True,
        )
        det = Detections.from_lists([[140, 90, 50, 60], [10, 10, 8, 20]], [0.9, 0.6], [5, -1])
        return results_mod.FrameResult(known_frame(i, fps=10.0), det, [victim], [], [], "still")

    for i in range(40):
        server.publish(result(i))

    trend = httpx.get(server.base_url + "/api/victims/5/trend").json()
    assert trend["t_s"] == pytest.approx([0.5 * k for k in range(8)])  # one point per 0.5 s of stream
    assert trend["bpm"] == pytest.approx([70.0 + 0.5 * k for k in range(8)])
    assert httpx.get(server.base_url + "/api/victims").json()["victims"][0]["bpm"] == pytest.approx(73.9)
    thumb = httpx.get(server.base_url + "/api/victims/5/thumb.jpg")
    assert thumb.status_code == 200 and cv2.imdecode(np.frombuffer(thumb.content, np.uint8), 1).shape[0] == 96

    async def go() -> tuple[dict, dict]:
        async with websockets.connect(ws_url(server)) as ws:
            header, _ = await next_frame(ws)
            return header, await next_event(ws, "victims")

    header, victims = asyncio.run(go())
    alive, tentative = header["boxes"]
    assert (alive["id"], alive["verdict"], alive["bpm"]) == (5, "alive", pytest.approx(73.9))
    assert (tentative["id"], tentative["verdict"]) == (-1, "tentative")
    assert header["mode"] == "still"
    (entry,) = victims["victims"]
    assert entry["has_thumb"] and [p[1] for p in entry["trend"]] == pytest.approx(trend["bpm"])
