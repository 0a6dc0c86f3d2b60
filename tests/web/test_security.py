"""Access control, path containment and input validation of the console (real server, real sockets)."""

from __future__ import annotations

import asyncio
import http.client
import json
import os
from pathlib import Path

import cv2
import httpx
import numpy as np
import pytest
import websockets

from thermscout.web import ConsoleConfigError, ConsoleError, ConsoleServer
from thermscout.web.view import unpack_frame

from .conftest import known_frame

SECRET = b"operator password list"


def raw_get(host: str, port: int, path: str, headers: dict[str, str] | None = None) -> tuple[int, bytes]:
    """GET with the path sent byte for byte (httpx would normalise ``..`` away)."""
    conn = http.client.HTTPConnection(host, port, timeout=10)
    try:
        conn.putrequest("GET", path, skip_host=True, skip_accept_encoding=True)
        conn.putheader("Host", f"{host}:{port}")
        for k, v in (headers or {}).items():
            conn.putheader(k, v)
        conn.endheaders()
        resp = conn.getresponse()
        return resp.status, resp.read()
    finally:
        conn.close()


async def ws_hello(url: str, **kw: object) -> dict:
    async with websockets.connect(url, open_timeout=10, **kw) as ws:
        return json.loads(await asyncio.wait_for(ws.recv(), 10))


# -- token -----------------------------------------------------------------------------------

def test_exposed_host_gets_a_token_and_enforces_it() -> None:
    srv = ConsoleServer(host="127.0.0.2", port=0).start()  # not 127.0.0.1: counts as exposed
    try:
        assert srv.token and srv.generated_token and f"token={srv.token}" in srv.url
        base = srv.base_url
        assert httpx.get(base + "/api/status").status_code == 401
        assert httpx.get(base + "/").status_code == 401
        assert httpx.get(base + "/openapi.json").status_code == 401
        assert httpx.get(base + "/api/status", headers={"Authorization": "Bearer wrong-token"}).status_code == 401
        assert httpx.get(base + "/api/status", params={"token": srv.token[:-1]}).status_code == 401
        assert httpx.get(base + "/api/status", headers={"Authorization": f"Bearer {srv.token}"}).status_code == 200
        assert httpx.get(base + "/api/status", headers={"X-Thermscout-Token": srv.token}).status_code == 200
        assert httpx.get(base + "/api/status", params={"token": srv.token}).status_code == 200
        assert httpx.post(base + "/api/alarms/1/ack").status_code == 401

        ws_url = f"ws://127.0.0.2:{srv.port}/ws"
        with pytest.raises(websockets.InvalidStatus) as err:
            asyncio.run(ws_hello(ws_url))
        assert err.value.response.status_code == 403
        with pytest.raises(websockets.InvalidStatus):
            asyncio.run(ws_hello(ws_url + "?token=nope-nope-nope"))
        assert asyncio.run(ws_hello(ws_url + f"?token={srv.token}"))["type"] == "hello"
        hello = asyncio.run(ws_hello(ws_url, additional_headers={"Authorization": f"Bearer {srv.token}"}))
        assert hello["type"] == "hello"
    finally:
        srv.stop()


def test_token_given_on_loopback_is_enforced_too() -> None:
    with ConsoleServer(port=0, token="s3cret-token-value") as srv:
        assert srv.url.endswith("/?token=s3cret-token-value")
        assert httpx.get(srv.base_url + "/api/victims").status_code == 401
        assert httpx.get(srv.base_url + "/api/victims?token=s3cret-token-value").status_code == 200


def test_bad_server_options_raise_clear_errors() -> None:
    with pytest.raises(ConsoleConfigError, match="at least 8"):
        ConsoleServer(token="short")
    with pytest.raises(ConsoleConfigError, match="port"):
        ConsoleServer(port=70000)
    with pytest.raises(ConsoleConfigError, match="palette"):
        ConsoleServer(palette="sepia")
    with ConsoleServer(port=0) as first:
        with pytest.raises(ConsoleError, match="cannot listen"):
            ConsoleServer(port=first.port).start()


def test_loopback_console_refuses_foreign_host_and_cross_site_requests(server: ConsoleServer) -> None:
    base = server.base_url
    # DNS rebinding: a page at evil.example resolving to 127.0.0.1 sends Host: evil.example.
    assert httpx.get(base + "/api/victims", headers={"Host": "evil.example:8080"}).status_code == 403
    assert httpx.get(base + "/api/victims", headers={"Host": f"localhost:{server.port}"}).status_code == 200
    # Cross-site form POST (CSRF) and cross-site WebSocket.
    r = httpx.post(base + "/api/alarms/1/ack", headers={"Origin": "http://evil.example"})
    assert r.status_code == 403
    with pytest.raises(websockets.InvalidStatus):
        asyncio.run(ws_hello(f"ws://127.0.0.1:{server.port}/ws", origin="http://evil.example"))
    same = asyncio.run(ws_hello(f"ws://127.0.0.1:{server.port}/ws", origin=f"http://127.0.0.1:{server.port}"))
    assert same["type"] == "hello"


# -- clips stay inside the output folder ------------------------------------------------------------

def write_clip(path: Path, n: int = 5) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (64, 48))
    for i in range(n):
        vw.write(np.full((48, 64, 3), 40 * i, np.uint8))
    vw.release()


