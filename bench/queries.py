"""Asking a grown memory: every kind of episode question at 10,000 and 100,000 episodes, beside Soar; one JSON object.

For each size a memory of ``pyengine.gen.household_life`` (types that grow
with the memory, many objects of one class, clutter in every snapshot) is
built through the user path (``Memory.observe`` and ``Memory.label``, as
``bench/lifetime.py`` does), reopened to read only in a new process, and
asked through the
user path, ``Memory.episodes``, ``Memory.retrieve``, ``Memory.next``,
``Memory.expect``, end to end (Python to Prolog and back), each kind with
its own random arguments drawn from the memory's episodes (seeded; the
first question after opening, which makes the indexes, is timed apart):

- ``type``: the 10 latest episodes of a type; ``type_all``: all of them;
- ``time_range``: every episode of one day;
- ``weekday_part``: the 10 latest of a weekday and part of the day;
- ``where``: the 10 latest in a room; ``about``: the 10 latest about an
  object or person; ``critical``: the 10 latest of a critical class;
- ``combined``: a type, a person and a weekday together;
- ``sequence``: an episode's sequence; ``next``, ``previous``;
- ``retrieve_whole``: retrieval with a stored episode's whole event as
  the cue (its effects, time and place: the cue Soar is given);
  ``retrieve_partial``: half its effects and its weekday;
- ``expect``: what follows an episode's type.

Soar's episodic memory (soar-sml, ``pyengine.soar``, the set-up of
``bench/lifetime.py``) stores the same events as working-memory graphs and
is queried with the same stored episodes' whole events.  Retrieval quality
is reported too: how often a whole-event cue retrieves its own episode
first (ours) and the label of an episode of the same type (both).

Progress goes to stderr; the JSON object to stdout.

    .venv/bin/python bench/queries.py [--sizes 10000,100000] [--samples 200]
        [--soar-samples 100] [--seed 1] [--no-soar] [--ask DIR]
"""
from __future__ import annotations

import argparse
import json
import logging
import random
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
import lifetime  # noqa: E402  (bench/lifetime.py: the build and Soar's description)

from pyengine.memory import Memory  # noqa: E402
from pyengine.soar import SETUP, SoarMemory  # noqa: E402

log = logging.getLogger("bench.queries")


