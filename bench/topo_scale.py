"""How segmentation grows with the map; prints one JSON object.

Synthetic floor plans with furniture (``pyengine.topo.synth``, clutter 0.1,
0.05 m a cell) from 0.1 to 25 million cells are written as map images and
segmented end to end the way a user does it, ``episodic topo segment MAP
--out DIR`` (every output written), each in a fresh process.  For each: the
wall time of the command, its stages (from the log), the time of one
``scipy.ndimage.distance_transform_edt`` of the same map, the free cells, and
the process's peak memory.

    .venv/bin/python bench/topo_scale.py [--sizes 316,1000,2000,4000,6000] [--keep DIR]
"""
from __future__ import annotations

import argparse
import json
import logging
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from pyengine.topo.synth import generate_floor_plan, save_floor_plan  # noqa: E402

log = logging.getLogger("bench.topo_scale")

_CHILD = """
import resource, sys, time
from pyengine.cli.main import main
t = time.perf_counter()
code = main(sys.argv[1:])
print("WALL", time.perf_counter() - t, "RSS_KB", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
      file=sys.stderr)
sys.exit(code)
"""


def run_size(side: int, work: Path) -> dict:
    plan = generate_floor_plan(side, rows=side, cols=side, clutter=0.1)
    files = save_floor_plan(plan, work, f"plan{side}")
    path = next(p for p in files.values() if p.name == f"plan{side}_furnitures.png")
    free = np.asarray(plan.grid.free, bool)
    t = time.perf_counter()
    ndimage.distance_transform_edt(free)
    edt = time.perf_counter() - t
    proc = subprocess.run([sys.executable, "-c", _CHILD, "-v", "topo", "segment", str(path),
                           "--out", str(work / f"out{side}")],
                          capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"{path}: episodic topo segment failed: {proc.stderr.strip()[-400:]}")
    last = [x for x in proc.stderr.splitlines() if x.startswith("WALL")][-1].split()
    wall, rss = float(last[1]), int(last[3]) / 1024
    return {"side": side, "cells": side * side, "free_cells": int(free.sum()),
            "seconds": round(wall, 2), "edt_seconds": round(edt, 3),
            "times_edt": round(wall / edt, 1), "peak_mb": round(rss),
            "log": [x for x in proc.stderr.splitlines() if not x.startswith("WALL")][-8:]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="316,1000,2000,4000,6000",
                    help="map sides in cells, comma-separated")
    ap.add_argument("--keep", type=Path, help="keep the maps and outputs here")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s", stream=sys.stderr)
    sides = [int(x) for x in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        for k, side in enumerate(sides, 1):
            rows.append(run_size(side, work))
            log.info("[%d/%d] %d x %d: %.1f s end to end (%.1f x EDT), %d MB", k, len(sides),
                     side, side, rows[-1]["seconds"], rows[-1]["times_edt"], rows[-1]["peak_mb"])
    json.dump({"maps": rows}, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