def test_no_path_escapes_the_output_folder(tmp_path: Path) -> None:
    out = tmp_path / "out"
    write_clip(out / "clips" / "alarm_0001.avi")
    (tmp_path / "secret.avi").write_bytes(SECRET)
    (tmp_path / "secret.txt").write_bytes(SECRET)
    (out / "victims.json").write_text("{}")
    os.symlink(tmp_path / "secret.avi", out / "clips" / "link.avi")
    os.symlink(tmp_path, out / "clips" / "up")

    with ConsoleServer(port=0, out_dir=out) as srv:
        host, port = "127.0.0.1", srv.port
        status, body = raw_get(host, port, "/clips/clips/alarm_0001.avi")
        assert status == 200 and body[:4] == b"RIFF"
        status, body = raw_get(host, port, "/api/clips/clips/alarm_0001.avi")
        assert status == 200
        n = int.from_bytes(body[:4], "big")
        assert json.loads(body[4 : 4 + n])["n"] == 5

        escapes = [
            "/clips/../secret.avi", "/clips/clips/../../secret.avi", "/clips/%2e%2e/secret.avi",
            "/clips/..%2fsecret.avi", "/clips/%2E%2E%2Fsecret.avi", "/clips//" + str(tmp_path / "secret.avi"),
            "/clips/%2f" + str(tmp_path / "secret.avi").lstrip("/"), "/clips/clips/link.avi",
            "/clips/clips/up/secret.avi", "/clips/..\\secret.avi", "/clips/clips/alarm_0001.avi%00.txt",
            "/clips/victims.json", "/clips/../secret.txt", "/api/clips/../secret.avi",
            "/api/clips/clips/link.avi", "/api/clips/%2e%2e/secret.avi", "/static/../../secret.avi",
            "/static/%2e%2e/%2e%2e/secret.avi",
        ]
        for path in escapes:
            status, body = raw_get(host, port, path)
            assert 400 <= status < 500, (path, status)
            assert SECRET not in body, path


# -- malformed input -----------------------------------------------------------------------------

def test_malformed_api_input_gets_4xx(server: ConsoleServer) -> None:
    with httpx.Client(base_url=server.base_url) as c:
        assert c.get("/api/temperature?x=1&y=1").status_code == 503  # no frame yet: not an error of ours
        server.publish_frame(known_frame())
        assert c.get("/api/temperature?x=1&y=1").status_code == 200
        cases = [
            ("GET", "/api/temperature?x=abc&y=1", 422), ("GET", "/api/temperature?x=1", 422),
            ("GET", "/api/temperature?x=-1&y=1", 422), ("GET", "/api/temperature?x=320&y=0", 422),
            ("GET", "/api/temperature?x=0&y=256", 422), ("GET", "/api/temperature?x=1e400&y=1", 422),
            ("GET", "/api/temperature?x=1&y=1&seq=0", 422),
            ("GET", "/api/box?x=0&y=0&w=0&h=5", 422), ("GET", "/api/box?x=400&y=0&w=5&h=5", 422),
            ("GET", "/api/frame.png?palette=sepia", 422), ("GET", "/api/frame.png?overlay=maybe", 422),
            ("POST", "/api/alarms/abc/ack", 422), ("POST", "/api/alarms/5/ack", 404),
            ("GET", "/api/alarms/5/ack", 405), ("GET", "/api/victims/abc/trend", 422),
            ("GET", "/api/victims/7/trend", 404), ("GET", "/api/victims/7/thumb.jpg", 404),
            ("GET", "/api/victims/7/thumb.jpg?palette=x", 422), ("GET", "/api/victims/7/vitals", 404),
            ("GET", "/api/alarms?unacked=perhaps", 422), ("GET", "/api/nothing", 404),
            ("DELETE", "/api/victims", 405),
        ]
        for method, path, want in cases:
            assert c.request(method, path).status_code == want, (method, path)


def test_malformed_websocket_messages_get_an_error_and_keep_the_connection(server: ConsoleServer) -> None:
    server.publish_frame(known_frame())

    async def talk() -> list[dict]:
        errors = []
        async with websockets.connect(f"ws://127.0.0.1:{server.port}/ws", open_timeout=10) as ws:
            bad = ["not json", "[1, 2]", '{"no": "type"}', '{"type": "palette", "palette": "sepia"}',
                   '{"type": "probe", "x": "a", "y": 1}', '{"type": "box", "xywh": [1, 2, 0, 4]}',
                   '{"type": "box", "xywh": "all"}', '{"type": "launch"}', "x" * 5000]
            for text in bad:
                await ws.send(text)
            await ws.send(json.dumps({"type": "probe", "x": 3, "y": 4}))
            while len(errors) < len(bad) or not any(e.get("type") == "probe" for e in errors):
                msg = await asyncio.wait_for(ws.recv(), 10)
                if isinstance(msg, str):
                    errors.append(json.loads(msg))
                else:  # the first frame carries the probe in its header
                    header, _ = unpack_frame(msg)
                    if header["probe"].get("x") is not None:
                        errors.append({"type": "probe", **header["probe"]})
        return errors

    got = asyncio.run(talk())
    assert sum(1 for m in got if m["type"] == "error") == 9
    probe = next(m for m in got if m["type"] == "probe")
    assert probe["x"] == 3 and probe["y"] == 4
