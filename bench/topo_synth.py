"""The automatic merge on synthetic floor plans with furniture of growing
density; prints one JSON object.

The merge's thresholds were chosen on the benchmark's twelve maps
(``bench/topo_loo.py``); these plans were not looked at for it.  For each
furniture density (``clutter`` of :func:`pyengine.topo.synth.generate_floor_plan`,
0 none to 1 about a third of each room) and resolution, plans of seeds that no
test uses are segmented once (``segment(merge="none")``) and merged again
(:func:`pyengine.topo.pipeline.remerge`) with

- ``defaults``: :class:`~pyengine.topo.pipeline.Parameters` as they are;
- ``before``: the merge's thresholds before furniture was told from walls by
  its gaps (door_ratio 0.6, min_room_area 3.75, min_wall_area 0.75,
  jamb_door 1.0; furniture_ratio 100, which no gap passes, so lines at
  furniture are ignored as they were);
- ``oracle``: each region labelled with the true room it overlaps most (what
  stages 1 to 4 allow at best);

and scored against the plan's exact rooms with the protocol of
``episodic topo eval`` (its smallest area kept in square metres).

    .venv/bin/python bench/topo_synth.py [--seeds 10] [--clutter 0,0.25,0.5,0.75,1]
"""
from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from pyengine.topo.evaluate import MIN_AREA, score  # noqa: E402
from pyengine.topo.pipeline import Parameters, remerge, segment  # noqa: E402
from pyengine.topo.synth import generate_floor_plan  # noqa: E402

log = logging.getLogger("bench.topo_synth")

BEFORE = Parameters(door_ratio=0.6, min_room_area=3.75, min_wall_area=0.75, jamb_door=1.0,
                    furniture_ratio=100.0)
FIRST_SEED = 1000
"""Seeds from here on: no test and no tuning has used them."""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--clutter", default="0,0.25,0.5,0.75,1")
    ap.add_argument("--resolutions", default="0.05,0.1")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    logging.getLogger("pyengine").setLevel(logging.WARNING)
    start = time.perf_counter()
    rows = []
    for res in (float(r) for r in args.resolutions.split(",")):
        min_area = int(round(MIN_AREA * (0.05 / res) ** 2))
        size = (int(round(20.0 / res)), int(round(30.0 / res)))       # 20 x 30 m
        for clutter in (float(c) for c in args.clutter.split(",")):
            figures: dict[str, list[tuple[float, float]]] = {"defaults": [], "before": [],
                                                             "oracle": []}
            for seed in range(FIRST_SEED, FIRST_SEED + args.seeds):
                plan = generate_floor_plan(seed, rows=size[0], cols=size[1], resolution=res,
                                           clutter=clutter)
                seg = segment(plan.grid, merge="none")
                merged = {"defaults": remerge(seg), "before": remerge(seg, params=BEFORE),
                          "oracle": remerge(seg, merge="oracle", ground_truth=plan.rooms)}
                for key, m in merged.items():
                    s = score(m.rooms.labels, plan.rooms, min_area=min_area)
                    figures[key].append((s.precision, s.recall))
            row: dict[str, object] = {"resolution": res, "clutter": clutter, "plans": args.seeds}
            for key, values in figures.items():
                row[key] = {"precision": round(statistics.fmean(p for p, _ in values), 4),
                            "recall": round(statistics.fmean(r for _, r in values), 4),
                            "worst_recall": round(min(r for _, r in values), 4)}
            rows.append(row)
            log.info("%.3f m, clutter %.2f: defaults %s, before %s, oracle %s (%.0f s)", res,
                     clutter, row["defaults"], row["before"], row["oracle"],
                     time.perf_counter() - start)
    json.dump({"bench": "topo_synth", "seeds": [FIRST_SEED, FIRST_SEED + args.seeds - 1],
               "rows": rows, "seconds": round(time.perf_counter() - start, 1)}, sys.stdout,
              indent=1)
    print()


if __name__ == "__main__":
    main()
