import cv2
import numpy as np

from thermscout.cli import main

from .conftest import noise_images, squares


def test_train_list_and_errors(tmp_path, capsys):
    rng = np.random.default_rng(2)
    (tmp_path / "pos").mkdir()
    (tmp_path / "neg").mkdir()
    for i, w in enumerate(squares(150, rng)):
        cv2.imwrite(str(tmp_path / "pos" / f"{i:03d}.png"), w)
    for i, n in enumerate(noise_images(4, rng)):
        cv2.imwrite(str(tmp_path / "neg" / f"{i}.png"), n.image)
    out = tmp_path / "m.xml"
    rc = main(["cascade", "train", "--pos", str(tmp_path / "pos"), "--neg", str(tmp_path / "neg"),
               "--out", str(out), "--stages", "2", "--num-neg", "300", "--max-features", "300"])
    assert rc == 0
    assert not cv2.CascadeClassifier(str(out)).empty()
    err = capsys.readouterr().err
    assert "stage  0:" in err and "hit" in err and "false alarm" in err
    # negatives smaller than the window: one line, exit 2
    (tmp_path / "tiny").mkdir()
    cv2.imwrite(str(tmp_path / "tiny" / "a.png"), np.zeros((5, 5), np.uint8))
    rc = main(["cascade", "train", "--pos", str(tmp_path / "pos"), "--neg", str(tmp_path / "tiny"),
               "--out", str(tmp_path / "x.xml")])
    assert rc == 2
    assert "smaller than the 12x12 window" in capsys.readouterr().err
    (tmp_path / "none").mkdir()
    rc = main(["cascade", "train", "--pos", str(tmp_path / "none"), "--neg", str(tmp_path / "neg"),
               "--out", str(tmp_path / "y.xml")])
    assert rc == 2 and "no images" in capsys.readouterr().err


def test_list_prints_shipped_models(capsys):
    assert main(["cascade", "list"]) == 0
    out = capsys.readouterr().out
    for name in ("person", "head", "hand"):
        assert any(line.startswith(name) and ".xml" in line for line in out.splitlines())
