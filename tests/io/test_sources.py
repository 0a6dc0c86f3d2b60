"""Every source round-trips frames the test writes; every bad-input branch raises clearly."""

from __future__ import annotations

import json
import os
from pathlib import Path

import cv2
import numpy as np
import pytest
import tifffile

from thermscout.errors import FrameError, SourceError
from thermscout.io import open_source, write_frames
from thermscout.radiometry import kelvin_to_centikelvin
from thermscout.types import Units

RNG = np.random.default_rng(7)
T, H, W = 6, 24, 32


def stack(kind: str) -> np.ndarray:
    if kind == "u8":
        return RNG.integers(0, 256, (T, H, W), dtype=np.uint8)
    if kind == "u16":  # centikelvin of a 20-40 °C scene
        return kelvin_to_centikelvin(RNG.uniform(293.15, 313.15, (T, H, W)))
    return RNG.uniform(290.0, 310.0, (T, H, W)).astype(np.float32)


def expected(kind: str, arr: np.ndarray) -> np.ndarray:
    return arr.astype(np.float32) / 100.0 if kind == "u16" else arr


def read_all(spec, **kw) -> tuple[list, object]:
    with open_source(spec, **kw) as src:
        return list(src), src


@pytest.mark.parametrize("kind", ["u8", "u16"])
def test_image_directory_round_trip_natural_order(tmp_path: Path, kind: str) -> None:
    arr = stack(kind)
    for i, img in enumerate(arr):  # names that sort wrong as plain strings
        cv2.imwrite(str(tmp_path / f"f{i * 5}.png"), img)
    (tmp_path / "notes.txt").write_text("ignored")
    (tmp_path / "labels.json").write_text("{}")
    frames, src = read_all(tmp_path, fps=10)
    assert len(frames) == T and src.count == T
    assert src.units is (Units.AGC if kind == "u8" else Units.KELVIN)
    for i, f in enumerate(frames):
        np.testing.assert_allclose(f.data, expected(kind, arr[i]), atol=1e-4)
        assert f.index == i and f.t_s == pytest.approx(i / 10)


def test_write_frames_sidecar_gives_fps_units_and_calib(tmp_path: Path) -> None:
    arr = stack("u16")
    write_frames(tmp_path, arr, fps=8.5, units="counts")
    frames, src = read_all(tmp_path)
    assert src.fps == 8.5 and src.units is Units.COUNTS
    np.testing.assert_array_equal(frames[3].data, arr[3])
    meta = json.loads((tmp_path / "thermscout.json").read_text())
    assert meta == {"fps": 8.5, "units": "counts"}


def test_centikelvin_png_reads_back_as_kelvin(tmp_path: Path) -> None:
    temp_k = np.linspace(280.0, 320.0, H * W).reshape(H, W)
    cv2.imwrite(str(tmp_path / "a.png"), kelvin_to_centikelvin(temp_k))
    frames, _ = read_all(tmp_path / "a.png", units="centikelvin")
    np.testing.assert_allclose(frames[0].data, temp_k, atol=0.006)


def test_decikelvin_units(tmp_path: Path) -> None:
    np.save(tmp_path / "d.npy", np.full((2, H, W), 3000, np.uint16))
    frames, _ = read_all(tmp_path / "d.npy", units="decikelvin")
    assert frames[0].data[0, 0] == pytest.approx(300.0)


@pytest.mark.parametrize("kind", ["u8", "u16", "f32"])
def test_npy_is_memory_mapped_and_round_trips(tmp_path: Path, kind: str) -> None:
    arr = stack(kind)
    np.save(tmp_path / "x.npy", arr)
    with open_source(tmp_path / "x.npy") as src:
        assert isinstance(src.array, np.memmap)
        frames = list(src)
    for i, f in enumerate(frames):
        np.testing.assert_allclose(f.data, expected(kind, arr[i]), atol=1e-4)


