"""Rooms that follow a changing map: the five stages updated after cell changes.

A robot's map changes while it runs: a door closes, a chair moves.
:class:`LiveSegmentation` keeps every stage of :func:`~pyengine.topo.pipeline.segment`
with what it needs to redo only the part a change reaches, and after each
:meth:`~LiveSegmentation.apply` its :attr:`~LiveSegmentation.segmentation`
equals (:func:`segmentations_equal`) what ``segment`` gives from scratch on
the changed map; the tests check this over random door closings and
openings and furniture moved.

Stage by stage, what an update recomputes:

1. *Cleaning*: unknown cells are resolved from their 3 x 3 neighbourhoods,
   on windows around the changed cells; a free component's size is
   measured again only where the change touches it, on a window wide
   enough that a component reaching its edge has at least ``min_free``
   cells (and so stays); the sealing closing is redone on windows with its
   own reach as margin.
2. *Distance map and GVD*: :class:`~pyengine.topo.dynamic.DynamicGVD`, which
   says which cells' distances and GVD membership changed.
3. *Critical points*: the GVD's chains are a function of the skeleton along
   them (:func:`~pyengine.topo.critical.gvd_chains` walks each from its
   first end), so only the chains through changed GVD cells are walked
   again, and only those and the chains whose clearance changed are
   searched for critical points.  The walls' skeleton is thinned again on
   a window around the change (:class:`~pyengine.topo.thinning.Thinning`);
   a jamb line is redone for the wall tips within its reach of a change.
4. *Regions*: the doorway lines of changed critical points are cut in or
   out; the components are labelled again on a window around each change
   and joined to the old components they meet at its edge (on the box of
   those components when one meets it twice), so that a region keeps its
   identity where the change does not touch it; the cells left out (cuts,
   specks) are given their nearest region on windows around the change.
5. *Rooms*: the measures of the merge (borders between regions, their
   clearances and areas, whether a doorway ends on a wall) are kept per
   region and per pair and redone where the regions changed; the merge
   itself, on the region graph, is cheap and runs whole.

When a change is large (more than ``full_fraction`` of the grid's cells), an
update segments from scratch instead, which is then as fast.  Segmenting
from scratch runs :func:`~pyengine.topo.pipeline.segment`'s own code and
keeps what its stages made, without copies; the rest of what an update
needs (the dynamic GVD, the chains' index, the components with stable
ids, the cells each region owns, the merge's measures) is made from it
when the next update comes, so that a change that segments from scratch
costs what ``segment`` costs, and the check of the change.

Examples
--------
>>> from pyengine.topo.synth import generate_floor_plan
>>> plan = generate_floor_plan(3)
>>> live = LiveSegmentation(plan.grid)
>>> door = plan.doors[0]
>>> report = live.apply(set_cells=door.cells)          # the door closes
>>> report.full, segmentations_equal(live.segmentation, segment(live.grid))
(False, True)
"""
from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from scipy import ndimage

from .clean import resolve_unknown, seal_gaps
from .chains import ChainIndex
from .critical import CriticalPoint, chain_points, jamb_at, near_free, wall_tips
from .critical import thickness as thickness_at
from .dynamic import DynamicGVD, _as_cells
from .grid import FREE, OCCUPIED, MapError, OccupancyGrid, check_usable
from .gvd import DIRECTIONS, DistanceMap
from .merge import Rooms, merge_regions, obstacle_sizes, on_wall, region_maxima, room_labels
from .pipeline import (CellParameters, Parameters, Segmentation, _Clock, _first_stages,
                       _regions_and_rooms)
from .pipeline import segment  # noqa: F401 (the examples)
from .regions import (Doorway, Regions, border_pairs, doorway_line, doorway_probes,
                      ordered_adjacency, pair_counts)
from .thinning import Thinning
from .windows import boxes_around, cells_in, grow, mask_of

__all__ = ["LiveSegmentation", "UpdateReport", "segmentations_equal"]

log = logging.getLogger(__name__)

_FOUR = ndimage.generate_binary_structure(2, 1)
_EIGHT = np.ones((3, 3), bool)
# what a LiveSegmentation keeps across a rebuild: its settings and the map
_SETTINGS = ("params", "merge", "full_fraction", "max_clusters", "_meta", "_p", "_cells")


@dataclass(frozen=True)
class UpdateReport:
    """What one :meth:`LiveSegmentation.apply` did.

    Attributes
    ----------
    set_cells, cleared_cells : int
        Grid cells that became occupied, and free (requests that changed
        nothing are not counted).
    full : bool
        The map was segmented from scratch (a large change).
    seconds : float
        Wall-clock time of the update.
    stages : dict of str to float
        Time per stage (``clean``, ``gvd``, ``critical``, ``regions``, ``merge``).
    """

    set_cells: int = 0
    cleared_cells: int = 0
    full: bool = False
    seconds: float = 0.0
    stages: dict[str, float] = field(default_factory=dict)


def segmentations_equal(a: Segmentation, b: Segmentation) -> bool:
    """Whether two segmentations of the same map agree at every stage: the
    cleaned and sealed grids, the distance map and GVD, the critical points,
    the regions with their doorways, and the rooms with their names."""
    return bool(np.array_equal(a.grid.cells, b.grid.cells)
                and np.array_equal(a.free, b.free) and np.array_equal(a.sealed, b.sealed)
                and np.array_equal(a.distance.dist2, b.distance.dist2)
                and np.array_equal(a.distance.obst_r, b.distance.obst_r)
                and np.array_equal(a.distance.obst_c, b.distance.obst_c)
                and np.array_equal(a.gvd, b.gvd) and a.critical == b.critical
                and a.regions.count == b.regions.count
                and np.array_equal(a.regions.labels, b.regions.labels)
                and np.array_equal(a.regions.cut, b.regions.cut)
                and a.regions.doors == b.regions.doors
                and np.array_equal(a.rooms.labels, b.rooms.labels)
                and a.rooms.names == b.rooms.names and a.rooms.members == b.rooms.members)


