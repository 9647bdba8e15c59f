"""``episodic topo``: segment a map, evaluate on a benchmark folder.

::

    episodic topo segment MAP [--merge auto|labels|objects|none] [--labels FILE]
                              [--objects FILE] --out DIR [--memory DIR]
    episodic topo eval DIR [--merge auto|oracle|none] [--resolution M] [--json]
"""
from __future__ import annotations

import argparse
import json
import logging
import math
import sys
from pathlib import Path

from .common import Parser, SubParsers, UsageError

__all__ = ["register"]


def _cmd_segment(args: argparse.Namespace) -> int:
    from ..topo.grid import load_map
    from ..topo.merge import read_label_file, read_objects_file
    from ..topo.outputs import load_into_kb, room_polygons, room_graph, write_outputs
    from ..topo.pipeline import segment

    merge = args.merge or ("labels" if args.labels else "objects" if args.objects else "auto")
    if merge == "labels" and not args.labels:
        raise _usage("--merge labels needs --labels FILE")
    if merge == "objects" and not args.objects:
        raise _usage("--merge objects needs --objects FILE")
    args.out.mkdir(parents=True, exist_ok=True)     # fail early, before the work
    if args.memory is not None and args.memory.exists() and not args.memory.is_dir():
        raise _usage(f"--memory {args.memory}: not a directory")
    grid = load_map(args.map)
    if grid.cells.size >= _PROGRESS_CELLS:          # seconds of work: say what is being done
        logging.getLogger("pyengine.topo").setLevel(logging.INFO)
    labels = read_label_file(args.labels) if args.labels else None
    objects = read_objects_file(args.objects, grid) if args.objects else None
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


_PROGRESS_CELLS = 4_000_000
"""Maps of this many cells or more (a few seconds' work) log each stage to stderr."""


def _usage(message: str) -> UsageError:
    return UsageError(f"episodic topo segment: {message}")


def _cmd_eval(args: argparse.Namespace) -> int:
    from ..topo.evaluate import evaluate_folder
    from ..topo.grid import resample_factor

    if args.resolution is not None:
        try:
            resample_factor(0.05, args.resolution)
        except ValueError as err:
            raise UsageError(f"episodic topo eval: --resolution {args.resolution}: {err}") from None
    result = evaluate_folder(args.dir, args.merge, resolution=args.resolution)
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


def _metres(text: str) -> float:
    """A positive finite number of metres (argparse type)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text}: a positive finite number of metres")
    return value


def register(sub: SubParsers) -> None:
    """Add the ``topo`` command group to the ``episodic`` parser."""
    topo = sub.add_parser("topo", help="topological mapping: segment maps into rooms")
    tsub = topo.add_subparsers(dest="topo_command", required=True, parser_class=Parser)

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
    ev.add_argument("--resolution", type=_metres, metavar="M",
                    help="resample every map and its ground truth to M metres a cell first "
                         "(a whole multiple or fraction of 0.05)")
    ev.add_argument("--json", action="store_true", help="print one JSON object")
    ev.set_defaults(func=_cmd_eval)
