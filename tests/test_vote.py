"""Voting over stored observations with clingo: the whisky-or-beer slot of 5.2.4."""
from __future__ import annotations

import importlib.resources

import clingo
import pytest

from pyengine.bridge import query_once
from pyengine.kb import KnowledgeBase
from pyengine.vote import vote, vote_slot, vote_slots

WEEKS = [["whisky"], ["beer"], ["whisky", "crisps"], ["beer"], ["whisky"]]


def test_program_grounds_and_keeps_what_explains_most() -> None:
    ctl = clingo.Control(["--opt-mode=opt"])
    ctl.load(str(importlib.resources.files("pyengine.asp") / "vote.lp"))
    ctl.add("base", [], "obs(s,1). obs(s,2). obs(s,3). has(s,1,a). has(s,2,b). has(s,3,a). has(s,3,c).")
    ctl.ground([("base", [])])
    shown: list[str] = []
    ctl.solve(on_model=lambda m: shown.__setitem__(slice(None), sorted(map(str, m.symbols(shown=True)))))
    assert shown == ["keep(s,a)", "keep(s,b)"]


def test_whisky_or_beer_both_kept_noise_dropped() -> None:
    assert vote(WEEKS) == ["beer", "whisky"]


def test_rare_item_is_not_kept_even_alone() -> None:
    assert vote([["whisky"]] * 9 + [["tea"]], min_share=0.2) == ["whisky"]


def test_intersection_loses_the_drinks_but_voting_keeps_them(kb: KnowledgeBase) -> None:
    kb.define("friends_drink", ["event"], {"drinks": {"multivalued": True}})
    visits = [kb.new("friends_drink", values={"drinks": week}) for week in WEEKS]
    g = kb.subclass(visits[0], "drinks_type")
    # the thesis's minimal generalisation: whisky ∩ beer is empty
    query_once("pyterm:py_decode(G0, _G), pyterm:py_decode(I0, _I), "
               "episodic:frame_intersection(_G, _I)", G0=g, I0=visits[1])
    assert kb.values(g, "drinks") == []
    assert vote_slot(kb, g, "drinks", visits) == ["beer", "whisky"]
    # the kept items are alternatives: either drink recalls the event
    assert KnowledgeBase.values_match(True, kb.values(g, "drinks"), ["beer"])
    assert KnowledgeBase.values_match(True, kb.values(g, "drinks"), ["whisky"])
    assert not KnowledgeBase.values_match(True, kb.values(g, "drinks"), ["wine"])


def test_slots_are_voted_apart_in_one_solve() -> None:
    # monday on one visit of five is a share of 20%, kept; of ten, 10%, not
    weeks = WEEKS + WEEKS
    kept = vote_slots({"drink": weeks, "day": [["friday"]] * 9 + [["monday"]],
                       "five": [["friday"]] * 4 + [["monday"]] + [[]] * 5, "nothing": [[]] * 10})
    assert kept == {"drink": ["beer", "whisky"], "day": ["friday"],
                    "five": ["friday"], "nothing": []}


def test_each_slot_counts_its_own_observations() -> None:
    # y is a third of the observations of one slot, a tenth of the other's
    kept = vote_slots({"few": [["x"], ["x"], ["y"]], "many": [["x"]] * 9 + [["y"]]})
    assert kept == {"few": ["x", "y"], "many": ["x"]}


def test_values_with_quotes_and_backslashes_come_back_as_they_were() -> None:
    odd = ['say "hi"', "back\\slash", "it's", "two\nlines"]
    kept = vote_slots({k: [[value]] * 5 for k, value in enumerate(odd)})
    assert kept == {k: [value] for k, value in enumerate(odd)}
