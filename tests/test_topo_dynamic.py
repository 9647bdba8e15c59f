"""The dynamic GVD (pyengine.topo.dynamic) against recomputation from scratch."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from pyengine.topo.dynamic import DynamicGVD, UpdateStats
from pyengine.topo.gvd import distance_map, gvd, voronoi_marks
from pyengine.topo.synth import generate_floor_plan

NEVER = float("inf")     # full_fraction: always update incrementally, never recompute

# ----------------------------------------------------------------- helpers


def rooms_grid(rng: np.random.Generator, rows: int = 60, cols: int = 80) -> np.ndarray:
    """Rooms and corridors: an outer wall, walls 1-2 cells thick with doors, clutter."""
    free = np.zeros((rows, cols), bool)
    free[1:-1, 1:-1] = True
    corridor = int(rng.integers(rows // 3, 2 * rows // 3))
    free[corridor - 3, 1:-1] = False                     # a corridor between two walls
    free[corridor + 3, 1:-1] = False
    for x in sorted(rng.choice(np.arange(12, cols - 12), 3, replace=False)):
        t = int(rng.integers(1, 3))
        free[1:corridor - 3, x:x + t] = False           # rooms above ...
        free[corridor + 4:-1, x + 3:x + 3 + t] = False  # ... and below
    for x in range(2, cols - 6, 9):                     # doors onto the corridor
        d = int(rng.integers(x, x + 5))
        free[corridor - 3, d:d + 3] = True
        free[corridor + 3, d + 2:d + 5] = True
    for _ in range(int(rng.integers(0, 5))):            # furniture
        r, c = int(rng.integers(2, rows - 4)), int(rng.integers(2, cols - 4))
        free[r:r + int(rng.integers(1, 4)), c:c + int(rng.integers(1, 4))] = False
    return free


def random_grid(rng: np.random.Generator, rows: int = 50, cols: int = 70) -> np.ndarray:
    return rng.random((rows, cols)) > rng.uniform(0.005, 0.25)


def assert_matches_full(dyn: DynamicGVD, where: str = "") -> None:
    free = np.array(dyn.free)
    d = distance_map(free)
    marks = voronoi_marks(free, d)
    for name, ref in (("dist2", d.dist2), ("obst_r", d.obst_r), ("obst_c", d.obst_c),
                      ("marks", marks), ("gvd", gvd(free, d))):
        got = getattr(dyn, name)
        assert got.shape == ref.shape and got.dtype == ref.dtype, (where, name)
        assert np.array_equal(got, ref), f"{where}: {name} differs in {int((got != ref).sum())} cells"


def wall_cells(free: np.ndarray) -> np.ndarray:
    """Obstacle cells touching free space."""
    return np.argwhere(~free & ndimage.binary_dilation(free, np.ones((3, 3), bool)))


def random_batch(rng: np.random.Generator, free: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A batch of changes: single cells, a cluster, wall cells (doors), near walls."""
    rows, cols = free.shape
    kind = int(rng.integers(0, 5))
    if kind == 0:                                       # a few single cells anywhere
        k = int(rng.integers(1, 5))
        cells = np.stack([rng.integers(0, rows, k), rng.integers(0, cols, k)], 1)
    elif kind == 1:                                     # a cluster (a piece of furniture)
        r, c = int(rng.integers(0, rows)), int(rng.integers(0, cols))
        k = int(rng.integers(2, 16))
        cells = np.stack([np.clip(r + rng.integers(-2, 3, k), 0, rows - 1),
                          np.clip(c + rng.integers(-2, 3, k), 0, cols - 1)], 1)
    elif kind == 2:                                     # wall cells: open doors
        walls = wall_cells(free)
        if len(walls) == 0:
            return np.zeros((0, 2), int), np.zeros((0, 2), int)
        start = walls[rng.integers(0, len(walls))]
        cells = np.array([start + (0, i) for i in range(4)] + [start + (i, 0) for i in range(4)])
        cells = cells[(cells[:, 0] < rows) & (cells[:, 1] < cols)]
    elif kind == 3:                                     # free cells next to a wall
        near = np.argwhere(free & ~ndimage.binary_erosion(free, np.ones((3, 3), bool)))
        if len(near) == 0:
            return np.zeros((0, 2), int), np.zeros((0, 2), int)
        cells = near[rng.integers(0, len(near), int(rng.integers(1, 6)))]
    else:                                               # free cells in the open
        deep = np.argwhere(ndimage.binary_erosion(free, np.ones((7, 7), bool)))
        if len(deep) == 0:
            return np.zeros((0, 2), int), np.zeros((0, 2), int)
        cells = deep[rng.integers(0, len(deep), int(rng.integers(1, 4)))]
    cells = np.unique(cells, axis=0)
    is_free = free[cells[:, 0], cells[:, 1]]
    return cells[is_free], cells[~is_free]


