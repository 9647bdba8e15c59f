"""Occupancy grids: loading ROS map_server maps and plain images.

A grid is an array of cell codes (:data:`FREE`, :data:`OCCUPIED`,
:data:`UNKNOWN`), row 0 at the top of the image, with the metadata that
places it in the world: the resolution in metres per cell and the ROS
``origin``, the pose of the lower-left corner of the map.

Examples
--------
>>> import numpy as np
>>> g = OccupancyGrid(np.zeros((4, 6), np.uint8), resolution=0.5, origin=(1.0, 2.0, 0.0))
>>> g.cell_to_world(3, 0)          # the lower-left cell's centre
(1.25, 2.25)
>>> g.world_to_cell(1.25, 2.25)
(3, 0)
"""
from __future__ import annotations

import logging
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import EngineError

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "OccupancyGrid", "MapError", "load_map", "check_usable", "read_json",
           "resample", "resample_factor",
           "grid_from_image", "PLAIN_FREE_MIN", "PLAIN_UNKNOWN", "grey_image", "map_yaml", "save_map"]

log = logging.getLogger(__name__)

FREE = np.uint8(0)
"""Code of a free cell."""
OCCUPIED = np.uint8(1)
"""Code of an occupied cell."""
UNKNOWN = np.uint8(2)
"""Code of an unknown cell."""

PLAIN_FREE_MIN = 250
"""In a plain image, grey values at or above this are free."""
PLAIN_UNKNOWN = 205
"""In a plain image, this grey value is unknown (everything else is occupied)."""


class MapError(EngineError, ValueError):
    """A map file that cannot be used; the message names the file and the problem."""

    def __init__(self, path: str | os.PathLike[str], problem: str) -> None:
        super().__init__(f"{path}: {problem}", "map_error", str(path))
        self.path = str(path)
        self.problem = problem


