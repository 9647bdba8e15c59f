"""What a scenario file says happened, computed from the file alone.

The episode-query tests compare the engine's answers with these.  Nothing
here asks the engine: the file is read and replayed by the generators'
own Python reader and world of FORMAT.md (:mod:`pyengine.gen`, which
shares no code with the Prolog engine), and the events, their places,
objects, critical classes and links follow from FORMAT.md's rules.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from pyengine.frames.terms import Compound, Value, format_term
from pyengine.gen import World, parse_clauses

__all__ = ["Truth", "TruthEvent", "truth_of", "part_of_day", "term_text"]


def term_text(t: Value) -> str:
    """A ground term as the engine writes it (``on(glass_1,floor)``)."""
    return format_term(t)


def part_of_day(hour: int) -> str:
    """The parts of the day as the engine's time frames name them (README)."""
    if 5 <= hour < 12:
        return "morning"
    if 12 <= hour < 17:
        return "afternoon"
    if 17 <= hour < 21:
        return "evening"
    return "night"


@dataclass
class TruthEvent:
    """An event the scenario makes: a snapshot whose change makes or resolves a critical state."""

    index: int
    time: str
    label: str | None
    place: str
    start_place: str
    critical: str
    kind: str
    changed: list[Compound]
    """The snapshot's effects (``not(A)`` for an atom that stopped holding)."""
    objects: set[str]
    """The arguments of the changes since the last event, this one's included."""
    appeared_in: list[int] = field(default_factory=list)
    """The events whose critical states this one resolves (its connected events)."""

    @property
    def when(self) -> datetime:
        return datetime.fromisoformat(self.time)


@dataclass
class Truth:
    """The scenario's events, in order, and the critical classes' parents."""

    events: list[TruthEvent]
    critical_parent: dict[str, str]


def _arguments(literal: Compound) -> set[str]:
    atom = literal.args[0] if literal.name == "not" else literal
    return {a for a in getattr(atom, "args", ()) if isinstance(a, str)}


def truth_of(path: Path) -> Truth:
    """Replay a scenario file by FORMAT.md's semantics, engine-free."""
    terms = [c.term for c in parse_clauses(path.read_text())]
    world = World(terms)
    parent: dict[str, str] = {}
    rank: dict[str, tuple[int, int]] = {}
    labels: dict[str, str] = {}
    for t in terms:
        if isinstance(t, Compound) and t.name == "critical_class":
            parent[str(t.args[0])] = str(t.args[2])
            rank[str(t.args[0])] = (int(t.args[1]), len(rank))
        elif isinstance(t, Compound) and t.name == "label":
            labels[str(t.args[0])] = str(t.args[1])

    def significance(cls: str) -> list[tuple[int, int]]:
        # FORMAT.md: levels inside their parent, 1 the most significant;
        # equal levels first come, first served
        up = parent.get(cls, "none")
        here = [rank.get(cls, (999, 999))]
        return here if up == "none" else significance(up) + here

    events: list[TruthEvent] = []
    open_state: dict[tuple[str, Compound], int] = {}
    start: str | None = None
    objects: set[str] = set()
    for t in terms:
        if not (isinstance(t, Compound) and t.name == "snapshot"):
            continue
        time, region, atoms = str(t.args[0]), str(t.args[1]), t.args[2]
        change = world.apply(atoms)
        if not change.effects:
            continue
        start = start or region
        for lit in change.effects:
            objects |= _arguments(lit)
        if not change.critical:
            continue
        kind = "appears" if change.appeared else "resolves"
        bindings = change.appeared or change.resolved
        order = [format_term(a) for a in atoms]

        def position(b: tuple[str, Compound]) -> int:
            text = format_term(b[1])
            for i, a in enumerate(order):
                if a in (text, f"not({text})"):
                    return i
            return len(order)

        cls = min(bindings, key=lambda b: (significance(b[0]), position(b)))[0]
        events.append(TruthEvent(
            index=len(events), time=time, label=labels.get(time), place=region,
            start_place=start, critical=cls, kind=kind, changed=list(change.effects),
            objects=objects,
            appeared_in=sorted({open_state[b] for b in change.resolved if b in open_state})))
        for b in change.resolved:
            open_state.pop(b, None)
        for b in change.appeared:
            open_state[b] = len(events) - 1
        start, objects = None, set()
    return Truth(events=events, critical_parent=parent)
