"""Topological mapping: occupancy grids to rooms (chapter 3 of the thesis).

>>> from pyengine.topo import load_map, segment          # doctest: +SKIP
>>> seg = segment(load_map("map.yaml"))                   # doctest: +SKIP
>>> seg.rooms.names                                       # doctest: +SKIP
"""
from __future__ import annotations

from .grid import MapError, OccupancyGrid, load_map
from .pipeline import Parameters, Segmentation, segment

__all__ = ["load_map", "segment", "OccupancyGrid", "MapError", "Segmentation", "Parameters"]
