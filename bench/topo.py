"""Benchmark of topological mapping; prints one JSON object.

For every map of the benchmark folder (default ../shared/maps/bormann, both
variants): the time of each pipeline stage in-process, the total, and the
time of one ``scipy.ndimage.distance_transform_edt`` of the same grid (a
floor under any GVD method), each the median of ``--repeat`` runs; then the
median and maximum over the maps of total / EDT.  Then the dynamic variant
(bench/topo_dynamic.py): applying 1, 10, 100 and 1000 changed cells against
recomputing from scratch on a 1000 x 1000 map.

    .venv/bin/python bench/topo.py [--maps DIR] [--repeat N] [--no-dynamic]
"""
from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from pathlib import Path

from scipy import ndimage

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from pyengine.topo.grid import load_map  # noqa: E402
from pyengine.topo.pipeline import segment  # noqa: E402

log = logging.getLogger("bench.topo")


def bench_map(path: Path, repeat: int) -> dict:
    grid = load_map(path)
    stages: dict[str, list[float]] = {}
    totals, edts = [], []
    for _ in range(repeat):
        seg = segment(grid, merge="auto")
        for k, v in seg.seconds.items():
            stages.setdefault(k, []).append(v)
        totals.append(seg.total_seconds)
        t = time.perf_counter()
        ndimage.distance_transform_edt(grid.free)
        edts.append(time.perf_counter() - t)
    total, edt = statistics.median(totals), statistics.median(edts)
    return {"map": path.stem, "cells": grid.cells.size,
            "stages": {k: round(statistics.median(v), 4) for k, v in stages.items()},
            "seconds": round(total, 4), "edt_seconds": round(edt, 5),
            "times_edt": round(total / edt, 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=HERE.parent.parent / "shared" / "maps" / "bormann")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-dynamic", action="store_true")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s", stream=sys.stderr)
    paths = sorted(p for p in args.maps.glob("*.png") if not p.name.endswith("_gt_segmentation.png"))
    if not paths:
        print(f"bench/topo.py: {args.maps}: no maps", file=sys.stderr)
        return 2
    maps = []
    for k, p in enumerate(paths, 1):
        maps.append(bench_map(p, args.repeat))
        log.info("[%d/%d] %s %.2f s (%.1f x EDT)", k, len(paths), p.stem, maps[-1]["seconds"],
                 maps[-1]["times_edt"])
    ratios = [m["times_edt"] for m in maps]
    out = {"maps": maps,
           "summary": {"maps": len(maps),
                       "median_seconds": round(statistics.median(m["seconds"] for m in maps), 3),
                       "max_seconds": round(max(m["seconds"] for m in maps), 3),
                       "median_times_edt": round(statistics.median(ratios), 1),
                       "max_times_edt": round(max(ratios), 1)}}
    if not args.no_dynamic:
        import topo_dynamic

        log.info("dynamic variant ...")
        out["dynamic"] = topo_dynamic.run()
    json.dump(out, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
