"""The reproducible recipe for the shipped cascades (person, head, hand) and their report.

``build_models`` trains each model from the HIT-UAV train split (person only) and synthetic
scenes, writes ``<out_dir>/<name>.xml``, and evaluates it on held-back data (HIT-UAV test split,
synthetic scenes of other seeds): ROC over stage depth, per-stage training figures.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from thermscout.cascade.data import (
    augment,
    load_coco,
    negatives_from_annotated,
    positives_from_annotated,
    scene_samples,
)
from thermscout.cascade.errors import CascadeError
from thermscout.cascade.evaluate import window_roc
from thermscout.cascade.train import StageReport, train_cascade
from thermscout.cascade.xml import write_cascade

log = logging.getLogger(__name__)

SYNTH_SCENES = ("surveillance-still", "patrol-moving", "crowd-night", "warm-room", "victim-rubble")


@dataclass(frozen=True)
class Recipe:
    name: str
    part: str
    size: tuple[int, int]
    stages: int
    n_neg: int
    max_features: int
    hit_uav_images: int = 0  # HIT-UAV train frames used (person only)
    synth_frames: int = 120  # frames generated per synthetic scene
    synth_every: int = 8
    augment_copies: int = 1
    min_height: float = 6.0
    scenes: tuple[str, ...] = SYNTH_SCENES
    extra: dict = field(default_factory=dict)


RECIPES = {
    "person": Recipe("person", "person", (12, 20), stages=10, n_neg=5000, max_features=5000,
                     hit_uav_images=600, synth_frames=120, synth_every=10, min_height=10,
                     scenes=SYNTH_SCENES[:4]),
    "head": Recipe("head", "head", (12, 12), stages=10, n_neg=3000, max_features=2000,
                   synth_frames=150, synth_every=5, augment_copies=2, min_height=5),
    "hand": Recipe("hand", "hand", (10, 10), stages=10, n_neg=3000, max_features=2000,
                   synth_frames=150, synth_every=5, augment_copies=2, min_height=4),
}


def _synth(recipe: Recipe, seed: int, frames: int, every: int):
    from thermscout.synth import generate

    pos, negs = [], []
    for i, name in enumerate(recipe.scenes):
        scene = generate(name, seed=seed + i, frames=frames)
        p, n = scene_samples(scene, recipe.part, recipe.size, every=every,
                             min_height=recipe.min_height)
        pos.append(p)
        negs.extend(n)
    return np.concatenate(pos), negs


def _hit_uav(root: Path, split: str, n_images: int, size, rng: np.random.Generator):
    items = load_coco(root / "annotations" / f"{split}.json", root / split)
    if n_images and n_images < len(items):
        items = [items[i] for i in np.sort(rng.choice(len(items), n_images, replace=False))]
    return positives_from_annotated(items, size), negatives_from_annotated(items)


def training_data(recipe: Recipe, *, data_root: Path | None, seed: int = 0, scale: float = 1.0):
    """The recipe's augmented positive windows, negative images, source counts and held-back
    sets {name: (positive windows, negative images)} (also used by the HOG baseline)."""
    rng = np.random.default_rng(seed)
    frames = max(16, int(recipe.synth_frames * scale))
    pos, negs = _synth(recipe, seed=1000 + seed, frames=frames, every=recipe.synth_every)
    sources = {"synthetic_windows": int(len(pos))}
    held = {}
    if recipe.hit_uav_images:
        if data_root is None or not (data_root / "annotations").is_dir():
            raise CascadeError(f"the {recipe.name} model needs HIT-UAV under {data_root}")
        hp, hn = _hit_uav(data_root, "train", int(recipe.hit_uav_images * scale), recipe.size, rng)
        sources["hit_uav_windows"] = int(len(hp))
        pos = np.concatenate([pos, hp])
        negs = negs + hn
        tp, tn = _hit_uav(data_root, "test", max(40, int(200 * scale)), recipe.size, rng)
        held["hit_uav_test"] = (tp, tn)
    pos = augment(pos, copies=recipe.augment_copies, rng=seed)
    sp, sn = _synth(recipe, seed=5000 + seed, frames=max(16, int(60 * scale)), every=6)
    held["synthetic"] = (sp, sn)
    return pos, negs, sources, held


def build_model(
    recipe: Recipe,
    out_dir: Path,
    *,
    data_root: Path | None,
    seed: int = 0,
    scale: float = 1.0,
    on_stage: Callable[[StageReport], None] | None = None,
) -> dict:
    """Train one shipped model; ``scale`` < 1 shrinks data and stages (smoke runs)."""
    t0 = time.process_time()
    pos, negs, sources, held = training_data(recipe, data_root=data_root, seed=seed, scale=scale)
    stages = max(2, int(round(recipe.stages * min(1.0, scale * 2))))
    res = train_cascade(
        pos, negs, stages=stages, n_neg=max(200, int(recipe.n_neg * scale)),
        max_features=recipe.max_features, rng=seed, on_stage=on_stage,
    )
    train_cpu_s = time.process_time() - t0
    path = write_cascade(
        res.cascade, out_dir / f"{recipe.name}.xml",
        comment=f"thermscout {recipe.name} cascade; trained by `thermscout cascade build-models`",
    )
    roc = {k: window_roc(res.cascade, p, n, n_neg=int(40_000 * max(scale, 0.1)))
           for k, (p, n) in held.items() if len(p)}
    return {
        "name": recipe.name,
        "path": str(path),
        "window": list(recipe.size),
        "stages": [r.to_dict() for r in res.stages],
        "stop_reason": res.stop_reason,
        "n_positives": res.n_positives,
        "train_final_false_alarm": res.final_acceptance,
        "sources": sources,
        "held_back_positives": {k: int(len(v[0])) for k, v in held.items()},
        "roc": roc,
        "train_cpu_s": train_cpu_s,
    }


def build_models(
    out_dir: Path,
    report_path: Path | None,
    *,
    data_root: Path | None,
    names: tuple[str, ...] = ("person", "head", "hand"),
    scale: float = 1.0,
    seed: int = 0,
    on_stage: Callable[[str, StageReport], None] | None = None,
) -> list[dict]:
    out = []
    for name in names:
        if name not in RECIPES:
            raise CascadeError(f"no recipe {name!r} (have {', '.join(RECIPES)})")
        cb = (lambda r, n=name: on_stage(n, r)) if on_stage else None
        out.append(build_model(RECIPES[name], Path(out_dir), data_root=data_root, seed=seed,
                               scale=scale, on_stage=cb))
    if report_path is not None:
        write_report(out, Path(report_path))
    return out


def write_report(models: list[dict], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.with_suffix(".json").write_text(json.dumps(models, indent=1))
    lines = ["# Cascade training report", "",
             "Generated by `thermscout cascade build-models`; ROC = cascade cut after k stages,",
             "hit rate on held-back positive windows, false alarms per scanned negative window.", ""]
    for m in models:
        lines += [f"## {m['name']} ({m['window'][0]}x{m['window'][1]}, {len(m['stages'])} stages)",
                  "", f"Training: {m['n_positives']} positive windows ({m['sources']}), "
                  f"{m['train_cpu_s']:.0f} s CPU; stop: {m['stop_reason']}; "
                  f"cascade false alarm on training negatives {m['train_final_false_alarm']:.2e}.",
                  "", "| stage | weak | positives | negatives | hit rate | false alarm | "
                  "acceptance before | s |", "|---|---|---|---|---|---|---|---|"]
        for s in m["stages"]:
            lines.append(f"| {s['index']} | {s['n_weak']} | {s['n_pos']} | {s['n_neg']} | "
                         f"{s['hit_rate']:.4f} | {s['false_alarm']:.3f} | {s['acceptance']:.2e} | "
                         f"{s['seconds']:.1f} |")
        for key, pts in m["roc"].items():
            lines += ["", f"Held-back ROC, {key} ({m['held_back_positives'][key]} positives):", "",
                      "| stages | hit rate | false alarm / window |", "|---|---|---|"]
            lines += [f"| {p['stages']} | {p['hit_rate']:.3f} | {p['false_alarm']:.2e} |" for p in pts]
        lines.append("")
    path.with_suffix(".md").write_text("\n".join(lines))
