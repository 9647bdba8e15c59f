"""The episodic memory: events from scenarios, recall, training, rules, CLI."""
from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from pyengine.errors import EngineError
from pyengine.frames import Compound
from pyengine.memory import Memory, score_records

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
needs_scenarios = pytest.mark.skipif(not SCENARIOS.is_dir(), reason="scenarios not present")


def labelled_times(path: Path) -> list[str]:
    """The times of the label/2 clauses, read as text (independently of the engine)."""
    out = []
    for line in path.read_text().splitlines():
        if line.startswith("label("):
            out.append(line.split("'")[1])
    return out


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args],
                          capture_output=True, text=True, timeout=600)


@needs_scenarios
@pytest.mark.parametrize("name", ["household", "friend_visits", "falling_glass", "fallen_fruit"])
def test_one_event_per_labelled_critical_change_and_recall_after_three(name: str) -> None:
    path = SCENARIOS / f"{name}.pl"
    with Memory() as memory:
        records = list(memory.replay(path))
    assert [r["time"] for r in records] == labelled_times(path)
    assert all(r["label"] is not None for r in records)
    score = score_records(records)
    assert score.after_three > 0
    assert score.after_three_correct / score.after_three >= 0.95


@needs_scenarios
def test_every_type_is_recalled_after_its_third_occurrence() -> None:
    with Memory() as memory:
        records = list(memory.replay(SCENARIOS / "household.pl"))
    seen: Counter[str] = Counter()
    per_type: dict[str, list[bool]] = {}
    for r in records:
        if seen[r["label"]] >= 3:
            per_type.setdefault(r["label"], []).append(r["recalled"] == r["label"])
        seen[r["label"]] += 1
    assert len(per_type) == 8
    for label, hits in per_type.items():
        assert sum(hits) / len(hits) >= 0.95, label


@needs_scenarios
def test_records_have_the_documented_fields() -> None:
    with Memory() as memory:
        first = next(iter(memory.replay(SCENARIOS / "friend_visits.pl")))
    assert set(first) == {"time", "event", "recalled", "candidates", "label", "critical",
                          "explanation", "expect"}
    assert first["recalled"] is None and first["critical"] == "hospitality"
    assert first["expect"] == {"type": None, "occurrences": 0, "follows": [], "resolved_by": []}


@needs_scenarios
def test_rules_of_visits_use_the_time_and_glass_uses_neither_time_nor_place() -> None:
    with Memory() as memory:
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        monday = memory.rules("jack_visits_monday_morning")
    assert "match(Frame, Case, weekday)" in monday and "match(Frame, Case, part_of_day)" in monday
    assert "match(Frame, Case, end_time)" in monday
    with Memory() as memory:
        list(memory.replay(SCENARIOS / "falling_glass.pl"))
        glass = memory.rules("glass_breaks")
    assert "match(Frame, Case, action)" in glass
    for word in ("time", "location", "weekday", "part_of_day", "room_name"):
        assert word not in glass


@needs_scenarios
def test_fruit_generalises_to_its_class() -> None:
    with Memory() as memory:
        records = list(memory.replay(SCENARIOS / "fallen_fruit.pl"))
        rules = memory.rules("fruit_falls")
    # apple, banana and orange are all recalled once the type has seen two
    assert all(r["recalled"] == r["label"] for r in records[6:])
    assert "match(Frame, Case, class)" in rules


@needs_scenarios
def test_memory_persists_and_a_later_run_continues(tmp_path: Path) -> None:
    d = tmp_path / "memory"
    with Memory(d) as memory:
        list(memory.replay(SCENARIOS / "falling_glass.pl"))
        before = memory.types()
    with Memory(d) as memory:
        assert memory.types() == before
        records = list(memory.replay(SCENARIOS / "household.pl"))
        after = memory.types()
    glass = [r for r in records if r["label"] in ("glass_breaks", "sweep_glass")]
    # known from the first run: recalled from their first occurrence on
    assert glass and all(r["recalled"] == r["label"] for r in glass)
    assert after["glass_breaks"] == before["glass_breaks"] + 8


