"""Stage 5: merging connected regions with one label (algorithm 13 of the thesis).

Regions that touch and carry the same label become one room; a merged room
keeps every connection of its parts.  Algorithm 13 walks each label's group
pairwise (``r.next``); here the merge is a union-find over the touching
pairs of each label, which reaches the same fixpoint in one pass.

Labels come from one of four places:

- a person's label file (region id to name), as the thesis did
  (:func:`read_label_file`);
- objects seen in the regions and a lookup table such as fridge -> kitchen,
  the thesis's semi-automatic step (:func:`labels_from_objects`);
- the ground truth, for evaluation: each region takes the room it overlaps
  most (:func:`oracle_labels`), which is what hand labels amount to;
- geometry alone (:func:`auto_labels`), which the thesis left to a person:
  two touching regions are one room unless the passage between them is a
  doorway, that is, in a wall and much narrower than the wider of them
  (regions parted only by gaps at furniture are one room unless a gap is
  narrower still), and regions too small to be rooms join the neighbour
  they share most border with.

Examples
--------
>>> import numpy as np
>>> lab = np.array([[1, 1, 2, 2, 3]], np.int32)
>>> rooms = merge_regions(lab, {1: "kitchen", 2: "kitchen", 3: "hall"},
...                       {(1, 2): 2, (2, 3): 1})
>>> rooms.labels.tolist(), rooms.names
([[1, 1, 1, 1, 2]], {1: 'kitchen', 2: 'hall'})
"""
from __future__ import annotations

import heapq
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from .grid import MapError, OccupancyGrid, read_json
from .gvd import DistanceMap
from .regions import Regions

__all__ = ["Rooms", "merge_regions", "read_label_file", "read_objects_file", "labels_from_objects",
           "oracle_labels", "auto_labels", "auto_facts", "DoorFact", "room_labels",
           "region_maxima", "ComponentSizes", "obstacle_sizes", "on_wall", "name_rooms",
           "OBJECT_ROOMS"]

OBJECT_ROOMS: dict[str, str] = {
    "fridge": "kitchen", "oven": "kitchen", "sink": "kitchen", "microwave": "kitchen",
    "dishwasher": "kitchen", "kettle": "kitchen",
    "toilet": "bathroom", "shower": "bathroom", "bathtub": "bathroom",
    "bed": "bedroom", "wardrobe": "bedroom",
    "sofa": "living_room", "tv": "living_room", "couch": "living_room",
    "desk": "office", "computer": "office", "printer": "office",
    "dining_table": "dining_room",
}
"""The default lookup table from object classes to room names."""


@dataclass(frozen=True)
class Rooms:
    """Stage 5: rooms made of merged regions.

    Attributes
    ----------
    labels : ndarray of int32
        Room id of every free cell (1..count), 0 elsewhere.
    names : dict of int to str
        Room id to name (the label the regions shared, or ``room_N``).
    members : dict of int to list of int
        Room id to the stage-4 region ids it is made of.
    """

    labels: np.ndarray
    names: dict[int, str]
    members: dict[int, list[int]]

    @property
    def count(self) -> int:
        """Number of rooms."""
        return len(self.names)

    def room_of_region(self) -> dict[int, int]:
        """Region id to room id."""
        return {r: room for room, regs in self.members.items() for r in regs}


class _UnionFind:
    def __init__(self, items: Iterable[int]) -> None:
        self.parent = {i: i for i in items}

    def find(self, i: int) -> int:
        root = i
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[i] != root:
            self.parent[i], i = root, self.parent[i]
        return root

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[max(ra, rb)] = min(ra, rb)


