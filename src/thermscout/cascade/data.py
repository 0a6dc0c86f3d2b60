"""Training windows: positives from crop folders, MOT/COCO truth over frames (HIT-UAV's
``annotation`` key included) or synthetic scenes; negatives as images with the targets masked;
augmentation (flips, small rotations, gain/offset, noise)."""

from __future__ import annotations

import json
import logging
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from thermscout.cascade.errors import CascadeError, SourceError
from thermscout.cascade.train import NegativeImage
from thermscout.types import Frame, Units

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm")


def to_gray8(image: Frame | np.ndarray, *, span_k: tuple[float, float] | None = None) -> np.ndarray:
    """An 8-bit grey image for the cascade: AGC frames as they are; radiometric frames linearly
    over ``span_k`` when given (``radiometry.to_display8``), else plateau-equalised
    (``equalize8``); arrays must be uint8."""
    if isinstance(image, Frame):
        if image.units is Units.AGC:
            return image.data
        from thermscout.radiometry import to_display8, to_kelvin

        if span_k is not None:
            return to_display8(image, span_k=span_k)
        return equalize8(to_kelvin(image).data)
    arr = np.asarray(image)
    if arr.ndim == 3:
        arr = cv2.cvtColor(arr, cv2.COLOR_BGR2GRAY)
    if arr.dtype != np.uint8 or arr.ndim != 2:
        raise CascadeError(f"cascade images must be 2-D uint8, got {arr.dtype} {arr.shape}")
    return arr


def equalize8(
    temp_k: np.ndarray, *, n_bins: int = 1024, plateau: float = 0.01, tail: float = 0.5
) -> np.ndarray:
    """Plateau histogram equalisation of a temperature image to 8 bit, the usual thermal-camera
    AGC: grey levels go to the temperatures that occur, each bin of the histogram over the
    robust range (``tail`` % cut at both ends) capped at ``plateau`` of the pixels so large
    flat areas do not take the whole range. A person 1 K above a hot room keeps its contrast,
    which a linear span set by a radiator or lamp flattens below OpenCV's std gate."""
    t = np.asarray(temp_k, dtype=np.float32)
    lo, hi = np.percentile(t, [tail, 100.0 - tail])
    if not hi > lo:
        hi = lo + 1e-3
    q = np.clip(((t - lo) * ((n_bins - 1) / (hi - lo))).astype(np.int32), 0, n_bins - 1)
    hist = np.minimum(np.bincount(q.ravel(), minlength=n_bins), max(1.0, plateau * t.size))
    lut = np.cumsum(hist)
    lut = np.rint(255.0 * (lut - lut[0]) / max(lut[-1] - lut[0], 1)).astype(np.uint8)
    return lut[q]