def test_observe_label_recall_explain_from_python(tmp_path: Path) -> None:
    world = tmp_path / "world.pl"
    world.write_text(
        'scenario(mine, "a glass").\n'
        "object(g1, glass).\nobject(g2, glass).\nobject(table, table).\nobject(floor, floor).\n"
        "critical_class(hazard, 1, none).\n"
        "critical_state(hazard, on(G, floor), [isa(G, glass)]).\n")
    with Memory() as memory:
        memory.load_background(world)
        assert memory.observe("2026-01-05T10:00:00", "kitchen",
                              [Compound("on", ("g1", "table"))]) is None
        e1 = memory.observe("2026-01-05T10:05:00", "kitchen", [Compound("on", ("g1", "floor"))])
        assert e1 is not None and e1.recall.type is None and e1.critical == "hazard"
        memory.label(e1, "glass_falls")
        memory.observe("2026-01-06T09:00:00", "office", [Compound("on", ("g2", "table"))])
        e2 = memory.observe("2026-01-06T09:01:00", "office", [Compound("on", ("g2", "floor"))])
        assert e2 is not None and e2.recall.type == "glass_falls"
        assert e2.recall.collection == "episodic"
        assert any("action" in line for line in memory.explain(e2))
        memory.label(e2, "glass_falls")
        assert memory.types() == {"glass_falls": 2}
        assert "glass_falls(Frame, Case, match, " in memory.rules("glass_falls")


def test_bad_time_is_refused() -> None:
    with Memory() as memory:
        with pytest.raises(EngineError, match="iso_8601_time"):
            memory.observe("yesterday", "kitchen", [])


BAD = {
    "syntax": ("snapshot('2026-01-01T10:00:00', k, [a(]).\n", ":1:", "Syntax error"),
    "unknown clause": ("region(k).\nfoo(bar).\n", ":2:", "scenario_clause"),
    "time order": ("snapshot('2026-01-02T10:00:00', k, []).\n"
                   "snapshot('2026-01-01T10:00:00', k, []).\n", ":2:", "time_order"),
    "label without snapshot": ("snapshot('2026-01-02T10:00:00', k, []).\n"
                               "label('2026-01-03T10:00:00', t).\n", ":2:", "does not exist"),
    "background late": ("snapshot('2026-01-02T10:00:00', k, []).\nregion(k).\n", ":2:",
                        "background_after_snapshot"),
    "class cycle": ("subclass(a, b).\nsubclass(b, a).\n", ":1:", "acyclic_subclass"),
    "undeclared critical class": ("critical_class(h, 1, nosuch).\n", ":1:", "nosuch"),
    "state of no class": ("critical_state(nope, on(X, floor), [isa(X, glass)]).\n", ":1:", "nope"),
    "two classes": ("object(j, friend).\nobject(j, person).\n", ":2:", "one_class_per_object"),
    "label first": ("label('2026-01-01T10:00:00', t).\nsnapshot('2026-01-01T10:00:00', k, []).\n",
                    ":1:", "snapshot_not_yet_seen"),
    "label twice": ("snapshot('2026-01-01T10:00:00', k, []).\nlabel('2026-01-01T10:00:00', t).\n"
                    "label('2026-01-01T10:00:00', u).\n", ":3:", "labelled_twice"),
    "no such day": ("snapshot('2026-02-30T10:00:00', k, []).\n", ":1:", "scenario_clause"),
    "time zone": ("snapshot('2026-02-03T10:00:00+02:00', k, []).\n", ":1:", "scenario_clause"),
}


@needs_scenarios
@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_scenario_is_rejected_and_memory_unchanged(tmp_path: Path, case: str) -> None:
    text, where, why = BAD[case]
    bad = tmp_path / "bad.pl"
    bad.write_text(text)
    memory = tmp_path / "memory"
    good = run("run", str(SCENARIOS / "fallen_fruit.pl"), "--memory", str(memory), "--json")
    assert good.returncode == 0, good.stderr
    files = {p.name: p.read_bytes() for p in memory.iterdir()}
    proc = run("run", str(bad), "--memory", str(memory), "--json")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert str(bad) + where in lines[0] and why in lines[0]
    assert proc.stdout == ""
    assert {p.name: p.read_bytes() for p in memory.iterdir()} == files


