"""What the ``episodic`` command groups share: the parser, usage errors, options.

The command groups (:mod:`pyengine.cli.frames`, :mod:`pyengine.cli.memory`,
:mod:`pyengine.cli.topo`) import this module and nothing else of the
command line; :mod:`pyengine.cli.main` imports them.
"""
from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

__all__ = ["UsageError", "Parser", "SubParsers", "add_memory_options", "existing_memory",
           "existing_file"]

SubParsers = Any
"""The object ``add_subparsers`` returns (argparse names no public type for it)."""


class UsageError(Exception):
    """Bad input on the command line: exit code 2 with one line."""


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, without the usage dump."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message} (see --help)")


def add_memory_options(p: argparse.ArgumentParser) -> None:
    """Add ``--memory DIR`` and ``--ontology FILE`` (repeatable) to a command."""
    p.add_argument("--memory", type=Path, metavar="DIR",
                   help="the directory of a stored memory (default: none, the ontology only)")
    p.add_argument("--ontology", type=Path, action="append", default=[], metavar="FILE",
                   help="an ontology file to load after the core one (repeatable)")


def existing_memory(args: argparse.Namespace) -> None:
    """A command that only reads a memory must not create one.

    Raises
    ------
    UsageError
        When ``args.memory`` is given and is not a directory.
    """
    if args.memory is not None and not args.memory.is_dir():
        raise UsageError(f"episodic: {args.memory}: no such memory (a directory)")


def existing_file(path: Path, what: str) -> Path:
    """``path`` if it is a file.

    Raises
    ------
    UsageError
        Naming the file and ``what`` it should be, when it is not one.
    """
    if not path.is_file():
        raise UsageError(f"episodic: {path}: no such {what}")
    return path