class LiveSegmentation:
    """A map's segmentation, kept up to date as its cells change.

    Parameters
    ----------
    grid : OccupancyGrid
        The map as it is now.
    params : Parameters
        As for :func:`~pyengine.topo.pipeline.segment`.
    merge : {"auto", "none"}
        Stage 5's mode (the others take labels that name regions of one
        segmentation).
    full_fraction : float
        An update whose changes, with 8 cells around each, cover more than
        this fraction of the grid segments from scratch ...
    max_clusters : int
        ... and so does one whose changes lie in more than this many places
        (clusters of cells near each other): each place costs about a
        hundredth of segmenting a million cells from scratch, on the
        machine of ``bench/topo_update.py``, whose scattered changes show
        where an update stops paying.

    Raises
    ------
    MapError
        As :func:`~pyengine.topo.pipeline.segment` does.
    ValueError
        Another merge mode, or a ``full_fraction`` not in (0, 1].
    """

    def __init__(self, grid: OccupancyGrid, *, params: Parameters = Parameters(),
                 merge: Literal["auto", "none"] = "auto", full_fraction: float = 0.02,
                 max_clusters: int = 24) -> None:
        if merge not in ("auto", "none"):
            raise ValueError(f"merge={merge!r}: a live segmentation merges 'auto' or 'none'")
        if not 0 < full_fraction <= 1:
            raise ValueError(f"full_fraction={full_fraction}: a fraction in (0, 1]")
        if max_clusters < 1:
            raise ValueError(f"max_clusters={max_clusters}: one or more")
        self.max_clusters = int(max_clusters)
        check_usable(grid, grid.source or "map")
        self.params = params
        self.merge: Literal["auto", "none"] = merge
        self.full_fraction = float(full_fraction)
        self._meta = grid
        self._p: CellParameters = params.in_cells(grid.resolution)
        self._build(np.array(grid.cells, np.uint8))
        self._complete()

    # ------------------------------------------------------------------ state
    @property
    def grid(self) -> OccupancyGrid:
        """The map as it is now."""
        return replace(self._meta, cells=self._cells.copy())

    @property
    def segmentation(self) -> Segmentation:
        """The current segmentation (a snapshot: later updates do not change it)."""
        return self._seg

    # ------------------------------------------------------------ from scratch
    def _build(self, cells: np.ndarray) -> None:
        """Every stage from scratch, the code of :func:`~pyengine.topo.pipeline.segment`,
        keeping what stages 1 to 3 made; :meth:`_complete` makes the rest of
        what an update needs from it when one comes."""
        clock = _Clock(self._meta.source or "map")
        self._cells = cells
        st = _first_stages(cells, self._p, clock, keep=True)
        self._pre, self._free, self._sealed = st.pre, st.free, st.sealed
        self._obstacle = st.obstacle
        # what the dynamic GVD is made of (by _complete)
        self._gvd_parts: tuple[DistanceMap, np.ndarray, np.ndarray] | None = (
            st.dmap, st.marks, st.skeleton)        # type: ignore[assignment]
        # the chains' paths, numbered as ChainIndex numbers them when made
        # from the same paths, and each one's critical points
        self._paths: list[list[int]] | None = st.paths
        self._chain_cps = st.by_chain
        # the walls' skeleton and each tip's jamb line; the thinning with
        # deletion times, which an update needs, is made at the first
        # update (it costs twice the skeleton, and a map may never change)
        self._walls = st.walls
        self._wall_thinning: Thinning | None = None
        self._tips = st.tips
        # the snapshot holds these arrays, as segment's holds its own;
        # _complete copies them before an update changes them
        self._seg = _regions_and_rooms(replace(self._meta, cells=cells.copy()), st.free,
                                       st.sealed, st.dmap, st.skeleton, st.critical, clock,
                                       merge=self.merge, params=self.params)
        self._in_wall: dict[tuple[int, int], bool] = {}    # made by _complete
        self._ready = False

    def _complete(self) -> None:
        """The state an update needs beyond :meth:`_build`'s: the chains'
        index, the regions' components with stable ids, the cells each
        region owns, the measures of the merge."""
        p = self._p
        h, w = self._cells.shape
        # the snapshot of _build holds these arrays: an update changes copies
        self._pre, self._free, self._sealed = self._pre.copy(), self._free.copy(), self._sealed.copy()
        assert self._gvd_parts is not None and self._paths is not None
        dmap, marks, skeleton = self._gvd_parts
        self._gvd_parts = None
        self._dyn = DynamicGVD.from_parts(self._sealed, dmap, marks, skeleton,
                                          separation=p.separation)
        self._dist = np.sqrt(self._dyn.dist2)
        self._gvd_cps: dict[tuple[int, int], list] = {}
        for pts in self._chain_cps.values():
            self._count_points(pts, +1)
        self._jamb_by_mid: dict[tuple[int, int], set[int]] = {}
        for tip, (cp, _) in self._tips.items():
            if cp is not None:
                self._jamb_by_mid.setdefault((cp.row, cp.col), set()).add(tip)
        self._chains = ChainIndex(self._dyn.gvd, paths=self._paths)
        self._paths = None
        cps = self._critical()
        self._cutcount = np.zeros((h, w), np.int32)
        self._lines: dict[CriticalPoint, np.ndarray] = {}
        for cp in cps:
            self._cut(cp, +1)
        base = self._sealed & (self._cutcount == 0)
        lab, n = ndimage.label(base, _FOUR)
        # components have stable ids (-1: none); for each, its size, its
        # first cell in raster order (the order of the regions' ids) and a
        # bounding box that holds it
        self._comp = (lab - 1).astype(np.int32)
        self._next_id = n
        self._size = np.bincount(lab.ravel(), minlength=n + 1)[1:].astype(np.int64)
        self._order = _first_cells(lab, n)          # raster order: the first cell
        self._bbox = _label_boxes(lab, n)
        kept = self._size >= p.min_region
        self._labelled = base & np.append(kept, False)[self._comp]
        orphans = self._free & ~self._labelled
        self._src = np.full(h * w, -1, np.int64)
        self._orphan_reach = 0
        if orphans.any():
            d, (ir, ic) = ndimage.distance_transform_edt(~self._labelled, return_indices=True)
            of = np.flatnonzero(orphans)
            self._src[of] = (ir.ravel()[of] * w + ic.ravel()[of])
            self._orphan_reach = int(math.ceil(float(d.ravel()[of].max())))
        own = np.where(self._labelled.ravel(), self._comp.ravel(), np.int32(-1))
        of = np.flatnonzero(self._src >= 0)
        own[of] = self._comp.ravel()[self._src[of]]
        self._owner = own.reshape(h, w)
        self._probes = {cp: self._probe(cp) for cp in cps}
        self._adjacency = pair_counts(self._owner, none=-1)
        at = own >= 0
        ids, counts = np.unique(own[at], return_counts=True)
        self._area: dict[int, int] = dict(zip(ids.tolist(), counts.tolist()))
        # each region's largest clearance, and a cell that has it
        self._scale: dict[int, tuple[float, int]] = {}
        if len(ids):
            dist = self._dist.ravel()
            top = region_maxima(dist, own + 1, self._next_id)      # owner -1 -> 0
            cells = np.flatnonzero(at & (dist == top[own + 1]))
            u, first = np.unique(own[cells], return_index=True)
            self._scale = {i: (float(top[i + 1]), int(cells[k]))
                           for i, k in zip(u.tolist(), first.tolist())}
        self._in_wall = {}
        if self.merge == "auto":
            sizes = obstacle_sizes(self._obstacle)
            for cp in cps:
                for end in cp.ends:
                    if end not in self._in_wall:
                        self._in_wall[end] = on_wall(sizes, end, (h, w), p.min_wall)
        self._ready = True

    def _points_of(self, cid: int) -> list[CriticalPoint]:
        """The critical points of chain ``cid``."""
        return chain_points(self._chains.cells(cid), self._dist, self._dyn.distance_map,
                            **self._p.point_args())

    def _count_points(self, pts: list[CriticalPoint], sign: int) -> None:
        for cp in pts:
            key = (cp.row, cp.col)
            entry = self._gvd_cps.setdefault(key, [0, cp])
            entry[0] += sign
            if sign > 0:
                entry[1] = cp
            if entry[0] == 0:
                del self._gvd_cps[key]

    def _set_tip(self, tip: int, result: tuple[CriticalPoint | None, int] | None) -> None:
        old = self._tips.pop(tip, None)
        if old is not None and old[0] is not None:
            mids = self._jamb_by_mid[(old[0].row, old[0].col)]
            mids.discard(tip)
            if not mids:
                del self._jamb_by_mid[(old[0].row, old[0].col)]
        if result is not None:
            self._tips[tip] = result
            if result[0] is not None:
                self._jamb_by_mid.setdefault((result[0].row, result[0].col), set()).add(tip)

    def _critical(self) -> list[CriticalPoint]:
        gvd_points = [self._gvd_cps[k][1] for k in sorted(self._gvd_cps)]
        jambs = [self._tips[max(tips)][0] for _, tips in sorted(self._jamb_by_mid.items())]
        return gvd_points + jambs      # type: ignore[operator]

    def _cut(self, cp: CriticalPoint, sign: int) -> np.ndarray:
        w = self._cells.shape[1]
        if sign > 0:
            rr, cc = doorway_line(cp, self._cells.shape)
            flat = rr * w + cc          # a cell twice counts once, in and out alike
            self._lines[cp] = flat
        else:
            flat = self._lines.pop(cp)
        self._cutcount.reshape(-1)[flat] += sign
        return flat

    def _probe(self, cp: CriticalPoint) -> tuple[int, int]:
        w = self._cells.shape[1]
        a, b = doorway_probes(cp, self._free)
        return (a[0] * w + a[1] if a else -1, b[0] * w + b[1] if b else -1)

    def _assemble(self, cps: list[CriticalPoint], clock: _Clock) -> Segmentation:
        """The Segmentation of the current state."""
        h, w = self._cells.shape
        kept_ids = np.array(sorted(self._area, key=lambda i: self._order[i]), np.int64)
        n = len(kept_ids)
        rank = np.zeros(self._next_id + 1, np.int32)   # index -1 (none) is the last: 0
        rank[kept_ids] = np.arange(1, n + 1, dtype=np.int32)
        labels = np.take(rank, self._owner)   # as rank[owner], faster
        own = self._owner.ravel()
        probes = np.array([self._probes[cp] for cp in cps], np.int64).reshape(-1, 2)
        sides = np.where(probes >= 0, rank[own[np.maximum(probes, 0)]], 0)
        doors = [Doorway(cp, (min(a, b), max(a, b)))
                 for cp, (a, b) in zip(cps, sides.tolist()) if a and b and a != b]
        cut = self._sealed & (self._cutcount > 0)
        regions = Regions(labels, n, doors, cut)
        adjacency = ordered_adjacency(self._adjacency, rank)
        if self.merge == "auto":
            areas = np.zeros(n + 1, np.int64)
            areas[rank[kept_ids]] = [self._area[i] for i in kept_ids.tolist()]
            scale = {int(rank[i]): self._scale[i][0] for i in kept_ids.tolist()}
            door_facts = [(d.regions, d.point.clearance, d.point.kind,
                           self._wall_at(d.point.ends[0]) and self._wall_at(d.point.ends[1]))
                          for d in doors]
            p = self._p
            names = room_labels(n, scale, door_facts, adjacency, areas, door_ratio=p.door_ratio,
                                min_room_area=p.min_room_area, jamb_door=p.jamb_door,
                                furniture_ratio=p.furniture_ratio)
        else:
            names = {}
        rooms = merge_regions(labels, names, adjacency, count=n)
        if self.merge == "auto":
            rooms = Rooms(rooms.labels, {k: f"room_{k}" for k in rooms.names}, rooms.members)
        clock.lap("merge")
        dmap = DistanceMap(self._dyn.dist2.copy(), self._dyn.obst_r.copy(), self._dyn.obst_c.copy())
        grid = replace(self._meta, cells=self._cells.copy())
        return Segmentation(grid, self._free.copy(), self._sealed.copy(), dmap, self._dyn.gvd.copy(),
                            cps, regions, rooms, self.merge, dict(clock.seconds))

    # ----------------------------------------------------------------- updates
    def apply(self, set_cells: object = None, clear_cells: object = None) -> UpdateReport:
        """Make ``set_cells`` occupied and ``clear_cells`` free, and update.

        Parameters
        ----------
        set_cells, clear_cells : (K, 2) array or sequence of (row, col), optional
            Grid cells.

        Returns
        -------
        UpdateReport

        Raises
        ------
        ValueError
            A cell outside the grid, a badly shaped argument, a cell in both
            lists; or a change that leaves no room (a MapError: the state is
            the one before the call).
        """
        t0 = time.perf_counter()
        h, w = self._cells.shape
        s = _as_cells(set_cells, (h, w), "set_cells")      # type: ignore[arg-type]
        c = _as_cells(clear_cells, (h, w), "clear_cells")  # type: ignore[arg-type]
        sf, cf = s[:, 0] * w + s[:, 1], c[:, 0] * w + c[:, 1]
        if len(sf) and len(cf):
            both = np.intersect1d(sf, cf, assume_unique=True)     # each is distinct cells
            if len(both):
                raise ValueError(f"cell {(int(both[0] // w), int(both[0] % w))} is both set "
                                 "and cleared")
        flat = self._cells.reshape(-1)
        sf, cf = sf[flat[sf] != OCCUPIED], cf[flat[cf] != FREE]
        if len(sf) + len(cf) == 0:
            return UpdateReport(seconds=time.perf_counter() - t0)
        changed = np.concatenate([sf, cf])
        old = flat[changed]             # put back if the change leaves no room
        flat[sf] = OCCUPIED
        flat[cf] = FREE
        try:
            if len(changed) > self.full_fraction * h * w:     # the boxes cover them all
                places, area = [], len(changed)
            else:
                places = boxes_around(changed, (h, w), 8)
                area = sum((r1 - r0) * (c1 - c0) for r0, r1, c0, c1 in places)
            if (area > self.full_fraction * h * w or len(places) > self.max_clusters):
                self._rebuild()
                full = True
            else:
                full = self._update(changed)
        except MapError:
            flat[changed] = old
            self._rebuild()
            raise
        seconds = time.perf_counter() - t0
        log.info("%s: %d cells set, %d cleared: rooms updated in %.3f s%s",
                 self._meta.source or "map", len(sf), len(cf), seconds,
                 " (from scratch)" if full else "")
        return UpdateReport(len(sf), len(cf), full, seconds, dict(self._seg.seconds))

    def _rebuild(self) -> None:
        # the old state goes first, all of it: its Python objects would
        # slow every garbage collection of the build down (by 10 to 40% on
        # a 1 M-cell plan with 100,000 scattered obstacles, when the
        # chains' index held a set for every GVD cell), and with its
        # arrays still held a 1 M-cell build measured 2 to 3% slower
        for name in [k for k in vars(self) if k not in _SETTINGS]:
            del vars(self)[name]
        self._build(self._cells)

    def _update(self, changed: np.ndarray) -> bool:
        """Redo what ``changed`` (flat indices of grid cells) reaches; returns
        whether that took a rebuild after all."""
        p = self._p
        h, w = self._cells.shape
        clock = _Clock(self._meta.source or "map")
        if not self._ready:
            self._complete()
        # ---- stage 1
        pre_changed = self._update_pre(changed)
        free_changed = self._update_free(pre_changed)
        sealed_changed = self._update_sealed(free_changed)
        clock.lap("clean")
        if len(sealed_changed) == 0 and len(free_changed) == 0:
            self._seg = replace(self._seg, grid=replace(self._meta, cells=self._cells.copy()),
                                seconds=dict(clock.seconds))
            return False
        # ---- stage 2
        now_free = self._sealed.reshape(-1)[sealed_changed]
        st = self._dyn.apply(set_cells=np.stack(divmod(sealed_changed[~now_free], w), axis=1),
                             remove_cells=np.stack(divmod(sealed_changed[now_free], w), axis=1))
        dist_cells = st.dist_cells
        self._dist.reshape(-1)[dist_cells] = np.sqrt(self._dyn.dist2.reshape(-1)[dist_cells])
        clock.lap("gvd")
        # ---- stage 3
        if p.max_jamb_gap > 0 and self._wall_thinning is None:
            self._wall_thinning = Thinning(self._obstacle)
            self._walls = self._wall_thinning.view()
        self._obstacle.reshape(-1)[sealed_changed] = ~self._sealed.reshape(-1)[sealed_changed]
        old_cps = set(self._critical())
        result = self._chains.update(st.gvd_cells, self._dyn.gvd) if len(st.gvd_cells) else (set(), set())
        if result is None:
            self._rebuild()
            return True
        removed, added = result
        for cid in removed:
            self._count_points(self._chain_cps.pop(cid), -1)
        redo = set(added)
        if len(dist_cells):
            # chains whose clearance changed, or that of the cells a
            # doorway's ends are read from (end_window around a point)
            square = np.ones((2 * p.end_window + 1,) * 2, bool)
            cells = []
            for box in boxes_around(dist_cells, (h, w), p.end_window):
                near = ndimage.binary_dilation(mask_of(dist_cells, box, w), square)
                cells.append(cells_in(box, near & self._dyn.gvd[box[0]:box[1], box[2]:box[3]], w))
            cells = np.concatenate(cells)
            padded = (cells // w + 1) * (w + 2) + cells % w + 1
            redo |= self._chains.chains_at(padded.tolist()) - set(added)
            for cid in redo - set(added):
                self._count_points(self._chain_cps.pop(cid), -1)
        for cid in redo:
            pts = self._points_of(cid)
            self._chain_cps[cid] = pts
            self._count_points(pts, +1)
        if p.max_jamb_gap > 0:
            self._update_jambs(sealed_changed)
        cps = self._critical()
        clock.lap("critical")
        # ---- stage 4
        new_cps = set(cps)
        gone, came = old_cps - new_cps, new_cps - old_cps
        cut_cells = [self._cut(cp, -1) for cp in gone] + [self._cut(cp, +1) for cp in came]
        for cp in gone:
            self._probes.pop(cp, None)
        base_changed = np.unique(np.concatenate([sealed_changed, *cut_cells]))
        comp_changed, crossed = self._update_components(base_changed)
        owner_changed, owner_was = self._update_owners(base_changed, comp_changed, crossed,
                                                       free_changed)
        for cp in came:
            self._probes[cp] = self._probe(cp)
        if len(free_changed):
            near = set(_near_points(free_changed, (h, w), 8, cps))
            for cp in near:
                self._probes[cp] = self._probe(cp)
        self._update_measures(owner_changed, owner_was, dist_cells)
        if self.merge == "auto":
            self._update_walls(sealed_changed, cps)
        clock.lap("regions")
        self._seg = self._assemble(cps, clock)
        return False

    # stage 1 -------------------------------------------------------------
    def _update_pre(self, changed: np.ndarray) -> np.ndarray:
        """Resolve the unknown cells again around ``changed``; returns the
        cells whose pre-cleaning free state changed."""
        return _redo(self._pre, self._cells, changed, 1, 2, resolve_unknown)

    def _update_free(self, pre_changed: np.ndarray) -> np.ndarray:
        """Drop the specks again where the pre-cleaning state changed; returns
        the cells whose free state changed."""
        h, w = self._cells.shape
        min_free = self._p.min_free
        if min_free <= 1:
            diff = np.flatnonzero(self._free.ravel()[pre_changed] != self._pre.ravel()[pre_changed])
            self._free.reshape(-1)[pre_changed] = self._pre.reshape(-1)[pre_changed]
            return pre_changed[diff]
        out = []
        for box in boxes_around(pre_changed, (h, w), min_free + 3):
            r0, r1, c0, c1 = box
            pre = self._pre[r0:r1, c0:c1]
            lab, n = ndimage.label(pre, _EIGHT)
            touch = ndimage.binary_dilation(mask_of(pre_changed, box, w), _EIGHT)
            redo = np.zeros(n + 1, bool)
            redo[lab[touch]] = True
            redo[0] = False
            # a component reaching the box's edge inside the grid has a path
            # of more than min_free cells from the change: it stays
            edge = _reaching(lab, n, box, (h, w))
            sizes = np.bincount(lab.ravel(), minlength=n + 1)
            keep = edge | (sizes >= min_free)
            cur = self._free[r0:r1, c0:c1]
            new = cur.copy()
            zone = redo[lab]
            new[zone] = keep[lab[zone]]
            new[touch & ~pre] = False
            diff = new != cur
            if diff.any():
                out.append(cells_in(box, diff, w))
                cur[...] = new
        return np.unique(np.concatenate(out)) if out else np.zeros(0, np.int64)

    def _update_sealed(self, free_changed: np.ndarray) -> np.ndarray:
        """Seal the gaps again around the changed free cells; returns the
        cells whose sealed state changed."""
        h, w = self._cells.shape
        size = self._p.seal
        if size <= 1:
            diff = free_changed[self._sealed.ravel()[free_changed] != self._free.ravel()[free_changed]]
            self._sealed.reshape(-1)[free_changed] = self._free.reshape(-1)[free_changed]
            return diff
        return _redo(self._sealed, self._free, free_changed, 2 * size, 2 * size + 2,
                     lambda free: seal_gaps(free, size))

    # stage 3: jambs --------------------------------------------------------
    def _update_jambs(self, sealed_changed: np.ndarray) -> None:
        """Re-thin the walls and redo the jamb lines of the tips a change reaches."""
        p = self._p
        h, w = self._cells.shape
        wall_changed = self._wall_thinning.update(self._obstacle, sealed_changed)
        zone = np.unique(np.concatenate([sealed_changed, wall_changed]))
        if len(zone) == 0:
            return
        max_wall = p.max_jamb_wall
        reach = int(math.ceil(p.max_jamb_gap + 2 * max_wall + p.min_jamb_stub)) + int(max_wall) + 6
        cache: dict[tuple[int, int], float] = {}

        def thickness(q: tuple[int, int]) -> float:
            if q not in cache:
                cache[q] = thickness_at(self._obstacle, q, max_wall)
            return cache[q]

        todo: set[int] = set()
        # tips whose line may have changed
        if self._tips:
            tips = np.fromiter(self._tips, np.int64, len(self._tips))
            looked = np.array([self._tips[t][1] for t in tips.tolist()], np.int64)
            tr, tc = tips // w, tips % w
            for box in boxes_around(zone, (h, w), 0):
                r0, r1, c0, c1 = box
                dist = np.maximum(np.maximum(r0 - tr, tr - (r1 - 1)), np.maximum(c0 - tc, tc - (c1 - 1)))
                todo.update(tips[dist <= reach + 2 * looked + 2].tolist())
        # cells that may have become or stopped being tips: the tips of a
        # window (wall_tips, as segmenting from scratch finds them) wide
        # enough that its edge changes none in the box
        for box in boxes_around(zone, (h, w), int(max_wall) + 2):
            r0, r1, c0, c1 = box
            q0, q1, p0, p1 = grow(box, int(math.ceil(max_wall)) + 2, (h, w))
            ends = wall_tips(self._walls[q0:q1, p0:p1], self._obstacle[q0:q1, p0:p1], max_wall)
            rr, cc = ends[:, 0] + q0, ends[:, 1] + p0
            inside = (rr >= r0) & (rr < r1) & (cc >= c0) & (cc < c1)
            todo.update((rr[inside] * w + cc[inside]).tolist())
            gone = [t for t in self._tips if r0 <= t // w < r1 and c0 <= t % w < c1]
            todo.update(gone)
        order = sorted(todo)
        args = self._p.jamb_args()
        cells = np.array([divmod(t, w) for t in order], np.int64).reshape(-1, 2)
        thin = near_free(self._obstacle, cells, max_wall)
        for t, (r, c), is_thin in zip(order, cells.tolist(), thin.tolist()):
            is_end = self._walls[r, c] and _skeleton_degree(self._walls, r, c) == 1
            if not is_end or not is_thin:
                self._set_tip(t, None)
            else:
                self._set_tip(t, jamb_at(r, c, self._sealed, self._walls, thickness, **args))

    # stage 4 -------------------------------------------------------------
    def _update_components(self, base_changed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The regions' components after the cells ``base_changed`` changed,
        keeping the old ids where a component is still the one it was;
        returns the cells whose component id changed, and the ids that
        became or stopped being big enough for a region.  Each cluster of
        changes is labelled on a window; where an old component meets it at
        two places (it may or may not go round outside), on the box of the
        old components it meets (:meth:`_components_around`)."""
        h, w = self._cells.shape
        if len(base_changed) == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        was_kept = self._size >= self._p.min_region
        old_ids = len(self._size)
        changed = [self._components_in(box) for box in boxes_around(base_changed, (h, w), 2)]
        kept = self._size >= self._p.min_region
        was = np.zeros(len(kept), bool)
        was[:old_ids] = was_kept
        return np.unique(np.concatenate(changed)), np.flatnonzero(was != kept)

    def _components_in(self, box: tuple[int, int, int, int]) -> np.ndarray:
        """Label the components on ``box`` (a cluster of changes with two
        cells around it, so that its outermost cells are unchanged) and
        join them to the old components they meet there; the cells whose
        id changed."""
        h, w = self._cells.shape
        r0, r1, c0, c1 = box
        base = self._sealed[r0:r1, c0:c1] & (self._cutcount[r0:r1, c0:c1] == 0)
        lab, n = ndimage.label(base, _FOUR)
        old = self._comp[r0:r1, c0:c1]
        ring = np.zeros(base.shape, bool)      # the sides that go on outside the box
        if r0 > 0:
            ring[0] = True
        if r1 < h:
            ring[-1] = True
        if c0 > 0:
            ring[:, 0] = True
        if c1 < w:
            ring[:, -1] = True
        at = ring & (lab > 0)
        meets: dict[int, set[int]] = {}        # window component -> old ids it meets
        met_by: dict[int, set[int]] = {}
        for j, x in set(zip(lab[at].tolist(), old[at].tolist())):
            meets.setdefault(j, set()).add(x)
            met_by.setdefault(x, set()).add(j)
        if any(len(js) > 1 for js in met_by.values()):
            return self._components_around(box, set(met_by))
        inside_old = old[old >= 0]
        ids_in, counts_in = np.unique(inside_old, return_counts=True)
        in_box = dict(zip(ids_in.tolist(), counts_in.tolist()))
        sizes = np.bincount(lab.ravel(), minlength=n + 1)
        flat_box = (np.arange(r0, r1)[:, None] * w + np.arange(c0, c1)[None, :])
        firsts = _first_cells(lab, n)          # box-flat, raster order of the box
        lut = np.full(n + 1, -1, np.int64)
        relabel: list[tuple[int, int]] = []    # (absorbed id, kept id)
        for j in range(1, n + 1):
            first_j = int(flat_box.ravel()[firsts[j - 1]])
            xs = sorted(meets.get(j, ()), key=lambda x: -self._size[x])
            if not xs:
                i = self._new_id()
                self._size[i] = int(sizes[j])
                self._order[i] = first_j
                self._bbox[i] = (r0, r1, c0, c1)
                lut[j] = i
                continue
            keep = xs[0]
            total = int(sizes[j])
            order = first_j
            bb = list(self._bbox[keep])
            for x in xs:
                total += int(self._size[x]) - in_box.get(x, 0)
                fx = int(self._order[x])
                if r0 <= fx // w < r1 and c0 <= fx % w < c1:
                    fx = self._first_outside(x, box)
                if fx >= 0:
                    order = min(order, fx)
                xb = self._bbox[x]
                bb = [min(bb[0], xb[0]), max(bb[1], xb[1]), min(bb[2], xb[2]), max(bb[3], xb[3])]
                if x != keep:
                    relabel.append((x, keep))
            self._size[keep] = total
            self._order[keep] = order
            self._bbox[keep] = [min(bb[0], r0), max(bb[1], r1), min(bb[2], c0), max(bb[3], c1)]
            lut[j] = keep
        # old components entirely in the box, and those joined to others, are gone
        for x in in_box:
            if x not in met_by:
                self._size[x] = 0
        new = lut[lab]
        diff = new != old
        out = [flat_box[diff]]
        old[...] = new
        for x, keep in relabel:
            q0, q1, p0, p1 = self._bbox[x]
            sub = self._comp[q0:q1, p0:p1]
            mine = sub == x
            out.append(((np.nonzero(mine)[0] + q0) * w + np.nonzero(mine)[1] + p0))
            sub[mine] = keep
            self._size[x] = 0
        return np.concatenate(out)

    def _components_around(self, box: tuple[int, int, int, int], met: set[int]) -> np.ndarray:
        """:meth:`_components_in` when an old component meets the box at two
        places: the new components of the cells of the old ones met and of
        the box, labelled together on the box holding them all (another
        component can join them only through the box, which it would meet);
        the cells whose id changed."""
        w = self._cells.shape[1]
        r0, r1, c0, c1 = box
        bb = [r0, r1, c0, c1]
        for x in met:
            q = self._bbox[x]
            bb = [min(bb[0], int(q[0])), max(bb[1], int(q[1])), min(bb[2], int(q[2])),
                  max(bb[3], int(q[3]))]
        q0, q1, p0, p1 = bb
        comp = self._comp[q0:q1, p0:p1]
        involved = np.isin(comp, np.fromiter(met, np.int64, len(met)))
        involved[r0 - q0:r1 - q0, c0 - p0:c1 - p0] = True
        base = self._sealed[q0:q1, p0:p1] & (self._cutcount[q0:q1, p0:p1] == 0) & involved
        lab, n = ndimage.label(base, _FOUR)
        sizes = np.bincount(lab.ravel(), minlength=n + 1)
        firsts = _first_cells(lab, n)
        boxes = _label_boxes(lab, n)
        old_in = comp[r0 - q0:r1 - q0, c0 - p0:c1 - p0]
        gone = set(np.unique(old_in[old_in >= 0]).tolist()) | met
        # an old id goes to the largest new component that has one of its cells
        at = (lab > 0) & (comp >= 0)
        span = self._next_id + 1
        had: dict[int, list[int]] = {}
        for key in np.unique(lab[at].astype(np.int64) * span + comp[at]).tolist():
            k, x = divmod(key, span)
            had.setdefault(k, []).append(x)
        lut = np.full(n + 1, -1, np.int64)
        taken: set[int] = set()
        for k in sorted(range(1, n + 1), key=lambda k: -sizes[k]):
            free_ids = [x for x in had.get(k, ()) if x in gone and x not in taken]
            lut[k] = max(free_ids, key=lambda x: self._size[x]) if free_ids else self._new_id()
            taken.add(int(lut[k]))
        for x in gone - taken:
            self._size[x] = 0
        for k in range(1, n + 1):
            i = int(lut[k])
            fr, fc = divmod(int(firsts[k - 1]), p1 - p0)
            self._size[i] = int(sizes[k])
            self._order[i] = (fr + q0) * w + fc + p0
            b0, b1, b2, b3 = boxes[k - 1]
            self._bbox[i] = (b0 + q0, b1 + q0, b2 + p0, b3 + p0)
        new = np.where(involved, lut[lab], comp)
        diff = new != comp
        comp[...] = new
        rr, cc = np.nonzero(diff)
        return (rr + q0) * w + cc + p0

    def _new_id(self) -> int:
        """A new component id, the per-id arrays grown to hold it."""
        i = self._next_id
        self._next_id += 1
        if i >= len(self._size):
            more = max(64, len(self._size))
            self._size = np.concatenate([self._size, np.zeros(more, np.int64)])
            self._order = np.concatenate([self._order, np.zeros(more, np.int64)])
            self._bbox = np.concatenate([self._bbox, np.zeros((more, 4), np.int64)])
        return i

    def _first_outside(self, x: int, box: tuple[int, int, int, int]) -> int:
        """The first cell (raster order) of component ``x`` outside ``box``, or -1."""
        w = self._cells.shape[1]
        q0, q1, p0, p1 = (int(v) for v in self._bbox[x])
        r0, r1, c0, c1 = box
        mine = self._comp[q0:q1, p0:p1] == x
        rr0, rr1 = max(r0, q0) - q0, min(r1, q1) - q0
        cc0, cc1 = max(c0, p0) - p0, min(c1, p1) - p0
        if rr0 < rr1 and cc0 < cc1:
            mine[rr0:rr1, cc0:cc1] = False
        at = np.flatnonzero(mine)
        if len(at) == 0:
            return -1
        r, c = divmod(int(at[0]), p1 - p0)
        return (r + q0) * w + c + p0

    def _update_owners(self, base_changed: np.ndarray, comp_changed: np.ndarray,
                       crossed: np.ndarray, free_changed: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray]:
        """Which cells are in a region (their component is one), and the
        nearest region of the others, again where that can have changed;
        returns the cells whose owner changed (sorted) and their old owners.

        An orphan (a free cell in no region) takes the owner of its source,
        the nearest cell in a region, which lies within ``_orphan_reach`` of
        it: so only the orphans near a cell whose labelled state or
        component changed are looked at."""
        h, w = self._cells.shape
        p = self._p
        comp = self._comp.ravel()
        labelled = self._labelled.reshape(-1)
        kept = np.append(self._size >= p.min_region, False)
        # cells whose labelled state can have changed: the change's, those
        # whose component changed, and those of components that crossed the
        # size of a region
        cand = [base_changed, comp_changed]
        for i in crossed.tolist():
            if self._size[i] > 0:
                r0, r1, c0, c1 = (int(v) for v in self._bbox[i])
                cand.append(cells_in((r0, r1, c0, c1), self._comp[r0:r1, c0:c1] == i, w))
        cand = np.unique(np.concatenate(cand))
        new = self._sealed.reshape(-1)[cand] & (self._cutcount.reshape(-1)[cand] == 0) & kept[comp[cand]]
        status = cand[new != labelled[cand]]
        labelled[cand] = new
        if not labelled.any():
            raise MapError(self._meta.source or "map", "its free space is too small to hold a region")
        status = np.unique(np.concatenate([status, free_changed]))
        src = self._src
        free = self._free.reshape(-1)
        gone = status[(~free[status]) | labelled[status]]
        src[gone] = -1
        moved = []              # the orphans whose source was looked for again
        if len(status):
            reach = max(self._orphan_reach, 1) + 1
            for box in boxes_around(status, (h, w), reach):
                moved.append(self._orphans_in(box, labelled, src))
        if moved:
            of = np.concatenate(moved)
            if len(of):
                d2 = (of // w - src[of] // w) ** 2 + (of % w - src[of] % w) ** 2
                self._orphan_reach = max(self._orphan_reach,
                                         int(math.ceil(float(np.sqrt(d2.max())))))
        # the orphans whose source's component may have changed
        src2 = src.reshape(h, w)
        near = [cells_in(box, src2[box[0]:box[1], box[2]:box[3]] >= 0, w)
                for box in boxes_around(comp_changed, (h, w), self._orphan_reach + 1)]
        of = np.unique(np.concatenate(moved + near)) if moved or near else np.zeros(0, np.int64)
        own = self._owner.reshape(-1)
        at = np.unique(np.concatenate([cand, status, of]))
        was = own[at]
        own[at] = np.where(labelled[at], comp[at], np.int32(-1))
        at_src = src[at]
        orphan = at_src >= 0
        own[at[orphan]] = comp[at_src[orphan]]
        diff = own[at] != was
        return at[diff], was[diff]

    def _orphans_in(self, box: tuple[int, int, int, int], labelled: np.ndarray,
                    src: np.ndarray) -> np.ndarray:
        """The nearest labelled cell of every orphan in ``box``, from a window
        grown until it holds each one's disc; returns those orphans."""
        h, w = self._cells.shape
        r0, r1, c0, c1 = box
        lab2 = labelled.reshape(h, w)
        orph = self._free[r0:r1, c0:c1] & ~lab2[r0:r1, c0:c1]
        if not orph.any():
            return np.zeros(0, np.int64)
        k = max(self._orphan_reach, 2) + 2
        while True:
            ctx = grow(box, k, (h, w))
            q0, q1, p0, p1 = ctx
            sub = ~lab2[q0:q1, p0:p1]
            whole = ctx == (0, h, 0, w)
            if sub.all() and not whole:
                k *= 2
                continue
            d, (ir, ic) = ndimage.distance_transform_edt(sub, return_indices=True)
            rr, cc = np.nonzero(orph)
            yr, yc = rr + r0 - q0, cc + c0 - p0
            dd = d[yr, yc]
            lim = np.minimum(np.minimum(np.where(q0 > 0, yr + 1, np.inf), np.where(q1 < h, q1 - q0 - yr, np.inf)),
                             np.minimum(np.where(p0 > 0, yc + 1, np.inf), np.where(p1 < w, p1 - p0 - yc, np.inf)))
            if whole or (dd < lim).all():
                g = (rr + r0) * w + cc + c0
                src[g] = (ir[yr, yc] + q0) * w + ic[yr, yc] + p0
                return g
            k *= 2

    # stage 5 -------------------------------------------------------------
    def _update_measures(self, changed: np.ndarray, was: np.ndarray,
                         dist_cells: np.ndarray) -> None:
        """Borders, areas and largest clearances where the regions changed:
        the cells ``changed`` (sorted) had the owners ``was``."""
        h, w = self._cells.shape
        new = self._owner.ravel()
        if len(changed):
            _pair_counts_diff(self._adjacency, new, changed, was, (h, w))
            for ids, sign in ((was, -1), (new[changed], +1)):
                ids = ids[ids >= 0]
                u, k = np.unique(ids, return_counts=True)
                for i, n in zip(u.tolist(), k.tolist()):
                    self._area[i] = self._area.get(i, 0) + sign * n
            self._area = {i: a for i, a in self._area.items() if a > 0}
        for i in [i for i in self._scale if i not in self._area]:
            del self._scale[i]
        # a region's largest clearance: the old one while its cell is still
        # the region's with the same clearance, else measured again; and
        # the changed cells' own
        dist = self._dist.reshape(-1)
        looked = np.unique(np.concatenate([changed, dist_cells]))
        touched = set(was.tolist()) | set(new[looked].tolist())
        touched.discard(-1)
        moved = np.zeros(h * w, bool)
        moved[dist_cells] = True
        for i in sorted(touched):
            if i not in self._area:
                continue
            value, cell = self._scale.get(i, (-1.0, -1))
            if cell < 0 or new[cell] != i or moved[cell]:
                # the region's cells: its component's, and orphans near it
                b = self._bbox[i]
                r0, r1, c0, c1 = grow((int(b[0]), int(b[1]), int(b[2]), int(b[3])),
                                      self._orphan_reach + 1, (h, w))
                mine = cells_in((r0, r1, c0, c1), self._owner[r0:r1, c0:c1] == i, w)
                k = int(np.argmax(dist[mine]))
                self._scale[i] = (float(dist[mine[k]]), int(mine[k]))
                continue
            mine = looked[new[looked] == i]
            if len(mine):
                k = int(np.argmax(dist[mine]))
                if dist[mine[k]] > value:
                    self._scale[i] = (float(dist[mine[k]]), int(mine[k]))

    def _update_walls(self, sealed_changed: np.ndarray, cps: list[CriticalPoint]) -> None:
        """Whether each doorway end is on a wall (an obstacle of at least
        ``min_wall`` cells), forgotten for the ends whose answer a change can
        have changed (they are asked again when a doorway needs them).

        An end's answer changes only with the component it lies in, and
        only in one of three ways:

        - the end is a changed cell;
        - it was on a wall and is not: its component now is small, and lost
          cells, so a cleared cell touches it (the first cleared cell on a
          path inside the old component to it);
        - it was not on a wall and is: its old component was small and grew
          by set cells, so it lies in a small piece of the obstacle without
          the set cells that touches one (the cells of a path to the first
          set cell are old, unchanged obstacle).

        So the ends forgotten are the changed ones and those in the small
        pieces next to cleared cells and next to set cells (without them),
        each piece found by a flood bounded by ``min_wall``
        (:func:`_small_pieces`), not by labelling ``min_wall`` around the
        change."""
        h, w = self._cells.shape
        min_wall = self._p.min_wall
        if len(self._in_wall) > 4 * (2 * len(cps) + 64):       # ends of points long gone
            wanted = {end for cp in cps for end in cp.ends}
            self._in_wall = {e: v for e, v in self._in_wall.items() if e in wanted}
        if not (len(sealed_changed) and min_wall > 0 and self._in_wall):
            return
        freed = self._sealed.reshape(-1)[sealed_changed]
        cleared, added = sealed_changed[freed], sealed_changed[~freed]
        ends = list(self._in_wall)
        rc = np.array(ends, np.int64).reshape(-1, 2)
        inside = (rc[:, 0] >= 0) & (rc[:, 0] < h) & (rc[:, 1] >= 0) & (rc[:, 1] < w)
        at = np.flatnonzero(inside)
        flat_ends = rc[at, 0] * w + rc[at, 1]
        forget = set(at[np.isin(flat_ends, sealed_changed)].tolist())
        er, ec = rc[at, 0], rc[at, 1]
        passes = [(cleared, self._obstacle)]
        if len(added):                  # the pieces of the obstacle without the set cells
            without = self._obstacle.copy()
            without.reshape(-1)[added] = False
            passes.append((added, without))
        for cells, obstacle in passes:
            for box in boxes_around(cells, (h, w), 1):
                # the cells next to the change in this box are the seeds
                touch = cells_in(box, ndimage.binary_dilation(mask_of(cells, box, w), _EIGHT), w)
                for (r0, r1, c0, c1), piece in _small_pieces(obstacle, touch, min_wall):
                    k = np.flatnonzero((er >= r0) & (er < r1) & (ec >= c0) & (ec < c1))
                    forget.update(at[k[piece[er[k] - r0, ec[k] - c0]]].tolist())
        for k in forget:
            self._in_wall.pop(ends[k], None)

    def _wall_at(self, end: tuple[int, int]) -> bool:
        """Whether the doorway end ``end`` is on a wall (kept once known)."""
        known = self._in_wall.get(end)
        if known is None:
            known = self._in_wall[end] = self._on_wall(end, self._p.min_wall)
        return known

    def _on_wall(self, end: tuple[int, int], min_wall: int) -> bool:
        """Whether the obstacle component of ``end`` has ``min_wall`` cells or
        more (outside the grid counts as a wall), from windows that grow
        until they hold the component or that many of its cells."""
        h, w = self._cells.shape
        r, c = end
        if not (0 <= r < h and 0 <= c < w) or min_wall <= 0:
            return True
        if not self._obstacle[r, c]:
            return False
        k = 16
        while True:
            r0, r1, c0, c1 = max(r - k, 0), min(r + k + 1, h), max(c - k, 0), min(c + k + 1, w)
            lab, n = ndimage.label(self._obstacle[r0:r1, c0:c1], _EIGHT)
            mine = lab[r - r0, c - c0]
            if int((lab == mine).sum()) >= min_wall:
                return True
            if not _reaching(lab, n, (r0, r1, c0, c1), (h, w))[mine]:
                return False            # all of it is in the window, and it is small
            k *= 2


def _redo(target: np.ndarray, source: np.ndarray, changed: np.ndarray, margin: int,
          context: int, stage: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """Recompute ``target = stage(source)`` on boxes ``margin`` cells around
    the cells ``changed`` of ``source``, each from ``context`` cells more of
    it (a stage whose cell depends on the source within that many cells);
    returns the flat indices of the target cells that changed."""
    shape = target.shape
    w = shape[1]
    out = []
    for box in boxes_around(changed, shape, margin):
        q0, q1, p0, p1 = grow(box, context, shape)
        r0, r1, c0, c1 = box
        new = stage(source[q0:q1, p0:p1])[r0 - q0:r1 - q0, c0 - p0:c1 - p0]
        cur = target[r0:r1, c0:c1]
        diff = new != cur
        if diff.any():
            out.append(cells_in(box, diff, w))
            cur[...] = new
    return np.unique(np.concatenate(out)) if out else np.zeros(0, np.int64)


def _reaching(lab: np.ndarray, n: int, box: tuple[int, int, int, int],
              shape: tuple[int, int]) -> np.ndarray:
    """For labels 0..n of a box's labelling, whether each reaches a side of
    the box that is not on the grid's edge (it goes on outside the box)."""
    r0, r1, c0, c1 = box
    h, w = shape
    out = np.zeros(n + 1, bool)
    if r0 > 0:
        out[lab[0]] = True
    if r1 < h:
        out[lab[-1]] = True
    if c0 > 0:
        out[lab[:, 0]] = True
    if c1 < w:
        out[lab[:, -1]] = True
    out[0] = False
    return out


def _small_pieces(obstacle: np.ndarray, seeds: np.ndarray, limit: int
                  ) -> list[tuple[tuple[int, int, int, int], np.ndarray]]:
    """The 8-connected pieces of ``obstacle`` that hold a cell of ``seeds``
    (flat indices) and have fewer than ``limit`` cells, each as a window and
    its cells' mask there.  The window grows from the seeds' box, for the
    seeds still in doubt, until each seed's piece lies in it whole or has
    ``limit`` cells in it."""
    h, w = obstacle.shape
    out = []
    sr, sc = seeds // w, seeds % w
    keep = obstacle[sr, sc]
    sr, sc = sr[keep], sc[keep]
    k = 16
    while len(sr):
        win = grow((int(sr.min()), int(sr.max()) + 1, int(sc.min()), int(sc.max()) + 1), k, (h, w))
        q0, q1, p0, p1 = win
        lab, n = ndimage.label(obstacle[q0:q1, p0:p1], _EIGHT)
        mine = lab[sr - q0, sc - p0]
        ids = np.unique(mine)
        sizes = np.bincount(lab.ravel(), minlength=n + 1)
        reach = _reaching(lab, n, win, (h, w))
        small = ids[sizes[ids] < limit]
        for i in small[~reach[small]].tolist():
            out.append((win, lab == i))
        doubt = np.isin(mine, small[reach[small]])
        sr, sc = sr[doubt], sc[doubt]
        k *= 2
    return out


def _first_cells(lab: np.ndarray, n: int) -> np.ndarray:
    """The flat index of the first cell (raster order) of labels 1..n of an
    ``ndimage.label`` result (which numbers components in that order)."""
    flat = lab.ravel()
    at = np.flatnonzero(flat)
    if n == 0:
        return np.zeros(0, np.int64)
    vals = flat[at]
    run = np.maximum.accumulate(vals)
    firsts = at[np.flatnonzero(np.diff(run, prepend=0) > 0)]
    return firsts.astype(np.int64)


def _label_boxes(lab: np.ndarray, n: int) -> np.ndarray:
    """The half-open bounding box (r0, r1, c0, c1) of each label 1..n."""
    out = np.zeros((n, 4), np.int64)
    for k, sl in enumerate(ndimage.find_objects(lab, n)):
        if sl is not None:
            out[k] = (sl[0].start, sl[0].stop, sl[1].start, sl[1].stop)
    return out


def _skeleton_degree(skel: np.ndarray, r: int, c: int) -> int:
    h, w = skel.shape
    return int(skel[max(r - 1, 0):min(r + 2, h), max(c - 1, 0):min(c + 2, w)].sum()) - int(skel[r, c])


def _near_points(cells: np.ndarray, shape: tuple[int, int], k: int,
                 cps: Sequence[CriticalPoint]) -> list[CriticalPoint]:
    """The critical points within ``k`` cells (Chebyshev) of any of ``cells``."""
    h, w = shape
    out = []
    for r0, r1, c0, c1 in boxes_around(cells, shape, k):
        out += [cp for cp in cps if r0 <= cp.row < r1 and c0 <= cp.col < c1]
    return out


def _pair_counts_diff(pairs: dict[tuple[int, int], list[int]], new: np.ndarray,
                      changed: np.ndarray, was: np.ndarray, shape: tuple[int, int]) -> None:
    """Update ``pairs`` for the cells ``changed`` (flat, sorted) whose owner
    went from ``was`` to ``new``: the neighbour pairs with a changed cell are
    counted out with the old owners and in with the new."""
    h, w = shape
    rr, cc = changed // w, changed % w

    def before(cells: np.ndarray) -> np.ndarray:
        out = new[cells]
        k = np.minimum(np.searchsorted(changed, cells), len(changed) - 1)
        hit = changed[k] == cells
        out[hit] = was[k[hit]]
        return out

    for d, (dr, dc) in enumerate(DIRECTIONS):
        # pairs (p, p + d) with p or p + d changed, each once: keyed by p
        starts = []
        for sign in (0, 1):
            pr, pc = rr - sign * dr, cc - sign * dc
            qr, qc = pr + dr, pc + dc
            ok = (pr >= 0) & (pr < h) & (pc >= 0) & (pc < w) & (qr >= 0) & (qr < h) & (qc >= 0) & (qc < w)
            starts.append(pr[ok] * w + pc[ok])
        ps = np.unique(np.concatenate(starts))
        qs = ps + dr * w + dc
        for (a, b), sign in (((before(ps), before(qs)), -1), ((new[ps], new[qs]), +1)):
            for key, k in border_pairs(a, b, none=-1):
                entry = pairs.setdefault(key, [0, 0, 0, 0])
                entry[d] += sign * k
                if not any(entry):
                    del pairs[key]
