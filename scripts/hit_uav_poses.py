"""Camera poses of HIT-UAV images, from their file names, for ``thermscout detect --poses``.

    python scripts/hit_uav_poses.py ../shared/data/hit_uav/test > poses.csv

HIT-UAV names its images ``<scene>_<altitude_m>_<pitch_deg>_<weather>_<index>.jpg`` (its
SOURCE.txt); the drone flies over flat ground, so altitude is the camera's height over it.
Names that do not follow the pattern are reported on stderr and left out.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

NAME = re.compile(r"^[01]_(\d+)_(\d+)_[01]_\d+\.(jpg|png)$", re.IGNORECASE)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, help="a folder of HIT-UAV images")
    args = ap.parse_args(argv)
    if not args.folder.is_dir():
        print(f"{args.folder}: not a folder", file=sys.stderr)
        return 2
    rows, skipped = [], 0
    for path in sorted(args.folder.iterdir()):
        m = NAME.match(path.name)
        if m is None:
            skipped += path.suffix.lower() in (".jpg", ".png")
            continue
        rows.append(f"{path.name},{int(m.group(1))},{int(m.group(2))}")
    if skipped:
        print(f"{skipped} image(s) without <scene>_<altitude>_<pitch>_<weather>_<index> names left out", file=sys.stderr)
    if not rows:
        print(f"{args.folder}: no HIT-UAV image names", file=sys.stderr)
        return 2
    sys.stdout.write("file,height_m,pitch_deg\n" + "\n".join(rows) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
