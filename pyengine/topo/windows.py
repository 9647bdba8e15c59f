"""Windows around changed cells, for the updates of :mod:`pyengine.topo.update`
and :mod:`pyengine.topo.thinning`: boxes ``(r0, r1, c0, c1)`` (half-open) of
grid rows and columns."""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .dynamic import _group_boxes, _merge_boxes

__all__ = ["Box", "boxes_around", "grow", "cells_in", "mask_of"]

Box = tuple[int, int, int, int]

_TILE = 16
_EIGHT = np.ones((3, 3), bool)


def boxes_around(flat: np.ndarray, shape: tuple[int, int], margin: int) -> list[Box]:
    """Half-open boxes ``(r0, r1, c0, c1)`` covering the cells ``flat`` (flat
    indices) with ``margin`` cells around them, one per cluster of cells
    (cells whose margins could overlap share a box); no two boxes meet."""
    if len(flat) == 0:
        return []
    rows, cols = flat // shape[1], flat % shape[1]
    k = _tile_reach(margin)
    tr, tc = rows // _TILE, cols // _TILE
    if tr.max() - tr.min() <= 2 * k + 1 and tc.max() - tc.min() <= 2 * k + 1:
        # every two tiles grown by k meet: one cluster (a door, a chair
        # moved), as _tile_boxes would find it, without its filter
        return [grow((int(rows.min()), int(rows.max()) + 1, int(cols.min()), int(cols.max()) + 1),
                     margin, shape)]
    return _tile_boxes(rows, cols, shape, margin)


def _tile_reach(margin: int) -> int:
    """How many tiles a tile is grown by, so that cells whose margins could
    overlap lie in tiles whose grown squares meet."""
    return 2 * margin // _TILE + 1


def _tile_boxes(rows: np.ndarray, cols: np.ndarray, shape: tuple[int, int], margin: int
                ) -> list[Box]:
    """:func:`boxes_around` of the cells at ``rows``, ``cols``: clusters of
    the tiles that hold them, each grown by :func:`_tile_reach` tiles."""
    h, w = shape
    k = _tile_reach(margin)
    tiles = np.zeros((-(-h // _TILE), -(-w // _TILE)), bool)
    tiles[rows // _TILE, cols // _TILE] = True
    grown = ndimage.maximum_filter(tiles, size=2 * k + 1, mode="constant", cval=False)
    lab, n = ndimage.label(grown, _EIGHT)
    box = _group_boxes(lab[rows // _TILE, cols // _TILE] - 1, rows, cols, n)
    box[:, 0] = np.maximum(box[:, 0] - margin, 0)
    box[:, 1] = np.minimum(box[:, 1] + margin, h)
    box[:, 2] = np.maximum(box[:, 2] - margin, 0)
    box[:, 3] = np.minimum(box[:, 3] + margin, w)
    # a cluster's box can hold another cluster (an L and what sits in its
    # corner): boxes that meet are one, so that every changed cell lies in
    # one box, at least margin cells inside it
    box, _ = _merge_boxes(box)
    return [tuple(b) for b in box.tolist()]


def grow(box: Box, k: int, shape: tuple[int, int]) -> Box:
    r0, r1, c0, c1 = box
    return max(r0 - k, 0), min(r1 + k, shape[0]), max(c0 - k, 0), min(c1 + k, shape[1])


def cells_in(box: Box, mask: np.ndarray, w: int) -> np.ndarray:
    """Flat grid indices of the cells of ``mask`` (a box-shaped array) in ``box``."""
    r0, _, c0, _ = box
    rr, cc = np.nonzero(mask)
    return (rr + r0) * w + cc + c0


def mask_of(flat: np.ndarray, box: Box, w: int) -> np.ndarray:
    """A box-shaped mask of the cells ``flat`` (flat indices) that lie in ``box``."""
    r0, r1, c0, c1 = box
    rr, cc = flat // w, flat % w
    inside = (rr >= r0) & (rr < r1) & (cc >= c0) & (cc < c1)
    mask = np.zeros((r1 - r0, c1 - c0), bool)
    mask[rr[inside] - r0, cc[inside] - c0] = True
    return mask