@needs_scenarios
def test_cli_run_json_then_rules_show(tmp_path: Path) -> None:
    memory = tmp_path / "memory"
    proc = run("run", str(SCENARIOS / "friend_visits.pl"), "--memory", str(memory), "--json")
    assert proc.returncode == 0, proc.stderr
    lines = [json.loads(line) for line in proc.stdout.splitlines()]
    assert len(lines) == 25 and "summary" in lines[-1]
    assert lines[-1]["summary"]["after_three_rate"] >= 0.95
    shown = run("rules", "show", "jack_visits_monday_morning", "--memory", str(memory))
    assert shown.returncode == 0, shown.stderr
    assert "weekday" in shown.stdout and "part_of_day" in shown.stdout
    missing = run("rules", "show", "nope", "--memory", str(memory))
    assert missing.returncode == 2 and "known types" in missing.stderr


def test_cli_run_missing_file(tmp_path: Path) -> None:
    proc = run("run", str(tmp_path / "none.pl"))
    assert proc.returncode == 2 and "no such scenario file" in proc.stderr


def test_train_with_a_person_through_a_callback(tmp_path: Path) -> None:
    world = tmp_path / "world.pl"
    world.write_text(
        "object(g1, glass).\nobject(g2, glass).\nobject(table, table).\nobject(floor, floor).\n"
        "critical_class(hazard, 1, none).\ncritical_state(hazard, on(G, floor), [isa(G, glass)]).\n")
    asked: list[dict] = []

    def trainer(question: dict) -> bool:
        asked.append(question)
        return True            # the same type; every difference may be ignored

    with Memory() as memory:
        memory.load_background(world)
        memory.observe("2026-01-05T10:00:00", "kitchen", [Compound("on", ("g1", "table"))])
        e1 = memory.observe("2026-01-05T10:05:00", "kitchen", [Compound("on", ("g1", "floor"))])
        memory.label(e1, "glass_falls")
        memory.observe("2026-01-07T20:00:00", "office", [Compound("on", ("g2", "table"))])
        e2 = memory.observe("2026-01-07T20:05:00", "office", [Compound("on", ("g2", "floor"))])
        assert e2 is not None
        questions = memory.train(e2, "glass_falls", trainer)
    assert asked[0]["question"] == "same"
    assert all(q in [{k: a[k] for k in ("frame", "slot", "matches")} for a in asked[1:]]
               for q in questions)
    with pytest.raises(EngineError, match="does not exist"):
        with Memory() as memory:
            memory.train("event_1", "nope", trainer)


def test_an_event_is_trained_once(tmp_path: Path) -> None:
    world = tmp_path / "world.pl"
    world.write_text("object(g1, glass).\nobject(floor, floor).\ncritical_class(hazard, 1, none).\n"
                     "critical_state(hazard, on(G, floor), [isa(G, glass)]).\n")
    with Memory() as memory:
        memory.load_background(world)
        e = memory.observe("2026-01-05T10:05:00", "kitchen", [Compound("on", ("g1", "floor"))])
        memory.label(e, "glass_falls")
        with pytest.raises(EngineError, match="labelled glass_falls already"):
            memory.label(e, "other")
        with pytest.raises(EngineError, match="does not exist"):
            memory.label("event_99", "glass_falls")
        assert memory.types() == {"glass_falls": 1}
        with pytest.raises(EngineError, match="not an atom or a Compound"):
            memory.observe("2026-01-05T11:00:00", "kitchen", [42])
        with pytest.raises(EngineError, match="list of terms"):
            memory.observe("2026-01-05T11:00:00", "kitchen", "on")


