"""``episodic topo``: segment a map, evaluate on a benchmark folder.

::

    episodic topo segment MAP [--merge auto|labels|objects|none] [--labels FILE]
                              [--objects FILE] --out DIR [--memory DIR]
    episodic topo eval DIR [--merge auto|oracle|none] [--json]
"""
from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path
from typing import Any

__all__ = ["register", "evaluate_folder"]

log = logging.getLogger(__name__)


def _read_objects(path: Path, grid: Any) -> list[tuple[str, tuple[int, int]]]:
    from .grid import MapError, read_json

    data = read_json(path, "objects file")
    if not isinstance(data, list):
        raise MapError(path, 'an objects file is a list of {"class": ..., "x": ..., "y": ...}')
    out = []
    for i, item in enumerate(data):
        if not isinstance(item, dict) or "class" not in item:
            raise MapError(path, f"item {i} has no 'class'")
        try:
            if "x" in item and "y" in item:
                cell = grid.world_to_cell(float(item["x"]), float(item["y"]))
            elif "row" in item and "col" in item:
                cell = (int(item["row"]), int(item["col"]))
            else:
                raise MapError(path, f"item {i} needs x and y (metres) or row and col")
        except (TypeError, ValueError):
            raise MapError(path, f"item {i}: x, y, row and col must be numbers") from None
        out.append((str(item["class"]), cell))
    return out


def _cmd_segment(args: argparse.Namespace) -> int:
    from .grid import load_map
    from .merge import read_label_file
    from .outputs import load_into_kb, room_polygons, room_graph, write_outputs
    from .pipeline import segment

    merge = args.merge or ("labels" if args.labels else "objects" if args.objects else "auto")
    if merge == "labels" and not args.labels:
        raise _usage("--merge labels needs --labels FILE")
    if merge == "objects" and not args.objects:
        raise _usage("--merge objects needs --objects FILE")
    args.out.mkdir(parents=True, exist_ok=True)     # fail early, before the work
    if args.memory is not None and args.memory.exists() and not args.memory.is_dir():
        raise _usage(f"--memory {args.memory}: not a directory")
    grid = load_map(args.map)
    labels = read_label_file(args.labels) if args.labels else None
    objects = _read_objects(args.objects, grid) if args.objects else None
    seg = segment(grid, merge=merge, labels=labels, objects=objects)
    files = write_outputs(seg, args.out)
    print(f"{args.map}: {len(seg.critical)} critical points, {seg.regions.count} regions, "
          f"{seg.rooms.count} rooms ({merge} merge) in {seg.total_seconds:.2f} s")
    for name, path in files.items():
        print(f"  {name:8s} {path}")
    if args.memory:
        from ..kb import KnowledgeBase

        with KnowledgeBase(args.memory) as kb:
            polygons = room_polygons(seg)
            n = load_into_kb(seg, polygons, room_graph(seg, polygons))
        del kb
        print(f"  memory   {args.memory}: {n} rooms stored")
    return 0


def _usage(message: str) -> Exception:
    from ..cli import UsageError

    return UsageError(f"episodic topo segment: {message}")


