"""Zhang and Suen's thinning by passes over the pixels that can change:
from scratch (:func:`thin`), and with each pixel's deletion time and its
update (:class:`Thinning`).

``skimage.morphology.skeletonize`` (Zhang and Suen's parallel algorithm, the
one stage 2 uses; stage 3 thins the walls with :func:`thin`, the same
passes) deletes, pass after pass, the pixels whose 3 x 3
neighbourhood a look-up table marks, until a pass pair deletes nothing.
:class:`Thinning` runs the same passes, with the same table, on the pixels
that can change only (those next to a deletion), and keeps the pass at
which every pixel was deleted.  Those times are what makes a change local:
the state of the old run at any pass is known everywhere, so after a
change the new run is followed only on a window around it, with the old
run's states at its border, for as long as the two runs differ inside and
the border still changes.  The window grows when the difference reaches
its edge.  The result equals thinning the new image from scratch (each
pass decides a pixel from its neighbourhood, so a difference spreads at
most one pixel a pass; the tests compare with ``skeletonize``).

Examples
--------
>>> import numpy as np
>>> from skimage.morphology import skeletonize
>>> img = np.zeros((20, 30), bool); img[5:15, 3:27] = True
>>> th = Thinning(img)
>>> bool(np.array_equal(th.skeleton, skeletonize(img)))
True
>>> img[9:11, 14:16] = False                    # a hole
>>> changed = th.update(img, np.array([9 * 30 + 14, 9 * 30 + 15, 10 * 30 + 14, 10 * 30 + 15]))
>>> bool(np.array_equal(th.skeleton, skeletonize(img)))
True
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .windows import boxes_around

__all__ = ["Thinning", "thin"]

# skimage's table: 1 and 3 are deleted in a first pass, 2 and 3 in a second
_LUT = np.array([
    0, 0, 0, 1, 0, 0, 1, 3, 0, 0, 3, 1, 1, 0, 1, 3, 0, 0, 0, 0, 0, 0,
    0, 0, 2, 0, 2, 0, 3, 0, 3, 3, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 3, 0, 2, 2, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 2, 0,
    0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 3, 0, 2, 0, 0, 0, 3, 1,
    0, 0, 1, 3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 1, 3, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 1, 3, 0, 0,
    1, 3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 2, 3, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 3, 3,
    0, 1, 0, 0, 0, 0, 2, 2, 0, 0, 2, 0, 0, 0], np.uint8)
# the neighbours and their weights in the table's index
_NEIGHBOURS = ((-1, -1, 1), (-1, 0, 2), (-1, 1, 4), (0, 1, 8), (1, 1, 16), (1, 0, 32),
               (1, -1, 64), (0, -1, 128))
_WEIGHTS = np.array([k for _, _, k in _NEIGHBOURS], np.int32)
_NEVER = np.iinfo(np.int32).max       # the deletion time of a pixel never deleted
_EIGHT = np.ones((3, 3), bool)


def _offsets(width: int) -> np.ndarray:
    """The flat offsets of the neighbours in the table's order, in rows of ``width``."""
    return np.array([dr * width + dc for dr, dc, _ in _NEIGHBOURS], np.int64)


def _deleted(codes: np.ndarray, t: int) -> np.ndarray:
    v = _LUT[codes]
    return (v == 3) | (v == (1 if t % 2 == 0 else 2))


def thin(image: np.ndarray) -> np.ndarray:
    """``skimage.morphology.skeletonize(image)``, the same pixels, by passes
    over the pixels next to a deletion only: a thick obstacle (a building's
    core, drawn solid) takes as many passes as half its width, and
    skeletonize scans the whole image in each (half of segmenting
    office_h at 0.05 m a cell went to it; ``bench/topo.py``)."""
    image = np.asarray(image, bool)
    state = _padded(image)
    _thin(state, image.shape[1] + 2, None)
    h, w = image.shape
    return state.reshape(h + 2, w + 2)[1:-1, 1:-1].view(bool)     # no copy of the map


def _padded(image: np.ndarray) -> np.ndarray:
    h, w = image.shape
    state = np.zeros((h + 2) * (w + 2), np.uint8)
    state.reshape(h + 2, w + 2)[1:-1, 1:-1] = image
    return state


