"""A memory's lifetime: build, recall, training, disk and reopening, beside Soar; one JSON object.

For each size (number of labelled events of ``pyengine.gen.household_life``)
a memory is built in a temporary directory through the user path::

    m = Memory(dir); m.load_background(bg)
    ev = m.observe(time, region, atoms); if label: m.label(ev, type)

and measured: the build time (the whole loop, and the part of it in the
memory's own calls: opening it, loading the background, observe, label and
closing it, without the generator and the events' description for Soar); ``Memory.observe`` end to end (with recall)
for snapshots that made an event; the recall alone (Prolog CPU time of
``episodic:memory_recall/2`` on a sample of stored events); candidates per
query; label (training) time by how many occurrences the type had before;
the number of types; bytes per event on disk; reopening (``Memory(dir)``
and a trivial query).  Then Soar's episodic memory (soar-sml, driven by
``pyengine.soar``) gets the same events as working-memory graphs and is
queried with each event (before it is stored, as our recall is before the
label) and with the same sample of stored events at the end.

Progress goes to stderr; the JSON object to stdout.

    .venv/bin/python bench/lifetime.py [--sizes 1000,10000,100000] [--quick]
        [--seed 1] [--timeout-build 900] [--timeout-soar 900] [--sample 200]
        [--sync fsync] [--no-soar]
"""
from __future__ import annotations

import argparse
import datetime as dt
import json
import logging
import random
import statistics
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyengine import gen
from pyengine.bridge import query_once
from pyengine.frames import Compound
from pyengine.memory import Memory
from pyengine.soar import SETUP, SoarMemory

log = logging.getLogger("bench.lifetime")

# Prolog CPU time of one recall of a stored event; the event id is a binding.
_Q_RECALL_CPU = ("pyterm:py_decode(E0, _E), statistics(cputime, _T0), "
                 "episodic:memory_recall(_E, _R), statistics(cputime, _T1), T is _T1 - _T0")
_Q_TRIVIAL = "X = 1"

_PARTS = ((5, 12, "morning"), (12, 17, "afternoon"), (17, 21, "evening"))
_WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
_BUCKETS = (("0 (new type)", 0, 0), ("1-9", 1, 9), ("10-99", 10, 99), ("100-999", 100, 999),
            ("1000+", 1000, 10 ** 12))


# ---------------------------------------------------------------------------
# statistics
# ---------------------------------------------------------------------------

def percentile(xs: Sequence[float], q: float) -> float:
    """The ``q`` quantile of ``xs`` (nearest rank)."""
    s = sorted(xs)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def summary(xs: Sequence[float], scale: float = 1000.0, digits: int = 3) -> dict[str, Any]:
    """Median, 95th percentile and count of ``xs`` (seconds, shown in ms by default)."""
    if not xs:
        return {"median": None, "p95": None, "n": 0}
    return {"median": round(scale * statistics.median(xs), digits),
            "p95": round(scale * percentile(xs, 0.95), digits), "n": len(xs)}


def ratio(ours: float | None, theirs: float | None) -> float | None:
    """ours / theirs, or None when either is missing or theirs is 0."""
    if ours is None or theirs is None or theirs == 0:
        return None
    return round(ours / theirs, 3)


def bucket(prior: int) -> str:
    """The label-time bucket of a type that had ``prior`` occurrences."""
    return next(name for name, lo, hi in _BUCKETS if lo <= prior <= hi)


def dir_bytes(path: Path) -> int:
    """Total size of the files under ``path``."""
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


# ---------------------------------------------------------------------------
# events as the engine makes them (for Soar)
# ---------------------------------------------------------------------------

@dataclass
class EventRecord:
    """One event as a graph for Soar: the action, times, places and label."""

    effects: list[tuple[str, bool, list[tuple[str, str]]]]
    preconditions: list[tuple[str, bool, list[tuple[str, str]]]]
    start: dict[str, str | int]
    end: dict[str, str | int]
    start_place: str
    end_place: str
    label: str = ""


