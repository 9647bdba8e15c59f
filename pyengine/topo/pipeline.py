"""The five stages of topological mapping, from an occupancy grid to rooms.

Examples
--------
>>> from pyengine.topo.synth import generate_floor_plan          # doctest: +SKIP
>>> plan = generate_floor_plan(3)                                 # doctest: +SKIP
>>> seg = segment(plan.grid)                                      # doctest: +SKIP
>>> seg.rooms.count, sorted(seg.seconds)                          # doctest: +SKIP
"""
from __future__ import annotations

import logging
import math
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from skimage.morphology import skeletonize

from .clean import drop_specks, resolve_unknown, seal_gaps
from .critical import (CriticalPoint, _chain_paths, jambs_by_tip, points_by_chain, tip_points,
                       unique_points)
from .grid import OccupancyGrid, check_usable
from .gvd import DistanceMap, distance_map, voronoi_marks
from .merge import (OBJECT_ROOMS, Rooms, auto_labels, labels_from_objects, obstacle_sizes,
                    merge_regions, oracle_labels)
from .regions import Regions, build_regions
from .thinning import thin

__all__ = ["Segmentation", "Parameters", "CellParameters", "segment", "remerge", "MergeMode"]

log = logging.getLogger(__name__)

MergeMode = Literal["auto", "labels", "objects", "oracle", "none"]


@dataclass(frozen=True)
class Parameters:
    """The pipeline's parameters, in metres, square metres or ratios.

    :func:`segment` converts them to cells with the grid's resolution
    (:meth:`in_cells`), so that one set serves maps at any resolution.  The
    defaults were chosen on the benchmark's maps at 0.05 m a cell, and
    stage 5's on them at 0.025, 0.05 and 0.1 m (``bench/topo_loo.py``;
    the README gives their leave-one-map-out figures); each is a size a
    house has whatever the map: a wall gap, a doorway, a room.

    Raises
    ------
    ValueError
        When a parameter is not a finite number, or is negative (a ratio:
        not positive).
    """

    min_free_area: float = 0.04     # m2, stage 1: free specks smaller than this are occupied
    seal_width: float = 0.15        # m, stage 1: wall gaps closed (see clean.seal_gaps; 0: none)
    separation: float = 1.0         # ratio, stage 2: see gvd.voronoi_marks
    min_rise: float = 0.10          # m, stage 3: see critical.critical_points
    rel_rise: float = 0.25          # ratio
    side_rise: float = 0.0375       # m
    reach: float = 4.0              # ratio: multiples of a point's clearance ...
    min_reach: float = 0.5          # m: ... and at least this
    min_clearance: float = 0.075    # m
    end_window: float = 0.10        # m: where a doorway's second end is looked for
    max_jamb_gap: float = 3.0       # m, stage 3: doorways continuing a wall (0: none)
    max_jamb_wall: float = 0.25     # m: the thickest wall that ends in a jamb
    min_jamb_stub: float = 0.20     # m: how far a wall runs straight to its jamb
    min_region_area: float = 0.075  # m2, stage 4: smaller parts join a neighbour
    door_ratio: float = 0.5         # ratio, stage 5 (auto): see merge.auto_labels
    min_room_area: float = 2.0      # m2
    min_wall_area: float = 0.35     # m2: smaller obstacles are furniture, not walls
    jamb_door: float = 1.2          # m
    furniture_ratio: float = 0.2    # ratio: see merge.auto_labels

    _RATIOS = ("separation", "rel_rise", "reach", "door_ratio", "furniture_ratio")

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"parameter {name}={value!r}: a number")
            if not math.isfinite(value) or value < 0:
                raise ValueError(f"parameter {name}={value}: a finite number, not negative")
        for name in self._RATIOS:
            if getattr(self, name) <= 0:
                raise ValueError(f"parameter {name}={getattr(self, name)}: a ratio above 0")

    def in_cells(self, resolution: float) -> CellParameters:
        """The parameters in cells of ``resolution`` metres (areas in cells too)."""
        if not (math.isfinite(resolution) and resolution > 0):
            raise ValueError(f"resolution {resolution}: a positive finite number of metres")
        per_cell = 1.0 / resolution

        def length(metres: float) -> float:
            return metres * per_cell

        def area(square_metres: float) -> int:
            return int(round(square_metres * per_cell ** 2))

        return CellParameters(
            min_free=area(self.min_free_area),
            seal=max(1, int(round(length(self.seal_width)))) if self.seal_width > 0 else 1,
            separation=self.separation, min_rise=length(self.min_rise),
            rel_rise=self.rel_rise, side_rise=length(self.side_rise), reach=self.reach,
            min_reach=length(self.min_reach), min_clearance=length(self.min_clearance),
            end_window=max(1, int(round(length(self.end_window)))),
            max_jamb_gap=length(self.max_jamb_gap), max_jamb_wall=length(self.max_jamb_wall),
            min_jamb_stub=max(1, int(round(length(self.min_jamb_stub)))),
            min_region=area(self.min_region_area), door_ratio=self.door_ratio,
            min_room_area=float(area(self.min_room_area)), min_wall=area(self.min_wall_area),
            jamb_door=length(self.jamb_door), furniture_ratio=self.furniture_ratio)


