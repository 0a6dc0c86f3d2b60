"""``thermscout evaluate WHAT``: accuracy against truth; each WHAT lives in ``_evaluate_<what>.py``."""

from __future__ import annotations

import argparse
import importlib
import pkgutil

import thermscout.cli as cli_pkg


def register(sub: argparse._SubParsersAction, parent: argparse.ArgumentParser) -> None:
    p = sub.add_parser("evaluate", help="measure accuracy against ground truth")
    whats = p.add_subparsers(dest="what", metavar="WHAT")
    for info in sorted(pkgutil.iter_modules(cli_pkg.__path__), key=lambda m: m.name):
        if info.name.startswith("_evaluate_"):
            importlib.import_module(f"thermscout.cli.{info.name}").register(whats)
    p.set_defaults(func=lambda args: p.print_help() or 2)
