"""Asking the memory about its episodes, checked against what the scenario files say happened.

Every expected answer comes from ``scenario_truth`` (the file replayed by
FORMAT.md's semantics without the engine), never from what the engine
stored.
"""
from __future__ import annotations

import json
import random
import subprocess
import sys
from collections.abc import Iterator
from datetime import timedelta
from pathlib import Path

import pytest

from pyengine.episodes import query_terms
from pyengine.errors import EngineError
from pyengine.frames import Compound
from pyengine.memory import Memory

sys.path.insert(0, str(Path(__file__).resolve().parent))
from scenario_truth import Truth, TruthEvent, part_of_day, term_text, truth_of  # noqa: E402

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
NAMES = ["friend_visits", "falling_glass", "fallen_fruit", "household"]
WEEKDAYS = ["monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"]


@pytest.fixture(scope="class", params=NAMES)
def replayed(request: pytest.FixtureRequest) -> Iterator[tuple[Memory, Truth]]:
    path = SCENARIOS / f"{request.param}.pl"
    truth = truth_of(path)
    memory = Memory()
    try:
        list(memory.replay(path))
        yield memory, truth
    finally:
        memory.close()


def times(episodes: list) -> list[str]:
    return [e.time for e in episodes]


def truth_times(truth: Truth, keep) -> list[str]:
    return [e.time for e in truth.events if keep(e)]


def critical_below(truth: Truth, cls: str, ancestor: str) -> bool:
    while cls != "none":
        if cls == ancestor:
            return True
        cls = truth.critical_parent.get(cls, "none")
    return False


def sequences(truth: Truth) -> dict[int, set[int]]:
    """Each event's sequence: the events linked to it through connected events."""
    group = {e.index: {e.index} for e in truth.events}
    for e in truth.events:
        for i in e.appeared_in:
            merged = group[e.index] | group[i]
            for j in merged:
                group[j] = merged
    return group


def cues_of(truth: Truth, seed: int) -> Iterator[tuple[TruthEvent, dict]]:
    """Generated cues: part of an event's own changes, with or without when and where.

    The answer the scenario names is the event itself: every item of the
    cue is true of it, and ``before`` excludes the later events, so it is
    the most recent event that has the whole cue.
    """
    rng = random.Random(seed)
    for t in truth.events:
        for _ in range(3):
            k = rng.randint(1, len(t.changed))
            literals = rng.sample(t.changed, k)
            cue: dict = {"effects": literals}
            when = rng.choice(["none", "time", "weekday", "both"])
            if when == "time":
                cue["time"] = t.time
            elif when in ("weekday", "both"):
                cue["weekday"] = WEEKDAYS[t.when.weekday()]
                if when == "both":
                    cue["part_of_day"] = part_of_day(t.when.hour)
            if rng.random() < 0.3:
                cue["where"] = t.place
            cue["before"] = (t.when + timedelta(minutes=1)).isoformat()
            yield t, cue