@dataclass(frozen=True)
class OccupancyGrid:
    """An occupancy grid with its place in the world.

    Attributes
    ----------
    cells : ndarray of uint8, shape (H, W)
        :data:`FREE`, :data:`OCCUPIED` or :data:`UNKNOWN`; row 0 is the top.
    resolution : float
        Metres per cell.
    origin : tuple of float
        ``(x, y, yaw)`` of the lower-left corner of the map, as in ROS.
    source : str or None
        The file it was read from.
    """

    cells: np.ndarray
    resolution: float = 0.05
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    source: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        if self.cells.ndim != 2:
            raise ValueError(f"an occupancy grid is 2-D, not {self.cells.ndim}-D")
        if self.cells.dtype != np.uint8:
            object.__setattr__(self, "cells", self.cells.astype(np.uint8))
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise ValueError(f"resolution must be a positive finite number, not {self.resolution}")
        if len(self.origin) != 3 or not all(math.isfinite(v) for v in self.origin):
            raise ValueError(f"origin must be three finite numbers (x, y, yaw), not {self.origin}")

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, cols)``."""
        return self.cells.shape  # type: ignore[return-value]

    @property
    def free(self) -> np.ndarray:
        """Boolean mask of the free cells."""
        return self.cells == FREE

    @property
    def occupied(self) -> np.ndarray:
        """Boolean mask of the occupied cells."""
        return self.cells == OCCUPIED

    @property
    def unknown(self) -> np.ndarray:
        """Boolean mask of the unknown cells."""
        return self.cells == UNKNOWN

    def cell_to_world(self, row: float, col: float) -> tuple[float, float]:
        """The world coordinates of the centre of a cell (yaw is applied)."""
        h = self.shape[0]
        lx = (col + 0.5) * self.resolution
        ly = (h - row - 0.5) * self.resolution
        x0, y0, yaw = self.origin
        c, s = np.cos(yaw), np.sin(yaw)
        return (float(x0 + c * lx - s * ly), float(y0 + s * lx + c * ly))

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """The cell that contains the world point ``(x, y)`` (may lie outside the grid)."""
        x0, y0, yaw = self.origin
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = x - x0, y - y0
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        col = int(np.floor(lx / self.resolution))
        row = self.shape[0] - 1 - int(np.floor(ly / self.resolution))
        return row, col


def _read_grey(path: Path) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    if not path.is_file():
        raise MapError(path, "no such file")
    try:
        with Image.open(path) as img:
            img.load()
            if img.mode in ("I;16", "I;16B", "I;16L", "I"):
                arr = np.asarray(img, dtype=np.float64)
                arr = arr * (255.0 / max(arr.max(), 1.0))
                return arr.round().astype(np.uint8)
            return np.asarray(img.convert("L"), dtype=np.uint8)
    except UnidentifiedImageError:
        raise MapError(path, "not an image PIL can read") from None
    except OSError as err:
        raise MapError(path, f"cannot read the image ({err})") from None


def grid_from_image(grey: np.ndarray, *, resolution: float = 0.05,
                    origin: tuple[float, float, float] = (0.0, 0.0, 0.0),
                    source: str | None = None) -> OccupancyGrid:
    """A grid from a plain grey image: >= 250 free, 205 unknown, else occupied."""
    cells = np.full(grey.shape, OCCUPIED, np.uint8)
    cells[grey >= PLAIN_FREE_MIN] = FREE
    cells[grey == PLAIN_UNKNOWN] = UNKNOWN
    return OccupancyGrid(cells, resolution, origin, source)


def _ros_grid(yaml_path: Path) -> OccupancyGrid:
    import yaml

    try:
        meta = yaml.safe_load(yaml_path.read_text())
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise MapError(yaml_path, f"not valid YAML{where}") from None
    except (OSError, UnicodeDecodeError) as err:
        raise MapError(yaml_path, f"cannot read it ({err})") from None
    if not isinstance(meta, dict):
        raise MapError(yaml_path, "a ROS map YAML is a mapping with image, resolution and origin")
    for key in ("image", "resolution"):
        if key not in meta:
            raise MapError(yaml_path, f"no '{key}' entry")
    image = Path(str(meta["image"]))
    if not image.is_absolute():
        image = yaml_path.parent / image
    if not image.is_file():
        raise MapError(yaml_path, f"names the image {image}, which does not exist")
    try:
        resolution = float(meta["resolution"])
        origin_list = [float(v) for v in meta.get("origin", [0.0, 0.0, 0.0])]
        negate = int(meta.get("negate", 0))
        occupied_thresh = float(meta.get("occupied_thresh", 0.65))
        free_thresh = float(meta.get("free_thresh", 0.196))
    except (TypeError, ValueError):
        raise MapError(yaml_path, "resolution, origin, negate and the thresholds must be numbers") from None
    if not (math.isfinite(resolution) and resolution > 0):
        raise MapError(yaml_path, f"resolution must be a positive finite number, not {resolution}")
    if negate not in (0, 1):
        raise MapError(yaml_path, f"negate must be 0 or 1, not {negate}")
    if len(origin_list) != 3:
        raise MapError(yaml_path, "origin must be [x, y, yaw]")
    if not all(math.isfinite(v) for v in origin_list):
        raise MapError(yaml_path, f"origin must be finite numbers, not {origin_list}")
    for name, value in (("occupied_thresh", occupied_thresh), ("free_thresh", free_thresh)):
        if not 0.0 <= value <= 1.0:
            raise MapError(yaml_path, f"{name} must be between 0 and 1, not {value}")
    if free_thresh > occupied_thresh:
        raise MapError(yaml_path, f"free_thresh {free_thresh} is above occupied_thresh "
                                  f"{occupied_thresh}")
    mode = str(meta.get("mode", "trinary"))
    if mode not in ("trinary", "scale", "raw"):
        raise MapError(yaml_path, f"unknown mode '{mode}' (trinary, scale or raw)")
    grey = _read_grey(image).astype(np.float64)
    if mode == "raw":
        # raw: the pixel value is the occupancy in percent; other values unknown
        occ = grey / 100.0
        cells = np.full(grey.shape, UNKNOWN, np.uint8)
        valid = grey <= 100
        cells[valid & (occ > occupied_thresh)] = OCCUPIED
        cells[valid & (occ < free_thresh)] = FREE
    else:
        # map_server: p = (255 - value) / 255, or value / 255 when negated
        p = grey / 255.0 if negate else (255.0 - grey) / 255.0
        cells = np.full(grey.shape, UNKNOWN, np.uint8)
        cells[p > occupied_thresh] = OCCUPIED
        cells[p < free_thresh] = FREE
    origin = (origin_list[0], origin_list[1], origin_list[2])
    return OccupancyGrid(cells, resolution, origin, str(yaml_path))


def load_map(path: str | os.PathLike[str], *, resolution: float = 0.05) -> OccupancyGrid:
    """Read an occupancy grid from a ROS map YAML or a plain image.

    Parameters
    ----------
    path : path
        A ``.yaml``/``.yml`` file in ROS map_server format (honouring
        ``image``, ``resolution``, ``origin``, ``negate``, ``occupied_thresh``,
        ``free_thresh`` and ``mode``), or an image read as in
        ``../shared/maps/README.md``: grey >= 250 free, 205 unknown, anything
        else occupied.
    resolution : float
        Metres per cell of a plain image (a YAML file gives its own).

    Raises
    ------
    MapError
        The file is missing, not an image, not valid map YAML, names a missing
        image, is empty, all unknown, or has no free space.
    """
    p = Path(path)
    if p.suffix.lower() in (".yaml", ".yml"):
        if not p.is_file():
            raise MapError(p, "no such file")
        grid = _ros_grid(p)
    else:
        grid = grid_from_image(_read_grey(p), resolution=resolution, source=str(p))
    check_usable(grid, p)
    log.debug("loaded %s: %dx%d cells at %.3f m", p, grid.shape[1], grid.shape[0], grid.resolution)
    return grid


def resample_factor(old: float, new: float) -> tuple[int, bool]:
    """``(k, coarser)``: a cell of ``new`` metres is ``k`` x ``k`` cells of
    ``old`` (``coarser``) or the other way round.

    Raises
    ------
    ValueError
        Unless one resolution is a whole multiple of the other.
    """
    for a, b in ((new, old), (old, new)):
        k = round(a / b)
        if k >= 1 and abs(a / b - k) < 1e-6:
            return k, a is new
    raise ValueError(f"resolutions {old} and {new} m: one must be a whole multiple of the other")


def resample(grid: OccupancyGrid, resolution: float) -> OccupancyGrid:
    """``grid`` at ``resolution`` metres a cell, a whole multiple or fraction of its own.

    A coarser cell is occupied when any of the cells it covers is (a wall
    one cell thick stays a wall), else free when any is free, else unknown;
    a finer cell is the cell it lies in.  The grid is padded with unknown
    cells to a whole number of coarse cells.  This is how a robot's SLAM at
    another resolution would have drawn the same walls, as far as the
    coarser grid can show them.
    """
    k, coarser = resample_factor(grid.resolution, resolution)
    if k == 1:
        return grid
    cells = grid.cells
    if not coarser:
        out = np.repeat(np.repeat(cells, k, axis=0), k, axis=1)
    else:
        h, w = cells.shape
        padded = np.full((-(-h // k) * k, -(-w // k) * k), UNKNOWN, np.uint8)
        padded[:h, :w] = cells
        blocks = padded.reshape(padded.shape[0] // k, k, padded.shape[1] // k, k)
        occupied = (blocks == OCCUPIED).any(axis=(1, 3))
        free = (blocks == FREE).any(axis=(1, 3))
        out = np.where(occupied, OCCUPIED, np.where(free, FREE, UNKNOWN)).astype(np.uint8)
        # the padding is below the map: its lower-left corner moves down
        drop = (padded.shape[0] - h) * grid.resolution
        x, y, yaw = grid.origin
        return OccupancyGrid(out, resolution, (x + drop * math.sin(yaw), y - drop * math.cos(yaw), yaw),
                             grid.source)
    return OccupancyGrid(out, resolution, grid.origin, grid.source)


def read_json(path: str | os.PathLike[str], what: str) -> object:
    """The JSON data of ``path``, or a :class:`MapError` naming the file and the problem."""
    import json

    p = Path(path)
    if not p.is_file():
        raise MapError(p, f"no such {what}")
    try:
        return json.loads(p.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise MapError(p, f"not valid JSON ({err})") from None


def grey_image(cells: np.ndarray) -> np.ndarray:
    """Grid codes as map-image grey values: free 255, occupied 0, unknown 205
    (what :func:`load_map` reads back, as ROS map_server's trinary mode)."""
    grey = np.zeros(cells.shape, np.uint8)
    grey[cells == FREE] = 255
    grey[cells == UNKNOWN] = PLAIN_UNKNOWN
    return grey


def map_yaml(image: str, resolution: float, origin: tuple[float, float, float]) -> str:
    """The text of a ROS map_server YAML for the map image ``image``."""
    return (f"image: {image}\n"
            f"resolution: {resolution!r}\n"
            f"origin: [{origin[0]!r}, {origin[1]!r}, {origin[2]!r}]\n"
            "negate: 0\n"
            "occupied_thresh: 0.65\n"
            "free_thresh: 0.196\n")


def save_map(grid: OccupancyGrid, path: str | os.PathLike[str]) -> Path:
    """Write ``grid`` as a ROS map: ``path`` (a ``.yaml``) and the image it
    names beside it (the same name, ``.png``).  Each file is written whole
    or not at all (a temporary file renamed).  Returns the YAML's path."""
    from PIL import Image

    yaml_path = Path(path)
    png = yaml_path.with_suffix(".png")
    tmp_png = png.with_name(png.name + ".tmp")
    tmp_yaml = yaml_path.with_name(yaml_path.name + ".tmp")
    Image.fromarray(grey_image(grid.cells), mode="L").save(tmp_png, format="PNG")
    tmp_yaml.write_text(map_yaml(png.name, grid.resolution, grid.origin))
    os.replace(tmp_png, png)
    os.replace(tmp_yaml, yaml_path)
    return yaml_path


def check_usable(grid: OccupancyGrid, name: str | os.PathLike[str] = "map") -> None:
    """Raise :class:`MapError` for a grid the pipeline cannot segment."""
    if grid.cells.size == 0:
        raise MapError(name, "the map is empty (0 cells)")
    if bool(grid.unknown.all()):
        raise MapError(name, "every cell is unknown")
    if not bool(grid.free.any()):
        raise MapError(name, "the map has no free space")
