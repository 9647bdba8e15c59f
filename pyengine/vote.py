"""Voting over stored observations: a noise-robust generalisation (thesis 5.2.4).

Frame intersection drops whatever one observation lacks: friends who drink
whisky one week and beer the next end with no drink at all.  Voting keeps,
of the items seen in a multivalued slot over every stored observation, the
smallest set that explains the most observations, leaving out items too
rare to be more than noise.  The choice is an optimisation problem solved by
clingo (``asp/vote.lp``).

Examples
--------
>>> vote([["whisky"], ["beer"], ["whisky", "crisps"], ["beer"], ["whisky"]])
['beer', 'whisky']
"""
from __future__ import annotations

import importlib.resources
import logging
from collections.abc import Iterable, Mapping, Sequence
from typing import TypeVar

import clingo

from .frames.terms import Value, format_term

K = TypeVar("K")

log = logging.getLogger(__name__)

__all__ = ["vote", "vote_slots", "vote_slot"]


def _clingo_message(code: clingo.MessageCode, message: str) -> None:
    """clingo's informational messages (an empty slot: "no atoms over
    signature") go to the debug log, not to stderr."""
    log.debug("clingo: %s", message.strip())


def _asp_string(text: str) -> str:
    """``text`` inside an ASP string literal."""
    return text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")


def vote(observations: Sequence[Iterable[Value]], *, min_share: float = 0.2,
         miss_cost: int = 3, keep_cost: int = 1) -> list[Value]:
    """The items to keep, sorted by their Prolog text.

    Parameters
    ----------
    observations : sequence of iterables
        The items of the slot in each stored observation.
    min_share : float
        An item seen in fewer than this share of the observations is never
        kept.
    miss_cost, keep_cost : int
        The cost of an observation none of whose items is kept, and of
        keeping an item.
    """
    return vote_slots({0: observations}, min_share=min_share, miss_cost=miss_cost,
                      keep_cost=keep_cost)[0]


def vote_slots(slots: Mapping[K, Sequence[Iterable[Value]]], *, min_share: float = 0.2,
               miss_cost: int = 3, keep_cost: int = 1) -> dict[K, list[Value]]:
    """:func:`vote` on several slots in one solve: for each key of
    ``slots``, the items to keep of its observations (a list of the items
    of each observation that counts in the slot, in any number), sorted by
    their Prolog text."""
    if not 0.0 <= min_share <= 1.0:
        raise ValueError(f"min_share={min_share}: a share between 0 and 1")
    keys = list(slots)
    by_text: dict[str, Value] = {}
    ctl = clingo.Control([f"-c min_share={int(round(100 * min_share))}",
                          f"-c miss_cost={miss_cost}", f"-c keep_cost={keep_cost}",
                          # core-guided optimisation: the slots' costs are
                          # independent sums, which model-guided branch and
                          # bound takes minutes to prove optimal over
                          # hundreds of slots, and usc milliseconds
                          "--opt-mode=opt", "--opt-strategy=usc"], logger=_clingo_message)
    ctl.load(str(importlib.resources.files("pyengine.asp") / "vote.lp"))
    facts = []
    for s, key in enumerate(keys):
        for k, items in enumerate(slots[key]):
            facts.append(f"obs({s},{k}).")
            for item in items:
                text = format_term(item)
                by_text[text] = item
                facts.append(f'has({s},{k},"{_asp_string(text)}").')
    ctl.add("base", [], "\n".join(facts))
    ctl.ground([("base", [])])
    best: list[tuple[int, str]] = []
    with ctl.solve(yield_=True) as handle:
        for model in handle:                   # the last model is optimal
            best = [(sym.arguments[0].number, sym.arguments[1].string)
                    for sym in model.symbols(shown=True)]
    kept: dict[K, list[Value]] = {key: [] for key in keys}
    for s, text in sorted(best):
        kept[keys[s]].append(by_text[text])
    return kept


def vote_slot(kb: object, generic: str, slot: str, instances: Sequence[str], **options: float) -> list[Value]:
    """Set the multivalued ``slot`` of ``generic`` to the items voted over
    the same slot of ``instances``; returns them."""
    from .kb import KnowledgeBase

    assert isinstance(kb, KnowledgeBase)
    kept = vote([kb.values(i, slot) for i in instances], **options)  # type: ignore[arg-type]
    kb.set(generic, slot, kept)
    return kept
