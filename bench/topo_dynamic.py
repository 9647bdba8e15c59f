"""Bench: the dynamic GVD against recomputing it from scratch.

On a 1000 x 1000 floor plan, apply 1, 10, 100 and 1000 changed cells (mixed:
half obstacles set on free cells, half wall cells removed, so doors open and
rooms get clutter) with :class:`pyengine.topo.dynamic.DynamicGVD`, and compare
the median time with recomputing ``distance_map`` + ``voronoi_marks`` +
``gvd`` on the edited map.  Every trial's result is compared with the
recomputation.  Prints one JSON object; ``run(seed)`` returns it as a dict.
"""
from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage
from skimage.morphology import skeletonize

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyengine.topo.dynamic import DynamicGVD  # noqa: E402
from pyengine.topo.gvd import distance_map, voronoi_marks  # noqa: E402
from pyengine.topo.synth import generate_floor_plan  # noqa: E402

SIZE = 1000
COUNTS = (1, 10, 100, 1000)
TRIALS = 7


def _floor_plan(seed: int) -> tuple[np.ndarray, str]:
    """A 1000 x 1000 free mask: a synthetic floor plan with furniture."""
    plan = generate_floor_plan(seed, rows=SIZE, cols=SIZE, clutter=0.3)
    return (np.asarray(plan.grid.free, bool).copy(),
            "pyengine.topo.synth.generate_floor_plan(clutter=0.3)")


def _recompute(free: np.ndarray) -> tuple[float, tuple[np.ndarray, ...]]:
    t = time.perf_counter()
    d = distance_map(free)
    marks = voronoi_marks(free, d)
    g = skeletonize(marks)
    return time.perf_counter() - t, (d.dist2, d.obst_r, d.obst_c, marks, g)


def _edits(rng: np.random.Generator, free: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n changed cells: about half set in free space, half removed from walls."""
    wall = ~free & ndimage.binary_dilation(free, np.ones((3, 3), bool))
    wall[[0, -1], :] = False
    wall[:, [0, -1]] = False
    n_set = (n + 1) // 2 if n > 1 else int(rng.integers(0, 2))
    fr, wl = np.argwhere(free), np.argwhere(wall)
    s = fr[rng.choice(len(fr), n_set, replace=False)]
    r = wl[rng.choice(len(wl), n - n_set, replace=False)]
    return s, r


def run(seed: int = 0) -> dict:
    """Time the dynamic update against recomputation; returns the results."""
    rng = np.random.default_rng(seed)
    free, source = _floor_plan(seed)
    t = time.perf_counter()
    dyn = DynamicGVD(free)
    build = time.perf_counter() - t
    full_times = []
    result: dict = {"bench": "topo_dynamic", "seed": seed, "shape": list(free.shape), "map": source,
                    "free_fraction": round(float(free.mean()), 4), "trials": TRIALS,
                    "build_seconds": round(build, 4), "counts": {}}
    all_equal = True
    for n in COUNTS:
        times, recompute, stats, equal = [], [], [], True
        for _ in range(TRIALS):
            s, r = _edits(rng, dyn.free, n)
            st = dyn.apply(set_cells=s, remove_cells=r)
            times.append(st.seconds)
            stats.append(st)
            tr, ref = _recompute(np.array(dyn.free))
            recompute.append(tr)
            equal &= all(np.array_equal(a, b) for a, b in
                         zip((dyn.dist2, dyn.obst_r, dyn.obst_c, dyn.marks, dyn.gvd), ref))
            # undo, so that every trial starts from the same map
            back = dyn.apply(set_cells=r, remove_cells=s)
            times.append(back.seconds)
            stats.append(back)
        full_times += recompute
        med, med_full = statistics.median(times), statistics.median(recompute)
        all_equal &= equal
        result["counts"][str(n)] = {
            "update_seconds_median": round(med, 6),
            "recompute_seconds_median": round(med_full, 6),
            "speedup": round(med_full / med, 2),
            "equal": equal,
            "changed_cells_median": int(statistics.median(x.changed for x in stats)),
            "examined_cells_median": int(statistics.median(x.examined for x in stats)),
            "window_area_median": int(statistics.median(x.window_area for x in stats)),
            "full_recomputes": sum(x.full for x in stats),
        }
    result["recompute_seconds_median"] = round(statistics.median(full_times), 6)
    result["equal"] = bool(all_equal and dyn.check())
    result["speedup_10_at_least_10x"] = result["counts"]["10"]["speedup"] >= 10
    return result


if __name__ == "__main__":
    print(json.dumps(run(int(sys.argv[1]) if len(sys.argv) > 1 else 0), indent=1))