def time_fields(iso: str) -> dict[str, str | int]:
    """The time fields a recall policy can use: weekday, part of day, hour."""
    t = dt.datetime.fromisoformat(iso)
    part = next((name for lo, hi, name in _PARTS if lo <= t.hour < hi), "night")
    return {"weekday": _WEEKDAYS[t.weekday()], "part-of-day": part, "hour": t.hour}


def predicates(world: gen.World, literals: Sequence[Compound]) -> list[tuple[str, bool, list[tuple[str, str]]]]:
    """Literals as (name, negated, [(object, class), ...])."""
    out = []
    for lit in literals:
        neg = lit.name == "not"
        atom = lit.args[0] if neg else lit
        out.append((atom.name, neg, [(str(a), world.class_of(str(a))) for a in atom.args]))
    return out


class EventTracker:
    """Follows the world as the engine does and describes each event it makes:
    the critical action, the end time and place of its snapshot, and the
    start time and place of the first non-critical action since the last
    event (the engine's intermediate actions)."""

    def __init__(self, background: Sequence[str]) -> None:
        self.world = gen.World(gen.parse_term(c[:-1]) for c in background)
        self.pending: tuple[str, str] | None = None

    def snapshot(self, iso: str, region: str, atoms: Sequence[Compound]) -> EventRecord | None:
        change = self.world.apply(atoms)
        if not change.effects and not change.preconditions:
            return None
        if not change.critical:
            if self.pending is None:
                self.pending = (iso, region)
            return None
        s_iso, s_region = self.pending or (iso, region)
        self.pending = None
        return EventRecord(predicates(self.world, change.effects),
                           predicates(self.world, change.preconditions),
                           time_fields(s_iso), time_fields(iso), s_region, region)


# ---------------------------------------------------------------------------
# our memory
# ---------------------------------------------------------------------------

@dataclass
class Build:
    """What one build measured."""

    size: int
    built: bool = False
    events_done: int = 0
    seconds: float = 0.0
    # opening, loading the background and closing (with its compaction)
    open_close: list[float] = field(default_factory=list)
    observe_event: list[float] = field(default_factory=list)
    observe_other: list[float] = field(default_factory=list)
    candidates: list[int] = field(default_factory=list)
    label_times: dict[str, list[float]] = field(default_factory=dict)
    event_ids: list[str] = field(default_factory=list)
    hits: list[bool] = field(default_factory=list)
    hits_after_three: list[bool] = field(default_factory=list)
    labels_without_event: int = 0
    events_without_label: int = 0
    records: list[EventRecord] = field(default_factory=list)


