"""Training a type's policy on labelled frames from Python (pyengine.training)."""
from __future__ import annotations

import doctest

import pytest

import pyengine.training
from pyengine.errors import EngineError, EnginePermissionError
from pyengine.kb import KnowledgeBase
from pyengine.training import MODES, TypeTrainer


def time_frame(kb: KnowledgeBase, day: str, part: str, hour: int) -> str:
    return kb.new("time", values={"weekday": day, "part_of_day": part, "hour": hour})


def mornings(kb: KnowledgeBase, mode: str) -> TypeTrainer:
    trainer = TypeTrainer(kb, "monday_mornings", time_frame(kb, "monday", "morning", 9),
                          mode=mode)  # type: ignore[arg-type]
    trainer.train(time_frame(kb, "monday", "morning", 10), "match")
    return trainer


@pytest.mark.parametrize("mode", MODES)
def test_a_started_type_matches_nothing_until_trained(kb: KnowledgeBase, mode: str) -> None:
    first = time_frame(kb, "monday", "morning", 9)
    trainer = TypeTrainer(kb, "monday_mornings", first, mode=mode)  # type: ignore[arg-type]
    assert trainer.ask(first) == "no_match"
    trainer.train(time_frame(kb, "monday", "morning", 10), "match")
    assert trainer.ask(time_frame(kb, "monday", "morning", 11)) == "match"
    assert trainer.ask(time_frame(kb, "tuesday", "morning", 9)) == "no_match"
    assert trainer.ask(time_frame(kb, "monday", "night", 9)) == "no_match"


def test_the_modes_differ_on_a_misclassified_example(kb: KnowledgeBase) -> None:
    # thesis 6.2.3.1: the exception "if <the rule's conditions> then no_match"
    thesis = mornings(kb, "thesis")
    thesis.train(time_frame(kb, "monday", "morning", 8), "no_match")
    assert thesis.ask(time_frame(kb, "monday", "morning", 11)) == "no_match"


def test_the_project_ignores_a_misclassified_example_it_cannot_tell_apart(kb: KnowledgeBase) -> None:
    project = mornings(kb, "project")
    project.train(time_frame(kb, "monday", "morning", 8), "no_match")
    assert project.ask(time_frame(kb, "monday", "morning", 11)) == "match"


def test_rules_are_clauses(kb: KnowledgeBase) -> None:
    text = mornings(kb, "project").rules()
    assert text.startswith("%% Recall policy of monday_mornings (trained on frames)")
    assert "monday_mornings(Frame, Case, match, 2) :-" in text
    assert "match(Frame, Case, weekday)" in text


def test_bad_input(kb: KnowledgeBase) -> None:
    first = time_frame(kb, "monday", "morning", 9)
    with pytest.raises(ValueError, match="greedy"):
        TypeTrainer(kb, "t", first, mode="greedy")  # type: ignore[arg-type]
    trainer = TypeTrainer(kb, "monday_mornings", first)
    with pytest.raises(EngineError, match="monday_mornings"):
        TypeTrainer(kb, "monday_mornings", first)
    with pytest.raises(EngineError, match="maybe"):
        trainer.train(first, "maybe")  # type: ignore[arg-type]
    with pytest.raises(EngineError):
        TypeTrainer(kb, "from_a_generic", "time")            # not an instance
    kb.close()
    with pytest.raises(EnginePermissionError, match="closed"):
        trainer.ask(first)


def test_the_module_example_runs() -> None:
    result = doctest.testmod(pyengine.training)
    assert result.attempted > 0 and result.failed == 0


def test_ask_all_and_changed(kb: KnowledgeBase) -> None:
    first = kb.new("time", values={"weekday": "monday", "part_of_day": "morning", "hour": 9})
    trainer = TypeTrainer(kb, "monday_mornings", first)
    assert trainer.train(kb.new("time", values={"weekday": "monday", "part_of_day": "morning",
                                                "hour": 10}), "match") is True
    tuesday = kb.new("time", values={"weekday": "tuesday", "part_of_day": "morning", "hour": 9})
    assert trainer.train(tuesday, "no_match") is False
    monday = kb.new("time", values={"weekday": "monday", "part_of_day": "morning", "hour": 7})
    assert trainer.ask_all([monday, tuesday, monday]) == ["match", "no_match", "match"]


