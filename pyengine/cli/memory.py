"""``episodic run``, ``episodic rules show`` and ``episodic train``.

::

    episodic run SCENARIO [--memory DIR] [--json]
    episodic rules show TYPE [--memory DIR]
    episodic train EVENT TYPE --memory DIR [--answers FILE]
    episodic memory forget (--type T | --about OBJECT | --before TIME) --memory DIR
    episodic memory check DIR [--json]
    episodic memory recover DIR --out NEW
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from ..errors import EngineError
from .common import (Parser, SubParsers, UsageError, add_memory_options, existing_file,
                     existing_memory)

__all__ = ["register"]


def _cmd_run(args: argparse.Namespace) -> int:
    from ..memory import Memory, score_records

    existing_file(args.scenario, "scenario file")
    records = []
    with Memory(args.memory, ontology=args.ontology) as memory:
        for record in memory.replay(args.scenario):
            records.append(record)
            if args.json:
                print(json.dumps(record), flush=True)
            else:
                mark = "ok" if record["recalled"] == record["label"] else "--"
                print(f"{record['time']}  {record['critical']:14s} recalled "
                      f"{record['recalled'] or 'none':28s} label {record['label'] or 'none':28s} {mark}")
        types = memory.types()
        unmatched = memory.unmatched_labels
    summary = {"summary": {**score_records(records).as_dict(), "types": types,
                           "labels_without_event": unmatched,
                           "scenario": str(args.scenario),
                           "memory": str(args.memory) if args.memory else None}}
    print(json.dumps(summary) if args.json else _summary_text(summary["summary"]))
    return 0


def _summary_text(s: dict[str, Any]) -> str:
    rate = "n/a" if s["after_three_rate"] is None else f"{100 * s['after_three_rate']:.1f}%"
    text = (f"{s['events']} events: {s['correct']} correct, {s['false_positive']} false positives, "
            f"{s['false_negative']} false negatives, {s['unscored']} new types; after three "
            f"labelled occurrences {s['after_three_correct']}/{s['after_three']} recalled ({rate})")
    if s["labels_without_event"]:
        lines = ", ".join(str(u["line"]) for u in s["labels_without_event"])
        text += f"; labels naming a snapshot that made no event (lines {lines})"
    return text


def _cmd_rules_show(args: argparse.Namespace) -> int:
    from ..memory import Memory

    existing_memory(args)
    with Memory(args.memory, ontology=args.ontology,
                read_only=args.memory is not None) as memory:
        try:
            print(memory.rules(args.type))
        except EngineError as err:
            known = ", ".join(sorted(memory.types())) or "none"
            raise EngineError(f"event type {args.type!r}: {err.message} (known types: {known})",
                              err.kind, err.culprit) from None
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    from ..memory import Memory, terminal_asker

    existing_memory(args)
    asker = terminal_asker
    if args.answers is not None:
        existing_file(args.answers, "answers file")
        answers = [line.strip().lower() for line in args.answers.read_text().splitlines()
                   if line.strip() and not line.lstrip().startswith("#")]
        bad = [a for a in answers if a not in ("y", "yes", "n", "no")]
        if bad:
            raise UsageError(f"episodic: {args.answers}: answers are y or n, not {bad[0]!r}")
        queue = iter(answers)

        def asker(question: dict[str, Any]) -> bool:
            try:
                return next(queue).startswith("y")
            except StopIteration:
                raise UsageError(f"episodic: {args.answers}: ran out of answers") from None

    with Memory(args.memory, ontology=args.ontology) as memory:
        asked = memory.train(args.event, args.type, asker)
        print(f"{args.event}: trained the policy of {args.type} with {len(asked)} questions")
        print(memory.rules(args.type))
    return 0


def _cmd_memory_forget(args: argparse.Namespace) -> int:
    from ..memory import Memory

    existing_memory(args)
    with Memory(args.memory, ontology=args.ontology) as memory:
        if args.type is not None:
            memory.forget(type=args.type)
            print(f"forgot the event type {args.type}")
        elif args.about is not None:
            n = memory.forget(about=args.about)
            print(f"forgot {n} episodes about {args.about}")
        else:
            n = memory.forget(before=args.before)
            print(f"forgot {n} episodes before {args.before}")
        print(f"{memory.episode_count()} episodes and {len(memory.types())} types remain")
    return 0


def _cmd_memory_check(args: argparse.Namespace) -> int:
    from ..store import check

    report = check(args.directory)
    if args.json:
        print(json.dumps(report))
    elif report["intact"]:
        print(f"{args.directory}: intact: a snapshot of {report['snapshot_parts']} parts and "
              f"{report['transactions']} transactions after it")
    else:
        for problem in report["problems"]:
            print(problem)
        print(f"{args.directory}: damaged; `episodic memory recover {args.directory} --out NEW` "
              "salvages what is intact into a new memory")
    return 0 if report["intact"] else 1


def _cmd_memory_recover(args: argparse.Namespace) -> int:
    from ..store import StoreError, recover

    try:
        report = recover(args.directory, args.out)
    except StoreError as err:
        raise UsageError(f"episodic: {err}") from None
    lost = report["snapshot_parts_lost"]
    print(f"{args.out}: {report['snapshot_parts_kept']} snapshot parts and "
          f"{report['transactions_kept']} transactions recovered from {args.directory}"
          + (f"; snapshot parts lost: {', '.join(map(str, lost))}" if lost else "")
          + (f"; stopped where {report['stopped_at']}" if report["stopped_at"] else ""))
    return 0


def register(sub: SubParsers) -> None:
    """Add ``run``, ``rules``, ``train`` and ``memory`` to the ``episodic`` parser."""

    run = sub.add_parser("run", help="replay a scenario into the memory")
    run.add_argument("scenario", type=Path, help="a scenario file (../shared/scenarios/FORMAT.md)")
    add_memory_options(run)
    run.add_argument("--json", action="store_true",
                     help="one JSON object per event, then a summary object")
    run.set_defaults(func=_cmd_run)

    rules = sub.add_parser("rules", help="the recall policies learned")
    rsub = rules.add_subparsers(dest="rules_command", required=True, parser_class=Parser)
    show = rsub.add_parser("show", help="print an event type's policy as Prolog clauses")
    show.add_argument("type", help="the event type")
    add_memory_options(show)
    show.set_defaults(func=_cmd_rules_show)

    train = sub.add_parser("train", help="train a policy on an event with a person "
                                         "(algorithms 37-39)")
    train.add_argument("event", help="the event (as in the output of run --json)")
    train.add_argument("type", help="the event type whose policy is trained")
    add_memory_options(train)
    train.add_argument("--answers", type=Path, metavar="FILE",
                       help="scripted answers, y or n one a line, instead of asking at the terminal")
    train.set_defaults(func=_cmd_train)

    mem = sub.add_parser("memory", help="manage a stored memory")
    msub = mem.add_subparsers(dest="memory_command", required=True, parser_class=Parser)
    forget = msub.add_parser("forget", help="forget an event type, the episodes about "
                                            "someone, or the episodes before a date")
    what = forget.add_mutually_exclusive_group(required=True)
    what.add_argument("--type", help="forget this event type (its episodes stay, unlabelled)")
    what.add_argument("--about", metavar="OBJECT",
                      help="forget every episode involving this object or person")
    what.add_argument("--before", metavar="TIME",
                      help="forget the episodes that ended before this local ISO 8601 time; "
                           "the types keep what they learned")
    add_memory_options(forget)
    forget.set_defaults(func=_cmd_memory_forget)

    check = msub.add_parser("check", help="check a stored memory for damage, changing nothing "
                                          "(exit 1 when damaged)")
    check.add_argument("directory", type=Path, metavar="DIR", help="the memory's directory")
    check.add_argument("--json", action="store_true", help="the report as one JSON object")
    check.set_defaults(func=_cmd_memory_check)

    recover = msub.add_parser("recover", help="salvage every intact record of a damaged memory "
                                              "into a new one")
    recover.add_argument("directory", type=Path, metavar="DIR", help="the damaged memory")
    recover.add_argument("--out", type=Path, required=True, metavar="NEW",
                         help="a new directory for what is intact")
    recover.set_defaults(func=_cmd_memory_recover)