class TestScenarioEpisodes:
    """Queries, navigation and retrieval on each replayed scenario."""

    def test_the_episodes_are_what_the_scenario_says_happened(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        episodes = memory.episodes()
        assert len(episodes) == len(truth.events)
        by_id = {e.id: e for e in episodes}
        for t, e in zip(truth.events, episodes):
            assert (e.time, e.label, e.critical, e.kind, e.place, e.start_place) == \
                (t.time, t.label, t.critical, t.kind, t.place, t.start_place)
            assert set(e.objects) == t.objects
            assert e.weekday == WEEKDAYS[t.when.weekday()]
            assert e.part_of_day == part_of_day(t.when.hour)
            assert sorted(by_id[c].time for c, _ in e.connected) == \
                [truth.events[i].time for i in t.appeared_in]
            assert memory.episode(e.id) == e

    def test_episodes_by_type(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        labels = {e.label for e in truth.events if e.label}
        assert labels
        for label in labels:
            assert times(memory.episodes(type=label)) == truth_times(truth, lambda e: e.label == label)
        with pytest.raises(EngineError, match="event_type"):
            memory.episodes(type="no_such_type")

    def test_episodes_by_time_range(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        rng = random.Random(11)
        whens = [e.when for e in truth.events]
        for _ in range(30):
            a, b = sorted(rng.sample(range(len(whens)), 2))
            since = whens[a] - timedelta(minutes=rng.choice([0, 1, 90]))
            until = whens[b] + timedelta(minutes=rng.choice([0, 1]))
            got = memory.episodes(since=since.isoformat(), until=until.isoformat())
            assert times(got) == truth_times(truth, lambda e: since <= e.when < until)
        day = whens[len(whens) // 2].date()
        got = memory.episodes(since=day.isoformat(), until=(day + timedelta(days=1)).isoformat())
        assert times(got) == truth_times(truth, lambda e: e.when.date() == day)
        assert memory.episodes(since="2100-01-01") == []

    def test_episodes_by_weekday_and_part_of_day(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        for day in WEEKDAYS:
            assert times(memory.episodes(weekday=day)) == \
                truth_times(truth, lambda e: WEEKDAYS[e.when.weekday()] == day)
            for part in ("morning", "afternoon", "evening", "night"):
                assert times(memory.episodes(weekday=day, part_of_day=part, order="desc")) == \
                    truth_times(truth, lambda e: WEEKDAYS[e.when.weekday()] == day
                                and part_of_day(e.when.hour) == part)[::-1]

    def test_episodes_by_place_object_critical_state_and_kind(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        for room in {e.place for e in truth.events} | {e.start_place for e in truth.events}:
            assert times(memory.episodes(where=room)) == \
                truth_times(truth, lambda e: room in (e.place, e.start_place))
        objects = set().union(*(e.objects for e in truth.events))
        for obj in sorted(objects):
            assert times(memory.episodes(about=obj)) == truth_times(truth, lambda e: obj in e.objects)
        classes = {e.critical for e in truth.events}
        for cls in classes | {truth.critical_parent.get(c, "none") for c in classes} - {"none"}:
            assert times(memory.episodes(critical=cls)) == \
                truth_times(truth, lambda e: critical_below(truth, e.critical, cls))
        for kind in ("appears", "resolves"):
            assert times(memory.episodes(kind=kind)) == truth_times(truth, lambda e: e.kind == kind)

    def test_episodes_by_sequence_and_navigation(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        episodes = memory.episodes()
        groups = sequences(truth)
        for t, e in zip(truth.events, episodes):
            want = sorted(groups[t.index])
            assert times(memory.episodes(sequence=e.id)) == [truth.events[i].time for i in want]
            assert memory.sequence(e) == [episodes[i].id for i in want]
            k = want.index(t.index)
            assert memory.next(e, within="sequence") == (episodes[want[k + 1]].id
                                                         if k + 1 < len(want) else None)
            assert memory.previous(e, within="sequence") == (episodes[want[k - 1]].id
                                                             if k > 0 else None)
            assert memory.next(e) == (episodes[t.index + 1].id
                                      if t.index + 1 < len(episodes) else None)
            assert memory.previous(e) == (episodes[t.index - 1].id if t.index > 0 else None)

    def test_filters_together_order_limit_and_offset(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        rng = random.Random(5)
        rooms = sorted({e.place for e in truth.events})
        objects = sorted(set().union(*(e.objects for e in truth.events)))
        labels = sorted({e.label for e in truth.events if e.label})
        for _ in range(150):
            filters: dict = {}
            tests = []
            if rng.random() < 0.5:
                label = rng.choice(labels)
                filters["type"] = label
                tests.append(lambda e, label=label: e.label == label)
            if rng.random() < 0.5:
                obj = rng.choice(objects)
                filters["about"] = obj
                tests.append(lambda e, obj=obj: obj in e.objects)
            if rng.random() < 0.4:
                room = rng.choice(rooms)
                filters["where"] = room
                tests.append(lambda e, room=room: room in (e.place, e.start_place))
            if rng.random() < 0.4:
                day = rng.choice(WEEKDAYS)
                filters["weekday"] = day
                tests.append(lambda e, day=day: WEEKDAYS[e.when.weekday()] == day)
            if rng.random() < 0.3:
                since = rng.choice(truth.events).when
                filters["since"] = since.isoformat()
                tests.append(lambda e, since=since: e.when >= since)
            order = rng.choice(["asc", "desc"])
            limit = rng.choice([None, 1, 2, 5])
            offset = rng.choice([0, 0, 1, 3])
            want = truth_times(truth, lambda e: all(t(e) for t in tests))
            if order == "desc":
                want = want[::-1]
            want = want[offset:] if limit is None else want[offset:offset + limit]
            assert times(memory.episodes(**filters, order=order, limit=limit, offset=offset)) == \
                want, filters

    def test_retrieval_by_cue_finds_the_named_episode(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        ids = {e.time: e.id for e in memory.episodes()}
        ranks = []
        for t, cue in cues_of(truth, 3):
            matches = memory.retrieve(**cue, limit=3)
            got = [m.episode for m in matches]
            ranks.append(got.index(ids[t.time]) if ids[t.time] in got else None)
            for m in matches:
                assert m.score == pytest.approx(sum(s.weight for s in m.slots), abs=0.01)
                assert {s.item for s in m.slots} >= {f"effect({term_text(x)})"
                                                     for x in cue["effects"]}
        assert None not in ranks                       # top 3 for every cue
        assert ranks.count(0) / len(ranks) >= 0.95     # top 1 for at least 95%

    def test_walking_the_days_retrieves_what_bounding_does(self, replayed: tuple[Memory, Truth]) -> None:
        # a memory of months walks the days for a cue many episodes share;
        # on these files the bounds decide: both must give the same matches
        memory, truth = replayed
        from pyengine.episodes import cue_terms, retrieve
        for t, cue in cues_of(truth, 8):
            before = cue.pop("before")
            items = cue_terms(**cue)
            for limit in (1, 3, 6):
                walked = retrieve(items, limit=limit, strategy="walk")
                bounded = retrieve(items, limit=limit, strategy="bounds")
                assert walked == bounded
                assert retrieve(items, limit=limit, before=before, strategy="walk") == \
                    retrieve(items, limit=limit, before=before, strategy="bounds")

    def test_retrieval_prohibitions_and_bounds(self, replayed: tuple[Memory, Truth]) -> None:
        memory, truth = replayed
        episodes = memory.episodes()
        last = truth.events[-1]
        cue = list(last.changed)
        best = memory.retrieve(cue, limit=2)
        assert best and best[0].episode == episodes[-1].id
        rest = memory.retrieve(cue, limit=5, prohibit=[best[0].episode])
        assert best[0].episode not in [m.episode for m in rest]
        middle = episodes[len(episodes) // 2]
        for m in memory.retrieve(cue, limit=10, before=middle):
            assert memory.episode(m.episode).seconds < middle.seconds
        for m in memory.retrieve(cue, limit=10, after=middle.time):
            assert memory.episode(m.episode).seconds > middle.seconds


@pytest.mark.parametrize("name, first, then", [
    ("friend_visits", "jack_visits_monday_morning", "serve_tea"),
    ("friend_visits", "jack_visits_friday_evening", "serve_beer"),
    ("household", "jack_visits_monday_morning", "serve_tea"),
    ("household", "jack_visits_friday_evening", "serve_beer"),
    ("household", "glass_breaks", "sweep_glass"),
    ("falling_glass", "glass_breaks", "sweep_glass"),
])
def test_expect_names_what_followed_with_its_counts(name: str, first: str, then: str) -> None:
    path = SCENARIOS / f"{name}.pl"
    truth = truth_of(path)
    with Memory() as memory:
        records = {r["time"]: r for r in memory.replay(path)}
        ids = {e.time: e.id for e in memory.episodes()}
        resolver = {i: t for t in truth.events for i in t.appeared_in}
        occurrences = [t for t in truth.events if t.label == first]
        assert len(occurrences) >= 4
        for n, t in enumerate(occurrences):
            past = occurrences[:n]
            followed = sum(1 for p in past if p.index in resolver
                           and resolver[p.index].label == then)
            delays = sorted((resolver[p.index].when - p.when).total_seconds() for p in past
                            if p.index in resolver and resolver[p.index].label == then)
            x = memory.expect(ids[t.time])
            assert (x.type, x.occurrences) == (first, n)
            if n >= 3:                          # after the third labelled occurrence
                assert x.follows[0].type == then and x.follows[0].count == followed
                assert x.resolved_by[0].type == then
                assert x.follows[0].delay == pytest.approx(
                    (delays[(len(delays) - 1) // 2] + delays[len(delays) // 2]) / 2)
                # the run record, made before the label was read, expects the same
                rec = records[t.time]["expect"]
                assert rec["type"] == records[t.time]["recalled"] == first
                assert rec["follows"][0] == {"type": then, "count": followed,
                                             "share": round(followed / n, 3),
                                             "delay": x.follows[0].delay}


def test_bad_queries_are_refused() -> None:
    with Memory() as memory:
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        for bad in ({"since": "yesterday"}, {"weekday": "someday"}, {"limit": -1},
                    {"sequence": "event_999"}, {"order": "sideways"}, {"where": "attic"}):
            with pytest.raises(EngineError):
                memory.episodes(**bad)
        with pytest.raises(EngineError, match="filter"):
            query_terms(colour="red")
        with pytest.raises(EngineError):
            memory.expect("event_999")
        with pytest.raises(EngineError):
            memory.next("event_999")
        with pytest.raises(EngineError):
            memory.retrieve([Compound("at_house", ("X",))], time="noon")


def test_forgetting_updates_the_indexes_and_they_persist(tmp_path: Path) -> None:
    path = SCENARIOS / "friend_visits.pl"
    truth = truth_of(path)
    with Memory(tmp_path / "m") as memory:
        list(memory.replay(path))
        assert memory.forget(about="mia") == sum(1 for e in truth.events if "mia" in e.objects)
        assert memory.episodes(about="mia") == []
    with Memory(tmp_path / "m", read_only=True) as memory:
        assert times(memory.episodes(about="jack")) == \
            truth_times(truth, lambda e: "jack" in e.objects and "mia" not in e.objects)
        kept = truth_times(truth, lambda e: "mia" not in e.objects)
        assert times(memory.episodes()) == kept


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args],
                          capture_output=True, text=True, timeout=600)


def test_cli_query_retrieve_and_expect(tmp_path: Path) -> None:
    path = SCENARIOS / "household.pl"
    truth = truth_of(path)
    mem = str(tmp_path / "m")
    assert run("run", str(path), "--memory", mem).returncode == 0
    out = run("query", "--type", "serve_tea", "--since", "2026-03-01", "--json", "--memory", mem)
    assert out.returncode == 0, out.stderr
    got = [json.loads(line)["time"] for line in out.stdout.splitlines()]
    assert got == truth_times(truth, lambda e: e.label == "serve_tea" and e.time >= "2026-03-01")
    out = run("query", "--about", "jack", "--where", "hallway", "--desc", "--limit", "2",
              "--memory", mem)
    assert out.returncode == 0 and out.stdout.splitlines()[-1] == "2 episodes"
    glass = next(t for t in truth.events if t.label == "glass_breaks")
    args = [a for x in glass.changed for a in ("--effect", term_text(x))]
    out = run("retrieve", *args, "--time", glass.time, "--json", "--limit", "1", "--memory", mem)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["time"] == glass.time
    visit = [t for t in truth.events if t.label == "jack_visits_monday_morning"][3]
    episode = json.loads(run("query", "--since", visit.time, "--limit", "1", "--json",
                             "--memory", mem).stdout)["id"]
    out = run("expect", episode, "--json", "--memory", mem)
    assert json.loads(out.stdout)["follows"][0]["type"] == "serve_tea"
    for bad in (["query", "--since", "soon", "--memory", mem],
                ["query", "--type", "nope", "--memory", mem],
                ["retrieve", "--effect", "broken(", "--memory", mem],
                ["expect", "event_999", "--memory", mem],
                ["query", "--memory", str(tmp_path / "absent")]):
        out = run(*bad)
        assert out.returncode == 2, bad
        assert len(out.stderr.strip().splitlines()) == 1 and "Traceback" not in out.stderr, bad


def test_episodes_at_a_point_of_the_map(tmp_path: Path) -> None:
    # a robot on a segmented map reports its position; a query names a
    # point, and gets the episodes that started or ended in its room
    import numpy as np

    from pyengine.topo import segment
    from pyengine.topo.outputs import load_into_kb
    from pyengine.topo.synth import generate_floor_plan

    plan = generate_floor_plan(3)
    seg = segment(plan.grid)
    rng = random.Random(2)
    rooms = sorted(int(r) for r in np.unique(seg.rooms.labels) if r > 0)
    cells = {r: np.argwhere(seg.rooms.labels == r) for r in rooms}

    def point(room: int) -> tuple[float, float]:
        r, c = cells[room][rng.randrange(len(cells[room]))]
        return plan.grid.cell_to_world(int(r), int(c))

    source = (SCENARIOS / "friend_visits.pl").read_text().splitlines()
    where = {}                                   # snapshot time -> room of the robot
    renamed = []
    for line in source:
        if line.startswith("snapshot("):
            time = line.split("'")[1]
            where[time] = rng.choice(rooms)
            head, rest = line.split(", ", 1)
            line = f"{head}, {seg.rooms.names[where[time]]}, {rest.split(', ', 1)[1]}"
        renamed.append(line)
    truth = truth_of(_written(tmp_path / "renamed.pl", renamed))
    with Memory() as memory:
        load_into_kb(seg)
        memory.load_background(SCENARIOS / "friend_visits.pl")
        from pyengine.gen import parse_clauses
        for clause in parse_clauses((SCENARIOS / "friend_visits.pl").read_text()):
            t = clause.term
            if getattr(t, "name", None) == "snapshot":
                memory.observe(str(t.args[0]), point(where[str(t.args[0])]), t.args[2])
        for room in rooms:
            name = seg.rooms.names[room]
            assert times(memory.episodes(where=point(room))) == \
                truth_times(truth, lambda e: name in (e.place, e.start_place)), name


def _written(path: Path, lines: list[str]) -> Path:
    path.write_text("\n".join(lines) + "\n")
    return path
