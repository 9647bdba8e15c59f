"""Leave-one-map-out figures of the automatic merge; prints one JSON object.

The merge's four thresholds (``door_ratio``, ``min_room_area``,
``min_wall_area``, ``jamb_door`` of :class:`pyengine.topo.pipeline.Parameters`)
were chosen on the benchmark's twelve maps, so the figures of ``episodic topo
eval`` are in-sample.  Here, for each map, the thresholds are chosen from a
grid around the defaults on the other eleven maps alone (both variants: the
best mean of precision and recall over their 22 segmentations), and the held-out
map is scored with them.  Reported beside the in-sample figures of the
defaults and of the grid's best on all twelve.  Stages 1 to 4 are run once a
map (:func:`pyengine.topo.pipeline.remerge` redoes stage 5 only); their own
parameters stay the defaults, which were chosen on these maps too.

    .venv/bin/python bench/topo_loo.py [--maps DIR] [--resolution M]
"""
from __future__ import annotations

import argparse
import itertools
import json
import logging
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from pyengine.topo.evaluate import (MIN_AREA, ground_truth_rooms, read_truth_image,  # noqa: E402
                                    resample_truth, score)
from pyengine.topo.grid import load_map, resample  # noqa: E402
from pyengine.topo.pipeline import Parameters, remerge, segment  # noqa: E402

log = logging.getLogger("bench.topo_loo")

GRID = {"door_ratio": (0.5, 0.6, 0.7), "min_room_area": (2.5, 3.75, 5.0),
        "min_wall_area": (0.5, 0.75, 1.0), "jamb_door": (0.8, 1.0, 1.2)}
"""The thresholds tried: the defaults and one step either side."""


def _mean(rows: list[dict], variant: str, key: str) -> float:
    return round(statistics.fmean(r[key] for r in rows if r["variant"] == variant), 4)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=HERE.parent.parent / "shared" / "maps" / "bormann")
    ap.add_argument("--resolution", type=float, default=0.05,
                    help="resample every map and its ground truth to this many metres a cell")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    start = time.perf_counter()
    min_area = int(round(MIN_AREA * (0.05 / args.resolution) ** 2))
    combos = [dict(zip(GRID, values)) for values in itertools.product(*GRID.values())]
    # scores[combo index][(map, variant)] = (precision, recall)
    scores: list[dict[tuple[str, str], tuple[float, float]]] = [{} for _ in combos]
    truths = sorted(args.maps.glob("*_gt_segmentation.png"))
    for k, gt_path in enumerate(truths, start=1):
        name = gt_path.name[: -len("_gt_segmentation.png")]
        gt = ground_truth_rooms(resample_truth(read_truth_image(gt_path), 0.05, args.resolution),
                                min_area=min_area)
        for variant, suffix in (("plain", ""), ("furnished", "_furnitures")):
            grid = resample(load_map(args.maps / f"{name}{suffix}.png"), args.resolution)
            seg = segment(grid, merge="none")
            for i, combo in enumerate(combos):
                s = score(remerge(seg, params=Parameters(**combo)).rooms.labels, gt,
                          min_area=min_area)
                scores[i][(name, variant)] = (s.precision, s.recall)
        log.info("[%d/%d] %s: %d thresholds (%.0f s)", k, len(truths), name, len(combos),
                 time.perf_counter() - start)
    keys = sorted(scores[0])
    maps = sorted({m for m, _ in keys})
    default = next(i for i, c in enumerate(combos)
                   if all(getattr(Parameters(), p) == v for p, v in c.items()))

    def objective(i: int, held_out: str | None) -> float:
        return statistics.fmean(p + r for (m, _), (p, r) in scores[i].items() if m != held_out)

    def rows(pick: dict[str, int]) -> list[dict]:
        return [{"map": m, "variant": v, "precision": scores[pick[m]][(m, v)][0],
                 "recall": scores[pick[m]][(m, v)][1]} for m, v in keys]

    best = max(range(len(combos)), key=lambda i: objective(i, None))
    loo = {m: max(range(len(combos)), key=lambda i: objective(i, m)) for m in maps}
    out = {"resolution": args.resolution, "grid": GRID, "maps": len(maps),
           "seconds": round(time.perf_counter() - start, 1)}
    for label, pick in (("in_sample_defaults", {m: default for m in maps}),
                        ("in_sample_best", {m: best for m in maps}),
                        ("leave_one_map_out", loo)):
        table = rows(pick)
        out[label] = {v: {"precision": _mean(table, v, "precision"),
                          "recall": _mean(table, v, "recall")} for v in ("plain", "furnished")}
    out["in_sample_best"]["thresholds"] = combos[best]
    out["leave_one_map_out"]["thresholds"] = {m: combos[i] for m, i in loo.items()}
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
