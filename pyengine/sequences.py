"""Event-sequence length with and without critical states (thesis 6.2.3.2).

The thesis replays the events it collected twice: once with every action
an event, once with critical states deciding which actions make events
(4.4.3.2), and shows that critical states shorten the long event
sequences.  :func:`sequence_lengths` does the same with a scenario file:
it replays the file as written (its ``critical_state`` clauses) and a
copy in which every predicate of its snapshots is a critical state of one
class, ``change`` (:func:`every_action_critical`), so that every action
that makes an atom hold makes an event and the atom's going resolves it.

A *sequence* is a set of events linked through their connected events (an
event that resolves a critical state is connected to the one that made it
appear; a chain of them is one sequence); its length (ESL) is its number
of events.  An event linked to no other is a sequence of length 1.

Examples
--------
>>> print(every_action_critical("scenario(s, \\"d\\").\\nsnapshot('2026-03-02T08:00:00', kitchen, "
...                             "[on(cup_1, table), not(open(door_1))])."))
critical_class(change, 1, none).
critical_state(change, on(A0, A1), []).
critical_state(change, open(A0), []).
scenario(s, "d").
snapshot('2026-03-02T08:00:00', kitchen, [on(cup_1, table), not(open(door_1))]).
<BLANKLINE>
"""
from __future__ import annotations

import logging
import os
import statistics
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

from .frames.terms import Compound
from .gen import Var, format_clause, parse_clauses
from .memory import Memory

__all__ = ["sequence_lengths", "every_action_critical"]

log = logging.getLogger(__name__)

_CRITICAL = ("critical_class", "critical_state")


def every_action_critical(text: str) -> str:
    """The scenario ``text`` with its critical states replaced by one class,
    ``change``, of which every predicate of its snapshots (name and arity)
    is a critical state with no conditions."""
    clauses = parse_clauses(text)
    predicates: set[tuple[str, int]] = set()
    kept: list[str] = []
    for clause in clauses:
        term = clause.term
        if isinstance(term, Compound) and term.name in _CRITICAL:
            continue
        if isinstance(term, Compound) and term.name == "snapshot" and len(term.args) == 3:
            atoms = term.args[2]
            for atom in atoms if isinstance(atoms, (list, tuple)) else []:
                if isinstance(atom, Compound) and atom.name == "not" and len(atom.args) == 1:
                    atom = atom.args[0]
                if isinstance(atom, Compound):
                    predicates.add((atom.name, len(atom.args)))
                elif isinstance(atom, str):
                    predicates.add((atom, 0))
        kept.append(text[clause.start:clause.end])
    header = [format_clause(Compound("critical_class", ("change", 1, "none")))]
    for name, arity in sorted(predicates):
        pattern: Any = (Compound(name, tuple(Var(f"A{i}") for i in range(arity)))
                        if arity else name)
        header.append(format_clause(Compound("critical_state", ("change", pattern, []))))
    # the background must come before the first snapshot: put the new
    # clauses first, then the file's own in their order
    return "\n".join(header + kept) + "\n"


def _replay(path: Path) -> dict[str, Any]:
    """Replay ``path`` into a fresh memory: its events' sequences."""
    with Memory() as memory:
        memory.load_background(path)
        events = [r["event"] for r in memory.replay(path)]
        parent = {e: e for e in events}

        def find(e: str) -> str:
            while parent[e] != e:
                parent[e] = parent[parent[e]]
                e = parent[e]
            return e

        for e in events:
            for ce in memory.kb.values(e, "connected_events"):
                other = memory.kb.get(str(ce), "event")
                if other in parent:
                    parent[find(e)] = find(other)
        sizes = Counter(find(e) for e in events)
    lengths = sorted(sizes.values())
    return {"events": len(events), "sequences": len(lengths),
            "mean_esl": round(float(statistics.mean(lengths)), 3) if lengths else None,
            "longest": max(lengths, default=0),
            "by_length": {str(k): v for k, v in sorted(Counter(lengths).items())}}


def sequence_lengths(scenario: str | os.PathLike[str]) -> dict[str, Any]:
    """The events and event-sequence lengths of ``scenario`` replayed with
    its critical states (``critical``) and with every action critical
    (``every_action``)."""
    path = Path(scenario)
    text = path.read_text(encoding="utf-8")
    with tempfile.TemporaryDirectory(prefix="episodic_every_action_") as tmp:
        every = Path(tmp) / path.name
        every.write_text(every_action_critical(text), encoding="utf-8")
        log.info("%s: replaying with every action critical", path)
        every_action = _replay(every)
    log.info("%s: replaying with its critical states", path)
    return {"scenario": str(path), "critical": _replay(path), "every_action": every_action}
