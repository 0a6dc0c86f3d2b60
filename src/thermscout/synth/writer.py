"""``write_scene``: frames, the thermscout.json sidecar, gt.txt and truth.json in one folder."""

from __future__ import annotations

import json
from pathlib import Path

from thermscout.io import write_frames
from thermscout.synth.errors import SynthError
from thermscout.synth.scene import Scene
from thermscout.synth.truth import mot_lines


def write_scene(scene: Scene, out_dir: str | Path) -> Path:
    """Render ``scene`` into ``out_dir``: ``000001.png``... (32-bit ``.tif`` for kelvin),
    ``thermscout.json``, ``gt.txt`` (MOTChallenge, 1-based) and ``truth.json``. Returns the
    folder. Frames are rendered once; the truth is collected on the way."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SynthError(f"{out}: cannot create the output folder: {err}") from err
    if any(out.glob("[0-9]*.png")) or any(out.glob("[0-9]*.tif")):
        raise SynthError(f"{out} already holds frames; choose an empty folder")
    write_frames(out, scene.arrays(), fps=scene.fps, units=scene.units, calib=scene.calib)
    truth = scene.truth  # cached by the pass above
    (out / "gt.txt").write_text("".join(line + "\n" for line in mot_lines(truth)))
    (out / "truth.json").write_text(json.dumps(truth, separators=(",", ":")))
    return out
