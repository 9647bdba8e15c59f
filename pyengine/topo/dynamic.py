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
* Algorithm 5, ``updateDistanceMap``, empties the queue.  Here the boxes
  the reached cells need are merged where they overlap, packed side by side
  into one array and transformed in one call.  A reached cell's result is
  exact when the disc of its distance lies inside its own box (a side on the
  grid's frame of obstacle cells does not limit it): every obstacle at most
  that far is then in the box, so neither the cut nor a neighbouring box can
  have changed the distance or the choice among equidistant obstacles.  Boxes
  with a cell that is not exact (a raised cell's new obstacle can lie further
  out) grow to what those discs need and are transformed again.  Only cells
  whose distance or obstacle changed are written.
* Algorithm 8, ``callAllMapUpdates(s, n)``, runs the later stages on the pairs
  the lower wave meets.  Only stage 2 (``checkVoro``, algorithm 10) is kept
  incremental: a cell's mark depends on its own and its 8 neighbours' state,
  so the marks are recomputed, in one call, on the boxes around the changed
  cells grown by one cell (with one more cell of context).  Stages 3-5 run on
  the finished GVD.

The thinning (``skimage.morphology.skeletonize``, Zhang and Suen's parallel
algorithm) is re-run on windows around the changed marks, which are exact
by the argument in :func:`rethin`: a sub-iteration only deletes
pixels, each according to its 3x3 neighbourhood, so two runs can only come
to differ through pixels that one of them deletes.  Along a two-cell-wide
line such differences travel far (the line is peeled from its ends), so a
window must hold the whole connected set of deleted pixels around a change,
which is what the check asks for; it needs only the final images.

When the windows would cover most of the grid (many scattered changes), an
update recomputes the distance map, or thins the whole grid, instead, which
is then as fast; :attr:`UpdateStats.full` says when everything was
recomputed.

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
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from skimage.morphology import skeletonize

from .gvd import DistanceMap, distance_map, voronoi_marks

__all__ = ["DynamicGVD", "UpdateStats", "rethin"]

_TILE = 16                 # side of the tiles whose maxima bound the waves
_THIN_MARGIN = 8           # cells added around the changed marks' components for thinning
_FULL_THIN = 0.3           # thin the whole grid when the windows would cover more than this
_FULL_FRACTION = 0.5       # by default, recompute when the windows cover more than this
_EDITS_PER_FULL = 1000     # ... or the changes are more than full_fraction / this of the cells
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
    dist_cells : ndarray of int64
        Flat indices of the cells whose distance or nearest obstacle changed
        (what the later stages must look at again).
    gvd_cells : ndarray of int64
        Flat indices of the cells whose GVD membership changed.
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
    dist_cells: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64), repr=False)
    gvd_cells: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64), repr=False)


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
    lin = np.sort(arr[:, 0] * w + arr[:, 1])
    # distinct: np.unique's hashing takes 10 times a sort on 100,000 cells
    lin = lin[np.concatenate(([True], lin[1:] != lin[:-1]))]
    return np.stack([lin // w, lin % w], axis=1)


def _merge_boxes(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge overlapping half-open boxes ``(r0, r1, c0, c1)`` until none overlap.

    Returns the merged boxes and, for each input box, the index of its merged box.
    """
    if len(boxes) > 1024:
        # many: first group the boxes that share a tile of 16 cells (the
        # pairwise test below is quadratic; the groups' boxes are larger
        # than the boxes' own union), then merge the groups' boxes
        t = 16
        r0, r1 = boxes[:, 0] // t, (boxes[:, 1] - 1) // t + 1
        c0, c1 = boxes[:, 2] // t, (boxes[:, 3] - 1) // t + 1
        cover = np.zeros((int(r1.max()) + 1, int(c1.max()) + 1), np.int64)
        np.add.at(cover, (r0, c0), 1)
        np.add.at(cover, (r0, c1), -1)
        np.add.at(cover, (r1, c0), -1)
        np.add.at(cover, (r1, c1), 1)
        tiles, _ = ndimage.label(cover.cumsum(0).cumsum(1) > 0)
        group = tiles[r0, c0] - 1
        n = int(group.max()) + 1
        grouped = np.empty((n, 4), np.int64)
        grouped[:, [0, 2]] = np.iinfo(np.int64).max
        grouped[:, [1, 3]] = np.iinfo(np.int64).min
        np.minimum.at(grouped[:, 0], group, boxes[:, 0])
        np.maximum.at(grouped[:, 1], group, boxes[:, 1])
        np.minimum.at(grouped[:, 2], group, boxes[:, 2])
        np.maximum.at(grouped[:, 3], group, boxes[:, 3])
        merged, label = _merge_boxes(grouped)
        return merged, label[group]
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


def _pack(sizes: np.ndarray, sep: int) -> tuple[np.ndarray, tuple[int, int]]:
    """Place boxes of the given (height, width) side by side in one array.

    Shelf packing, tallest first, with `sep` cells between boxes.  Returns each
    box's (row, col) offset and the shape of the array that holds them all.
    """
    n = len(sizes)
    hs, ws = sizes[:, 0].tolist(), sizes[:, 1].tolist()
    limit = max(max(ws), int(math.sqrt(float(((sizes + sep).prod(axis=1)).sum())) * 1.2))
    off = np.zeros((n, 2), np.int64)
    y = x = shelf = width = 0
    for i in np.argsort(-sizes[:, 0], kind="stable").tolist():
        if x and x + ws[i] > limit:
            y, x, shelf = y + shelf + sep, 0, 0
        off[i] = y, x
        x += ws[i] + sep
        width = max(width, x - sep)
        shelf = max(shelf, hs[i])
    return off, (y + shelf, width)


def _group_boxes(ids: np.ndarray, rows: np.ndarray, cols: np.ndarray, n: int) -> np.ndarray:
    """Per id in 0..n-1, the half-open bounding box of its cells (empty ids: r0 > r1)."""
    big = np.iinfo(np.int64).max
    box = np.empty((n, 4), np.int64)
    box[:, [0, 2]] = big
    box[:, [1, 3]] = -big
    np.minimum.at(box[:, 0], ids, rows)
    np.maximum.at(box[:, 1], ids, rows + 1)
    np.minimum.at(box[:, 2], ids, cols)
    np.maximum.at(box[:, 3], ids, cols + 1)
    return box


class DynamicGVD:
    """Distance map, Voronoi marks and GVD of a free mask, kept up to date.

    Parameters
    ----------
    free : array_like of bool, shape (H, W)
        True where a cell is free.  Cells outside the grid are obstacles.
    separation : float
        As for :func:`~pyengine.topo.gvd.voronoi_marks`.
    full_fraction : float
        An update recomputes everything when the boxes its changes can reach,
        or the windows it would transform, cover more than this fraction of
        the grid, or when it changes more than this fraction of a
        thousandth of the grid's cells (each costs a few numpy calls of
        its own: 500 cells of a million cost about a recomputation), and
        thins the whole grid when its thinning windows would cover more
        than 0.6 times this fraction (then that is about as fast).
        ``float('inf')`` never does any of it.

    Attributes
    ----------
    dist2, obst_r, obst_c : ndarray
        As :func:`~pyengine.topo.gvd.distance_map` gives them for `free`.
    marks : ndarray of bool
        As :func:`~pyengine.topo.gvd.voronoi_marks` gives them.
    gvd : ndarray of bool
        The thinned GVD, as :func:`~pyengine.topo.gvd.gvd` gives it.

    Notes
    -----
    The arrays are the object's state: read them, but change the map only
    through :meth:`apply`, :meth:`set_obstacles` and :meth:`remove_obstacles`.
    """

    def __init__(self, free: np.ndarray, *, separation: float = 1.0,
                 full_fraction: float = _FULL_FRACTION) -> None:
        self._setup(free, separation, full_fraction)
        self._recompute()

    @classmethod
    def from_parts(cls, free: np.ndarray, dmap: DistanceMap, marks: np.ndarray, gvd: np.ndarray,
                   *, separation: float = 1.0,
                   full_fraction: float = _FULL_FRACTION) -> DynamicGVD:
        """The same as ``DynamicGVD(free, ...)``, from the distance map, marks
        and GVD of ``free`` already computed (as
        :func:`~pyengine.topo.gvd.distance_map`,
        :func:`~pyengine.topo.gvd.voronoi_marks` and skeletonizing them give
        them).  The state is copies of them: the arrays given stay as they
        are through later updates."""
        self = cls.__new__(cls)
        self._setup(free, separation, full_fraction)
        if not dmap.dist2.shape == marks.shape == gvd.shape == self._pad[1:-1, 1:-1].shape:
            raise ValueError(f"the parts' shapes {dmap.dist2.shape}, {marks.shape}, {gvd.shape} "
                             f"are not the free mask's {self._pad[1:-1, 1:-1].shape}")
        self.dist2, self.obst_r, self.obst_c = dmap.dist2.copy(), dmap.obst_r.copy(), dmap.obst_c.copy()
        self.marks = np.array(marks, bool)
        self.gvd = np.array(gvd, bool)
        h, w = self.dist2.shape
        self._tmax = self._tile_max(0, -(-h // _TILE), 0, -(-w // _TILE))
        return self

    def _setup(self, free: np.ndarray, separation: float, full_fraction: float) -> None:
        free = np.asarray(free, dtype=bool)
        if free.ndim != 2 or 0 in free.shape:
            raise ValueError(f"free must be a non-empty 2-D mask, not shape {free.shape}")
        if not full_fraction > 0:
            raise ValueError(f"full_fraction must be positive, not {full_fraction}")
        self.full_fraction = float(full_fraction)
        self.separation = float(separation)
        self._pad = np.pad(free, 1, constant_values=False)

    # ------------------------------------------------------------------ state
    @property
    def shape(self) -> tuple[int, int]:
        """Grid shape (rows, cols)."""
        return self.dist2.shape

    @property
    def free(self) -> np.ndarray:
        """The current free mask (a read-only view)."""
        view = self._pad[1:-1, 1:-1]
        view.flags.writeable = False
        return view

    @property
    def distance_map(self) -> DistanceMap:
        """The current distance map as a :class:`~pyengine.topo.gvd.DistanceMap`."""
        return DistanceMap(self.dist2, self.obst_r, self.obst_c)

    def _recompute(self) -> None:
        # a contiguous copy: the transforms run 10 to 20% slower on the view
        free = np.ascontiguousarray(self._pad[1:-1, 1:-1])
        d = distance_map(free)          # contiguous arrays, updated in place below
        self.dist2, self.obst_r, self.obst_c = d.dist2, d.obst_r, d.obst_c
        self.marks = voronoi_marks(free, self.distance_map, separation=self.separation)
        self.gvd = np.ascontiguousarray(skeletonize(self.marks))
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
        m = voronoi_marks(free, d, separation=self.separation)
        return bool(np.array_equal(self.dist2, d.dist2) and np.array_equal(self.obst_r, d.obst_r)
                    and np.array_equal(self.obst_c, d.obst_c) and np.array_equal(self.marks, m)
                    and np.array_equal(self.gvd, skeletonize(m)))

    # ---------------------------------------------------------------- updates
    def set_obstacles(self, cells: Cells) -> UpdateStats:
        """Make `cells` obstacles (algorithm 4, ``setObstacle``) and update."""
        return self.apply(set_cells=cells)

    def remove_obstacles(self, cells: Cells) -> UpdateStats:
        """Make `cells` free (algorithm 4, ``removeObstacle``) and update."""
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
        TypeError
            Cells that are not integers.
        """
        t_start = time.perf_counter()
        shape = self.dist2.shape
        h, w = shape
        s_cells = _as_cells(set_cells, shape, "set_cells")
        r_cells = _as_cells(remove_cells, shape, "remove_cells")
        if len(s_cells) and len(r_cells):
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
        full_area = (h + 2) * (w + 2)

        if len(edits) > self.full_fraction * full_area / _EDITS_PER_FULL:
            return self._full_update(s_cells, r_cells, -1, t_start)
        # raise and lower (algorithms 6 and 7): the cells each change can reach
        reach = self._radii(edits)
        if self._union_area(edits, reach) > self.full_fraction * full_area:
            return self._full_update(s_cells, r_cells, -1, t_start)
        boxes, a_rows, a_cols, a_edit = self._waves(edits, reach, n_set)
        windows, group = _merge_boxes(boxes)
        if int(((windows[:, 1] - windows[:, 0]) * (windows[:, 3] - windows[:, 2])).sum()) \
                > self.full_fraction * full_area:
            return self._full_update(s_cells, r_cells, len(a_rows), t_start)

        # setObstacle / removeObstacle (algorithm 4) ...
        free[s_cells[:, 0], s_cells[:, 1]] = False
        free[r_cells[:, 0], r_cells[:, 1]] = True
        # ... and emptying the open list (algorithm 5), exactly, window by window
        ch, ch_win, area = self._relax(windows, a_rows, a_cols, group[a_edit])
        # callAllMapUpdates (algorithm 8): checkVoro around the changed cells, re-thin
        mboxes = _group_boxes(ch_win, ch // w, ch % w, len(windows))
        mboxes = mboxes[mboxes[:, 0] < mboxes[:, 1]]
        m_changed, m_win, m_boxes = self._remark(mboxes)
        gvd_cells = np.zeros(0, np.int64)
        if len(m_changed):
            sboxes = _group_boxes(m_win, m_changed // w, m_changed % w, len(m_boxes))
            whole = _FULL_THIN / _FULL_FRACTION * self.full_fraction * h * w
            gvd_cells = rethin(self.marks, self.gvd, m_changed, sboxes[sboxes[:, 0] < sboxes[:, 1]],
                               whole)
        return UpdateStats(n_set, n_rem, len(a_rows), len(ch), area, len(m_changed), len(gvd_cells),
                           False, time.perf_counter() - t_start, np.unique(ch), gvd_cells)

    def _full_update(self, s_cells: np.ndarray, r_cells: np.ndarray, examined: int,
                     t_start: float) -> UpdateStats:
        """Apply the changes and recompute everything (cheaper for many changes)."""
        h, w = self.dist2.shape
        free = self._pad[1:-1, 1:-1]
        free[s_cells[:, 0], s_cells[:, 1]] = False
        free[r_cells[:, 0], r_cells[:, 1]] = True
        old_d2, old_or, old_oc = self.dist2, self.obst_r, self.obst_c
        old_marks, old_gvd = self.marks, self.gvd
        self._recompute()
        changed = np.flatnonzero((old_d2 != self.dist2) | (old_or != self.obst_r)
                                 | (old_oc != self.obst_c))
        gvd_cells = np.flatnonzero(old_gvd != self.gvd)
        return UpdateStats(len(s_cells), len(r_cells), h * w if examined < 0 else examined,
                           len(changed), (h + 2) * (w + 2), int((old_marks != self.marks).sum()),
                           len(gvd_cells), True, time.perf_counter() - t_start, changed, gvd_cells)

    # ------------------------------------------------------------ distances
    def _radii(self, edits: np.ndarray) -> np.ndarray:
        """Per changed cell, the half-width of a box holding every cell it can reach.

        A reached cell ``p`` has ``|p - e|^2 <= dist2(p)``, so its Chebyshev
        distance from ``e`` is at most ``isqrt(dist2(p))``.  Starting from the
        grid's largest distance, the bound is lowered to ``isqrt`` of the
        largest tile maximum within it until it no longer drops.
        """
        tmax = self._tmax
        h0 = math.isqrt(int(tmax.max()))
        if len(edits) <= 32:                  # a few: shrink each box directly
            rows, cols = self.dist2.shape
            out = np.empty(len(edits), np.int64)
            for k, (r, c) in enumerate(edits.tolist()):
                h = h0
                while True:
                    m = int(tmax[max(0, r - h) // _TILE:min(rows - 1, r + h) // _TILE + 1,
                                 max(0, c - h) // _TILE:min(cols - 1, c + h) // _TILE + 1].max())
                    h2 = math.isqrt(m)
                    if h2 >= h:
                        break
                    h = h2
                out[k] = h
            return out
        # many: the same with maxima over (2k+1)-tile squares, k tiles covering h
        h = np.full(len(edits), h0, np.int64)
        levels = [tmax]
        for k in range(1, -(-h0 // _TILE) + 1):
            levels.append(ndimage.maximum_filter(tmax, size=2 * k + 1, mode="constant", cval=0))
        levels = np.stack(levels)
        tr, tc = edits[:, 0] // _TILE, edits[:, 1] // _TILE
        while True:
            m = levels[-(-h // _TILE), tr, tc]
            h2 = np.sqrt(m).astype(np.int64)
            h2 -= h2 * h2 > m                    # exact integer square roots
            h2 += (h2 + 1) * (h2 + 1) <= m
            h2 = np.minimum(h, h2)
            if np.array_equal(h2, h):
                return h
            h = h2

    def _union_area(self, edits: np.ndarray, reach: np.ndarray) -> int:
        """Cells (in whole tiles) covered by the boxes the changes can reach."""
        hgrid, wgrid = self.dist2.shape
        nt = self._tmax.shape
        t0 = np.clip(edits[:, 0] - reach, 0, hgrid - 1) // _TILE
        t1 = np.clip(edits[:, 0] + reach, 0, hgrid - 1) // _TILE + 1
        u0 = np.clip(edits[:, 1] - reach, 0, wgrid - 1) // _TILE
        u1 = np.clip(edits[:, 1] + reach, 0, wgrid - 1) // _TILE + 1
        cover = np.zeros((nt[0] + 1, nt[1] + 1), np.int64)
        np.add.at(cover, (t0, u0), 1)
        np.add.at(cover, (t0, u1), -1)
        np.add.at(cover, (t1, u0), -1)
        np.add.at(cover, (t1, u1), 1)
        return int((cover.cumsum(0).cumsum(1) > 0).sum()) * _TILE * _TILE

    def _waves(self, edits: np.ndarray, reach: np.ndarray, n_set: int
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The cells the raise and lower waves reach, and a first window for each change.

        A cell ``p`` can change only if ``|p - e|^2 <= dist2(p)`` (old state)
        for a changed cell ``e``.  Returns, per change, a box in padded
        coordinates (half-open ``r0, r1, c0, c1``) covering, with two cells to
        spare, the disc of each reached cell's new distance if the change is a
        set obstacle (at most ``|p - e|``) or its old distance if it is a
        removed one (a guess: it can only grow), and the reached cells (rows,
        cols, index of the change).  The first `n_set` changes are set ones.
        """
        hgrid, wgrid = self.dist2.shape
        d2 = self.dist2
        rows, cols, eids, rads = [], [], [], []
        for k, (r, c, hh) in enumerate(zip(edits[:, 0].tolist(), edits[:, 1].tolist(), reach.tolist())):
            r0, r1 = max(0, r - hh), min(hgrid, r + hh + 1)
            c0, c1 = max(0, c - hh), min(wgrid, c + hh + 1)
            dr = np.arange(r0 - r, r1 - r, dtype=np.int64)
            dc = np.arange(c0 - c, c1 - c, dtype=np.int64)
            e2 = (dr * dr)[:, None] + (dc * dc)[None, :]
            sub = d2[r0:r1, c0:c1]
            pr, pc = np.nonzero(e2 <= sub)
            # a lowered cell's new distance is at most |p - e|; a raised cell's
            # is unknown, and the window grows later if this guess is short
            rads.append(e2[pr, pc] if k < n_set else sub[pr, pc])
            rows.append(pr + r0)
            cols.append(pc + c0)
            eids.append(np.full(len(pr), k, np.int64))
        rows, cols, eids = np.concatenate(rows), np.concatenate(cols), np.concatenate(eids)
        rad = np.sqrt(np.concatenate(rads)).astype(np.int64) + 2
        boxes = np.empty((len(edits), 4), np.int64)
        boxes[:, 0] = np.full(len(edits), hgrid)
        boxes[:, 2] = wgrid
        boxes[:, 1] = boxes[:, 3] = 0
        np.minimum.at(boxes[:, 0], eids, rows - rad + 1)
        np.maximum.at(boxes[:, 1], eids, rows + rad + 2)
        np.minimum.at(boxes[:, 2], eids, cols - rad + 1)
        np.maximum.at(boxes[:, 3], eids, cols + rad + 2)
        np.clip(boxes[:, :2], 0, hgrid + 2, out=boxes[:, :2])
        np.clip(boxes[:, 2:], 0, wgrid + 2, out=boxes[:, 2:])
        return boxes, rows, cols, eids

    def _relax(self, windows: np.ndarray, a_rows: np.ndarray, a_cols: np.ndarray,
               a_win: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        """Give the reached cells their exact values, window by window.

        All windows go into one array (:func:`_pack`) and one transform.  A
        reached cell (`a_rows`, `a_cols`, in window `a_win`) takes its result
        when the disc of its distance lies inside its own window (a side on the
        padded frame's edge does not limit it), so that neither the cut nor the
        neighbouring windows can have changed it; windows with a cell that
        fails are grown to what the discs need and transformed again.  Returns
        the flat grid indices of the cells that changed, the window of each,
        and the area transformed.
        """
        hgrid, wgrid = self.dist2.shape
        hp, wp = self._pad.shape
        d2f, orf, ocf = self.dist2.reshape(-1), self.obst_r.reshape(-1), self.obst_c.reshape(-1)
        flat, first = np.unique(a_rows * wgrid + a_cols, return_index=True)
        a_win = a_win[first]
        a_r, a_c = flat // wgrid + 1, flat % wgrid + 1          # padded coordinates
        boxes = windows.copy()
        todo = np.arange(len(flat))
        changed, changed_win = [], []
        area = 0
        while len(todo):
            pending, jw = np.unique(a_win[todo], return_inverse=True)
            bx = boxes[pending]
            sizes = np.stack([bx[:, 1] - bx[:, 0], bx[:, 3] - bx[:, 2]], axis=1)
            off, shape = _pack(sizes, 0)
            mfree = np.zeros(shape, bool)
            for (r0, r1, c0, c1), (y, x) in zip(bx.tolist(), off.tolist()):
                mfree[y:y + r1 - r0, x:x + c1 - c0] = self._pad[r0:r1, c0:c1]
            area += int(sizes.prod(axis=1).sum())
            if mfree.all():                   # no obstacle anywhere: grow every window
                boxes[pending] = np.stack([np.maximum(bx[:, 0] - sizes[:, 0], 0),
                                           np.minimum(bx[:, 1] + sizes[:, 0], hp),
                                           np.maximum(bx[:, 2] - sizes[:, 1], 0),
                                           np.minimum(bx[:, 3] + sizes[:, 1], wp)], axis=1)
                continue
            dist, (ir, ic) = ndimage.distance_transform_edt(mfree, return_indices=True)
            pr, pc = a_r[todo], a_c[todo]
            r0, r1, c0, c1 = bx[jw, 0], bx[jw, 1], bx[jw, 2], bx[jw, 3]
            y, x = off[jw, 0] + pr - r0, off[jw, 1] + pc - c0
            d = dist[y, x]
            d2 = np.rint(d * d).astype(np.int64)
            lim = np.minimum(np.minimum(np.where(r0 > 0, (pr - r0 + 1) ** 2, _BIG),
                                        np.where(r1 < hp, (r1 - pr) ** 2, _BIG)),
                             np.minimum(np.where(c0 > 0, (pc - c0 + 1) ** 2, _BIG),
                                        np.where(c1 < wp, (c1 - pc) ** 2, _BIG)))
            ok = d2 < lim
            # exact cells: the obstacle is in the same window; write what changed
            g = flat[todo[ok]]
            jo = jw[ok]
            nd2 = d2[ok]
            nor = (ir[y[ok], x[ok]] - off[jo, 0] + r0[ok] - 1).astype(np.int32)
            noc = (ic[y[ok], x[ok]] - off[jo, 1] + c0[ok] - 1).astype(np.int32)
            diff = (d2f[g] != nd2) | (orf[g] != nor) | (ocf[g] != noc)
            if diff.any():
                g = g[diff]
                d2f[g], orf[g], ocf[g] = nd2[diff], nor[diff], noc[diff]
                changed.append(g)
                changed_win.append(pending[jo[diff]])
            if ok.all():
                break
            # the other windows grow to the boxes their cells' discs need
            bad = ~ok
            bw, br, bc = jw[bad], pr[bad], pc[bad]
            rad = np.sqrt(d2[bad]).astype(np.int64) + 2
            gb = bx + np.array([-4, 4, -4, 4])          # at least a few cells more
            np.minimum.at(gb[:, 0], bw, br - rad)
            np.maximum.at(gb[:, 1], bw, br + rad + 1)
            np.minimum.at(gb[:, 2], bw, bc - rad)
            np.maximum.at(gb[:, 3], bw, bc + rad + 1)
            np.clip(gb[:, :2], 0, hp, out=gb[:, :2])
            np.clip(gb[:, 2:], 0, wp, out=gb[:, 2:])
            again = np.unique(bw)
            boxes[pending[again]] = gb[again]
            todo = todo[bad]
        if not changed:
            return np.zeros(0, np.int64), np.zeros(0, np.int64), area
        ch, ch_win = np.concatenate(changed), np.concatenate(changed_win)
        # keep the tile maxima in step, per window's box of changed cells
        for r0, r1, c0, c1 in _group_boxes(ch_win, ch // wgrid, ch % wgrid, len(boxes)).tolist():
            if r0 < r1:
                t0, t1, u0, u1 = r0 // _TILE, (r1 - 1) // _TILE + 1, c0 // _TILE, (c1 - 1) // _TILE + 1
                self._tmax[t0:t1, u0:u1] = self._tile_max(t0, t1, u0, u1)
        return ch, ch_win, area

    # ------------------------------------------------------- marks and GVD
    def _remark(self, cboxes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Re-mark (``checkVoro``) the cells within one of the changed boxes.

        The boxes grown by one cell, each with one more cell of context, go
        into one array, separated by an occupied cell, for one call of
        :func:`~pyengine.topo.gvd.voronoi_marks` (obstacle coordinates are
        shifted with their box, which the marks only use as differences).
        Returns the flat indices of the changed marks, the box each came from,
        and the grown boxes.
        """
        h, w = self.dist2.shape
        if len(cboxes) == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64), cboxes
        reg = np.stack([np.maximum(cboxes[:, 0] - 1, 0), np.minimum(cboxes[:, 1] + 1, h),
                        np.maximum(cboxes[:, 2] - 1, 0), np.minimum(cboxes[:, 3] + 1, w)], axis=1)
        ctx = np.stack([np.maximum(reg[:, 0] - 1, 0), np.minimum(reg[:, 1] + 1, h),
                        np.maximum(reg[:, 2] - 1, 0), np.minimum(reg[:, 3] + 1, w)], axis=1)
        sizes = np.stack([ctx[:, 1] - ctx[:, 0], ctx[:, 3] - ctx[:, 2]], axis=1)
        off, shape = _pack(sizes, 1)
        mfree = np.zeros(shape, bool)
        md2 = np.zeros(shape, np.int64)
        mor = np.zeros(shape, np.int32)
        moc = np.zeros(shape, np.int32)
        gid = np.full(shape, -1, np.int64)
        wid = np.full(shape, -1, np.int64)
        free = self._pad[1:-1, 1:-1]
        for j, ((q0, q1, p0, p1), (r0, r1, c0, c1), (y, x)) in enumerate(
                zip(ctx.tolist(), reg.tolist(), off.tolist())):
            sl = (slice(y, y + q1 - q0), slice(x, x + p1 - p0))
            mfree[sl] = free[q0:q1, p0:p1]
            md2[sl] = self.dist2[q0:q1, p0:p1]
            mor[sl] = self.obst_r[q0:q1, p0:p1] + (y - q0)
            moc[sl] = self.obst_c[q0:q1, p0:p1] + (x - p0)
            rs = (slice(y + r0 - q0, y + r1 - q0), slice(x + c0 - p0, x + c1 - p0))
            gid[rs] = np.arange(r0, r1)[:, None] * w + np.arange(c0, c1)[None, :]
            wid[rs] = j
        new = voronoi_marks(mfree, DistanceMap(md2, mor, moc), separation=self.separation)
        ys, xs = np.nonzero(gid >= 0)
        g = gid[ys, xs]
        nm = new[ys, xs]
        mf = self.marks.reshape(-1)
        diff = mf[g] != nm
        g, nm, win = g[diff], nm[diff], wid[ys[diff], xs[diff]]
        mf[g] = nm
        g, first = np.unique(g, return_index=True)
        return g, win[first], reg


def _z_windows(image: np.ndarray, skel: np.ndarray, flip: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """First thinning windows, around an estimate of each change's ``Z``.

    ``Z`` (see :func:`rethin`) is estimated from what is known before
    thinning: the 8-connected components of (old marks the old run deleted,
    changed marks) holding a changed mark.  They are searched in a region
    around each box that grows while they reach its edge.  The estimate
    only saves rounds; :func:`rethin` checks the windows.
    """
    h, w = image.shape
    m = _THIN_MARGIN
    eight = np.ones((3, 3), bool)
    out = []
    reach = 4 * m
    todo = boxes
    while len(todo):
        reg = np.stack([np.maximum(todo[:, 0] - reach, 0), np.minimum(todo[:, 1] + reach, h),
                        np.maximum(todo[:, 2] - reach, 0), np.minimum(todo[:, 3] + reach, w)], axis=1)
        reg, _ = _merge_boxes(reg)
        sizes = np.stack([reg[:, 1] - reg[:, 0], reg[:, 3] - reg[:, 2]], axis=1)
        off, shape = _pack(sizes, 1)
        q = np.zeros(shape, bool)
        dz = np.zeros(shape, bool)
        wid = np.full(shape, -1, np.int64)
        for j, ((r0, r1, c0, c1), (y, x)) in enumerate(zip(reg.tolist(), off.tolist())):
            sl = (slice(y, y + r1 - r0), slice(x, x + c1 - c0))
            f = flip[r0:r1, c0:c1]
            q[sl] = ((image[r0:r1, c0:c1] ^ f) & ~skel[r0:r1, c0:c1]) | f
            dz[sl] = f
            wid[sl] = j
        lab, nlab = ndimage.label(q, eight)
        in_z = np.zeros(nlab + 1, bool)
        in_z[lab[dz]] = True
        ys, xs = np.nonzero(in_z[lab])
        zb = _group_boxes(wid[ys, xs], ys, xs, len(reg))     # mosaic coordinates
        has = zb[:, 0] < zb[:, 1]
        zb[has] -= np.stack([off[has, 0], off[has, 0], off[has, 1], off[has, 1]], axis=1)
        edge = has & (((zb[:, 0] == 0) & (reg[:, 0] > 0))
                      | ((zb[:, 1] == sizes[:, 0]) & (reg[:, 1] < h))
                      | ((zb[:, 2] == 0) & (reg[:, 2] > 0))
                      | ((zb[:, 3] == sizes[:, 1]) & (reg[:, 3] < w)))
        found = zb + np.stack([reg[:, 0], reg[:, 0], reg[:, 2], reg[:, 2]], axis=1)
        out.append(found[has & ~edge])
        todo = found[edge]
        reach *= 2
    win = np.concatenate(out)
    win = np.stack([np.maximum(win[:, 0] - m, 0), np.minimum(win[:, 1] + m, h),
                    np.maximum(win[:, 2] - m, 0), np.minimum(win[:, 3] + m, w)], axis=1)
    return _merge_boxes(win)[0]


def rethin(image: np.ndarray, skel: np.ndarray, flipped: np.ndarray, boxes: np.ndarray,
           whole: float) -> np.ndarray:
    """Re-thin ``skel`` in place after the cells ``flipped`` of ``image`` changed.

    ``skel`` is ``skeletonize`` of the image before the change; afterwards it
    is ``skeletonize(image)``, recomputed on windows around the change.
    Returns the flat indices of the skeleton cells that changed.
    `flipped` are the flat indices of the image cells that changed (the old
    image is the current one with those flipped), `boxes` grid boxes holding
    them; when the windows would cover more than ``whole`` cells, the whole
    image is thinned.  Each window ``U`` is thinned with the new marks (all windows in
    one array, apart).  In ``U``, let ``Q`` be the pixels that the old run
    deleted (old marks not in the old GVD), that the window's run deleted
    (new marks not in its result) or whose mark changed; ``Z`` the
    8-connected components of ``Q`` holding a changed mark, and ``Y`` those
    reaching the outermost ring of a side of ``U`` inside the grid.  If
    ``Z`` keeps three cells from ``Y`` and two from such sides, the new
    GVD is the window's result on ``Z`` and the old GVD everywhere else;
    otherwise the window grows.  Proof, by induction over the
    sub-iterations: thinning only deletes, and decides each pixel from its
    3x3 neighbourhood, so two runs can come to differ at a pixel only if
    it is deleted in one of them and a neighbour already differs.  The
    new run differs from the old one only inside ``Z`` (it can spread only
    through ``Q``, and near ``Z`` the new run agrees with the window's),
    and from the window's run only inside ``Y`` (the same argument from
    the cut).  Disjoint windows do not interact: ``Z`` keeps two cells
    from the window's sides.  When the windows would cover much of the
    grid, the whole grid is thinned instead.
    """
    h, w = image.shape
    m = _THIN_MARGIN
    flip = np.zeros((h, w), bool)
    flip.reshape(-1)[flipped] = True
    first = np.stack([np.maximum(boxes[:, 0] - m, 0), np.minimum(boxes[:, 1] + m, h),
                      np.maximum(boxes[:, 2] - m, 0), np.minimum(boxes[:, 3] + m, w)], axis=1)
    first, _ = _merge_boxes(first)
    if int(((first[:, 1] - first[:, 0]) * (first[:, 3] - first[:, 2])).sum()) > whole / 3:
        pending = np.array([[0, h, 0, w]], np.int64)      # thinned whole below (their
        # components would merge the windows into most of the grid anyway)
    else:
        pending = _z_windows(image, skel, flip, boxes)
    accepted: list[tuple[list[int], np.ndarray, np.ndarray]] = []
    eight = np.ones((3, 3), bool)
    near = [(dy, dx) for dy in range(-2, 3) for dx in range(-2, 3) if dy or dx]
    gf = skel.reshape(-1)
    while len(pending):
        sizes = np.stack([pending[:, 1] - pending[:, 0], pending[:, 3] - pending[:, 2]], axis=1)
        if int(sizes.prod(axis=1).sum()) + sum(len(a[1]) for a in accepted) > whole:
            new = skeletonize(image)
            changed = np.flatnonzero(new != skel)
            skel[...] = new
            return changed
        off, shape = _pack(sizes, 3)
        shape = (shape[0] + 4, shape[1] + 4)    # room for the 5x5 look-up below
        off += 2
        mn = np.zeros(shape, bool)
        q = np.zeros(shape, bool)               # old marks the old run deleted, changed marks
        dz = np.zeros(shape, bool)              # changed marks
        ring = np.zeros(shape, bool)            # outermost ring of the sides inside the grid
        band = np.zeros(shape, bool)            # their two outermost rings
        wid = np.full(shape, -1, np.int64)
        for j, ((r0, r1, c0, c1), (y, x)) in enumerate(zip(pending.tolist(), off.tolist())):
            hh, ww = r1 - r0, c1 - c0
            sl = (slice(y, y + hh), slice(x, x + ww))
            f = flip[r0:r1, c0:c1]
            mn[sl] = image[r0:r1, c0:c1]
            q[sl] = ((mn[sl] ^ f) & ~skel[r0:r1, c0:c1]) | f
            dz[sl] = f
            wid[sl] = j
            if r0 > 0:
                ring[y, x:x + ww] = True
                band[y:y + 2, x:x + ww] = True
            if r1 < h:
                ring[y + hh - 1, x:x + ww] = True
                band[y + hh - 2:y + hh, x:x + ww] = True
            if c0 > 0:
                ring[y:y + hh, x] = True
                band[y:y + hh, x:x + 2] = True
            if c1 < w:
                ring[y:y + hh, x + ww - 1] = True
                band[y:y + hh, x + ww - 2:x + ww] = True
        sn = skeletonize(mn)
        q |= mn & ~sn                           # ... and what the window's run deleted
        lab, nlab = ndimage.label(q, eight)
        in_z = np.zeros(nlab + 1, bool)
        in_z[lab[dz]] = True
        in_y = np.zeros(nlab + 1, bool)
        in_y[lab[ring & q]] = True
        ys, xs = np.nonzero(in_z[lab])
        j = wid[ys, xs]
        bad = band[ys, xs]
        hit = np.zeros(nlab + 1, bool)           # Y components too close to a Z
        for dy, dx in near:
            lb = lab[ys + dy, xs + dx]
            close = in_y[lb]
            bad |= close
            hit[lb[close]] = True
        failed = np.unique(j[bad])
        ok = np.ones(len(pending), bool)
        ok[failed] = False
        keep = ok[j]
        if keep.any():
            jk, yk, xk = j[keep], ys[keep], xs[keep]
            g = (pending[jk, 0] + yk - off[jk, 0]) * w + pending[jk, 2] + xk - off[jk, 1]
            v = sn[yk, xk]
            order = np.argsort(jk, kind="stable")
            jk = jk[order]
            for k in np.nonzero(ok)[0].tolist():
                a, b = np.searchsorted(jk, k), np.searchsorted(jk, k, side="right")
                accepted.append((pending[k].tolist(), g[order[a:b]], v[order[a:b]]))
        if len(failed) == 0:
            break
        # grow each failed window around its Z and the Y components too
        # close to it (they reach the cut: the window grows across it)
        hy, hx = np.nonzero(hit[lab])
        zb = _group_boxes(np.concatenate([j, wid[hy, hx]]), np.concatenate([ys, hy]),
                          np.concatenate([xs, hx]), len(pending))[failed]
        fo = off[failed]
        fp = pending[failed]
        zb -= np.stack([fo[:, 0], fo[:, 0], fo[:, 1], fo[:, 1]], axis=1)
        gr = np.maximum(2 * m, (zb[:, 1] - zb[:, 0]) // 2)
        gc = np.maximum(2 * m, (zb[:, 3] - zb[:, 2]) // 2)
        grow = np.stack([np.clip(np.minimum(fp[:, 0], fp[:, 0] + zb[:, 0] - gr), 0, h),
                         np.clip(np.maximum(fp[:, 1], fp[:, 0] + zb[:, 1] + gr), 0, h),
                         np.clip(np.minimum(fp[:, 2], fp[:, 2] + zb[:, 2] - gc), 0, w),
                         np.clip(np.maximum(fp[:, 3], fp[:, 2] + zb[:, 3] + gc), 0, w)], axis=1)
        while True:                             # an accepted window they overlap joins them
            grow, _ = _merge_boxes(grow)
            hits = {i for i, (b, _, _) in enumerate(accepted)
                    if ((grow[:, 0] < b[1]) & (b[0] < grow[:, 1])
                        & (grow[:, 2] < b[3]) & (b[2] < grow[:, 3])).any()}
            if not hits:
                break
            grow = np.concatenate([grow, np.array([accepted[i][0] for i in hits], np.int64)])
            accepted = [a for i, a in enumerate(accepted) if i not in hits]
        pending = grow
    # the new GVD: each window's result on its Z, the old one elsewhere
    if not accepted:
        return np.zeros(0, np.int64)
    g = np.concatenate([a[1] for a in accepted])
    v = np.concatenate([a[2] for a in accepted])
    changed = np.unique(g[gf[g] != v])
    gf[g] = v
    return changed