def test_training_by_vote_outvotes_a_wrong_weekday_and_a_wrong_label(kb: KnowledgeBase) -> None:
    """Monday mornings, one of them given as a Tuesday: without the vote
    the weekday is dropped from the type; with it, once the Tuesday is
    outvoted, the type is started again without it.  A Monday morning
    labelled no_match is outvoted too."""
    hours = [9, 10, 11, 8, 9, 10, 11]
    frames = [time_frame(kb, "monday", "morning", h) for h in hours]
    frames[1] = time_frame(kb, "tuesday", "morning", 10)
    plain = TypeTrainer(kb, "plain", frames[0])
    voted = TypeTrainer(kb, "voted", frames[0], vote=True)
    for f in frames[1:]:
        plain.train(f, "match")
        voted.train(f, "match")
    wednesday = time_frame(kb, "wednesday", "morning", 9)
    assert plain.ask(wednesday) == "match"
    assert voted.ask(wednesday) == "no_match"
    monday = time_frame(kb, "monday", "morning", 7)
    assert voted.ask(monday) == "match"
    assert voted.train(time_frame(kb, "monday", "morning", 12), "no_match") is False
    assert voted.ask(monday) == "match"
    with pytest.raises(EngineError, match="maybe"):
        voted.train(monday, "maybe")  # type: ignore[arg-type]


def test_training_by_vote_keeps_an_alternative_that_agrees_with_itself(kb: KnowledgeBase) -> None:
    """Friday evenings at any hour, or seven on another evening: the other
    evenings lack the consensus weekday, but all four are at seven, where
    the Friday evenings vary, so they are an alternative of the type, not
    noise; two of them alone would be outvoted."""
    fridays = [time_frame(kb, "friday", "evening", h) for h in [17, 18, 20, 21, 22] * 4]
    others = [time_frame(kb, day, "evening", 19)
              for day in ["tuesday", "wednesday", "saturday", "sunday"]]
    tuesday = time_frame(kb, "tuesday", "evening", 19)
    for name, alternatives, expected in [("four", others, "match"), ("two", others[:2], "no_match")]:
        trainer = TypeTrainer(kb, name, fridays[0], vote=True)
        stream = fridays[1:10] + alternatives + fridays[10:]
        for f in stream:
            trainer.train(f, "match")
        assert trainer.ask(tuesday) == expected, name
        assert trainer.ask(time_frame(kb, "friday", "evening", 23)) == "match"
        assert trainer.ask(time_frame(kb, "friday", "morning", 9)) == "no_match"


def visit(kb: KnowledgeBase, day: str, part: str, hour: int, room: str | None = "hallway") -> str:
    values = {"end_time": time_frame(kb, day, part, hour)}
    if room is not None:
        values["end_location"] = kb.new("location", values={"room_name": room})
    return kb.new("event", values=values)


def test_training_by_vote_keeps_an_alternative_that_noise_changed_elsewhere(
        kb: KnowledgeBase) -> None:
    """Visits in the hallway on Friday evenings, or at seven on another
    evening, where noise changed or removed the room of every observation
    of the alternative: none of them can be trusted as it is, so the type
    is trained on stand-ins, trusted Fridays with the alternative's
    weekday and hour, and the alternative is kept."""
    fridays = [visit(kb, "friday", "evening", h) for h in [17, 18, 20, 21, 22] * 4]
    others = [visit(kb, day, "evening", 19, room)
              for day, room in [("tuesday", "kitchen"), ("wednesday", None),
                                ("saturday", "bedroom"), ("sunday", None)]]
    trainer = TypeTrainer(kb, "visits", fridays[0], vote=True)
    for f in fridays[1:10] + others + fridays[10:]:
        trainer.train(f, "match")
    assert set(others).isdisjoint(trainer._trusted)
    assert trainer.ask(visit(kb, "tuesday", "evening", 19)) == "match"
    assert trainer.ask(visit(kb, "friday", "evening", 23)) == "match"
    assert trainer.ask(visit(kb, "friday", "evening", 23, "kitchen")) == "no_match"