def timed(fn: Callable[[], Any]) -> tuple[float, Any]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def kinds(memory: Memory, rng: random.Random, episodes: list[Any],
          n: int) -> dict[str, list[Callable[[], Any]]]:
    """``n`` calls of each query kind, their arguments drawn from ``episodes``."""
    picks = [rng.choice(episodes) for _ in range(n)]
    out: dict[str, list[Callable[[], Any]]] = {}

    def add(name: str, make: Callable[[Any], Callable[[], Any]]) -> None:
        out[name] = [make(e) for e in picks]

    add("type", lambda e: lambda: memory.episodes(type=e.type, order="desc", limit=10))
    add("type_all", lambda e: lambda: memory.episodes(type=e.type))
    add("time_range", lambda e: lambda: memory.episodes(since=e.time[:10],
                                                         until=_next_day(e.time[:10])))
    add("weekday_part", lambda e: lambda: memory.episodes(weekday=e.weekday,
                                                           part_of_day=e.part_of_day,
                                                           order="desc", limit=10))
    add("where", lambda e: lambda: memory.episodes(where=e.place, order="desc", limit=10))
    add("about", lambda e: lambda o=rng.choice(e.objects): memory.episodes(
        about=o, order="desc", limit=10))
    add("critical", lambda e: lambda: memory.episodes(critical=e.critical, order="desc",
                                                       limit=10))
    add("combined", lambda e: lambda o=rng.choice(e.objects): memory.episodes(
        type=e.type, about=o, weekday=e.weekday, order="desc", limit=10))
    add("sequence", lambda e: lambda: memory.sequence(e.id))
    add("next", lambda e: lambda: memory.next(e.id))
    add("previous", lambda e: lambda: memory.previous(e.id))
    add("retrieve_whole", lambda e: lambda: memory.retrieve(e.effects, time=e.time,
                                                             where=e.place, limit=3))
    add("retrieve_partial", lambda e: lambda: memory.retrieve(
        e.effects[:max(1, len(e.effects) // 2)], weekday=e.weekday, limit=3))
    add("expect", lambda e: lambda: memory.expect(e.id))
    return out


def _next_day(date: str) -> str:
    import datetime as dt
    return (dt.date.fromisoformat(date) + dt.timedelta(days=1)).isoformat()


def ours(mem_dir: Path, seed: int, samples: int) -> tuple[dict[str, Any], list[Any]]:
    """Every query kind on the stored memory; the sampled episodes (for Soar)."""
    out: dict[str, Any] = {}
    t0 = time.perf_counter()
    memory = Memory(mem_dir, read_only=True)
    out["reopen_s"] = round(time.perf_counter() - t0, 2)
    try:
        # the first question makes the events' indexes (not stored)
        t, _ = timed(lambda: memory.episodes(order="desc", limit=1))
        out["first_query_s"] = round(t, 2)
        t, episodes = timed(memory.episodes)
        out["episodes"] = len(episodes)
        out["list_all_s"] = round(t, 2)
        rng = random.Random(seed)
        calls = kinds(memory, rng, episodes, samples)
        for fn in calls["type"][:5]:                  # warm the indexes Prolog makes on demand
            fn()
        times: dict[str, Any] = {}
        sizes: dict[str, Any] = {}
        for name, fns in calls.items():
            ts, ns = [], []
            for fn in fns:
                t, got = timed(fn)
                ts.append(t)
                ns.append(len(got) if isinstance(got, list) else 1)
            times[name] = lifetime.summary(ts)
            sizes[name] = {"median": statistics.median(ns), "max": max(ns)}
            log.info("%s: median %.2f ms", name, times[name]["median"])
        out["ms"] = times
        out["answers"] = sizes
        # retrieval quality: does a whole-event cue find its own episode first?
        sample = [rng.choice(episodes) for _ in range(samples)]
        own = same_type = 0
        for e in sample:
            got = memory.retrieve(e.effects, time=e.time, where=e.place, limit=1)
            own += bool(got) and got[0].episode == e.id
            same_type += bool(got) and memory.episode(got[0].episode).type == e.type
        out["whole_cue_own_episode_first"] = round(own / len(sample), 3)
        out["whole_cue_same_type_first"] = round(same_type / len(sample), 3)
    finally:
        memory.close()
    return out, episodes


def soar(records: Sequence[lifetime.EventRecord], sample: Sequence[int]) -> dict[str, Any]:
    """Soar stores every event and is queried with the sampled ones."""
    memory: SoarMemory[lifetime.EventRecord] = SoarMemory(lifetime.describe_event)
    try:
        start = time.perf_counter()
        for n, e in enumerate(records, 1):
            memory.store(e, e.label)
            if n % 10000 == 0:
                log.info("soar: %d episodes stored in %.0f s", n, time.perf_counter() - start)
        stored = time.perf_counter() - start
        qs, hits = [], 0
        for i in sample:
            label, q = memory.query(records[i])
            qs.append(q)
            hits += label == records[i].label
        return {"version": memory.version, "settings": list(SETUP), "episodes": memory.episodes(),
                "store_s": round(stored, 1), "retrieve_whole_ms": lifetime.summary(qs),
                "whole_cue_same_type_first": round(hits / len(sample), 3)}
    finally:
        memory.close()


def bench_size(size: int, seed: int, samples: int, soar_samples: int,
               use_soar: bool) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="bench-queries-") as tmp:
        mem_dir, bg = Path(tmp) / "memory", Path(tmp) / "background.pl"
        log.info("size %d: building through Memory.observe and Memory.label", size)
        b = lifetime.build(size, seed, mem_dir, bg, timeout=10 ** 9, sync="none")
        row: dict[str, Any] = {"events": size, "built": b.built, "build_s": round(b.seconds, 1)}
        # asked in a process of its own, as a user opens a stored memory
        # (the building process holds the erased clauses of the build)
        log.info("size %d: asking in a new process", size)
        proc = subprocess.run([sys.executable, __file__, "--ask", str(mem_dir), "--seed", str(seed),
                               "--samples", str(samples)], capture_output=True, text=True,
                              check=True)
        sys.stderr.write(proc.stderr)
        row["ours"] = json.loads(proc.stdout)
    if use_soar:
        rng = random.Random(seed + 1)
        sample = [rng.randrange(len(b.records)) for _ in range(soar_samples)]
        log.info("size %d: Soar", size)
        row["soar"] = soar(b.records, sample)
        o, s = row["ours"]["ms"]["retrieve_whole"]["median"], row["soar"]["retrieve_whole_ms"]["median"]
        row["retrieve_whole_soar_over_ours"] = round(s / o, 1) if o else None
    return row


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10000,100000")
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--soar-samples", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-soar", action="store_true")
    ap.add_argument("--ask", type=Path, metavar="DIR",
                    help="only ask the stored memory DIR, JSON of it on stdout")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s", stream=sys.stderr)
    if args.ask is not None:
        print(json.dumps(ours(args.ask, args.seed, args.samples)[0]))
        return 0
    status = lifetime.soar_status()
    use_soar = not args.no_soar and "error" not in status
    rows = [bench_size(int(n), args.seed, args.samples, args.soar_samples, use_soar)
            for n in args.sizes.split(",")]
    print(json.dumps({"bench": "queries", "generator": "pyengine.gen.household_life",
                      "seed": args.seed, "path": "Memory.episodes / retrieve / next / expect, "
                      "end to end, memory reopened read only", "soar": status, "sizes": rows},
                     indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
