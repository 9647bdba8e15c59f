"""Synthetic floor plans: layout, ground truth, furniture and the benchmark file format."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from scipy import ndimage

from pyengine.topo.grid import FREE, OCCUPIED, UNKNOWN, load_map
from pyengine.topo.synth import (MIN_ROOM_SIDE, ROOM_OBJECTS, FloorPlan, generate_floor_plan,
                                 save_floor_plan)

EIGHT = np.ones((3, 3), bool)

# (seed, keyword arguments) of plans every structural property must hold for
CASES = [
    (0, {}),
    (1, {"clutter": 0.5}),
    (2, {"corridor": False, "clutter": 1.0}),
    (3, {"rows": 300, "cols": 260, "unknown_outside": True, "clutter": 0.3}),
    (4, {"resolution": 0.1, "rows": 250, "cols": 250, "wall": 0.3}),
    (5, {"rooms": 9, "door_width": (0.9, 1.0)}),
    (6, {"rows": 600, "cols": 400, "wall": 0.25, "clutter": 0.7}),
]
IDS = [f"seed{seed}-" + ("-".join(f"{k}={v}" for k, v in kw.items()) or "defaults") for seed, kw in CASES]


@pytest.fixture(scope="module", params=CASES, ids=IDS)
def case(request: pytest.FixtureRequest) -> tuple[FloorPlan, dict]:
    seed, kw = request.param
    return generate_floor_plan(seed, **kw), kw


def _room_ids(plan: FloorPlan) -> list[int]:
    return sorted(plan.names)


def _door_mask(plan: FloorPlan) -> np.ndarray:
    mask = np.zeros(plan.rooms.shape, bool)
    for door in plan.doors:
        mask[door.cells[:, 0], door.cells[:, 1]] = True
    return mask


# ----------------------------------------------------------------------------- determinism

def test_same_seed_gives_the_same_plan() -> None:
    a, b = generate_floor_plan(7, clutter=0.4), generate_floor_plan(7, clutter=0.4)
    assert np.array_equal(a.grid.cells, b.grid.cells)
    assert np.array_equal(a.empty.cells, b.empty.cells)
    assert np.array_equal(a.rooms, b.rooms)
    assert a.names == b.names
    assert a.objects == b.objects
    assert [(d.rooms, d.width, d.centre) for d in a.doors] == [(d.rooms, d.width, d.centre) for d in b.doors]
    assert all(np.array_equal(x.cells, y.cells) for x, y in zip(a.doors, b.doors))


def test_different_seeds_give_different_plans() -> None:
    plans = [generate_floor_plan(seed) for seed in range(4)]
    for i in range(len(plans)):
        for j in range(i + 1, len(plans)):
            assert not np.array_equal(plans[i].rooms, plans[j].rooms)


def test_layout_does_not_depend_on_clutter_or_unknown_outside() -> None:
    plain = generate_floor_plan(11)
    for other in (generate_floor_plan(11, clutter=0.8), generate_floor_plan(11, unknown_outside=True)):
        assert np.array_equal(plain.rooms, other.rooms)
        assert plain.names == other.names
        assert [d.rooms for d in plain.doors] == [d.rooms for d in other.doors]


# ----------------------------------------------------------------------------- rooms

def test_grid_metadata_matches_the_arguments(case: tuple[FloorPlan, dict]) -> None:
    plan, kw = case
    shape = (kw.get("rows", 400), kw.get("cols", 600))
    for grid in (plan.grid, plan.empty):
        assert grid.shape == shape
        assert grid.resolution == kw.get("resolution", 0.05)
        assert grid.origin == (0.0, 0.0, 0.0)
    assert plan.rooms.shape == shape and plan.rooms.dtype == np.int32


def test_room_ids_are_one_to_n_and_named(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    n = len(plan.names)
    assert _room_ids(plan) == list(range(1, n + 1))
    assert set(np.unique(plan.rooms)) == set(range(n + 1))
    assert len(set(plan.names.values())) == n


def test_each_room_is_one_8_connected_region_of_more_than_100_cells(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    for room in _room_ids(plan):
        mask = plan.rooms == room
        _, n = ndimage.label(mask, structure=EIGHT)
        assert n == 1
        assert mask.sum() > 100


def test_rooms_are_at_least_the_minimum_side_and_the_corridor_is_long_and_thin(
        case: tuple[FloorPlan, dict]) -> None:
    plan, kw = case
    res = plan.grid.resolution
    for room, box in enumerate(ndimage.find_objects(plan.rooms), start=1):
        h, w = box[0].stop - box[0].start, box[1].stop - box[1].start
        assert (plan.rooms[box] == room).all(), "rooms are rectangles"
        if plan.names[room] == "corridor":
            assert 1.2 - res / 2 <= min(h, w) * res <= 2.0 + res / 2
            assert max(h, w) >= 4 * min(h, w)
        else:
            assert min(h, w) * res >= MIN_ROOM_SIDE - res / 2
    assert ("corridor" in plan.names.values()) == kw.get("corridor", True)


def test_rooms_and_door_cells_are_exactly_the_free_space_of_the_empty_plan(
        case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    doors = _door_mask(plan)
    assert not (doors & (plan.rooms > 0)).any(), "door cells belong to no room"
    assert np.array_equal((plan.rooms > 0) | doors, plan.empty.free)


def test_cells_next_to_free_space_are_free_or_occupied_walls(case: tuple[FloorPlan, dict]) -> None:
    plan, kw = case
    near = ndimage.binary_dilation(plan.empty.free, structure=EIGHT)
    assert (plan.empty.cells[near & ~plan.empty.free] == OCCUPIED).all()
    if not kw.get("unknown_outside", False):
        assert not plan.empty.unknown.any()


def test_requested_room_count_is_met() -> None:
    for rooms in (1, 4, 12):
        plan = generate_floor_plan(rooms, rooms=rooms, corridor=False)
        assert len(plan.names) == rooms
    plan = generate_floor_plan(0, rooms=10)
    assert len(plan.names) == 10 and "corridor" in plan.names.values()


def test_a_single_room_plan_has_no_doors() -> None:
    plan = generate_floor_plan(0, rooms=1, corridor=False)
    assert plan.doors == [] and len(plan.names) == 1


def test_names_are_household_room_types_with_numeric_suffixes() -> None:
    plan = generate_floor_plan(0, rows=800, cols=800)
    for room, name in plan.names.items():
        assert plan.room_type(room) in ROOM_OBJECTS
        assert name == plan.room_type(room) or name.rsplit("_", 1)[1].isdigit()
    assert {"kitchen", "bathroom", "bedroom", "living_room", "office", "corridor"} <= set(plan.names.values())


# ----------------------------------------------------------------------------- doors

def test_each_door_touches_exactly_its_two_rooms(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    for door in plan.doors:
        mask = np.zeros(plan.rooms.shape, bool)
        mask[door.cells[:, 0], door.cells[:, 1]] = True
        around = ndimage.binary_dilation(mask, structure=EIGHT) & ~mask
        touched = set(np.unique(plan.rooms[around])) - {0}
        assert touched == set(door.rooms)
        assert door.rooms[0] < door.rooms[1]


def test_doors_are_rectangular_openings_through_the_wall(case: tuple[FloorPlan, dict]) -> None:
    plan, kw = case
    res = plan.grid.resolution
    thickness = max(1, round(kw.get("wall", 0.15) / res))
    lo, hi = kw.get("door_width", (0.8, 1.6))
    for door in plan.doors:
        rows, cols = np.unique(door.cells[:, 0]), np.unique(door.cells[:, 1])
        assert len(door.cells) == len(rows) * len(cols), "the opening is a full rectangle"
        assert np.ptp(rows) == len(rows) - 1 and np.ptp(cols) == len(cols) - 1
        across, along = sorted((len(rows), len(cols)))
        assert across == thickness
        assert door.width == pytest.approx(along * res)
        assert lo - res / 2 - 1e-9 <= along * res <= hi + res / 2 + 1e-9
        assert door.centre == pytest.approx((rows.mean(), cols.mean()))


def test_door_widths_vary_within_the_requested_range() -> None:
    plan = generate_floor_plan(3, door_width=(0.8, 1.6))
    widths = {round(d.width, 6) for d in plan.doors}
    assert len(widths) > 3
    assert min(widths) >= 0.8 - 0.025 and max(widths) <= 1.6 + 0.025


def test_every_room_is_reachable_through_the_doors(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    n = len(plan.names)
    reached, todo = {1}, [1]
    while todo:
        room = todo.pop()
        for door in plan.doors:
            if room in door.rooms:
                other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
                if other not in reached:
                    reached.add(other)
                    todo.append(other)
    assert reached == set(range(1, n + 1))
    assert len(plan.doors) >= n - 1


@pytest.mark.parametrize("seed", range(5))
def test_all_free_space_is_connected_even_with_clutter(seed: int) -> None:
    plan = generate_floor_plan(seed, clutter=0.5)
    _, n = ndimage.label(plan.grid.free)          # 4-connectivity
    assert n == 1
    for room in _room_ids(plan):
        _, n = ndimage.label(plan.grid.free & (plan.rooms == room))
        assert n == 1, f"room {plan.names[room]} split by furniture"


# ----------------------------------------------------------------------------- furniture

def test_furniture_only_removes_free_space_and_never_blocks_a_door(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    changed = plan.grid.cells != plan.empty.cells
    assert (plan.empty.cells[changed] == FREE).all()
    assert (plan.grid.cells[changed] == OCCUPIED).all()
    assert plan.grid.free[_door_mask(plan)].all()


def test_clutter_draws_more_furniture_as_it_grows() -> None:
    covered = [(~generate_floor_plan(5, clutter=c).grid.free & generate_floor_plan(5).empty.free).sum()
               for c in (0.0, 0.3, 1.0)]
    assert covered[0] == 0 < covered[1] < covered[2]


def test_no_clutter_means_grid_equals_empty() -> None:
    plan = generate_floor_plan(9)
    assert np.array_equal(plan.grid.cells, plan.empty.cells)


# ----------------------------------------------------------------------------- objects

def test_objects_are_typical_of_their_room_and_on_its_free_cells(case: tuple[FloorPlan, dict]) -> None:
    plan, _ = case
    assert len({o.name for o in plan.objects}) == len(plan.objects)
    by_room: dict[int, list[str]] = {}
    for obj in plan.objects:
        r, c = obj.cell
        assert plan.rooms[r, c] == obj.room
        assert plan.grid.cells[r, c] == FREE
        assert obj.cls in ROOM_OBJECTS[plan.room_type(obj.room)]
        assert obj.name.startswith(obj.cls + "_")
        by_room.setdefault(obj.room, []).append(obj.cls)
    for room in _room_ids(plan):
        assert sorted(by_room.get(room, [])) == sorted(ROOM_OBJECTS[plan.room_type(room)])


# ----------------------------------------------------------------------------- outside

def test_unknown_outside_marks_only_cells_beyond_the_outer_wall() -> None:
    known = generate_floor_plan(13, clutter=0.3)
    scanned = generate_floor_plan(13, clutter=0.3, unknown_outside=True)
    assert not known.empty.unknown.any() and not known.grid.unknown.any()
    unknown = scanned.empty.unknown
    assert unknown.any()
    assert np.array_equal(unknown, scanned.grid.unknown)
    # only occupied cells turned unknown; everything else is as before
    assert (known.empty.cells[unknown] == OCCUPIED).all()
    assert np.array_equal(known.empty.cells[~unknown], scanned.empty.cells[~unknown])
    # unknown never touches free space: an occupied wall lies in between
    assert not (ndimage.binary_dilation(scanned.empty.free, structure=EIGHT) & unknown).any()
    # the unknown region is the outside: it holds nothing enclosed by the building
    assert np.array_equal(ndimage.binary_fill_holes(~unknown), ~unknown)
    labels, n = ndimage.label(unknown, structure=EIGHT)
    border = np.zeros(unknown.shape, bool)
    border[[0, -1], :] = border[:, [0, -1]] = True
    assert set(np.unique(labels[border])) - {0} == set(range(1, n + 1))
    # and inside the outer wall nothing is unknown
    building = ndimage.binary_fill_holes(scanned.empty.free | scanned.empty.occupied)
    assert not (building & unknown).any()


# ----------------------------------------------------------------------------- files

@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> tuple[FloorPlan, dict[str, Path]]:
    plan = generate_floor_plan(21, clutter=0.5, unknown_outside=True)
    return plan, save_floor_plan(plan, tmp_path_factory.mktemp("maps") / "synthetic", "plan")


def test_saved_files_follow_the_benchmark_names(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    _, paths = saved
    names = {k: p.name for k, p in paths.items()}
    assert names["map"] == "plan.png"
    assert names["furnitures"] == "plan_furnitures.png"
    assert names["gt_segmentation"] == "plan_gt_segmentation.png"
    assert names["yaml"] == "plan.yaml"
    assert names["labels"] == "plan_labels.json"
    assert all(p.is_file() for p in paths.values())


def test_saved_map_images_use_the_benchmark_grey_values(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    plan, paths = saved
    for key, grid in (("map", plan.empty), ("furnitures", plan.grid)):
        with Image.open(paths[key]) as img:
            assert img.mode == "L"
            grey = np.asarray(img)
        assert set(np.unique(grey)) == {0, 205, 255}
        assert np.array_equal(grey == 255, grid.free)
        assert np.array_equal(grey == 205, grid.unknown)
        assert np.array_equal(grey == 0, grid.occupied)


def test_saved_ground_truth_read_with_the_protocol_gives_exactly_the_rooms(
        saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    plan, paths = saved
    with Image.open(paths["gt_segmentation"]) as img:
        grey = np.asarray(img.convert("L"))
    labels, n = ndimage.label(grey > 250, structure=EIGHT)
    sizes = np.bincount(labels.ravel())
    regions = [k for k in range(1, n + 1) if sizes[k] > 100]
    assert len(regions) == len(plan.names) == n
    for k in regions:
        inside = np.unique(plan.rooms[labels == k])
        assert len(inside) == 1 and inside[0] > 0
        assert np.array_equal(labels == k, plan.rooms == inside[0])


def test_saved_yaml_round_trips_through_load_map(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    plan, paths = saved
    for key, grid in (("yaml", plan.empty), ("furnitures_yaml", plan.grid)):
        loaded = load_map(paths[key])
        assert np.array_equal(loaded.cells, grid.cells)
        assert loaded.resolution == grid.resolution
        assert loaded.origin == grid.origin
    plain = load_map(paths["map"], resolution=plan.empty.resolution)
    assert np.array_equal(plain.cells, plan.empty.cells)


def test_saved_yaml_has_the_map_server_fields(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    import yaml

    _, paths = saved
    meta = yaml.safe_load(paths["yaml"].read_text())
    assert meta == {"image": "plan.png", "resolution": 0.05, "origin": [0.0, 0.0, 0.0], "negate": 0,
                    "occupied_thresh": 0.65, "free_thresh": 0.196}


def test_saved_labels_map_room_ids_to_names(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    plan, paths = saved
    labels = json.loads(paths["labels"].read_text())
    assert {int(k): v for k, v in labels.items()} == plan.names


def test_unknown_values_survive_saving(saved: tuple[FloorPlan, dict[str, Path]]) -> None:
    plan, paths = saved
    assert plan.empty.unknown.any()
    assert (load_map(paths["yaml"]).cells == UNKNOWN).sum() == plan.empty.unknown.sum()


# ----------------------------------------------------------------------------- errors and speed

@pytest.mark.parametrize("kw", [
    {"rows": 40, "cols": 40},
    {"rows": 120, "cols": 120, "corridor": True},
    {"rooms": 2},
    {"rooms": 500},
    {"clutter": 1.5},
    {"door_width": (1.6, 0.8)},
    {"resolution": 0.0},
    {"wall": 0.0},
])
def test_impossible_or_bad_arguments_raise_value_error(kw: dict) -> None:
    with pytest.raises(ValueError):
        generate_floor_plan(0, **kw)
