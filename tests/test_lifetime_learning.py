"""Learning past the shared scenarios: people of one class, clutter, lessons
that stay cheap, policies that run as clauses in a plain swipl, forgetting."""
from __future__ import annotations

import subprocess
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from pyengine import gen
from pyengine.bridge import prolog_dir, query_once, swipl_executable
from pyengine.errors import EngineError
from pyengine.frames import Compound
from pyengine.memory import Memory, score_records

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
needs_scenarios = pytest.mark.skipif(not SCENARIOS.is_dir(), reason="scenarios not present")
SHARED = ["household", "friend_visits", "falling_glass", "fallen_fruit"]


def labels_in(text: str) -> list[tuple[str, str]]:
    """The (time, type) of every label/2 clause, read as text."""
    out = []
    for line in text.splitlines():
        if line.startswith("label("):
            time = line.split("'")[1]
            out.append((time, line.rsplit(",", 1)[1].strip(" ).")))
    return out


def replay(path: Path, memory_dir: Path | None = None) -> list[dict]:
    with Memory(memory_dir) as memory:
        return list(memory.replay(path))


# -- individuals ------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_two_friends_of_one_class_are_told_apart(tmp_path: Path, seed: int) -> None:
    text = gen.two_friends(seed, weeks=12)
    path = tmp_path / "two_friends.pl"
    path.write_text(text)
    records = replay(path)
    # one event per labelled critical change, none other
    assert [(r["time"], r["label"]) for r in records] == labels_in(text)
    score = score_records(records)
    assert score.after_three >= 24
    assert score.after_three_correct / score.after_three >= 0.98
    # mia's first visit is recalled as jack's (they share a class); once only
    mia = [r for r in records if r["label"] == "mia_visits"]
    assert sum(r["recalled"] == "jack_visits" for r in mia) <= 1


# -- clutter ----------------------------------------------------------------


@needs_scenarios
@pytest.mark.parametrize("name", SHARED)
def test_clutter_moves_change_nothing_that_is_recalled(tmp_path: Path, name: str) -> None:
    clean = SCENARIOS / f"{name}.pl"
    expected = [(r["time"], r["recalled"], r["label"]) for r in replay(clean)]
    for seed, moves in [(0, 2), (1, 3), (2, 1)]:
        noisy = tmp_path / f"{name}_{seed}.pl"
        noisy.write_text(gen.add_clutter(clean.read_text(), seed, moves))
        records = replay(noisy)
        assert [(r["time"], r["recalled"], r["label"]) for r in records] == expected, \
            f"clutter seed {seed} ({moves} moves a snapshot) changed the recall"
        score = score_records(records)
        assert score.after_three_correct == score.after_three


@pytest.mark.parametrize("seed", [3, 4])
def test_clutter_moves_change_nothing_on_a_generated_timeline(tmp_path: Path, seed: int) -> None:
    clean = tmp_path / "two_friends.pl"
    clean.write_text(gen.two_friends(seed, weeks=8))
    expected = [(r["time"], r["recalled"], r["label"]) for r in replay(clean)]
    noisy = tmp_path / "noisy.pl"
    noisy.write_text(gen.add_clutter(clean.read_text(), seed, 3))
    assert [(r["time"], r["recalled"], r["label"]) for r in replay(noisy)] == expected


