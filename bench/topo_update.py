"""Bench: rooms that follow a changing map, against segmenting again.

For each map, a :class:`pyengine.topo.update.LiveSegmentation` is built, then
doors are closed and opened one at a time (``apply``, the call a robot
makes): on the synthetic plans (1000 x 1000 cells, furnished) the plan's own
doors; on the twelve benchmark maps and the two ROS maps the narrowest
doorway lines of the segmentation, drawn as obstacles.  Every update is
compared stage by stage with ``segment()`` of the changed map
(:func:`~pyengine.topo.update.segmentations_equal`), and timed against it.
Then changes of growing size (scattered obstacles, 10 to 100,000 cells)
show where an update segments from scratch instead, and what the update
after it (a door closed) costs.  Prints one JSON object.

    .venv/bin/python bench/topo_update.py [--doors 6] [--quick]
"""
from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from skimage.draw import line

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from pyengine.topo.grid import FREE, OCCUPIED, OccupancyGrid, load_map  # noqa: E402
from pyengine.topo.pipeline import segment  # noqa: E402
from pyengine.topo.synth import generate_floor_plan  # noqa: E402
from pyengine.topo.update import LiveSegmentation, segmentations_equal  # noqa: E402

log = logging.getLogger("bench.topo_update")
MAPS = HERE.parents[1] / "shared" / "maps"


def _timed_segment(grid: OccupancyGrid) -> tuple[float, object]:
    t = time.perf_counter()
    seg = segment(grid)
    return time.perf_counter() - t, seg


def _door_lines(live: LiveSegmentation, k: int) -> list[np.ndarray]:
    """The k narrowest doorway lines of the segmentation, as cells."""
    doors = sorted(live.segmentation.regions.doors, key=lambda d: d.point.clearance)[:k]
    out = []
    for d in doors:
        (r1, c1), (r2, c2) = d.point.ends
        rr, cc = line(r1, c1, r2, c2)
        out.append(np.stack([rr, cc], axis=1))
    return out


def run_map(name: str, grid: OccupancyGrid, doors: list[np.ndarray] | None, k: int) -> dict:
    """Close and open k doors of one map; the times and whether each equals
    segmenting again."""
    t = time.perf_counter()
    live = LiveSegmentation(grid)
    build = time.perf_counter() - t
    if doors is None:
        doors = _door_lines(live, k)
    updates, full, equal = [], [], True
    for cells in doors[:k]:
        for action in ("close", "open"):
            report = (live.apply(set_cells=cells) if action == "close"
                      else live.apply(clear_cells=cells))
            seconds, ref = _timed_segment(live.grid)
            same = segmentations_equal(live.segmentation, ref)
            equal &= same
            if not same:
                log.error("%s: %s a door: not equal to segmenting again", name, action)
            updates.append(report.seconds)
            full.append(seconds)
    med_u, med_f = statistics.median(updates), statistics.median(full)
    log.info("%s: update %.4f s, segment %.3f s (%.1fx)", name, med_u, med_f, med_f / med_u)
    return {"map": name, "cells": int(grid.cells.size), "doors": len(doors[:k]),
            "build_seconds": round(build, 3), "update_seconds_median": round(med_u, 4),
            "update_seconds_max": round(max(updates), 4),
            "segment_seconds_median": round(med_f, 3), "speedup": round(med_f / med_u, 1),
            "equal": bool(equal)}


