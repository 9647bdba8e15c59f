"""Synthetic floor plans with exact ground truth.

:func:`generate_floor_plan` draws a building as an occupancy grid: rectangular
rooms from a binary space partition of the interior (optionally around a
corridor), walls of a given thickness, doors between adjacent rooms so that
every room is reachable, and optionally furniture and unknown space outside
the outer wall. Because the plan is drawn, its segmentation is known exactly:
the :class:`FloorPlan` carries the room label image, the doors, the room names
and household objects placed in the rooms.

:func:`save_floor_plan` writes a plan in the format of the room segmentation
benchmark (``../shared/maps/README.md``): the map, the furnished map and the
ground-truth segmentation as PNGs, ROS map_server YAML files and the room names.

Examples
--------
>>> plan = generate_floor_plan(3, rows=200, cols=300)
>>> plan.grid.shape
(200, 300)
>>> "corridor" in plan.names.values()
True
>>> all(len(d.rooms) == 2 for d in plan.doors)
True
"""
from __future__ import annotations

import json
import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from .grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid, grey_image, map_yaml

__all__ = ["Door", "PlacedObject", "FloorPlan", "ROOM_OBJECTS", "MIN_ROOM_SIDE",
           "generate_floor_plan", "save_floor_plan"]

log = logging.getLogger(__name__)

MIN_ROOM_SIDE = 2.5
"""Shortest side of a room other than the corridor, in metres."""

ROOM_OBJECTS: dict[str, tuple[str, ...]] = {
    "kitchen": ("fridge", "oven", "sink"),
    "bathroom": ("toilet", "shower"),
    "bedroom": ("bed", "wardrobe"),
    "living_room": ("sofa", "tv"),
    "office": ("desk", "computer"),
    "hall": (),
    "corridor": (),
}
"""The object classes placed in each room type."""

_CORRIDOR_WIDTH = (1.2, 2.0)      # metres
_ROOM_AREA = (16.0, 28.0)         # metres², mean room area when the count is not given
_OUTSIDE_MARGIN = (0.1, 1.0)      # metres between the image border and the outer wall
_DOOR_CLEARANCE = 0.8             # metres kept free of furniture in front of a door
_DOOR_SIDE_CLEARANCE = 0.3        # metres kept free beside a door
_DOOR_CORNER = 0.2                # metres at least between a door and a wall junction
_CLUTTER_COVER = 0.35             # fraction of a room covered by furniture at clutter=1
_MIN_ROOM_CELLS = 11              # so that every room has more than 100 cells
_LAYOUT_ATTEMPTS = 8

# room types in the order they are handed out, then cycled
_FIRST_TYPES = ("living_room", "kitchen", "bathroom", "bedroom", "office", "bedroom", "hall")
_MORE_TYPES = ("office", "bedroom", "bathroom", "office", "kitchen", "bedroom", "living_room", "hall")
_TYPICAL_AREA = {"living_room": 28.0, "kitchen": 14.0, "bedroom": 15.0, "office": 13.0,
                 "hall": 9.0, "bathroom": 7.0}

_GREY_FREE, _GREY_OCCUPIED = 255, 0


@dataclass(frozen=True, eq=False)
class Door:
    """An opening in the wall between two rooms.

    Attributes
    ----------
    rooms : tuple of int
        The ids of the two rooms it joins, smaller first.
    cells : ndarray of int, shape (K, 2)
        The ``(row, col)`` cells of the opening (the wall's thickness times the
        door's width); free in the map, 0 in the room label image.
    width : float
        The clear width of the opening in metres.
    centre : tuple of float
        ``(row, col)`` of the opening's centre, in cells.
    """

    rooms: tuple[int, int]
    cells: np.ndarray
    width: float
    centre: tuple[float, float]


@dataclass(frozen=True)
class PlacedObject:
    """A household object in a room.

    Attributes
    ----------
    name : str
        Unique name, the class and a number (``fridge_1``).
    cls : str
        The object class (``fridge``, ``bed``, ...), see :data:`ROOM_OBJECTS`.
    cell : tuple of int
        ``(row, col)`` of a free cell of the room in the furnished grid.
    room : int
        The id of the room.
    """

    name: str
    cls: str
    cell: tuple[int, int]
    room: int