def test_clutter_in_the_same_snapshot_is_an_intermediate_action() -> None:
    world = ('scenario(w, "fruit").\nobject(apple_1, apple).\nobject(apple_2, apple).\n'
             "object(remote_1, remote).\nobject(floor, floor).\nobject(shelf, shelf).\n"
             "object(table, table).\nsubclass(apple, fruit).\nsubclass(banana, fruit).\n"
             "critical_class(trip_hazard, 1, none).\n"
             "critical_state(trip_hazard, on(F, floor), [isa(F, fruit)]).\n")
    with Memory() as memory:
        path = Path(query_once("tmp_file(bg, F)")["F"] + ".pl")
        try:
            path.write_text(world)
            memory.load_background(path)
        finally:
            path.unlink()
        memory.observe("2026-01-05T10:00:00", "kitchen", [Compound("on", ("apple_1", "table"))])
        e1 = memory.observe("2026-01-05T10:05:00", "kitchen",
                            [Compound("on", ("apple_1", "floor")),
                             Compound("on", ("remote_1", "shelf"))])
        assert e1 is not None
        memory.label(e1, "fruit_falls")
        effects = query_once("episodic:memory_event(_E, _, _, _, _), frame_get(_E, action, _A), "
                             "findall(_N, ( frame_get(_A, effects, _P), "
                             "frame_get(_P, arguments, _Args), member(_O, _Args), "
                             "frame_get(_O, name, _N) ), Ns)")
        assert effects is not None and sorted(set(effects["Ns"])) == ["apple_1", "floor", "table"]
        inter = query_once("episodic:memory_event(_E, _, _, _, _), "
                           "episodic:event_intermediate(_E, _As), "
                           "pyterm:py_encode(_As, Out)")
        assert "remote_1" in repr(inter["Out"])
        # the next fall, with other clutter, is recalled and the type keeps its predicate
        memory.observe("2026-01-06T10:00:00", "kitchen", [Compound("on", ("apple_2", "table"))])
        e2 = memory.observe("2026-01-06T10:05:00", "kitchen",
                            [Compound("on", ("apple_2", "floor")),
                             Compound("on", ("remote_1", "table"))])
        assert e2 is not None and e2.recall.type == "fruit_falls"
        memory.label(e2, "fruit_falls")
        kept = query_once("episodic:memory_type(fruit_falls, _G, _), "
                          "frame_get(_G, action, _A), "
                          "findall(_C, ( frame_get(_A, effects, _P), frame_get(_P, name, on), "
                          "frame_get(_P, arguments, [_O|_]), frame_get(_O, class, _C) ), Cs)")
        assert kept is not None and "apple" in kept["Cs"] and "remote" not in kept["Cs"]


# -- lessons that stay cheap -----------------------------------------------


def _glass_world(tmp_path: Path) -> Path:
    world = tmp_path / "world.pl"
    objects = "".join(f"object(g{i}, glass).\n" for i in range(1, 41))
    world.write_text('scenario(w, "glasses").\n' + objects +
                     "object(table, table).\nobject(floor, floor).\n"
                     "critical_class(hazard, 1, none).\n"
                     "critical_state(hazard, on(G, floor), [isa(G, glass)]).\n")
    return world


def _monday(k: int, minute: int) -> str:
    """10:MM on the k-th Monday from 5 January 2026."""
    t = datetime(2026, 1, 5, 10, minute) + timedelta(weeks=k)
    return t.strftime("%Y-%m-%dT%H:%M")


def _cornerstones(type_: str) -> int:
    answer = query_once("pyterm:py_decode(T0, _T), episodic:memory_type(_T, _G, _), "
                        "aggregate_all(count, rdr:rdr_cornerstone(_G, _, _), N)", T0=type_)
    assert answer is not None
    return int(answer["N"])


def test_a_type_of_one_individual_is_not_recalled_for_another(tmp_path: Path) -> None:
    def falls(memory: Memory, glass: str, k: int) -> object:
        # the k-th Monday, at 8 to 11 in the morning: distinct cases
        t = (datetime(2026, 1, 5, 8 + k % 4) + timedelta(weeks=k)).strftime("%Y-%m-%dT%H:%M")
        memory.observe(t + ":00", "kitchen", [Compound("on", (glass, "table"))])
        event = memory.observe(t + ":30", "kitchen", [Compound("on", (glass, "floor"))])
        assert event is not None
        return event

    with Memory() as memory:
        memory.load_background(_glass_world(tmp_path))
        for k in range(3):
            memory.label(falls(memory, "g1", k), "g1_falls")
        # two distinct cases besides the first: g1 is not a condition yet
        assert falls(memory, "g2", 3).recall.type == "g1_falls"
        memory.label(falls(memory, "g1", 4), "g1_falls")
        # three: every g1_falls was g1's, and g2's fall is not one
        assert falls(memory, "g2", 5).recall.type is None
        assert falls(memory, "g1", 6).recall.type == "g1_falls"
        assert "another(Frame, Case, action/effects/on(1)/name)" in memory.rules("g1_falls")
        # a person says g3's fall is one too: the type is about glasses now
        memory.label(falls(memory, "g3", 7), "g1_falls")
        assert falls(memory, "g2", 8).recall.type == "g1_falls"


