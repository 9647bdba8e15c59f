"""The ``episodic`` command line: the parser of every command group, and ``main``.

Examples
--------
::

    episodic frames show event
    episodic frames show jack_visits --memory memory/
    episodic run ../shared/scenarios/household.scn --memory memory/
    episodic query --type serve_tea --since 2026-03-01 --memory memory/
    episodic topo segment map.yaml --out rooms/

Bad input (an unknown frame, a malformed file, a wrong argument) is reported
in one line, ``episodic: INPUT: PROBLEM``, with exit code 2.
"""
from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence

from ..errors import EngineError
from . import episodes, experiments, frames, memory, topo
from .common import Parser, UsageError

__all__ = ["main", "build_parser"]

log = logging.getLogger("pyengine")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``episodic``."""
    parser = Parser(prog="episodic", description="Episodic memory for cognitive robots.")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for group in (frames, topo, memory, episodes, experiments):
        group.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``episodic``; returns the exit code."""
    try:
        args = build_parser().parse_args(argv)
        logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                            format="%(name)s: %(message)s")
        for path in getattr(args, "ontology", []) or []:
            if not path.is_file():
                raise UsageError(f"episodic: {path}: no such ontology file")
        return int(args.func(args) or 0)
    except UsageError as err:
        print(str(err), file=sys.stderr)
        return 2
    except EngineError as err:
        print(f"episodic: {err.message}", file=sys.stderr)
        return 2
    except OSError as err:                       # a file or directory we cannot use
        where = f"{err.filename}: " if err.filename else ""
        print(f"episodic: {where}{err.strerror or err}", file=sys.stderr)
        return 2
    except EOFError:
        print("episodic: no answer (standard input closed)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("episodic: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