def test_npz_with_fps(tmp_path: Path) -> None:
    arr = stack("u8")
    np.savez(tmp_path / "x.npz", frames=arr, fps=12.0)
    frames, src = read_all(tmp_path / "x.npz")
    assert src.fps == 12.0 and len(frames) == T
    np.testing.assert_array_equal(frames[-1].data, arr[-1])


@pytest.mark.parametrize("kind", ["u8", "u16", "f32"])
def test_multipage_tiff_round_trip(tmp_path: Path, kind: str) -> None:
    arr = stack(kind)
    with tifffile.TiffWriter(tmp_path / "s.tif") as tw:
        for img in arr:
            tw.write(img, contiguous=False)
    frames, src = read_all(tmp_path / "s.tif")
    assert src.count == T
    for i, f in enumerate(frames):
        np.testing.assert_allclose(f.data, expected(kind, arr[i]), atol=1e-4)


def test_video_round_trip_with_its_frame_rate(tmp_path: Path) -> None:
    path = tmp_path / "v.avi"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), 9.0, (W * 4, H * 4), False)
    levels = [20, 90, 160, 230]
    for lv in levels:
        writer.write(np.full((H * 4, W * 4), lv, np.uint8))
    writer.release()
    frames, src = read_all(path)
    assert src.fps == pytest.approx(9.0) and src.units is Units.AGC
    assert [int(round(f.data.mean())) for f in frames] == pytest.approx(levels, abs=3)
    assert frames[2].t_s == pytest.approx(2 / 9.0)


def test_frames_are_lazy_one_at_a_time(tmp_path: Path) -> None:
    np.save(tmp_path / "x.npy", stack("u8"))
    with open_source(tmp_path / "x.npy") as src:
        it = iter(src)
        first = next(it)
        assert first.index == 0 and next(it).index == 1


# --- bad input: one test per branch -------------------------------------------------------

def test_missing_path(tmp_path: Path) -> None:
    with pytest.raises(SourceError, match="no such file"):
        open_source(tmp_path / "nope.png")


def test_empty_directory(tmp_path: Path) -> None:
    with pytest.raises(SourceError, match="no frame images"):
        open_source(tmp_path)


def test_empty_file(tmp_path: Path) -> None:
    (tmp_path / "e.mp4").write_bytes(b"")
    with pytest.raises(SourceError, match="empty file"):
        open_source(tmp_path / "e.mp4")


def pngs_with_one_truncated(folder: Path, bad: int) -> np.ndarray:
    """Write the u8 stack as numbered PNGs, frame ``bad`` cut to a third; return the stack."""
    arr = stack("u8")
    for i, img in enumerate(arr):
        cv2.imwrite(str(folder / f"{i:03d}.png"), img)
    path = folder / f"{bad:03d}.png"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 3])
    return arr


def test_corrupt_png_raises_or_is_skipped(tmp_path: Path) -> None:
    pngs_with_one_truncated(tmp_path, 2)
    with pytest.raises(FrameError, match="002.png"):
        read_all(tmp_path)
    frames, src = read_all(tmp_path, on_error="skip")
    assert [f.index for f in frames] == [0, 1, 3, 4, 5] and src.skipped == 1


def test_skipped_first_frame_keeps_the_frame_numbers(tmp_path: Path) -> None:
    arr = pngs_with_one_truncated(tmp_path, 0)
    frames, src = read_all(tmp_path, on_error="skip")
    assert [f.index for f in frames] == [1, 2, 3, 4, 5] and src.skipped == 1
    assert np.array_equal(frames[0].data, arr[1])


def test_unreadable_folder_is_a_source_error(tmp_path: Path) -> None:
    locked = tmp_path / "locked"
    locked.mkdir()
    cv2.imwrite(str(locked / "000.png"), stack("u8")[0])
    locked.chmod(0)
    try:
        if os.access(locked, os.R_OK):
            pytest.skip("running as a user who can read any folder (root)")
        with pytest.raises(SourceError, match="locked"):
            open_source(locked)
    finally:
        locked.chmod(0o755)


