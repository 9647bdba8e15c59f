"""Stage 4: regions bounded at critical points (algorithm 12 of the thesis).

Algorithm 12 grows, between consecutive critical points, circles around the
GVD cells, each circle as large as the cell's clearance, and shrinks any
circle that would swallow the circle of a critical point (the RCC-8 tests
TPP and NTPP), so that no region leaks through a doorway.  A circle of
clearance radius can never reach past the doorway line of a critical point
without containing that point's circle, so the regions this builds are the
parts of free space that the doorway lines separate.  This module computes
them on the raster, which is exact and fast: free space is cut along every
doorway line and its 4-connected parts are the regions; the cells of the cut
lines and of specks too small to be a region go to the nearest region.

:func:`circles_respect_doorways` is the RCC-8 check of algorithm 12, done
with shapely, used by the tests to confirm the regions honour it.

Examples
--------
>>> import numpy as np
>>> from pyengine.topo.gvd import distance_map, gvd
>>> from pyengine.topo.critical import critical_points
>>> free = np.zeros((41, 81), bool)
>>> free[1:40, 1:40] = True; free[1:40, 41:80] = True; free[17:24, 40] = True
>>> d = distance_map(free)
>>> regions = build_regions(free, critical_points(gvd(free, d), d))
>>> regions.count, [door.regions for door in regions.doors]
(2, [(1, 2)])
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage
from skimage.draw import line

from .critical import CriticalPoint
from .gvd import DIRECTIONS, neighbour_views

__all__ = ["doorway_line", "doorway_probes", "border_pairs", "pair_counts",
           "ordered_adjacency", "Doorway", "Regions", "build_regions", "circles_respect_doorways"]

_FOUR = ndimage.generate_binary_structure(2, 1)
_EIGHT = np.ones((3, 3), bool)


@dataclass(frozen=True)
class Doorway:
    """A critical point that separates two regions."""

    point: CriticalPoint
    regions: tuple[int, int]


@dataclass
class Regions:
    """The regions of stage 4.

    Attributes
    ----------
    labels : ndarray of int32
        Region id of every free cell (1..count), 0 elsewhere.
    count : int
    doors : list of Doorway
        The critical points that separate two regions, with those regions.
    cut : ndarray of bool
        The cells of the doorway lines (inside free space).
    """

    labels: np.ndarray
    count: int
    doors: list[Doorway]
    cut: np.ndarray
    _areas: np.ndarray | None = field(default=None, repr=False)

    @property
    def areas(self) -> np.ndarray:
        """Cells per region, indexed by id (index 0 unused)."""
        if self._areas is None:
            self._areas = np.bincount(self.labels.ravel(), minlength=self.count + 1)
        return self._areas

    def adjacency(self) -> dict[tuple[int, int], int]:
        """Pairs of regions that touch (8-neighbourhood), each with the number
        of 8-neighbour cell pairs across their border: a measure of its
        length, about three pairs a cell of a straight border.  In the order
        of :func:`ordered_adjacency`."""
        return ordered_adjacency(pair_counts(self.labels))


def border_pairs(a: np.ndarray, b: np.ndarray, none: int = 0) -> list[tuple[tuple[int, int], int]]:
    """The region pairs (lower id first) of the cell pairs ``a``-``b`` that
    lie in two regions (ids above ``none``), with how many cell pairs each."""
    m = (a != b) & (a > none) & (b > none)
    if not m.any():
        return []
    lo = np.minimum(a[m], b[m]).astype(np.int64)
    hi = np.maximum(a[m], b[m]).astype(np.int64)
    span = int(hi.max()) + 1
    keys, counts = np.unique(lo * span + hi, return_counts=True)
    return [(divmod(x, span), k) for x, k in zip(keys.tolist(), counts.tolist())]


def pair_counts(labels: np.ndarray, none: int = 0) -> dict[tuple[int, int], list[int]]:
    """For every pair of touching regions of ``labels`` (ids above ``none``,
    lower first), the 8-neighbour cell pairs across their border, per
    direction of :data:`DIRECTIONS`."""
    out: dict[tuple[int, int], list[int]] = {}
    for d, (dr, dc) in enumerate(DIRECTIONS):
        for key, k in border_pairs(*neighbour_views(labels, dr, dc), none=none):
            out.setdefault(key, [0, 0, 0, 0])[d] += k
    return out


def ordered_adjacency(pairs: dict[tuple[int, int], list[int]], rank: np.ndarray | None = None
                      ) -> dict[tuple[int, int], int]:
    """:func:`pair_counts` as a region adjacency: each pair with its cell
    pairs, by the first direction it occurs in, then by ids; with ``rank``,
    ids are renumbered through it first (pairs with an id it maps to 0 are
    left out)."""
    rows = []
    for (x, y), counts in pairs.items():
        a, b = (int(rank[x]), int(rank[y])) if rank is not None else (x, y)
        if a == 0 or b == 0:
            continue
        first = next(d for d, k in enumerate(counts) if k)
        rows.append((first, min(a, b), max(a, b), sum(counts)))
    rows.sort()
    return {(a, b): n for _, a, b, n in rows}


def doorway_line(p: CriticalPoint, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """The cells of ``p``'s doorway line inside a grid of ``shape`` (rows, cols)."""
    h, w = shape
    rows, cols = [], []
    for end in p.ends:
        rr, cc = line(p.row, p.col, end[0], end[1])
        rows.append(rr)
        cols.append(cc)
    rr, cc = np.concatenate(rows), np.concatenate(cols)
    ok = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
    return rr[ok], cc[ok]