def read_gray(path: str | Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise SourceError(f"cannot read image {path}")
    return img


def _images_in(folder: str | Path) -> list[Path]:
    folder = Path(folder)
    if not folder.is_dir():
        raise SourceError(f"{folder} is not a directory")
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise SourceError(f"{folder} holds no images ({', '.join(IMAGE_SUFFIXES)})")
    return files


def load_crops(folder: str | Path, size: tuple[int, int] | None = None) -> np.ndarray:
    """Positive windows from a folder of crops, (N, H, W) uint8. With ``size`` (W, H) each crop
    is resized to it; without, all crops must already be one size."""
    crops = [read_gray(p) for p in _images_in(folder)]
    if size is not None:
        return np.stack([_resize(c, size) for c in crops])
    shapes = {c.shape for c in crops}
    if len(shapes) > 1:
        shown = ", ".join(f"{s[1]}x{s[0]}" for s in sorted(shapes)[:5])
        raise CascadeError(f"crops in {folder} have mixed sizes ({shown}); pass --size WxH")
    return np.stack(crops)


def load_negative_folder(folder: str | Path) -> list[NegativeImage]:
    return [NegativeImage(read_gray(p)) for p in _images_in(folder)]


def _resize(img: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    w, h = size
    shrink = img.shape[1] > w or img.shape[0] > h
    return cv2.resize(img, (w, h), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)


def window_box(box_xywh: Sequence[float], size: tuple[int, int], margin: float = 0.1) -> np.ndarray:
    """The window-shaped box around a target box: widened to the window aspect, plus ``margin``."""
    x, y, w, h = (float(v) for v in box_xywh)
    ww, wh = size
    aspect = ww / wh
    cx, cy = x + w / 2, y + h / 2
    if w / h < aspect:
        w = h * aspect
    else:
        h = w / aspect
    w, h = w * (1 + 2 * margin), h * (1 + 2 * margin)
    return np.array([cx - w / 2, cy - h / 2, w, h])


def crop_window(image: np.ndarray, box_xywh: Sequence[float], size: tuple[int, int]) -> np.ndarray:
    """Resample the region ``box_xywh`` of ``image`` to a (H, W) window (edges replicated)."""
    x, y, w, h = (float(v) for v in box_xywh)
    ww, wh = size
    sx, sy = w / ww, h / wh
    # affine map window pixel centres -> image; INTER_AREA-like smoothing for large shrinks
    src = image
    if min(sx, sy) > 2.0:
        k = int(min(sx, sy) / 2) * 2 + 1
        src = cv2.GaussianBlur(image, (k, k), 0)
    m = np.array([[sx, 0, x + 0.5 * sx - 0.5], [0, sy, y + 0.5 * sy - 0.5]])
    return cv2.warpAffine(
        src, m, (ww, wh), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
        borderMode=cv2.BORDER_REPLICATE,
    )


@dataclass(frozen=True)
class Annotated:
    """One image with target boxes and boxes to keep out of the negatives."""

    path: Path
    boxes_xywh: np.ndarray
    exclude_xywh: np.ndarray

    def image(self) -> np.ndarray:
        return read_gray(self.path)


def load_coco(
    json_path: str | Path,
    image_dir: str | Path,
    *,
    category: int = 0,
    exclude_categories: Iterable[int] = (2, 4),
) -> list[Annotated]:
    """Images with ``category`` boxes from COCO-style truth (``annotations`` or HIT-UAV's
    ``annotation`` key). Boxes of ``exclude_categories`` (HIT-UAV: bicycles carry riders,
    DontCare) are kept out of the negatives along with the targets."""
    try:
        data = json.loads(Path(json_path).read_text())
    except (OSError, ValueError) as err:
        raise SourceError(f"cannot read COCO truth {json_path}: {err}") from err
    anns = data.get("annotations", data.get("annotation"))
    if anns is None or "images" not in data:
        raise SourceError(f"{json_path} has no 'images' and 'annotations'/'annotation' lists")
    excl = set(exclude_categories) | {category}
    by_img: dict[int, tuple[list, list]] = {im["id"]: ([], []) for im in data["images"]}
    for a in anns:
        tgt, ex = by_img.setdefault(a["image_id"], ([], []))
        if a["category_id"] == category:
            tgt.append(a["bbox"])
        if a["category_id"] in excl:
            ex.append(a["bbox"])
    out = []
    for im in data["images"]:
        tgt, ex = by_img[im["id"]]
        out.append(
            Annotated(
                Path(image_dir) / im["file_name" if "file_name" in im else "filename"],
                np.asarray(tgt, dtype=np.float64).reshape(-1, 4),
                np.asarray(ex, dtype=np.float64).reshape(-1, 4),
            )
        )
    return out


def load_mot(gt_path: str | Path, frame_dir: str | Path | None = None) -> list[Annotated]:
    """Frames with boxes from a MOT ``gt.txt`` (frame,id,x,y,w,h,... 1-based frames) next to
    numbered frame images (000001.png ...)."""
    gt_path = Path(gt_path)
    frame_dir = Path(frame_dir) if frame_dir else gt_path.parent
    try:
        rows = np.loadtxt(gt_path, delimiter=",", ndmin=2)
    except (OSError, ValueError) as err:
        raise SourceError(f"cannot read MOT truth {gt_path}: {err}") from err
    files = _images_in(frame_dir)
    out = []
    for i, path in enumerate(files, start=1):
        boxes = rows[rows[:, 0] == i, 2:6] if len(rows) else np.zeros((0, 4))
        out.append(Annotated(path, boxes, boxes))
    return out


def positives_from_annotated(
    items: Sequence[Annotated], size: tuple[int, int], *, margin: float = 0.1, min_height: float = 0
) -> np.ndarray:
    crops = []
    for item in items:
        if not len(item.boxes_xywh):
            continue
        img = item.image()
        for b in item.boxes_xywh:
            if b[3] >= min_height and b[2] > 0:
                crops.append(crop_window(img, window_box(b, size, margin), size))
    if not crops:
        raise CascadeError("the truth holds no target boxes")
    return np.stack(crops)


def negatives_from_annotated(items: Sequence[Annotated], *, pad: float = 0.5) -> list[NegativeImage]:
    """Negative images with the targets (grown by ``pad`` of their size) excluded."""
    out = []
    for item in items:
        ex = item.exclude_xywh.copy()
        if len(ex):
            ex[:, :2] -= pad * ex[:, 2:]
            ex[:, 2:] *= 1 + 2 * pad
        out.append(NegativeImage(item.image(), ex))
    return out


def scene_samples(
    scene,
    part: str,
    size: tuple[int, int],
    *,
    every: int = 1,
    margin: float = 0.1,
    min_height: float = 6,
) -> tuple[np.ndarray, list[NegativeImage]]:
    """Positive windows of ``part`` ("person", "head", "hand_left", "hand_right", "hand") and
    negative images (people excluded) from a ``thermscout.synth`` scene."""
    pos = []
    negs = []
    for i, frame in enumerate(scene.frames()):
        if i % every:
            continue
        truth = frame.meta.get("truth") or scene.truth["frames"][i]
        img = to_gray8(frame)
        people = truth.get("people", [])
        ex = []
        for p in people:
            boxes = _part_boxes(p, part)
            # a part model learns the part against the rest of the body: only parts are masked
            ex.extend([p["box_xywh"]] if part == "person" else _part_boxes(p, part, any_size=True))
            for b in boxes:
                if b[3] >= min_height:
                    pos.append(crop_window(img, window_box(b, size, margin), size))
        ex_arr = np.asarray(ex, dtype=np.float64).reshape(-1, 4)
        if len(ex_arr):
            ex_arr[:, :2] -= 0.25 * ex_arr[:, 2:]
            ex_arr[:, 2:] *= 1.5
        negs.append(NegativeImage(img, ex_arr))
    arr = np.stack(pos) if pos else np.zeros((0, size[1], size[0]), np.uint8)
    return arr, negs


def _part_boxes(person: dict, part: str, any_size: bool = False) -> list:
    if part == "person":
        return [person["box_xywh"]] if any_size or person.get("visible", 1.0) >= 0.6 else []
    parts = person.get("parts", {})
    if part == "hand":
        return [parts[k] for k in ("hand_left", "hand_right") if k in parts]
    return [parts[part]] if part in parts else []


def augment(
    windows: np.ndarray,
    *,
    copies: int = 1,
    flip: bool = True,
    max_rotation_deg: float = 8.0,
    gain: tuple[float, float] = (0.8, 1.25),
    offset: tuple[float, float] = (-20.0, 20.0),
    noise_sigma: float = 3.0,
    rng: np.random.Generator | int | None = 0,
) -> np.ndarray:
    """The windows plus ``copies`` randomly altered versions of each: horizontal flip, rotation
    within +-``max_rotation_deg``, grey gain/offset (AGC variation) and Gaussian noise (NETD)."""
    gen = np.random.default_rng(rng)
    n, h, w = windows.shape
    out = [windows]
    centre = ((w - 1) / 2, (h - 1) / 2)
    for _ in range(copies):
        batch = np.empty_like(windows)
        for i in range(n):
            img = windows[i]
            if flip and gen.random() < 0.5:
                img = img[:, ::-1]
            ang = gen.uniform(-max_rotation_deg, max_rotation_deg)
            m = cv2.getRotationMatrix2D(centre, ang, 1.0)
            img = cv2.warpAffine(np.ascontiguousarray(img), m, (w, h), borderMode=cv2.BORDER_REPLICATE)
            v = img.astype(np.float32) * gen.uniform(*gain) + gen.uniform(*offset)
            v += gen.normal(0, noise_sigma, v.shape)
            batch[i] = np.clip(np.rint(v), 0, 255).astype(np.uint8)
        out.append(batch)
    return np.concatenate(out)


def iter_frames_gray(frames: Iterable[Frame]) -> Iterator[np.ndarray]:
    for f in frames:
        yield to_gray8(f)
