"""Leave-one-map-out figures of the automatic merge; prints one JSON object.

The merge's five thresholds (``door_ratio``, ``min_room_area``,
``min_wall_area``, ``jamb_door`` and ``furniture_ratio`` of
:class:`pyengine.topo.pipeline.Parameters`) were chosen on the benchmark's
twelve maps, each at 0.025, 0.05 and 0.1 m a cell (a robot's map comes at
its own resolution), so the figures of ``episodic topo eval`` are in-sample.
Here, for each map, the thresholds are chosen from a grid on the other
eleven maps alone (the best mean, over their segmentations, both variants
at every resolution, of the protocol's four figures: precision and recall
as means over segments and rooms, and pooled, which a few large segments
that each merge several rooms lower where the means hardly notice them),
and the held-out map is scored with them at every resolution.  Reported beside the in-sample figures
of the defaults and of the grid's best on all twelve.
Stages 1 to 4 are run once a map; their own parameters stay the defaults,
which were chosen on these maps too.  Stage 5 is measured once a map (and
``min_wall_area``: :func:`pyengine.topo.merge.auto_facts`), and each set of
thresholds costs its region graph: :func:`~pyengine.topo.merge.room_labels`
and :func:`~pyengine.topo.evaluate.score_merged`, checked against
:func:`~pyengine.topo.pipeline.remerge` and :func:`~pyengine.topo.evaluate.score`
for the defaults on every map.

    .venv/bin/python bench/topo_loo.py [--maps DIR] [--resolutions M,M,...] [--grid JSON]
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
                                    region_overlaps, resample_truth, score, score_merged)
from pyengine.topo.grid import load_map, resample  # noqa: E402
from pyengine.topo.merge import auto_facts, obstacle_sizes, room_labels  # noqa: E402
from pyengine.topo.pipeline import Parameters, Segmentation, remerge, segment  # noqa: E402

log = logging.getLogger("bench.topo_loo")

GRID = {"door_ratio": (0.4, 0.45, 0.5, 0.55, 0.6), "min_room_area": (1.0, 1.5, 2.0, 2.5, 3.75),
        "min_wall_area": (0.15, 0.25, 0.35, 0.5, 0.75), "jamb_door": (1.0, 1.2, 1.4),
        "furniture_ratio": (0.1, 0.15, 0.2, 0.3, 0.4)}
"""The thresholds tried: the defaults among them, and at least one step
either side of each."""


Figures = tuple[float, float, float, float]
"""Precision, recall, pooled precision, pooled recall."""


def _scores(seg: Segmentation, gt, combos: list[dict], min_area: int) -> list[Figures]:
    """The figures of ``seg`` merged with every set of thresholds."""
    regions = seg.regions
    adjacency = regions.adjacency()
    sizes = obstacle_sizes(~seg.sealed)
    overlaps = region_overlaps(regions.labels, gt, min_area=min_area)
    facts = {}
    out = []
    for combo in combos:
        cells = Parameters(**combo).in_cells(seg.grid.resolution)
        if cells.min_wall not in facts:
            facts[cells.min_wall] = auto_facts(regions, seg.distance, obstacle_size=sizes,
                                               min_wall=cells.min_wall)
        scale, doors = facts[cells.min_wall]
        names = room_labels(regions.count, scale, doors, adjacency, regions.areas,
                            door_ratio=cells.door_ratio, min_room_area=cells.min_room_area,
                            jamb_door=cells.jamb_door, furniture_ratio=cells.furniture_ratio)
        # a name is one room (room_labels's groups are connected), numbered
        # as merge_regions numbers them: by their lowest region
        ids: dict[str, int] = {}
        room_of = [0] + [ids.setdefault(names[r], len(ids) + 1)
                         for r in range(1, regions.count + 1)]
        s = score_merged(overlaps, room_of, min_area=min_area)
        out.append((s.precision, s.recall, s.precision_pooled, s.recall_pooled))
    return out


def _mean(values: list[float]) -> float:
    return round(statistics.fmean(values), 4)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=HERE.parent.parent / "shared" / "maps" / "bormann")
    ap.add_argument("--resolutions", default="0.025,0.05,0.1",
                    help="resample every map and its ground truth to these metres a cell")
    ap.add_argument("--grid", type=json.loads, default=GRID,
                    help="the thresholds to try, as JSON (default: GRID)")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    logging.getLogger("pyengine").setLevel(logging.WARNING)     # a line a map, not a stage
    start = time.perf_counter()
    resolutions = [float(r) for r in args.resolutions.split(",")]
    grid_of = {name: tuple(values) for name, values in args.grid.items()}
    combos = [dict(zip(grid_of, values)) for values in itertools.product(*grid_of.values())]
    default = next(i for i, c in enumerate(combos)
                   if all(getattr(Parameters(), p) == v for p, v in c.items()))
    # scores[(resolution, map, variant)] = [the figures of each combo]
    scores: dict[tuple[float, str, str], list[Figures]] = {}
    truths = sorted(args.maps.glob("*_gt_segmentation.png"))
    for k, gt_path in enumerate(truths, start=1):
        name = gt_path.name[: -len("_gt_segmentation.png")]
        grey = read_truth_image(gt_path)
        for res in resolutions:
            min_area = int(round(MIN_AREA * (0.05 / res) ** 2))
            gt = ground_truth_rooms(resample_truth(grey, 0.05, res), min_area=min_area)
            for variant, suffix in (("plain", ""), ("furnished", "_furnitures")):
                grid = resample(load_map(args.maps / f"{name}{suffix}.png"), res)
                seg = segment(grid, merge="none")
                key = (res, name, variant)
                scores[key] = _scores(seg, gt, combos, min_area)
                check = score(remerge(seg).rooms.labels, gt, min_area=min_area)
                if (check.precision, check.recall, check.precision_pooled,
                        check.recall_pooled) != scores[key][default]:
                    raise AssertionError(f"{key}: the grid's defaults score "
                                         f"{scores[key][default]}, remerge {check}")
        log.info("[%d/%d] %s: %d thresholds at %d resolutions (%.0f s)", k, len(truths), name,
                 len(combos), len(resolutions), time.perf_counter() - start)
    maps = sorted({m for _, m, _ in scores})

    def objective(i: int, held_out: str | None) -> float:
        return statistics.fmean(sum(v[i]) for (_, m, _), v in scores.items() if m != held_out)

    def figures(pick: dict[str, int]) -> dict[str, dict[str, dict[str, float]]]:
        out: dict[str, dict[str, dict[str, float]]] = {}
        for res in resolutions:
            out[str(res)] = {}
            for variant in ("plain", "furnished"):
                rows = [scores[(res, m, variant)][pick[m]] for m in maps]
                out[str(res)][variant] = {
                    key: _mean([row[k] for row in rows]) for k, key in enumerate(
                        ("precision", "recall", "precision_pooled", "recall_pooled"))}
        return out

    best = max(range(len(combos)), key=lambda i: objective(i, None))
    loo = {m: max(range(len(combos)), key=lambda i: objective(i, m)) for m in maps}
    result = {"resolutions": resolutions, "grid": grid_of, "maps": len(maps),
              "defaults": combos[default],
              "seconds": round(time.perf_counter() - start, 1),
              "in_sample_defaults": figures({m: default for m in maps}),
              "in_sample_best": {"thresholds": combos[best], **figures({m: best for m in maps})},
              "leave_one_map_out": {"thresholds": {m: combos[i] for m, i in loo.items()},
                                    **figures(loo)}}
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