def merge_regions(region_labels: np.ndarray, labels: Mapping[int, str | None],
                  adjacency: Mapping[tuple[int, int], int], *,
                  count: int | None = None) -> Rooms:
    """Merge touching regions that have the same (non-None) label.

    Parameters
    ----------
    region_labels : ndarray of int
        Stage 4's region ids (0 = none).
    labels : mapping of int to str or None
        A label per region; regions without one stay rooms of their own.
    adjacency : mapping of (int, int) to int
        The touching region pairs (see :meth:`Regions.adjacency`).
    count : int, optional
        The regions are 1..count, every one present (stage 4's are): saves
        looking for them in ``region_labels``.
    """
    ids = (list(range(1, count + 1)) if count is not None
           else [int(i) for i in np.unique(region_labels) if i > 0])
    uf = _UnionFind(ids)
    for a, b in adjacency:
        la, lb = labels.get(a), labels.get(b)
        if la is not None and la == lb:
            uf.union(a, b)
    roots = sorted({uf.find(i) for i in ids})
    room_id = {r: k + 1 for k, r in enumerate(roots)}
    lut = np.zeros((count if count is not None else int(region_labels.max(initial=0))) + 1, np.int32)
    members: dict[int, list[int]] = {}
    for i in ids:
        room = room_id[uf.find(i)]
        lut[i] = room
        members.setdefault(room, []).append(i)
    names: dict[int, str] = {}
    used: dict[str, int] = {}
    for room, regs in sorted(members.items()):
        base = labels.get(regs[0]) or f"room_{room}"
        used[base] = used.get(base, 0) + 1
        names[room] = base if used[base] == 1 else f"{base}_{used[base]}"
    return Rooms(np.take(lut, region_labels), names, members)


def read_label_file(path: str | os.PathLike[str]) -> dict[int, str]:
    """Read a label file: JSON ``{"region id": "name", ...}``.

    Raises
    ------
    MapError
        When the file is missing or is not such a mapping.
    """
    p = Path(path)
    data = read_json(p, "label file")
    if not isinstance(data, dict):
        raise MapError(p, 'a label file maps region ids to names: {"1": "kitchen", ...}')
    out: dict[int, str] = {}
    for key, value in data.items():
        try:
            out[int(key)] = str(value)
        except ValueError:
            raise MapError(p, f"region id {key!r} is not a number") from None
    return out


def read_objects_file(path: str | os.PathLike[str], grid: OccupancyGrid) -> list[tuple[str, tuple[int, int]]]:
    """Read an objects file: JSON ``[{"class": "fridge", "x": 1.2, "y": 3.4}, ...]``.

    Each object gives its position in metres (``x``, ``y``, converted with
    the grid's origin and resolution) or as a cell (``row``, ``col``).

    Returns
    -------
    list of (class, (row, col))
        As :func:`labels_from_objects` takes them.

    Raises
    ------
    MapError
        When the file is missing or an item is not such an object.
    """
    p = Path(path)
    data = read_json(p, "objects file")
    if not isinstance(data, list):
        raise MapError(p, 'an objects file is a list of {"class": ..., "x": ..., "y": ...}')
    out = []
    for i, item in enumerate(data):
        if not isinstance(item, dict) or "class" not in item:
            raise MapError(p, f"item {i} has no 'class'")
        if not ("x" in item and "y" in item) and not ("row" in item and "col" in item):
            raise MapError(p, f"item {i} needs x and y (metres) or row and col")
        try:
            if "x" in item and "y" in item:
                cell = grid.world_to_cell(float(item["x"]), float(item["y"]))
            else:
                cell = (int(item["row"]), int(item["col"]))
        except (TypeError, ValueError):
            raise MapError(p, f"item {i}: x, y, row and col must be numbers") from None
        out.append((str(item["class"]), cell))
    return out


def labels_from_objects(regions: Regions, objects: Iterable[tuple[str, tuple[int, int]]],
                        table: Mapping[str, str] = OBJECT_ROOMS) -> dict[int, str | None]:
    """Label each region by a vote of the objects seen in it.

    Parameters
    ----------
    objects : iterable of (class, (row, col))
        Object classes with the cell they were seen at.
    table : mapping
        Object class to room name; objects of other classes do not vote.
    """
    votes: dict[int, dict[str, int]] = {}
    h, w = regions.labels.shape
    for cls, (r, c) in objects:
        if not (0 <= r < h and 0 <= c < w):
            continue
        region = int(regions.labels[r, c])
        room = table.get(cls)
        if region and room:
            votes.setdefault(region, {}).setdefault(room, 0)
            votes[region][room] += 1
    return {i: (max(v.items(), key=lambda kv: (kv[1], kv[0]))[0] if (v := votes.get(i)) else None)
            for i in range(1, regions.count + 1)}


