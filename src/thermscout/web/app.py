"""The console's FastAPI application: page, REST API, clips and the live WebSocket."""

from __future__ import annotations

import asyncio
import base64
import contextlib
import json
import logging
import time
from collections.abc import AsyncIterator
from enum import Enum
from pathlib import Path
from typing import Annotated, Any
from urllib.parse import quote

import numpy as np
from fastapi import FastAPI, HTTPException, Query, WebSocket, WebSocketDisconnect
from fastapi.responses import FileResponse, HTMLResponse, Response
from fastapi.staticfiles import StaticFiles

from thermscout.radiometry import ZERO_C_K
from thermscout.radiometry.palette import LUTS, PALETTES, render_frame
from thermscout.store.errors import StoreError
from thermscout.web.auth import AccessMiddleware
from thermscout.web.clips import ClipCache, ClipError, PathEscape, clip_relative, safe_path
from thermscout.web.state import Client, ConsoleState, clean_json
from thermscout.web.view import (
    FrameView, ViewCache, box_stats_c, colorize_fast, encode_jpeg, encode_png, frame_header, pack_frame, thumbnail,
)

log = logging.getLogger("thermscout.web")

STATIC_DIR = Path(__file__).resolve().parent / "static"
VICTIMS_EVERY_S = 0.25  # victims list pushed to a page at most 4 times a second
VITALS_EVERY_S = 0.5  # figures 7-9 of the selected victim, twice a second
MAX_PLOT_POINTS = 600  # signals are decimated to this many points for the page
MAX_MESSAGE_BYTES = 4096  # a page's control messages are tiny

Palette = Enum("Palette", {p.replace("-", "_"): p for p in PALETTES}, type=str)  # type: ignore[misc]
NonNegInt = Annotated[int, Query(ge=0, le=100_000)]


