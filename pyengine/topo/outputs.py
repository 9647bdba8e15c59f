"""What a segmentation is written as: label image, GeoJSON, graph, facts, picture.

- :func:`room_polygons`: each room as a shapely (Multi)Polygon in map
  coordinates (metres), from the raster by contour tracing;
- :func:`to_geojson`: those polygons as a GeoJSON FeatureCollection;
- :func:`room_graph`: the room adjacency graph (networkx), each edge with
  the doorway point between the two rooms;
- :func:`load_into_kb`: the rooms and doorways as Prolog facts (``topo.pl``);
- :func:`stage_picture`: the five maps side by side (figures 6.3 to 6.11);
- :func:`write_outputs`: all of it into a directory.
"""
from __future__ import annotations

import json
import logging
import os
import time
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np
from scipy import ndimage
import shapely
from shapely import MultiPolygon, Polygon
from shapely.geometry import mapping
from skimage.measure import find_contours

from .grid import OccupancyGrid
from .pipeline import Segmentation

__all__ = ["room_polygons", "to_geojson", "room_graph", "load_into_kb", "stage_picture",
           "write_label_image", "write_outputs", "palette"]

log = logging.getLogger(__name__)


def _to_world(grid: OccupancyGrid, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Map coordinates of (fractional) cell coordinates, cell centres at integers."""
    h = grid.shape[0]
    lx = (cols + 0.5) * grid.resolution
    ly = (h - rows - 0.5) * grid.resolution
    x0, y0, yaw = grid.origin
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([x0 + c * lx - s * ly, y0 + s * lx + c * ly], axis=1)


def _mask_polygon(mask: np.ndarray, offset: tuple[int, int], grid: OccupancyGrid,
                  tolerance: float) -> MultiPolygon | Polygon | None:
    padded = np.pad(mask, 1).astype(np.uint8)
    rings, shells = [], []
    # contours wound with the mask on their left: counter-clockwise in
    # (row, col) around the mask's parts (shells), clockwise around holes
    for contour in find_contours(padded, 0.5, positive_orientation="high"):
        if len(contour) < 4:
            continue
        r, c = contour[:, 0], contour[:, 1]
        shell = bool(np.dot(r[:-1], c[1:]) - np.dot(r[1:], c[:-1]) > 0)
        ring = Polygon(_to_world(grid, r - 1 + offset[0], c - 1 + offset[1]))
        if not ring.is_valid:
            ring = ring.buffer(0)
        if ring.area > 0:
            rings.append(ring)
            shells.append(shell)
    geom = _nested(rings, shells) if all(isinstance(g, Polygon) for g in rings) else None
    if geom is None:
        geom = _nested_one_by_one(rings)
    if geom is None or geom.is_empty:
        return None
    return geom.simplify(tolerance * grid.resolution, preserve_topology=True)


def _nested(rings: list[Polygon], shells: list[bool]) -> Polygon | MultiPolygon | None:
    """The mask of ``rings``, its contours (which neither cross nor touch),
    ``shells`` telling the outer ones from the holes: each hole goes to the
    smallest shell around it (around one of its vertices).  One test per
    hole and shell, not a difference per hole (which grows with the holes
    of the room already taken out: 0.47 s of the 0.72 s of office_h's
    polygons).  None when the polygons it makes are not valid."""
    shell_ids = [i for i, sh in enumerate(shells) if sh]
    if not shell_ids:
        return None
    holes: dict[int, list] = {i: [] for i in shell_ids}
    hole_ids = [i for i, sh in enumerate(shells) if not sh]
    if len(shell_ids) == 1:
        holes[shell_ids[0]] = [rings[i].exterior.coords for i in hole_ids]
    elif hole_ids:
        first = np.array([rings[i].exterior.coords[0] for i in hole_ids])
        best = np.full(len(hole_ids), -1)
        best_area = np.full(len(hole_ids), np.inf)
        for i in shell_ids:
            inside = shapely.contains_xy(rings[i], first[:, 0], first[:, 1])
            smaller = inside & (rings[i].area < best_area)
            best[smaller], best_area[smaller] = i, rings[i].area
        if (best < 0).any():
            return None
        for k, i in zip(hole_ids, best.tolist()):
            holes[i].append(rings[k].exterior.coords)
    parts = [Polygon(rings[i].exterior.coords, holes[i]) for i in shell_ids]
    if not all(p.is_valid for p in parts):
        return None
    return (parts[0] if len(parts) == 1 else MultiPolygon(parts)).normalize()


def _nested_one_by_one(rings: list[Polygon | MultiPolygon]) -> Polygon | MultiPolygon | None:
    """:func:`_nested` for any rings, by differences and unions one by one."""
    geom: Polygon | MultiPolygon | None = None
    # shells and holes alternate in nesting: the largest first
    for ring in sorted(rings, key=lambda g: -g.area):
        if geom is not None and geom.contains(ring.representative_point()) and geom.covers(ring.buffer(-1e-9)):
            geom = geom.difference(ring)
        else:
            geom = ring if geom is None else geom.union(ring)
    return geom


def room_polygons(seg: Segmentation, *, tolerance: float = 0.5,
                  labels: np.ndarray | None = None) -> dict[int, Polygon | MultiPolygon]:
    """Each room (or region, given stage-4 ``labels``) as a polygon in metres.

    ``tolerance`` is the simplification tolerance in cells.
    """
    lab = seg.rooms.labels if labels is None else labels
    out: dict[int, Polygon | MultiPolygon] = {}
    for i, sl in enumerate(ndimage.find_objects(lab), start=1):
        if sl is None:
            continue
        geom = _mask_polygon(lab[sl] == i, (sl[0].start, sl[1].start), seg.grid, tolerance)
        if geom is not None:
            out[i] = geom
    return out


def _doorways_between_rooms(seg: Segmentation) -> dict[tuple[int, int], tuple[float, float, float]]:
    """For each pair of connected rooms, the narrowest doorway: (row, col, width in cells)."""
    room_of = seg.rooms.room_of_region()
    best: dict[tuple[int, int], tuple[float, float, float]] = {}
    for door in seg.regions.doors:
        a, b = (room_of.get(r) for r in door.regions)
        if a is None or b is None or a == b:
            continue
        key = (min(a, b), max(a, b))
        width = door.point.width
        if key not in best or width < best[key][2]:
            best[key] = (float(door.point.row), float(door.point.col), width)
    return best


def room_graph(seg: Segmentation, polygons: dict[int, Any] | None = None) -> nx.Graph:
    """The room adjacency graph.

    Nodes are room ids with ``name``, ``area`` (m^2) and ``centroid`` (x, y);
    an edge joins rooms that touch, with ``door`` = (x, y) of the doorway
    between them, ``width`` in metres, and ``border`` (cells of shared
    border) for rooms that touch without a doorway line.
    """
    grid = seg.grid
    lab = seg.rooms.labels
    g = nx.Graph()
    ids = list(seg.rooms.names)
    areas = np.bincount(lab.ravel(), minlength=max(ids, default=0) + 1)
    centres = _centres(lab, ids)
    for room, (r, c) in zip(ids, centres):
        x, y = _to_world(grid, np.array([r]), np.array([c]))[0]
        g.add_node(room, name=seg.rooms.names[room],
                   area=float(areas[room] * grid.resolution ** 2),
                   centroid=(float(x), float(y)))
    doorways = _doorways_between_rooms(seg)
    room_of = seg.rooms.room_of_region()
    borders: dict[tuple[int, int], int] = {}
    for (ra, rb), n in seg.regions.adjacency().items():
        a, b = room_of.get(ra), room_of.get(rb)
        if a is None or b is None or a == b:
            continue
        key = (min(a, b), max(a, b))
        borders[key] = borders.get(key, 0) + n
    touching = _border_cells(lab) if any(k not in doorways for k in borders) else {}
    for key, border in borders.items():
        if key in doorways:
            r, c, width = doorways[key]
        else:
            r, c, n = touching[key]
            width = float(np.sqrt(n))
        x, y = _to_world(grid, np.array([r]), np.array([c]))[0]
        g.add_edge(*key, door=(float(x), float(y)), width=float(width * grid.resolution),
                   border=int(border))
    return g


def _border_cells(lab: np.ndarray) -> dict[tuple[int, int], tuple[float, float, int]]:
    """For each pair ``(a, b)``, ``a < b``, of touching labels (8-neighbours):
    the mean row and column of the cells of ``a`` that touch ``b``, and how
    many there are.  One pass over the grid for all pairs."""
    h, w = lab.shape
    n = int(lab.max()) + 1
    keys, where = [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a = lab[max(0, -dr):h - max(0, dr), max(0, -dc):w - max(0, dc)]
        b = lab[max(0, dr):h - max(0, -dr) or None, max(0, dc):w - max(0, -dc) or None]
        rr, cc = np.nonzero((a != b) & (a > 0) & (b > 0))
        ia = (rr + max(0, -dr)) * w + cc + max(0, -dc)       # the cells' flat indices
        ib = (rr + max(0, dr)) * w + cc + max(0, dc)
        a, b = a[rr, cc].astype(np.int64), b[rr, cc].astype(np.int64)
        low_first = a < b
        keys.append(np.where(low_first, a * n + b, b * n + a))
        where.append(np.where(low_first, ia, ib))      # the cell of the lower label
    if not keys:
        return {}
    pairs = np.unique(np.stack([np.concatenate(keys), np.concatenate(where)]), axis=1)
    key, cell = pairs
    uniq, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    rows = np.bincount(inverse, weights=cell // w) / counts
    cols = np.bincount(inverse, weights=cell % w) / counts
    return {(int(k // n), int(k % n)): (float(r), float(c), int(t))
            for k, r, c, t in zip(uniq, rows, cols, counts)}


def to_geojson(seg: Segmentation, polygons: dict[int, Any] | None = None) -> dict[str, Any]:
    """The rooms as a GeoJSON FeatureCollection in map coordinates (metres)."""
    polygons = room_polygons(seg) if polygons is None else polygons
    features = []
    for room, geom in sorted(polygons.items()):
        features.append({
            "type": "Feature",
            "id": room,
            "properties": {"room": room, "name": seg.rooms.names[room],
                           "area_m2": round(float(geom.area), 4),
                           "regions": seg.rooms.members.get(room, [])},
            "geometry": mapping(geom),
        })
    return {"type": "FeatureCollection", "features": features,
            "properties": {"resolution": seg.grid.resolution, "origin": list(seg.grid.origin),
                           "source": seg.grid.source}}


def _rings(geom: Polygon | MultiPolygon) -> list[list[list[tuple[float, float]]]]:
    polys = list(geom.geoms) if isinstance(geom, MultiPolygon) else [geom]
    out = []
    for p in polys:
        rings = [list(p.exterior.coords)[:-1]] + [list(i.coords)[:-1] for i in p.interiors]
        out.append([[(float(x), float(y)) for x, y in ring] for ring in rings if len(ring) >= 3])
    return [p for p in out if p]


def load_into_kb(seg: Segmentation, polygons: dict[int, Any] | None = None,
                 graph: nx.Graph | None = None) -> int:
    """Replace the map facts of the open knowledge base with ``seg``'s rooms.

    Returns the number of rooms loaded.  The knowledge base must be open
    (:class:`pyengine.kb.KnowledgeBase`); the facts persist with it.
    """
    from ..bridge import query_once
    from ..frames.terms import Compound, to_prolog

    polygons = room_polygons(seg) if polygons is None else polygons
    graph = room_graph(seg, polygons) if graph is None else graph
    rooms = []
    for room, geom in sorted(polygons.items()):
        rings = [[[Compound("-", (x, y)) for x, y in ring] for ring in poly] for poly in _rings(geom)]
        rooms.append(Compound("room", (room, seg.rooms.names[room], float(geom.area), rings)))
    doors = [Compound("door", (a, b, d["door"][0], d["door"][1], d["width"]))
             for a, b, d in graph.edges(data=True) if a in polygons and b in polygons]
    query_once("pyterm:py_decode(R0, _R), pyterm:py_decode(D0, _D), "
               "journal:journal_transaction(( topo:topo_clear, "
               "forall(member(room(_I, _N, _A, _P), _R), topo:topo_add_region(_I, _N, _A, _P)), "
               "forall(member(door(_A1, _A2, _X, _Y, _W), _D), "
               "topo:topo_add_door(_A1, _A2, _X, _Y, _W)) ))",
               R0=to_prolog(rooms), D0=to_prolog(doors))
    return len(rooms)


def palette(n: int, seed: int = 7) -> np.ndarray:
    """``n + 1`` distinct light colours, index 0 dark grey."""
    rng = np.random.default_rng(seed)
    pal = rng.integers(90, 250, (n + 1, 3)).astype(np.uint8)
    pal[0] = (40, 40, 40)
    return pal


def _centres(lab: np.ndarray, ids: list[int]) -> list[tuple[float, float]]:
    """The mean (row, col) of the cells of each label in ``ids``."""
    if not ids:
        return []
    n = max(ids) + 1
    h, w = lab.shape
    counts = np.zeros(n)
    rows = np.zeros(n)
    cols = np.zeros(n)
    col_index = np.tile(np.arange(w, dtype=float), 256)
    for r0 in range(0, h, 256):          # in blocks of rows: no map-sized temporaries
        block = lab[r0:r0 + 256]
        flat = block.ravel()
        k = len(flat)
        counts += np.bincount(flat, minlength=n)[:n]
        rows += np.bincount(flat, weights=np.repeat(np.arange(r0, r0 + block.shape[0], dtype=float), w),
                            minlength=n)[:n]
        cols += np.bincount(flat, weights=col_index[:k], minlength=n)[:n]
    return [(rows[i] / counts[i], cols[i] / counts[i]) for i in ids]


_PICTURE_SIDE = 3000
"""The stage picture's panels are sampled down to at most this many pixels a side."""


def stage_picture(seg: Segmentation, *, crop: bool = True) -> np.ndarray:
    """The five stages side by side as an RGB image (figures 6.3 to 6.11).

    Raw map; cleaned map; GVD with critical points; regions; merged rooms.
    With ``crop`` every panel shows only the free space's bounding box.  A
    map larger than :data:`_PICTURE_SIDE` cells a side is sampled down
    (every k-th cell; doorway lines and points are drawn at that scale).
    """
    from skimage.draw import disk, line

    step = max(1, -(-max(seg.grid.shape) // _PICTURE_SIDE))
    if step > 1:
        seg = _sampled(seg, step)
    grid = seg.grid
    h, w = grid.shape
    raw = np.full((h, w, 3), 0, np.uint8)
    raw[grid.free] = 255
    raw[grid.unknown] = 180
    cleaned = (seg.free.astype(np.uint8) * 255)[..., None].repeat(3, 2)
    gvd_img = cleaned.copy()
    gvd_img[seg.free] = (235, 235, 235)
    gvd_img[seg.gvd] = (200, 30, 30)
    thick = max(1, min(h, w) // 300)
    for p in seg.critical:
        for end in p.ends:
            rr, cc = line(p.row, p.col, int(end[0]), int(end[1]))
            ok = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
            gvd_img[rr[ok], cc[ok]] = (30, 60, 220)
        rr, cc = disk((p.row, p.col), 1 + thick, shape=(h, w))
        gvd_img[rr, cc] = (30, 60, 220)
    regions = palette(seg.regions.count, 3)[seg.regions.labels]
    rooms = palette(seg.rooms.count, 11)[seg.rooms.labels]
    for img in (regions, rooms):
        img[~seg.free] = 0
    panels = [raw, cleaned, gvd_img, regions, rooms]
    if crop and seg.free.any():
        rows = np.flatnonzero(seg.free.any(axis=1))
        cols = np.flatnonzero(seg.free.any(axis=0))
        m = max(4, min(h, w) // 50)
        r0, r1 = max(0, rows.min() - m), min(h, rows.max() + m + 1)
        c0, c1 = max(0, cols.min() - m), min(w, cols.max() + m + 1)
        panels = [p[r0:r1, c0:c1] for p in panels]
    gap = np.full((panels[0].shape[0], max(4, panels[0].shape[1] // 60), 3), 255, np.uint8)
    out = [panels[0]]
    for p in panels[1:]:
        out += [gap, p]
    return np.concatenate(out, axis=1)


def _sampled(seg: Segmentation, k: int) -> Segmentation:
    """``seg`` with every ``k``-th cell, for a picture: its grids sampled,
    its critical points scaled (a GVD cell kept when any of its k x k is
    one, so that the GVD stays drawn)."""
    from dataclasses import replace

    from .critical import CriticalPoint
    from .merge import Rooms
    from .regions import Regions

    def s(a: np.ndarray) -> np.ndarray:
        return a[::k, ::k]

    gvd = ndimage.maximum_filter(seg.gvd, size=k)[::k, ::k]
    cps = [CriticalPoint(p.row // k, p.col // k, p.clearance / k,
                         ((p.ends[0][0] // k, p.ends[0][1] // k), (p.ends[1][0] // k, p.ends[1][1] // k)),
                         p.kind) for p in seg.critical]
    regions = Regions(s(seg.regions.labels), seg.regions.count, [], s(seg.regions.cut))
    rooms = Rooms(s(seg.rooms.labels), seg.rooms.names, seg.rooms.members)
    return replace(seg, grid=replace(seg.grid, cells=s(seg.grid.cells)), free=s(seg.free),
                   sealed=s(seg.sealed), gvd=gvd, critical=cps, regions=regions, rooms=rooms)


def write_label_image(labels: np.ndarray, path: str | os.PathLike[str]) -> None:
    """Write a label image as a 16-bit PNG (room ids, 0 = none)."""
    from PIL import Image

    if labels.max(initial=0) > 65535:
        raise ValueError("more than 65535 labels do not fit a 16-bit PNG")
    Image.fromarray(labels.astype(np.uint16)).save(path)


def write_outputs(seg: Segmentation, out: str | os.PathLike[str], *, picture: bool = True) -> dict[str, Path]:
    """Write every output of ``seg`` into the directory ``out``.

    Files: ``rooms.png`` (16-bit room ids), ``regions.png`` (16-bit stage-4
    region ids), ``rooms.geojson``, ``graph.json`` (networkx node-link),
    ``rooms.pl`` (the Prolog facts, loadable with consult/1), ``stages.png``
    (the five maps) and ``summary.json``.
    """
    from PIL import Image

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    polygons = room_polygons(seg)
    graph = room_graph(seg, polygons)
    log.info("%s: room polygons and graph in %.2f s", seg.grid.source or "map",
             time.perf_counter() - start)
    files = {"rooms": d / "rooms.png", "regions": d / "regions.png",
             "geojson": d / "rooms.geojson", "graph": d / "graph.json",
             "facts": d / "rooms.pl", "summary": d / "summary.json"}
    write_label_image(seg.rooms.labels, files["rooms"])
    write_label_image(seg.regions.labels, files["regions"])
    files["geojson"].write_text(json.dumps(to_geojson(seg, polygons)))
    files["graph"].write_text(json.dumps(nx.node_link_data(graph, edges="edges")))
    files["facts"].write_text(_facts_text(seg, polygons, graph))
    if picture:
        files["stages"] = d / "stages.png"
        # zlib's fastest level: half the time of the default on a large
        # map's picture (2.2 s against 1.2 on 3000 x 3000), files 45% larger
        Image.fromarray(stage_picture(seg)).save(files["stages"], compress_level=1)
    summary = {"map": seg.grid.source, "shape": list(seg.grid.shape),
               "resolution": seg.grid.resolution, "merge": seg.merge,
               "critical_points": len(seg.critical), "region_count": seg.regions.count,
               "rooms": {str(k): v for k, v in seg.rooms.names.items()},
               "regions": _region_summary(seg),
               "seconds": {k: round(v, 4) for k, v in seg.seconds.items()}}
    files["summary"].write_text(json.dumps(summary, indent=2))
    log.info("%s: outputs written in %.2f s", seg.grid.source or "map", time.perf_counter() - start)
    return files


def _region_summary(seg: Segmentation) -> list[dict[str, Any]]:
    """Stage-4 regions with centre and area, for a person writing a label file."""
    lab = seg.regions.labels
    ids = list(range(1, seg.regions.count + 1))
    if not ids:
        return []
    centres = _centres(lab, ids)
    room_of = seg.rooms.room_of_region()
    out = []
    for i, (r, c) in zip(ids, centres):
        x, y = _to_world(seg.grid, np.array([r]), np.array([c]))[0]
        out.append({"region": i, "room": room_of.get(i), "x": round(float(x), 3),
                    "y": round(float(y), 3), "row": int(round(r)), "col": int(round(c)),
                    "area_m2": round(float(seg.regions.areas[i] * seg.grid.resolution ** 2), 3)})
    return out


def _facts_text(seg: Segmentation, polygons: dict[int, Any], graph: nx.Graph) -> str:
    from ..frames.terms import format_term

    lines = ["% Rooms of " + str(seg.grid.source or "a map") + ", as written by pyengine.topo.",
             "% region(Id, Name, AreaM2, Polygons): polygons are lists of rings of X-Y (metres).",
             "% door(Room1, Room2, X, Y, WidthM).", ""]
    for room, geom in sorted(polygons.items()):
        rings = "[" + ",".join(
            "[" + ",".join("[" + ",".join(f"{x:.3f}-{y:.3f}" for x, y in ring) + "]" for ring in poly) + "]"
            for poly in _rings(geom)) + "]"
        lines.append(f"region({room}, {format_term(seg.rooms.names[room])}, {geom.area:.3f}, {rings}).")
    for a, b, data in sorted(graph.edges(data=True)):
        x, y = data["door"]
        lines.append(f"door({a}, {b}, {x:.3f}, {y:.3f}, {data['width']:.3f}).")
    return "\n".join(lines) + "\n"
