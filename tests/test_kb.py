"""The knowledge base from Python: frames, slot semantics, subclasses, errors."""
from __future__ import annotations

import pytest

from pyengine.errors import (EngineDomainError, EnginePermissionError, EngineTypeError,
                             IsaCycleError, NotGroundError, UnknownFrameError,
                             UnknownSlotError)
from pyengine.frames import Compound
from pyengine.kb import KnowledgeBase

AWKWARD = ["it's", "a:-b", "X", "_", "with space", "[]", "'", "\\", "ünïcödé", "a\nb",
           "end.", "% not a comment", "f(x)"]


def test_core_event_frame_has_the_thesis_slots(kb: KnowledgeBase) -> None:
    event = kb.frame("event")
    assert event.kind == "generic"
    assert list(event.slots) == ["action", "start_time", "end_time", "start_location",
                                 "end_location", "other_information", "connected_events"]
    assert event["connected_events"].multivalued
    assert not event["action"].multivalued


def test_instance_inherits_from_generic(kb: KnowledgeBase) -> None:
    kb.define("fruit", ["object"], {"colour": None})
    kb.put("fruit", "class", "fruit")
    kb.define("banana", ["fruit"])
    kb.put("banana", "colour", "yellow")
    b = kb.new("banana")
    assert kb.get(b, "colour") == "yellow"
    assert kb.get(b, "class") == "fruit"
    view = kb.frame(b)
    assert view["colour"].source == "inherited from banana"
    assert view["class"].source == "inherited from fruit"
    assert kb.ancestors(b) == ["banana", "fruit", "object"]
    assert kb.isa(b, "object") and not kb.isa("fruit", "banana")


def test_multivalued_items_are_alternatives_and_list_is_conjunction(kb: KnowledgeBase) -> None:
    kb.define("visit", slots={"drinks": {"multivalued": True}, "menu": None})
    v = kb.new("visit", values={"drinks": ["whisky"], "menu": ["tea", "cake"]})
    kb.put(v, "drinks", "beer")
    assert kb.values(v, "drinks") == ["whisky", "beer"]
    assert kb.values(v, "menu") == [["tea", "cake"]]
    kb.put(v, "menu", ["beer"])                      # single-valued: replaced
    assert kb.values(v, "menu") == [["beer"]]
    assert KnowledgeBase.values_match(True, ["whisky", "beer"], ["beer"])
    assert not KnowledgeBase.values_match(True, ["whisky", "beer"], ["water"])
    assert KnowledgeBase.values_match(False, [["tea", "cake"]], [["cake", "tea"]])
    assert not KnowledgeBase.values_match(False, [["tea", "cake"]], [["tea"]])


def test_create_frame_subclass_of_nested_event(kb: KnowledgeBase) -> None:
    t = kb.new("time", values={"weekday": "friday", "part_of_day": "evening"})
    pred = kb.nested("predicate", {"name": "holding", "arity": 2, "arguments": ["jack", "beer"]})
    e = kb.new("event", values={"start_time": t,
                                "action": kb.nested("action", {"name": "drink", "effects": [pred]})})
    g = kb.subclass(e, "jack_drinks")
    assert g == "jack_drinks" and kb.kind(g) == "generic" and kb.origin(g) == e
    action = kb.get(g, "action")
    assert kb.kind(action) == "generic" and kb.frame(action).parents == ("action",)
    (effect,) = kb.values(action, "effects")
    assert kb.frame(effect).parents == ("predicate",)
    assert kb.get(effect, "arguments") == ["jack", "beer"]
    assert kb.get(kb.get(g, "start_time"), "part_of_day") == "evening"


def test_if_new_if_needed_and_default(kb: KnowledgeBase) -> None:
    kb.define("robot", ["object"], {"battery": {"default": 100},
                                    "colour": {"if_new": "user:robot_colour"}})
    from pyengine.bridge import query_once
    query_once("assertz((user:robot_colour(_, white)))")
    r = kb.new("robot")
    assert kb.get(r, "colour") == "white"
    assert kb.get(r, "battery") == 100
    assert kb.frame(r)["battery"].source == "default"


@pytest.mark.parametrize("atom", AWKWARD)
def test_awkward_atoms_round_trip_as_data(kb: KnowledgeBase, atom: str) -> None:
    kb.define("tagged", slots={"tag": None, "tags": {"multivalued": True}})
    t = kb.new("tagged", name=atom, values={"tag": atom, "tags": [atom, Compound(atom, (atom,))]})
    assert t == atom
    assert kb.get(atom, "tag") == atom
    assert kb.values(atom, "tags") == [atom, Compound(atom, (atom,))]
    assert kb.frame(atom).name == atom


def test_compound_values_round_trip(kb: KnowledgeBase) -> None:
    kb.define("holder", slots={"v": None})
    value = Compound("on", ("cup", Compound("top", ("table", 1))))
    h = kb.new("holder", values={"v": [value, 2.5, -3, True]})
    assert kb.get(h, "v") == [value, 2.5, -3, "true"]


def test_unknown_frame_error(kb: KnowledgeBase) -> None:
    with pytest.raises(UnknownFrameError, match="frame `glass' does not exist"):
        kb.frame("glass")
    with pytest.raises(LookupError):
        kb.get("glass", "colour")


def test_unknown_slot_error(kb: KnowledgeBase) -> None:
    with pytest.raises(UnknownSlotError, match="slot `colour' does not exist .in frame event."):
        kb.get("event", "colour")


def test_isa_cycle_error(kb: KnowledgeBase) -> None:
    kb.define("a")
    kb.define("b", ["a"])
    with pytest.raises(IsaCycleError, match="a isa b would make a cycle"):
        kb.add_parent("a", "b")


def test_non_ground_value_error(kb: KnowledgeBase) -> None:
    t = kb.new("time")
    from pyengine.bridge import query_once
    with pytest.raises(NotGroundError, match="not sufficiently instantiated"):
        query_once("pyterm:py_decode(T0, _T), frames:frame_put(_T, hour, _)", T0=t)


def test_type_and_domain_errors(kb: KnowledgeBase) -> None:
    t = kb.new("time")
    with pytest.raises(EngineDomainError, match="between.0,23."):
        kb.put(t, "hour", 25)
    with pytest.raises(EngineTypeError, match="expected, found `nine"):
        kb.put(t, "hour", "nine")
    with pytest.raises(EngineTypeError, match="slot action of"):
        kb.new("event", values={"action": t})
    with pytest.raises(EnginePermissionError):
        kb.define("event")


def test_failed_call_changes_nothing(kb: KnowledgeBase) -> None:
    before = kb.frames()
    with pytest.raises(UnknownFrameError):
        kb.new("event", values={"start_time": kb.nested("time", {"hour": 3}),
                                "action": "no_such_action"})
    assert kb.frames() == before


def test_python_error_carries_prolog_message(kb: KnowledgeBase) -> None:
    from pyengine.bridge import query_once
    with pytest.raises(UnknownFrameError) as info:
        kb.frame("nope")
    answer = query_once("catch(frames:frame_parents(nope, _), _E, true), "
                        "pyterm:error_info(_E, _, _, _, M)")
    assert answer is not None and info.value.message == answer["M"]


def test_one_knowledge_base_per_process(kb: KnowledgeBase) -> None:
    with pytest.raises(EnginePermissionError):
        KnowledgeBase()


def test_closed_knowledge_base_refuses(kb_dir) -> None:
    base = KnowledgeBase(kb_dir)
    base.close()
    with pytest.raises(EnginePermissionError):
        base.new("time")