def create_app(state: ConsoleState, *, token: str | None = None) -> FastAPI:
    """The ASGI app serving ``state``; ``token`` (if set) is required on every request."""
    views = ViewCache()
    clips = ClipCache()

    @contextlib.asynccontextmanager
    async def lifespan(_: FastAPI) -> AsyncIterator[None]:
        state.attach_loop(asyncio.get_running_loop())
        try:
            yield
        finally:
            state.attach_loop(None)

    # No /docs or /redoc: their pages load scripts from a CDN; the schema is at /openapi.json.
    app = FastAPI(title="thermscout console", version="1", docs_url=None, redoc_url=None, lifespan=lifespan)

    def latest_view(seq: int | None) -> FrameView:
        pub = state.frame_by_seq(seq)
        if pub is None:
            raise HTTPException(503, "no frame received yet")
        if seq is not None and pub.seq != seq:
            raise HTTPException(404, f"frame {seq} is no longer kept (latest is {pub.seq})")
        return views.get(pub)

    page = (STATIC_DIR / "index.html").read_text(encoding="utf-8")
    if token is not None:  # every request carries the token, the page's own scripts included
        page = page.replace('.css"', f'.css?token={quote(token)}"').replace('.js"', f'.js?token={quote(token)}"')

    @app.get("/", include_in_schema=False, response_class=HTMLResponse)
    def index() -> HTMLResponse:
        return HTMLResponse(page, headers={"Cache-Control": "no-store"})

    @app.get("/api/status")
    def status() -> dict[str, Any]:
        pub = state.latest
        return clean_json({
            "status": state.status,
            "detail": state.detail,
            "session": state.session,
            "seq": 0 if pub is None else pub.seq,
            "fps_in": round(state.fps_in, 2),
            "clients": state.n_clients,
            "size": None if pub is None else [pub.frame.shape[1], pub.frame.shape[0]],
            "units": None if pub is None else pub.frame.units.value,
            "has_pipeline": state.pipeline is not None,
        })

    @app.get("/api/palettes")
    def palettes() -> dict[str, Any]:
        """Each palette as 256 ``[r, g, b]`` entries, cold to hot (the page draws the colour bar)."""
        return {"palettes": list(PALETTES), "default": state.palette,
                "rgb": {name: LUTS[name][:, ::-1].tolist() for name in PALETTES}}

    @app.get("/api/victims")
    def victims() -> dict[str, Any]:
        """The same content as ``victims.json``."""
        return state.victims_json()

    @app.get("/api/victims/{victim_id}/trend")
    def victim_trend(victim_id: int) -> dict[str, Any]:
        track = state.victim_track(victim_id)
        if track is None:
            raise HTTPException(404, f"no victim {victim_id}")
        return {"id": victim_id, "t_s": [t for t, _ in track.trend], "bpm": [b for _, b in track.trend]}

    @app.get("/api/victims/{victim_id}/thumb.jpg", response_class=Response)
    def victim_thumb(victim_id: int, palette: Palette = Palette.iron) -> Response:  # type: ignore[valid-type]
        track = state.victim_track(victim_id)
        if track is None or track.frame is None or track.box_xywh is None:
            raise HTTPException(404, f"no view of victim {victim_id}")
        data = thumbnail(track.frame, track.box_xywh, palette.value)
        return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @app.get("/api/victims/{victim_id}/vitals")
    def victim_vitals(victim_id: int) -> dict[str, Any]:
        """Figures 7-9 of paper 000 for one victim: ROI signal, scalogram, spectrum."""
        data = vitals_payload(state, victim_id)
        if data is None and state.status == "running":
            time.sleep(2 * VITALS_EVERY_S)  # the pipeline thread fills it on its next frames
            data = vitals_payload(state, victim_id)
        if data is None:
            raise HTTPException(404, f"no vital-sign data for victim {victim_id}")
        return data

    @app.get("/api/alarms")
    def alarms(unacked: bool = False, all_sessions: bool = False) -> list[dict[str, Any]]:
        """Alarms of the current scan (every scan in the database with ``all_sessions``)."""
        store = getattr(state.pipeline, "store", None)
        if store is None:
            return []
        session_id = None if all_sessions else getattr(state.pipeline, "session_id", None)
        try:
            rows = store.alarms(session_id, unacked=unacked)
        except StoreError as err:  # the scan was just replaced by a new one and its store closed
            raise HTTPException(503, f"alarms unavailable: {err}") from err
        return [with_clip_url(a, state.out_dir) for a in clean_json(rows)]

    @app.post("/api/alarms/{alarm_id}/ack")
    def ack(alarm_id: int) -> dict[str, Any]:
        """Acknowledge an alarm (stored in the event database)."""
        store = getattr(state.pipeline, "store", None)
        if store is None:
            raise HTTPException(404, "no scan is running, so there are no alarms")
        try:
            known = {int(a["id"]): a for a in store.alarms()}
            if alarm_id not in known:
                raise HTTPException(404, f"no alarm {alarm_id}")
            changed = bool(store.ack_alarm(alarm_id))
            entry = next(a for a in store.alarms() if int(a["id"]) == alarm_id)
        except StoreError as err:  # the scan was just replaced by a new one and its store closed
            raise HTTPException(503, f"alarm {alarm_id} not acknowledged: {err}") from err
        if changed:
            state.note_ack(alarm_id, entry.get("acked_at"))
        return {"id": alarm_id, "acked": True, "acked_at": entry.get("acked_at"), "changed": changed}

    @app.get("/api/temperature")
    def temperature(x: NonNegInt, y: NonNegInt, seq: Annotated[int | None, Query(ge=1)] = None) -> dict[str, Any]:
        """°C at pixel (x, y) of the latest frame (or of frame ``seq`` if still kept)."""
        view = latest_view(seq)
        if x >= view.width or y >= view.height:
            raise HTTPException(422, f"pixel ({x}, {y}) is outside the {view.width}x{view.height} frame")
        if view.temp_k is None:
            raise HTTPException(409, "this source gives 8-bit AGC levels, not temperatures")
        temp_k = float(view.temp_k[y, x])
        return {"x": x, "y": y, "seq": view.pub.seq, "temp_k": temp_k, "temp_c": temp_k - ZERO_C_K}

    @app.get("/api/box")
    def box(
        x: NonNegInt, y: NonNegInt,
        w: Annotated[int, Query(ge=1, le=100_000)], h: Annotated[int, Query(ge=1, le=100_000)],
        seq: Annotated[int | None, Query(ge=1)] = None,
    ) -> dict[str, Any]:
        """min / mean / max °C in a box of the latest frame (clipped to the frame)."""
        view = latest_view(seq)
        stats = box_stats_c(view, (x, y, w, h))
        if stats is None:
            raise HTTPException(422, f"box ({x}, {y}, {w}, {h}) is outside the {view.width}x{view.height} frame")
        return {"seq": view.pub.seq, **stats}

    @app.get("/api/frame.png", response_class=Response)
    def frame_png(
        palette: Palette = Palette.iron,  # type: ignore[valid-type]
        overlay: bool = False, colorbar: bool = False,
        seq: Annotated[int | None, Query(ge=1)] = None,
    ) -> Response:
        """The latest frame in false colour (``overlay``: the pipeline's boxes, ids, verdicts)."""
        view = latest_view(seq)
        pub = view.pub
        if overlay and pub.result is not None and state.pipeline is not None:
            image = state.pipeline.render(pub.result, palette=palette.value)
        else:
            image = render_frame(pub.frame, palette.value, span_k=view.span_k, colorbar=colorbar)
        return Response(encode_png(image), media_type="image/png", headers={"Cache-Control": "no-store"})

    @app.get("/clips/{path:path}", include_in_schema=True)
    def clip_file(path: str) -> FileResponse:
        """A file of the output folder's clips (nothing outside the output folder is served)."""
        return FileResponse(resolve_clip(state, path))

    @app.get("/api/clips/{path:path}", response_class=Response)
    def clip_pack(path: str) -> Response:
        """A clip as its JPEG frames (``uint32 header length, JSON header, JPEGs``) for the page's player."""
        real = resolve_clip(state, path)
        try:
            data = clips.pack(real)
        except ClipError as err:
            raise HTTPException(422, str(err)) from None
        return Response(data, media_type="application/octet-stream")

    @app.websocket("/ws")
    async def ws(websocket: WebSocket) -> None:
        await websocket.accept()
        latest = state.latest
        client = Client(palette=state.palette, credits=state.credits, base_seq=0 if latest is None else latest.seq)
        state.add_client(client)
        try:
            receiver = asyncio.create_task(receive_loop(websocket, client, state))
            sender = asyncio.create_task(send_loop(websocket, client, state, views))
            done, pending = await asyncio.wait({receiver, sender}, return_when=asyncio.FIRST_COMPLETED)
            for task in pending:
                task.cancel()
            for task in pending:
                with contextlib.suppress(asyncio.CancelledError, Exception):
                    await task
            for task in done:
                err = task.exception()
                if err is not None and not isinstance(err, (WebSocketDisconnect, ConnectionError, RuntimeError)):
                    log.warning("console WebSocket closed on error: %r", err)
        finally:
            state.remove_client(client)

    app.mount("/static", StaticFiles(directory=STATIC_DIR), name="static")
    app.add_middleware(AccessMiddleware, token=token)
    return app