def build(size: int, seed: int, mem_dir: Path, bg_path: Path, timeout: float,
          sync: str) -> Build:
    """Build a memory of ``size`` labelled events; the events are also described
    for Soar (to the end, even when the build stops at the timeout)."""
    steps = gen.household_life(seed, size)
    _, background = next(steps)
    gen.write_background(bg_path, background)
    tracker = EventTracker(background)
    b = Build(size)
    t0 = time.perf_counter()
    memory: Memory | None = Memory(mem_dir, sync=sync)
    memory.load_background(bg_path)
    b.open_close.append(time.perf_counter() - t0)
    seen: Counter[str] = Counter()
    event = None
    record: EventRecord | None = None
    start = time.perf_counter()
    try:
        for step in steps:
            if step[0] == "snapshot":
                _, iso, region, atoms = step
                record = tracker.snapshot(iso, region, atoms)
                if memory is None:
                    continue
                if event is not None:
                    b.events_without_label += 1
                t0 = time.perf_counter()
                event = memory.observe(iso, region, atoms)
                elapsed = time.perf_counter() - t0
                if event is None:
                    b.observe_other.append(elapsed)
                else:
                    b.observe_event.append(elapsed)
                    b.candidates.append(len(event.recall.candidates))
                    b.event_ids.append(event.id)
                continue
            _, iso, label = step
            if record is not None:
                record.label = label
                b.records.append(record)
            prior = seen[label]
            seen[label] += 1
            if memory is None:
                continue
            if event is None:
                b.labels_without_event += 1
                continue
            b.hits.append(event.recall.type == label)
            if prior >= 3:
                b.hits_after_three.append(event.recall.type == label)
            t0 = time.perf_counter()
            memory.label(event, label)
            b.label_times.setdefault(bucket(prior), []).append(time.perf_counter() - t0)
            event = None
            b.events_done += 1
            if b.events_done % 1000 == 0:
                log.info("size %d: %d events in %.0f s", size, b.events_done,
                         time.perf_counter() - start)
            if time.perf_counter() - start > timeout:
                log.warning("size %d: build stopped at the timeout (%.0f s) after %d events",
                            size, timeout, b.events_done)
                t0 = time.perf_counter()
                memory.close()
                b.open_close.append(time.perf_counter() - t0)
                b.seconds = time.perf_counter() - start
                memory = None
        if memory is not None:
            b.built = b.events_done == size
            t0 = time.perf_counter()
            memory.close()
            b.open_close.append(time.perf_counter() - t0)
            b.seconds = time.perf_counter() - start
    except BaseException:
        if memory is not None:
            memory.close()
        raise
    return b


def measure_memory(b: Build, mem_dir: Path, sample: list[int]) -> dict[str, Any]:
    """Recall alone on the sample, types, disk and reopening of a built memory."""
    out: dict[str, Any] = {}
    disk = dir_bytes(mem_dir)
    out["disk_bytes"] = disk
    out["bytes_per_event"] = round(disk / b.events_done) if b.events_done else None
    t0 = time.perf_counter()
    memory = Memory(mem_dir)
    t1 = time.perf_counter()
    query_once(_Q_TRIVIAL)
    t2 = time.perf_counter()
    out["reopen_s"] = {"constructor": round(t1 - t0, 3), "trivial_query": round(t2 - t1, 6),
                       "total": round(t2 - t0, 3)}
    try:
        out["types"] = len(memory.types())
        cpu = []
        for i in sample:
            a = query_once(_Q_RECALL_CPU, E0=b.event_ids[i])
            assert a is not None
            cpu.append(float(a["T"]))
        out["recall_cpu_ms"] = summary(cpu)
    finally:
        memory.close()
    return out


# ---------------------------------------------------------------------------
# Soar (the set-up, rules and driving: pyengine.soar)
# ---------------------------------------------------------------------------

def describe_event(root: Any, e: EventRecord) -> None:
    """The event as Soar WMEs under ``root`` (the callback of
    :class:`pyengine.soar.SoarMemory`; the label is the memory's): an
    ``^effect`` and a ``^precondition`` per literal with its name, negation
    and arguments (object and class), the start and end times' fields, and
    the start and end places."""
    for attr, preds in (("effect", e.effects), ("precondition", e.preconditions)):
        for name, neg, args in preds:
            p = root.CreateIdWME(attr)
            p.CreateStringWME("name", name)
            p.CreateStringWME("negated", "true" if neg else "false")
            for i, (obj, cls) in enumerate(args, 1):
                a = p.CreateIdWME(f"arg{i}")
                a.CreateStringWME("object", obj)
                a.CreateStringWME("class", cls)
    for attr, fields in (("start-time", e.start), ("end-time", e.end)):
        t = root.CreateIdWME(attr)
        for k, v in fields.items():
            if isinstance(v, int):
                t.CreateIntWME(k, v)
            else:
                t.CreateStringWME(k, v)
    root.CreateStringWME("start-place", e.start_place)
    root.CreateStringWME("end-place", e.end_place)


