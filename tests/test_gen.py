"""The scenario generators of pyengine.gen: determinism, clutter, two friends, a household life."""
from __future__ import annotations

import datetime as dt
import re
from collections import Counter
from pathlib import Path

import pytest

from pyengine import gen
from pyengine.frames import Compound
from pyengine.memory import Memory

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
needs_scenarios = pytest.mark.skipif(not SCENARIOS.is_dir(), reason="scenarios not present")
SHARED = ["friend_visits", "household", "falling_glass", "fallen_fruit"]


def terms(text: str, name: str) -> list[Compound]:
    return [c.term for c in gen.parse_clauses(text)
            if isinstance(c.term, Compound) and c.term.name == name]


def labels(text: str) -> list[tuple[str, str]]:
    return [(str(t.args[0]), str(t.args[1])) for t in terms(text, "label")]


# -- the reader ---------------------------------------------------------------

def test_reader_reads_the_scenario_syntax() -> None:
    text = ("% a comment\nscenario(x, \"it's a \\\"test\\\"\").\n"
            "critical_state(h, at_house(P), [isa(P, friend), \\+ holding(P, _)]).\n"
            "primary_argument(holding/2, 1).\n"
            "snapshot('2026-03-02T08:40:00', 'living room', [on('it''s', b), not(f(-1, 2.5))]).\n")
    cs = gen.parse_clauses(text)
    assert [c.line for c in cs] == [2, 3, 4, 5]
    assert cs[0].term.args[1] == 'it\'s a "test"' and isinstance(cs[0].term.args[1], gen.PString)
    cond = cs[1].term.args[2][1]
    assert cond.name == "\\+" and cond.args[0] == Compound("holding", (gen.Var("P"), gen.Var("_")))
    assert cs[2].term.args[0] == Compound("/", ("holding", 2))
    snap = cs[3].term
    assert snap.args[1] == "living room"
    assert snap.args[2] == [Compound("on", ("it's", "b")), Compound("not", (Compound("f", (-1, 2.5)),))]
    assert text[cs[3].close_list] == "]"
    assert gen.format_clause(snap) == ("snapshot('2026-03-02T08:40:00', 'living room', "
                                       "[on('it\\'s', b), not(f(-1, 2.5))]).")


def test_world_follows_the_format_semantics() -> None:
    world = gen.World.from_text("\n".join(gen.household_background()))
    c = world.apply([Compound("at_house", ("jack",))])
    assert c.appeared == {("hospitality", Compound("at_house", ("jack",)))}
    c = world.apply([Compound("holding", ("jack", "cup_1"))])
    assert c.resolved and not c.appeared
    c = world.apply([Compound("holding", ("jack", "cup_2"))])        # replaces holding(jack, cup_1)
    assert not c.critical and Compound("not", (Compound("holding", ("jack", "cup_1")),)) in c.effects
    assert world.apply([Compound("holding", ("jack", "cup_2"))]).effects == []


# -- add_clutter --------------------------------------------------------------

@needs_scenarios
@pytest.mark.parametrize("name", SHARED)
def test_add_clutter_keeps_every_clause_and_adds_moves_to_each_snapshot(name: str) -> None:
    text = (SCENARIOS / f"{name}.pl").read_text()
    moves = 3
    out = gen.add_clutter(text, seed=7, moves=moves)
    assert out == gen.add_clutter(text, seed=7, moves=moves)
    assert out != gen.add_clutter(text, seed=8, moves=moves)
    # byte-identical once the new object lines and the appended atoms are taken out
    new_objects = [t for t in terms(out, "object") if t not in terms(text, "object")]
    assert new_objects
    new_lines = {gen.format_clause(t) for t in new_objects}
    suffix = re.compile(r"(, )?" + r", ".join([r"on\([a-z0-9_]+, [a-z0-9_]+\)"] * moves) + r"\]\)\.$")
    restored = [suffix.sub("]).", ln) if ln.startswith("snapshot(") else ln
                for ln in out.splitlines() if ln not in new_lines]
    assert "\n".join(restored) + "\n" == text
    # each snapshot: its own atoms first, then exactly `moves` clutter atoms
    declared = {str(t.args[0]) for t in terms(out, "object")}
    mentioned: set[str] = set()
    for t in terms(text, "snapshot"):
        gen._constants(t.args[2], mentioned)
    before, after = terms(text, "snapshot"), terms(out, "snapshot")
    assert len(before) == len(after)
    for b, a in zip(before, after):
        assert a.args[:2] == b.args[:2] and a.args[2][:len(b.args[2])] == b.args[2]
        added = a.args[2][len(b.args[2]):]
        assert len(added) == moves and len({x.args[0] for x in added}) == moves
        for atom in added:
            obj, place = atom.args
            assert atom.name == "on" and obj in declared and place in declared
            assert place != "floor" and obj not in mentioned
    # new objects are declared before the first snapshot
    first_snapshot = out.index("\nsnapshot(")
    assert all(out.index(ln) < first_snapshot for ln in new_lines)