def test_training_by_vote_drops_what_the_trusted_share_by_chance(kb: KnowledgeBase) -> None:
    """Four Monday mornings at nine, and four observations with a wrong
    weekday or part of day at other hours: the four trusted share the
    hour, which the vote shows to vary, so the type is trained on a copy
    without it; a Monday morning at seven matches."""
    frames = ([time_frame(kb, "monday", "morning", 9) for _ in range(4)]
              + [time_frame(kb, day, "morning", h)
                 for day, h in [("tuesday", 10), ("wednesday", 11), ("thursday", 8)]]
              + [time_frame(kb, "monday", "evening", 12)])
    trainer = TypeTrainer(kb, "mondays", frames[0], vote=True)
    for f in frames[1:]:
        trainer.train(f, "match")
    assert trainer.ask(time_frame(kb, "monday", "morning", 7)) == "match"
    assert trainer.ask(time_frame(kb, "tuesday", "morning", 9)) == "no_match"
    assert trainer.ask(time_frame(kb, "monday", "evening", 9)) == "no_match"


def test_training_by_vote_outvotes_three_frames_alike_but_wrongly_labelled(kb: KnowledgeBase) -> None:
    """Three Saturday nights at eleven labelled match among Monday
    mornings: they agree with each other, but differ from the type at two
    consensus paths, so they are no alternative of it, and are outvoted."""
    mondays = [time_frame(kb, "monday", "morning", h) for h in [7, 8, 9, 10, 11] * 4]
    wrong = [time_frame(kb, "saturday", "night", 23) for _ in range(3)]
    trainer = TypeTrainer(kb, "mm", mondays[0], vote=True)
    for f in mondays[1:10] + wrong + mondays[10:]:
        trainer.train(f, "match")
    assert trainer.ask(time_frame(kb, "monday", "morning", 9)) == "match"
    assert trainer.ask(time_frame(kb, "saturday", "night", 23)) == "no_match"


def fetch(kb: KnowledgeBase, beers: tuple[str, str], second: tuple[str, str] = ("robbie", "robot")) -> str:
    def obj(name: str, cls: str) -> str:
        return kb.new("object", values={"name": name, "class": cls})

    def holding(holder: str, beer: str) -> str:
        return kb.new("predicate", values={"name": "holding", "arity": 2, "negated": "false",
                                           "arguments": [holder, obj(beer, "beer")]})
    return kb.new("action", values={"name": "fetches", "effects": [
        holding(obj("robbie", "robot"), beers[0]), holding(obj(*second), beers[1])]})


def test_training_by_vote_counts_look_alike_list_items(kb: KnowledgeBase) -> None:
    """Two `holding` effects a fetch: in three observations the second is
    held by an animal.  Counted once for each item, the robot is the
    holder in both (robot, robot#2), so those three are outvoted, where a
    vote by path alone sees the robot in all."""
    beers = [(f"beer_{k}", f"beer_{k + 3}") for k in (1, 2, 3)] * 3
    clean = [fetch(kb, b) for b in beers]
    noisy = [fetch(kb, b, animal) for b, animal in
             zip(beers, [("tom", "cat"), ("rex", "dog"), ("nemo", "fish")])]
    trainer = TypeTrainer(kb, "fetch", clean[0], vote=True)
    for f in clean[1:5] + noisy + clean[5:]:
        trainer.train(f, "match")
    assert set(noisy).isdisjoint(trainer._trusted)
    assert trainer.ask(fetch(kb, ("beer_2", "beer_6"))) == "match"


