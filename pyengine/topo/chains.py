"""The chains of a GVD, kept up to date as its cells change.

:func:`pyengine.topo.critical.gvd_chains` walks each chain of a skeleton
from the first of its two ends (in raster order of the node cell, then of
its neighbour), so a chain is a function of the skeleton along it only.
:class:`ChainIndex` keeps the chains with the cells and end pairs that find
them, and after GVD cells change walks again only the chains through the
changed cells or the node clusters around them, with the same rule; the
result is the chains ``gvd_chains`` finds on the new skeleton (tested in
``tests/test_topo_update.py`` through the segmentations).
"""
from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from .critical import _chain_paths, _neighbours, _unpad, node_mask, walk_chain

__all__ = ["ChainIndex"]


class ChainIndex:
    """The chains of a GVD (as :func:`~pyengine.topo.critical.gvd_chains`
    finds them), kept up to date as GVD cells change.

    Parameters
    ----------
    skeleton : ndarray of bool
        The GVD.
    paths : list of list of int, optional
        Its chains as :func:`~pyengine.topo.critical.gvd_chains` walks them
        (flat cells of the skeleton padded by one), when already walked;
        chain ``i`` is ``paths[i]``.
    """

    def __init__(self, skeleton: np.ndarray, paths: list[list[int]] | None = None) -> None:
        h, w = skeleton.shape
        self.shape = (h, w)
        self.w2 = w + 2
        padded = np.pad(skeleton, 1)
        # bytes for the walks (fast to index one by one), numpy views of
        # them for the vector steps
        self._on = bytearray(padded.ravel().astype(np.uint8).tobytes())
        self._node = bytearray(node_mask(padded).ravel().astype(np.uint8).tobytes())
        self.on = np.frombuffer(self._on, np.uint8)
        self.node = np.frombuffer(self._node, np.uint8)
        self.paths: dict[int, list[int]] = {}
        self.by_pair: dict[tuple[int, int], int] = {}
        # the chain through each cell, or the set of them where several
        # meet (node cells): a set for every cell would be most of the
        # index's memory, and of the time to make and drop it
        self.by_cell: dict[int, int | set[int]] = {}
        self._next = 0
        for path in (_chain_paths(skeleton) if paths is None else paths):
            self._add(path)

    def cells(self, cid: int) -> np.ndarray:
        """A chain's cells as (K, 2) rows and columns of the grid."""
        return _unpad(self.paths[cid], self.w2)

    def _add(self, path: list[int]) -> int:
        cid = self._next
        self._next += 1
        self.paths[cid] = path
        by_cell = self.by_cell
        for c in path:
            ids = by_cell.setdefault(c, cid)
            if ids != cid:
                if isinstance(ids, set):
                    ids.add(cid)
                else:
                    by_cell[c] = {ids, cid}
        if self.node[path[0]]:
            self.by_pair[(path[0], path[1])] = cid
            if len(path) >= 2 and self.node[path[-1]]:
                self.by_pair.setdefault((path[-1], path[-2]), cid)
        return cid

    def _remove(self, cid: int) -> list[int]:
        path = self.paths.pop(cid)
        by_cell = self.by_cell
        for c in path:
            ids = by_cell.get(c)
            if ids == cid:
                del by_cell[c]
            elif isinstance(ids, set):
                ids.discard(cid)
                if len(ids) == 1:
                    by_cell[c] = next(iter(ids))
        for key in ((path[0], path[1]), (path[-1], path[-2])):
            if self.by_pair.get(key) == cid:
                del self.by_pair[key]
        return path

    def chains_at(self, flat_padded: Iterable[int]) -> set[int]:
        """The chains through any of these (padded, flat) cells."""
        out: set[int] = set()
        for c in flat_padded:
            ids = self.by_cell.get(c)
            if isinstance(ids, set):
                out |= ids
            elif ids is not None:
                out.add(ids)
        return out

    def _cluster(self, cell: int, memo: dict[int, int]) -> int:
        """An id of the node cluster (8-connected node cells) of ``cell``."""
        if cell in memo:
            return memo[cell]
        todo, seen = [cell], {cell}
        while todo:
            c = todo.pop()
            for n in _neighbours(c, self.w2):
                if self.node[n] and n not in seen:
                    seen.add(n)
                    todo.append(n)
        key = min(seen)
        for c in seen:
            memo[c] = key
        return key

    def _order(self, pair: tuple[int, int]) -> tuple[int, int]:
        s, n = pair
        return s, _neighbours(s, self.w2).index(n)

    def _valid_start(self, pair: tuple[int, int], memo: dict[int, int]) -> bool:
        s, n = pair
        if not (self.node[s] and self.on[n]):
            return False
        return not (self.node[n] and self._cluster(n, memo) == self._cluster(s, memo))

    def update(self, changed: np.ndarray, skeleton: np.ndarray) -> tuple[set[int], set[int]] | None:
        """Take the new ``skeleton`` whose cells ``changed`` (flat grid
        indices) flipped.  Returns the ids of the chains removed and added,
        or None when a walk is not reversible here (then the caller builds
        the chains again)."""
        h, w = self.shape
        w2 = self.w2
        pc = (changed // w + 1) * w2 + changed % w + 1
        memo_old: dict[int, int] = {}
        ring = {n for c in pc.tolist() for n in _neighbours(c, w2)} | set(pc.tolist())
        # old node clusters around the change (a cluster that merges or
        # splits changes the chains between its cells)
        touched = {c for c in ring if self.node[c]}
        old_cluster_cells: set[int] = set()
        for c in touched:
            key = self._cluster(c, memo_old)
            old_cluster_cells |= {x for x, k in memo_old.items() if k == key}
        self.on[pc] = skeleton.ravel()[changed]
        ring_arr = np.fromiter(ring, np.int64, len(ring))
        ring_arr = ring_arr[(ring_arr >= 0) & (ring_arr < len(self.on))]
        count = np.zeros(len(ring_arr), np.int64)
        for dr, dc in ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)):
            nb = ring_arr + dr * w2 + dc
            ok = (nb >= 0) & (nb < len(self.on))
            count[ok] += self.on[nb[ok]]
        self.node[ring_arr] = self.on[ring_arr] & (count != 2).astype(np.uint8)
        memo: dict[int, int] = {}
        new_cluster_cells: set[int] = set()
        for c in ring:
            if self.node[c]:
                key = self._cluster(c, memo)
                new_cluster_cells |= {x for x, k in memo.items() if k == key}
        affected = self.chains_at(ring | old_cluster_cells | new_cluster_cells)
        starts = {c for c in ring | old_cluster_cells | new_cluster_cells if self.node[c]}
        loose: set[int] = set(c for c in ring if self.on[c])
        for cid in affected:
            path = self._remove(cid)
            for end in (path[0], path[-1]):
                if self.node[end]:
                    starts.add(end)
            loose.update(c for c in path if self.on[c])
        added: set[int] = set()
        for s in sorted(starts):
            for n in _neighbours(s, w2):
                pair = (s, n)
                if pair in self.by_pair or not self._valid_start(pair, memo):
                    continue
                path = walk_chain(self._on, self._node, w2, s, n)
                tail = (path[-1], path[-2])
                if self._valid_start(tail, memo):
                    back = walk_chain(self._on, self._node, w2, *tail)
                    if (back[-1], back[-2]) != pair:
                        return None             # not reversible: the caller starts again
                    if self._order(tail) < self._order(pair):
                        path = back
                if (path[0], path[1]) in self.by_pair:
                    continue
                added.add(self._add(path))
        # loops without a node, among the cells no chain covers now
        loose = {c for c in loose if self.on[c] and not self.node[c] and c not in self.by_cell}
        while loose:
            first = min(loose)
            todo, comp = [first], {first}
            while todo:
                c = todo.pop()
                for n in _neighbours(c, w2):
                    if self.on[n] and not self.node[n] and n not in comp:
                        comp.add(n)
                        todo.append(n)
            loose -= comp
            seen: set[int] = set()
            for cell in sorted(comp):
                if cell in seen or cell in self.by_cell:
                    continue
                nb = [n for n in _neighbours(cell, w2) if self.on[n]]
                if not nb:
                    continue
                path = walk_chain(self._on, self._node, w2, cell, nb[0])
                seen.update(path)
                added.add(self._add(path + [cell]))
        return affected, added
