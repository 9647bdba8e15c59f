"""Stage 3: critical points along the GVD (algorithm 11 of the thesis).

The thinned GVD is split into *chains*: runs of GVD cells between junctions
(three or more GVD neighbours) and ends.  Walking a chain, the clearance
(distance to the nearest obstacle) changes slowly until something such as a
doorway narrows the free space.  Algorithm 11 flags a cell when the change
of clearance is far from the running average; it gives no threshold for
"far".  This module's reading: a cell is *critical* when its clearance is a
local minimum along its chain (the middle of a flat minimum) and the
clearance rises, within ``reach`` clearances, by at least
``max(min_rise, rel_rise * clearance)`` on one side and by ``side_rise`` on
the other.  An empty corridor then has no
critical point in its middle, a doorway has one, and furniture adds some
(stage 5 merges their regions again).

Each critical point carries its *doorway line*: from one nearest obstacle
through the point to the nearest obstacle on the other side, the blue line
of figure 3.3.

Examples
--------
>>> import numpy as np
>>> from pyengine.topo.gvd import distance_map, gvd
>>> free = np.zeros((41, 81), bool)
>>> free[1:40, 1:40] = True; free[1:40, 41:80] = True      # two rooms
>>> free[17:24, 40] = True                                  # a door between them
>>> d = distance_map(free)
>>> cps = critical_points(gvd(free, d), d)
>>> [(p.row, p.col) for p in cps]
[(20, 40)]
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from .gvd import DistanceMap

__all__ = ["CriticalPoint", "Chain", "gvd_chains", "critical_points", "chain_points",
           "points_by_chain", "unique_points", "jamb_points", "jambs_by_tip", "tip_points",
           "jamb_at", "wall_tips", "near_free", "walk_chain", "node_mask", "thickness"]

_EIGHT = np.ones((3, 3), bool)
_OFFSETS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


@dataclass(frozen=True)
class CriticalPoint:
    """A critical (doorway) point with its doorway line.

    Attributes
    ----------
    row, col : int
        The GVD cell.
    clearance : float
        Its distance to the nearest obstacle (half the doorway's width).
    ends : tuple of (row, col)
        The obstacle cells at the two ends of the doorway line.
    kind : str
        ``gvd`` for a narrowing of the GVD's clearance, ``jamb`` for a
        line that continues a wall past its end (:func:`jamb_points`).
    """

    row: int
    col: int
    clearance: float
    ends: tuple[tuple[int, int], tuple[int, int]]
    kind: str = "gvd"

    @property
    def width(self) -> float:
        """Length of the doorway line, in cells."""
        (r1, c1), (r2, c2) = self.ends
        return float(np.hypot(r1 - r2, c1 - c2))


@dataclass(frozen=True)
class Chain:
    """GVD cells in order between two nodes (junction clusters or ends), or
    around a loop without one."""

    cells: np.ndarray          # (K, 2) rows and columns, ends included


def _neighbours(flat: int, w: int) -> list[int]:
    return [flat + dr * w + dc for dr, dc in _OFFSETS]


def node_mask(padded: np.ndarray) -> np.ndarray:
    """The node cells of a skeleton padded by one cell: skeleton cells with
    other than two skeleton neighbours."""
    count = ndimage.convolve(padded.astype(np.uint8), _EIGHT.astype(np.uint8), mode="constant") - padded
    return padded & (count != 2)


def walk_chain(on: Sequence[int], node: Sequence[int], w2: int, start: int, first: int) -> list[int]:
    """The chain from the skeleton cell ``start`` through its neighbour
    ``first``, up to the next node cell (flat indices into the padded
    skeleton ``on``, its node cells ``node``, ``w2`` columns; bytes index
    fastest)."""
    path = [start, first]
    prev, cur = start, first
    # the neighbours in _OFFSETS order, the 4-neighbours first (preferred;
    # then the one continuing the direction), as a stable sort would
    four = (-w2, -1, 1, w2)
    diagonal = (-w2 - 1, -w2 + 1, w2 - 1, w2 + 1)
    while not node[cur]:
        recent = path[-3:]
        nxt = -1
        for d in four:
            n = cur + d
            if on[n] and n != prev and n not in recent:
                nxt = n
                break
        else:
            for d in diagonal:
                n = cur + d
                if on[n] and n != prev and n not in recent:
                    nxt = n
                    break
        if nxt < 0:
            break
        prev, cur = cur, nxt
        if cur == path[0] and not node[cur]:
            break
        path.append(cur)
    return path


def gvd_chains(skeleton: np.ndarray) -> list[Chain]:
    """Split a one-cell-wide skeleton into chains between nodes.

    Nodes are 8-connected clusters of cells with other than two skeleton
    neighbours; a closed loop without nodes gets one at its first cell.
    Each chain is walked from the first of its two ends in raster order (of
    the node cell, then of its neighbour, :data:`_OFFSETS`), so a chain is
    a function of the skeleton around it only, which the updates of
    :mod:`pyengine.topo.update` rely on.
    """
    return [Chain(_unpad(path, skeleton.shape[1] + 2)) for path in _chain_paths(skeleton)]


def _chain_paths(skeleton: np.ndarray) -> list[list[int]]:
    h, w = skeleton.shape
    sk = np.pad(skeleton, 1)
    w2 = w + 2
    node_m = node_mask(sk)
    node_labels, _ = ndimage.label(node_m, structure=_EIGHT)
    nodes = node_labels.ravel()
    node = node_m.ravel().tobytes()
    on = sk.ravel().tobytes()
    visited: set[tuple[int, int]] = set()
    paths: list[list[int]] = []
    node_cells = np.flatnonzero(node_m)
    for start in node_cells.tolist():
        for n in _neighbours(start, w2):
            if not on[n] or nodes[n] == nodes[start]:
                continue
            key = (start, n)
            if key in visited:
                continue
            path = walk_chain(on, node, w2, start, n)
            visited.add(key)
            if len(path) >= 2:
                visited.add((path[-1], path[-2]))
            paths.append(path)
    # loops with no node at all
    seen = np.zeros(sk.size, bool)
    for path in paths:
        seen[path] = True
    seen[node_cells] = True
    for cell in np.flatnonzero(sk.ravel() & ~seen).tolist():
        if seen[cell]:
            continue
        nb = [n for n in _neighbours(cell, w2) if on[n]]
        if not nb:
            continue
        path = walk_chain(on, node, w2, cell, nb[0])
        seen[path] = True
        paths.append(path + [cell])
    return paths


def _unpad(path: list[int], w2: int) -> np.ndarray:
    arr = np.array(path, np.int64)
    return np.stack([arr // w2 - 1, arr % w2 - 1], axis=1)


def critical_points(skeleton: np.ndarray, dmap: DistanceMap, *, min_rise: float = 2.0,
                    rel_rise: float = 0.25, side_rise: float = 0.75, reach: float = 4.0,
                    min_reach: float = 10.0, min_clearance: float = 1.5, end_window: int = 2,
                    chains: list[Chain] | None = None) -> list[CriticalPoint]:
    """The critical points of a GVD, in (row, col) order.

    Parameters
    ----------
    skeleton : ndarray of bool
        The thinned GVD (stage 2).
    dmap : DistanceMap
        The distance map it was computed from.
    min_rise, rel_rise : float
        The clearance must rise by ``max(min_rise, rel_rise * clearance)``
        cells on one side of a critical point ...
    side_rise : float
        ... and by at least this much on the other (a door off a corridor
        barely narrows the corridor's side).
    reach : float
        How far along the chain to look for that rise, in multiples of the
        point's clearance ...
    min_reach : float
        ... and at least this many cells.
    min_clearance : float
        Points closer than this to an obstacle are never critical.
    end_window : int
        A doorway's second end is the farthest-apart nearest obstacle of
        the cells up to this many cells around the point.
    chains : list of Chain, optional
        Precomputed :func:`gvd_chains` of ``skeleton``.
    """
    if chains is None:
        chains = gvd_chains(skeleton)
    dist = _Clearance(dmap.dist2)
    return unique_points(chain_points(chain.cells, dist, dmap, min_rise=min_rise,
                                      rel_rise=rel_rise, side_rise=side_rise, reach=reach,
                                      min_reach=min_reach, min_clearance=min_clearance,
                                      end_window=end_window) for chain in chains)


def points_by_chain(paths: Sequence[list[int]], dmap: DistanceMap, *, min_rise: float,
                    rel_rise: float, side_rise: float, reach: float, min_reach: float,
                    min_clearance: float, end_window: int) -> dict[int, list[CriticalPoint]]:
    """The critical points of each chain, by its number in ``paths``.

    ``paths`` are the chains as :func:`gvd_chains` walks them, each as flat
    cells of the grid padded by one; the other arguments as for
    :func:`critical_points`, which is :func:`unique_points` of the values.
    """
    w2 = dmap.dist2.shape[1] + 2
    dist = _Clearance(dmap.dist2)
    return {cid: chain_points(_unpad(path, w2), dist, dmap, min_rise=min_rise, rel_rise=rel_rise,
                              side_rise=side_rise, reach=reach, min_reach=min_reach,
                              min_clearance=min_clearance, end_window=end_window)
            for cid, path in enumerate(paths)}


def unique_points(groups: Iterable[Iterable[CriticalPoint]]) -> list[CriticalPoint]:
    """One critical point a cell, the last given there, in (row, col) order
    (chains share their end cells, and so may find a point twice)."""
    found: dict[tuple[int, int], CriticalPoint] = {}
    for group in groups:
        for p in group:
            found[(p.row, p.col)] = p
    return [found[k] for k in sorted(found)]


class _Clearance:
    """``sqrt(dist2)`` read at the cells asked for (no array of the grid's size)."""

    def __init__(self, dist2: np.ndarray) -> None:
        self.dist2 = dist2

    def __getitem__(self, at: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        return np.sqrt(self.dist2[at])


def chain_points(cells: np.ndarray, dist: np.ndarray | _Clearance, dmap: DistanceMap, *,
                 min_rise: float,
                 rel_rise: float, side_rise: float, reach: float, min_reach: float,
                 min_clearance: float, end_window: int) -> list[CriticalPoint]:
    """The critical points of one chain's ``cells`` (see :func:`critical_points`)."""
    out: list[CriticalPoint] = []
    if len(cells) < 3:
        return out
    prof = dist[cells[:, 0], cells[:, 1]]
    for i in _minima(prof):
        d = prof[i]
        if d < min_clearance:
            continue
        span = int(max(min_reach, reach * d))
        left = prof[max(0, i - span):i]
        right = prof[i + 1:i + 1 + span]
        if len(left) == 0 or len(right) == 0:
            continue
        need = max(min_rise, rel_rise * d)
        lo, hi = sorted((left.max() - d, right.max() - d))
        if hi >= need and lo >= side_rise:
            r, c = int(cells[i, 0]), int(cells[i, 1])
            out.append(CriticalPoint(r, c, float(d), _doorway_ends(r, c, dmap, end_window)))
    return out


def _minima(prof: np.ndarray) -> list[int]:
    """Indices of local minima (the middle of flat minima), ends excluded."""
    out = []
    n = len(prof)
    i = 1
    while i < n - 1:
        if prof[i] < prof[i - 1]:
            j = i
            while j + 1 < n and prof[j + 1] == prof[i]:
                j += 1
            if j + 1 < n and prof[j + 1] > prof[i]:
                out.append((i + j) // 2)
            i = j + 1
        else:
            i += 1
    return out


def _doorway_ends(r: int, c: int, dmap: DistanceMap,
                  window: int = 2) -> tuple[tuple[int, int], tuple[int, int]]:
    """The nearest obstacle of (r, c) and the farthest-apart nearest obstacle
    of the cells up to ``window`` cells around it."""
    h, w = dmap.dist2.shape
    o1 = (int(dmap.obst_r[r, c]), int(dmap.obst_c[r, c]))
    best, best_d = o1, -1.0
    for dr in range(-window, window + 1):
        for dc in range(-window, window + 1):
            rr, cc = r + dr, c + dc
            if 0 <= rr < h and 0 <= cc < w and dmap.dist2[rr, cc] > 0:
                o = (int(dmap.obst_r[rr, cc]), int(dmap.obst_c[rr, cc]))
                d = (o[0] - o1[0]) ** 2 + (o[1] - o1[1]) ** 2
                if d > best_d:
                    best, best_d = o, d
    return o1, best


def jamb_points(free: np.ndarray, *, max_gap: float = 60.0, max_wall: float = 5.0,
                min_stub: int = 4) -> list[CriticalPoint]:
    """Doorway lines that continue a wall past its end (a door jamb).

    A doorway wider than the corridor it opens to is no narrowing of free
    space, so the GVD shows no critical point there; but the wall it
    interrupts ends in a jamb.  From the end of every thin wall (an end of
    the skeleton of the obstacles, where the wall is at most ``max_wall``
    cells thick and runs straight for ``min_stub`` cells) the wall's
    direction is followed through free space to the next obstacle; a gap of
    at most ``max_gap`` cells is a candidate doorway.

    Returns
    -------
    list of CriticalPoint
        One per gap, in (row, col) order: the point is the gap's middle, the
        clearance half its length, the ends the two obstacle cells it joins.
        Where two tips give the same middle, the later tip's (in raster
        order) is kept.
    """
    from .thinning import thin

    obstacle = ~free
    return tip_points(jambs_by_tip(free, obstacle, thin(obstacle), max_gap=max_gap,
                                   max_wall=max_wall, min_stub=min_stub))


def jambs_by_tip(free: np.ndarray, obstacle: np.ndarray, walls: np.ndarray, *, max_gap: float,
                 max_wall: float, min_stub: int) -> dict[int, tuple[CriticalPoint | None, int]]:
    """:func:`jamb_at` of every wall tip, by the tip's flat index (row times
    the grid's width plus column): :func:`jamb_points` with what it found
    at each tip.  ``obstacle`` is ``~free``, ``walls`` its skeleton."""
    w = free.shape[1]

    def thick(q: tuple[int, int]) -> float:
        return thickness(obstacle, q, max_wall)

    return {r * w + c: jamb_at(r, c, free, walls, thick, max_gap=max_gap, max_wall=max_wall,
                               min_stub=min_stub)
            for r, c in wall_tips(walls, obstacle, max_wall).tolist()}


def tip_points(tips: Mapping[int, tuple[CriticalPoint | None, int]]) -> list[CriticalPoint]:
    """The jamb points of :func:`jambs_by_tip`'s tips, as :func:`jamb_points`
    gives them (of two tips with one middle, the later one's)."""
    return unique_points([tips[t][0]] for t in sorted(tips) if tips[t][0] is not None)


def wall_tips(walls: np.ndarray, obstacle: np.ndarray, max_wall: float) -> np.ndarray:
    """The ends of the walls' skeleton ``walls`` (one skeleton neighbour) at
    most ``max_wall`` from a free cell (``distance_transform_edt(obstacle)
    <= max_wall``), as (K, 2) rows and columns in raster order."""
    count = ndimage.convolve(walls.astype(np.uint8), _EIGHT.astype(np.uint8), mode="constant") - walls
    ends = np.argwhere(walls & (count == 1))
    return ends[near_free(obstacle, ends, max_wall)]


def near_free(obstacle: np.ndarray, cells: np.ndarray, radius: float) -> np.ndarray:
    """For each of ``cells``, whether a free cell (not ``obstacle``) lies
    within Euclidean ``radius`` of it, inside the grid."""
    h, w = obstacle.shape
    k = int(np.floor(radius))
    d = np.arange(-k, k + 1)
    dr, dc = np.repeat(d, len(d)), np.tile(d, len(d))
    near = dr * dr + dc * dc <= radius * radius
    r = cells[:, :1] + dr[near]               # (cells, offsets)
    c = cells[:, 1:2] + dc[near]
    ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
    free = ~obstacle[np.where(ok, r, 0), np.where(ok, c, 0)]
    return (free & ok).any(axis=1)


def thickness(obstacle: np.ndarray, q: tuple[int, int], start: float = 4.0) -> float:
    """The distance of the cell ``q`` to the nearest free cell (not
    ``obstacle``), exactly as ``distance_transform_edt(obstacle)`` gives it
    there, from a window around ``q`` that grows until it holds that cell."""
    h, w = obstacle.shape
    r, c = q
    if not obstacle[r, c]:
        return 0.0
    k = int(start) + 4
    while True:
        r0, r1, c0, c1 = max(r - k, 0), min(r + k + 1, h), max(c - k, 0), min(c + k + 1, w)
        sub = obstacle[r0:r1, c0:c1]
        whole = (r0, r1, c0, c1) == (0, h, 0, w)
        if not sub.all() or whole:
            d = float(ndimage.distance_transform_edt(sub)[r - r0, c - c0])
            # exact when every free cell that near lies in the window
            edge = min(r - r0 if r0 > 0 else k + 1, r1 - 1 - r if r1 < h else k + 1,
                       c - c0 if c0 > 0 else k + 1, c1 - 1 - c if c1 < w else k + 1)
            if d <= edge or whole:
                return d
        k *= 2


def jamb_at(r: int, c: int, free: np.ndarray, walls: np.ndarray,
            thickness: Callable[[tuple[int, int]], float], *, max_gap: float, max_wall: float,
            min_stub: int) -> tuple[CriticalPoint | None, int]:
    """The jamb line from the wall tip (r, c) (see :func:`jamb_points`), or None,
    and how far back along the wall it looked (cells)."""
    h, w = free.shape
    stub = _walk_path(walls, r, c, min_stub)
    if len(stub) <= min_stub:
        return None, min_stub               # a fork or the skeleton's end within the stub
    back = stub[min_stub]
    # the wall's direction where it runs straight: the skeleton of a
    # wall more than a few cells thick bends into a corner at its tip,
    # over about its half thickness (less one cell, the EDT's own)
    skip = int(thickness(back)) - 1
    if skip <= 1:
        skip = 0
    span = max(min_stub, DIRECTION_SPAN)
    looked = skip + span
    path = _walk_path(walls, r, c, skip + span)
    if len(path) <= skip + min_stub:
        return None, looked                 # a fork within the stub
    near, far = path[skip], _straight_end(path, skip, skip + min_stub)
    dr, dc = near[0] - far[0], near[1] - far[1]
    norm = float(np.hypot(dr, dc))
    if norm == 0:
        return None, looked
    dr, dc = dr / norm, dc / norm
    # leave the wall, cross free space, stop at the next obstacle
    t, start, hit = 0.0, None, None
    while t < max_gap + 2 * max_wall + min_stub:
        t += 0.5
        rr, cc = int(round(r + dr * t)), int(round(c + dc * t))
        if not (0 <= rr < h and 0 <= cc < w):
            break
        if free[rr, cc]:
            if start is None:
                start = (rr, cc, t)
        elif start is not None:
            hit = (rr, cc, t)
            break
    if start is None or hit is None:
        return None, looked
    gap = hit[2] - start[2]
    if gap > max_gap or gap < 2:
        return None, looked
    mid = (int(round(r + dr * (start[2] + hit[2]) / 2)), int(round(c + dc * (start[2] + hit[2]) / 2)))
    end0 = (int(round(r + dr * (start[2] - 0.5))), int(round(c + dc * (start[2] - 0.5))))
    if not free[mid]:
        return None, looked
    return CriticalPoint(mid[0], mid[1], gap / 2.0, (end0, (hit[0], hit[1])), "jamb"), looked


DIRECTION_SPAN = 8
"""How far back along a wall's skeleton (cells) :func:`jamb_at` takes the
wall's direction from where the wall runs straight: a digital line of n
cells gives its direction within about atan(1/n), so the stub's own length
at a coarse cell (0.2 m: two cells at 0.1 m, 27 degrees) would slant a jamb
line by a cell every two it crosses."""


def _walk_path(skel: np.ndarray, r: int, c: int, steps: int) -> list[tuple[int, int]]:
    """The skeleton cells from the end (r, c) back up to ``steps`` cells,
    (r, c) first, to the last one before a fork or the skeleton's end."""
    h, w = skel.shape
    path = [(r, c)]
    prev = None
    for _ in range(steps):
        cur = path[-1]
        nxt = [(cur[0] + dr, cur[1] + dc) for dr, dc in _OFFSETS
               if 0 <= cur[0] + dr < h and 0 <= cur[1] + dc < w
               and skel[cur[0] + dr, cur[1] + dc] and (cur[0] + dr, cur[1] + dc) != prev]
        if len(nxt) != 1:
            break
        prev = cur
        path.append(nxt[0])
    return path


def _straight_end(path: list[tuple[int, int]], start: int, least: int) -> tuple[int, int]:
    """The farthest cell of ``path`` (at least index ``least``) such that
    every cell from ``start`` to it lies within one cell of the line from
    ``path[start]`` to it: the end of the straight run of the wall."""
    r0, c0 = path[start]
    best = least
    for k in range(least + 1, len(path)):
        dr, dc = path[k][0] - r0, path[k][1] - c0
        norm = float(np.hypot(dr, dc))
        if norm == 0 or any(abs((q[0] - r0) * dc - (q[1] - c0) * dr) > norm
                            for q in path[start + 1:k]):
            break
        best = k
    return path[best]