def _cut_cells(free: np.ndarray, cps: list[CriticalPoint]) -> tuple[np.ndarray, list[np.ndarray]]:
    cut = np.zeros(free.shape, bool)
    lines = []
    for p in cps:
        rr, cc = doorway_line(p, free.shape)
        keep = free[rr, cc]
        rr, cc = rr[keep], cc[keep]
        cut[rr, cc] = True
        lines.append(np.stack([rr, cc], axis=1))
    return cut, lines


def build_regions(free: np.ndarray, cps: list[CriticalPoint], *, min_region: int = 30,
                  cover: np.ndarray | None = None) -> Regions:
    """Cut ``free`` along the doorway lines of ``cps`` and label the parts.

    Parameters
    ----------
    free : ndarray of bool
        The cleaned free space (stage 1).
    cps : list of CriticalPoint
        Stage 3's critical points.
    min_region : int
        Parts of fewer cells are not regions; their cells join the nearest
        region, like the cells of the cuts.
    cover : ndarray of bool, optional
        The cells that must end up in a region (default ``free``), when
        ``free`` was sealed (see :func:`pyengine.topo.clean.seal_gaps`).
    """
    if cover is None:
        cover = free
    cut, lines = _cut_cells(free, cps)
    parts, n = ndimage.label(free & ~cut, structure=_FOUR)
    if n:
        sizes = np.bincount(parts.ravel(), minlength=n + 1)
        keep = sizes >= min_region
        keep[0] = False
        remap = np.zeros(n + 1, np.int32)
        remap[keep] = np.arange(1, int(keep.sum()) + 1, dtype=np.int32)
        np.take(remap, parts, out=parts)            # in place: maps are large
        n = int(keep.sum())
    parts = parts.astype(np.int32, copy=False)
    # cut cells and specks join the nearest region
    orphans = np.flatnonzero(cover & (parts == 0))
    if n and len(orphans):
        ir, ic = ndimage.distance_transform_edt(parts == 0, return_distances=False,
                                                return_indices=True)
        flat = parts.reshape(-1)
        flat[orphans] = parts[ir.reshape(-1)[orphans], ic.reshape(-1)[orphans]]
        del ir, ic
    parts[~cover] = 0
    present = parts > 0
    doors = [d for p in cps if (d := _doorway(p, parts, present)) is not None]
    return Regions(parts, n, doors, cut)


def _doorway(p: CriticalPoint, labels: np.ndarray, present: np.ndarray) -> Doorway | None:
    """The regions on the two sides of a doorway line, read across its middle
    (``present``: ``labels > 0``)."""
    a, b = (int(labels[q]) if q is not None else 0 for q in doorway_probes(p, present))
    if a == 0 or b == 0 or a == b:
        return None
    return Doorway(p, (min(a, b), max(a, b)))


def doorway_probes(p: CriticalPoint, present: np.ndarray
                   ) -> tuple[tuple[int, int] | None, tuple[int, int] | None]:
    """The cells whose regions a doorway line separates: on each side, the
    first of the cells 2, 3, 4 and 6 cells across its middle where
    ``present`` holds (a region), or None."""
    (r1, c1), (r2, c2) = p.ends
    ur, uc = r2 - r1, c2 - c1
    norm = float(np.hypot(ur, uc))
    if norm == 0:
        return None, None
    nr, nc = -uc / norm, ur / norm               # across the line
    h, w = present.shape
    sides: list[tuple[int, int] | None] = []
    for sign in (1, -1):
        found = None
        for k in (2.0, 3.0, 4.0, 6.0):
            rr, cc = int(round(p.row + sign * k * nr)), int(round(p.col + sign * k * nc))
            if 0 <= rr < h and 0 <= cc < w and present[rr, cc]:
                found = (rr, cc)
                break
        sides.append(found)
    return sides[0], sides[1]


def circles_respect_doorways(regions: Regions, gvd_cells: np.ndarray, dist: np.ndarray) -> bool:
    """Algorithm 12's condition, checked with shapely (RCC-8 TPP/NTPP).

    For every doorway and every GVD cell of the two regions it separates
    that lies within two clearances of the doorway, the cell's clearance
    circle must not contain the doorway's circle as a tangential or
    non-tangential proper part, unless the cell is the doorway point itself.
    """
    from shapely import Point

    for door in regions.doors:
        p = door.point
        c_cp = Point(p.col, p.row).buffer(p.clearance, quad_segs=16)
        for r, c in gvd_cells:
            if (r, c) == (p.row, p.col):
                continue
            if regions.labels[r, c] not in door.regions:
                continue
            if np.hypot(r - p.row, c - p.col) > 2 * p.clearance + 2:
                continue
            c_v = Point(c, r).buffer(float(dist[r, c]), quad_segs=16)
            # TPP or NTPP of c_cp in c_v: c_cp lies inside c_v (DE-9IM
            # T*F**F***, the interior meets and nothing is outside) and the
            # two are not equal
            if c_cp.relate_pattern(c_v, "T*F**F***") and not c_cp.equals(c_v):
                return False
    return True
