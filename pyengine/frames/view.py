"""Read-only views of frames, as Python data.

Examples
--------
>>> from pyengine.kb import KnowledgeBase
>>> with KnowledgeBase() as kb:                     # doctest: +SKIP
...     print(render(kb.frame("time")))
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .terms import Value, from_prolog

__all__ = ["Slot", "Frame", "render"]


@dataclass(frozen=True)
class Slot:
    """One slot of a frame as seen from that frame.

    Attributes
    ----------
    name : str
    multivalued : bool
        Items of a multivalued slot are alternatives; a list held by a
        single-valued slot is one value (a conjunction).
    declared_in : str
        The frame whose declaration of the slot applies.
    facets : tuple of str
        The declaration's facets as Prolog text (``type(action)``, ...).
    values : tuple
        The values as Python data: own, inherited or default.
    values_text : tuple of str
        The same values as Prolog text.
    source : str
        ``own``, ``inherited from F``, ``default``, ``if_needed`` or ``none``.
    """

    name: str
    multivalued: bool
    declared_in: str
    facets: tuple[str, ...]
    values: tuple[Value, ...]
    values_text: tuple[str, ...]
    source: str

    @property
    def value(self) -> Value | None:
        """The value of a single-valued slot (``None`` when it has none)."""
        return self.values[0] if self.values else None


@dataclass(frozen=True)
class Frame:
    """A generic or instance frame with its own and inherited slots."""

    name: str
    kind: str
    parents: tuple[str, ...]
    ancestors: tuple[str, ...]
    slots: dict[str, Slot] = field(default_factory=dict)

    def __getitem__(self, slot: str) -> Slot:
        return self.slots[slot]

    @classmethod
    def from_prolog(cls, data: dict[str, Any]) -> "Frame":
        """Build a view from the dict made by ``py_frame/2``."""
        slots = {}
        for s in data["slots"]:
            slot = Slot(
                name=str(s["name"]),
                multivalued=s["multivalued"] in (True, "true"),
                declared_in=str(s["declared_in"]),
                facets=tuple(str(f) for f in s["facets"]),
                values=tuple(from_prolog(v) for v in s["values"]),
                values_text=tuple(str(v) for v in s["values_text"]),
                source=str(s["source"]),
            )
            slots[slot.name] = slot
        return cls(name=str(data["name"]), kind=str(data["kind"]),
                   parents=tuple(map(str, data["parents"])),
                   ancestors=tuple(map(str, data["ancestors"])), slots=slots)


def _shorten(text: str, width: int = 34) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def render(frame: Frame) -> str:
    """A frame as text for a person: a header, its isa links, a table of slots."""
    lines = [f"{frame.name}  ({frame.kind} frame)"]
    lines.append("  isa: " + (", ".join(frame.parents) if frame.parents else "(none)"))
    if len(frame.ancestors) > len(frame.parents):
        lines.append("  ancestors: " + ", ".join(frame.ancestors))
    if not frame.slots:
        lines.append("  no slots")
        return "\n".join(lines)
    rows = [("slot", "kind", "facets", "declared in", "value")]
    for slot in frame.slots.values():
        facets = _shorten(", ".join(f for f in slot.facets if f != "multivalued") or "-")
        if slot.values_text:
            value = " | ".join(slot.values_text) if slot.multivalued else slot.values_text[0]
            if slot.source != "own":
                value += f"  ({slot.source})"
        elif slot.source == "if_needed":
            value = "(computed when needed)"
        else:
            value = "-"
        rows.append((slot.name, "multi" if slot.multivalued else "single", facets,
                     slot.declared_in, value))
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    for r in rows:
        cells = [c.ljust(w) for c, w in zip(r[:4], widths)]
        lines.append("  " + "  ".join(cells) + "  " + r[4])
    return "\n".join(lines)
