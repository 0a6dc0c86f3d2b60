"""The ``thermscout`` command line.

Each command lives in its own module of this package with ``register(subparsers, source_parent)``;
modules are found by name, so adding a command touches no shared file. A handler returns an exit
code; project errors become one line on stderr and exit 2, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import pkgutil
import sys

from thermscout import __version__
from thermscout.cli.common import source_parent
from thermscout.errors import ThermscoutError

log = logging.getLogger("thermscout")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="thermscout",
        description="Search thermal video for people and tell living victims by their pulse.",
    )
    parser.add_argument("--version", action="version", version=f"thermscout {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    parent = source_parent()
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name == "common" or info.name.startswith("_") or "_" in info.name:
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        module.register(sub, parent)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="thermscout: %(levelname)s: %(message)s",
        stream=sys.stderr,
    )
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except ThermscoutError as err:
        print(f"thermscout: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("thermscout: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except OSError as err:  # a file system refusal (permissions, disk full) the command did not name
        where = f"{err.filename}: " if err.filename else ""
        print(f"thermscout: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2