def run_sizes(grid: OccupancyGrid, door: np.ndarray, sizes: list[int], seed: int = 0,
              repeats: int = 5) -> list[dict]:
    """Scattered obstacles of growing number on one map, then a door closed:
    each update against segmenting (the door after a change that segmented
    from scratch makes the rest of the update state first).  Each time is
    the least of ``repeats`` runs (a fresh LiveSegmentation each), as the
    machine's own noise is 10 to 20% of a run; the update and segmenting
    the changed map take turns at going first, as whichever runs second
    after a build gains or loses a few per cent by it (memory the build
    freed, caches)."""
    rng = np.random.default_rng(seed)
    out = []
    for n in sizes:
        free = np.argwhere(grid.cells == FREE)
        cells = free[rng.choice(len(free), min(n, len(free) // 2), replace=False)]
        changed = grid.cells.copy()
        changed[cells[:, 0], cells[:, 1]] = OCCUPIED
        changed_grid = replace(grid, cells=changed)
        times: dict[str, list[float]] = {"update": [], "segment": [], "door": [], "door_segment": [],
                                         "update_outside": [], "segment_outside": []}
        equal = True
        for k in range(repeats):
            live = LiveSegmentation(grid)
            if k % 2:
                seconds, ref = _timed_segment(changed_grid)
            t = time.perf_counter()
            report = live.apply(set_cells=cells)
            update_seconds = time.perf_counter() - t
            if not k % 2:
                seconds, ref = _timed_segment(changed_grid)
            equal &= segmentations_equal(live.segmentation, ref)
            # the time of each call outside the five stages (the update's
            # check of the change and release of the old state)
            times["update_outside"].append(update_seconds - sum(report.stages.values()))
            times["segment_outside"].append(seconds - sum(ref.seconds.values()))
            after = live.apply(set_cells=door)
            after_seconds, ref = _timed_segment(live.grid)
            equal &= segmentations_equal(live.segmentation, ref)
            for key, value in (("update", update_seconds), ("segment", seconds),
                               ("door", after.seconds), ("door_segment", after_seconds)):
                times[key].append(value)
            del live, ref
        best = {k: min(v) for k, v in times.items()}
        out.append({"changed_cells": int(len(cells)), "update_seconds": round(best["update"], 4),
                    "segment_seconds": round(best["segment"], 3),
                    "ratio": round(best["update"] / best["segment"], 3),
                    "update_outside_stages_seconds": round(best["update_outside"], 4),
                    "segment_outside_stages_seconds": round(best["segment_outside"], 4),
                    "from_scratch": report.full,
                    "then_door_seconds": round(best["door"], 4),
                    "then_door_ratio": round(best["door"] / best["door_segment"], 3),
                    "then_door_from_scratch": after.full, "equal": bool(equal)})
        log.info("%d scattered cells: update %.3f s, segment %.3f s%s; then a door %.3f s "
                 "(segment %.3f s)", len(cells), best["update"], best["segment"],
                 " (from scratch)" if report.full else "", best["door"], best["door_segment"])
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--doors", type=int, default=6, help="doors closed and opened a map")
    ap.add_argument("--quick", action="store_true", help="one synthetic plan and two maps")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    maps = []
    for seed in ((0,) if args.quick else (0, 1, 2)):
        plan = generate_floor_plan(seed, rows=1000, cols=1000, clutter=0.3)
        maps.append(run_map(f"synthetic seed {seed} (1000 x 1000)", plan.grid,
                            [d.cells for d in plan.doors], args.doors))
    bench_maps = sorted((MAPS / "bormann").glob("*_furnitures.png"))
    ros = sorted((MAPS / "ros").glob("*.yaml"))
    for path in (bench_maps[:1] + ros[:1]) if args.quick else bench_maps + ros:
        maps.append(run_map(path.name, load_map(path), None, args.doors))
    plan = generate_floor_plan(0, rows=1000, cols=1000, clutter=0.3)
    sizes = run_sizes(plan.grid, plan.doors[0].cells, [10, 100, 1000, 10_000, 100_000])
    one_door = [m for m in maps if m["map"].startswith("synthetic")]
    result = {
        "bench": "topo_update",
        "maps": maps,
        "scattered_changes": sizes,
        "synthetic_1000_speedup_median": statistics.median(m["speedup"] for m in one_door),
        "speedup_median": statistics.median(m["speedup"] for m in maps),
        "speedup_min": min(m["speedup"] for m in maps),
        "all_equal": all(m["equal"] for m in maps) and all(s["equal"] for s in sizes),
        "never_slower": all(s["ratio"] <= 1.0 and s["then_door_ratio"] <= 1.0 for s in sizes),
    }
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