def serve(kb: KnowledgeBase, trolleys: tuple[str, ...]) -> str:
    """Plates taken from ``trolleys`` (one a plate) to the table."""
    def obj(name: str, cls: str) -> str:
        return kb.new("object", values={"name": name, "class": cls})

    def on(plate: str, where: str, cls: str) -> str:
        return kb.new("predicate", values={"name": "on", "arity": 2, "negated": "false",
                                           "arguments": [obj(plate, "plate"), obj(where, cls)]})
    plates = [f"plate_{k}" for k in range(1, len(trolleys) + 1)]
    return kb.new("action", values={
        "name": "serves",
        "preconditions": [on(p, t, "trolley") for p, t in zip(plates, trolleys)],
        "effects": [on(p, "table_1", "table") for p in plates]})


def test_training_by_vote_wants_list_items_held_together(kb: KnowledgeBase) -> None:
    """Plates taken from one of two trolleys: of ten observations, five
    have a plate from each, one two from trolley_1, one two from
    trolley_2, and three (noise) one plate only.  Each trolley is among
    the preconditions' in more than half of them (8 and 7), the second of
    two alike in one (under the vote's 20%), but both together in only
    five: no consensus, so the two with both plates from one trolley are
    not outvoted."""
    both = [("trolley_1", "trolley_2"), ("trolley_2", "trolley_1")] * 2 + [("trolley_1", "trolley_2")]
    alike = [("trolley_1", "trolley_1"), ("trolley_2", "trolley_2")]
    frames = [serve(kb, t) for t in both[:3] + alike + both[3:]
              + [("trolley_1",), ("trolley_1",), ("trolley_2",)]]
    trainer = TypeTrainer(kb, "serve", frames[0], vote=True)
    for f in frames[1:]:
        trainer.train(f, "match")
    assert not any("trolley_1" in v for v in trainer._consensus.values())
    assert set(frames[3:5]) <= set(trainer._trusted)


def test_training_by_vote_keeps_two_alternatives_both_held_by_most(kb: KnowledgeBase) -> None:
    """Visits in the hallway on any evening, or on a Saturday at any time,
    each rule drawn about as often: the evenings and the Saturdays are each
    more than half of the observations, so both are consensus values, and
    each rule's observations lack the other's.  The Saturdays that are not
    evenings all hold the other consensus value, which the evenings hold by
    chance (a third of them): they are an alternative of the type, not
    noise, and so are the other evenings; every observation is trusted.
    (Intersection then keeps no time at all, as training without the vote
    does on these observations.)"""
    evenings = [visit(kb, day, "evening", h) for day, h in
                [("monday", 18), ("tuesday", 20), ("wednesday", 21), ("thursday", 19),
                 ("friday", 22), ("sunday", 18), ("monday", 21), ("thursday", 20)]]
    saturdays = [visit(kb, "saturday", part, h) for part, h in
                 [("morning", 9), ("afternoon", 14), ("night", 23), ("morning", 11),
                  ("afternoon", 16), ("night", 1), ("morning", 10), ("afternoon", 13)]]
    both = [visit(kb, "saturday", "evening", h) for h in (18, 19, 20, 21)]
    stream = [x for pair in zip(evenings, saturdays) for x in pair] + both
    trainer = TypeTrainer(kb, "bar", stream[0], vote=True)
    for f in stream[1:]:
        trainer.train(f, "match")
    assert trainer._consensus[("end_time", "weekday")] == ["saturday"]
    assert set(trainer._trusted) == set(stream)
    assert trainer.ask(visit(kb, "tuesday", "evening", 19)) == "match"
    assert trainer.ask(visit(kb, "saturday", "morning", 8)) == "match"
    assert trainer.ask(visit(kb, "saturday", "morning", 8, "kitchen")) == "no_match"


