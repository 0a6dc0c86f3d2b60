"""One full scan of the ``victim-rubble`` preset, shared by the scan tests (it is the slow part)."""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from thermscout.scan import ScanPipeline


@dataclass
class RubbleRun:
    out: Path
    frames: list
    truth: dict
    results: list = field(default_factory=list)
    events: list = field(default_factory=list)
    committed_when_told: list = field(default_factory=list)
    pipeline: ScanPipeline | None = None
    summary: object = None


@pytest.fixture(scope="session")
def rubble_frames():
    from thermscout.synth import generate

    scene = generate("victim-rubble", seed=0)
    return list(scene.frames()), scene.truth, scene.fps


@pytest.fixture(scope="session")
def rubble_run(rubble_frames, tmp_path_factory) -> RubbleRun:
    frames, truth, fps = rubble_frames
    out = tmp_path_factory.mktemp("rubble")
    run = RubbleRun(out=out, frames=frames, truth=truth)

    def on_event(ev):
        run.events.append(ev)
        if ev["type"] == "alarm":
            # A second, independent connection must already see the row.
            db = sqlite3.connect(out / "events.sqlite")
            n = db.execute("SELECT COUNT(*) FROM alarms WHERE id = ?", (ev["alarm"]["id"],)).fetchone()[0]
            db.close()
            run.committed_when_told.append(n == 1)

    p = ScanPipeline(out, fps=fps, mode="auto", source="victim-rubble seed 0", on_event=on_event)
    for f in frames:
        run.results.append(p.process(f))
    run.summary = p.close()
    run.pipeline = p
    yield run
    p.store.close()