def oracle_labels(regions: Regions, rooms: np.ndarray) -> dict[int, str | None]:
    """Label each region with the ground-truth room it overlaps most."""
    lab = regions.labels
    both = (lab > 0) & (rooms > 0)
    n, m = regions.count + 1, int(rooms.max(initial=0)) + 1
    overlap = np.bincount(lab[both].astype(np.int64) * m + rooms[both], minlength=n * m).reshape(n, m)
    out: dict[int, str | None] = {}
    for i in range(1, n):
        out[i] = f"gt_{int(overlap[i].argmax())}" if overlap[i].max() > 0 else None
    return out


def auto_labels(regions: Regions, dist: np.ndarray | DistanceMap, *, door_ratio: float = 0.5,
                min_room_area: float = 800.0,
                obstacle_size: np.ndarray | ComponentSizes | None = None,
                min_wall: int = 140, jamb_door: float = 24.0, furniture_ratio: float = 0.2,
                adjacency: Mapping[tuple[int, int], int] | None = None) -> dict[int, str]:
    """Labels from geometry alone: one label per room the geometry suggests.

    The defaults are :class:`~pyengine.topo.pipeline.Parameters`' at the
    benchmark's 0.05 m a cell (lengths and areas here are in cells).

    Parameters
    ----------
    regions : Regions
        Stage 4.
    dist : ndarray of float, or DistanceMap
        The clearance of every cell, or stage 2's distance map (then no
        array of clearances the map's size is made).
    door_ratio : float
        The passage between two touching regions is a doorway when its
        clearance is at most ``door_ratio`` times the larger of the two
        regions' own largest clearances; otherwise the regions are one room.
    min_room_area : float
        Rooms (after the doorway test) smaller than this many cells join
        the neighbour they share the longest border with.
    obstacle_size : ndarray of int or ComponentSizes, optional
        For every obstacle cell, the size of its 8-connected obstacle
        component.  A doorway is in a wall: a line that ends on an obstacle
        of fewer than ``min_wall`` cells (a chair, a small table) is a gap
        at furniture, not a doorway (see ``furniture_ratio``).
    jamb_door : float
        A line that continues a wall across a gap (a ``jamb`` critical
        point) whose clearance is at most this is a doorway whatever the
        widths of the regions: it is how doorways as wide as the room they
        open (cubicles, alcoves) are told from a widening of free space.
    furniture_ratio : float
        Two regions that no doorway line in a wall parts, but lines with an
        end on furniture do, are one room when the narrowest of those lines
        is wider than ``furniture_ratio`` times the larger of the regions'
        largest clearances: furniture stands inside rooms, so a gap beside
        it parts a room only where it is much narrower than the room (a
        desk pushed against a door's jamb).  Narrower, the regions are
        judged as if no line parted them.
    adjacency : optional
        Precomputed :meth:`Regions.adjacency`.
    """
    if regions.count == 0:
        return {}
    if adjacency is None:
        adjacency = regions.adjacency()
    scale, doors = auto_facts(regions, dist, obstacle_size=obstacle_size, min_wall=min_wall)
    return room_labels(regions.count, scale, doors, adjacency, regions.areas,
                       door_ratio=door_ratio, min_room_area=min_room_area, jamb_door=jamb_door,
                       furniture_ratio=furniture_ratio)


DoorFact = tuple[tuple[int, int], float, str, bool]
"""A doorway as :func:`room_labels` takes it: its two regions, its
clearance, its kind, and whether both its ends are on walls."""