def evaluate_folder(folder: Path, merge: str = "auto") -> dict[str, Any]:
    """Score every map of a benchmark folder (names as in ../shared/maps/bormann).

    For each ``M_gt_segmentation.png`` the maps ``M.png`` (variant plain) and
    ``M_furnitures.png`` (variant furnished) are segmented and scored against
    it.  Returns the JSON object of ``episodic topo eval``.
    """
    from .evaluate import ground_truth_rooms, score
    from .grid import MapError, load_map
    from .pipeline import segment

    if not folder.is_dir():
        raise MapError(folder, "no such folder")
    truths = sorted(folder.glob("*_gt_segmentation.png"))
    if not truths:
        raise MapError(folder, "holds no *_gt_segmentation.png ground truth")
    rows = []
    for k, gt_path in enumerate(truths, start=1):
        name = gt_path.name[: -len("_gt_segmentation.png")]
        gt = ground_truth_rooms(gt_path)
        for variant, suffix in (("plain", ""), ("furnished", "_furnitures")):
            path = folder / f"{name}{suffix}.png"
            if not path.is_file():
                continue
            grid = load_map(path)
            if grid.shape != gt.shape:
                raise MapError(path, f"is {grid.shape} but its ground truth is {gt.shape}")
            start = time.perf_counter()
            seg = segment(grid, merge=merge, ground_truth=gt)  # type: ignore[arg-type]
            seconds = time.perf_counter() - start
            s = score(seg.rooms.labels, gt)
            rows.append({"map": name, "variant": variant, "precision": round(s.precision, 4),
                         "recall": round(s.recall, 4), "precision_pooled": round(s.precision_pooled, 4),
                         "recall_pooled": round(s.recall_pooled, 4), "seconds": round(seconds, 3)})
        log.info("[%d/%d] %s", k, len(truths), name)
    mean: dict[str, dict[str, float]] = {}
    for variant in ("plain", "furnished"):
        sel = [r for r in rows if r["variant"] == variant]
        if sel:
            mean[variant] = {key: round(sum(r[key] for r in sel) / len(sel), 4)
                             for key in ("precision", "recall", "precision_pooled",
                                         "recall_pooled", "seconds")}
            mean[variant]["maps"] = len(sel)
    return {"merge": merge, "maps": rows, "mean": mean}


def _cmd_eval(args: argparse.Namespace) -> int:
    result = evaluate_folder(args.dir, args.merge)
    if args.json:
        json.dump(result, sys.stdout)
        print()
        return 0
    print(f"{'map':28s} {'variant':9s} {'P':>6s} {'R':>6s} {'P pool':>7s} {'R pool':>7s} {'s':>6s}")
    for r in result["maps"]:
        print(f"{r['map']:28s} {r['variant']:9s} {r['precision']:6.3f} {r['recall']:6.3f} "
              f"{r['precision_pooled']:7.3f} {r['recall_pooled']:7.3f} {r['seconds']:6.2f}")
    for variant, m in result["mean"].items():
        print(f"{'mean':28s} {variant:9s} {m['precision']:6.3f} {m['recall']:6.3f} "
              f"{m['precision_pooled']:7.3f} {m['recall_pooled']:7.3f} {m['seconds']:6.2f}")
    return 0


def register(sub: Any) -> None:
    """Add the ``topo`` command group to the ``episodic`` parser."""
    from ..cli import _Parser

    topo = sub.add_parser("topo", help="topological mapping: segment maps into rooms")
    tsub = topo.add_subparsers(dest="topo_command", required=True, parser_class=_Parser)

    seg = tsub.add_parser("segment", help="segment a map and write its outputs")
    seg.add_argument("map", type=Path, help="a ROS map YAML or a map image")
    seg.add_argument("--merge", choices=["auto", "labels", "objects", "none"],
                     help="how regions are merged into rooms (default: auto, or labels/objects "
                          "when --labels/--objects is given)")
    seg.add_argument("--labels", type=Path, metavar="FILE",
                     help='JSON {"region id": "name"} for --merge labels (region ids as in a '
                          '--merge none run: regions.png and summary.json)')
    seg.add_argument("--objects", type=Path, metavar="FILE",
                     help='JSON [{"class": "fridge", "x": 1.2, "y": 3.4}, ...] for --merge objects')
    seg.add_argument("--out", type=Path, required=True, metavar="DIR", help="where to write the outputs")
    seg.add_argument("--memory", type=Path, metavar="DIR",
                     help="also store the rooms as facts in this memory")
    seg.set_defaults(func=_cmd_segment)

    ev = tsub.add_parser("eval", help="score the segmentation on a benchmark folder")
    ev.add_argument("dir", type=Path, help="a folder like ../shared/maps/bormann")
    ev.add_argument("--merge", choices=["auto", "oracle", "none"], default="auto")
    ev.add_argument("--json", action="store_true", help="print one JSON object")
    ev.set_defaults(func=_cmd_eval)
