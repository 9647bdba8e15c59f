"""Stage 1: cleaning the occupancy grid (algorithm 9 of the thesis).

Unknown cells are resolved from a copy of the original states, so the result
does not depend on the scan order: an unknown cell with an occupied
8-neighbour becomes occupied; one whose eight neighbours are all free becomes
free (a speck of noise); any other unknown cell becomes occupied.  The last
rule departs from the literal algorithm, which frees every unknown cell that
touches no obstacle: on scanned maps that floods the unexplored outside of
the building into free space through gaps in the walls.  Free specks of
fewer than ``min_free`` cells are then occupied.

Examples
--------
>>> import numpy as np
>>> from pyengine.topo.grid import FREE, OCCUPIED, UNKNOWN
>>> cells = np.array([[1, 1, 1, 1],
...                   [1, 0, 2, 1],
...                   [1, 0, 0, 1],
...                   [1, 1, 1, 1]], np.uint8)
>>> clean_grid(cells, min_free=0).astype(int).tolist()
[[0, 0, 0, 0], [0, 1, 0, 0], [0, 1, 1, 0], [0, 0, 0, 0]]
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .grid import FREE, OCCUPIED, UNKNOWN

__all__ = ["clean_grid", "resolve_unknown", "drop_specks", "seal_gaps"]

_EIGHT = np.ones((3, 3), bool)


def clean_grid(cells: np.ndarray, *, min_free: int = 16) -> np.ndarray:
    """The free-space mask of a cleaned grid.

    Parameters
    ----------
    cells : ndarray of uint8
        Grid codes (FREE, OCCUPIED, UNKNOWN).
    min_free : int
        Free components of fewer cells than this become occupied.

    Returns
    -------
    ndarray of bool
        True where the cleaned grid is free.
    """
    return drop_specks(resolve_unknown(cells), min_free)


def resolve_unknown(cells: np.ndarray) -> np.ndarray:
    """The free-space mask with the unknown cells resolved (see the module
    documentation), before specks are dropped.  Each cell depends on its
    3 x 3 neighbourhood only."""
    free = cells == FREE
    unknown = cells == UNKNOWN
    if unknown.any():
        occupied = cells == OCCUPIED
        touches_occupied = ndimage.binary_dilation(occupied, _EIGHT)
        # all eight neighbours free (outside the grid counts as not free)
        padded = np.pad(free, 1, constant_values=False)
        neighbours_free = ndimage.minimum_filter(padded.astype(np.uint8), footprint=_ring(),
                                                 mode="constant", cval=0)[1:-1, 1:-1].astype(bool)
        free = free | (unknown & ~touches_occupied & neighbours_free)
    return free


def drop_specks(free: np.ndarray, min_free: int) -> np.ndarray:
    """``free`` without its 8-connected components of fewer than ``min_free`` cells."""
    if min_free > 1:
        labels, n = ndimage.label(free, structure=_EIGHT)
        if n:
            sizes = np.bincount(labels.ravel(), minlength=n + 1)
            small = sizes < min_free
            small[0] = False
            free = free & ~small[labels]
    return free


def _ring() -> np.ndarray:
    ring = np.ones((3, 3), bool)
    ring[1, 1] = False
    return ring


def seal_gaps(free: np.ndarray, size: int = 3) -> np.ndarray:
    """Free space with the gaps of thin, broken walls closed.

    Drawn maps have thin diagonal walls whose anti-aliasing leaves holes a
    cell or two wide, through which free space would leak from room to room.
    A morphological closing of the obstacles with a ``size`` x ``size``
    square fills them.  Stages 2 to 4 work on the sealed free space; every
    cell of the unsealed free space still gets a region in the end.
    """
    if size <= 1:
        return free
    square = np.ones((size, size), bool)
    obstacle = ndimage.binary_closing(~free, structure=square, border_value=1)
    return free & ~obstacle
