"""The ``episodic`` command line.

Examples
--------
::

    episodic frames show event
    episodic frames show jack_visits --memory memory/

Bad input (an unknown frame, a malformed file, a wrong argument) is reported
in one line, ``episodic: INPUT: PROBLEM``, with exit code 2.
"""
from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from .errors import EngineError

__all__ = ["main", "UsageError", "existing_memory"]

log = logging.getLogger("pyengine")


class UsageError(Exception):
    """Bad input on the command line: exit code 2 with one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, no usage dump
        raise UsageError(f"{self.prog}: {message} (see --help)")


def _cmd_frames_show(args: argparse.Namespace) -> int:
    from .frames.view import render
    from .kb import KnowledgeBase

    existing_memory(args)
    with KnowledgeBase(args.memory, ontology=args.ontology) as kb:
        try:
            view = kb.frame(args.name)
        except EngineError as err:
            raise EngineError(f"frame {args.name!r}: {err.message}", err.kind, err.culprit) from None
        print(render(view))
    return 0


def existing_memory(args: argparse.Namespace) -> None:
    """A command that only reads a memory must not create one."""
    if args.memory is not None and not args.memory.is_dir():
        raise UsageError(f"episodic: {args.memory}: no such memory (a directory)")


def _add_memory_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--memory", type=Path, metavar="DIR",
                   help="the directory of a stored memory (default: none, the ontology only)")
    p.add_argument("--ontology", type=Path, action="append", default=[], metavar="FILE",
                   help="an ontology file to load after the core one (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``episodic``."""
    parser = _Parser(prog="episodic", description="Episodic memory for cognitive robots.")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    frames = sub.add_parser("frames", help="inspect frames")
    fsub = frames.add_subparsers(dest="frames_command", required=True, parser_class=_Parser)
    show = fsub.add_parser("show", help="print a frame with its own and inherited slots")
    show.add_argument("name", help="the frame's name")
    _add_memory_options(show)
    show.set_defaults(func=_cmd_frames_show)

    for register in _extensions():
        register(sub)
    return parser


def _extensions() -> list[Callable[[argparse._SubParsersAction], None]]:
    from .commands import register as memory
    from .topo.commands import register as topo

    return [topo, memory]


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