def resolve_clip(state: ConsoleState, path: str) -> Path:
    if state.out_dir is None:
        raise HTTPException(404, "no output folder")
    try:
        return safe_path(state.out_dir, path)
    except PathEscape as err:
        raise HTTPException(404, str(err)) from None


def with_clip_url(alarm: dict[str, Any], out_dir: Path | None) -> dict[str, Any]:
    out = dict(alarm)
    for key in ("clip", "snapshot"):
        rel = clip_relative(out_dir, alarm.get(key))
        out[f"{key}_url"] = None if rel is None else f"/clips/{rel}"
    return out


def decimate(values: Any, n: int = MAX_PLOT_POINTS) -> list[float]:
    arr = np.asarray(values, dtype=np.float64).reshape(-1)
    if arr.size > n:
        arr = arr[np.linspace(0, arr.size - 1, n).round().astype(int)]
    return [None if not np.isfinite(v) else round(float(v), 6) for v in arr]  # type: ignore[misc]


def vitals_payload(state: ConsoleState, victim_id: int) -> dict[str, Any] | None:
    """The victim's vital-sign debug arrays, shaped for the page's figures 7-9 (None if none)."""
    state.want_vitals(victim_id)
    got = state.vitals(victim_id)
    if got is None:
        return None
    t_s, debug = got
    return {"id": victim_id, "frame_t_s": t_s, **figures_from_debug(debug)}


