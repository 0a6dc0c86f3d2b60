"""``thermscout detect SOURCE --mot PRED.txt``: people in every frame (paper 001)."""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path
from typing import Any

from thermscout.cli.common import add_pose_args, ground_from_args, open_from_args, progress
from thermscout.errors import ConfigError, FrameError, SourceError

log = logging.getLogger("thermscout.detect")


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    p = sub.add_parser("detect", parents=[parent], help="detect people; write MOT boxes, JSON, a rendered video")
    p.add_argument("--mot", metavar="PRED.txt", help="MOT rows frame,id,x,y,w,h,score,-1,-1,-1 (frame 1-based)")
    p.add_argument("--json", metavar="PATH", help="per-frame detections with file names, mode and camera shift")
    p.add_argument("--render", metavar="OUT.mp4", help="false-colour video with the detections drawn")
    p.add_argument("--mode", choices=("auto", "still", "moving", "single"), default="auto",
                   help="camera still / moving / chosen from the frames (auto) / unrelated images (single)")
    p.add_argument("--min-score", type=float, default=0.1,
                   help="write candidates from this score (default 0.1, so a ROC can be swept; 0.5 is the operating point)")
    p.add_argument("--paper-fusion", action="store_true", help="the paper's AND/OR fusion (drops people who keep still)")
    p.add_argument("--background-frac", type=float, default=None,
                   help="local background window of the heat threshold, fraction of the shorter side "
                        "(default: local 0.25; frame-wide for 8-bit frames with --agc-threshold paper)")
    p.add_argument("--agc-threshold", choices=("contrast", "paper"), default="contrast",
                   help="8-bit AGC frames: contrast to the local background in grey levels (default), "
                        "or the paper's ratio to the frame mean (eq. 1-5)")
    p.add_argument("--min-area-frac", type=float, default=None,
                   help="smallest blob as a fraction of the image area (default 1/4000, paper's B_min)")
    p.add_argument("--confirm-frames", type=int, default=None, metavar="N",
                   help="a detection scores 0.5 or more once seen in N consecutive frames "
                        "(default 3, the paper's alarm rule per detection; 1 = every frame on its own)")
    p.add_argument("--cascade-score", action="store_true",
                   help="score each candidate by the shipped person cascade (Haar, trained on thermal "
                        "images) blended with its heat score; for image collections such as HIT-UAV "
                        "(costs some 7 ms per candidate)")
    p.add_argument("--split-depth", type=float, default=None, metavar="LEVELS",
                   help="with --cascade-score: part a candidate at heat peaks this many grey levels "
                        "over the saddle between them (a group seen as one blob) where the cascade "
                        "prefers the parts (default 30; 0: never)")
    p.add_argument("--box-margin", type=int, default=0, metavar="PX",
                   help="grow every reported box by PX pixels per side (clipped to the frame), for truth "
                        "drawn round the whole person: HIT-UAV's boxes hold the mixed pixels at a person's "
                        "rim that the threshold leaves out (2 chosen on its train split; default 0)")
    add_pose_args(p)
    p.add_argument("--from-above", action="store_true",
                   help="people seen from above (drone footage as a stream): a compact speck or a blob inside "
                        "another's box may be a person (the default in --mode single and for a pitch of 60 deg or more)")
    p.add_argument("--poses", metavar="CSV",
                   help="per-image pose: CSV with header file,height_m,pitch_deg (file = image file name); "
                        "images not listed take --camera-height/--pitch if given")
    p.add_argument("--palette", default="iron", help="palette of --render")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import cv2

    from thermscout.detect import DetectError, Detector
    from thermscout.detect.confirm import OPERATING_SCORE
    from thermscout.radiometry.palette import render_frame

    if not (args.mot or args.json or args.render):
        raise ConfigError("nothing to write: give --mot, --json and/or --render")
    writer = None
    rows: list[str] = []
    frames: list[dict[str, Any]] = []
    with open_from_args(args) as src:
        src.require_temperatures()
        if src.count == 1 and args.mode in ("still", "moving"):
            raise DetectError(f"{args.source}: a single frame shows no motion; use --mode single or auto")
        extra: dict[str, Any] = {} if args.min_area_frac is None else {"min_area_frac": args.min_area_frac}
        if args.confirm_frames is not None:
            extra["confirm_frames"] = args.confirm_frames
        ground = ground_from_args(args)
        poses = read_poses(Path(args.poses), args.focal_px) if args.poses else {}
        if args.cascade_score:
            from thermscout.cascade import PersonScorer

            depth = args.split_depth
            extra["verifier"] = PersonScorer() if depth is None else PersonScorer(split_depth=depth or None)
        elif args.split_depth is not None:
            raise ConfigError("--split-depth needs --cascade-score")
        det = Detector(mode=args.mode, fps=src.fps, min_score=args.min_score,
                       paper_fusion=args.paper_fusion,
                       background_frac="auto" if args.background_frac is None else args.background_frac,
                       agc_threshold=args.agc_threshold, ground=ground, box_margin=args.box_margin,
                       side_view=False if args.from_above else None, **extra)
        n = rejected = 0  # frames read; of them, frames the detector could not use
        failed: SourceError | None = None
        interrupted = False
        # A source that breaks off or a Ctrl-C (the end of a live camera) stops the loop; the
        # outputs keep every frame read before it.
        try:
            for frame in progress(src, total=src.count, desc="detect"):
                n += 1
                num = frame.index + 1  # 1-based in source order, frames the reader skipped counted
                try:
                    dets = det.update(frame, ground=poses.get(str(frame.meta.get("file", ""))))
                except FrameError as err:  # a frame the detector cannot use: this frame only
                    rejected += 1
                    log.warning("skipped frame %d: %s", num, err)
                    continue
                for (x, y, w, h), s in zip(dets.boxes_xywh, dets.scores):
                    rows.append(f"{num},-1,{x:.0f},{y:.0f},{w:.0f},{h:.0f},{s:.4f},-1,-1,-1")
                if args.json:
                    frames.append({
                        "frame": num, "file": frame.meta.get("file"), "t_s": round(frame.t_s, 6),
                        "mode": det.mode_now, "frozen": det.frozen,
                        "camera_shift": None if det.camera_shift is None else [round(v, 3) for v in det.camera_shift],
                        "detections": [
                            {"box_xywh": [float(v) for v in b], "score": round(float(s), 4), "motion_frac": round(float(m), 4)}
                            for b, s, m in zip(dets.boxes_xywh, dets.scores, det.motion_frac)
                        ],
                    })
                if args.render:
                    img = render_frame(frame, args.palette)
                    for (x, y, w, h), s in zip(dets.boxes_xywh, dets.scores):
                        if s < OPERATING_SCORE:
                            continue
                        p0, p1 = (int(x), int(y)), (int(x + w) - 1, int(y + h) - 1)
                        cv2.rectangle(img, p0, p1, (0, 255, 0), 1)
                        cv2.putText(img, f"{s:.2f}", (p0[0], max(8, p0[1] - 2)), cv2.FONT_HERSHEY_SIMPLEX, 0.3,
                                    (0, 255, 0), 1, cv2.LINE_AA)
                    if writer is None:
                        writer = cv2.VideoWriter(args.render, cv2.VideoWriter_fourcc(*"mp4v"), src.fps,
                                                 (img.shape[1], img.shape[0]))
                        if not writer.isOpened():
                            raise SourceError(f"{args.render}: cannot open a video writer")
                    writer.write(img)
        except SourceError as err:
            failed = err
        except KeyboardInterrupt:
            interrupted = True
        if writer is not None:
            writer.release()
        skipped = rejected + src.skipped
        if n == 0 and failed is not None:
            raise failed
        if n == 0:
            raise SourceError(f"{args.source}: no frames")
        if n == rejected:
            raise FrameError(f"{args.source}: no usable frame ({skipped} skipped)")
        if n == 1 and args.mode in ("still", "moving") and not interrupted:
            raise DetectError(f"{args.source}: a single frame shows no motion; use --mode single or auto")
    if args.mot:
        _write(Path(args.mot), "\n".join(rows) + ("\n" if rows else ""))
    if args.json:
        doc = {"source": str(args.source), "mode": args.mode, "fps": src.fps, "min_score": args.min_score,
               "frames": frames}
        _write(Path(args.json), json.dumps(doc, indent=1))
    print(f"{n + src.skipped} frames{f' ({skipped} skipped)' if skipped else ''}, "
          f"{sum(1 for r in rows if float(r.split(',')[6]) >= OPERATING_SCORE)} detections "
          f"at score >= {OPERATING_SCORE} ({len(rows)} candidates written)")
    if failed is not None:
        log.error("%s (the outputs hold the frames read before it)", failed)
        return 2
    return 130 if interrupted else 0


