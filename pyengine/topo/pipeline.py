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
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from scipy import ndimage

from .clean import clean_grid, seal_gaps
from .critical import CriticalPoint, critical_points, gvd_chains, jamb_points
from .grid import OccupancyGrid, check_usable
from .gvd import DistanceMap, distance_map, gvd
from .merge import (OBJECT_ROOMS, Rooms, auto_labels, labels_from_objects, merge_regions,
                    oracle_labels)
from .regions import Regions, build_regions

__all__ = ["Segmentation", "Parameters", "segment", "MergeMode"]

log = logging.getLogger(__name__)

MergeMode = Literal["auto", "labels", "objects", "oracle", "none"]


@dataclass(frozen=True)
class Parameters:
    """The pipeline's parameters, in cells (at the benchmark's 0.05 m a cell)."""

    min_free: int = 16              # stage 1: free specks smaller than this are occupied
    seal: int = 3                   # stage 1: close wall gaps (see clean.seal_gaps; 1: none)
    separation: float = 1.0         # stage 2: see gvd.voronoi_marks
    min_rise: float = 2.0           # stage 3: see critical.critical_points
    rel_rise: float = 0.25
    side_rise: float = 0.75
    reach: float = 4.0
    min_clearance: float = 1.5
    max_jamb_gap: float = 60.0      # stage 3: doorways continuing a wall (0: none)
    min_region: int = 30            # stage 4: smaller parts join a neighbour
    door_ratio: float = 0.6         # stage 5 (auto): see merge.auto_labels
    min_room_area: float = 1500.0
    min_wall: int = 300
    jamb_door: float = 20.0


@dataclass
class Segmentation:
    """All five stages of one map.

    Attributes
    ----------
    grid : OccupancyGrid
        The input.
    free : ndarray of bool
        Stage 1, the cleaned grid's free space.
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
    seconds : dict of str to float
        Time per stage.
    """

    grid: OccupancyGrid
    free: np.ndarray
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
    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}
        self._t = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.seconds[name] = now - self._t
        self._t = now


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
    if merge == "labels" and labels is None:
        raise ValueError("merge='labels' needs a label mapping (region id to name)")
    if merge == "objects" and objects is None:
        raise ValueError("merge='objects' needs the objects seen and where")
    if merge == "oracle" and ground_truth is None:
        raise ValueError("merge='oracle' needs the ground-truth rooms")
    clock = _Clock()
    free = clean_grid(grid.cells, min_free=params.min_free)
    sealed = seal_gaps(free, params.seal)
    clock.lap("clean")
    dmap = distance_map(sealed)
    skeleton = gvd(sealed, dmap, separation=params.separation)
    clock.lap("gvd")
    chains = gvd_chains(skeleton)
    cps = critical_points(skeleton, dmap, min_rise=params.min_rise, rel_rise=params.rel_rise,
                          side_rise=params.side_rise, reach=params.reach, min_clearance=params.min_clearance, chains=chains)
    if params.max_jamb_gap > 0:
        cps = cps + jamb_points(sealed, max_gap=params.max_jamb_gap)
    clock.lap("critical")
    regions = build_regions(sealed, cps, min_region=params.min_region, cover=free)
    if regions.count == 0:
        from .grid import MapError
        raise MapError(grid.source or "map", f"its free space is too small to hold a region "
                       f"({int(free.sum())} free cells after cleaning)")
    clock.lap("regions")
    adjacency = regions.adjacency()
    if merge == "auto":
        obstacles, _ = ndimage.label(~sealed, structure=np.ones((3, 3), bool))
        sizes = np.bincount(obstacles.ravel())
        sizes[0] = 0
        region_names: Mapping[int, str | None] = auto_labels(
            regions, dmap.dist, door_ratio=params.door_ratio,
            min_room_area=params.min_room_area, obstacle_size=sizes[obstacles],
            min_wall=params.min_wall, jamb_door=params.jamb_door, adjacency=adjacency)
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
    rooms = merge_regions(regions.labels, region_names, adjacency)
    if merge in ("auto", "oracle"):
        # their labels are internal: the rooms are room_1, room_2, ...
        rooms = Rooms(rooms.labels, {k: f"room_{k}" for k in rooms.names}, rooms.members)
    clock.lap("merge")
    log.info("segmented %s: %d critical points, %d regions, %d rooms in %.2f s",
             grid.source or "map", len(cps), regions.count, rooms.count, sum(clock.seconds.values()))
    return Segmentation(grid, free, dmap, skeleton, cps, regions, rooms, merge, clock.seconds)