@dataclass(frozen=True, eq=False)
class FloorPlan:
    """A synthetic floor plan and its exact ground truth.

    Attributes
    ----------
    grid : OccupancyGrid
        The plan with furniture drawn in (the same as `empty` without clutter).
    empty : OccupancyGrid
        The plan without furniture.
    rooms : ndarray of int32, shape (H, W)
        Room label image: 1..N for the rooms, 0 for walls, outside and the
        door openings. The rooms together with the door cells are exactly the
        free cells of `empty`.
    names : dict of int to str
        Room id to a unique household name (``kitchen``, ``bedroom_2``, ...).
    doors : list of Door
        The openings between rooms.
    objects : list of PlacedObject
        Household objects typical of each room's type.
    """

    grid: OccupancyGrid
    empty: OccupancyGrid
    rooms: np.ndarray
    names: dict[int, str]
    doors: list[Door]
    objects: list[PlacedObject]

    @property
    def room_ids(self) -> list[int]:
        """The room ids, ascending."""
        return sorted(self.names)

    def room_type(self, room: int) -> str:
        """The type of a room: its name without the ``_2`` suffix."""
        return _type_of(self.names[room])


@dataclass(frozen=True)
class _Rect:
    """Cells ``[r0, r1) x [c0, c1)``."""

    r0: int
    c0: int
    r1: int
    c1: int

    @property
    def height(self) -> int:
        return self.r1 - self.r0

    @property
    def width(self) -> int:
        return self.c1 - self.c0

    @property
    def area(self) -> int:
        return self.height * self.width

    @property
    def slices(self) -> tuple[slice, slice]:
        return slice(self.r0, self.r1), slice(self.c0, self.c1)


@dataclass(frozen=True)
class _Wall:
    """A stretch of wall shared by rooms ``a`` and ``b`` (indices into the room list).

    ``axis`` 0: a horizontal wall occupying rows ``[w0, w1)``, shared over
    columns ``[o0, o1)``; axis 1: a vertical wall in columns ``[w0, w1)``,
    shared over rows ``[o0, o1)``.
    """

    a: int
    b: int
    axis: int
    w0: int
    w1: int
    o0: int
    o1: int


def _type_of(name: str) -> str:
    """A room's type from its name: ``bedroom_2`` -> ``bedroom``."""
    base, _, tail = name.rpartition("_")
    return base if base and tail.isdigit() else name


def _cells(metres: float, resolution: float, least: int = 1) -> int:
    """A length in whole cells (rounded, at least `least`)."""
    return max(least, int(round(metres / resolution + 1e-9)))


# ----------------------------------------------------------------------------- layout

