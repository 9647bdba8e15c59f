"""Benchmark event types and their synthesised instances (thesis 6.2.2), from Python.

A benchmark file (``ontology/benchmark/``, format in ``prolog/synth.pl``)
holds event types as generic frames with a first observation's values, a
hand-crafted recall policy each and the legal values of their slots.
:func:`load_benchmark` puts them in a knowledge base, :func:`synthesise`
makes instances of a type that the hand-crafted policies agree on, and
:func:`hand_crafted` asks a type's hand-crafted policy about a frame.

Examples
--------
>>> from pyengine.kb import KnowledgeBase
>>> with KnowledgeBase() as kb:
...     types = load_benchmark(kb, EXAMPLE)
...     batch = synthesise(kb, "glass_breaks", 3, others=types, seed=1)
...     types, len(batch.instances), [hand_crafted(kb, "glass_breaks", i) for i in batch.instances]
(['glass_breaks', 'jack_visits_monday_morning', 'jack_visits_friday_evening'], 3, ['match', 'match', 'match'])
"""
from __future__ import annotations

import importlib.resources
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from .bridge import query_once
from .frames.terms import Compound, to_prolog
from .kb import KnowledgeBase
from .training import Label

__all__ = ["EXAMPLE", "Batch", "load_benchmark", "sequences", "synthesise", "noisy",
           "hand_crafted", "leaves"]

EXAMPLE = Path(str(importlib.resources.files("pyengine.ontology") / "benchmark" / "example.pl"))
"""The three-type example benchmark shipped with the engine."""

_Q_LOAD = "pyterm:py_decode(F0, _F), synth:synth_load(_F, Types)"
_Q_SEQUENCES = "findall(_N-_Ts, synth:synth_sequence(_N, _Ts), _Ps), pairs_keys_values(_Ps, Ns, Tss)"
_Q_SEED = "set_random(seed(S0))"
_Q_SYNTH = ("pyterm:py_decode(G0, _G), pyterm:py_decode(O0, _O), "
            "synth:synth_instances(_G, N0, [others(_O)], Is, Rejected)")
_Q_NOISY = ("pyterm:py_decode(F0, _F), pyterm:py_decode(O0, _O), "
            "synth:synth_noisy(_F, _O, C)")
_Q_LEAVES = "pyterm:py_decode(F0, _F), synth:synth_leaves(_F, Leaves)"
_Q_HAND = ("pyterm:py_decode(G0, _G), pyterm:py_decode(F0, _F), "
           "matching:frames_match(_G, _F, C, _)")


@dataclass(frozen=True)
class Batch:
    """Instances synthesised for one type, and how many were rejected on the way."""

    type: str
    instances: list[str]
    rejected: int


def load_benchmark(kb: KnowledgeBase, path: str | os.PathLike[str]) -> list[str]:
    """Load a benchmark file into ``kb``; returns its event types in file order.

    Raises
    ------
    EngineError
        Naming the file and line of a term that is not of the format, or of
        a frame, policy or legal value that cannot be made; nothing of the
        file is kept.
    """
    kb.check_open()
    answer = query_once(_Q_LOAD, F0=str(Path(path)))
    assert answer is not None
    return [str(t) for t in answer["Types"]]


def sequences(kb: KnowledgeBase) -> dict[str, list[str]]:
    """The sequence types of the loaded benchmarks, each its event types in order."""
    kb.check_open()
    answer = query_once(_Q_SEQUENCES)
    assert answer is not None
    return {str(n): [str(t) for t in ts] for n, ts in zip(answer["Ns"], answer["Tss"])}


def synthesise(kb: KnowledgeBase, type: str, n: int, *, others: Sequence[str] = (),
               seed: int | None = None) -> Batch:
    """``n`` instances of ``type`` that its hand-crafted policy matches and
    none of ``others`` does (algorithms 48 to 53 with rejection sampling).

    ``seed`` seeds Prolog's random generator first, so that the same seed
    and the same calls give the same instances.
    """
    kb.check_open()
    if n < 0:
        raise ValueError(f"n={n}: a number of instances is at least 0")
    if seed is not None:
        query_once(_Q_SEED, S0=int(seed))
    answer = query_once(_Q_SYNTH, G0=type, N0=int(n), O0=list(others))
    assert answer is not None
    return Batch(type, [str(i) for i in answer["Is"]], int(answer["Rejected"]))


def noisy(kb: KnowledgeBase, frame: str, *, missing: float = 0.0,
          distraction: float = 0.0, seed: int | None = None) -> str:
    """A copy of the synthesised ``frame`` with the stress of thesis 6.2.3.1.

    ``missing``: the probability that each leaf or list item its policy
    tests is wrong or missing; ``distraction``: irrelevant objects added to
    its other information, as a share of its generic frame's leaves (see
    ``synth_noisy/3``).  Both between 0 and 1.  ``seed`` seeds the draw
    (otherwise it goes on from Prolog's random state).
    """
    kb.check_open()
    if seed is not None:
        query_once(_Q_SEED, S0=int(seed))
    for name, value in (("missing", missing), ("distraction", distraction)):
        if not 0.0 <= value <= 1.0:
            raise ValueError(f"{name}={value}: a share between 0 and 1")
    options = [Compound("missing", (float(missing),)),
               Compound("distraction", (float(distraction),))]
    answer = query_once(_Q_NOISY, F0=frame, O0=to_prolog(options))
    assert answer is not None
    return str(answer["C"])


def hand_crafted(kb: KnowledgeBase, type: str, frame: str) -> Label:
    """The conclusion of ``type``'s hand-crafted policy for ``frame``."""
    kb.check_open()
    answer = query_once(_Q_HAND, G0=type, F0=frame)
    assert answer is not None
    return "match" if str(answer["C"]) == "match" else "no_match"


def leaves(kb: KnowledgeBase, frame: str) -> frozenset[str]:
    """The leaves of ``frame`` as ``Path=Value`` texts, through its nested
    frames and predicate arguments (``synth_leaves/2``): the frame as
    attribute-value pairs, which is how the case-retrieval baselines see it."""
    kb.check_open()
    answer = query_once(_Q_LEAVES, F0=frame)
    assert answer is not None
    return frozenset(str(x) for x in answer["Leaves"])
