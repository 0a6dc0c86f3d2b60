"""Same seed, same bytes; the CLI writes what generate makes; bad input is refused clearly."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from thermscout.cli import main
from thermscout.io import open_source
from thermscout.synth import PRESETS, SynthError, generate, load_truth, write_scene
from thermscout.types import Units


@pytest.mark.parametrize("units", ["centikelvin", "counts", "agc"])
def test_same_seed_same_bytes(units):
    a = list(generate("crowd-night", seed=7, frames=6, units=units).arrays())
    b = list(generate("crowd-night", seed=7, frames=6, units=units).arrays())
    c = list(generate("crowd-night", seed=8, frames=6, units=units).arrays())
    assert all(x.tobytes() == y.tobytes() for x, y in zip(a, b))
    assert any(x.tobytes() != y.tobytes() for x, y in zip(a, c))


def test_repeated_passes_over_one_scene_agree():
    scene = generate("warm-room", seed=3, frames=5)
    first = [a.copy() for a in scene.arrays()]
    truth = json.dumps(scene.truth)
    second = list(scene.arrays())
    assert all(np.array_equal(x, y) for x, y in zip(first, second))
    assert json.dumps(scene.truth) == truth
    assert generate("warm-room", seed=3, frames=5).truth == scene.truth


@pytest.mark.parametrize(("units", "want"), [("centikelvin", Units.KELVIN),
                                             ("counts", Units.COUNTS), ("agc", Units.AGC)])
def test_cli_round_trip_through_open_source(tmp_path, capsys, units, want):
    out = tmp_path / "scene"
    rc = main(["synth", "victim-rubble", "--out", str(out), "--frames", "8", "--seed", "2",
               "--size", "160x128", "--units", units])
    assert rc == 0
    assert "8 frames 160x128" in capsys.readouterr().out
    scene = generate("victim-rubble", seed=2, frames=8, size=(160, 128), units=units)
    expected = list(scene.frames())
    with open_source(out) as src:
        assert src.fps == 30.0 and src.count == 8 and src.size == (160, 128)
        got = list(src)
    assert [f.units for f in got] == [want] * 8
    for g, e in zip(got, expected):
        np.testing.assert_allclose(g.data, e.data, atol=1e-4)
        if want is Units.COUNTS:
            assert g.calib == e.calib
    truth = load_truth(out)
    assert truth == json.loads(json.dumps(scene.truth))
    gt = (out / "gt.txt").read_text().splitlines()
    assert len(gt) == sum(len(fr["people"]) for fr in truth["frames"])
    assert gt[0].startswith("1,")


def test_load_truth_refuses_other_json(tmp_path):
    (tmp_path / "truth.json").write_text('{"frames": []}')
    with pytest.raises(SynthError, match="not a thermscout-synth-truth"):
        load_truth(tmp_path)
    with pytest.raises(SynthError, match="cannot read truth"):
        load_truth(tmp_path / "missing.json")


def test_cli_set_overrides(tmp_path, capsys):
    out = tmp_path / "dead"
    assert main(["synth", "vitals-closeup", "--out", str(out), "--frames", "3",
                 "--set", "alive=false", "--set", "netd_k=0.07", "--set", "ffc_times_s="]) == 0
    truth = load_truth(out)
    assert truth["people"]["1"]["alive"] is False and truth["netd_k"] == 0.07
    assert truth["ffc_frames"] == []
    assert main(["synth", "vitals-closeup", "--out", str(tmp_path / "x"), "--frames", "3",
                 "--set", "pose=lying", "--set", "heart_rate_bpm=120"]) == 0
    truth = load_truth(tmp_path / "x")
    assert truth["people"]["1"]["pose"] == "supine"
    assert np.mean(truth["people"]["1"]["heart_rate_bpm"]) == pytest.approx(120, abs=4)
    assert main(["synth", "warm-room", "--out", str(tmp_path / "y"), "--set", "pose=lying"]) == 2
    assert "takes no override pose" in capsys.readouterr().err


def test_write_scene_refuses_a_folder_with_frames(tmp_path):
    scene = generate("warm-room", frames=2, size=(64, 48))
    write_scene(scene, tmp_path)
    with pytest.raises(SynthError, match="already holds frames"):
        write_scene(scene, tmp_path)


def test_cli_list_and_errors(capsys, tmp_path):
    assert main(["synth", "--list"]) == 0
    listing = capsys.readouterr().out
    for name in PRESETS:
        assert name in listing
    assert main(["synth", "no-such-scene", "--out", str(tmp_path / "x")]) == 2
    assert "unknown scenario" in capsys.readouterr().err
    assert main(["synth", "warm-room"]) == 2
    assert "--out" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["synth", "warm-room", "--out", str(tmp_path / "x"), "--size", "big"])


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"units": "furlongs"}, "units must be"),
    ({"frames": 0}, "frames must be"),
    ({"frames": 2.5}, "frames must be"),
    ({"fps": -1.0}, "fps must be"),
    ({"size": (8, 8)}, "size must be"),
    ({"size": "320"}, "size must be"),
    ({"seed": -1}, "seed must be"),
    ({"overrides": {"colour": 1}}, "takes no override colour"),
    ({"overrides": {"heart_rate_bpm": 900}}, "heart_rate_bpm must be"),
    ({"overrides": {"alive": "yes"}}, "alive must be"),
    ({"overrides": {"ffc_times_s": 5}}, "ffc_times_s must be"),
    ({"overrides": {"pose": "standing"}}, "takes no override pose"),
])
def test_generate_rejects_bad_arguments(kwargs, match):
    with pytest.raises(SynthError, match=match):
        generate("victim-rubble", **kwargs)


def test_layout_override_errors_and_dead_subject():
    with pytest.raises(SynthError, match="poses are standing and lying"):
        generate("vitals-closeup", overrides={"pose": "crawling"})
    dead = generate("vitals-closeup", frames=2, overrides={"alive": False})
    person = dead.truth["people"]["1"]
    assert not person["alive"] and person["heart_rate_bpm"] is None
    with pytest.raises(SynthError, match="is dead"):
        generate("vitals-closeup", overrides={"alive": False, "heart_rate_bpm": 70})
    with pytest.raises(SynthError, match="not JSON"):
        load_truth(__file__)


def test_overrides_change_only_what_they_name():
    base = generate("vitals-closeup", seed=1, frames=2)
    hot = generate("vitals-closeup", seed=1, frames=2, overrides={"heart_rate_bpm": 130.0,
                                                                   "netd_k": 0.04})
    assert np.mean(hot.truth["people"]["1"]["heart_rate_bpm"]) == pytest.approx(130, abs=4)
    assert hot.netd_k == 0.04
    assert hot.truth["people"]["1"]["skin_k"] == base.truth["people"]["1"]["skin_k"]
    assert hot.truth["ambient_k"] == base.truth["ambient_k"]


def test_synth_imports_no_detector_or_estimator():
    code = ("import sys, thermscout.synth; "
            "bad = [m for m in sys.modules if m.split('.')[:2] in "
            "[['thermscout', n] for n in ('detect', 'roi', 'vitals', 'track', 'scan')]]; "
            "print(bad); sys.exit(1 if bad else 0)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
