"""Find or start a ROS 1 master (the processing station hosts it, paper 000 §II-A).

A master is ``rosmaster --core -p PORT``: it answers in well under a second, where ``roscore``
takes seconds and adds ``/rosout`` which nothing here needs. This module needs no rospy.
"""

from __future__ import annotations

import http.client
import logging
import os
import shutil
import signal
import socket
import subprocess
import time
import xmlrpc.client
from pathlib import Path
from urllib.parse import urlparse

from thermscout.ros.errors import MasterError, RosUnavailableError

log = logging.getLogger(__name__)

DEFAULT_MASTER_URI = "http://127.0.0.1:11311"
_LOCAL_HOSTS = {"127.0.0.1", "localhost", "::1"}


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port nobody listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def master_uri(port: int, host: str = "127.0.0.1") -> str:
    return f"http://{host}:{int(port)}"


def configure_env(uri: str | None = None, *, ros_home: str | Path | None = None) -> str:
    """Set ROS_MASTER_URI (default: the environment's, else 127.0.0.1:11311), and ROS_HOME.

    When the master is on this machine and neither ROS_HOSTNAME nor ROS_IP is set, nodes
    advertise 127.0.0.1 so nothing depends on the machine's host name resolving.
    Returns the master URI.
    """
    uri = uri or os.environ.get("ROS_MASTER_URI") or DEFAULT_MASTER_URI
    os.environ["ROS_MASTER_URI"] = uri
    host = urlparse(uri).hostname or ""
    if host in _LOCAL_HOSTS and not (os.environ.get("ROS_HOSTNAME") or os.environ.get("ROS_IP")):
        os.environ["ROS_HOSTNAME"] = "127.0.0.1"
    if ros_home is not None:
        Path(ros_home).mkdir(parents=True, exist_ok=True)
        os.environ["ROS_HOME"] = str(ros_home)
    return uri


class _TimeoutTransport(xmlrpc.client.Transport):
    def __init__(self, timeout_s: float) -> None:
        super().__init__()
        self._timeout_s = timeout_s

    def make_connection(self, host):  # type: ignore[no-untyped-def]
        conn = super().make_connection(host)
        conn.timeout = self._timeout_s
        return conn


def master_pid(uri: str, *, timeout_s: float = 1.0) -> int | None:
    """The process id of the master at ``uri``, or None when nothing answers there."""
    try:
        with xmlrpc.client.ServerProxy(uri, transport=_TimeoutTransport(timeout_s)) as proxy:
            code, _msg, pid = proxy.getPid("/thermscout_probe")
    except (OSError, http.client.HTTPException, xmlrpc.client.Error):
        return None
    return int(pid) if code == 1 else None


def wait_for_master(uri: str, *, timeout_s: float = 10.0) -> int:
    """Wait until a master answers at ``uri``; its pid. MasterError after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while True:
        pid = master_pid(uri, timeout_s=0.5)
        if pid is not None:
            return pid
        if time.monotonic() > deadline:
            raise MasterError(f"no ROS master answers at {uri} after {timeout_s:g} s")
        time.sleep(0.05)


class Master:
    """A ``rosmaster --core`` child process on this machine.

    ``Master(port)`` starts nothing; :meth:`start` does, and waits until it answers. Usable as a
    context manager. Its log goes to ``ROS_HOME/log/rosmaster-PORT.log`` when ROS_HOME is set.
    """

    def __init__(self, port: int | None = None, *, host: str = "127.0.0.1",
                 ros_home: str | Path | None = None) -> None:
        self.host = host
        self.port = int(port) if port else free_port(host)
        self.uri = master_uri(self.port, host)
        self.ros_home = Path(ros_home) if ros_home is not None else None
        self._proc: subprocess.Popen[bytes] | None = None

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc is not None else None

    @property
    def running(self) -> bool:
        return self._proc is not None and self._proc.poll() is None

    def start(self, *, timeout_s: float = 10.0) -> Master:
        if self.running:
            return self
        exe = shutil.which("rosmaster")
        if exe is None:
            raise RosUnavailableError("rosmaster is not on PATH (Debian: apt-get install ros-core)")
        if master_pid(self.uri, timeout_s=0.5) is not None:
            raise MasterError(f"a ROS master already answers at {self.uri}")
        env = dict(os.environ)
        env["ROS_MASTER_URI"] = self.uri
        env.setdefault("ROS_HOSTNAME", self.host)
        out: int | object = subprocess.DEVNULL
        home = self.ros_home or (Path(env["ROS_HOME"]) if env.get("ROS_HOME") else None)
        if home is not None:
            env["ROS_HOME"] = str(home)
            (home / "log").mkdir(parents=True, exist_ok=True)
            out = open(home / "log" / f"rosmaster-{self.port}.log", "ab")  # noqa: SIM115
        try:
            self._proc = subprocess.Popen(
                [exe, "--core", "-p", str(self.port)],
                env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                start_new_session=True,  # a Ctrl-C in the terminal reaches us, we stop it
            )
        finally:
            if not isinstance(out, int):
                out.close()  # type: ignore[attr-defined]
        deadline = time.monotonic() + timeout_s
        while True:
            if self._proc.poll() is not None:
                raise MasterError(
                    f"rosmaster on port {self.port} exited with code {self._proc.returncode}"
                )
            if master_pid(self.uri, timeout_s=0.5) == self._proc.pid:
                break
            if time.monotonic() > deadline:
                self.stop()
                raise MasterError(f"rosmaster on port {self.port} did not answer in {timeout_s:g} s")
            time.sleep(0.05)
        log.info("ROS master started at %s (pid %d)", self.uri, self._proc.pid)
        return self

    def stop(self, *, timeout_s: float = 5.0) -> None:
        proc, self._proc = self._proc, None
        if proc is None or proc.poll() is not None:
            return
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.info("ROS master at %s stopped", self.uri)

    def restart(self) -> Master:
        self.stop()
        return self.start()

    def __enter__(self) -> Master:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def ensure_master(uri: str, *, start: bool, ros_home: str | Path | None = None) -> Master | None:
    """Return None when a master answers at ``uri``; else start one there (``start``) or fail."""
    if master_pid(uri) is not None:
        return None
    if not start:
        raise MasterError(
            f"no ROS master answers at {uri}: start one (rosmaster --core) or pass --start-master"
        )
    parsed = urlparse(uri)
    if (parsed.hostname or "") not in _LOCAL_HOSTS or not parsed.port:
        raise MasterError(f"can only start a master on this machine with a port, not at {uri}")
    return Master(parsed.port, host="127.0.0.1", ros_home=ros_home).start()