def figures_from_debug(debug: dict[str, Any]) -> dict[str, Any]:
    """Figures 7-9 from ``VitalsMonitor.debug()``: decimated 1-D series, the scalogram as a
    false-colour JPEG data URL, and the selected heart-rate band (Hz) of the wavelet filter."""
    out: dict[str, Any] = {}
    for key, value in debug.items():
        if key == "scalogram_selected":
            continue
        if isinstance(value, np.ndarray) and value.ndim == 2:
            out[key] = scalogram_image(value) if value.size else None
        elif isinstance(value, np.ndarray) and value.ndim == 1:
            out[key] = decimate(value)
        elif isinstance(value, (list, tuple)) and all(isinstance(v, (int, float)) for v in value):
            out[key] = decimate(value)
        elif isinstance(value, (int, float, str, bool, type(None), np.floating, np.integer)):
            out[key] = clean_json(value)
    selected = debug.get("scalogram_selected")
    freqs = debug.get("scalogram_freqs_hz")
    if isinstance(selected, np.ndarray) and selected.ndim == 2 and freqs is not None and len(freqs) == selected.shape[0]:
        rows = np.flatnonzero(np.abs(selected).sum(axis=1) > 0)
        if rows.size:
            band = np.asarray(freqs, dtype=np.float64)[rows]
            out["band_hz"] = [float(band.min()), float(band.max())]
    return out


def scalogram_image(values: np.ndarray) -> dict[str, Any]:
    mag = np.abs(values).astype(np.float64)
    peak = float(mag.max()) or 1.0
    img8 = np.clip(mag / peak * 255.0, 0, 255).astype(np.uint8)
    if img8.shape[1] > MAX_PLOT_POINTS:
        img8 = img8[:, :: int(np.ceil(img8.shape[1] / MAX_PLOT_POINTS))]
    jpeg = encode_jpeg(colorize_fast(np.ascontiguousarray(img8), "rainbow"), 90)
    return {"shape": list(values.shape), "jpeg": "data:image/jpeg;base64," + base64.b64encode(jpeg).decode()}


def parse_message(text: str) -> dict[str, Any]:
    if len(text) > MAX_MESSAGE_BYTES:
        raise ValueError("message too long")
    msg = json.loads(text)
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise ValueError("a message is a JSON object with a 'type'")
    return msg