@dataclass(frozen=True)
class CellParameters:
    """:class:`Parameters` converted to one grid's cells (:meth:`Parameters.in_cells`):
    lengths in cells, areas in cells, ratios as they were."""

    min_free: int
    seal: int
    separation: float
    min_rise: float
    rel_rise: float
    side_rise: float
    reach: float
    min_reach: float
    min_clearance: float
    end_window: int
    max_jamb_gap: float
    max_jamb_wall: float
    min_jamb_stub: int
    min_region: int
    door_ratio: float
    min_room_area: float
    min_wall: int
    jamb_door: float
    furniture_ratio: float

    def point_args(self) -> dict[str, float | int]:
        """Stage 3's thresholds for the GVD's critical points, as keyword
        arguments of :func:`~pyengine.topo.critical.chain_points` and
        :func:`~pyengine.topo.critical.points_by_chain`."""
        return {"min_rise": self.min_rise, "rel_rise": self.rel_rise,
                "side_rise": self.side_rise, "reach": self.reach, "min_reach": self.min_reach,
                "min_clearance": self.min_clearance, "end_window": self.end_window}

    def jamb_args(self) -> dict[str, float | int]:
        """Stage 3's thresholds for jamb lines, as keyword arguments of
        :func:`~pyengine.topo.critical.jamb_at` and
        :func:`~pyengine.topo.critical.jambs_by_tip`."""
        return {"max_gap": self.max_jamb_gap, "max_wall": self.max_jamb_wall,
                "min_stub": self.min_jamb_stub}


@dataclass
class Segmentation:
    """All five stages of one map.

    Attributes
    ----------
    grid : OccupancyGrid
        The input.
    free : ndarray of bool
        Stage 1, the cleaned grid's free space.
    sealed : ndarray of bool
        The same with the gaps of broken walls closed (stages 2 to 4 work on it).
    distance : DistanceMap
        Stage 2's distance map.
    gvd : ndarray of bool
        Stage 2, the thinned GVD.
    critical : list of CriticalPoint
        Stage 3.
    regions : Regions
        Stage 4.
    rooms : Rooms
        Stage 5.
    merge : str
        The merge mode of stage 5.
    seconds : dict of str to float
        Time per stage.
    """

    grid: OccupancyGrid
    free: np.ndarray
    sealed: np.ndarray
    distance: DistanceMap
    gvd: np.ndarray
    critical: list[CriticalPoint]
    regions: Regions
    rooms: Rooms
    merge: str
    seconds: dict[str, float] = field(default_factory=dict)

    @property
    def total_seconds(self) -> float:
        """Time of the five stages together."""
        return float(sum(self.seconds.values()))


class _Clock:
    """Times the stages of one map, and logs each as it ends (progress)."""

    _NAMES = {"clean": "1 clean", "gvd": "2 GVD", "critical": "3 critical points",
              "regions": "4 regions", "merge": "5 merge"}

    def __init__(self, source: str) -> None:
        self.source = source
        self.seconds: dict[str, float] = {}
        self._t = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.seconds[name] = now - self._t
        self._t = now
        log.info("%s: stage %s done in %.2f s", self.source, self._NAMES.get(name, name),
                 self.seconds[name])


