"""``make demo``: the whole chain, from a map to recalled events.

1. the knowledge base: the core ontology and an event type made from an
   observation (createFrameSubclass);
2. topological mapping: a synthetic floor plan segmented into rooms, named
   from the objects seen in them, stored as facts;
3. a household scenario of its own, written in the scenario format, whose
   places are the map's rooms (the robot's position grounded to its room);
4. the replay: what was recalled before each label, the rules learned and
   one explanation.

Run as ``python -m pyengine.demo``.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from .bridge import query_once
from .frames.view import render
from .kb import KnowledgeBase
from .memory import Memory, score_records

__all__ = ["main", "write_household_scenario"]


def _section(title: str) -> None:
    print(f"\n=== {title} " + "=" * max(0, 66 - len(title)))


def demo_frames() -> None:
    """The frame system: the core ontology and createFrameSubclass."""
    _section("1. The knowledge base: the core ontology (section 4.2.3)")
    with KnowledgeBase() as kb:
        print(", ".join(sorted(f for f, k in kb.frames().items() if k == "generic")))
        t = kb.new("time", values={"weekday": "monday", "part_of_day": "morning", "hour": 9})
        e = kb.new("event", values={"start_time": t, "end_time": t,
                                    "action": kb.nested("action", {"name": "visit"})})
        g = kb.subclass(e, "jack_visits")
        print(f"\ncreateFrameSubclass({e}) made the event type {g}; its time (start and end):")
        print(render(kb.frame(kb.get(g, "end_time"))))


def _room_cell(labels: np.ndarray, room: int) -> tuple[int, int]:
    """A cell deep inside a room (where the robot stands)."""
    from scipy import ndimage

    mask = labels == room
    dist = ndimage.distance_transform_edt(mask)
    r, c = np.unravel_index(int(np.argmax(dist)), dist.shape)
    return int(r), int(c)


def write_household_scenario(path: Path, places: dict[str, str]) -> None:
    """Write six weeks of a household in the scenario format.

    ``places`` maps the roles ``arrival``, ``kitchen`` and ``lounge`` to
    region names (the map's rooms).  Jack visits on Monday mornings (tea
    follows) and Friday evenings (beer follows); a glass breaks in the
    kitchen every week and is swept up; things are moved about in between.
    """
    rng = np.random.default_rng(11)
    arrive, kitchen, lounge = places["arrival"], places["kitchen"], places["lounge"]
    out = ['scenario(demo_household, "Six weeks of the demo house: visits, a glass, clutter").']
    out += [f"region({r})." for r in sorted(set(places.values()))]
    objects = {"robot": "robot", "anna": "occupant", "jack": "friend", "floor": "floor",
               "bin": "bin", "brush": "brush", "kettle": "kettle", "fridge": "fridge",
               "kitchen_table": "table", "sofa": "sofa", "book_1": "book", "keys_1": "keys"}
    weeks = 6
    for k in range(1, 2 * weeks + 1):
        objects[f"cup_{k}"] = "cup"
        objects[f"beer_{k}"] = "beer_bottle"
    for k in range(1, weeks + 1):
        objects[f"glass_{k}"] = "glass"
    out += [f"object({o}, {c})." for o, c in objects.items()]
    out += ["subclass(occupant, person).", "subclass(friend, person).", "subclass(table, furniture).",
            "subclass(sofa, furniture).", "subclass(glass, container).", "subclass(cup, container).",
            "critical_class(hazard, 1, none).", "critical_class(hospitality, 2, none).",
            "critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]).",
            "critical_state(hospitality, at_house(P), [isa(P, friend), \\+ holding(P, _)]).",
            "primary_argument(holding/2, 1)."]
    steps: list[tuple[str, str]] = []

    def snap(day: str, hh: int, mm: int, region: str, atoms: list[str], label: str | None = None) -> None:
        t = f"'2026-{day}T{hh:02d}:{mm:02d}:00'"
        steps.append((t, f"snapshot({t}, {region}, [{', '.join(atoms)}])."))
        if label:
            steps.append((t, f"label({t}, {label})."))

    clutter = ["on(book_1, sofa)", "on(book_1, kitchen_table)", "on(keys_1, sofa)",
               "on(keys_1, kitchen_table)"]
    mondays = ["02-02", "02-09", "02-16", "02-23", "03-02", "03-09"]
    fridays = ["02-06", "02-13", "02-20", "02-27", "03-06", "03-13"]
    glass_days = ["02-04", "02-11", "02-17", "02-25", "03-04", "03-11"]
    for w in range(weeks):
        c1, c2 = 2 * w + 1, 2 * w + 2
        h = int(rng.integers(8, 11))
        snap(mondays[w], h, 0, arrive, ["at_house(jack)", "in_room(jack, hall)",
                                        str(rng.choice(clutter))], "jack_visits_monday_morning")
        snap(mondays[w], h, 5, kitchen, ["switched_on(kettle)"])
        snap(mondays[w], h, 10, lounge, [f"holding(jack, cup_{c1})", f"holding(anna, cup_{c2})",
                                         "not(switched_on(kettle))"], "serve_tea")
        snap(mondays[w], h + 1, 30, arrive, ["not(at_house(jack))", "not(in_room(jack, hall))",
                                             f"not(holding(jack, cup_{c1}))"])
        g = w + 1
        gh = int(rng.integers(7, 22))
        snap(glass_days[w], gh, 0, kitchen, [f"on(glass_{g}, kitchen_table)", str(rng.choice(clutter))])
        snap(glass_days[w], gh, 2, kitchen, [f"on(glass_{g}, floor)", f"broken(glass_{g})"],
             "glass_breaks")
        snap(glass_days[w], gh, 5, kitchen, ["holding(anna, brush)"])
        snap(glass_days[w], gh, 8, kitchen, [f"not(on(glass_{g}, floor))", f"in(glass_{g}, bin)"],
             "sweep_glass")
        h = int(rng.integers(18, 20))
        snap(fridays[w], h, 0, arrive, ["at_house(jack)", "in_room(jack, hall)"],
             "jack_visits_friday_evening")
        snap(fridays[w], h, 4, kitchen, [f"in(beer_{c1}, fridge)", f"in(beer_{c2}, fridge)"])
        snap(fridays[w], h, 8, lounge, [f"holding(jack, beer_{c1})", f"holding(anna, beer_{c2})",
                                        f"not(in(beer_{c1}, fridge))", f"not(in(beer_{c2}, fridge))"],
             "serve_beer")
        snap(fridays[w], h + 2, 0, arrive, ["not(at_house(jack))", "not(in_room(jack, hall))",
                                            f"not(holding(jack, beer_{c1}))"])
    steps.sort(key=lambda s: (s[0], not s[1].startswith("snapshot")))
    out += [s for _, s in steps]
    path.write_text("% Written by pyengine.demo in the format of ../shared/scenarios/FORMAT.md.\n"
                    + "\n".join(out) + "\n")


def demo_map_and_memory(workdir: Path) -> None:
    """Segment the demo map, ground a scenario's places to its rooms, replay it."""
    from .topo.grid import load_map
    from .topo.merge import name_rooms
    from .topo.outputs import load_into_kb, write_outputs
    from .topo.pipeline import segment
    from .topo.synth import generate_floor_plan, save_floor_plan

    _section("2. Topological mapping: the demo map into rooms")
    plan = generate_floor_plan(3, clutter=0.1)
    files = save_floor_plan(plan, workdir, "demo_house")
    grid = load_map(files["furnitures_yaml"])
    objects = [(o.cls, o.cell) for o in plan.objects]
    seg = segment(grid)                          # rooms from geometry alone
    seg.rooms = name_rooms(seg.rooms, objects)   # named from the objects seen in them
    out = write_outputs(seg, workdir / "map")
    print(f"{files['furnitures_yaml'].name}: {grid.shape[1]}x{grid.shape[0]} cells, "
          f"{len(seg.critical)} critical points, {seg.regions.count} regions, "
          f"{seg.rooms.count} rooms in {seg.total_seconds:.2f} s "
          f"(the plan has {len(plan.names)}); rooms named from the objects seen in them")
    named = sorted({n for n in seg.rooms.names.values() if not n.startswith("room_")})
    unnamed = sum(n.startswith("room_") for n in seg.rooms.names.values())
    print("rooms named from their objects: " + ", ".join(named) + f"; {unnamed} without objects")
    print(f"outputs: {', '.join(p.name for p in out.values())} in {workdir / 'map'}")

    memory_dir = workdir / "memory"
    with Memory(memory_dir) as memory:
        load_into_kb(seg)

        def room_named(name: str) -> int:
            return next(r for r, n in seg.rooms.names.items() if n == name)

        corridor = int(np.bincount(plan.rooms[plan.rooms == next(
            i for i, n in plan.names.items() if n == "corridor")]).argmax())
        arrival_cell = _room_cell(plan.rooms, corridor)
        cells = {"kitchen": _room_cell(seg.rooms.labels, room_named("kitchen")),
                 "lounge": _room_cell(seg.rooms.labels, room_named("living_room")),
                 "arrival": arrival_cell}
        places = {}
        for role, (r, c) in cells.items():
            x, y = grid.cell_to_world(r, c)
            answer = query_once("topo:topo_region_at(X, Y, _R), topo:topo_region(_R, N)", X=x, Y=y)
            assert answer is not None
            places[role] = str(answer["N"])
        print("the robot's places grounded to rooms: " +
              ", ".join(f"{role} at ({grid.cell_to_world(*cells[role])[0]:.1f} m, "
                        f"{grid.cell_to_world(*cells[role])[1]:.1f} m) -> {places[role]}"
                        for role in cells))

        _section("3. A household scenario of our own, replayed")
        scenario = workdir / "demo_household.pl"
        write_household_scenario(scenario, places)
        records = list(memory.replay(scenario))
        for r in records:
            mark = "ok" if r["recalled"] == r["label"] else "--"
            print(f"  {r['time']}  {r['critical']:11s} recalled {r['recalled'] or 'none':28s} "
                  f"label {r['label']:28s} {mark}")
        s = score_records(records)
        print(f"{s.events} events: {s.correct} recalled correctly; after three labelled occurrences "
              f"{s.after_three_correct} of {s.after_three}")

        _section("4. What was learned")
        monday = _policies(memory.rules("jack_visits_monday_morning"))
        for name in ("jack_visits_monday_morning", "jack_visits_monday_morning_end_time"):
            if name in monday:
                print(monday[name])
        print("\nthe policy of glass_breaks:")
        print(_policies(memory.rules("glass_breaks"))["glass_breaks"])
        last_friday = next(r for r in reversed(records) if r["label"] == "jack_visits_friday_evening")
        print(f"\nwhy the event at {last_friday['time']} was recalled as {last_friday['recalled']}:")
        for line in last_friday["explanation"]:
            print("  " + line)

        _section("5. Asking the memory")
        glass = memory.episodes(type="glass_breaks", order="desc", limit=1)
        if glass:
            g = glass[0]
            print(f"the glass last broke at {g.time} in {g.place}; then: "
                  + ", ".join(memory.episode(e).type or "?" for e in memory.sequence(g)[1:]))
        visit = memory.episodes(type="jack_visits_monday_morning", order="desc", limit=1)
        if visit:
            x = memory.expect(visit[0])
            for f in x.follows:
                print(f"after Jack's Monday visits ({x.occurrences} before the last): {f.type} "
                      f"{f.count} times, {f.delay / 60:.0f} min later (median)")
            cue = visit[0].effects
            best = memory.retrieve(cue, weekday="friday", part_of_day="evening", limit=1)
            for m in best:
                print(f"most like Jack arriving on a Friday evening: {m.episode}, "
                      f"{memory.episode(m.episode).type} (score {m.score:.2f}: "
                      + ", ".join(f"{s.item} {s.how}" for s in m.slots) + ")")


def _policies(rules: str) -> dict[str, str]:
    """The blocks of ``rules show`` text, one a policy, by policy name."""
    blocks: dict[str, str] = {}
    name, lines = None, []
    for line in rules.splitlines() + ["%  policy end,"]:
        if line.startswith("%  policy "):
            if name is not None:
                blocks[name] = "\n".join(lines).rstrip()
            name, lines = line.split()[2].rstrip(","), [line]
        elif name is not None:
            lines.append(line)
    return blocks


def main() -> int:
    """Run the demo."""
    demo_frames()
    with tempfile.TemporaryDirectory(prefix="episodic-demo-") as tmp:
        demo_map_and_memory(Path(tmp))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
