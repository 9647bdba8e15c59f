"""The dynamic GVD: Lau et al.'s incremental brushfire (algorithms 4-8).

:class:`DynamicGVD` keeps the distance map, the Voronoi marks and the thinned
GVD of a free mask, and applies cell changes (an obstacle set on a free cell,
or removed from an occupied one) by recomputing only the part of the map that
the changes can reach.  After any sequence of updates every array is exactly
(``np.array_equal``) what :func:`~pyengine.topo.gvd.distance_map`,
:func:`~pyengine.topo.gvd.voronoi_marks` and :func:`~pyengine.topo.gvd.gvd`
give when run from scratch on the current mask; the tests check this over
random edits.

How the thesis's algorithms map onto the code
---------------------------------------------
Lau's dynamic brushfire propagates changes cell by cell through a priority
queue.  That is slow in Python and, more to the point, its Euclidean
propagation is not bit-exact against the exact transform of stage 2 (it keeps
whichever of several equidistant obstacles reaches a cell first).  The same
waves are therefore computed here as sets, and their cells get exact values
from ``scipy.ndimage.distance_transform_edt`` on a window.

* Algorithm 4, ``setObstacle`` / ``removeObstacle``: the free mask changes
  and each changed cell ``e`` seeds the waves (:meth:`DynamicGVD.apply`).
* Algorithm 6, ``raise``, clears every cell whose nearest obstacle was
  removed; algorithm 7, ``lower``, reaches every cell for which a new
  obstacle (or, from the raise frontier, a surviving one) is at least as near
  as its old one.  Both sets lie in ``{p : |p - e|^2 <= dist2(p)}`` for some
  changed cell ``e``: a cell whose closed disc of radius ``dist(p)`` contains
  no changed cell keeps its nearest obstacle, its distance and, because the
  transform's choice among equidistant obstacles depends only on the
  obstacles in that disc, the same choice.  The set is computed exactly, per
  changed cell, inside a box whose half-width is bounded rigorously with a
  table of per-tile maxima of ``dist2`` (a cell ``p`` in the set satisfies
  ``max(|dr|, |dc|) <= isqrt(dist2(p))``, and the box is shrunk until that
  bound is consistent).  This set (``examined`` in :class:`UpdateStats`) is
  everything the raise and lower waves would put on the open list, ties
  included.
* Algorithm 5, ``updateDistanceMap``, empties the queue; here the affected
  cells are grouped into windows (boxes that overlap are merged) and each
  window is transformed in one call.  A cell's result in a window is exact
  when the disc of its window distance lies inside the window (or beyond the
  grid's edge, where the frame of obstacle cells is included): every obstacle
  at most that far is then in the window, so the window's nearest obstacle is
  the grid's nearest one.  A window whose affected cells are not all exact in
  this sense is grown to the boxes those discs need and transformed again.
  Only cells whose distance or obstacle actually changed are written.
* Algorithm 8, ``callAllMapUpdates(s, n)``, runs the later stages on the pairs
  the lower wave meets.  Only stage 2 (``checkVoro``, algorithm 10) is kept
  incremental: a cell's mark depends on its own and its 8 neighbours' state,
  so the marks are recomputed on the box around the changed cells grown by
  one cell (with one more cell of context).  Stages 3-5 run on the finished
  GVD.

The thinning (``skimage.morphology.skeletonize``, Zhang and Suen's parallel
algorithm) is local: a pixel's fate in each sub-iteration depends on its 3x3
neighbourhood, so a change spreads at most one pixel per sub-iteration.  The
window ``U`` around the changed marks is thinned twice, with the new and with
the old marks.  Where the two results differ (set ``C``, with the changed
marks) is what the change did; where the old result differs from the stored
GVD is what cutting the window did (artefacts near its edge).  When ``C``
keeps a margin from both the artefacts and the window's edge, the two effects
did not meet and the new GVD is the old one with ``C`` taken from the new
result; otherwise the window is doubled and thinned again.  That criterion
sees the final images, not the intermediate ones, so it is checked
empirically (the tests compare against a full recomputation after every
batch) rather than proved.

When the windows needed would cover most of the grid (many scattered
changes), :meth:`DynamicGVD.apply` recomputes everything instead, which is
then faster; :attr:`UpdateStats.full` says so.

Examples
--------
>>> import numpy as np
>>> from pyengine.topo.gvd import distance_map, gvd
>>> free = np.zeros((20, 40), bool); free[1:19, 1:39] = True
>>> dyn = DynamicGVD(free)
>>> st = dyn.set_obstacles([(10, 20)])
>>> st.set_cells, st.changed > 0
(1, True)
>>> bool(np.array_equal(dyn.dist2, distance_map(dyn.free).dist2))
True
>>> bool(np.array_equal(dyn.gvd, gvd(dyn.free)))
True
>>> dyn.remove_obstacles([(10, 20)]).removed_cells
1
>>> bool(np.array_equal(dyn.gvd, gvd(free)))
True
"""
from __future__ import annotations