def test_a_type_keeps_one_cornerstone_per_distinct_case(tmp_path: Path) -> None:
    with Memory() as memory:
        memory.load_background(_glass_world(tmp_path))
        for k in range(30):
            # the same glass falls on Monday mornings at ten in the kitchen:
            # only the week and the minute differ, which no policy looks at
            t = _monday(k, k % 60)
            memory.observe(t + ":00", "kitchen", [Compound("on", ("g1", "table"))])
            event = memory.observe(t + ":30", "kitchen", [Compound("on", ("g1", "floor"))])
            assert event is not None
            if k >= 3:
                assert event.recall.type == "g1_falls"
            memory.label(event, "g1_falls")
        assert memory.types() == {"g1_falls": 30}
        # the default rule's and the induced rule's: thirty occurrences, one case
        assert _cornerstones("g1_falls") <= 3
    with Memory() as memory:
        memory.load_background(_glass_world(tmp_path))
        for k in range(40):
            t = _monday(k, 0)
            memory.observe(t + ":00", "kitchen", [Compound("on", (f"g{k + 1}", "table"))])
            event = memory.observe(t + ":30", "kitchen",
                                   [Compound("on", (f"g{k + 1}", "floor"))])
            memory.label(event, "glass_falls")
        # forty glasses are forty cases (the name of what fell is a leaf)
        assert 3 < _cornerstones("glass_falls") <= 42


# -- policies that run as clauses -------------------------------------------

_PLAIN = r"""
:- use_module(library(policy_support)).
:- use_module(library(kb)).
:- use_module(library(matching)).
:- use_module(library(rdr)).

% Load each type's printed policies into a module of its own, and compare
% their conclusion for every cornerstone case with the engine's compiled
% policies and with the RDR interpreter.
check(Dir, Files) :-
    kb_open(Dir, []),
    foldl(check_file, Files, 0-[], N-Bad),
    format("checked ~d~n", [N]), format("disagree ~q~n", [Bad]),
    kb_close.

check_file(File, N0-Bad0, N-Bad) :-
    file_base_name(File, Base),
    atom_concat(printed_, Base, M),
    M:consult(File),
    findall(P-C, ( rdr_cornerstone(P, _, C), matching:is_frame(C),
                   current_predicate(M:P/4) ), Pairs0),
    sort(Pairs0, Pairs),
    length(Pairs, K), N is N0 + K,
    findall(File-P-C, ( member(P-C, Pairs),
                        Goal =.. [P, P, C, Concl, _],
                        \+ ( findall(Concl, M:Goal, [Concl]),
                             frames_match(P, C, Concl, _),
                             rdr_eval(P, matching:condition_holds(P), C, Concl, _) ) ), B),
    append(Bad0, B, Bad).
"""