@needs_scenarios
@pytest.mark.parametrize("name", SHARED)
def test_clutter_makes_no_extra_event(tmp_path: Path, name: str) -> None:
    clean = SCENARIOS / f"{name}.pl"
    cluttered = tmp_path / f"{name}_cluttered.pl"
    cluttered.write_text(gen.add_clutter(clean.read_text(), seed=3, moves=2))
    with Memory() as memory:
        before = list(memory.replay(clean))
    with Memory() as memory:
        after = list(memory.replay(cluttered))
        assert memory.unmatched_labels == []
    assert len(after) == len(before)
    assert [(r["time"], r["label"], r["critical"]) for r in after] == \
        [(r["time"], r["label"], r["critical"]) for r in before]


def test_add_clutter_without_furniture_or_with_zero_moves() -> None:
    text = "object(cup_1, cup).\nsnapshot('2026-03-02T08:40:00', kitchen, [on(cup_1, floor)]).\n"
    assert gen.add_clutter(text, seed=1, moves=0) == text
    with pytest.raises(ValueError):
        gen.add_clutter(text, seed=1)


def test_add_clutter_avoids_objects_a_critical_state_could_use() -> None:
    text = ("object(desk, desk).\nobject(sofa, sofa).\nobject(book_1, book).\n"
            "critical_class(c, 1, none).\n"
            "critical_state(c, on(B, sofa), [isa(B, book)]).\n"
            "snapshot('2026-03-02T08:40:00', kitchen, []).\n"
            "snapshot('2026-03-02T08:41:00', kitchen, [on(x, desk)]).\n")
    out = gen.add_clutter(text, seed=2, moves=2)
    world = gen.World.from_text(out)
    for t in terms(out, "snapshot"):
        assert not world.apply(t.args[2]).critical
        assert Compound("on", ("book_1", "sofa")) not in t.args[2]
    assert "snapshot('2026-03-02T08:40:00', kitchen, [on(" in out


# -- two_friends --------------------------------------------------------------

def test_two_friends_visits_on_the_same_slot(tmp_path: Path) -> None:
    weeks = 6
    text = gen.two_friends(seed=5, weeks=weeks)
    assert text == gen.two_friends(seed=5, weeks=weeks)
    assert text != gen.two_friends(seed=6, weeks=weeks)
    ls = labels(text)
    counts = Counter(label for _, label in ls)
    assert counts["jack_visits"] >= weeks and counts["mia_visits"] >= weeks
    snaps = {str(t.args[0]): t for t in terms(text, "snapshot")}
    visit_days: dict[str, set[str]] = {"jack_visits": set(), "mia_visits": set()}
    for time, label in ls:
        if label.endswith("_visits"):
            when = dt.datetime.fromisoformat(time)
            assert when.weekday() == 0 and 5 <= when.hour < 12
            assert snaps[time].args[1] == "hallway"
            visit_days[label].add(time[:10])
    both = visit_days["jack_visits"] & visit_days["mia_visits"]
    assert both and visit_days["jack_visits"] - both and visit_days["mia_visits"] - both
    times = [str(t.args[0]) for t in terms(text, "snapshot")]
    assert times == sorted(times) and len(set(times)) == len(times)
    path = tmp_path / "two_friends.pl"
    path.write_text(text)
    with Memory() as memory:
        records = list(memory.replay(path))
        assert memory.unmatched_labels == []
    assert [(r["time"], r["label"]) for r in records] == ls
    assert {r["critical"] for r in records} == {"hospitality"}