def _boundary(image: np.ndarray, rows: int = 512) -> np.ndarray:
    """The flat indices of the foreground pixels of ``image`` (padded: its
    border is background) with a background neighbour: the first pass's
    candidates, found a block of rows at a time (a map-sized temporary
    would add a byte a cell to stage 3's peak)."""
    h, w = image.shape
    out = []
    for r0 in range(1, h - 1, rows):
        r1 = min(r0 + rows, h - 1)
        block = image[r0 - 1:r1 + 1]
        inner = ndimage.binary_erosion(block, _EIGHT)[1:-1]
        out.append(np.flatnonzero(block[1:-1] & ~inner) + r0 * w)
    return np.concatenate(out) if out else np.zeros(0, np.int64)


def _thin(state: np.ndarray, w2: int, times: np.ndarray | None) -> int:
    """Zhang and Suen's passes on ``state`` (a padded image, flat, rows of
    ``w2``; 1 foreground), in place, until a pass pair deletes nothing;
    with ``times``, each deleted pixel's pass is written there.  Returns
    the number of passes."""
    offsets = _offsets(w2)
    active = _boundary(state.reshape(-1, w2).view(bool))
    t = 0
    removed = True
    while removed:
        removed = False
        for _ in range(2):
            if len(active) == 0:
                t += 1
                continue
            codes = (state[active[:, None] + offsets] * _WEIGHTS).sum(axis=1)
            gone = _deleted(codes, t)
            dl = active[gone]
            # the others stay candidates while the table marks them for
            # the other pass; neighbours of a deletion become ones
            stay = active[~gone & (_LUT[codes] != 0)]
            state[dl] = 0
            if times is not None:
                times[dl] = t
            t += 1
            if len(dl):
                removed = True
                nb = (dl[:, None] + offsets).ravel()
                nb = nb[state[nb] != 0]
                active = np.unique(np.concatenate([nb, stay]))
            else:
                active = stay
    return t