def run_soar(records: Sequence[EventRecord], sample: Sequence[int], timeout: float,
             queries: int) -> dict[str, Any]:
    """Soar on the events: store every one, querying (before storing it, as
    our recall comes before the label) every k-th, so that about
    ``queries`` online queries are made; then query the sample."""
    soar: SoarMemory[EventRecord] = SoarMemory(describe_event)
    every = max(1, len(records) // max(1, queries))
    try:
        store, query, hits, hits3 = [], [], [], []
        seen: Counter[str] = Counter()
        start = time.perf_counter()
        done = 0
        for n, e in enumerate(records):
            if n % every == 0:
                label, q = soar.query(e)
                query.append(q)
                hits.append(label == e.label)
                if seen[e.label] >= 3:
                    hits3.append(label == e.label)
            seen[e.label] += 1
            store.append(soar.store(e, e.label))
            done += 1
            if done % 1000 == 0:
                log.info("soar: %d events in %.0f s", done, time.perf_counter() - start)
            if time.perf_counter() - start > timeout:
                log.warning("soar: stopped at the timeout after %d events", done)
                break
        end_q, end_internal = [], []
        for i in sample:
            if i < done:
                before = soar.query_seconds()
                end_q.append(soar.query(records[i])[1])
                end_internal.append(soar.query_seconds() - before)
        return {"version": soar.version, "settings": list(SETUP), "events_done": done,
                "complete": done == len(records), "online_query_every": every,
                "seconds": round(time.perf_counter() - start, 2),
                "episodes": soar.episodes(),
                "store_ms": summary(store), "query_ms_online": summary(query),
                "query_ms_stored_sample": summary(end_q),
                "query_ms_stored_sample_soar_timer": summary(end_internal, digits=1),
                "accuracy": round(sum(hits) / len(hits), 4) if hits else None,
                "accuracy_after_three": round(sum(hits3) / len(hits3), 4) if hits3 else None}
    finally:
        soar.close()


# ---------------------------------------------------------------------------
# one size
# ---------------------------------------------------------------------------

def bench_size(size: int, seed: int, timeout_build: float, timeout_soar: float,
               sample_n: int, sync: str, soar: bool, soar_queries: int = 2000) -> dict[str, Any]:
    """Every figure for one size."""
    with tempfile.TemporaryDirectory(prefix="lifetime-") as tmp:
        mem_dir = Path(tmp) / "memory"
        b = build(size, seed, mem_dir, Path(tmp) / "background.pl", timeout_build, sync)
        log.info("size %d: %s after %d events in %.1f s", size,
                 "built" if b.built else "not built", b.events_done, b.seconds)
        rng = random.Random(seed)
        sample = sorted(rng.sample(range(len(b.event_ids)), min(sample_n, len(b.event_ids))))
        row: dict[str, Any] = {
            "events": size, "built": b.built, "events_done": b.events_done,
            "build_s": round(b.seconds, 2),
            "build_ms_per_event": round(1000 * b.seconds / b.events_done, 3) if b.events_done else None,
            # the part of the build spent in the memory's calls: opening it,
            # loading the background, Memory.observe, Memory.label, closing it
            # (the rest is the generator and the description of the events
            # for Soar)
            "build_in_memory_s": round(sum(b.open_close) + sum(b.observe_event)
                                       + sum(b.observe_other)
                                       + sum(sum(ts) for ts in b.label_times.values()), 2),
            "observe_with_recall_ms": summary(b.observe_event),
            "observe_no_event_ms": summary(b.observe_other),
            "candidates": ({"median": statistics.median(b.candidates),
                            "p95": percentile(b.candidates, 0.95), "max": max(b.candidates)}
                           if b.candidates else None),
            "label_ms_by_prior_occurrences": {
                name: summary(b.label_times.get(name, [])) for name, _, _ in _BUCKETS},
            "accuracy": round(sum(b.hits) / len(b.hits), 4) if b.hits else None,
            "accuracy_after_three": (round(sum(b.hits_after_three) / len(b.hits_after_three), 4)
                                     if b.hits_after_three else None),
            "labels_without_event": b.labels_without_event,
            "events_without_label": b.events_without_label,
            "generated_types": len({r.label for r in b.records}),
        }
        if b.events_done:
            row.update(measure_memory(b, mem_dir, sample))
    if soar:
        try:
            s = run_soar(b.records, sample, timeout_soar, soar_queries)
        except Exception as err:                      # reported, not faked
            log.exception("soar failed")
            s = {"error": f"{type(err).__name__}: {err}"}
        row["soar"] = s
        if "error" not in s:
            ours = row
            row["ratio_ours_to_soar"] = {
                "observe_with_recall_vs_query_online_median": ratio(
                    ours["observe_with_recall_ms"]["median"], s["query_ms_online"]["median"]),
                "observe_with_recall_vs_query_online_p95": ratio(
                    ours["observe_with_recall_ms"]["p95"], s["query_ms_online"]["p95"]),
                "recall_cpu_vs_query_stored_sample_median": ratio(
                    ours.get("recall_cpu_ms", {}).get("median"), s["query_ms_stored_sample"]["median"]),
                "recall_cpu_vs_query_stored_sample_p95": ratio(
                    ours.get("recall_cpu_ms", {}).get("p95"), s["query_ms_stored_sample"]["p95"]),
                "recall_cpu_vs_soar_timer_stored_sample_median": ratio(
                    ours.get("recall_cpu_ms", {}).get("median"),
                    s["query_ms_stored_sample_soar_timer"]["median"]),
                "build_per_event_vs_store_plus_query_median": ratio(
                    ours["build_ms_per_event"],
                    (s["store_ms"]["median"] or 0) + (s["query_ms_online"]["median"] or 0)),
                "accuracy": ratio(ours["accuracy"], s["accuracy"]),
                "accuracy_after_three": ratio(ours["accuracy_after_three"], s["accuracy_after_three"]),
            }
    return row


def soar_status() -> dict[str, Any]:
    """Whether soar-sml imports, and its version."""
    try:
        import importlib.metadata
        import soar_sml  # noqa: F401
        return {"package": "soar-sml", "version": importlib.metadata.version("soar-sml")}
    except Exception as err:
        return {"package": "soar-sml", "error": f"{type(err).__name__}: {err}",
                "install": ".venv/bin/pip install soar-sml==9.6.5"}


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--sizes", default="1000,10000,100000",
                    help="labelled events per memory, comma-separated")
    ap.add_argument("--quick", action="store_true", help="one small size (300 events, 50 samples)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sample", type=int, default=200, help="stored events whose recall is timed")
    ap.add_argument("--timeout-build", type=float, default=900.0, metavar="SECONDS")
    ap.add_argument("--timeout-soar", type=float, default=900.0, metavar="SECONDS")
    ap.add_argument("--sync", default="fsync", choices=["fsync", "flush", "none"],
                    help="how the memory writes each change (the user path's default: fsync)")
    ap.add_argument("--no-soar", action="store_true")
    ap.add_argument("--soar-queries", type=int, default=2000, metavar="N",
                    help="online Soar queries per size (every k-th event; Soar stores all)")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s", stream=sys.stderr)
    sizes = [300] if args.quick else [int(x) for x in args.sizes.split(",") if x]
    sample = 50 if args.quick else args.sample
    status = soar_status()
    use_soar = not args.no_soar and "error" not in status
    rows = []
    for n in sizes:
        rows.append(bench_size(n, args.seed, args.timeout_build, args.timeout_soar, sample,
                               args.sync, use_soar, args.soar_queries))
        log.info("%s", json.dumps(rows[-1]))
    json.dump({"bench": "lifetime", "generator": "pyengine.gen.household_life",
               "seed": args.seed, "sync": args.sync, "soar": status, "sizes": rows},
              sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