import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from skimage.morphology import skeletonize

from .gvd import DistanceMap, distance_map, voronoi_marks

__all__ = ["DynamicGVD", "UpdateStats"]

_TILE = 16                 # side of the tiles whose maxima bound the waves
_FULL_FRACTION = 0.5       # recompute everything when the windows cover more than this
_SKEL_MARGIN = 12          # first margin of a thinning window, in cells
_SKEL_GAP = 4              # cells kept between a change and the window's artefacts
_BIG = np.int64(1) << 60

Cells = np.ndarray | Sequence[Sequence[int]] | Iterable[tuple[int, int]] | None


@dataclass(frozen=True)
class UpdateStats:
    """What one update did.

    Attributes
    ----------
    set_cells, removed_cells : int
        Cells that became obstacles, and cells that became free (requests
        that changed nothing are not counted).
    examined : int
        Cells reached by the raise and lower waves: those whose distance or
        nearest obstacle could change, and were recomputed.
    changed : int
        Cells whose distance or nearest obstacle changed.
    window_area : int
        Cells transformed in the distance windows (the whole padded grid when
        `full`).
    marks_changed, gvd_changed : int
        Cells whose Voronoi mark, and whose GVD membership, changed.
    full : bool
        The update recomputed everything, as cheaper than the windows.
    seconds : float
        Wall-clock time of the update.
    """

    set_cells: int = 0
    removed_cells: int = 0
    examined: int = 0
    changed: int = 0
    window_area: int = 0
    marks_changed: int = 0
    gvd_changed: int = 0
    full: bool = False
    seconds: float = 0.0


