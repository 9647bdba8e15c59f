"""``make demo``: the engine at work, from the knowledge base up.

Run as ``python -m pyengine.demo``.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from .frames.view import render
from .kb import KnowledgeBase

__all__ = ["main"]


def _section(title: str) -> None:
    print(f"\n=== {title} " + "=" * max(0, 66 - len(title)))


def demo_frames(workdir: Path) -> None:
    """Frames, inheritance, createFrameSubclass and persistence."""
    memory = workdir / "memory"
    _section("The core ontology (section 4.2.3)")
    with KnowledgeBase(memory) as kb:
        print(", ".join(sorted(f for f, k in kb.frames().items() if k == "generic")))
        print()
        print(render(kb.frame("event")))

        _section("An observed event as nested instance frames")
        t = kb.new("time", values={"year": 2026, "month": 12, "day": 14, "weekday": "monday",
                                   "hour": 9, "minute": 30, "part_of_day": "morning"})
        arrives = kb.nested("predicate", {"name": "at", "arity": 2, "arguments": ["jack", "kitchen"]})
        e = kb.new("event", values={
            "start_time": t, "end_time": t,
            "start_location": kb.nested("location", {"room_name": "hallway"}),
            "end_location": kb.nested("location", {"room_name": "kitchen"}),
            "action": kb.nested("action", {"name": "visit", "effects": [arrives]}),
        })
        print(render(kb.frame(e)))

        _section("A new event type: createFrameSubclass (algorithm 14)")
        g = kb.subclass(e, "jack_visits")
        print(render(kb.frame(g)))
        print()
        print(render(kb.frame(kb.get(g, "start_time"))))

    _section("The memory survives its process")
    with KnowledgeBase(memory) as kb:
        kinds = kb.frames()
        print(f"reopened {memory}: {sum(k == 'generic' for k in kinds.values())} generic and "
              f"{sum(k == 'instance' for k in kinds.values())} instance frames; "
              f"jack_visits made from {kb.origin('jack_visits')}")


def main() -> int:
    """Run the demo."""
    with tempfile.TemporaryDirectory(prefix="episodic-demo-") as tmp:
        demo_frames(Path(tmp))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