def segment(grid: OccupancyGrid, *, merge: MergeMode = "auto",
            labels: Mapping[int, str] | None = None,
            objects: Iterable[tuple[str, tuple[int, int]]] | None = None,
            object_rooms: Mapping[str, str] = OBJECT_ROOMS,
            ground_truth: np.ndarray | None = None,
            params: Parameters = Parameters()) -> Segmentation:
    """Segment an occupancy grid into rooms.

    Parameters
    ----------
    grid : OccupancyGrid
        The map.
    merge : {"auto", "labels", "objects", "oracle", "none"}
        How stage 5 labels regions: from geometry, from ``labels`` (region id
        to name), from ``objects`` seen in the regions via ``object_rooms``,
        from ``ground_truth`` rooms (for evaluation), or not at all.
    labels, objects, object_rooms, ground_truth
        The label sources of the merge modes.
    params : Parameters
        The thresholds of every stage.

    Raises
    ------
    MapError
        The grid is empty, all unknown or has no free space.
    ValueError
        A merge mode without the source it needs.
    """
    check_usable(grid, grid.source or "map")
    _check_sources(merge, labels, objects, ground_truth)
    clock = _Clock(grid.source or "map")
    st = _first_stages(grid.cells, params.in_cells(grid.resolution), clock)
    free, sealed, dmap, skeleton, cps = st.free, st.sealed, st.dmap, st.skeleton, st.critical
    del st                  # the chains' paths: on a large map, much memory
    return _regions_and_rooms(grid, free, sealed, dmap, skeleton, cps, clock, merge=merge,
                              labels=labels, objects=objects, object_rooms=object_rooms,
                              ground_truth=ground_truth, params=params)


@dataclass
class _Stages:
    """Stages 1 to 3 of a map, with what a
    :class:`~pyengine.topo.update.LiveSegmentation` keeps of them to update
    them later (segment drops it)."""

    pre: np.ndarray | None                  # the free mask, unknown cells resolved
    free: np.ndarray                        # ... and specks dropped
    sealed: np.ndarray
    dmap: DistanceMap
    marks: np.ndarray | None                # Voronoi marks, when asked for
    skeleton: np.ndarray                    # the GVD
    paths: list[list[int]]                  # its chains, as critical._chain_paths walks them
    by_chain: dict[int, list[CriticalPoint]]
    obstacle: np.ndarray                    # ~sealed
    walls: np.ndarray | None                # the obstacles' skeleton (when jambs are sought)
    tips: dict[int, tuple[CriticalPoint | None, int]]   # critical.jambs_by_tip
    critical: list[CriticalPoint]


def _first_stages(grid_cells: np.ndarray, cells: CellParameters, clock: _Clock, *,
                  keep: bool = False) -> _Stages:
    """Stages 1 to 3, as :func:`segment` and a live segmentation's build run
    them; ``keep``: with the free mask before specks are dropped and the
    Voronoi marks (else None: on a large map each is much memory, held
    through the stages)."""
    pre: np.ndarray | None = resolve_unknown(grid_cells)
    free = drop_specks(pre, cells.min_free)
    if not keep:
        pre = None
    sealed = seal_gaps(free, cells.seal)
    clock.lap("clean")
    dmap = distance_map(sealed)
    marks: np.ndarray | None = voronoi_marks(sealed, dmap, separation=cells.separation)
    skeleton = skeletonize(marks)
    if not keep:
        marks = None
    clock.lap("gvd")
    paths = _chain_paths(skeleton)
    by_chain = points_by_chain(paths, dmap, **cells.point_args())
    cps = unique_points(by_chain.values())
    obstacle = ~sealed
    walls = None
    tips: dict[int, tuple[CriticalPoint | None, int]] = {}
    if cells.max_jamb_gap > 0:
        walls = thin(obstacle)
        tips = jambs_by_tip(sealed, obstacle, walls, **cells.jamb_args())
        cps = cps + tip_points(tips)
    clock.lap("critical")
    return _Stages(pre, free, sealed, dmap, marks, skeleton, paths, by_chain, obstacle, walls,
                   tips, cps)