def int_or_none(value: Any, name: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise ValueError(f"{name} must be a number or null")
    return int(value)


def apply_message(msg: dict[str, Any], client: Client, state: ConsoleState) -> None:
    """Apply a page's control message to its client (raises ValueError when malformed)."""
    kind = msg["type"]
    if kind == "got":
        client.credits = min(state.credits, client.credits + 1)
    elif kind == "palette":
        if msg.get("palette") not in PALETTES:
            raise ValueError(f"unknown palette {msg.get('palette')!r}")
        client.palette = msg["palette"]
        client.resend = True  # the current frame again, in the new palette
    elif kind == "probe":
        x, y = int_or_none(msg.get("x"), "x"), int_or_none(msg.get("y"), "y")
        client.probe_xy = None if x is None or y is None else (x, y)
        client.probe_dirty = True
    elif kind == "box":
        xywh = msg.get("xywh")
        if xywh is None:
            client.box_xywh = None
        else:
            if not isinstance(xywh, list) or len(xywh) != 4:
                raise ValueError("xywh must be [x, y, w, h] or null")
            vals = [int_or_none(v, "xywh") for v in xywh]
            if any(v is None for v in vals) or vals[2] < 1 or vals[3] < 1:  # type: ignore[operator]
                raise ValueError("box width and height must be >= 1")
            client.box_xywh = tuple(vals)  # type: ignore[assignment]
        client.probe_dirty = True
    elif kind == "select":
        client.selected = int_or_none(msg.get("id"), "id")
        client.t_vitals = 0.0
        if client.selected is not None:
            state.want_vitals(client.selected)
    else:
        raise ValueError(f"unknown message type {kind!r}")
    client.wake.set()


async def receive_loop(websocket: WebSocket, client: Client, state: ConsoleState) -> None:
    while True:
        text = await websocket.receive_text()
        try:
            apply_message(parse_message(text), client, state)
        except (ValueError, TypeError) as err:
            client.events.append({"type": "error", "detail": str(err)})
            client.wake.set()


async def send_json(websocket: WebSocket, message: dict[str, Any]) -> None:
    await websocket.send_text(json.dumps(clean_json(message), separators=(",", ":"), allow_nan=False))


async def send_loop(websocket: WebSocket, client: Client, state: ConsoleState, views: ViewCache) -> None:
    """Send events, the newest frame (if the page has credit) and periodic lists to one page.

    A page returns one credit per frame it has drawn; with none left nothing is sent and newer
    frames replace older ones, so a slow page sees fewer frames, never older ones.
    """
    await send_json(websocket, state.hello())
    session = state.session
    while True:
        with contextlib.suppress(asyncio.TimeoutError):
            await asyncio.wait_for(client.wake.wait(), timeout=VICTIMS_EVERY_S)
        client.wake.clear()
        while client.events:
            event = client.events.popleft()
            if event.get("type") == "session":
                session = event["session"]
            await send_json(websocket, event)
        pub = state.latest
        view = None
        if pub is not None and pub.session == session:
            if (pub.seq != client.last_seq or client.resend) and client.credits > 0:
                view = views.get(pub)
                client.dropped += max(0, pub.seq - max(client.last_seq, client.base_seq) - 1)
                client.resend = False
                probe = view.probe(client.probe_xy, client.box_xywh)
                header = frame_header(view, probe=probe, fps_in=state.fps_in)
                header["dropped"] = client.dropped
                data = pack_frame(clean_json(header), view.jpeg(client.palette))
                client.last_seq = pub.seq
                client.credits -= 1
                client.sent += 1
                client.probe_dirty = False
                await websocket.send_bytes(data)
            elif client.probe_dirty:
                view = views.get(state.frame_by_seq(client.last_seq) or pub)
                client.probe_dirty = False
                await send_json(websocket, {"type": "probe", **view.probe(client.probe_xy, client.box_xywh)})
        now = time.monotonic()
        if state.victims_version != client.victims_version and now - client.t_victims >= VICTIMS_EVERY_S:
            client.victims_version = state.victims_version
            client.t_victims = now
            await send_json(websocket, {"type": "victims", "victims": state.victims_payload()})
        if client.selected is not None and now - client.t_vitals >= VITALS_EVERY_S:
            client.t_vitals = now
            data = vitals_payload(state, client.selected)
            await send_json(websocket, {"type": "vitals", "id": client.selected, "data": data})
