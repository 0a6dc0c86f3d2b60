"""``thermscout evaluate detection --truth GT --pred PRED``: paper 001's table rows and a ROC plot."""

from __future__ import annotations

import argparse
import json

from thermscout.errors import ConfigError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("detection", help="TP, FP, FN, sensitivity, precision, F-score, AUC per sequence")
    p.add_argument("--truth", nargs="+", required=True, metavar="GT",
                   help="MOT gt.txt or COCO JSON (HIT-UAV 'annotation' key works), one per sequence")
    p.add_argument("--pred", nargs="+", required=True, metavar="PRED",
                   help="MOT PRED.txt or thermscout detect --json output, paired with --truth in order")
    p.add_argument("--iou", type=float, default=0.5, help="IoU a match needs (default 0.5)")
    p.add_argument("--score", type=float, default=0.5, help="score cut for the table row (default 0.5)")
    p.add_argument("--min-visibility", type=float, default=0.0, metavar="V",
                   help="count only people at least this fraction in view (MOT17 column 9, or the "
                        "synthetic truth.json beside gt.txt); the others are ignore regions (default 0: all)")
    p.add_argument("--category", default=None, help="COCO category id or name of a person (default: 'person')")
    p.add_argument("--frames", nargs="+", default=None, metavar="DIR",
                   help="image folder of each MOT prediction, to match COCO truth by file name")
    p.add_argument("--roc", metavar="PNG", default=None, help="write the ROC curves here")
    p.add_argument("--json", action="store_true", help="print JSON rows instead of the table")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from thermscout.evaluate.detection import evaluate, format_table, load_pred, load_truth, plot_roc
    from thermscout.io.images import IMAGE_SUFFIXES, natural_key

    if len(args.truth) != len(args.pred):
        raise ConfigError(f"got {len(args.truth)} --truth files and {len(args.pred)} --pred files; pair them")
    if args.frames is not None and len(args.frames) != len(args.pred):
        raise ConfigError("give one --frames folder per --pred file")
    results = []
    for i, (t, p) in enumerate(zip(args.truth, args.pred)):
        files = None
        if args.frames is not None:
            from pathlib import Path

            folder = Path(args.frames[i])
            if not folder.is_dir():
                raise ConfigError(f"--frames {folder}: not a folder")
            files = sorted((q.name for q in folder.iterdir() if q.suffix.lower() in IMAGE_SUFFIXES), key=natural_key)
        truth = load_truth(t, category=args.category, min_visibility=args.min_visibility)
        results.append(evaluate(truth, load_pred(p, frame_files=files), iou=args.iou, score_min=args.score))
    if args.json:
        print(json.dumps([r.row() for r in results], indent=1))
    else:
        seen = f", people >= {args.min_visibility:g} visible" if args.min_visibility > 0 else ""
        print(f"IoU {args.iou:g}, score >= {args.score:g}{seen}")
        print(format_table(results))
    if args.roc:
        plot_roc(results, args.roc)
    return 0