def _regions_and_rooms(grid: OccupancyGrid, free: np.ndarray, sealed: np.ndarray,
                       dmap: DistanceMap, skeleton: np.ndarray, cps: list[CriticalPoint],
                       clock: _Clock, *, merge: MergeMode,
                       labels: Mapping[int, str] | None = None,
                       objects: Iterable[tuple[str, tuple[int, int]]] | None = None,
                       object_rooms: Mapping[str, str] = OBJECT_ROOMS,
                       ground_truth: np.ndarray | None = None,
                       params: Parameters = Parameters()) -> Segmentation:
    """Stages 4 and 5 of :func:`segment` on the first three's results (the
    live segmentation's build runs them too); the Segmentation holds the
    arrays given."""
    cells = params.in_cells(grid.resolution)
    regions = build_regions(sealed, cps, min_region=cells.min_region, cover=free)
    if regions.count == 0:
        from .grid import MapError
        raise MapError(grid.source or "map", f"its free space is too small to hold a region "
                       f"({int(free.sum())} free cells after cleaning)")
    clock.lap("regions")
    seg = Segmentation(grid, free, sealed, dmap, skeleton, cps, regions,
                       Rooms(regions.labels, {}, {}), merge, clock.seconds)
    return remerge(seg, merge=merge, labels=labels, objects=objects, object_rooms=object_rooms,
                   ground_truth=ground_truth, params=params)


def _check_sources(merge: str, labels: object, objects: object, ground_truth: object) -> None:
    if merge == "labels" and labels is None:
        raise ValueError("merge='labels' needs a label mapping (region id to name)")
    if merge == "objects" and objects is None:
        raise ValueError("merge='objects' needs the objects seen and where")
    if merge == "oracle" and ground_truth is None:
        raise ValueError("merge='oracle' needs the ground-truth rooms")


def remerge(seg: Segmentation, *, merge: MergeMode = "auto",
            labels: Mapping[int, str] | None = None,
            objects: Iterable[tuple[str, tuple[int, int]]] | None = None,
            object_rooms: Mapping[str, str] = OBJECT_ROOMS,
            ground_truth: np.ndarray | None = None,
            params: Parameters = Parameters()) -> Segmentation:
    """Stage 5 again: ``seg`` with its regions merged into rooms another way.

    Stages 1 to 4 are kept as they are (their parameters in ``params`` are
    not used); only the merge's (``door_ratio``, ``min_room_area``,
    ``min_wall_area``, ``jamb_door``, ``furniture_ratio``) are.  :func:`segment` ends with it;
    trying other merge thresholds on a map costs only this stage.
    Arguments as for :func:`segment`.
    """
    _check_sources(merge, labels, objects, ground_truth)
    cells = params.in_cells(seg.grid.resolution)
    start = time.perf_counter()
    regions = seg.regions
    adjacency = regions.adjacency()
    if merge == "auto":
        region_names: Mapping[int, str | None] = auto_labels(
            regions, seg.distance, door_ratio=cells.door_ratio,
            min_room_area=cells.min_room_area, obstacle_size=obstacle_sizes(~seg.sealed),
            min_wall=cells.min_wall, jamb_door=cells.jamb_door,
            furniture_ratio=cells.furniture_ratio, adjacency=adjacency)
    elif merge == "labels":
        assert labels is not None
        region_names = dict(labels)
    elif merge == "objects":
        assert objects is not None
        region_names = labels_from_objects(regions, objects, object_rooms)
    elif merge == "oracle":
        assert ground_truth is not None
        region_names = oracle_labels(regions, ground_truth)
    elif merge == "none":
        region_names = {}
    else:
        raise ValueError(f"unknown merge mode {merge!r} (auto, labels, objects, oracle or none)")
    rooms = merge_regions(regions.labels, region_names, adjacency, count=regions.count)
    if merge in ("auto", "oracle"):
        # their labels are internal: the rooms are room_1, room_2, ...
        rooms = Rooms(rooms.labels, {k: f"room_{k}" for k in rooms.names}, rooms.members)
    seconds = {k: v for k, v in seg.seconds.items() if k != "merge"}
    seconds["merge"] = time.perf_counter() - start
    log.info("%s: stage 5 merge done in %.2f s", seg.grid.source or "map", seconds["merge"])
    log.info("segmented %s: %d critical points, %d regions, %d rooms in %.2f s",
             seg.grid.source or "map", len(seg.critical), regions.count, rooms.count,
             sum(seconds.values()))
    return replace(seg, rooms=rooms, merge=merge, seconds=seconds)