def _as_cells(cells: Cells, shape: tuple[int, int], what: str) -> np.ndarray:
    """``cells`` as a (K, 2) int64 array of distinct in-grid (row, col)."""
    if cells is None:
        return np.zeros((0, 2), np.int64)
    arr = np.asarray(list(cells) if not isinstance(cells, np.ndarray) else cells)
    if arr.size == 0:
        return np.zeros((0, 2), np.int64)
    if not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(f"{what}: cells are integer (row, col) pairs, not {arr.dtype}")
    arr = arr.astype(np.int64, copy=False)
    if arr.ndim == 1 and arr.shape[0] == 2:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{what}: cells must be a (K, 2) array of (row, col), not shape {arr.shape}")
    h, w = shape
    bad = (arr[:, 0] < 0) | (arr[:, 0] >= h) | (arr[:, 1] < 0) | (arr[:, 1] >= w)
    if bad.any():
        raise ValueError(f"{what}: cell {tuple(int(v) for v in arr[bad][0])} is outside the "
                         f"{h}x{w} grid")
    lin = np.unique(arr[:, 0] * w + arr[:, 1])
    return np.stack([lin // w, lin % w], axis=1)


def _merge_boxes(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge overlapping half-open boxes ``(r0, r1, c0, c1)`` until none overlap.

    Returns the merged boxes and, for each input box, the index of its merged box.
    """
    label = np.arange(len(boxes))
    cur = boxes
    while len(cur) > 1:
        r0, r1, c0, c1 = (cur[:, k] for k in range(4))
        ov = ((r0[:, None] < r1[None, :]) & (r0[None, :] < r1[:, None])
              & (c0[:, None] < c1[None, :]) & (c0[None, :] < c1[:, None]))
        i, j = np.nonzero(np.triu(ov, 1))
        if len(i) == 0:
            break
        n = len(cur)
        k, lab = connected_components(coo_matrix((np.ones(len(i), bool), (i, j)), shape=(n, n)),
                                      directed=False)
        new = np.empty((k, 4), np.int64)
        new[:, 0] = np.iinfo(np.int64).max
        new[:, 2] = np.iinfo(np.int64).max
        new[:, 1] = np.iinfo(np.int64).min
        new[:, 3] = np.iinfo(np.int64).min
        np.minimum.at(new[:, 0], lab, r0)
        np.maximum.at(new[:, 1], lab, r1)
        np.minimum.at(new[:, 2], lab, c0)
        np.maximum.at(new[:, 3], lab, c1)
        label = lab[label]
        cur = new
    return cur, label


def _dilate(mask: np.ndarray, k: int) -> np.ndarray:
    """Dilate by a (2k+1)x(2k+1) square (separable max)."""
    if k <= 0 or not mask.any():
        return mask.copy()
    return ndimage.maximum_filter(mask, size=2 * k + 1, mode="constant", cval=False)


class DynamicGVD:
    """Distance map, Voronoi marks and GVD of a free mask, kept up to date.

    Parameters
    ----------
    free : array_like of bool, shape (H, W)
        True where a cell is free.  Cells outside the grid are obstacles.

    Attributes
    ----------
    free : ndarray of bool
        The current free mask (a read-only view; change it with the update
        methods).
    dist2, obst_r, obst_c : ndarray
        As :func:`~pyengine.topo.gvd.distance_map` gives them for `free`.
    marks : ndarray of bool
        As :func:`~pyengine.topo.gvd.voronoi_marks` gives them.
    gvd : ndarray of bool
        The thinned GVD, as :func:`~pyengine.topo.gvd.gvd` gives it.
    """

    def __init__(self, free: np.ndarray) -> None:
        free = np.asarray(free, dtype=bool)
        if free.ndim != 2 or 0 in free.shape:
            raise ValueError(f"free must be a non-empty 2-D mask, not shape {free.shape}")
        self._pad = np.pad(free, 1, constant_values=False)
        self._recompute()

    # ------------------------------------------------------------------ state
    @property
    def shape(self) -> tuple[int, int]:
        """Grid shape (rows, cols)."""
        return self.dist2.shape

    @property
    def free(self) -> np.ndarray:
        """The current free mask (read-only view)."""
        view = self._pad[1:-1, 1:-1]
        view.flags.writeable = False
        return view

    @property
    def distance_map(self) -> DistanceMap:
        """The current distance map as a :class:`~pyengine.topo.gvd.DistanceMap`."""
        return DistanceMap(self.dist2, self.obst_r, self.obst_c)

    def _recompute(self) -> None:
        free = self._pad[1:-1, 1:-1]
        d = distance_map(free)
        self.dist2 = np.ascontiguousarray(d.dist2)
        self.obst_r = np.ascontiguousarray(d.obst_r)
        self.obst_c = np.ascontiguousarray(d.obst_c)
        self.marks = voronoi_marks(free, self.distance_map)
        self.gvd = skeletonize(self.marks)
        h, w = self.dist2.shape
        self._tmax = self._tile_max(0, -(-h // _TILE), 0, -(-w // _TILE))

    def _tile_max(self, t0: int, t1: int, u0: int, u1: int) -> np.ndarray:
        """Maxima of ``dist2`` over tile rows t0:t1 and tile columns u0:u1."""
        h, w = self.dist2.shape
        sub = self.dist2[t0 * _TILE:min(h, t1 * _TILE), u0 * _TILE:min(w, u1 * _TILE)]
        m = np.maximum.reduceat(sub, np.arange(0, sub.shape[0], _TILE), axis=0)
        return np.maximum.reduceat(m, np.arange(0, sub.shape[1], _TILE), axis=1)

    def check(self) -> bool:
        """Whether the state equals a recomputation from scratch (for tests)."""
        free = self._pad[1:-1, 1:-1]
        d = distance_map(free)
        m = voronoi_marks(free, d)
        return bool(np.array_equal(self.dist2, d.dist2) and np.array_equal(self.obst_r, d.obst_r)
                    and np.array_equal(self.obst_c, d.obst_c) and np.array_equal(self.marks, m)
                    and np.array_equal(self.gvd, skeletonize(m)))

    # ---------------------------------------------------------------- updates
    def set_obstacles(self, cells: Cells) -> UpdateStats:
        """Make `cells` obstacles (algorithm 4, ``setObstacle``), then update."""
        return self.apply(set_cells=cells)

    def remove_obstacles(self, cells: Cells) -> UpdateStats:
        """Make `cells` free (algorithm 4, ``removeObstacle``), then update."""
        return self.apply(remove_cells=cells)

    def apply(self, set_cells: Cells = None, remove_cells: Cells = None) -> UpdateStats:
        """Set and remove obstacles in one update.

        Parameters
        ----------
        set_cells, remove_cells : (K, 2) array or sequence of (row, col), optional
            Cells to make occupied, and cells to make free.  A cell already in
            the requested state is ignored.

        Returns
        -------
        UpdateStats

        Raises
        ------
        ValueError
            A cell outside the grid, a badly shaped argument, or a cell in
            both lists.
        """
        t_start = time.perf_counter()
        shape = self.dist2.shape
        s_cells = _as_cells(set_cells, shape, "set_cells")
        r_cells = _as_cells(remove_cells, shape, "remove_cells")
        if len(s_cells) and len(r_cells):
            w = shape[1]
            both = np.intersect1d(s_cells[:, 0] * w + s_cells[:, 1], r_cells[:, 0] * w + r_cells[:, 1])
            if len(both):
                raise ValueError(f"cell {(int(both[0] // w), int(both[0] % w))} is both set and removed")
        free = self._pad[1:-1, 1:-1]
        s_cells = s_cells[free[s_cells[:, 0], s_cells[:, 1]]]
        r_cells = r_cells[~free[r_cells[:, 0], r_cells[:, 1]]]
        n_set, n_rem = len(s_cells), len(r_cells)
        if n_set + n_rem == 0:
            return UpdateStats(seconds=time.perf_counter() - t_start)
        edits = np.concatenate([s_cells, r_cells])

        # Raise and lower (algorithms 6 and 7): the cells each change can reach.
        boxes, waves = self._waves(edits)
        examined = int(sum(len(r) for r, _ in waves))
        windows, group = _merge_boxes(boxes)
        h, w = shape
        area = int(((windows[:, 1] - windows[:, 0]) * (windows[:, 3] - windows[:, 2])).sum())
        # Setting obstacles (algorithm 4) ...
        free[s_cells[:, 0], s_cells[:, 1]] = False
        free[r_cells[:, 0], r_cells[:, 1]] = True
        if area > _FULL_FRACTION * (h + 2) * (w + 2):
            old_d2, old_or, old_oc = self.dist2, self.obst_r, self.obst_c
            old_marks, old_gvd = self.marks, self.gvd
            self._recompute()
            changed = int(((old_d2 != self.dist2) | (old_or != self.obst_r) | (old_oc != self.obst_c)).sum())
            return UpdateStats(n_set, n_rem, examined, changed, (h + 2) * (w + 2),
                               int((old_marks != self.marks).sum()), int((old_gvd != self.gvd).sum()),
                               True, time.perf_counter() - t_start)

        # ... and emptying the queue (algorithm 5), one window per group of waves.
        changed = 0
        area = 0
        mark_boxes = []
        for g, box in enumerate(windows):
            members = np.nonzero(group == g)[0]
            rows = np.concatenate([waves[k][0] for k in members])
            cols = np.concatenate([waves[k][1] for k in members])
            n, a, cbox = self._relax_window(box, rows, cols)
            changed += n
            area += a
            if cbox is not None:
                mark_boxes.append(cbox)

        # callAllMapUpdates (algorithm 8): re-mark around the changed cells, re-thin.
        old_marks = self.marks.copy()
        marks_changed = 0
        skel_boxes = []
        for cbox in mark_boxes:
            n, mbox = self._remark(cbox)
            marks_changed += n
            if mbox is not None:
                skel_boxes.append(mbox)
        gvd_changed = self._rethin(old_marks, skel_boxes) if skel_boxes else 0
        return UpdateStats(n_set, n_rem, examined, changed, area, marks_changed, gvd_changed, False,
                           time.perf_counter() - t_start)

    # ------------------------------------------------------------ distances
    def _radius(self, r: int, c: int, h: int) -> int:
        """Half-width of a box around (r, c) holding every cell its change can reach."""
        t = _TILE
        rows, cols = self.dist2.shape
        tmax = self._tmax
        while True:
            m = int(tmax[max(0, r - h) // t:min(rows - 1, r + h) // t + 1,
                         max(0, c - h) // t:min(cols - 1, c + h) // t + 1].max())
            h2 = math.isqrt(m)
            if h2 >= h:
                return h
            h = h2

    def _waves(self, edits: np.ndarray) -> tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray]]]:
        """The raise/lower set of each changed cell, and the window it needs.

        A cell ``p`` can change only if ``|p - e|^2 <= dist2(p)`` for a changed
        cell ``e`` (old state).  Returns, per changed cell, the box (in padded
        coordinates, half-open ``r0, r1, c0, c1``) that a first window must
        cover, and the rows and columns of the cells it reaches.
        """
        hgrid, wgrid = self.dist2.shape
        h_all = math.isqrt(int(self._tmax.max()))
        boxes = np.empty((len(edits), 4), np.int64)
        waves = []
        d2 = self.dist2
        for k, (r, c) in enumerate(edits.tolist()):
            hh = self._radius(r, c, h_all)
            r0, r1 = max(0, r - hh), min(hgrid, r + hh + 1)
            c0, c1 = max(0, c - hh), min(wgrid, c + hh + 1)
            dr = np.arange(r0 - r, r1 - r, dtype=np.int64)
            dc = np.arange(c0 - c, c1 - c, dtype=np.int64)
            reach = (dr * dr)[:, None] + (dc * dc)[None, :] <= d2[r0:r1, c0:c1]
            pr, pc = np.nonzero(reach)
            # the new distance of a lowered cell is at most its old one; a raised
            # cell's is unknown, and a first guess is checked after the transform
            rad = np.sqrt(d2[r0:r1, c0:c1][pr, pc]).astype(np.int64) + 2
            pr += r0
            pc += c0
            waves.append((pr, pc))
            # padded coordinates: grid cell (r, c) is (r + 1, c + 1)
            boxes[k] = ((pr - rad).min() + 1, (pr + rad).max() + 2,
                        (pc - rad).min() + 1, (pc + rad).max() + 2)
        np.clip(boxes[:, :2], 0, hgrid + 2, out=boxes[:, :2])
        np.clip(boxes[:, 2:], 0, wgrid + 2, out=boxes[:, 2:])
        return boxes, waves

    def _relax_window(self, box: np.ndarray, rows: np.ndarray,
                      cols: np.ndarray) -> tuple[int, int, tuple[int, int, int, int] | None]:
        """Transform one window exactly and write the cells that changed.

        `rows`, `cols` are the grid cells of the waves in the window, which must
        come out exact.  Returns the number of changed cells, the area
        transformed, and the grid box of the changed cells (None if none).
        """
        hp, wp = self._pad.shape
        r0, r1, c0, c1 = (int(v) for v in box)
        area = 0
        while True:
            sub = self._pad[r0:r1, c0:c1]
            if sub.all():            # no obstacle in the window: grow it
                r0, r1, c0, c1 = (max(0, 2 * r0 - r1), min(hp, 2 * r1 - r0),
                                  max(0, 2 * c0 - c1), min(wp, 2 * c1 - c0))
                continue
            dist, (ir, ic) = ndimage.distance_transform_edt(sub, return_indices=True)
            area += sub.size
            d2 = np.rint(dist * dist).astype(np.int64)
            # exact where the disc of the window distance lies inside the window
            # (a side on the padded frame's edge does not limit it)
            pr = np.arange(r0, r1, dtype=np.int64)
            pc = np.arange(c0, c1, dtype=np.int64)
            lim_r = np.minimum(np.where(r0 > 0, (pr - r0 + 1) ** 2, _BIG),
                               np.where(r1 < hp, (r1 - pr) ** 2, _BIG))
            lim_c = np.minimum(np.where(c0 > 0, (pc - c0 + 1) ** 2, _BIG),
                               np.where(c1 < wp, (c1 - pc) ** 2, _BIG))
            valid = d2 < np.minimum(lim_r[:, None], lim_c[None, :])
            wr, wc = rows + 1 - r0, cols + 1 - c0
            bad = ~valid[wr, wc]
            if not bad.any():
                break
            # grow to the boxes the discs of the inexact cells need
            br, bc = wr[bad] + r0, wc[bad] + c0
            rad = np.sqrt(d2[wr[bad], wc[bad]]).astype(np.int64) + 2
            r0, r1 = max(0, min(r0, int((br - rad).min()))), min(hp, max(r1, int((br + rad).max()) + 1))
            c0, c1 = max(0, min(c0, int((bc - rad).min()))), min(wp, max(c1, int((bc + rad).max()) + 1))

        # grid part of the window
        g0, g1 = max(r0, 1), min(r1, hp - 1)
        h0, h1 = max(c0, 1), min(c1, wp - 1)
        sl = (slice(g0 - r0, g1 - r0), slice(h0 - c0, h1 - c0))
        new_d2 = d2[sl]
        new_or = (ir[sl] + (r0 - 1)).astype(np.int32)
        new_oc = (ic[sl] + (c0 - 1)).astype(np.int32)
        gs = (slice(g0 - 1, g1 - 1), slice(h0 - 1, h1 - 1))
        old_d2, old_or, old_oc = self.dist2[gs], self.obst_r[gs], self.obst_c[gs]
        diff = valid[sl] & ((old_d2 != new_d2) | (old_or != new_or) | (old_oc != new_oc))
        n = int(np.count_nonzero(diff))
        if n == 0:
            return 0, area, None
        np.copyto(old_d2, new_d2, where=diff)
        np.copyto(old_or, new_or, where=diff)
        np.copyto(old_oc, new_oc, where=diff)
        dr = np.nonzero(diff.any(axis=1))[0]
        dc = np.nonzero(diff.any(axis=0))[0]
        cbox = (g0 - 1 + int(dr[0]), g0 + int(dr[-1]), h0 - 1 + int(dc[0]), h0 + int(dc[-1]))
        # keep the tile maxima in step
        t0, t1 = cbox[0] // _TILE, (cbox[1] - 1) // _TILE + 1
        u0, u1 = cbox[2] // _TILE, (cbox[3] - 1) // _TILE + 1
        self._tmax[t0:t1, u0:u1] = self._tile_max(t0, t1, u0, u1)
        return n, area, cbox

    # ------------------------------------------------------- marks and GVD
    def _remark(self, cbox: tuple[int, int, int, int]) -> tuple[int, tuple[int, int, int, int] | None]:
        """Re-mark the cells within one of a changed box (``checkVoro``).

        Returns the number of changed marks and their grid box (None if none).
        """
        h, w = self.dist2.shape
        r0, r1, c0, c1 = max(0, cbox[0] - 1), min(h, cbox[1] + 1), max(0, cbox[2] - 1), min(w, cbox[3] + 1)
        q0, q1, p0, p1 = max(0, r0 - 1), min(h, r1 + 1), max(0, c0 - 1), min(w, c1 + 1)
        ctx = (slice(q0, q1), slice(p0, p1))
        dm = DistanceMap(self.dist2[ctx], self.obst_r[ctx] - q0, self.obst_c[ctx] - p0)
        new = voronoi_marks(self._pad[1:-1, 1:-1][ctx], dm)[r0 - q0:r1 - q0, c0 - p0:c1 - p0]
        old = self.marks[r0:r1, c0:c1]
        diff = new != old
        n = int(np.count_nonzero(diff))
        if n == 0:
            return 0, None
        old[diff] = new[diff]
        dr = np.nonzero(diff.any(axis=1))[0]
        dc = np.nonzero(diff.any(axis=0))[0]
        return n, (r0 + int(dr[0]), r0 + int(dr[-1]) + 1, c0 + int(dc[0]), c0 + int(dc[-1]) + 1)

    def _rethin(self, old_marks: np.ndarray, boxes: list[tuple[int, int, int, int]]) -> int:
        """Re-thin windows around the changed marks; returns the GVD cells changed."""
        h, w = self.dist2.shape
        old_gvd = self.gvd.copy()
        m = _SKEL_MARGIN
        b = np.array(boxes, np.int64)
        grown = np.stack([np.maximum(b[:, 0] - m, 0), np.minimum(b[:, 1] + m, h),
                          np.maximum(b[:, 2] - m, 0), np.minimum(b[:, 3] + m, w)], axis=1)
        windows, _ = _merge_boxes(grown)
        done = []
        for r0, r1, c0, c1 in windows.tolist():
            while True:
                sl = (slice(r0, r1), slice(c0, c1))
                o, n = old_marks[sl], self.marks[sl]
                so, sn = skeletonize(o), skeletonize(n)
                cmask = (so != sn) | (o != n)
                # the cut's artefacts, and the window's edge where it is not the grid's
                art = so != old_gvd[sl]
                art[:1, :] |= r0 > 0
                art[-1:, :] |= r1 < h
                art[:, :1] |= c0 > 0
                art[:, -1:] |= c1 < w
                if not (_dilate(cmask, _SKEL_GAP) & art).any():
                    break
                hh, ww = r1 - r0, c1 - c0
                r0, r1 = max(0, r0 - hh // 2 - 1), min(h, r1 + hh // 2 + 1)
                c0, c1 = max(0, c0 - ww // 2 - 1), min(w, c1 + ww // 2 + 1)
            self.gvd[sl][cmask] = sn[cmask]
            done.append((r0, r1, c0, c1))
        d = np.array(done)
        bb = (slice(d[:, 0].min(), d[:, 1].max()), slice(d[:, 2].min(), d[:, 3].max()))
        return int(np.count_nonzero(old_gvd[bb] != self.gvd[bb]))
