"""Fixtures of the console tests: a known-temperature scene, a running server, a real browser."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from thermscout.types import Frame, Units
from thermscout.web import ConsoleServer

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
W, H = 320, 256


def known_kelvin(i: int = 0) -> np.ndarray:
    """A frame whose every pixel temperature is known: a ramp plus a 36 °C block (frame ``i``)."""
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    temp_k = 290.0 + 0.02 * xx + 0.01 * yy + 0.01 * (i % 7)
    temp_k[100:140, 150:180] = 309.15
    return temp_k.astype(np.float32)


def known_frame(i: int = 0, fps: float = 30.0) -> Frame:
    return Frame(known_kelvin(i), i / fps, Units.KELVIN, i)


@pytest.fixture
def server() -> Iterator[ConsoleServer]:
    srv = ConsoleServer(port=0).start()
    try:
        yield srv
    finally:
        srv.stop()


@pytest.fixture(scope="module")
def browser() -> Iterator[object]:
    if not CHROMIUM.exists() or shutil.which(str(CHROMIUM)) is None:
        pytest.skip("Debian's chromium (/usr/bin/chromium) is not installed")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (PyPI) is not installed")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()
