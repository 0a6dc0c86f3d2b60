"""evaluate.heartrate metrics and the heartrate / evaluate heartrate commands on toy scenes."""

import json

import numpy as np
import pytest

from thermscout.cli import main
from thermscout.evaluate.heartrate import Case, Tally, evaluate_cases, format_table
from thermscout.io import write_frames
from thermscout.vitals.toy import toy_frames, toy_scene

FPS = 30.0


@pytest.fixture(scope="module")
def scenes():
    live = toy_scene(bpm=66.0, seconds=12.0, size=40, rng=21)
    dead = toy_scene(bpm=None, seconds=12.0, size=40, rng=22)
    return live, dead


def test_tally_metrics_known_answer():
    t = Tally(est=[60.0, 72.0, 90.0], true=[62.0, 71.0, 84.0], nulls=1, negatives=4, false_pos=1)
    m = t.metrics()
    assert m["mae"] == pytest.approx(3.0)
    assert m["rmse"] == pytest.approx(np.sqrt((4 + 1 + 36) / 3))
    assert m["within_5"] == pytest.approx(2 / 3)
    assert m["coverage"] == pytest.approx(0.75)
    assert m["false_positive_rate"] == pytest.approx(0.25)
    assert m["pearson_r"] > 0.95


def test_evaluate_cases_live_and_pulseless(scenes):
    (fl, tl), (fd, td) = scenes
    cases = [Case("live", toy_frames(fl, FPS), tl), Case("dead", toy_frames(fd, FPS), td)]
    res = evaluate_cases(cases, roi_modes=("given",), window_s=10.0)
    paper, base = res["paper/given"], res["baseline/given"]
    assert paper["n"] >= 1 and paper["mae"] < 2.0
    assert paper["negatives"] >= 1 and paper["false_positive_rate"] == 0.0
    assert base["n"] + base["coverage"] >= 0  # the baseline ran beside it
    assert "paper/given" in format_table(res)


def write_case(tmp_path, frames, truth, name):
    d = tmp_path / name
    ck = np.rint(frames * 100).astype(np.uint16)
    write_frames(d, list(ck), fps=FPS, units="centikelvin")
    (d / "truth.json").write_text(json.dumps(truth))
    return d


def test_heartrate_cli_with_roi_and_plots(tmp_path, scenes):
    (fl, tl), _ = scenes
    d = write_case(tmp_path, fl, tl, "live")
    out = tmp_path / "hr.json"
    x, y, w, h = tl["frames"][0]["people"][0]["arteries"]["carotid"]
    (d / "000100.png").write_bytes(b"not a png")  # one corrupt frame: skipped, one sample fewer
    rc = main(["heartrate", str(d), "--json", str(out), "--roi", f"{x},{y},{w},{h}",
               "--plot", str(tmp_path / "figs")])
    assert rc == 0
    res = json.loads(out.read_text())
    assert res["bpm"] == pytest.approx(66.0, abs=2.0)
    assert res["roi"] == [x, y, w, h] and 0.5 < res["confidence"] <= 1.0
    assert res["skipped_frames"] == 1
    assert {"breaths_per_min", "series"} <= set(res) and res["series"][-1]["bpm"] is not None
    assert res["series"][-1]["t"] == pytest.approx(11.0, abs=0.1)
    assert sorted(p.name for p in (tmp_path / "figs").iterdir()) == [
        "fig7_signal.png", "fig8_scalogram.png", "fig9_spectrum.png"]


def test_heartrate_cli_pulseless_is_null(tmp_path, scenes):
    _, (fd, td) = scenes
    d = write_case(tmp_path, fd, td, "dead")
    out = tmp_path / "hr.json"
    assert main(["heartrate", str(d), "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    assert res["bpm"] is None and res["reason"].startswith("no credible pulse")


def test_heartrate_cli_bad_roi(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["heartrate", str(tmp_path), "--json", str(tmp_path / "o.json"), "--roi", "1,2,3"])
    assert "X,Y,W,H" in capsys.readouterr().err


def test_evaluate_heartrate_cli_on_folders(tmp_path, scenes, capsys):
    (fl, tl), (fd, td) = scenes
    dirs = [write_case(tmp_path, fl, tl, "a"), write_case(tmp_path, fd, td, "b")]
    out = tmp_path / "m.json"
    assert main(["evaluate", "heartrate", *map(str, dirs), "--window", "10", "--roi-modes",
                 "given", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "paper/given" in text and "baseline/given" in text
    m = json.loads(out.read_text())
    assert m["paper/given"]["mae"] < 2.0 and m["paper/given"]["false_positive_rate"] == 0.0


def test_evaluate_heartrate_cli_bad_modes(capsys):
    assert main(["evaluate", "heartrate", "--roi-modes", "nope"]) == 2
    assert "--roi-modes" in capsys.readouterr().err


def test_evaluate_heartrate_cli_missing_truth(tmp_path, capsys):
    (tmp_path / "x").mkdir()
    assert main(["evaluate", "heartrate", str(tmp_path / "x")]) == 2
    assert "truth.json" in capsys.readouterr().err
