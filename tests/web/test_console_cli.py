"""``thermscout console`` end to end: a real process, a real port, the demo scene."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest


def test_console_command_scans_serves_and_guards_an_exposed_address(tmp_path: Path) -> None:
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "thermscout.cli", "console", "--demo", "--frames", "10", "--fps", "10",
           "--speed", "0", "--host", "127.0.0.2", "--port", "0", "--out", str(out), "--no-clips"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        url_line = proc.stdout.readline()  # type: ignore[union-attr]
        token_line = proc.stdout.readline()  # type: ignore[union-attr]
        m = re.search(r"(http://127\.0\.0\.2:\d+)/\?token=(\S+)", url_line)
        assert m, url_line + proc.stderr.read()  # type: ignore[union-attr]
        base, token = m.group(1), m.group(2)
        assert token in token_line
        assert httpx.get(base + "/api/status").status_code == 401
        auth = {"Authorization": f"Bearer {token}"}
        deadline = time.monotonic() + 120
        status = {}
        while time.monotonic() < deadline:
            status = httpx.get(base + "/api/status", headers=auth).json()
            if status["status"] == "ended":
                break
            time.sleep(0.2)
        assert status["status"] == "ended", status
        assert status["seq"] == 10 and status["size"] == [320, 256]
        served = httpx.get(base + "/api/victims", headers=auth).json()
        assert served == json.loads((out / "victims.json").read_text())
        assert served["frames"] == 10
        assert httpx.get(base + "/api/frame.png", headers=auth).headers["content-type"] == "image/png"
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()  # type: ignore[union-attr]
        proc.stderr.close()  # type: ignore[union-attr]
    assert (out / "events.sqlite").exists() and (out / "report.html").exists()


def test_console_command_rejects_bad_options(capsys: pytest.CaptureFixture[str]) -> None:
    from thermscout.cli import main

    for args, message in [([], "give a SOURCE"), (["--demo", "x.avi"], "either SOURCE or --demo"),
                          (["--demo", "--speed", "-1"], "--speed"), (["--demo", "--token", "abc"], "at least 8"),
                          (["/no/such/recording.avi"], "no such file")]:
        assert main(["console", *args, "--port", "0"]) == 2, args
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err, (args, err)
