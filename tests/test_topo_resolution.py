"""Parameters in metres: the same rooms from a map at any resolution (issue 10)."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from pyengine.topo.evaluate import evaluate_folder, resample_truth
from pyengine.topo.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid, resample, resample_factor
from pyengine.topo.pipeline import Parameters
from pyengine.topo.synth import generate_floor_plan, save_floor_plan

BENCHMARK = Path(__file__).resolve().parents[2] / "shared" / "maps" / "bormann"


def test_the_defaults_are_the_benchmarks_cells_at_its_resolution() -> None:
    """At 0.05 m a cell the metres give the cell values chosen on the benchmark."""
    cells = Parameters().in_cells(0.05)
    assert (cells.min_free, cells.seal, cells.min_region, cells.min_wall) == (16, 3, 30, 140)
    assert cells.min_room_area == 800
    assert (cells.min_jamb_stub, cells.end_window) == (4, 2)
    for name, value in [("min_rise", 2.0), ("side_rise", 0.75), ("min_reach", 10.0),
                        ("min_clearance", 1.5), ("max_jamb_gap", 60.0), ("max_jamb_wall", 5.0),
                        ("jamb_door", 24.0)]:
        assert math.isclose(getattr(cells, name), value), name
    assert (cells.separation, cells.rel_rise, cells.reach, cells.door_ratio,
            cells.furniture_ratio) == (1.0, 0.25, 4.0, 0.5, 0.2)


def test_lengths_scale_with_the_resolution_and_areas_with_its_square() -> None:
    coarse, fine = Parameters().in_cells(0.1), Parameters().in_cells(0.025)
    assert math.isclose(coarse.jamb_door, 12.0) and math.isclose(fine.jamb_door, 48.0)
    assert (coarse.min_room_area, fine.min_room_area) == (200, 3200)
    assert (coarse.seal, fine.seal) == (2, 6)


@pytest.mark.parametrize("name, value", [("min_rise", float("nan")), ("jamb_door", float("inf")),
                                         ("min_room_area", -1.0), ("door_ratio", 0.0),
                                         ("reach", -4.0), ("seal_width", "wide")])
def test_a_nonsensical_parameter_is_refused(name: str, value: object) -> None:
    with pytest.raises(ValueError, match=name):
        Parameters(**{name: value})   # type: ignore[arg-type]


def test_every_parameter_is_converted() -> None:
    """No field of Parameters is left out of in_cells (a new one must be converted)."""
    fields = {f.name for f in dataclasses.fields(Parameters)}
    cells = {f.name for f in dataclasses.fields(type(Parameters().in_cells(0.05)))}
    renamed = {"min_free_area": "min_free", "seal_width": "seal", "min_region_area": "min_region",
               "min_wall_area": "min_wall"}
    assert {renamed.get(f, f) for f in fields} == cells


def test_resampling_keeps_a_wall_one_cell_thick() -> None:
    cells = np.full((9, 9), FREE, np.uint8)
    cells[:, 4] = OCCUPIED                    # one cell thick, at an odd column
    cells[0, 0] = UNKNOWN
    grid = OccupancyGrid(cells, 0.05, (1.0, 2.0, 0.0))
    coarse = resample(grid, 0.1)
    assert coarse.shape == (5, 5) and coarse.resolution == 0.1
    assert (coarse.cells[:, 2] == OCCUPIED).all()                # the wall stays whole
    assert coarse.cells[0, 0] == FREE                            # any free cell makes it free
    # padded below by one fine row: the lower-left corner moves down by it
    assert coarse.origin == pytest.approx((1.0, 1.95, 0.0))
    fine = resample(grid, 0.025)
    assert fine.shape == (18, 18) and (fine.cells[:, 8:10] == OCCUPIED).all()
    assert fine.origin == grid.origin
    with pytest.raises(ValueError, match="whole multiple"):
        resample(grid, 0.07)
    assert resample_factor(0.05, 0.15) == (3, True) and resample_factor(0.05, 0.0125) == (4, False)


def test_a_resampled_truth_keeps_its_walls() -> None:
    grey = np.full((6, 6), 255, np.uint8)
    grey[:, 3] = 0
    coarse = resample_truth(grey, 0.05, 0.1)
    assert coarse.shape == (3, 3) and (coarse[:, 1] == 0).all() and (coarse[:, 0] == 255).all()


def test_resampled_plans_give_the_same_rooms(tmp_path: Path) -> None:
    """Synthetic plans drawn at 0.05 m and resampled to 0.1 and 0.025 m a
    cell: precision and recall within 0.01 of those at 0.05 m (without
    furniture; with it, the coarser grid loses the gaps between pieces)."""
    for seed in (1, 2, 3):
        save_floor_plan(generate_floor_plan(seed), tmp_path, f"plan{seed}")
    base = evaluate_folder(tmp_path, "auto")["mean"]["plain"]
    for resolution in (0.1, 0.025):
        got = evaluate_folder(tmp_path, "auto", resolution=resolution)
        assert got["resolution"] == resolution
        mean = got["mean"]["plain"]
        for key in ("precision", "recall"):
            assert abs(mean[key] - base[key]) <= 0.01, (resolution, key, mean[key], base[key])


def test_a_jamb_line_follows_the_wall_past_a_jog_in_its_skeleton() -> None:
    """At a coarse cell a wall's skeleton jogs a cell within the stub; the
    line's direction is taken over the wall's straight run (8 cells), not
    over the stub alone, where the jog would slant it by 1 in 2."""
    from pyengine.topo.critical import jamb_at

    free = np.ones((40, 40), bool)
    free[0:16, 18:21] = False           # a wall three cells thick, ending at row 15 ...
    free[28:, :] = False                # ... and the wall across the gap, 12 cells on
    walls = np.zeros_like(free)
    walls[0:14, 19] = True              # its skeleton, with a jog two cells from the tip
    walls[14:16, 20] = True
    p, looked = jamb_at(15, 20, free, walls, lambda q: 1.0, max_gap=30.0, max_wall=2.5,
                        min_stub=2)
    assert p is not None and p.kind == "jamb"
    # two cells back the jog gives a slope of 1 in 2: the line would end 6
    # columns off and be 13.4 long (clearance 6.7); eight back, 1 in 8
    assert abs(p.ends[1][1] - 20) <= 2 and p.ends[1][0] == 28
    assert abs(p.clearance - 6.05) < 0.1
    assert looked >= 8


@pytest.fixture(scope="module")
def benchmark_at_005() -> dict:
    return evaluate_folder(BENCHMARK, "auto")["mean"]


@pytest.mark.skipif(not BENCHMARK.is_dir(), reason="the shared benchmark maps are not here")
@pytest.mark.parametrize("resolution", [0.1, 0.025])
def test_resampled_benchmark_maps_give_the_same_rooms(benchmark_at_005: dict,
                                                      resolution: float) -> None:
    """The twelve benchmark maps resampled, each scored against its ground
    truth resampled the same way: near the figures at their own 0.05 m
    (README: at 0.1 m unfurnished 0.009 and 0.002 off, furnished 0.016 and
    0.017 lower, where the coarser grid closes gaps between furniture; at
    0.025 m at most 0.010 off)."""
    base = benchmark_at_005
    got = evaluate_folder(BENCHMARK, "auto", resolution=resolution)["mean"]
    for key in ("precision", "recall"):
        assert abs(got["plain"][key] - base["plain"][key]) <= 0.015, (key, got, base)
        assert got["furnished"][key] >= base["furnished"][key] - 0.03, (key, got, base)
