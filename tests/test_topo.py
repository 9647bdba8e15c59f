"""Topological mapping: map input, the five stages, outputs, evaluation, CLI."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyengine.topo.clean import clean_grid, seal_gaps
from pyengine.topo.critical import critical_points, gvd_chains
from pyengine.topo.evaluate import ground_truth_rooms, score
from pyengine.topo.grid import FREE, OCCUPIED, UNKNOWN, MapError, OccupancyGrid, load_map
from pyengine.topo.gvd import distance_map, gvd
from pyengine.topo.merge import merge_regions, read_label_file
from pyengine.topo.outputs import (load_into_kb, room_graph, room_polygons, to_geojson,
                                   write_outputs)
from pyengine.topo.pipeline import segment
from pyengine.topo.regions import build_regions, circles_respect_doorways
from pyengine.topo.synth import generate_floor_plan

BENCHMARK = Path(__file__).resolve().parents[2] / "shared" / "maps" / "bormann"


def text(path: Path, content: str) -> Path:
    path.write_text(content)
    return path


def write_png(path: Path, grey: np.ndarray) -> Path:
    Image.fromarray(grey.astype(np.uint8)).save(path)
    return path


# -- map input -------------------------------------------------------------

def test_plain_image_convention(tmp_path: Path) -> None:
    grey = np.array([[255, 250, 249, 205, 0, 178]] * 2, np.uint8)
    g = load_map(write_png(tmp_path / "m.png", grey))
    assert g.cells[0].tolist() == [FREE, FREE, OCCUPIED, UNKNOWN, OCCUPIED, OCCUPIED]


def test_ros_yaml_honours_thresholds_negate_and_origin(tmp_path: Path) -> None:
    grey = np.array([[0, 100, 200, 254]], np.uint8)
    write_png(tmp_path / "m.pgm", grey)
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    g = load_map(tmp_path / "m.yaml")
    # p = (255 - v) / 255: 1.0 occupied, 0.61 unknown, 0.22 unknown, 0.004 free
    assert g.cells[0].tolist() == [OCCUPIED, UNKNOWN, UNKNOWN, FREE]
    assert g.resolution == 0.1 and g.origin == (1.0, 2.0, 0.0)
    assert g.cell_to_world(0, 0) == pytest.approx((1.05, 2.05))
    (tmp_path / "n.yaml").write_text("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n")
    assert load_map(tmp_path / "n.yaml").cells[0].tolist() == [FREE, UNKNOWN, OCCUPIED, OCCUPIED]


def test_world_and_cell_coordinates_round_trip() -> None:
    g = OccupancyGrid(np.zeros((50, 80), np.uint8), resolution=0.05, origin=(-3.0, 4.0, 0.3))
    for r, c in [(0, 0), (49, 79), (10, 33)]:
        assert g.world_to_cell(*g.cell_to_world(r, c)) == (r, c)


def ros_map(d: Path, entries: str) -> Path:
    """A ROS map YAML with a small free image and ``entries`` (resolution first)."""
    write_png(d / "m.png", np.full((20, 20), 254))
    return text(d / "m.yaml", f"image: m.png\n{entries}")


BAD_MAPS = [
    (lambda d: d / "missing.png", "no such file"),
    (lambda d: text(d / "t.png", "not an image"), "not an image"),
    (lambda d: write_png(d / "u.png", np.full((20, 20), 205)), "every cell is unknown"),
    (lambda d: write_png(d / "o.png", np.zeros((20, 20))), "no free space"),
    (lambda d: text(d / "y.yaml", "image: nothere.pgm\nresolution: 0.05\n"),
     "nothere.pgm, which does not exist"),
    (lambda d: text(d / "b.yaml", "image: [unclosed\n"), "not valid YAML"),
    (lambda d: text(d / "r.yaml", "image: x.pgm\n"), "no 'resolution'"),
    (lambda d: ros_map(d, "resolution: .nan\n"), "resolution must be a positive finite number"),
    (lambda d: ros_map(d, "resolution: .inf\n"), "resolution must be a positive finite number"),
    (lambda d: ros_map(d, "resolution: -0.05\n"), "resolution must be a positive finite number"),
    (lambda d: ros_map(d, "resolution: 0\n"), "resolution must be a positive finite number"),
    (lambda d: ros_map(d, "resolution: 0.05\norigin: [.nan, 0, 0]\n"), "origin must be finite"),
    (lambda d: ros_map(d, "resolution: 0.05\norigin: [0, -.inf, 0]\n"), "origin must be finite"),
    (lambda d: ros_map(d, "resolution: 0.05\noccupied_thresh: 1.5\n"),
     "occupied_thresh must be between 0 and 1"),
    (lambda d: ros_map(d, "resolution: 0.05\nfree_thresh: .nan\n"),
     "free_thresh must be between 0 and 1"),
    (lambda d: ros_map(d, "resolution: 0.05\nfree_thresh: 0.7\noccupied_thresh: 0.6\n"),
     "free_thresh 0.7 is above occupied_thresh 0.6"),
]


@pytest.mark.parametrize("make, problem", BAD_MAPS)
def test_bad_maps_raise_one_clear_error(tmp_path: Path, make, problem: str) -> None:
    path = make(tmp_path)
    with pytest.raises(MapError, match=problem) as info:
        load_map(path)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("resolution, origin", [(float("nan"), (0.0, 0.0, 0.0)),
                                                (float("inf"), (0.0, 0.0, 0.0)),
                                                (-0.05, (0.0, 0.0, 0.0)),
                                                (0.05, (0.0, float("nan"), 0.0))])
def test_a_grid_refuses_a_non_finite_place(resolution: float, origin: tuple[float, float, float]) -> None:
    with pytest.raises(ValueError, match="finite"):
        OccupancyGrid(np.zeros((4, 4), np.uint8), resolution=resolution, origin=origin)


def test_empty_grid_is_refused() -> None:
    with pytest.raises(MapError, match="empty"):
        segment(OccupancyGrid(np.zeros((0, 0), np.uint8)))


# -- stages ----------------------------------------------------------------

def test_unknown_touching_occupied_becomes_occupied_and_lone_unknown_free() -> None:
    cells = np.full((7, 7), FREE, np.uint8)
    cells[0, :] = OCCUPIED
    cells[1, 3] = UNKNOWN          # touches the wall
    cells[4, 4] = UNKNOWN          # surrounded by free cells
    free = clean_grid(cells, min_free=0)
    assert not free[1, 3] and free[4, 4]


def test_unknown_outside_is_not_flooded_into_free_space() -> None:
    plan = generate_floor_plan(2, unknown_outside=True)
    free = clean_grid(plan.grid.cells)
    assert not free[plan.grid.unknown].any()


def test_seal_closes_one_cell_wall_gaps() -> None:
    free = np.ones((20, 21), bool)
    free[:, 10] = False
    free[5, 10] = True                         # a one-cell hole in the wall
    assert not seal_gaps(free)[5, 10]


def test_gvd_lies_in_free_space_and_centres_a_corridor() -> None:
    free = np.zeros((11, 60), bool)
    free[1:10, 1:59] = True
    d = distance_map(free)
    skel = gvd(free, d)
    assert not skel[~free].any()
    assert skel[5, 10:50].all()
    assert int(d.dist2[5, 30]) == 25


def test_distance_map_is_exact() -> None:
    from scipy import ndimage

    plan = generate_floor_plan(5, clutter=0.2)
    free = clean_grid(plan.grid.cells)
    d = distance_map(free)
    ref = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1]
    assert np.array_equal(d.dist2, np.rint(ref ** 2).astype(np.int64))


def test_door_is_a_critical_point_and_an_empty_corridor_has_none_inside() -> None:
    free = np.zeros((41, 121), bool)
    free[1:40, 1:40] = True
    free[1:40, 41:120] = True
    free[17:24, 40] = True
    d = distance_map(free)
    cps = critical_points(gvd(free, d), d)
    assert [(p.row, p.col) for p in cps] == [(20, 40)]
    corridor = np.zeros((15, 200), bool)
    corridor[1:14, 1:199] = True
    d = distance_map(corridor)
    inside = [p for p in critical_points(gvd(corridor, d), d) if 20 < p.col < 180]
    assert inside == []


def test_chains_cover_the_skeleton() -> None:
    plan = generate_floor_plan(1)
    free = clean_grid(plan.grid.cells)
    skel = gvd(free)
    covered = np.zeros_like(skel)
    for ch in gvd_chains(skel):
        covered[ch.cells[:, 0], ch.cells[:, 1]] = True
    assert covered[skel].mean() > 0.97


def test_regions_cover_free_space_and_respect_algorithm_12() -> None:
    plan = generate_floor_plan(4)
    seg = segment(plan.grid, merge="none")
    assert np.array_equal(seg.regions.labels > 0, seg.free)
    assert np.array_equal(seg.rooms.labels > 0, seg.free)
    assert circles_respect_doorways(seg.regions, np.argwhere(seg.gvd), seg.distance.dist)


def test_merge_none_keeps_the_regions() -> None:
    plan = generate_floor_plan(6)
    seg = segment(plan.grid, merge="none")
    assert seg.rooms.count == seg.regions.count


def test_merge_unions_only_touching_regions_with_one_label() -> None:
    lab = np.array([[1, 1, 2, 2, 3, 3, 4]], np.int32)
    rooms = merge_regions(lab, {1: "a", 2: "a", 3: "b", 4: "a"}, {(1, 2): 1, (2, 3): 1, (3, 4): 1})
    assert rooms.labels.tolist() == [[1, 1, 1, 1, 2, 2, 3]]
    assert rooms.names == {1: "a", 2: "b", 3: "a_2"}


@pytest.mark.parametrize("seed", range(4))
def test_auto_merge_finds_the_rooms_of_synthetic_plans(seed: int) -> None:
    plan = generate_floor_plan(seed)
    s = score(segment(plan.grid).rooms.labels, plan.rooms)
    assert s.precision >= 0.95 and s.recall >= 0.95


@pytest.mark.parametrize("seed", range(3))
def test_oracle_merge_on_synthetic_plans(seed: int) -> None:
    plan = generate_floor_plan(seed, clutter=0.1)
    s = score(segment(plan.grid, merge="oracle", ground_truth=plan.rooms).rooms.labels, plan.rooms)
    assert s.precision >= 0.97 and s.recall >= 0.9


def test_labels_from_objects_name_the_rooms() -> None:
    plan = generate_floor_plan(3)
    objects = [(o.cls, o.cell) for o in plan.objects]
    seg = segment(plan.grid, merge="objects", objects=objects)
    kitchen = [o for o in plan.objects if o.cls == "fridge"][0]
    room = seg.rooms.labels[kitchen.cell]
    assert seg.rooms.names[room] == "kitchen"


def test_label_file(tmp_path: Path) -> None:
    plan = generate_floor_plan(0)
    first = segment(plan.grid, merge="none")
    names = {i: "all" for i in range(1, first.regions.count + 1)}
    (tmp_path / "labels.json").write_text(json.dumps({str(k): v for k, v in names.items()}))
    seg = segment(plan.grid, merge="labels", labels=read_label_file(tmp_path / "labels.json"))
    assert seg.rooms.count == 1 and seg.rooms.names == {1: "all"}
    (tmp_path / "bad.json").write_text('{"one": "kitchen"}')
    with pytest.raises(MapError, match="region id 'one' is not a number"):
        read_label_file(tmp_path / "bad.json")


# -- outputs ---------------------------------------------------------------

def test_polygons_match_the_rooms_in_map_coordinates() -> None:
    plan = generate_floor_plan(7)
    seg = segment(plan.grid)
    polys = room_polygons(seg)
    res2 = seg.grid.resolution ** 2
    for room, geom in polys.items():
        cells = int((seg.rooms.labels == room).sum())
        assert geom.area == pytest.approx(cells * res2, rel=0.08)
    gj = to_geojson(seg, polys)
    assert gj["type"] == "FeatureCollection" and len(gj["features"]) == seg.rooms.count


def test_polygons_of_nested_holes_and_islands_are_those_made_one_by_one(monkeypatch) -> None:
    from pyengine.topo import outputs

    mask = np.zeros((60, 80), bool)
    mask[2:58, 2:60] = True                  # a room ...
    mask[10:30, 10:40] = False               # ... with a hole
    mask[14:26, 14:36] = True                # an island in it
    mask[18:22, 18:30] = False               # a hole in the island
    mask[40:50, 10:14] = False               # a second hole
    mask[45, 30] = False                     # a one-cell hole
    mask[5:15, 65:75] = True                 # a part apart
    mask[15, 75] = True                      # touching it diagonally
    grid = OccupancyGrid(np.zeros((60, 80), np.uint8), resolution=0.05)
    new = outputs._mask_polygon(mask, (0, 0), grid, 0.0)
    monkeypatch.setattr(outputs, "_nested", lambda rings, shells: None)
    old = outputs._mask_polygon(mask, (0, 0), grid, 0.0)
    assert new.is_valid and new.geom_type == "MultiPolygon"
    assert new.symmetric_difference(old).area == 0.0
    assert len(new.geoms) == 4 and sum(len(p.interiors) for p in new.geoms) == 4


def test_graph_has_a_doorway_on_every_edge() -> None:
    plan = generate_floor_plan(8)
    seg = segment(plan.grid)
    g = room_graph(seg)
    assert g.number_of_nodes() == seg.rooms.count
    import networkx as nx
    assert nx.is_connected(g)
    h, w = seg.grid.shape
    for _, _, data in g.edges(data=True):
        x, y = data["door"]
        r, c = seg.grid.world_to_cell(x, y)
        assert 0 <= r < h and 0 <= c < w and data["width"] > 0


def test_prolog_facts_ground_objects_to_their_rooms(kb) -> None:
    from pyengine.bridge import query_once

    plan = generate_floor_plan(3)
    seg = segment(plan.grid)
    assert load_into_kb(seg) == seg.rooms.count
    for o in plan.objects:
        x, y = plan.grid.cell_to_world(*o.cell)
        answer = query_once("topo:topo_region_at(X, Y, R)", X=x, Y=y)
        assert answer is not None and answer["R"] == seg.rooms.labels[o.cell]


def test_write_outputs(tmp_path: Path) -> None:
    plan = generate_floor_plan(0)
    seg = segment(plan.grid)
    files = write_outputs(seg, tmp_path)
    rooms = np.asarray(Image.open(files["rooms"]))
    assert np.array_equal(rooms, seg.rooms.labels)
    summary = json.loads(files["summary"].read_text())
    assert len(summary["regions"]) == seg.regions.count
    stages = Image.open(files["stages"])
    assert stages.size[1] <= seg.grid.shape[0] and stages.size[0] > 4 * stages.size[1]
    facts = files["facts"].read_text().splitlines()
    assert sum(line.startswith("region(") for line in facts) == seg.rooms.count


# -- evaluation ------------------------------------------------------------

def test_protocol_ignores_small_segments_and_rooms() -> None:
    gt = np.zeros((30, 30), np.int32)
    gt[:, :15] = 1
    gt[:, 15:] = 2
    gt[0:5, 0:5] = 3                          # 25 px: not a room
    seg = gt.copy()
    seg[20:30, 20:30] = 9                     # 100 px: not a segment
    s = score(seg, gt)
    assert s.rooms == 2 and s.segments == 2


def test_scoring_merged_regions_from_their_overlaps_is_scoring_the_image() -> None:
    from pyengine.topo.evaluate import region_overlaps, score_merged

    rng = np.random.default_rng(3)
    regions = np.repeat(np.repeat(rng.integers(0, 40, (12, 12)), 6, axis=0), 6, axis=1)
    gt = np.repeat(np.repeat(rng.integers(0, 5, (6, 6)), 12, axis=0), 12, axis=1)
    overlaps = region_overlaps(regions, gt, min_area=50)
    for _ in range(20):
        room_of = np.concatenate([[0], rng.integers(0, 12, regions.max())])
        assert score_merged(overlaps, room_of, min_area=50) == score(room_of[regions], gt,
                                                                     min_area=50)


def test_ground_truth_rooms_are_8_connected_over_250() -> None:
    grey = np.zeros((30, 30), np.uint8)
    grey[1:15, 1:15] = 255
    grey[15:29, 15:29] = 251                  # touches the first diagonally
    grey[20:29, 1:10] = 250                   # not > 250
    assert ground_truth_rooms(grey).max() == 1


@pytest.mark.skipif(not BENCHMARK.is_dir(), reason="benchmark maps not present")
def test_benchmark_figures_hold() -> None:
    from pyengine.topo.evaluate import evaluate_folder

    # the README's figures (0.970 and 0.983 unfurnished, 0.970 and 0.905
    # furnished), less a margin for a change that moves a map's door or two
    auto = evaluate_folder(BENCHMARK, "auto")["mean"]
    assert auto["plain"]["precision"] >= 0.955 and auto["plain"]["recall"] >= 0.97
    assert auto["furnished"]["precision"] >= 0.955 and auto["furnished"]["recall"] >= 0.89
    oracle = evaluate_folder(BENCHMARK, "oracle")["mean"]
    assert oracle["plain"]["precision"] >= 0.98 and oracle["plain"]["recall"] >= 0.96


# -- command line ----------------------------------------------------------

def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args],
                          capture_output=True, text=True, timeout=600)


def test_cli_segment_writes_outputs_and_memory(tmp_path: Path) -> None:
    from pyengine.topo.synth import save_floor_plan

    files = save_floor_plan(generate_floor_plan(2), tmp_path, "plan")
    proc = run("topo", "segment", str(files["yaml"]), "--out", str(tmp_path / "out"),
               "--memory", str(tmp_path / "mem"))
    assert proc.returncode == 0, proc.stderr
    for name in ("rooms.png", "regions.png", "rooms.geojson", "graph.json", "rooms.pl", "stages.png"):
        assert (tmp_path / "out" / name).is_file()
    assert "rooms stored" in proc.stdout


def test_cli_eval_prints_the_protocol_json(tmp_path: Path) -> None:
    from pyengine.topo.synth import save_floor_plan

    for seed in (1, 2):
        save_floor_plan(generate_floor_plan(seed, clutter=0.1), tmp_path, f"plan{seed}")
    proc = run("topo", "eval", str(tmp_path), "--merge", "oracle", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert {m["variant"] for m in out["maps"]} == {"plain", "furnished"}
    assert set(out["maps"][0]) == {"map", "variant", "precision", "recall", "precision_pooled",
                                   "recall_pooled", "seconds"}
    assert set(out["mean"]) == {"plain", "furnished"}


@pytest.mark.parametrize("setup, needle", BAD_MAPS)
def test_cli_bad_map_is_one_line_exit_2(tmp_path: Path, setup, needle: str) -> None:
    path = setup(tmp_path)
    proc = run("topo", "segment", str(path), "--out", str(tmp_path / "out"))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in proc.stderr


def test_cli_eval_bad_folder(tmp_path: Path) -> None:
    proc = run("topo", "eval", str(tmp_path), "--json")
    assert proc.returncode == 2 and "ground truth" in proc.stderr


def test_rooms_of_the_auto_merge_are_named_from_their_objects() -> None:
    from pyengine.topo.merge import name_rooms

    plan = generate_floor_plan(3)
    seg = segment(plan.grid)
    assert all(n.startswith("room_") for n in seg.rooms.names.values())
    named = name_rooms(seg.rooms, [(o.cls, o.cell) for o in plan.objects])
    fridge = next(o for o in plan.objects if o.cls == "fridge")
    assert named.names[int(seg.rooms.labels[fridge.cell])].startswith("kitchen")
    assert len(set(named.names.values())) == len(named.names)


def test_cli_out_that_is_a_file_is_one_line(tmp_path: Path) -> None:
    from pyengine.topo.synth import save_floor_plan

    files = save_floor_plan(generate_floor_plan(2), tmp_path, "plan")
    (tmp_path / "afile").write_text("x")
    proc = run("topo", "segment", str(files["map"]), "--out", str(tmp_path / "afile"))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "afile" in proc.stderr


def test_an_object_without_a_position_is_named(tmp_path: Path) -> None:
    from pyengine.topo.grid import MapError, OccupancyGrid
    from pyengine.topo.merge import read_objects_file

    path = tmp_path / "objects.json"
    path.write_text('[{"class": "fridge", "x": 1.0, "y": 2.0}, {"class": "sofa"}]')
    grid = OccupancyGrid(np.zeros((50, 80), np.uint8), resolution=0.05, origin=(0.0, 0.0, 0.0))
    with pytest.raises(MapError, match="item 1 needs x and y"):
        read_objects_file(path, grid)


def test_border_cells_of_every_pair_in_one_pass() -> None:
    """The cells of a room touching another, for all pairs at once, as a
    dilation of each pair finds them."""
    from scipy import ndimage

    from pyengine.topo.outputs import _border_cells

    rng = np.random.default_rng(0)
    lab = np.kron(rng.integers(0, 6, (6, 8)), np.ones((10, 10), int))
    lab[rng.random(lab.shape) < 0.05] = 0
    got = _border_cells(lab)
    expected = {}
    for a in range(1, 6):
        for b in range(a + 1, 6):
            near = np.argwhere((lab == a) & ndimage.binary_dilation(lab == b, np.ones((3, 3), bool)))
            if len(near):
                expected[(a, b)] = near
    assert set(got) == set(expected)
    for key, cells in expected.items():
        r, c, n = got[key]
        assert n == len(cells) and np.allclose((r, c), cells.mean(axis=0))


def test_remerge_is_segmenting_again_with_other_merge_thresholds() -> None:
    from pyengine.topo.pipeline import Parameters, remerge

    grid = generate_floor_plan(2, clutter=0.3).grid
    seg = segment(grid)
    for params in (Parameters(door_ratio=0.4), Parameters(min_room_area=8.0, jamb_door=0.5)):
        again = remerge(seg, params=params)
        fresh = segment(grid, params=params)
        assert np.array_equal(again.rooms.labels, fresh.rooms.labels)
        assert again.regions is seg.regions and set(again.seconds) == set(seg.seconds)
    assert not np.array_equal(remerge(seg, params=Parameters(door_ratio=0.05)).rooms.labels,
                              seg.rooms.labels)


def test_regions_parted_by_furniture_alone_are_one_room_unless_narrowly() -> None:
    from pyengine.topo.merge import room_labels

    def joined(clearance: float, in_wall: bool, ratio: float = 0.4) -> bool:
        # two regions of 30 cells' clearance with one line between them and a
        # short border (no line: a border of 60 pairs is a passage of 10)
        names = room_labels(2, {1: 30.0, 2: 30.0}, [((1, 2), clearance, "gvd", in_wall)],
                            {(1, 2): 60}, np.array([0, 5000, 5000]), door_ratio=0.6,
                            min_room_area=100.0, jamb_door=0.0, furniture_ratio=ratio)
        return names[1] == names[2]

    assert joined(13.0, in_wall=False)            # a gap between tables: 13 > 0.4 * 30
    assert not joined(13.0, in_wall=True)         # a doorway in a wall: 13 <= 0.6 * 30
    assert not joined(11.0, in_wall=False)        # narrow: judged by the border, 10 <= 18
    assert not joined(13.0, in_wall=False, ratio=0.5)
    assert joined(19.0, in_wall=True)             # wider than a doorway


def _join_small_rooms_by_rounds(uf, ids, areas, adjacency, min_room_area) -> None:
    """The join of small rooms as first written: a round a join, each round
    over every room and every border (the reference for the faster one)."""
    changed = True
    while changed:
        changed = False
        room_area: dict[int, int] = {}
        for i in ids:
            room_area[uf.find(i)] = room_area.get(uf.find(i), 0) + int(areas[i])
        small = sorted((a, r) for r, a in room_area.items() if a < min_room_area)
        for _, root in small:
            borders: dict[int, int] = {}
            for (a, b), length in adjacency.items():
                ra, rb = uf.find(a), uf.find(b)
                if ra == rb:
                    continue
                if ra == root:
                    borders[rb] = borders.get(rb, 0) + length
                elif rb == root:
                    borders[ra] = borders.get(ra, 0) + length
            if borders:
                uf.union(root, max(borders.items(), key=lambda kv: kv[1])[0])
                changed = True
                break


@pytest.mark.parametrize("seed", range(40))
def test_small_rooms_join_as_a_round_a_join_would(seed: int) -> None:
    from pyengine.topo.merge import _join_small_rooms, _UnionFind

    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 60))
    ids = list(range(1, n + 1))
    areas = np.concatenate([[0], rng.integers(1, 40, n)])
    adjacency = {}
    for _ in range(int(rng.integers(1, 3 * n))):
        a, b = sorted(int(x) for x in rng.integers(1, n + 1, 2))
        if a != b:
            adjacency[(a, b)] = int(rng.integers(1, 6))      # ties on purpose
    joined = [(int(a), int(b)) for a, b in rng.integers(1, n + 1, (n // 4, 2))]
    ufs = [_UnionFind(ids), _UnionFind(ids)]
    for uf in ufs:
        for a, b in joined:
            uf.union(a, b)
    _join_small_rooms(ufs[0], ids, areas, adjacency, 60)
    _join_small_rooms_by_rounds(ufs[1], ids, areas, adjacency, 60)
    assert [ufs[0].find(i) for i in ids] == [ufs[1].find(i) for i in ids]


def test_voronoi_marks_in_row_blocks_equal_one_block(monkeypatch: pytest.MonkeyPatch) -> None:
    import pyengine.topo.gvd as gvd_module
    from pyengine.topo.gvd import voronoi_marks

    plan = generate_floor_plan(6, rows=1200, cols=260, clutter=0.3)
    free = clean_grid(plan.grid.cells)
    d = distance_map(free)
    blocks = voronoi_marks(free, d)
    for rows in (10 ** 6, 7):
        monkeypatch.setattr(gvd_module, "_ROWS", rows)
        assert np.array_equal(voronoi_marks(free, d), blocks)


def test_wall_tips_and_thickness_equal_a_distance_transform() -> None:
    from scipy import ndimage
    from skimage.morphology import skeletonize

    from pyengine.topo.critical import thickness, wall_tips

    rng = np.random.default_rng(11)
    for _ in range(5):
        obstacle = ndimage.binary_closing(rng.random((70, 90)) < rng.uniform(0.3, 0.7))
        edt = ndimage.distance_transform_edt(obstacle)
        walls = skeletonize(obstacle)
        count = ndimage.convolve(walls.astype(np.uint8), np.ones((3, 3), np.uint8), mode="constant") - walls
        for radius in (2.0, 3.5, 5.0):
            expected = np.argwhere(walls & (count == 1) & (edt <= radius))
            assert np.array_equal(wall_tips(walls, obstacle, radius), expected)
        for q in map(tuple, np.argwhere(obstacle)[:: 37]):
            assert thickness(obstacle, q) == edt[q]


def test_distance_map_is_the_transform_squared() -> None:
    from scipy import ndimage

    rng = np.random.default_rng(12)
    for _ in range(4):
        free = rng.random((60, 45)) < rng.uniform(0.6, 0.97)
        d = distance_map(free)
        dist, (ir, ic) = ndimage.distance_transform_edt(np.pad(free, 1), return_indices=True)
        assert np.array_equal(d.dist2, np.rint(dist * dist).astype(np.int64)[1:-1, 1:-1])
        assert np.array_equal(d.obst_r, ir[1:-1, 1:-1] - 1) and d.obst_r.dtype == np.int32


def test_a_map_saved_loads_as_it_was(tmp_path: Path) -> None:
    from pyengine.topo.grid import save_map

    cells = np.random.default_rng(13).integers(0, 3, (30, 40)).astype(np.uint8)
    grid = OccupancyGrid(cells, 0.025, (-3.5, 12.25, 0.5))
    path = save_map(grid, tmp_path / "m.yaml")
    back = load_map(path)
    assert np.array_equal(back.cells, cells)
    assert (back.resolution, back.origin) == (0.025, (-3.5, 12.25, 0.5))
    assert not list(tmp_path.glob("*.tmp"))