def run_random_edits(free: np.ndarray, rng: np.random.Generator, batches: int, label: str) -> None:
    dyn = DynamicGVD(free, full_fraction=NEVER)
    assert_matches_full(dyn, f"{label} initial")
    for i in range(batches):
        s, r = random_batch(rng, np.array(dyn.free))
        if rng.random() < 0.3:          # the two methods as well as apply
            dyn.set_obstacles(s)
            dyn.remove_obstacles(r)
        else:
            assert not dyn.apply(set_cells=s, remove_cells=r).full
        assert_matches_full(dyn, f"{label} batch {i}")


# ------------------------------------------------------------------- tests


@pytest.mark.parametrize("seed", range(20))
def test_random_edits_rooms_and_corridors(seed: int) -> None:
    rng = np.random.default_rng(seed)
    run_random_edits(rooms_grid(rng), rng, 20, f"rooms seed {seed}")


@pytest.mark.parametrize("seed", range(16))
def test_random_edits_random_obstacles(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    run_random_edits(random_grid(rng), rng, 16, f"random seed {seed}")


@pytest.mark.parametrize("seed", range(6))
def test_random_edits_open_room(seed: int) -> None:
    """Large distances: one open room with a few pillars."""
    rng = np.random.default_rng(200 + seed)
    free = np.ones((64, 90), bool)
    for _ in range(3):
        r, c = int(rng.integers(5, 55)), int(rng.integers(5, 80))
        free[r:r + 3, c:c + 3] = False
    run_random_edits(free, rng, 12, f"open room seed {seed}")


def test_floor_plan() -> None:
    plans = [generate_floor_plan(seed, rows=200, cols=300, clutter=0.5) for seed in (4, 5)]
    rng = np.random.default_rng(4)
    for plan in plans:
        run_random_edits(np.asarray(plan.grid.free, bool), rng, 15, "floor plan")


@pytest.mark.parametrize("seed", range(4))
def test_undoing_restores_the_original(seed: int) -> None:
    rng = np.random.default_rng(300 + seed)
    free = rooms_grid(rng) if seed % 2 == 0 else random_grid(rng)
    dyn = DynamicGVD(free, full_fraction=NEVER)
    before = [getattr(dyn, n).copy() for n in ("dist2", "obst_r", "obst_c", "marks", "gvd")]
    set_cells = np.argwhere(free)[rng.choice(int(free.sum()), 25, replace=False)]
    walls = wall_cells(free)
    removed = walls[rng.choice(len(walls), 15, replace=False)]
    for cells in np.array_split(set_cells, 5):         # set in several batches ...
        dyn.set_obstacles(cells)
    dyn.remove_obstacles(removed)
    assert_matches_full(dyn, "edited")
    dyn.remove_obstacles(set_cells)                    # ... and take it all back at once
    dyn.set_obstacles(removed)
    assert np.array_equal(dyn.free, free)
    after = [getattr(dyn, n) for n in ("dist2", "obst_r", "obst_c", "marks", "gvd")]
    assert all(np.array_equal(a, b) for a, b in zip(before, after))


def test_from_parts_is_the_same_state_and_keeps_its_arguments() -> None:
    from skimage.morphology import skeletonize

    rng = np.random.default_rng(77)
    free = rooms_grid(rng)
    d = distance_map(free)
    marks = voronoi_marks(free, d)
    skel = skeletonize(marks)
    given = [a.copy() for a in (d.dist2, d.obst_r, d.obst_c, marks, skel)]
    dyn = DynamicGVD.from_parts(free, d, marks, skel, full_fraction=NEVER)
    ref = DynamicGVD(free, full_fraction=NEVER)
    for name in ("dist2", "obst_r", "obst_c", "marks", "gvd"):
        assert np.array_equal(getattr(dyn, name), getattr(ref, name)), name
    dyn.set_obstacles(np.argwhere(free)[rng.choice(int(free.sum()), 20, replace=False)])
    assert_matches_full(dyn, "after edits")
    assert all(np.array_equal(a, b) for a, b in zip(given, (d.dist2, d.obst_r, d.obst_c, marks, skel)))
    with pytest.raises(ValueError, match="shapes"):
        DynamicGVD.from_parts(free[:-1], d, marks, skel)


def test_opening_a_door_puts_the_gvd_through_it() -> None:
    free = np.zeros((30, 61), bool)
    free[1:-1, 1:30] = True
    free[1:-1, 31:-1] = True                           # two rooms, wall at column 30
    dyn = DynamicGVD(free, full_fraction=NEVER)
    assert not dyn.gvd[:, 29:32].any()
    st = dyn.remove_obstacles([(r, 30) for r in range(12, 18)])
    assert st.removed_cells == 6 and st.changed > 0 and st.gvd_changed > 0
    assert_matches_full(dyn, "door opened")
    assert dyn.gvd[12:18, 30].any() and dyn.gvd[14, 27:34].all()
    dyn.set_obstacles([(r, 30) for r in range(12, 18)])
    assert_matches_full(dyn, "door closed")
    assert not dyn.gvd[:, 29:32].any()


def test_edits_on_the_border() -> None:
    rng = np.random.default_rng(7)
    free = np.ones((25, 35), bool)
    free[10:14, 15:20] = False
    dyn = DynamicGVD(free, full_fraction=NEVER)
    rows, cols = free.shape
    border = np.array([(0, c) for c in range(cols)] + [(rows - 1, c) for c in range(cols)]
                      + [(r, 0) for r in range(rows)] + [(r, cols - 1) for r in range(rows)])
    for corner in ((0, 0), (0, cols - 1), (rows - 1, 0), (rows - 1, cols - 1)):
        dyn.set_obstacles([corner])
        assert_matches_full(dyn, f"corner {corner} set")
    for i in range(8):
        cells = np.unique(border[rng.choice(len(border), 6, replace=False)], axis=0)
        is_free = dyn.free[cells[:, 0], cells[:, 1]]
        dyn.apply(set_cells=cells[is_free], remove_cells=cells[~is_free])
        assert_matches_full(dyn, f"border batch {i}")
    dyn.set_obstacles(border)                          # a wall all round, then gone again
    assert_matches_full(dyn, "border wall")
    dyn.remove_obstacles(border)
    assert_matches_full(dyn, "border wall removed")


def test_degenerate_grids() -> None:
    rng = np.random.default_rng(8)
    for shape in ((1, 1), (1, 6), (6, 1), (2, 3), (9, 13)):
        for free in (np.ones(shape, bool), np.zeros(shape, bool), rng.random(shape) > 0.4):
            dyn = DynamicGVD(free, full_fraction=NEVER)
            assert_matches_full(dyn, f"{shape} initial")
            everything = np.argwhere(np.ones(shape, bool))
            dyn.remove_obstacles(everything)
            assert_matches_full(dyn, f"{shape} all free")
            dyn.set_obstacles(everything[::2])
            assert_matches_full(dyn, f"{shape} half set")
            dyn.set_obstacles(everything)
            assert_matches_full(dyn, f"{shape} all occupied")


def test_no_op_updates_change_nothing() -> None:
    rng = np.random.default_rng(9)
    free = rooms_grid(rng)
    dyn = DynamicGVD(free, full_fraction=NEVER)
    before = {n: getattr(dyn, n).copy() for n in ("dist2", "obst_r", "obst_c", "marks", "gvd")}
    occupied, open_cells = np.argwhere(~free)[:10], np.argwhere(free)[:10]
    for st in (dyn.apply(), dyn.apply(set_cells=[], remove_cells=np.zeros((0, 2), int)),
               dyn.set_obstacles(occupied), dyn.remove_obstacles(open_cells),
               dyn.apply(set_cells=occupied, remove_cells=open_cells)):
        assert isinstance(st, UpdateStats)
        assert (st.set_cells, st.removed_cells, st.examined, st.changed, st.window_area,
                st.marks_changed, st.gvd_changed, st.full) == (0, 0, 0, 0, 0, 0, 0, False)
    assert np.array_equal(dyn.free, free)
    for n, a in before.items():
        assert np.array_equal(getattr(dyn, n), a), n


def test_many_changes_fall_back_to_recomputing() -> None:
    rng = np.random.default_rng(10)
    free = rooms_grid(rng)
    dyn = DynamicGVD(free)
    cells = np.argwhere(free)[rng.choice(int(free.sum()), 400, replace=False)]
    st = dyn.set_obstacles(cells)
    assert st.full and st.set_cells == 400 and st.window_area == 62 * 82
    assert_matches_full(dyn, "fallback")
    st = dyn.remove_obstacles(cells)
    assert st.full
    assert_matches_full(dyn, "fallback undone")
    assert np.array_equal(dyn.free, free)
    # the same changes made incrementally give the same state
    inc = DynamicGVD(free, full_fraction=NEVER)
    assert not inc.set_obstacles(cells).full
    assert_matches_full(inc, "many changes, incrementally")
    with pytest.raises(ValueError):
        DynamicGVD(free, full_fraction=0)


def test_stats_and_inputs() -> None:
    free = np.zeros((40, 60), bool)
    free[1:-1, 1:-1] = True
    dyn = DynamicGVD(free, full_fraction=NEVER)
    st = dyn.set_obstacles([(20, 30), (20, 31), (20, 30)])     # a list, with a repeat
    assert st.set_cells == 2 and not st.full
    assert 0 < st.changed <= st.examined <= st.window_area
    assert st.marks_changed > 0 and st.seconds >= 0
    st = dyn.remove_obstacles(np.array([20, 31]))                # a single (row, col)
    assert st.removed_cells == 1
    assert_matches_full(dyn, "inputs")
    assert dyn.shape == (40, 60)
    assert np.array_equal(dyn.distance_map.dist2, dyn.dist2)
    assert dyn.check()
    with pytest.raises(ValueError):
        dyn.free[5, 5] = False                                  # read-only view
    with pytest.raises(ValueError, match="outside"):
        dyn.set_obstacles([(40, 0)])
    with pytest.raises(ValueError, match="outside"):
        dyn.remove_obstacles([(-1, 3)])
    with pytest.raises(ValueError, match="both"):
        dyn.apply(set_cells=[(5, 5)], remove_cells=[(5, 5)])
    with pytest.raises(ValueError, match="shape"):
        dyn.set_obstacles([(1, 2, 3)])
    with pytest.raises(TypeError):
        dyn.set_obstacles([(1.5, 2.0)])
    with pytest.raises(ValueError):
        DynamicGVD(np.ones(5, bool))
    assert_matches_full(dyn, "after errors")


@pytest.mark.parametrize("seed", range(2))
def test_window_transform_equals_full_transform(seed: int) -> None:
    """The property the update relies on: the exact transform of a window gives
    the same distance and the same nearest obstacle (ties included) as the
    whole grid wherever the disc of the cell's distance lies in the window."""
    rng = np.random.default_rng(400 + seed)
    free = rooms_grid(rng, 90, 120) if seed == 0 else random_grid(rng, 90, 120)
    padded = np.pad(free, 1, constant_values=False)
    dist, (ir, ic) = ndimage.distance_transform_edt(padded, return_indices=True)
    d2 = np.rint(dist * dist).astype(np.int64)
    hp, wp = padded.shape
    checked = 0
    for _ in range(150):
        r0, c0 = int(rng.integers(0, hp - 4)), int(rng.integers(0, wp - 4))
        r1, c1 = min(hp, r0 + int(rng.integers(4, 60))), min(wp, c0 + int(rng.integers(4, 60)))
        sub = padded[r0:r1, c0:c1]
        if sub.all():
            continue
        wd, (wr, wc) = ndimage.distance_transform_edt(sub, return_indices=True)
        wd2 = np.rint(wd * wd).astype(np.int64)
        pr = np.arange(r0, r1)[:, None]
        pc = np.arange(c0, c1)[None, :]
        big = 1 << 40
        lim = np.minimum(np.minimum(np.where(r0 > 0, (pr - r0 + 1) ** 2, big),
                                    np.where(r1 < hp, (r1 - pr) ** 2, big)),
                         np.minimum(np.where(c0 > 0, (pc - c0 + 1) ** 2, big),
                                    np.where(c1 < wp, (c1 - pc) ** 2, big)))
        ok = wd2 < lim
        same = (wd2 == d2[r0:r1, c0:c1]) & (wr + r0 == ir[r0:r1, c0:c1]) & (wc + c0 == ic[r0:r1, c0:c1])
        assert same[ok].all()
        checked += int(ok.sum())
    assert checked > 10_000


def test_a_change_travelling_along_a_two_cell_wide_line() -> None:
    """Thinning peels a two-cell-wide diagonal from its ends, so a change at one
    end moves the skeleton's kink far up the line (found by a stress run)."""
    rng = np.random.default_rng(383)
    free = np.ones((70, 90), bool)
    for _ in range(8):
        r, c = rng.integers(0, 70), rng.integers(0, 90)
        free[r:r + rng.integers(1, 12), c:c + rng.integers(1, 12)] = False
    toggled = np.array([(6, 55), (7, 60), (18, 4), (50, 5), (55, 6)])
    free[toggled[:, 0], toggled[:, 1]] ^= True
    dyn = DynamicGVD(free, full_fraction=NEVER)
    cluster = [(36, 59), (36, 60), (36, 63), (36, 64), (37, 60), (39, 61), (39, 63), (39, 64),
               (40, 64), (41, 58), (41, 62), (41, 63), (41, 64)]
    st = dyn.set_obstacles(cluster)
    assert st.gvd_changed > 0
    assert_matches_full(dyn, "double line")
    assert not np.array_equal(dyn.gvd[25:27, 37:39], gvd(free)[25:27, 37:39])   # the far kink moved


@pytest.mark.parametrize("seed", range(4))
def test_random_edits_default_thresholds(seed: int) -> None:
    """With the default thresholds an update may also thin, or recompute, all."""
    rng = np.random.default_rng(500 + seed)
    free = rooms_grid(rng, 90, 120) if seed % 2 else random_grid(rng, 90, 120)
    dyn = DynamicGVD(free)
    for i in range(10):
        s, r = random_batch(rng, np.array(dyn.free))
        if i % 3 == 2:                                   # and now and then a lot at once
            more = np.argwhere(dyn.free)[rng.choice(int(dyn.free.sum()), 40, replace=False)]
            s = np.unique(np.concatenate([s, more]), axis=0)
        dyn.apply(set_cells=s, remove_cells=r)
        assert_matches_full(dyn, f"default seed {seed} batch {i}")
