"""``episodic query``, ``episodic retrieve`` and ``episodic expect``: asking a stored memory.

::

    episodic query --memory DIR [--type T] [--about O] [--since TIME] [--until TIME]
                   [--weekday D] [--part-of-day P] [--where ROOM] [--critical C]
                   [--kind K] [--sequence EVENT] [--desc] [--limit N] [--offset N] [--json]
    episodic retrieve --memory DIR [--effect LITERAL]... [--time TIME] [--weekday D]
                   [--part-of-day P] [--where ROOM] [--about O] [--prohibit EVENT]...
                   [--before T] [--after T] [--limit N] [--json]
    episodic expect EVENT --memory DIR [--json]

The memory is opened to read only, beside its writer if it has one.
"""
from __future__ import annotations

import argparse
import json
from typing import Any

from ..bridge import query_once
from ..frames.terms import Value, from_prolog
from .common import SubParsers, UsageError, add_memory_options

__all__ = ["register", "parse_literal"]

_Q_READ = "pyterm:py_read(S, T)"


def parse_literal(text: str) -> Value:
    """The ground term written in ``text`` (``on(glass_1, floor)``).

    Raises
    ------
    UsageError
        Naming the text, when it is no ground term.
    """
    from ..errors import EngineError
    try:
        answer = query_once(_Q_READ, S=text)
    except EngineError as err:
        raise UsageError(f"episodic: {text!r}: not a ground Prolog term ({err.message})") from None
    assert answer is not None
    return from_prolog(answer["T"])


def _memory(args: argparse.Namespace) -> Any:
    from ..memory import Memory

    if args.memory is None or not args.memory.is_dir():
        raise UsageError(f"episodic: {args.memory or '--memory'}: no such memory (a directory)")
    return Memory(args.memory, ontology=args.ontology, read_only=True)


def _cmd_query(args: argparse.Namespace) -> int:
    with _memory(args) as memory:
        found = memory.episodes(type=args.type, since=args.since, until=args.until,
                                weekday=args.weekday, part_of_day=args.part_of_day,
                                where=args.where, about=args.about, critical=args.critical,
                                kind=args.kind, sequence=args.sequence,
                                order="desc" if args.desc else "asc", limit=args.limit,
                                offset=args.offset)
    for e in found:
        if args.json:
            print(json.dumps(e.as_dict()))
        else:
            print(f"{e.id:10s} {e.time}  {e.type or 'none':28s} {e.critical:14s} {e.kind:8s} "
                  f"{e.place or '-':12s} {', '.join(map(str, e.effects))}")
    if not args.json:
        print(f"{len(found)} episodes")
    return 0


def _cmd_retrieve(args: argparse.Namespace) -> int:
    effects = [parse_literal(t) for t in args.effect]
    with _memory(args) as memory:
        matches = memory.retrieve(effects, time=args.time, weekday=args.weekday,
                                  part_of_day=args.part_of_day, where=args.where,
                                  about=args.about, limit=args.limit, prohibit=args.prohibit,
                                  before=args.before, after=args.after)
        episodes = {m.episode: memory.episode(m.episode) for m in matches}
    for m in matches:
        e = episodes[m.episode]
        if args.json:
            print(json.dumps({**m.as_dict(), "time": e.time, "type": e.type}))
        else:
            typed = f" (policy of {m.typed})" if m.typed else ""
            print(f"{m.episode:10s} {e.time}  {e.type or 'none':28s} score {m.score:.3f}{typed}")
            for s in m.slots:
                print(f"    {s.item}: {s.how} (+{s.weight:g})")
    if not args.json and not matches:
        print("no episode matches the cue")
    return 0


def _cmd_expect(args: argparse.Namespace) -> int:
    with _memory(args) as memory:
        x = memory.expect(args.event)
    if args.json:
        print(json.dumps({"event": args.event, **x.as_dict()}))
        return 0
    if x.type is None:
        print(f"{args.event}: no type, so nothing is expected")
        return 0
    print(f"{args.event} ({x.type}): {x.occurrences} earlier occurrences")
    for title, fs in (("followed by", x.follows), ("resolved by", x.resolved_by)):
        for f in fs:
            print(f"  {title} {f.type or 'an unknown type'}: {f.count} of {x.occurrences} "
                  f"({100 * f.share:.0f}%), after {f.delay / 60:.0f} min (median)")
    return 0


def _when_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--weekday", choices=["monday", "tuesday", "wednesday", "thursday",
                                         "friday", "saturday", "sunday"])
    p.add_argument("--part-of-day", choices=["morning", "afternoon", "evening", "night"])
    p.add_argument("--where", metavar="ROOM", help="a room (the robot's place)")
    p.add_argument("--about", metavar="OBJECT", help="an object or person involved")


def register(sub: SubParsers) -> None:
    """Add ``query``, ``retrieve`` and ``expect`` to the ``episodic`` parser."""
    q = sub.add_parser("query", help="list the stored episodes that pass the filters")
    q.add_argument("--type", help="of this event type or a type below it")
    q.add_argument("--since", metavar="TIME", help="ended at or after (ISO 8601, or YYYY-MM-DD)")
    q.add_argument("--until", metavar="TIME", help="ended before (ISO 8601, or YYYY-MM-DD)")
    _when_options(q)
    q.add_argument("--critical", metavar="CLASS", help="of a critical state of this class or below")
    q.add_argument("--kind", choices=["appears", "resolves"])
    q.add_argument("--sequence", metavar="EVENT", help="in the sequence of this episode")
    q.add_argument("--desc", action="store_true", help="newest first")
    q.add_argument("--limit", type=int, metavar="N")
    q.add_argument("--offset", type=int, default=0, metavar="N")
    q.add_argument("--json", action="store_true", help="one JSON object per episode")
    add_memory_options(q)
    q.set_defaults(func=_cmd_query)

    r = sub.add_parser("retrieve", help="the stored episodes most like a cue, explained")
    r.add_argument("--effect", action="append", default=[], metavar="LITERAL",
                   help="a literal observed to start holding, e.g. 'at_house(jack)' (repeatable)")
    r.add_argument("--time", metavar="TIME", help="when (ISO 8601)")
    _when_options(r)
    r.add_argument("--prohibit", action="append", default=[], metavar="EVENT",
                   help="never this episode (repeatable)")
    r.add_argument("--before", metavar="TIME_OR_EVENT")
    r.add_argument("--after", metavar="TIME_OR_EVENT")
    r.add_argument("--limit", type=int, default=3, metavar="N")
    r.add_argument("--json", action="store_true", help="one JSON object per match")
    add_memory_options(r)
    r.set_defaults(func=_cmd_retrieve)

    x = sub.add_parser("expect", help="what usually follows an episode's type")
    x.add_argument("event", help="the episode (as in the output of run --json or query)")
    x.add_argument("--json", action="store_true", help="one JSON object")
    add_memory_options(x)
    x.set_defaults(func=_cmd_expect)


