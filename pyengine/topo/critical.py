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

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from .gvd import DistanceMap

__all__ = ["CriticalPoint", "Chain", "gvd_chains", "critical_points", "jamb_points"]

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
    """GVD cells in order between two nodes (junction clusters or ends)."""

    cells: np.ndarray          # (K, 2) rows and columns, ends included
    start_node: int
    end_node: int


def _neighbours(flat: int, w: int) -> list[int]:
    r, c = divmod(flat, w)
    return [(r + dr) * w + (c + dc) for dr, dc in _OFFSETS]


def gvd_chains(skeleton: np.ndarray) -> list[Chain]:
    """Split a one-cell-wide skeleton into chains between nodes.

    Nodes are 8-connected clusters of cells with other than two skeleton
    neighbours; a closed loop without nodes gets one at its first cell.
    """
    h, w = skeleton.shape
    sk = np.pad(skeleton, 1)
    w2 = w + 2
    count = ndimage.convolve(sk.astype(np.uint8), _EIGHT.astype(np.uint8), mode="constant") - sk
    node_mask = sk & (count != 2)
    node_labels, _ = ndimage.label(node_mask, structure=_EIGHT)
    nodes = node_labels.ravel()
    on = sk.ravel()
    visited: set[tuple[int, int]] = set()
    chains: list[Chain] = []

    def walk(start: int, first: int) -> list[int]:
        path = [start, first]
        prev, cur = start, first
        while nodes[cur] == 0:
            nxt = [n for n in _neighbours(cur, w2) if on[n] and n != prev and n not in path[-3:]]
            if not nxt:
                break
            # prefer 4-neighbours, then the one continuing the direction
            nxt.sort(key=lambda n: abs(n - cur) not in (1, w2))
            prev, cur = cur, nxt[0]
            if cur == path[0] and nodes[cur] == 0:
                break
            path.append(cur)
        return path

    node_cells = np.flatnonzero(node_mask.ravel())
    for start in node_cells:
        for n in _neighbours(int(start), w2):
            if not on[n] or nodes[n] == nodes[start]:
                continue
            key = (int(start), n)
            if key in visited:
                continue
            path = walk(int(start), n)
            visited.add(key)
            if len(path) >= 2:
                visited.add((path[-1], path[-2]))
            chains.append(_chain(path, nodes, w2))
    # loops with no node at all
    seen = np.zeros(on.shape, bool)
    for ch in chains:
        seen[(ch.cells[:, 0] + 1) * w2 + ch.cells[:, 1] + 1] = True
    seen[node_cells] = True
    for cell in np.flatnonzero(on & ~seen):
        if seen[cell]:
            continue
        nb = [n for n in _neighbours(int(cell), w2) if on[n]]
        if not nb:
            continue
        path = walk(int(cell), nb[0])
        seen[path] = True
        chains.append(_chain(path + [int(cell)], nodes, w2))
    return chains


def _chain(path: list[int], nodes: np.ndarray, w2: int) -> Chain:
    arr = np.array(path, np.int64)
    cells = np.stack([arr // w2 - 1, arr % w2 - 1], axis=1)
    return Chain(cells, int(nodes[path[0]]), int(nodes[path[-1]]))


def critical_points(skeleton: np.ndarray, dmap: DistanceMap, *, min_rise: float = 2.0,
                    rel_rise: float = 0.25, side_rise: float = 0.75, reach: float = 4.0,
                    min_reach: float = 10.0, min_clearance: float = 1.5, end_window: int = 2,
                    chains: list[Chain] | None = None) -> list[CriticalPoint]:
    """The critical points of a GVD.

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
    dist = np.sqrt(dmap.dist2)
    found: dict[tuple[int, int], CriticalPoint] = {}
    for chain in chains:
        cells = chain.cells
        if len(cells) < 3:
            continue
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
                found[(r, c)] = CriticalPoint(r, c, float(d), _doorway_ends(r, c, dmap, end_window))
    return list(found.values())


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
        One per gap: the point is the gap's middle, the clearance half its
        length, the ends the two obstacle cells it joins.
    """
    from skimage.morphology import skeletonize

    h, w = free.shape
    obstacle = ~free
    walls = skeletonize(obstacle)
    thickness = ndimage.distance_transform_edt(obstacle)
    count = ndimage.convolve(walls.astype(np.uint8), _EIGHT.astype(np.uint8), mode="constant") - walls
    tips = np.argwhere(walls & (count == 1) & (thickness <= max_wall))
    out: dict[tuple[int, int], CriticalPoint] = {}
    for r, c in tips:
        back = _walk_back(walls, int(r), int(c), min_stub)
        if back is None:
            continue
        # the wall's direction where it runs straight: the skeleton of a
        # wall more than a few cells thick bends into a corner at its tip,
        # over about its half thickness (less one cell, the EDT's own)
        skip = int(thickness[back]) - 1
        near = _walk_back(walls, int(r), int(c), skip) if skip > 1 else (int(r), int(c))
        far = _walk_back(walls, int(r), int(c), skip + min_stub) if skip > 1 else back
        if near is None or far is None:
            continue
        dr, dc = near[0] - far[0], near[1] - far[1]
        norm = float(np.hypot(dr, dc))
        if norm == 0:
            continue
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
            continue
        gap = hit[2] - start[2]
        if gap > max_gap or gap < 2:
            continue
        mid = (int(round(r + dr * (start[2] + hit[2]) / 2)), int(round(c + dc * (start[2] + hit[2]) / 2)))
        end0 = (int(round(r + dr * (start[2] - 0.5))), int(round(c + dc * (start[2] - 0.5))))
        if not free[mid]:
            continue
        out[mid] = CriticalPoint(mid[0], mid[1], gap / 2.0, (end0, (hit[0], hit[1])), "jamb")
    return list(out.values())


def _walk_back(skel: np.ndarray, r: int, c: int, steps: int) -> tuple[int, int] | None:
    """The skeleton cell ``steps`` cells back from the end (r, c), or None at a fork."""
    h, w = skel.shape
    prev, cur = None, (r, c)
    for _ in range(steps):
        nxt = [(cur[0] + dr, cur[1] + dc) for dr, dc in _OFFSETS
               if 0 <= cur[0] + dr < h and 0 <= cur[1] + dc < w
               and skel[cur[0] + dr, cur[1] + dc] and (cur[0] + dr, cur[1] + dc) != prev]
        if len(nxt) != 1:
            return None
        prev, cur = cur, nxt[0]
    return cur