def read_poses(path: Path, focal_px: float) -> dict[str, Any]:
    """{file name: GroundView} from a CSV with header ``file,height_m,pitch_deg``."""
    import csv

    from thermscout.detect import GroundView

    try:
        with path.open(newline="") as fh:
            rows = list(csv.reader(fh))
    except OSError as err:
        raise SourceError(f"{path}: cannot read ({err.strerror or err})") from err
    except UnicodeDecodeError as err:
        raise SourceError(f"{path}: not a text CSV") from err
    if not rows or [c.strip() for c in rows[0][:3]] != ["file", "height_m", "pitch_deg"]:
        raise ConfigError(f"{path}: the first line must be the header file,height_m,pitch_deg")
    poses: dict[str, Any] = {}
    for k, row in enumerate(rows[1:], start=2):
        if not row or not "".join(row).strip():
            continue
        try:
            poses[row[0].strip()] = GroundView(float(row[1]), float(row[2]), focal_px)
        except (IndexError, ValueError, ConfigError) as err:
            raise ConfigError(f"{path} line {k}: want file,height_m,pitch_deg ({err})") from err
    if not poses:
        raise ConfigError(f"{path}: no poses")
    return poses


def _write(path: Path, text: str) -> None:
    try:
        path.write_text(text)
    except OSError as err:
        raise SourceError(f"{path}: cannot write ({err.strerror or err})") from err