def _split(rect: _Rect, rng: np.random.Generator, side: int, wall: int,
           tight: bool = False) -> tuple[_Rect, _Rect] | None:
    """Cut a rectangle in two by a wall, both parts at least `side` cells; None if impossible.

    `tight` cuts the longer side as evenly as whole rooms allow, to fit many rooms.
    """
    can_rows = rect.height >= 2 * side + wall
    can_cols = rect.width >= 2 * side + wall
    if not (can_rows or can_cols):
        return None
    if can_rows and can_cols and tight:
        cut_rows = rect.height >= rect.width
    elif can_rows and can_cols:
        ratio = rect.height / rect.width
        p_rows = 0.9 if ratio > 1.25 else 0.1 if ratio < 0.8 else 0.5
        cut_rows = bool(rng.random() < p_rows)
    else:
        cut_rows = can_rows
    length = rect.height if cut_rows else rect.width
    lo, hi = side, length - wall - side
    mid_lo, mid_hi = max(lo, int(0.3 * length)), min(hi, int(0.7 * length) - wall)
    if tight:
        # parts that are whole multiples of a room plus its wall leave nothing over
        unit = side + wall
        whole = (length + wall) // unit
        s = (whole // 2) * unit - wall if whole >= 2 else lo
        s = min(max(s, lo), hi)
    else:
        if mid_lo <= mid_hi:
            lo, hi = mid_lo, mid_hi
        s = int(rng.integers(lo, hi + 1))
    if cut_rows:
        return (_Rect(rect.r0, rect.c0, rect.r0 + s, rect.c1),
                _Rect(rect.r0 + s + wall, rect.c0, rect.r1, rect.c1))
    return (_Rect(rect.r0, rect.c0, rect.r1, rect.c0 + s),
            _Rect(rect.r0, rect.c0 + s + wall, rect.r1, rect.c1))


def _partition(leaves: list[_Rect], target: int, rng: np.random.Generator, side: int,
               wall: int, tight: bool = False) -> list[_Rect]:
    """Split leaves (larger ones more likely) until there are `target` or none can be split.

    `tight` always splits the largest leaf, evenly.
    """
    leaves = list(leaves)
    while len(leaves) < target:
        splittable = [i for i, r in enumerate(leaves)
                      if r.height >= 2 * side + wall or r.width >= 2 * side + wall]
        if not splittable:
            break
        weights = np.array([float(leaves[i].area) ** 2 for i in splittable])
        if tight:
            i = splittable[int(np.argmax(weights))]
        else:
            i = splittable[int(rng.choice(len(splittable), p=weights / weights.sum()))]
        parts = _split(leaves[i], rng, side, wall, tight)
        assert parts is not None
        leaves[i:i + 1] = list(parts)
    return leaves


def _shared_walls(rects: list[_Rect], wall: int, least: int) -> list[_Wall]:
    """The walls of thickness `wall` shared by two rooms over at least `least` cells."""
    walls = []
    for i, a in enumerate(rects):
        for j in range(i + 1, len(rects)):
            b = rects[j]
            for top, bottom in ((a, b), (b, a)):
                if top.r1 + wall == bottom.r0:
                    o0, o1 = max(top.c0, bottom.c0), min(top.c1, bottom.c1)
                    if o1 - o0 >= least:
                        walls.append(_Wall(i, j, 0, top.r1, bottom.r0, o0, o1))
                if top.c1 + wall == bottom.c0:
                    o0, o1 = max(top.r0, bottom.r0), min(top.r1, bottom.r1)
                    if o1 - o0 >= least:
                        walls.append(_Wall(i, j, 1, top.c1, bottom.c0, o0, o1))
    return walls


def _connected(n: int, edges: list[tuple[int, int]]) -> bool:
    """Whether the graph on nodes ``0..n-1`` is connected."""
    if n <= 1:
        return True
    adj: dict[int, list[int]] = {i: [] for i in range(n)}
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    seen, todo = {0}, [0]
    while todo:
        for m in adj[todo.pop()]:
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return len(seen) == n


def _touches(rect: _Rect, inner: _Rect) -> tuple[bool, bool, bool, bool]:
    """Whether `rect` reaches the top, bottom, left, right edge of `inner`."""
    return rect.r0 == inner.r0, rect.r1 == inner.r1, rect.c0 == inner.c0, rect.c1 == inner.c1


def _near(a: _Rect, b: _Rect, gap: int) -> bool:
    """Whether two rectangles are within `gap` cells of each other (corners included)."""
    return (a.r0 - gap < b.r1 and b.r0 < a.r1 + gap and
            a.c0 - gap < b.c1 and b.c0 < a.c1 + gap)


def _cut_corners(rects: list[_Rect], keep: set[int], k: int, inner: _Rect, wall: int,
                 least: int, rng: np.random.Generator) -> tuple[list[_Rect], list[_Rect]]:
    """Remove up to `k` corner rooms (never those in `keep`) so the building is not a rectangle.

    Returns the rooms left and the rooms removed. A room is removed only if the
    others stay connected by shared walls and it is not next to another removed
    room (which would leave a free-standing wall outside).
    """
    removed: list[_Rect] = []
    for _ in range(k):
        candidates = []
        for i, r in enumerate(rects):
            top, bottom, left, right = _touches(r, inner)
            if i in keep or (top == bottom) or (left == right):
                continue
            if any(_near(r, q, wall + 1) for q in removed):
                continue
            candidates.append(i)
        rng.shuffle(candidates)
        for i in candidates:
            rest = rects[:i] + rects[i + 1:]
            walls = _shared_walls(rest, wall, least)
            if _connected(len(rest), [(w.a, w.b) for w in walls]):
                removed.append(rects[i])
                keep = {j - (j > i) for j in keep}
                rects = rest
                break
        else:
            break
    return rects, removed


def _layout(rng: np.random.Generator, rows: int, cols: int, wall: int, side: int,
            corridor: bool, corridor_width: tuple[int, int], rooms: int | None,
            resolution: float, door_least: int,
            tight: bool = False) -> tuple[_Rect, _Rect, list[_Rect], int | None, list[_Rect]]:
    """The outer wall, the interior, the room rectangles, the corridor's index and the cut corners.

    Returns no rooms when the partition falls short of `rooms`; `tight` packs
    rooms as densely as it can (and cuts no corners).
    """
    def margin(length: int, need: int) -> tuple[int, int]:
        room = max(0, length - 2 * wall - need)
        hi = min(_cells(_OUTSIDE_MARGIN[1], resolution, 0), room // 2)
        lo = min(_cells(_OUTSIDE_MARGIN[0], resolution, 0), hi)
        return int(rng.integers(lo, hi + 1)), int(rng.integers(lo, hi + 1))

    need = side if not corridor else 2 * side + corridor_width[0] + 2 * wall
    # the corridor runs along the longer side, so only that needs the extra depth
    need_r = need if (corridor and rows <= cols) else side
    need_c = need if (corridor and rows > cols) else side
    top, bottom = margin(rows, need_r)
    left, right = margin(cols, need_c)
    outer = _Rect(top, left, rows - bottom, cols - right)
    inner = _Rect(outer.r0 + wall, outer.c0 + wall, outer.r1 - wall, outer.c1 - wall)
    if inner.height < side or inner.width < side:
        raise ValueError(f"a {rows}x{cols} grid at {resolution} m/cell is too small for a room "
                         f"of {side} cells a side inside walls of {wall} cells")

    fixed: list[_Rect] = []
    if corridor:
        along_cols = inner.width >= inner.height
        depth = inner.height if along_cols else inner.width
        cw = int(rng.integers(corridor_width[0], corridor_width[1] + 1))
        cw = min(cw, depth - 2 * side - 2 * wall)
        if cw < corridor_width[0]:
            raise ValueError(f"a {rows}x{cols} grid is too small for a corridor between two rows of rooms")
        lo, hi = side, depth - cw - 2 * wall - side
        mid_lo, mid_hi = max(lo, int(0.25 * depth)), min(hi, int(0.75 * depth) - cw)
        if mid_lo <= mid_hi:
            lo, hi = mid_lo, mid_hi
        s = int(rng.integers(lo, hi + 1))
        if along_cols:
            a = _Rect(inner.r0, inner.c0, inner.r0 + s, inner.c1)
            cor = _Rect(a.r1 + wall, inner.c0, a.r1 + wall + cw, inner.c1)
            b = _Rect(cor.r1 + wall, inner.c0, inner.r1, inner.c1)
        else:
            a = _Rect(inner.r0, inner.c0, inner.r1, inner.c0 + s)
            cor = _Rect(inner.r0, a.c1 + wall, inner.r1, a.c1 + wall + cw)
            b = _Rect(inner.r0, cor.c1 + wall, inner.r1, inner.c1)
        fixed, leaves = [cor], [a, b]
    else:
        leaves = [inner]

    if rooms is None:
        area = sum(r.area for r in leaves) * resolution ** 2
        wanted = max(len(leaves), int(round(area / rng.uniform(*_ROOM_AREA))))
    else:
        wanted = rooms - len(fixed)
        if wanted < len(leaves):
            raise ValueError(f"a plan with a corridor has at least {len(leaves) + 1} rooms, not {rooms}")
    # split a few rooms more than wanted and cut as many off the corners
    extra = int(rng.integers(0, 3)) if wanted + len(fixed) >= 6 and not tight else 0
    parts = _partition(leaves, wanted + extra, rng, side, wall, tight)
    if len(parts) < wanted:
        return outer, inner, [], None, []
    cuts = len(parts) - wanted if rooms is not None else extra
    rects, removed = _cut_corners(fixed + parts, {0} if fixed else set(), cuts, inner, wall,
                                  door_least, rng)
    if rooms is not None and len(rects) != rooms:   # too few corners could go: no cuts then
        parts = _partition(leaves, wanted, rng, side, wall, tight)
        if len(parts) < wanted:
            return outer, inner, [], None, []
        rects, removed = fixed + parts, []
    order = sorted(range(len(rects)), key=lambda i: (rects[i].r0, rects[i].c0))
    cor_index = order.index(0) if fixed else None
    return outer, inner, [rects[i] for i in order], cor_index, removed


def _building_mask(shape: tuple[int, int], outer: _Rect, inner: _Rect, removed: list[_Rect]) -> np.ndarray:
    """True inside the outer wall (walls included), with the cut corners taken out."""
    inside = np.zeros(shape, bool)
    inside[outer.slices] = True
    for r in removed:
        top, bottom, left, right = _touches(r, inner)
        cut = _Rect(outer.r0 if top else r.r0, outer.c0 if left else r.c0,
                    outer.r1 if bottom else r.r1, outer.c1 if right else r.c1)
        inside[cut.slices] = False
    return inside


def _door_plan(rng: np.random.Generator, n: int, walls: list[_Wall], cor: int | None) -> list[_Wall]:
    """The walls that get a door: a random spanning tree (corridor doors preferred) and a few more."""
    weights = rng.random(len(walls))
    if cor is not None:
        weights -= np.array([1.0 if cor in (w.a, w.b) else 0.0 for w in walls])
    parent = list(range(n))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    chosen, rest = [], []
    for k in np.argsort(weights, kind="stable"):
        w = walls[int(k)]
        ra, rb = find(w.a), find(w.b)
        if ra != rb:
            parent[ra] = rb
            chosen.append(w)
        else:
            rest.append(w)
    if rest:
        n_extra = min(len(rest), int(rng.integers(0, n // 5 + 2)))
        for k in rng.choice(len(rest), size=n_extra, replace=False):
            chosen.append(rest[int(k)])
    return chosen


def _cut_door(rng: np.random.Generator, w: _Wall, widths: tuple[int, int], corner: int) -> _Rect:
    """The opening of a door in a shared wall, away from the wall's ends."""
    room = w.o1 - w.o0 - 2 * corner
    width = int(rng.integers(widths[0], min(widths[1], room) + 1))
    p = int(rng.integers(w.o0 + corner, w.o1 - corner - width + 1))
    if w.axis == 0:
        return _Rect(w.w0, p, w.w1, p + width)
    return _Rect(p, w.w0, p + width, w.w1)


def _names(rng: np.random.Generator, rects: list[_Rect], cor: int | None) -> dict[int, str]:
    """Room id -> unique household name; bigger types go to bigger rooms."""
    others = [i for i in range(len(rects)) if i != cor]
    types = [(_FIRST_TYPES + _MORE_TYPES * len(others))[k] for k in range(len(others))]
    types.sort(key=lambda t: -_TYPICAL_AREA[t] * rng.uniform(0.75, 1.33))
    by_area = sorted(others, key=lambda i: (-rects[i].area, i))
    kind = dict(zip(by_area, types))
    if cor is not None:
        kind[cor] = "corridor"
    names, count = {}, dict.fromkeys(ROOM_OBJECTS, 0)
    for i in range(len(rects)):
        t = kind[i]
        count[t] += 1
        names[i + 1] = t if count[t] == 1 else f"{t}_{count[t]}"
    return names


# ----------------------------------------------------------------------------- furniture

def _piece(rng: np.random.Generator, h: int, w: int, res: float, small: bool) -> np.ndarray | None:
    """A piece of furniture as a mask of an ``h x w`` room: against a wall, free-standing or round."""
    mask = np.zeros((h, w), bool)
    kind = "wall" if small else str(rng.choice(["wall", "wall", "table", "disc"]))
    if kind == "wall":
        length = _cells(rng.uniform(0.5, 1.2) if small else rng.uniform(0.6, 2.2), res)
        depth = _cells(rng.uniform(0.3, 0.5) if small else rng.uniform(0.4, 0.9), res)
        side = int(rng.integers(4))
        along, across = (w, h) if side < 2 else (h, w)
        length, depth = min(length, along), min(depth, across // 3)
        if depth < 1:
            return None
        p = int(rng.integers(0, along - length + 1))
        if side == 0:
            mask[:depth, p:p + length] = True
        elif side == 1:
            mask[h - depth:, p:p + length] = True
        elif side == 2:
            mask[p:p + length, :depth] = True
        else:
            mask[p:p + length, w - depth:] = True
    elif kind == "table":
        th, tw = _cells(rng.uniform(0.6, 1.8), res), _cells(rng.uniform(0.6, 1.2), res)
        if rng.random() < 0.5:
            th, tw = tw, th
        if th >= h or tw >= w:
            return None
        r, c = int(rng.integers(0, h - th + 1)), int(rng.integers(0, w - tw + 1))
        mask[r:r + th, c:c + tw] = True
    else:
        rad = rng.uniform(0.15, 0.5) / res
        if 2 * rad + 1 >= min(h, w):
            return None
        cr, cc = rng.uniform(rad, h - 1 - rad), rng.uniform(rad, w - 1 - rad)
        rr, qq = np.ogrid[:h, :w]
        mask = (rr - cr) ** 2 + (qq - cc) ** 2 <= rad ** 2
    return mask


def _keep_clear(shape: tuple[int, int], openings: list[tuple[int, _Rect]], clear: int,
                side_clear: int) -> np.ndarray:
    """Cells in front of and beside every door opening, kept free of furniture.

    `openings` pairs each opening with the axis of its wall (0 horizontal, 1 vertical).
    """
    keep = np.zeros(shape, bool)
    for axis, d in openings:
        along_r, along_c = (clear, side_clear) if axis == 0 else (side_clear, clear)
        keep[max(0, d.r0 - along_r):d.r1 + along_r, max(0, d.c0 - along_c):d.c1 + along_c] = True
    return keep


def _furnish(rng: np.random.Generator, free: np.ndarray, rects: list[_Rect], cor: int | None,
             keep: np.ndarray, clutter: float, res: float) -> int:
    """Draw furniture into `free` (in place) room by room; returns the number of pieces.

    A piece is kept only if it stays off the cells in `keep` and the room's
    free space stays one 4-connected region.
    """
    placed = 0
    four = ndimage.generate_binary_structure(2, 1)
    for i, rect in enumerate(rects):
        small = i == cor
        target = clutter * _CLUTTER_COVER * rect.area * (0.3 if small else 1.0)
        room_free = free[rect.slices].copy()
        room_keep = keep[rect.slices]
        covered, tries = 0, 0
        limit = 12 + int(40 * clutter)
        while covered < target and tries < limit:
            tries += 1
            mask = _piece(rng, rect.height, rect.width, res, small)
            if mask is None or (mask & room_keep).any():
                continue
            trial = room_free & ~mask
            _, n = ndimage.label(trial, structure=four)
            if n != 1:
                continue
            covered += int((room_free & mask).sum())
            room_free = trial
            placed += 1
        free[rect.slices] = room_free
    return placed


def _place_objects(rng: np.random.Generator, free: np.ndarray, labels: np.ndarray,
                   names: dict[int, str], types: dict[int, str], res: float) -> list[PlacedObject]:
    """Objects typical of each room on free cells of the room, away from obstacles where possible."""
    objects: list[PlacedObject] = []
    count: dict[str, int] = {}
    want = _cells(0.4, res)
    boxes = ndimage.find_objects(labels)
    for room in sorted(names):
        classes = ROOM_OBJECTS.get(types[room], ())
        if not classes:
            continue
        box = boxes[room - 1]
        r0, c0 = box[0].start, box[1].start
        room_free = (labels[box] == room) & free[box]
        dist = ndimage.distance_transform_edt(np.pad(room_free, 1))[1:-1, 1:-1]
        for cls in classes:
            ok = dist >= min(want, dist.max())
            cand = np.argwhere(ok & room_free)
            r, c = cand[int(rng.integers(len(cand)))]
            dist[max(0, r - want):r + want + 1, max(0, c - want):c + want + 1] = 0.0
            count[cls] = count.get(cls, 0) + 1
            objects.append(PlacedObject(f"{cls}_{count[cls]}", cls, (int(r + r0), int(c + c0)), room))
    return objects


# ----------------------------------------------------------------------------- public

def generate_floor_plan(seed: int = 0, *, rows: int = 400, cols: int = 600, resolution: float = 0.05,
                        rooms: int | None = None, corridor: bool = True,
                        door_width: tuple[float, float] = (0.8, 1.6), wall: float = 0.15,
                        clutter: float = 0.0, unknown_outside: bool = False) -> FloorPlan:
    """Draw a synthetic floor plan with its exact segmentation.

    Parameters
    ----------
    seed : int
        The same seed (with the same other arguments) gives the same plan.
        The layout does not depend on `clutter` or `unknown_outside`, so plans
        that differ only in those have the same rooms and doors.
    rows, cols : int
        Size of the grid in cells.
    resolution : float
        Metres per cell.
    rooms : int or None
        Number of rooms, the corridor included; None picks one from the
        building's area (a room of about 16-28 m² on average).
    corridor : bool
        Lay a corridor (a room named ``corridor``, 1.2-2.0 m wide) along the
        building with rooms on both sides.
    door_width : tuple of float
        Range of the doors' clear widths in metres; each door draws its own.
    wall : float
        Wall thickness in metres (at least one cell).
    clutter : float
        0..1, how much furniture to draw into `grid` (0: none; 1: about a
        third of each room). Furniture stays clear of doors and never cuts a
        room's free space in two.
    unknown_outside : bool
        Make everything outside the outer wall unknown rather than occupied,
        as in scanned maps.

    Returns
    -------
    FloorPlan

    Raises
    ------
    ValueError
        Bad arguments, or a grid too small for the rooms asked for (rooms are
        at least :data:`MIN_ROOM_SIDE` metres a side).
    """
    if rows <= 0 or cols <= 0:
        raise ValueError(f"the grid needs positive rows and cols, not {rows}x{cols}")
    if not resolution > 0:
        raise ValueError(f"resolution must be positive, not {resolution}")
    if not 0.0 <= clutter <= 1.0:
        raise ValueError(f"clutter is between 0 and 1, not {clutter}")
    if not 0 < door_width[0] <= door_width[1]:
        raise ValueError(f"door_width must be (low, high) with 0 < low <= high, not {door_width}")
    if not wall > 0:
        raise ValueError(f"wall thickness must be positive, not {wall}")
    if rooms is not None and rooms < 1:
        raise ValueError(f"a plan has at least one room, not {rooms}")

    t = _cells(wall, resolution)
    widths = (_cells(door_width[0], resolution), _cells(door_width[1], resolution))
    corner = max(t, _cells(_DOOR_CORNER, resolution))
    side = max(_cells(MIN_ROOM_SIDE, resolution), _MIN_ROOM_CELLS, widths[1] + 2 * corner)
    cw = (_cells(_CORRIDOR_WIDTH[0], resolution, 3), _cells(_CORRIDOR_WIDTH[1], resolution, 3))
    least = widths[0] + 2 * corner  # a shared wall this long takes a door

    layout_rng, furniture_rng, object_rng = np.random.default_rng(seed).spawn(3)
    for attempt in range(_LAYOUT_ATTEMPTS):
        outer, inner, rects, cor, removed = _layout(layout_rng, rows, cols, t, side, corridor, cw,
                                                    rooms, resolution, least,
                                                    tight=attempt == _LAYOUT_ATTEMPTS - 1)
        if rects:
            break
    else:
        raise ValueError(f"cannot fit {rooms} rooms of at least {MIN_ROOM_SIDE} m a side "
                         f"into a {rows}x{cols} grid at {resolution} m/cell")

    walls = _shared_walls(rects, t, least)
    if not _connected(len(rects), [(w.a, w.b) for w in walls]):  # the partition guarantees it
        raise RuntimeError(f"floor plan seed {seed}: rooms not connected by shared walls")
    openings = [(w, _cut_door(layout_rng, w, widths, corner))
                for w in _door_plan(layout_rng, len(rects), walls, cor)]
    names = _names(layout_rng, rects, cor)

    shape = (rows, cols)
    labels = np.zeros(shape, np.int32)
    for i, r in enumerate(rects):
        labels[r.slices] = i + 1
    free = labels > 0
    doors = []
    for w, d in openings:
        free[d.slices] = True
        rr, cc = np.mgrid[d.slices]
        cells = np.stack([rr.ravel(), cc.ravel()], axis=1).astype(np.int64)
        width = (d.width if w.axis == 0 else d.height) * resolution
        centre = ((d.r0 + d.r1 - 1) / 2.0, (d.c0 + d.c1 - 1) / 2.0)
        doors.append(Door((w.a + 1, w.b + 1), cells, float(width), centre))
    doors.sort(key=lambda d: d.rooms)

    outside = ~_building_mask(shape, outer, inner, removed)
    base = np.full(shape, OCCUPIED, np.uint8)
    base[outside] = UNKNOWN if unknown_outside else OCCUPIED
    empty_cells = base.copy()
    empty_cells[free] = FREE

    furnished = free.copy()
    n_pieces = 0
    if clutter > 0:
        keep = _keep_clear(shape, [(w.axis, d) for w, d in openings], _cells(_DOOR_CLEARANCE, resolution),
                           _cells(_DOOR_SIDE_CLEARANCE, resolution))
        n_pieces = _furnish(furniture_rng, furnished, rects, cor, keep, clutter, resolution)
    grid_cells = base.copy()
    grid_cells[furnished] = FREE

    types = {k: _type_of(v) for k, v in names.items()}
    objects = _place_objects(object_rng, furnished, labels, names, types, resolution)

    origin = (0.0, 0.0, 0.0)
    plan = FloorPlan(grid=OccupancyGrid(grid_cells, resolution, origin),
                     empty=OccupancyGrid(empty_cells, resolution, origin),
                     rooms=labels, names=names, doors=doors, objects=objects)
    log.debug("floor plan seed %d: %d rooms, %d doors, %d pieces of furniture, %d objects",
              seed, len(names), len(doors), n_pieces, len(objects))
    return plan


def _write_png(array: np.ndarray, path: Path) -> None:
    from PIL import Image

    Image.fromarray(array, mode="L").save(path)


def _write_yaml(path: Path, image: str, resolution: float) -> None:
    path.write_text(map_yaml(image, resolution, (0.0, 0.0, 0.0)))


def save_floor_plan(plan: FloorPlan, directory: str | os.PathLike[str],
                    name: str = "synthetic") -> dict[str, Path]:
    """Write a plan in the benchmark's format (``../shared/maps/README.md``).

    Parameters
    ----------
    plan : FloorPlan
    directory : path
        Created if missing.
    name : str
        Base name of the files.

    Returns
    -------
    dict of str to Path
        ``map``: ``{name}.png``, the unfurnished map (free 255, occupied 0,
        unknown 205); ``furnitures``: ``{name}_furnitures.png``, the furnished
        map; ``gt_segmentation``: ``{name}_gt_segmentation.png``, room cells
        255 and everything else, door openings included, 0; ``yaml``:
        ``{name}.yaml``, ROS map_server metadata for ``{name}.png``;
        ``furnitures_yaml``: ``{name}_furnitures.yaml``, the same for the
        furnished map; ``labels``: ``{name}_labels.json``, room id -> name.
    """
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = {
        "map": out / f"{name}.png",
        "furnitures": out / f"{name}_furnitures.png",
        "gt_segmentation": out / f"{name}_gt_segmentation.png",
        "yaml": out / f"{name}.yaml",
        "furnitures_yaml": out / f"{name}_furnitures.yaml",
        "labels": out / f"{name}_labels.json",
    }
    _write_png(grey_image(plan.empty.cells), paths["map"])
    _write_png(grey_image(plan.grid.cells), paths["furnitures"])
    gt = np.where(plan.rooms > 0, _GREY_FREE, _GREY_OCCUPIED).astype(np.uint8)
    _write_png(gt, paths["gt_segmentation"])
    _write_yaml(paths["yaml"], paths["map"].name, plan.empty.resolution)
    _write_yaml(paths["furnitures_yaml"], paths["furnitures"].name, plan.grid.resolution)
    paths["labels"].write_text(json.dumps({str(k): v for k, v in sorted(plan.names.items())}, indent=2) + "\n")
    log.debug("saved floor plan %s to %s", name, out)
    return paths
