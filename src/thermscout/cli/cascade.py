"""``thermscout cascade``: train Haar cascades, list the shipped ones, rebuild them."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from thermscout.errors import ConfigError


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WxH, e.g. 12x20, got {text!r}") from None
    if w < 3 or h < 3:
        raise argparse.ArgumentTypeError(f"window must be at least 3x3, got {text}")
    return w, h


def register(subparsers, source_parent) -> None:
    p = subparsers.add_parser("cascade", help="train and list Haar cascades (OpenCV XML)")
    sub = p.add_subparsers(dest="cascade_command", metavar="ACTION")

    t = sub.add_parser("train", help="train a Viola-Jones cascade", description=(
        "POS: a folder of crops, a COCO json (HIT-UAV's too; --images for its frames) or a MOT "
        "gt.txt beside numbered frames. NEG: a folder of images without targets, or 'same' to "
        "sample the POS frames with the targets masked."))
    t.add_argument("--pos", required=True, help="positive crops folder, COCO .json or MOT gt.txt")
    t.add_argument("--neg", required=True, help="negative images folder, or 'same'")
    t.add_argument("--out", required=True, type=Path, help="cascade XML to write")
    t.add_argument("--size", type=_size, default=None, help="window WxH (crops are resized to it)")
    t.add_argument("--images", type=Path, default=None, help="frame folder of a COCO json")
    t.add_argument("--category", type=int, default=0, help="COCO category of the target (0)")
    t.add_argument("--stages", type=int, default=15)
    t.add_argument("--min-hit-rate", type=float, default=0.995)
    t.add_argument("--max-false-alarm", type=float, default=0.5)
    t.add_argument("--num-neg", type=int, default=None, help="negatives per stage (2x positives)")
    t.add_argument("--boost", choices=("gentle", "real"), default="gentle")
    t.add_argument("--max-weak", type=int, default=100, help="stumps per stage at most")
    t.add_argument("--max-features", type=int, default=6000, help="random Haar feature pool size")
    t.add_argument("--augment", type=int, default=0, help="augmented copies per positive")
    t.add_argument("--seed", type=int, default=0)
    t.set_defaults(func=_train)

    ls = sub.add_parser("list", help="list the shipped cascades")
    ls.set_defaults(func=_list)

    b = sub.add_parser("build-models", help="retrain the shipped models and write the report")
    b.add_argument("--out-dir", type=Path, default=None, help="where to write the XML files "
                   "(default: the package's models folder)")
    root = _checkout_root()
    b.add_argument("--report", type=Path, default=root / "docs" / "cascade_training.md",
                   help="report path (.md, plus .json beside it; default: the checkout's docs/)")
    b.add_argument("--data", type=Path, default=root.parent / "shared" / "data" / "hit_uav",
                   help="HIT-UAV folder (annotations/, train/, test/; default: ../shared/data/hit_uav "
                        "beside the checkout)")
    b.add_argument("--only", nargs="*", default=None, help="models to build (person head hand)")
    b.add_argument("--scale", type=float, default=1.0, help="shrink data/stages (< 1: smoke run)")
    b.add_argument("--seed", type=int, default=0)
    b.set_defaults(func=_build)
    p.set_defaults(func=lambda args: (p.print_help(), 2)[1])


def _checkout_root() -> Path:
    """The source checkout this package runs from (src layout), else the working directory."""
    root = Path(__file__).resolve().parents[3]
    return root if (root / "pyproject.toml").is_file() and (root / "docs").is_dir() else Path.cwd()


def _print_stage(r, name: str = "") -> None:
    print(f"{name}stage {r.index:2d}: {r.n_weak:3d} stumps  hit {r.hit_rate:.4f}  false alarm "
          f"{r.false_alarm:.3f}  (accepting {r.acceptance:.2e} of negative windows before)  "
          f"{r.seconds:.1f} s", file=sys.stderr, flush=True)


def _train(args: argparse.Namespace) -> int:
    from thermscout.cascade import data
    from thermscout.cascade.train import train_cascade
    from thermscout.cascade.xml import write_cascade

    pos_path = Path(args.pos)
    items = None
    if pos_path.is_dir():
        pos = data.load_crops(pos_path, args.size)
    elif pos_path.suffix.lower() == ".json":
        images = args.images or pos_path.parent
        items = data.load_coco(pos_path, images, category=args.category)
    elif pos_path.name.endswith(".txt"):
        items = data.load_mot(pos_path, args.images)
    else:
        raise ConfigError(f"--pos must be a folder, a COCO .json or a MOT gt.txt, got {pos_path}")
    if items is not None:
        if args.size is None:
            raise ConfigError("--size WxH is needed when positives come from truth boxes")
        pos = data.positives_from_annotated(items, args.size)
    if args.neg == "same":
        if items is None:
            raise ConfigError("--neg same needs positives from truth (COCO json or MOT gt.txt)")
        negs = data.negatives_from_annotated(items)
    else:
        negs = data.load_negative_folder(args.neg)
    if args.augment:
        pos = data.augment(pos, copies=args.augment, rng=args.seed)
    print(f"training on {len(pos)} positive windows {pos.shape[2]}x{pos.shape[1]}, "
          f"{len(negs)} negative images", file=sys.stderr)
    res = train_cascade(
        pos, negs, stages=args.stages, min_hit_rate=args.min_hit_rate,
        max_false_alarm=args.max_false_alarm, n_neg=args.num_neg, boost=args.boost,
        max_weak=args.max_weak, max_features=args.max_features, rng=args.seed,
        on_stage=_print_stage,
    )
    write_cascade(res.cascade, args.out)
    print(f"{args.out}: {len(res.cascade.stages)} stages ({res.stop_reason}); false alarm on "
          f"negative windows {res.final_acceptance:.2e}")
    return 0


def _list(args: argparse.Namespace) -> int:
    from thermscout.cascade.detect import MODELS_DIR
    from thermscout.cascade.xml import read_cascade

    paths = sorted(MODELS_DIR.glob("*.xml"))
    if not paths:
        print(f"no cascades in {MODELS_DIR}")
        return 1
    print(f"{'name':<10} {'window':>7} {'stages':>6}  path")
    for p in paths:
        c = read_cascade(p)
        print(f"{p.stem:<10} {c.width:>3}x{c.height:<3} {len(c.stages):>6}  {p}")
    return 0


def _build(args: argparse.Namespace) -> int:
    from thermscout.cascade.detect import MODELS_DIR
    from thermscout.cascade.shipped import RECIPES, build_models

    names = tuple(args.only) if args.only else tuple(RECIPES)
    data_root = args.data.resolve() if args.data.is_dir() else None
    models = build_models(
        args.out_dir or MODELS_DIR, args.report, data_root=data_root, names=names,
        scale=args.scale, seed=args.seed, on_stage=lambda n, r: _print_stage(r, f"{n}: "),
    )
    for m in models:
        print(f"{m['name']}: {len(m['stages'])} stages, {m['train_cpu_s']:.0f} s CPU -> {m['path']}")
    print(f"report: {args.report}")
    return 0
