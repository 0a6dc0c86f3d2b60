"""Access checks applied to every HTTP request and WebSocket of the console.

- A token, when set, must come with every request: ``Authorization: Bearer T``,
  ``X-Thermscout-Token: T`` or ``?token=T`` (compared in constant time).
- Without a token the console only listens on loopback; the ``Host`` header must then name
  loopback too, so a web page cannot reach the console through DNS rebinding.
- A WebSocket or a state-changing request (POST) whose ``Origin`` is another site is refused,
  so a page elsewhere can neither watch the stream nor acknowledge alarms.
"""

from __future__ import annotations

import hmac
import json
from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any
from urllib.parse import parse_qs, urlsplit

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1")
SAFE_METHODS = ("GET", "HEAD", "OPTIONS")


def host_name(host_header: str) -> str:
    """The host part of a ``Host`` header (``[::1]:8080`` -> ``::1``)."""
    text = host_header.strip().lower()
    if text.startswith("["):
        return text[1:].split("]", 1)[0]
    return text.rsplit(":", 1)[0] if text.count(":") == 1 else text


def token_matches(given: str | None, token: str) -> bool:
    if given is None:
        return False
    return hmac.compare_digest(given.encode("utf-8", "replace"), token.encode("utf-8"))


class AccessMiddleware:
    """Pure ASGI middleware (covers both ``http`` and ``websocket`` scopes)."""

    def __init__(self, app: ASGIApp, *, token: str | None) -> None:
        self.app = app
        self.token = token

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
        problem = self.check(scope, headers)
        if problem is None:
            await self.app(scope, receive, send)
            return
        status, detail = problem
        if scope["type"] == "websocket":
            # Closing before accept makes the server answer the upgrade with HTTP 403.
            await send({"type": "websocket.close", "code": 1008, "reason": detail})
            return
        body = json.dumps({"detail": detail}).encode()
        extra = [(b"www-authenticate", b"Bearer")] if status == 401 else []
        await send({
            "type": "http.response.start",
            "status": status,
            "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()), *extra],
        })
        await send({"type": "http.response.body", "body": body})

    def check(self, scope: Scope, headers: dict[str, str]) -> tuple[int, str] | None:
        host = headers.get("host", "")
        if self.token is None and host_name(host) not in LOOPBACK_NAMES:
            return 403, "this console serves loopback only; start it with a token to expose it"
        origin = headers.get("origin")
        state_changing = scope["type"] == "websocket" or scope.get("method", "GET") not in SAFE_METHODS
        if state_changing and origin is not None and origin != "null":
            if urlsplit(origin).netloc.lower() != host.lower():
                return 403, "cross-site request refused"
        elif state_changing and origin == "null":
            return 403, "cross-site request refused"
        if self.token is not None and not token_matches(self.given_token(scope, headers), self.token):
            return 401, "missing or wrong token"
        return None

    @staticmethod
    def given_token(scope: Scope, headers: dict[str, str]) -> str | None:
        auth = headers.get("authorization", "")
        if auth.lower().startswith("bearer "):
            return auth[7:].strip()
        if "x-thermscout-token" in headers:
            return headers["x-thermscout-token"].strip()
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        values = query.get("token")
        return values[-1] if values else None
