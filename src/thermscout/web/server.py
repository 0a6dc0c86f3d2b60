"""``ConsoleServer``: the console's web server in a background thread of the process."""

from __future__ import annotations

import ipaddress
import logging
import secrets
import socket
import threading
from pathlib import Path
from typing import Any

from thermscout.radiometry.palette import PALETTES
from thermscout.types import Frame
from thermscout.web.app import create_app
from thermscout.web.errors import ConsoleConfigError, ConsoleError
from thermscout.web.state import ConsoleState

log = logging.getLogger("thermscout.web")

LOCAL_HOSTS = ("127.0.0.1", "::1", "localhost")  # served without a token; any other address needs one


def needs_token(host: str) -> bool:
    return host not in LOCAL_HOSTS


class ConsoleServer:
    """Serve the operator console on ``host:port`` (``port=0``: a free port).

    Any host other than 127.0.0.1 / ::1 / localhost requires a token; when none is given one is
    generated (``.token``, and in ``.url``). ``publish`` is called by the thread that runs the
    pipeline; it never blocks on the web side.
    """

    def __init__(
        self,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        token: str | None = None,
        out_dir: str | Path | None = None,
        palette: str = "iron",
    ) -> None:
        if not isinstance(port, int) or not 0 <= port <= 65535:
            raise ConsoleConfigError(f"port must be 0..65535, got {port!r}")
        if not host:
            raise ConsoleConfigError("host must not be empty")
        if token is not None and len(token) < 8:
            raise ConsoleConfigError("a token must have at least 8 characters")
        if palette not in PALETTES:
            raise ConsoleConfigError(f"unknown palette {palette!r}; choose from {', '.join(PALETTES)}")
        self.host = host
        self.token = token if token is not None or not needs_token(host) else secrets.token_urlsafe(18)
        self.generated_token = token is None and self.token is not None
        self.state = ConsoleState(palette=palette)
        if out_dir is not None:
            self.state.out_dir = Path(out_dir)
        self.app = create_app(self.state, token=self.token)
        self._port = port
        self._server: Any = None
        self._thread: threading.Thread | None = None
        self._sock: socket.socket | None = None

    # -- pipeline side ----------------------------------------------------------------------

    def publish(self, frame_result: Any, pipeline: Any | None = None) -> int:
        """Show a ``FrameResult`` of ``pipeline`` (call from the thread running the pipeline)."""
        return self.state.publish(frame_result, pipeline)

    def publish_frame(self, frame: Frame) -> int:
        """Show a bare frame (a console without a pipeline)."""
        return self.state.publish_frame(frame)

    def set_status(self, status: str, detail: str = "") -> None:
        """"running", "ended" (source finished) or "waiting" (for a source), shown in the page."""
        self.state.set_status(status, detail)

    def refresh_victims(self) -> None:
        """Re-read the pipeline's victims (e.g. right after ``pipeline.close()``)."""
        self.state.refresh_victims()

    # -- server side ------------------------------------------------------------------------

    @property
    def port(self) -> int:
        if self._sock is None:
            return self._port
        return int(self._sock.getsockname()[1])

    @property
    def base_url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}"

    @property
    def url(self) -> str:
        """The page's address (with the token when there is one)."""
        return self.base_url + "/" + (f"?token={self.token}" if self.token else "")

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def start(self) -> ConsoleServer:
        """Bind now (raises ConsoleError if the address cannot be used), then serve in a thread."""
        if self._thread is not None:
            raise ConsoleError("console server already started")
        import uvicorn

        self._sock = bind_socket(self.host, self._port)
        config = uvicorn.Config(
            self.app, log_level="warning", access_log=False, lifespan="on",
            timeout_graceful_shutdown=2, ws_max_size=1 << 16,
        )
        self._server = uvicorn.Server(config)
        started = threading.Event()
        failed: list[BaseException] = []

        def run() -> None:
            try:
                self._server.run(sockets=[self._sock])
            except BaseException as err:  # reported to start() below
                failed.append(err)
            finally:
                started.set()

        self._thread = threading.Thread(target=run, name="thermscout-console", daemon=True)
        self._thread.start()
        for _ in range(500):  # up to 10 s
            if started.wait(0.02) or self._server.started:
                break
        if failed or not self._server.started:
            self.stop()
            raise ConsoleError(f"console server did not start on {self.base_url}: {failed[0] if failed else 'unknown'}")
        log.info("console at %s", self.url)
        return self

    def stop(self) -> None:
        """Stop serving and join the thread (idempotent)."""
        if self._server is not None:
            self._server.should_exit = True
        if self._thread is not None:
            self._thread.join(timeout=10)
            if self._thread.is_alive():
                log.warning("console server thread did not stop in 10 s")
        if self._sock is not None:
            self._sock.close()
        self._thread = None

    def __enter__(self) -> ConsoleServer:
        return self.start()

    def __exit__(self, *exc: Any) -> None:
        self.stop()


def bind_socket(host: str, port: int) -> socket.socket:
    """A listening TCP socket on ``host:port`` (``localhost`` means 127.0.0.1)."""
    addr = "127.0.0.1" if host == "localhost" else host
    try:
        family = socket.AF_INET6 if ipaddress.ip_address(addr).version == 6 else socket.AF_INET
    except ValueError:
        family = socket.AF_INET  # a host name: resolved by bind()
    sock = socket.socket(family, socket.SOCK_STREAM)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((addr, port))
        sock.listen(128)
    except OSError as err:
        sock.close()
        raise ConsoleError(f"cannot listen on {host}:{port}: {err.strerror or err}") from err
    sock.set_inheritable(True)
    return sock