def test_training_by_vote_keeps_two_alternatives_that_overlap_much(kb: KnowledgeBase) -> None:
    """As above, but a third of the observations are Saturday evenings and
    four are noise (neither): the Saturdays that are not evenings are
    hardly more often Saturdays than the evenings are (10 of 14 against 9
    of 16), so that share says nothing; but 14 of 30 observations without
    an evening, and 11 without a Saturday, are far more than the type's
    other paths' share of other values (none here) makes noise: each is an
    alternative, as most of the observations without one hold the other.
    (Intersection then keeps no time, as above.)"""
    days = ["monday", "tuesday", "wednesday", "thursday", "friday", "sunday", "monday"]
    evenings = [visit(kb, day, "evening", 18 + k % 4) for k, day in enumerate(days)]
    saturdays = [visit(kb, "saturday", part, h) for part, h in
                 [("morning", 9), ("afternoon", 14), ("night", 23), ("morning", 11),
                  ("afternoon", 16), ("night", 1), ("afternoon", 15), ("afternoon", 13),
                  ("night", 2), ("morning", 8)]]
    both = [visit(kb, "saturday", "evening", h) for h in (18, 19, 20, 21, 22, 18, 19, 20, 21)]
    noise = [visit(kb, day, part, h) for day, part, h in
             [("thursday", "night", 3), ("monday", "morning", 9), ("tuesday", "morning", 7),
              ("thursday", "night", 4)]]
    pad = [None] * 10
    stream = [x for group in zip(evenings + pad, saturdays, both + pad, noise + pad)
              for x in group if x is not None]
    assert len(stream) == 30
    trainer = TypeTrainer(kb, "late_bar", stream[0], vote=True)
    for f in stream[1:]:
        trainer.train(f, "match")
    assert trainer._consensus[("end_time", "weekday")] == ["saturday"]
    assert trainer._consensus[("end_time", "part_of_day")] == ["evening"]
    assert trainer.ask(visit(kb, "tuesday", "evening", 19)) == "match"
    assert trainer.ask(visit(kb, "saturday", "morning", 8)) == "match"
    assert trainer.ask(visit(kb, "saturday", "morning", 8, "kitchen")) == "no_match"


def check_in(kb: KnowledgeBase, guest: str, card: str, *, wrong: str = "") -> str:
    """A guest takes a key card at the reception: ``wrong`` names what
    noise changed (the guest's class, the card's, the action's name, the
    effect's arity, the room) or removed (the location)."""
    def obj(name: str, cls: str) -> str:
        return kb.new("object", values={"name": name, "class": cls})
    holding = kb.new("predicate", values={
        "name": "holding", "arity": 3 if wrong == "arity" else 2, "negated": "false",
        "arguments": [obj(guest, "visitor" if wrong == "guest" else "guest"),
                      obj(card, "bill" if wrong == "card" else "key_card")]})
    action = kb.new("action", values={"name": "takes" if wrong == "action" else "checks_in",
                                      "effects": [holding]})
    values = {"action": action}
    if wrong != "location":
        values["end_location"] = kb.new("location", values={
            "room_name": "bar" if wrong == "room" else "reception"})
    return kb.new("event", values=values)


def test_training_by_vote_learns_from_outvoted_observations_as_corrected(
        kb: KnowledgeBase) -> None:
    """Mr Okafor checks in: every observation but the first has one value
    noise changed or removed (each kind of noise in 3 of 19), so the vote
    outvotes all of them, but it trains the type on each as the vote
    corrects it (the first with its card), and from those occurrences
    learns that the card varies and the guest does not: Ms Lindqvist's
    check-in is not his.  Trained on the first alone (and a copy without
    its card), the guest would be tested by class only."""
    kinds = ["guest", "card", "action", "arity", "room", "location"]
    stream = [check_in(kb, "okafor", "card_1")] + [
        check_in(kb, "okafor", f"card_{k}", wrong=kinds[k % 6]) for k in range(2, 20)]
    trainer = TypeTrainer(kb, "okafor_checks_in", stream[0], vote=True)
    for f in stream[1:]:
        trainer.train(f, "match")
    assert set(stream[1:]).isdisjoint(trainer._trusted)
    assert len(trainer._trusted) == len(stream)
    assert trainer.ask(check_in(kb, "okafor", "card_20")) == "match"
    assert trainer.ask(check_in(kb, "lindqvist", "card_20")) == "no_match"
    assert trainer.ask(check_in(kb, "okafor", "card_20", wrong="guest")) == "no_match"
