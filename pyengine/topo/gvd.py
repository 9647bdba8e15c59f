"""Stage 2: the distance map and the Generalised Voronoi Diagram.

The distance map is the brushfire of the thesis computed exactly: for every
cell the squared Euclidean distance to its nearest obstacle and that
obstacle's cell (``scipy.ndimage.distance_transform_edt``, the floor any GVD
method pays).  Where several obstacles are equally near, the transform's own
choice is kept; it depends only on the obstacles around the cell, not on
how much of the grid is transformed, which the dynamic variant
(:mod:`pyengine.topo.dynamic`) relies on and its tests check.

GVD cells are chosen with Lau et al.'s test (algorithm 10, their
``checkVoro``): two neighbouring cells whose nearest obstacles are not
neighbours straddle the bisector of those obstacles, and the one whose
distance would grow less by switching to the other's obstacle is marked,
provided it is more than sqrt(2) from its own.  The marks are thinned to a
one-cell-wide skeleton (``skimage.morphology.skeletonize``, a local parallel
thinning) so that stage 3 can walk it as chains.

Examples
--------
>>> import numpy as np
>>> free = np.zeros((9, 30), bool); free[1:8, 1:29] = True     # a corridor
>>> d = distance_map(free)
>>> int(d.dist2[4, 15]), int(d.dist2[1, 15])
(16, 1)
>>> g = gvd(free, d)
>>> bool(g[4, 10:20].all()), int(g[1:4, 6:24].sum())
(True, 0)
"""
from __future__ import annotations

from dataclasses import dataclass
import numpy as np
from scipy import ndimage
from skimage.morphology import skeletonize

__all__ = ["DistanceMap", "distance_map", "voronoi_marks", "gvd", "neighbour_views", "DIRECTIONS"]


@dataclass(frozen=True)
class DistanceMap:
    """Squared distances to the nearest obstacle, and which obstacle.

    Attributes
    ----------
    dist2 : ndarray of int64
        Squared Euclidean distance of each cell to its nearest obstacle (0 on
        obstacles).  Cells outside the grid count as obstacles.
    obst_r, obst_c : ndarray of int32
        Row and column of that obstacle; -1 or the grid size for a cell
        outside the grid.
    """

    dist2: np.ndarray
    obst_r: np.ndarray
    obst_c: np.ndarray

    @property
    def dist(self) -> np.ndarray:
        """Euclidean distances (float)."""
        return np.sqrt(self.dist2)


def distance_map(free: np.ndarray) -> DistanceMap:
    """The exact distance map of ``free`` and each cell's nearest obstacle."""
    padded = np.pad(free, 1, constant_values=False)
    ir, ic = ndimage.distance_transform_edt(padded, return_distances=False, return_indices=True)
    # the squared distance from the nearest obstacle's cell itself: exact,
    # and without the transform's float distances (288 MB on 36 M cells)
    # (only the grid's own cells, into contiguous arrays: a user of the map
    # indexes them flat, and the dynamic GVD updates them in place)
    h, w = free.shape
    dist2 = np.empty((h, w), np.int64)
    obst_r = np.empty((h, w), np.int32)
    obst_c = np.empty((h, w), np.int32)
    cols = np.arange(1, w + 1, dtype=np.int64)[None, :]
    for r0 in range(0, h, 512):
        r1 = min(h, r0 + 512)
        rows = ir[r0 + 1:r1 + 1, 1:-1]
        cs = ic[r0 + 1:r1 + 1, 1:-1]
        dr = rows.astype(np.int64) - np.arange(r0 + 1, r1 + 1, dtype=np.int64)[:, None]
        dc = cs.astype(np.int64) - cols
        dist2[r0:r1] = dr * dr + dc * dc
        np.subtract(rows, 1, out=obst_r[r0:r1], casting="unsafe")   # the grid's own coordinates
        np.subtract(cs, 1, out=obst_c[r0:r1], casting="unsafe")
    return DistanceMap(dist2, obst_r, obst_c)