def test_truncated_first_frame_is_a_source_error(tmp_path: Path) -> None:
    cv2.imwrite(str(tmp_path / "a.png"), stack("u8")[0])
    (tmp_path / "a.png").write_bytes((tmp_path / "a.png").read_bytes()[:40])
    with pytest.raises(SourceError, match="first frame unreadable"):
        open_source(tmp_path / "a.png")


def test_corrupt_tiff(tmp_path: Path) -> None:
    (tmp_path / "bad.tif").write_bytes(b"II*\x00" + b"\x07" * 50)
    with pytest.raises(SourceError, match="not a readable TIFF"):
        open_source(tmp_path / "bad.tif")


def test_corrupt_video(tmp_path: Path) -> None:
    (tmp_path / "bad.avi").write_bytes(b"RIFF" + bytes(RNG.integers(0, 256, 4000, dtype=np.uint8)))
    with pytest.raises(SourceError, match="bad.avi"):
        open_source(tmp_path / "bad.avi")


def test_mixed_frame_sizes(tmp_path: Path) -> None:
    cv2.imwrite(str(tmp_path / "1.png"), np.zeros((H, W), np.uint8))
    cv2.imwrite(str(tmp_path / "2.png"), np.zeros((H + 2, W), np.uint8))
    with pytest.raises(FrameError, match="the source's frames are 32x24"):
        read_all(tmp_path)


def test_nan_filled_array(tmp_path: Path) -> None:
    arr = stack("f32")
    arr[2, 3, 4] = np.nan
    np.save(tmp_path / "n.npy", arr)
    with pytest.raises(FrameError, match="NaN"):
        read_all(tmp_path / "n.npy")


def test_wrong_shape_array(tmp_path: Path) -> None:
    np.save(tmp_path / "w.npy", np.zeros((H, W), np.uint8))
    with pytest.raises(SourceError, match=r"\(T, H, W\)"):
        open_source(tmp_path / "w.npy")


def test_units_that_do_not_fit_the_data(tmp_path: Path) -> None:
    np.save(tmp_path / "u.npy", stack("u16"))
    with pytest.raises(SourceError, match="agc needs 8-bit"):
        open_source(tmp_path / "u.npy", units="agc")


def test_units_that_never_fit_are_one_error_when_skipping(tmp_path: Path) -> None:
    """Skipping bad frames does not turn a wrong --units into a warning per frame."""
    np.save(tmp_path / "u.npy", np.repeat(stack("u16"), 4, axis=0))
    with pytest.raises(SourceError, match="the first 10 frames are unreadable: .*agc needs 8-bit"):
        open_source(tmp_path / "u.npy", units="agc", on_error="skip")
    np.save(tmp_path / "short.npy", stack("u16")[:3])
    with pytest.raises(SourceError, match=r"no readable frame \(3 unreadable\)"):
        open_source(tmp_path / "short.npy", units="agc", on_error="skip")


def test_unknown_units(tmp_path: Path) -> None:
    np.save(tmp_path / "u.npy", stack("u8"))
    with pytest.raises(SourceError, match="unknown units"):
        open_source(tmp_path / "u.npy", units="fahrenheit")


def test_unknown_suffix(tmp_path: Path) -> None:
    (tmp_path / "x.xyz").write_text("hello")
    with pytest.raises(SourceError, match="unknown kind of source"):
        open_source(tmp_path / "x.xyz")


def test_absent_camera() -> None:
    with pytest.raises(SourceError, match="cam:97 not found"):
        open_source("cam:97")


def test_bad_camera_spec() -> None:
    with pytest.raises(SourceError, match="cam:N"):
        open_source("cam:front")


def test_truncated_tiff_page_is_reported(tmp_path: Path) -> None:
    arr = stack("u16")
    with tifffile.TiffWriter(tmp_path / "s.tif") as tw:
        for img in arr:
            tw.write(img, contiguous=False)
    data = (tmp_path / "s.tif").read_bytes()
    (tmp_path / "s.tif").write_bytes(data[: len(data) // 2])
    with pytest.raises((FrameError, SourceError), match="s.tif"):
        read_all(tmp_path / "s.tif")