def test_two_friends_without_serving_labels_the_departures() -> None:
    text = gen.two_friends(seed=1, weeks=2, serve=False)
    counts = Counter(label for _, label in labels(text))
    assert counts["jack_leaves"] == counts["jack_visits"] >= 2
    assert "serve_tea" not in counts


# -- household_life -----------------------------------------------------------

def steps_of(seed: int, events: int, **kw: int) -> list[gen.Step]:
    return list(gen.household_life(seed, events, **kw))


def test_household_life_is_reproducible_and_incremental() -> None:
    a, b = steps_of(4, 300), steps_of(4, 300)
    assert a == b
    assert steps_of(5, 300) != a
    longer = steps_of(4, 600)
    assert longer[:len(a)] == a                         # made as it is consumed
    assert sum(s[0] == "label" for s in a) == 300
    it = gen.household_life(4, 10 ** 9)                  # a huge life is not made up front
    assert next(it)[0] == "background" and next(it)[0] == "snapshot"


def test_household_life_labels_exactly_the_critical_changes() -> None:
    steps = steps_of(2, 1500, clutter=3)
    kind, clauses = steps[0]
    assert kind == "background"
    world = gen.World(gen.parse_term(c[:-1]) for c in clauses)
    declared = set(world.classes)
    people = Counter(world.class_of(o) for o in declared)
    assert people["friend"] >= 3 and people["occupant"] >= 2
    for cls in ("glass", "cup", "apple"):
        assert people[cls] >= 3
    last, pending = "", None
    for i, step in enumerate(steps[1:], 1):
        if step[0] == "snapshot":
            _, time, region, atoms = step
            assert time > last and region in {"kitchen", "living_room", "dining_room", "hallway",
                                              "bedroom", "bathroom", "office"}
            last = time
            assert all(isinstance(a, Compound) for a in atoms)
            clutter = [a for a in atoms if a.name == "on" and world.class_of(a.args[0]) in gen.CLUTTER_CLASSES]
            assert len(clutter) == 3
            assert {str(a.args[0]) for a in atoms if a.name != "not"} | {
                str(a.args[0].args[0]) for a in atoms if a.name == "not"} <= declared
            change = world.apply(atoms)
            labelled = i + 1 < len(steps) and steps[i + 1][0] == "label"
            assert len(change.appeared) + len(change.resolved) == (1 if labelled else 0), time
            pending = time
        else:
            assert step[0] == "label" and step[1] == pending
    preds = {a.name for s in steps if s[0] == "snapshot" for a in s[3]}
    assert {"on", "in", "holding", "at_house", "in_room", "switched_on", "broken", "not"} <= preds


def test_household_life_types_grow_with_the_events() -> None:
    def types(n: int) -> int:
        return len({s[2] for s in gen.household_life(1, n) if s[0] == "label"})
    small, large = types(1000), types(10000)
    assert 20 <= small < large
    assert large >= 1.5 * small


def test_household_life_feeds_the_memory(tmp_path: Path) -> None:
    steps = gen.household_life(6, 60)
    _, clauses = next(steps)
    background = gen.write_background(tmp_path / "background.pl", clauses)
    made = labelled = 0
    with Memory(tmp_path / "memory") as memory:
        memory.load_background(background)
        event = None
        for step in steps:
            if step[0] == "snapshot":
                event = memory.observe(step[1], step[2], step[3])
                made += event is not None
            else:
                assert event is not None, step
                memory.label(event, step[2])
                labelled += 1
        assert made == labelled == 60
        assert len(memory.types()) >= 5


def test_a_written_household_life_replays(tmp_path: Path) -> None:
    path = gen.write_scenario(tmp_path / "life.pl", gen.household_life(8, 80))
    text = path.read_text()
    with Memory() as memory:
        records = list(memory.replay(path))
        assert memory.unmatched_labels == []
    assert [(r["time"], r["label"]) for r in records] == labels(text)