def test_places_are_the_rooms_of_a_loaded_map(tmp_path: Path) -> None:
    from pyengine.topo.outputs import load_into_kb
    from pyengine.topo.pipeline import segment
    from pyengine.topo.synth import generate_floor_plan

    plan = generate_floor_plan(3)
    seg = segment(plan.grid)
    world = tmp_path / "world.pl"
    world.write_text("object(g1, glass).\nobject(floor, floor).\ncritical_class(hazard, 1, none).\n"
                     "critical_state(hazard, on(G, floor), [isa(G, glass)]).\n")
    with Memory() as memory:
        load_into_kb(seg)
        memory.load_background(world)
        with pytest.raises(EngineError, match="no room of that name"):
            memory.observe("2026-01-05T10:00:00", "attic", [])
        r, c = plan.objects[0].cell
        x, y = plan.grid.cell_to_world(r, c)
        e = memory.observe("2026-01-05T10:05:00", (x, y), [Compound("on", ("g1", "floor"))])
        assert e is not None
        from pyengine.bridge import query_once
        answer = query_once("pyterm:py_decode(E0, _E), frames:frame_get(_E, end_location, _L), "
                            "frames:frame_get(_L, room_name, N)", E0=e.id)
        assert answer is not None and answer["N"] == seg.rooms.names[int(seg.rooms.labels[r, c])]


@needs_scenarios
def test_a_memory_has_one_writer_at_a_time(tmp_path: Path) -> None:
    with Memory(tmp_path / "m"):
        proc = run("run", str(SCENARIOS / "friend_visits.pl"), "--memory", str(tmp_path / "m"))
        reader = run("rules", "show", "x", "--memory", str(tmp_path / "m"))
    assert proc.returncode == 2 and "in use by another process" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    # a reader reads beside the writer (here: no such type, and nothing else)
    assert reader.returncode == 2 and "known types: none" in reader.stderr, reader.stderr


def test_read_commands_do_not_create_a_memory(tmp_path: Path) -> None:
    proc = run("rules", "show", "x", "--memory", str(tmp_path / "none"))
    assert proc.returncode == 2 and "no such memory" in proc.stderr
    assert not (tmp_path / "none").exists()


@needs_scenarios
def test_labels_without_event_are_reported(tmp_path: Path) -> None:
    lines = (SCENARIOS / "fallen_fruit.pl").read_text().splitlines()
    # a label for the non-critical binning snapshot right after the first pick-up
    i = next(k for k, line in enumerate(lines) if "in(apple_1, bin)" in line)
    time = lines[i].split("'")[1]
    lines.insert(i + 1, f"label('{time}', binning).")
    f = tmp_path / "extra_label.pl"
    f.write_text("\n".join(lines) + "\n")
    proc = run("run", str(f), "--json")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.splitlines()[-1])["summary"]
    assert summary["labels_without_event"] == [{"line": i + 2, "time": time, "label": "binning"}]


@needs_scenarios
def test_cli_train_with_scripted_answers(tmp_path: Path) -> None:
    memory = tmp_path / "memory"
    proc = run("run", str(SCENARIOS / "friend_visits.pl"), "--memory", str(memory), "--json")
    assert proc.returncode == 0, proc.stderr
    records = [json.loads(line) for line in proc.stdout.splitlines()[:-1]]
    friday = next(r for r in records if r["label"] == "jack_visits_friday_evening")
    answers = tmp_path / "answers.txt"
    # "is it a Monday visit?" no; then every slot question: yes (relevant)
    answers.write_text("n\n" + "y\n" * 40)
    proc = run("train", friday["event"], "jack_visits_monday_morning", "--memory", str(memory),
               "--answers", str(answers))
    assert proc.returncode == 0, proc.stderr
    assert "trained the policy of jack_visits_monday_morning" in proc.stdout
    assert "jack_visits_monday_morning(Frame, Case, no_match, " in proc.stdout
    bad = tmp_path / "bad.txt"
    bad.write_text("maybe\n")
    proc = run("train", friday["event"], "serve_tea", "--memory", str(memory), "--answers", str(bad))
    assert proc.returncode == 2 and "answers are y or n" in proc.stderr
    proc = subprocess.run([sys.executable, "-m", "pyengine", "train", friday["event"], "serve_tea",
                           "--memory", str(memory)], input="", capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 2 and "no answer" in proc.stderr
