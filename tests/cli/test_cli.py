"""The command line: version, info, render, one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from thermscout.cli import build_parser, main
from thermscout.io import write_frames
from thermscout.radiometry import c_to_k, kelvin_to_centikelvin


@pytest.fixture()
def ck_dir(tmp_path: Path) -> Path:
    temp = np.full((5, 24, 32), c_to_k(20.0))
    temp[:, 8:16, 10:20] = c_to_k(34.5)
    write_frames(tmp_path / "frames", kelvin_to_centikelvin(temp), fps=10, units="centikelvin")
    return tmp_path / "frames"


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "thermscout.cli", *args], capture_output=True, text=True, timeout=120)


def test_version() -> None:
    out = run_cli("--version")
    assert out.returncode == 0 and out.stdout.startswith("thermscout ")


def test_every_command_registers() -> None:
    text = build_parser().format_help()
    for name in ("info", "render", "evaluate"):
        assert name in text


def test_info_reports_units_and_temperatures(ck_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(ck_dir), "--json"]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["frames"] == 5 and (facts["width"], facts["height"]) == (32, 24)
    assert facts["units"] == "kelvin" and facts["fps"] == 10
    assert facts["min_c"] == pytest.approx(20.0, abs=0.01) and facts["max_c"] == pytest.approx(34.5, abs=0.01)


def test_render_one_png_video_and_frames(ck_dir: Path, tmp_path: Path) -> None:
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "one.png"), "--frame", "2", "--span-c", "15,40"]) == 0
    img = cv2.imread(str(tmp_path / "one.png"))
    assert img.shape == (24, 32 + 44, 3)
    hot, cold = img[12, 15].astype(int), img[2, 2].astype(int)
    assert hot.sum() > cold.sum()
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "v.avi"), "--palette", "rainbow"]) == 0
    cap = cv2.VideoCapture(str(tmp_path / "v.avi"))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 5
    cap.release()
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "pngs")]) == 0
    assert len(list((tmp_path / "pngs").glob("*.png"))) == 5


def test_render_and_info_skip_a_corrupt_frame(ck_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (ck_dir / "000003.png").write_bytes(b"not a png")
    assert main(["info", str(ck_dir), "--json"]) == 0
    facts = json.loads(capsys.readouterr().out)
    assert facts["frames"] == 4 and facts["skipped"] == 1
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "pngs")]) == 0
    assert "1 unreadable" in capsys.readouterr().out
    names = sorted(p.name for p in (tmp_path / "pngs").glob("*.png"))
    assert names == ["000001.png", "000002.png", "000004.png", "000005.png"]  # source numbering
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "v.avi")]) == 0
    cap = cv2.VideoCapture(str(tmp_path / "v.avi"))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 4
    cap.release()
    assert main(["render", str(ck_dir), "--out", str(tmp_path / "x.png"), "--frame", "2"]) == 2
    assert "unreadable" in capsys.readouterr().err


@pytest.mark.parametrize(
    "args,needle",
    [
        (["info", "/no/such/thing"], "no such file"),
        (["render", "{dir}", "--out", "{tmp}/x.png", "--frame", "99"], "--frame 99"),
        (["render", "{dir}", "--out", "{tmp}/x.gif"], "--out"),
        (["render", "{dir}", "--out", "{tmp}/x.avi", "--span-c", "40,10"], "HI > LO"),
        (["render", "{dir}", "--out", "{tmp}/x.foo", "--frame", "0"], "cannot write this kind"),
        (["render", "{dir}", "--out", "{dir}/thermscout.json/pngs"], "cannot create the folder"),
    ],
)
def test_errors_are_one_line(ck_dir: Path, tmp_path: Path, args: list[str], needle: str) -> None:
    args = [a.format(dir=ck_dir, tmp=tmp_path) for a in args]
    out = run_cli(*args)
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    lines = [ln for ln in out.stderr.splitlines() if ln.startswith("thermscout: error:")]
    assert len(lines) == 1 and needle in lines[0]