@needs_scenarios
@pytest.mark.parametrize("name", ["friend_visits", "household"])
def test_rules_show_loads_into_plain_swipl_and_concludes_as_the_engine(
        tmp_path: Path, name: str) -> None:
    memory_dir = tmp_path / "memory"
    files = []
    with Memory(memory_dir) as memory:
        list(memory.replay(SCENARIOS / f"{name}.pl"))
        types = sorted(memory.types())
        for t in types:
            files.append(tmp_path / f"{t}.pl")
            files[-1].write_text(memory.rules(t) + "\n")
    script = tmp_path / "check.pl"
    script.write_text(_PLAIN)
    listed = ", ".join(f"'{f}'" for f in files)
    proc = subprocess.run(
        [swipl_executable(), "-q", "-p", f"library={prolog_dir()}",
         "-g", f"check('{memory_dir}', [{listed}])", "-t", "halt", str(script)],
        capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "checked " in proc.stdout, proc.stdout + proc.stderr
    checked = int(proc.stdout.split("checked ")[1].split()[0])
    assert checked >= len(types)
    assert "disagree []" in proc.stdout, proc.stdout


# -- forgetting -------------------------------------------------------------


def _involves(memory: Memory, who: str) -> int:
    answer = query_once("pyterm:py_decode(W0, _W), aggregate_all(count, "
                        "( episodic:memory_event(_E, _, _, _, _), episodic:event_objects(_E, _Os), "
                        "memberchk(_W, _Os) ), N)", W0=who)
    return int(answer["N"])


@needs_scenarios
def test_forget_about_someone_keeps_what_the_types_learned(tmp_path: Path) -> None:
    memory_dir = tmp_path / "memory"
    with Memory(memory_dir) as memory:
        list(memory.replay(SCENARIOS / "household.pl"))
        before = memory.episode_count()
        types = memory.types()
        about = _involves(memory, "jack")
        assert about > 0
        ids = query_once("findall(_E, ( episodic:memory_event(_E, _, _, _, _), "
                         "episodic:event_objects(_E, _Os), memberchk(jack, _Os) ), Es)")["Es"]
        assert memory.forget(about="jack") == about
        assert _involves(memory, "jack") == 0
        assert memory.episode_count() == before - about
        assert memory.types() == types
        # none of them is kept, not even as a policy's cornerstone case
        left = query_once("pyterm:py_decode(Es0, _Es), "
                          "findall(_C, ( rdr:rdr_cornerstone(_, _, _C), memberchk(_C, _Es) ), Cs)",
                          Es0=ids)
        assert left is not None and left["Cs"] == []
        assert query_once("pyterm:py_decode(Es0, _Es), member(_E, _Es), frame_exists(_E)",
                          Es0=ids) is None
        assert query_once("pyterm:py_decode(Es0, _Es), member(_E, _Es), "
                          "rdr:rdr_cornerstone(_, _, _E)", Es0=ids[:1]) is None
    with Memory(memory_dir) as memory:              # reopened: the forgetting was kept
        assert _involves(memory, "jack") == 0
        records = list(memory.replay(SCENARIOS / "friend_visits.pl"))
    assert all(r["recalled"] == r["label"] for r in records)


@needs_scenarios
def test_forget_before_a_date_keeps_the_types_and_their_cases(tmp_path: Path) -> None:
    path = SCENARIOS / "household.pl"
    cut = "2026-02-16T00:00:00"
    older = sum(1 for t, _ in labels_in(path.read_text()) if t < cut)
    memory_dir = tmp_path / "memory"
    with Memory(memory_dir) as memory:
        list(memory.replay(path))
        total = memory.episode_count()
        assert memory.forget(before=cut) == older
        assert memory.episode_count() == total - older
        records = list(memory.replay(SCENARIOS / "friend_visits.pl"))
    assert all(r["recalled"] == r["label"] for r in records)


@needs_scenarios
def test_forget_a_type(tmp_path: Path) -> None:
    with Memory(tmp_path / "memory") as memory:
        list(memory.replay(SCENARIOS / "falling_glass.pl"))
        episodes = memory.episode_count()
        assert memory.forget(type="glass_breaks") == 1
        assert "glass_breaks" not in memory.types()
        assert memory.episode_count() == episodes
        with pytest.raises(EngineError, match="glass_breaks"):
            memory.rules("glass_breaks")
        records = list(memory.replay(SCENARIOS / "falling_glass.pl"))
    breaks = [r for r in records if r["label"] == "glass_breaks"]
    assert breaks[0]["recalled"] is None                  # a new type again
    assert all(r["recalled"] == "glass_breaks" for r in breaks[3:])


def test_forget_takes_exactly_one_thing() -> None:
    with Memory() as memory:
        with pytest.raises(EngineError, match="exactly one"):
            memory.forget()
        with pytest.raises(EngineError, match="exactly one"):
            memory.forget(type="a", about="b")
        with pytest.raises(EngineError, match="iso_8601_time"):
            memory.forget(before="yesterday")