# The four neighbour directions that cover each 8-neighbour pair once.
DIRECTIONS = ((0, 1), (1, 0), (1, 1), (1, -1))


def neighbour_views(a: np.ndarray, dr: int, dc: int) -> tuple[np.ndarray, np.ndarray]:
    """Two views of ``a`` whose elements at one index are neighbours (``dr``,
    ``dc`` apart, ``dr`` >= 0)."""
    h, w = a.shape[:2]
    c0, c1 = (0, w - dc) if dc >= 0 else (-dc, w)
    return a[0:h - dr, c0:c1], a[dr:h, c0 + dc:c1 + dc]


def voronoi_marks(free: np.ndarray, dmap: DistanceMap, *, separation: float = 1.0) -> np.ndarray:
    """Cells marked by Lau's selection (algorithm 10), before thinning.

    ``separation`` strengthens Lau's test that the two nearest obstacles are
    not neighbours: they must be at least ``separation`` times the larger
    clearance apart.  Small dents in a wall (drawing steps, anti-aliasing)
    then no longer raise a bisector across the room; the medial axis
    between two walls (obstacles about twice the clearance apart) and the
    bisectors into corners (about 1.4 times) remain.  0 gives Lau's test.
    """
    h, w = free.shape
    marks = np.zeros((h, w), bool)
    # a pair of neighbours lies in two rows: row blocks that overlap by one
    # see every pair, and bound the temporaries on a large map
    for a in range(0, max(h - 1, 1), _ROWS):
        b = min(h, a + _ROWS + 1)
        _mark_rows(free[a:b], DistanceMap(dmap.dist2[a:b], dmap.obst_r[a:b], dmap.obst_c[a:b]),
                   separation, a, marks[a:b])
    return marks


_ROWS = 1024


def _mark_rows(free: np.ndarray, dmap: DistanceMap, separation: float, first: int,
               marks: np.ndarray) -> None:
    """:func:`voronoi_marks` of rows ``first`` onwards, into ``marks``."""
    h, w = free.shape
    rows = np.broadcast_to(np.arange(first, first + h, dtype=np.int32)[:, None], (h, w))
    cols = np.broadcast_to(np.arange(w, dtype=np.int32)[None, :], (h, w))
    d2 = dmap.dist2.astype(np.int32)
    orr, occ = dmap.obst_r, dmap.obst_c
    for dr, dc in DIRECTIONS:
        fa, fb = neighbour_views(free, dr, dc)
        both = fa & fb
        da, db = neighbour_views(d2, dr, dc)
        ora, orb = neighbour_views(orr, dr, dc)
        oca, ocb = neighbour_views(occ, dr, dc)
        ra, rb = neighbour_views(rows, dr, dc)
        ca, cb = neighbour_views(cols, dr, dc)
        sep2 = (ora - orb) ** 2 + (oca - ocb) ** 2
        far = (np.abs(ora - orb) > 1) | (np.abs(oca - ocb) > 1)
        if separation > 0:
            far &= sep2 >= (separation * separation) * np.maximum(da, db)
        cand = both & far & ((da > 1) | (db > 1))
        stab_a = (ra - orb) ** 2 + (ca - ocb) ** 2 - da
        stab_b = (rb - ora) ** 2 + (cb - oca) ** 2 - db
        ok = cand & (stab_a >= 0) & (stab_b >= 0)
        ma, mb = neighbour_views(marks, dr, dc)
        ma |= ok & (stab_a <= stab_b) & (da > 2)
        mb |= ok & (stab_b <= stab_a) & (db > 2)


def gvd(free: np.ndarray, dmap: DistanceMap | None = None, *, separation: float = 1.0) -> np.ndarray:
    """The thinned GVD of ``free`` as a boolean mask (see :func:`voronoi_marks`)."""
    if dmap is None:
        dmap = distance_map(free)
    return skeletonize(voronoi_marks(free, dmap, separation=separation))
