"""Rooms that follow a changing map (pyengine.topo.update) against segmenting
from scratch, and the thinning with deletion times (pyengine.topo.thinning)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage
from skimage.morphology import skeletonize

from pyengine.topo.grid import FREE, OCCUPIED, MapError, OccupancyGrid, load_map
from pyengine.topo.pipeline import Parameters, segment
from pyengine.topo.synth import generate_floor_plan
from pyengine.topo.thinning import Thinning, thin
from pyengine.topo.update import LiveSegmentation, segmentations_equal

BENCHMARK = Path(__file__).resolve().parents[2] / "shared" / "maps" / "bormann"


def furniture(plan) -> list[np.ndarray]:
    """The furniture pieces of a plan, each as (K, 2) cells."""
    pieces = (plan.grid.cells == OCCUPIED) & (plan.empty.cells == FREE)
    lab, n = ndimage.label(pieces, np.ones((3, 3), bool))
    return [np.argwhere(lab == k) for k in range(1, n + 1)]


def moved(rng: np.random.Generator, cells: np.ndarray, free: np.ndarray) -> np.ndarray | None:
    """``cells`` shifted to a place where every cell is free (or None)."""
    h, w = free.shape
    for _ in range(50):
        d = rng.integers(-40, 41, 2)
        to = cells + d
        if ((to >= 0) & (to < (h, w))).all() and free[to[:, 0], to[:, 1]].all():
            return to
    return None


def check(live: LiveSegmentation, what: str) -> None:
    ref = segment(live.grid, params=live.params, merge=live.merge)
    assert segmentations_equal(live.segmentation, ref), what
    # every doorway end's answer kept (on a wall or not) is the one asked
    # again now, not only those the rooms of this map happen to read
    for end, known in live._in_wall.items():
        assert known == live._on_wall(end, live._p.min_wall), f"{what}: doorway end {end}"


@pytest.mark.parametrize("seed, outside", [(0, False), (1, True), (2, False), (5, True)])
def test_door_closings_openings_and_moved_furniture_equal_segmenting_again(seed: int,
                                                                            outside: bool) -> None:
    plan = generate_floor_plan(seed, rows=320, cols=420, clutter=0.4, unknown_outside=outside)
    live = LiveSegmentation(plan.grid, full_fraction=1.0)     # always the update itself
    check(live, "at the start")
    rng = np.random.default_rng(seed)
    pieces = furniture(plan)
    closed: list[int] = []
    for step in range(14):
        kind = step % 3
        if kind == 0 or not closed:                      # a door closes
            k = int(rng.integers(len(plan.doors)))
            report = live.apply(set_cells=plan.doors[k].cells)
            closed.append(k)
            what = f"step {step}: door {k} closed"
        elif kind == 1:                                  # a door opens
            k = closed.pop(int(rng.integers(len(closed))))
            report = live.apply(clear_cells=plan.doors[k].cells)
            what = f"step {step}: door {k} opened"
        else:                                            # a piece of furniture moves
            j = int(rng.integers(len(pieces)))
            free = live.grid.cells == FREE
            free[pieces[j][:, 0], pieces[j][:, 1]] = True
            to = moved(rng, pieces[j], free)
            if to is None:
                continue
            keep = ~(to[:, None, :] == pieces[j][None, :, :]).all(axis=2).any(axis=1)
            away = ~(pieces[j][:, None, :] == to[None, :, :]).all(axis=2).any(axis=1)
            report = live.apply(set_cells=to[keep], clear_cells=pieces[j][away])
            pieces[j] = to
            what = f"step {step}: furniture {j} moved"
        assert not report.full, what
        check(live, what)


def test_scattered_cells_and_a_large_change() -> None:
    plan = generate_floor_plan(3, rows=300, cols=400, clutter=0.3)
    live = LiveSegmentation(plan.grid, full_fraction=0.2)
    rng = np.random.default_rng(3)
    free = np.argwhere(live.grid.cells == FREE)
    for step in range(4):
        cells = free[rng.choice(len(free), 30, replace=False)]
        live.apply(set_cells=cells)
        check(live, f"scattered step {step}")
        live.apply(clear_cells=cells[:15])
        check(live, f"scattered clear {step}")
    # a change of more than full_fraction of the grid: segmented from scratch
    block = np.argwhere(np.ones((160, 160), bool)) + (40, 60)
    report = live.apply(set_cells=block)
    assert report.full
    check(live, "after the large change")
    # the next small changes update: the state that segmenting from scratch
    # did not make is made from what it kept
    for k, door in enumerate(plan.doors[:3]):
        report = live.apply(set_cells=door.cells)
        assert not report.full, f"door {k}"
        check(live, f"door {k} closed after the large change")
    # and one in more places than max_clusters
    live = LiveSegmentation(plan.grid, max_clusters=5)
    report = live.apply(set_cells=free[::997][:12])
    assert report.full
    check(live, "after changes in twelve places")


def _arrays(seg) -> dict[str, np.ndarray]:
    return {"cells": seg.grid.cells, "free": seg.free, "sealed": seg.sealed,
            "dist2": seg.distance.dist2, "obst_r": seg.distance.obst_r,
            "obst_c": seg.distance.obst_c, "gvd": seg.gvd, "regions": seg.regions.labels,
            "rooms": seg.rooms.labels}


def test_a_segmentation_stays_as_it_was_through_later_updates() -> None:
    # large enough that the dynamic GVD updates its arrays in place
    plan = generate_floor_plan(4, rows=600, cols=800, clutter=0.3)
    live = LiveSegmentation(plan.grid, full_fraction=0.1)
    block = np.argwhere(np.ones((300, 300), bool)) + (300, 500)
    kept = []
    for k, change in enumerate([plan.doors[0].cells, block, plan.doors[1].cells,
                                plan.doors[2].cells]):
        seg = live.segmentation
        kept.append((seg, {name: a.copy() for name, a in _arrays(seg).items()}))
        report = live.apply(set_cells=change)
        assert report.full == (k == 1)          # the block: from scratch
        for j, (old, copies) in enumerate(kept):
            for name, now in _arrays(old).items():
                assert np.array_equal(now, copies[name]), f"after change {k}: snapshot {j}'s {name}"
    check(live, "at the end")


def test_a_wall_cut_below_min_wall_and_grown_back() -> None:
    """Doorway ends whose obstacle stops being a wall, or becomes one: the
    smallest wall a doorway ends on loses the cells farthest from the end
    until it is too small, then gets them back."""
    plan = generate_floor_plan(4, rows=300, cols=400, clutter=0.4)
    live = LiveSegmentation(plan.grid, full_fraction=1.0)
    min_wall = live._p.min_wall
    lab, _ = ndimage.label(~live.segmentation.sealed, np.ones((3, 3), bool))
    sizes = np.bincount(lab.ravel())
    walls = [(int(sizes[lab[e]]), e) for e, on in live._in_wall.items()
             if on and 0 <= e[0] < lab.shape[0] and 0 <= e[1] < lab.shape[1]]
    size, end = min(walls)
    assert size >= min_wall
    cells = np.argwhere(lab == lab[end])
    far = cells[np.argsort(-np.hypot(*(cells - end).T), kind="stable")][:size - min_wall + 1]
    report = live.apply(clear_cells=far)
    assert not report.full
    check(live, f"the wall of doorway end {end} cut to {min_wall - 1} cells")
    assert live._in_wall.get(end, live._on_wall(end, min_wall)) is False
    live.apply(set_cells=far)
    check(live, "the cells back")


def test_other_parameters_and_no_merge() -> None:
    plan = generate_floor_plan(4, rows=300, cols=360, clutter=0.2)
    params = Parameters(seal_width=0.0, min_free_area=0.0, max_jamb_gap=0.0, separation=0.8)
    for merge in ("auto", "none"):
        live = LiveSegmentation(plan.grid, params=params, merge=merge)   # type: ignore[arg-type]
        check(live, f"{merge} at the start")
        for door in plan.doors[:4]:
            live.apply(set_cells=door.cells)
            check(live, f"{merge}: a door closed")


@pytest.mark.skipif(not BENCHMARK.exists(), reason="the shared benchmark maps are not here")
def test_a_benchmark_map_with_doors_closed_and_a_wall_opened() -> None:
    grid = load_map(BENCHMARK / "lab_a_scan_furnitures.png")
    live = LiveSegmentation(grid)
    check(live, "lab_a at the start")
    seg = live.segmentation
    # close the three narrowest doorways of the segmentation with a line across them
    doors = sorted(seg.regions.doors, key=lambda d: d.point.clearance)[:3]
    from skimage.draw import line
    for d in doors:
        (r1, c1), (r2, c2) = d.point.ends
        rr, cc = line(r1, c1, r2, c2)
        live.apply(set_cells=np.stack([rr, cc], axis=1))
        check(live, f"door at {d.point.row, d.point.col} closed")
    wall = np.argwhere(live.grid.cells == OCCUPIED)
    mid = wall[len(wall) // 2]
    hole = np.argwhere(np.ones((6, 6), bool)) + mid - 3
    hole = hole[(hole >= 0).all(axis=1) & (hole < grid.shape).all(axis=1)]
    live.apply(clear_cells=hole)
    check(live, "a hole in a wall")


def test_bad_changes_are_refused_and_change_nothing() -> None:
    plan = generate_floor_plan(2, rows=200, cols=260)
    live = LiveSegmentation(plan.grid)
    before = live.segmentation
    with pytest.raises(ValueError, match="outside"):
        live.apply(set_cells=[(500, 3)])
    with pytest.raises(ValueError, match="both set and cleared"):
        live.apply(set_cells=[(10, 10)], clear_cells=[(10, 10)])
    with pytest.raises(TypeError):
        live.apply(set_cells=[(1.5, 2.0)])
    assert live.segmentation is before
    assert live.apply().seconds >= 0 and live.segmentation is before
    # a change that leaves no room: refused, the state as it was
    everything = np.argwhere(plan.grid.cells == FREE)
    with pytest.raises(MapError):
        live.apply(set_cells=everything)
    assert segmentations_equal(live.segmentation, before)
    assert np.array_equal(live.grid.cells, plan.grid.cells)
    with pytest.raises(ValueError, match="merge"):
        LiveSegmentation(plan.grid, merge="oracle")   # type: ignore[arg-type]
    with pytest.raises(ValueError, match="full_fraction"):
        LiveSegmentation(plan.grid, full_fraction=0)


def test_thinning_equals_skeletonize_and_follows_changes() -> None:
    rng = np.random.default_rng(7)
    for trial in range(6):
        h, w = int(rng.integers(20, 90)), int(rng.integers(20, 90))
        img = ndimage.binary_opening(rng.random((h, w)) < rng.uniform(0.4, 0.9))
        if trial % 2:
            img[: h // 3, : w // 2] = True                 # a thick mass
        th = Thinning(img)
        assert np.array_equal(th.skeleton, skeletonize(img))
        assert np.array_equal(thin(img), skeletonize(img))
        for _ in range(15):
            k = int(rng.integers(1, 12))
            r, c = int(rng.integers(0, h)), int(rng.integers(0, w))
            cells = np.argwhere(np.ones((k, k), bool)) + (r, c)
            cells = cells[(cells < (h, w)).all(axis=1)]
            flat = cells[:, 0] * w + cells[:, 1]
            img.ravel()[flat] = rng.random(len(flat)) < 0.5
            before = th.skeleton
            changed = th.update(img, flat)
            ref = skeletonize(img)
            assert np.array_equal(th.skeleton, ref)
            assert set(changed.tolist()) == set(np.flatnonzero(before != ref).tolist())


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args],
                          capture_output=True, text=True, timeout=600)


def test_cli_update_rewrites_the_outputs_as_segmenting_the_changed_map(tmp_path: Path) -> None:
    from PIL import Image

    from pyengine.topo.synth import save_floor_plan

    plan = generate_floor_plan(2, clutter=0.2)
    files = save_floor_plan(plan, tmp_path, "plan")
    out = tmp_path / "out"
    assert run("topo", "segment", str(files["furnitures_yaml"]), "--out", str(out)).returncode == 0
    assert load_map(out / "map.yaml").cells.tolist() == plan.grid.cells.tolist()
    door = plan.doors[0].cells
    (r0, c0), (r1, c1) = door.min(axis=0), door.max(axis=0) + 1
    proc = run("topo", "update", str(out), "--set", f"{r0}:{r1},{c0}:{c1}",
               "--memory", str(tmp_path / "mem"))
    assert proc.returncode == 0, proc.stderr
    assert "rooms stored" in proc.stdout
    changed = plan.grid.cells.copy()
    changed[r0:r1, c0:c1] = OCCUPIED
    assert np.array_equal(load_map(out / "map.yaml").cells, changed)
    ref = segment(OccupancyGrid(changed, plan.grid.resolution))
    assert np.array_equal(np.asarray(Image.open(out / "rooms.png")), ref.rooms.labels)
    # and back: the door opens again (one cell given twice, as a box and alone)
    proc = run("topo", "update", str(out), "--clear", f"{r0}:{r1},{c0}:{c1};{r0},{c0}")
    assert proc.returncode == 0, proc.stderr
    ref = segment(plan.grid)
    assert np.array_equal(np.asarray(Image.open(out / "rooms.png")), ref.rooms.labels)


@pytest.mark.parametrize("args, needle", [
    (["--set", "5000,3"], "outside"),
    (["--set", "a,b"], "ROW,COL"),
    (["--set", "3:1,4"], "ROW,COL"),
    (["--set", "3,4", "--clear", "3,4"], "both"),
    ([], "nothing to change"),
])
def test_cli_update_bad_cells_are_one_line_exit_2(tmp_path: Path, args: list[str], needle: str) -> None:
    from pyengine.topo.synth import save_floor_plan

    files = save_floor_plan(generate_floor_plan(1), tmp_path, "plan")
    out = tmp_path / "out"
    assert run("topo", "segment", str(files["yaml"]), "--out", str(out)).returncode == 0
    before = (out / "map.png").read_bytes()
    proc = run("topo", "update", str(out), *args)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0]
    assert (out / "map.png").read_bytes() == before


def test_cli_update_of_a_folder_without_a_segmentation(tmp_path: Path) -> None:
    proc = run("topo", "update", str(tmp_path), "--set", "1,1")
    assert proc.returncode == 2 and "no map.yaml" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_windows_hold_each_change_with_its_margin_and_never_meet() -> None:
    from pyengine.topo.windows import boxes_around

    rng = np.random.default_rng(21)
    shape = (400, 500)
    # an L of changes, a change in its corner, and scattered ones
    ell = [(r, 40) for r in range(40, 300, 20)] + [(300, c) for c in range(40, 400, 20)]
    cells = np.array(ell + [(200, 200)] + [tuple(x) for x in rng.integers(0, 400, (30, 2))])
    flat = np.unique(cells[:, 0] * shape[1] + cells[:, 1])
    for margin in (2, 8, 40):
        boxes = boxes_around(flat, shape, margin)
        for r, c in zip(flat // shape[1], flat % shape[1]):
            holding = [b for b in boxes if b[0] <= r < b[1] and b[2] <= c < b[3]]
            assert len(holding) == 1
            r0, r1, c0, c1 = holding[0]
            assert min(r - r0 if r0 else margin, (r1 - 1 - r) if r1 < shape[0] else margin,
                       c - c0 if c0 else margin, (c1 - 1 - c) if c1 < shape[1] else margin) >= margin
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                assert not (a[0] < b[1] and b[0] < a[1] and a[2] < b[3] and b[2] < a[3])


def test_windows_of_one_cluster_are_the_tiles_clustering() -> None:
    from pyengine.topo.windows import _tile_boxes, boxes_around

    rng = np.random.default_rng(5)
    shape = (300, 260)
    shortcut = 0
    for _ in range(400):
        margin = int(rng.choice([0, 1, 2, 8, 20]))
        r, c = rng.integers(0, shape[0]), rng.integers(0, shape[1])
        spread = int(rng.integers(1, 120))
        cells = np.stack([np.clip(r + rng.integers(-spread, spread + 1, 6), 0, shape[0] - 1),
                          np.clip(c + rng.integers(-spread, spread + 1, 6), 0, shape[1] - 1)], axis=1)
        flat = np.unique(cells[:, 0] * shape[1] + cells[:, 1])
        boxes = boxes_around(flat, shape, margin)
        assert boxes == _tile_boxes(flat // shape[1], flat % shape[1], shape, margin)
        shortcut += len(boxes) == 1
    assert 50 < shortcut < 400          # both ways taken


def test_near_free_is_a_free_cell_in_the_disc() -> None:
    from pyengine.topo.critical import near_free

    rng = np.random.default_rng(9)
    obstacle = rng.random((40, 50)) < 0.93
    cells = np.argwhere(np.ones_like(obstacle))
    free = np.argwhere(~obstacle)
    for radius in (0.0, 1.0, 2.5, 4.0):
        d2 = ((cells[:, None, :] - free[None, :, :]) ** 2).sum(axis=2)
        expected = (d2 <= radius * radius).any(axis=1)
        assert np.array_equal(near_free(obstacle, cells, radius), expected)
        assert 0 < expected.sum() < len(cells)


@pytest.mark.skipif(not BENCHMARK.exists(), reason="the shared benchmark maps are not here")
def test_thin_equals_skeletonize_on_a_benchmark_map() -> None:
    """The walls' skeleton of stage 3: a map with a solid core (office_h's
    centre, hundreds of passes) and furniture."""
    obstacle = load_map(BENCHMARK / "office_h_furnitures.png").cells != 0
    assert np.array_equal(thin(obstacle), skeletonize(obstacle))
