"""``episodic frames show``: print a frame with its own and inherited slots.

::

    episodic frames show NAME [--memory DIR] [--ontology FILE]
"""
from __future__ import annotations

import argparse

from ..errors import EngineError
from .common import Parser, SubParsers, add_memory_options, existing_memory

__all__ = ["register"]


def _cmd_show(args: argparse.Namespace) -> int:
    from ..frames.view import render
    from ..kb import KnowledgeBase

    existing_memory(args)
    with KnowledgeBase(args.memory, ontology=args.ontology,
                       read_only=args.memory is not None) as kb:
        try:
            view = kb.frame(args.name)
        except EngineError as err:
            raise EngineError(f"frame {args.name!r}: {err.message}", err.kind, err.culprit) from None
        print(render(view))
    return 0


def register(sub: SubParsers) -> None:
    """Add the ``frames`` command group to the ``episodic`` parser."""
    frames = sub.add_parser("frames", help="inspect frames")
    fsub = frames.add_subparsers(dest="frames_command", required=True, parser_class=Parser)
    show = fsub.add_parser("show", help="print a frame with its own and inherited slots")
    show.add_argument("name", help="the frame's name")
    add_memory_options(show)
    show.set_defaults(func=_cmd_show)