class Thinning:
    """The thinning of a binary image, with each pixel's deletion time.

    Parameters
    ----------
    image : ndarray of bool
        The image (True: foreground).

    Attributes
    ----------
    skeleton : ndarray of bool
        ``skimage.morphology.skeletonize(image)``.
    passes : int
        Passes run until the skeleton was stable (an upper bound after updates).
    """

    def __init__(self, image: np.ndarray) -> None:
        image = np.asarray(image, bool)
        h, w = image.shape
        self.shape = (h, w)
        self._w2 = w + 2
        state = _padded(image)
        self._image = state.copy()                   # the input, padded
        self._times = np.full(len(state), _NEVER, np.int32)
        self._times[state == 0] = -1                 # background: gone before pass 0
        self.passes = _thin(state, self._w2, self._times)
        self._state = state

    @property
    def skeleton(self) -> np.ndarray:
        """The thinned image (a copy)."""
        h, w = self.shape
        return self._state.reshape(h + 2, w + 2)[1:-1, 1:-1].astype(bool)

    def view(self) -> np.ndarray:
        """The thinned image as a read-only view: later updates change it."""
        h, w = self.shape
        v = self._state.reshape(h + 2, w + 2)[1:-1, 1:-1].view(bool)
        v.flags.writeable = False
        return v

    def update(self, image: np.ndarray, changed: np.ndarray) -> np.ndarray:
        """Thin ``image``, which differs from the last one at the cells
        ``changed`` (flat indices of the grid); returns the flat indices of
        the skeleton cells that changed.  Changes far apart are followed
        one cluster after the other."""
        h, w = self.shape
        changed = np.unique(np.asarray(changed, np.int64))
        if len(changed) == 0:
            return np.zeros(0, np.int64)
        values = np.asarray(image, bool).ravel()[changed].astype(np.uint8)
        out = []
        for r0, r1, c0, c1 in boxes_around(changed, self.shape, 0):
            rows, cols = changed // w, changed % w
            mine = (rows >= r0) & (rows < r1) & (cols >= c0) & (cols < c1)
            out.append(self._update_cluster(changed[mine], values[mine]))
        return np.unique(np.concatenate(out))

    def _update_cluster(self, changed: np.ndarray, new_in: np.ndarray) -> np.ndarray:
        h, w = self.shape
        w2 = self._w2
        rows, cols = changed // w, changed % w
        pc = (rows + 1) * w2 + cols + 1
        margin = 4
        while True:
            box = (max(int(rows.min()) - margin, 0), min(int(rows.max()) + margin + 1, h),
                   max(int(cols.min()) - margin, 0), min(int(cols.max()) + margin + 1, w))
            result = self._follow(box, pc, new_in)
            if result is not None:
                break
            margin *= 2
        cells, state, times = result
        self._image[pc] = new_in
        before = self._state[cells].copy()
        self._state[cells] = state
        self._times[cells] = times
        self.passes = max(self.passes, int(times[times != _NEVER].max(initial=-1)) + 1)
        diff = cells[before != state]
        return (diff // w2 - 1) * w + diff % w2 - 1

    def _follow(self, box: tuple[int, int, int, int], pc: np.ndarray, new_in: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """The new run on ``box`` (grid rows r0:r1, cols c0:c1), the old run's
        states around it; None when the runs come to differ at its edge."""
        h, w = self.shape
        w2 = self._w2
        r0, r1, c0, c1 = box
        # the box's cells and a ring of one around them, in padded coordinates
        rr = np.arange(r0, r1 + 2)          # padded rows r0 .. r1 + 1 (grid r0-1 .. r1)
        cc = np.arange(c0, c1 + 2)
        grid = (rr[:, None] * w2 + cc[None, :])
        bh, bw = grid.shape
        inner = np.zeros((bh, bw), bool)
        inner[1:-1, 1:-1] = True
        edge = np.zeros((bh, bw), bool)        # the box's own outermost cells
        edge[1:-1, 1:-1] = True
        edge[2:-2, 2:-2] = False
        # sides on the grid's frame cannot differ: the frame is background
        if r0 == 0:
            edge[1, :] = False
        if r1 == h:
            edge[-2, :] = False
        if c0 == 0:
            edge[:, 1] = False
        if c1 == w:
            edge[:, -2] = False
        edge &= inner
        flat = grid.ravel()
        inside = inner.ravel()
        at_edge = edge.ravel()
        cells = flat[inside]
        offs = _offsets(bw)
        oldt = self._times[flat]
        # the new run: the new image inside, the old run's states on the ring
        state = (oldt >= 0).astype(np.uint8)
        state[(pc // w2 - r0) * bw + pc % w2 - c0] = new_in
        newt = np.where(state != 0, _NEVER, -1).astype(np.int32)
        diff = inside & (state != (oldt >= 0))
        ndiff = int(diff.sum())
        if (diff & at_edge).any():
            return None
        # the old run's deletions, pass by pass
        finite = np.flatnonzero((oldt >= 0) & (oldt != _NEVER))
        by_time = finite[np.argsort(oldt[finite], kind="stable")]
        starts = np.searchsorted(oldt[by_time], np.arange(int(oldt[by_time].max(initial=-1)) + 2))
        ring_times = oldt[~inside]
        ring_last = int(ring_times[ring_times != _NEVER].max(initial=-1))
        inner_times = oldt[inside]
        old_last = int(inner_times[inner_times != _NEVER].max(initial=-1))
        on = np.flatnonzero(inside & (state != 0))
        active = on[(state[on[:, None] + offs] == 0).any(axis=1)]
        t = 0
        quiet = 0
        while True:
            if len(active):
                codes = (state[active[:, None] + offs] * _WEIGHTS).sum(axis=1)
                gone = _deleted(codes, t)
                dl = active[gone]
                stay = active[~gone & (_LUT[codes] != 0)]
            else:
                dl = stay = active
            state[dl] = 0
            newt[dl] = t
            ev = by_time[starts[t]:starts[t + 1]] if t + 1 < len(starts) else by_time[:0]
            ring_ev = ev[~inside[ev]]
            state[ring_ev] = 0                  # the ring follows the old run
            touched = np.unique(np.concatenate([dl, ev[inside[ev]]]))
            now = inside[touched] & (state[touched] != (oldt[touched] > t))
            ndiff += int(now.sum()) - int(diff[touched].sum())
            diff[touched] = now
            if (now & at_edge[touched]).any():
                return None
            t += 1
            quiet = quiet + 1 if len(dl) == 0 else 0
            if ndiff == 0:
                # the runs agree from here on: the old times hold for the rest
                still = newt == _NEVER
                newt[still] = oldt[still]
                break
            # still for a pass pair, and nothing around it or in the old run
            # changes any more: a fixed point of both passes
            if quiet >= 2 and t > ring_last and t > old_last:
                break
            changed = np.concatenate([dl, ring_ev])
            nb = (changed[:, None] + offs).ravel()
            nb = nb[(nb >= 0) & (nb < len(state))]
            nb = nb[inside[nb] & (state[nb] != 0)]
            active = np.unique(np.concatenate([nb, stay]))
        times = newt[inside]
        # a pixel is in the skeleton when it is foreground and never deleted
        return cells, (times == _NEVER).astype(np.uint8), times