def auto_facts(regions: Regions, dist: np.ndarray | DistanceMap, *,
               obstacle_size: np.ndarray | ComponentSizes | None = None,
               min_wall: int = 140) -> tuple[dict[int, float], list[DoorFact]]:
    """What :func:`auto_labels` measures of the regions: each region's
    largest clearance (region id to cells) and the doorways as
    :data:`DoorFact` (arguments as for :func:`auto_labels`).  With
    :func:`room_labels` on them, the same labels as :func:`auto_labels`;
    apart, many thresholds can be tried on one measurement."""
    n = regions.count
    if isinstance(dist, DistanceMap):       # the largest distance is the root of the largest square
        scale = np.sqrt(region_maxima(dist.dist2, regions.labels, n)[1:].astype(float))
    else:
        scale = region_maxima(dist, regions.labels, n)[1:]
    h, w = regions.labels.shape
    doors = []
    for door in regions.doors:
        in_wall = obstacle_size is None or all(on_wall(obstacle_size, end, (h, w), min_wall)
                                               for end in door.point.ends)
        doors.append((door.regions, door.point.clearance, door.point.kind, in_wall))
    return dict(zip(range(1, n + 1), np.asarray(scale, float).tolist())), doors


class ComponentSizes:
    """The size of the component of each cell, looked up from a labelling
    (``labels``) and the sizes of its labels, without an array of the
    grid's size: ``sizes_of[r, c]``."""

    def __init__(self, labels: np.ndarray, sizes: np.ndarray) -> None:
        self.labels = labels
        self.sizes = sizes

    def __getitem__(self, cell: tuple[int, int]) -> int:
        return int(self.sizes[self.labels[cell]])


def obstacle_sizes(obstacle: np.ndarray) -> ComponentSizes:
    """The size of the 8-connected component of every cell of ``obstacle``
    (True where occupied; 0 for a free cell)."""
    labels, _ = ndimage.label(obstacle, structure=np.ones((3, 3), bool))
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    return ComponentSizes(labels, sizes)


def on_wall(obstacle_size: np.ndarray | ComponentSizes, end: tuple[int, int],
            shape: tuple[int, int], min_wall: int) -> bool:
    """Whether a doorway's end is on a wall: outside the grid, or on an
    obstacle component of at least ``min_wall`` cells (``obstacle_size``,
    as :func:`obstacle_sizes` gives it)."""
    r, c = end
    h, w = shape
    return not (0 <= r < h and 0 <= c < w) or int(obstacle_size[r, c]) >= min_wall


def region_maxima(values: np.ndarray, labels: np.ndarray, n: int) -> np.ndarray:
    """The largest of ``values`` in each region 1..n of ``labels``, of their
    dtype (index 0: outside every region; the dtype's least value, -inf for
    floats, for a region without cells)."""
    values = np.asarray(values)
    low = -np.inf if values.dtype.kind == "f" else np.iinfo(values.dtype).min
    out = np.full(n + 1, low, values.dtype)
    np.maximum.at(out, labels.ravel(), values.ravel())
    return out


def room_labels(n: int, scale: Mapping[int, float], doors: Iterable[DoorFact],
                adjacency: Mapping[tuple[int, int], int], areas: np.ndarray, *,
                door_ratio: float, min_room_area: float, jamb_door: float,
                furniture_ratio: float) -> dict[int, str]:
    """:func:`auto_labels` from what it measures: regions 1..n, each one's
    largest clearance ``scale``, the doorways as (regions, clearance, kind,
    whether both ends are on walls), the adjacency and the regions' areas."""
    narrowest: dict[tuple[int, int], float] = {}      # lines in walls
    at_furniture: dict[tuple[int, int], float] = {}   # lines with an end on furniture
    jambs: set[tuple[int, int]] = set()
    for key, clearance, kind, in_wall in doors:
        if not in_wall:
            at_furniture[key] = min(at_furniture.get(key, np.inf), clearance)
            continue
        narrowest[key] = min(narrowest.get(key, np.inf), clearance)
        if kind == "jamb" and clearance <= jamb_door:
            jambs.add(key)
    ids = list(range(1, n + 1))
    uf = _UnionFind(ids)
    for (a, b), border in adjacency.items():
        wider = max(scale[a], scale[b])
        if (a, b) not in narrowest and at_furniture.get((a, b), 0.0) > furniture_ratio * wider:
            uf.union(a, b)                  # parted by furniture alone, and not narrowly
            continue
        # a border with no doorway line across it: its clearance taken as
        # half its length, at about three neighbour pairs a cell of a
        # straight border (Regions.adjacency counts pairs)
        passage = narrowest.get((a, b), border / 6.0)
        if (a, b) not in jambs and passage > door_ratio * wider:
            uf.union(a, b)
    # too small to be a room: join the neighbour with the longest border
    _join_small_rooms(uf, ids, areas, adjacency, min_room_area)
    return {i: f"auto_{uf.find(i)}" for i in ids}


