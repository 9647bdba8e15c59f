"""Benchmark of topological mapping; prints one JSON object.

For every map of the benchmark folder (default ../shared/maps/bormann, both
variants): the time of each pipeline stage in-process, the total, and the
time of one ``scipy.ndimage.distance_transform_edt`` of the same grid (a
floor under any GVD method), each the median of ``--repeat`` runs; then the
median and maximum over the maps of total / EDT.  Then the dynamic variant
(bench/topo_dynamic.py): applying 1, 10, 100 and 1000 changed cells against
recomputing from scratch on a 1000 x 1000 map.  With ``--growth PNG``,
also how the time grows with the map, from 0.1 to 26 million cells: every
furnished benchmark map resampled to 0.1, 0.025 and 0.0125 m a cell
(``pyengine.topo.grid.resample``) and synthetic furnished plans of 0.1 to
25 M cells, each segmented once, its time against its free cells and
against one EDT, plotted into PNG.

    .venv/bin/python bench/topo.py [--maps DIR] [--repeat N] [--no-dynamic]
                                   [--growth PNG]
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

from pyengine.topo.grid import OccupancyGrid, load_map, resample  # noqa: E402
from pyengine.topo.pipeline import segment  # noqa: E402
from pyengine.topo.synth import generate_floor_plan  # noqa: E402

log = logging.getLogger("bench.topo")


def bench_map(path: Path, repeat: int) -> dict:
    return bench_grid(path.stem, load_map(path), repeat)


def bench_grid(name: str, grid: OccupancyGrid, repeat: int) -> dict:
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
    return {"map": name, "cells": int(grid.cells.size), "free_cells": int(grid.free.sum()),
            "stages": {k: round(statistics.median(v), 4) for k, v in stages.items()},
            "seconds": round(total, 4), "edt_seconds": round(edt, 5),
            "times_edt": round(total / edt, 1)}


def growth(maps: Path, picture: Path) -> list[dict]:
    """Time against the map's size: resampled benchmark maps and synthetic plans."""
    rows = []
    for path in sorted(maps.glob("*_furnitures.png")):
        grid = load_map(path)
        for res in (0.1, 0.025, 0.0125):
            rows.append(bench_grid(f"{path.stem} at {res} m", resample(grid, res), 1))
            rows[-1]["kind"] = "benchmark, resampled"
            log.info("growth: %s, %d cells: %.2f s (%.1f x EDT)", rows[-1]["map"],
                     rows[-1]["cells"], rows[-1]["seconds"], rows[-1]["times_edt"])
    for side in (316, 1000, 2000, 3162, 5000):
        plan = generate_floor_plan(side, rows=side, cols=side, clutter=0.1)
        rows.append(bench_grid(f"synthetic {side} x {side}", plan.grid, 1))
        rows[-1]["kind"] = "synthetic plan"
        log.info("growth: %s: %.2f s (%.1f x EDT)", rows[-1]["map"], rows[-1]["seconds"],
                 rows[-1]["times_edt"])
    _plot(rows, picture)
    return rows


def _plot(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for kind, marker in (("benchmark, resampled", "o"), ("synthetic plan", "s")):
        mine = [r for r in rows if r["kind"] == kind]
        free = [r["free_cells"] / 1e6 for r in mine]
        a.scatter(free, [r["seconds"] for r in mine], marker=marker, label=kind, alpha=0.7)
        b.scatter(free, [r["times_edt"] for r in mine], marker=marker, label=kind, alpha=0.7)
    a.set(xscale="log", yscale="log", xlabel="free cells (millions)", ylabel="segment() seconds",
          title="time against the map")
    b.set(xscale="log", xlabel="free cells (millions)", ylabel="time / one EDT",
          title="time against one distance transform")
    b.axhline(15, color="grey", lw=0.8, ls="--")
    b.axhline(25, color="grey", lw=0.8, ls=":")
    for ax in (a, b):
        ax.grid(True, which="both", lw=0.3)
        ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=HERE.parent.parent / "shared" / "maps" / "bormann")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-dynamic", action="store_true")
    ap.add_argument("--growth", type=Path, metavar="PNG",
                    help="also time maps of 0.1 to 26 M cells and plot them here")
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
    if args.growth:
        rows = growth(args.maps, args.growth)
        ratios = [r["times_edt"] for r in rows]
        out["growth"] = {"maps": rows, "median_times_edt": round(statistics.median(ratios), 1),
                         "max_times_edt": round(max(ratios), 1),
                         "largest_cells": max(r["cells"] for r in rows)}
    if not args.no_dynamic:
        import topo_dynamic

        log.info("dynamic variant ...")
        out["dynamic"] = topo_dynamic.run()
    json.dump(out, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