def _join_small_rooms(uf: _UnionFind, ids: list[int], areas: np.ndarray,
                      adjacency: Mapping[tuple[int, int], int], min_room_area: float) -> None:
    """Join every room (a union-find root over ``ids``) smaller than
    ``min_room_area`` cells to the neighbour it shares the longest border
    with, smallest room first (ties: the lower root), again while one is
    left that has a neighbour; of neighbours with equally long borders the
    one met first in ``adjacency``'s order.  A heap of the small rooms and
    each room's border pairs make a join cost its own borders, not the
    whole map's."""
    pairs = list(adjacency.items())
    incident: dict[int, list[int]] = {}
    for k, ((a, b), _) in enumerate(pairs):
        ra, rb = uf.find(a), uf.find(b)
        if ra != rb:
            incident.setdefault(ra, []).append(k)
            incident.setdefault(rb, []).append(k)
    room_area: dict[int, int] = {}
    for i in ids:
        r = uf.find(i)
        room_area[r] = room_area.get(r, 0) + int(areas[i])
    heap = [(a, r) for r, a in room_area.items() if a < min_room_area]
    heapq.heapify(heap)
    while heap:
        area, root = heapq.heappop(heap)
        if uf.find(root) != root or room_area[root] != area:
            continue                        # joined since, or grown
        borders: dict[int, int] = {}
        for k in sorted(incident.get(root, ())):
            (a, b), length = pairs[k]
            ra, rb = uf.find(a), uf.find(b)
            if ra != rb:
                other = rb if ra == root else ra
                borders[other] = borders.get(other, 0) + length
        if not borders:
            continue                        # no neighbour, now or later
        other = max(borders.items(), key=lambda kv: kv[1])[0]
        uf.union(root, other)
        kept, gone = min(root, other), max(root, other)
        room_area[kept] += room_area.pop(gone)
        incident[kept] = incident.get(kept, []) + incident.pop(gone, [])
        if room_area[kept] < min_room_area:
            heapq.heappush(heap, (room_area[kept], kept))


def name_rooms(rooms: Rooms, objects: Iterable[tuple[str, tuple[int, int]]],
               table: Mapping[str, str] = OBJECT_ROOMS) -> Rooms:
    """Name rooms (of any merge) by a vote of the objects seen in them.

    Rooms without a voting object keep their names; a name given twice gets
    a suffix (``kitchen_2``).
    """
    votes: dict[int, dict[str, int]] = {}
    h, w = rooms.labels.shape
    for cls, (r, c) in objects:
        if 0 <= r < h and 0 <= c < w and rooms.labels[r, c] and cls in table:
            v = votes.setdefault(int(rooms.labels[r, c]), {})
            v[table[cls]] = v.get(table[cls], 0) + 1
    names: dict[int, str] = {}
    used: dict[str, int] = {}
    for room in sorted(rooms.names):
        base = (max(votes[room].items(), key=lambda kv: (kv[1], kv[0]))[0]
                if room in votes else rooms.names[room])
        used[base] = used.get(base, 0) + 1
        names[room] = base if used[base] == 1 else f"{base}_{used[base]}"
    return Rooms(rooms.labels, names, rooms.members)
