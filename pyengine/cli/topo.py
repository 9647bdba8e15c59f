"""``episodic topo``: segment a map, evaluate on a benchmark folder.

::

    episodic topo segment MAP [--merge auto|labels|objects|none] [--labels FILE]
                              [--objects FILE] --out DIR [--memory DIR]
    episodic topo update DIR [--set CELLS] [--clear CELLS] [--memory DIR]
    episodic topo eval DIR [--merge auto|oracle|none] [--resolution M] [--json]
"""
from __future__ import annotations

import argparse
import json
import logging
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from .common import Parser, SubParsers, UsageError

if TYPE_CHECKING:
    from ..topo.pipeline import Segmentation

__all__ = ["register"]


def _cmd_segment(args: argparse.Namespace) -> int:
    from ..topo.grid import load_map, save_map
    from ..topo.merge import read_label_file, read_objects_file
    from ..topo.outputs import write_outputs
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
    files["map"] = save_map(grid, args.out / _MAP)     # what topo update changes
    print(f"{args.map}: {len(seg.critical)} critical points, {seg.regions.count} regions, "
          f"{seg.rooms.count} rooms ({merge} merge) in {seg.total_seconds:.2f} s")
    _report(files, seg, args.memory)
    return 0


_MAP = "map.yaml"
"""The map as last segmented, in a segment command's output directory."""

_PROGRESS_CELLS = 4_000_000
"""Maps of this many cells or more (a few seconds' work) log each stage to stderr."""


def _usage(message: str, command: str = "segment") -> UsageError:
    return UsageError(f"episodic topo {command}: {message}")


def _cmd_update(args: argparse.Namespace) -> int:
    from ..topo.grid import load_map, save_map
    from ..topo.outputs import write_outputs
    from ..topo.update import LiveSegmentation

    yaml_path = args.dir / _MAP
    if not yaml_path.is_file():
        raise _usage(f"{args.dir}: no {_MAP} (segment a map there first: episodic topo "
                     f"segment MAP --out {args.dir})", "update")
    merge = _segmented_merge(args.dir)
    if merge not in ("auto", "none"):
        raise _usage(f"{args.dir} was segmented with --merge {merge}; the rooms follow a "
                     "changed map with auto or none", "update")
    if not args.set and not args.clear:
        raise _usage("nothing to change: give --set CELLS or --clear CELLS", "update")
    if args.memory is not None and args.memory.exists() and not args.memory.is_dir():
        raise _usage(f"--memory {args.memory}: not a directory", "update")
    grid = load_map(yaml_path)
    set_cells = _cells(args.set, "--set", grid.shape)
    clear_cells = _cells(args.clear, "--clear", grid.shape)
    both = set(set_cells) & set(clear_cells)
    if both:
        raise _usage(f"cell {min(both)} is both in --set and in --clear", "update")
    live = LiveSegmentation(grid, merge=merge)            # type: ignore[arg-type]
    before = live.segmentation.rooms.count
    report = live.apply(set_cells=set_cells or None, clear_cells=clear_cells or None)
    seg = live.segmentation
    files = write_outputs(seg, args.dir)
    save_map(live.grid, yaml_path)
    print(f"{args.dir}: {report.set_cells} cells set, {report.cleared_cells} cleared: "
          f"{seg.rooms.count} rooms (were {before}), {seg.regions.count} regions, "
          f"updated in {report.seconds:.3f} s")
    _report(files, seg, args.memory)
    return 0


def _report(files: dict[str, Path], seg: Segmentation, memory: Path | None) -> None:
    """Print the files written; with ``memory``, store the rooms there too."""
    from ..topo.outputs import load_into_kb, room_graph, room_polygons

    for name, path in files.items():
        print(f"  {name:8s} {path}")
    if memory:
        from ..kb import KnowledgeBase

        with KnowledgeBase(memory) as kb:
            polygons = room_polygons(seg)
            n = load_into_kb(seg, polygons, room_graph(seg, polygons))
        del kb
        print(f"  memory   {memory}: {n} rooms stored")


def _segmented_merge(directory: Path) -> str:
    """The merge mode a segment command wrote into ``directory``'s summary."""
    path = directory / "summary.json"
    try:
        summary = json.loads(path.read_text())
        return str(summary["merge"])
    except (OSError, ValueError, KeyError, TypeError):
        raise _usage(f"{path}: not the summary a segment command writes", "update") from None


def _cells(texts: list[str] | None, flag: str, shape: tuple[int, int]) -> list[tuple[int, int]]:
    """Cells from ``--set``/``--clear`` texts: ``ROW,COL`` or the box
    ``R0:R1,C0:C1`` (rows R0 to R1-1, columns C0 to C1-1), several
    separated by ``;``, each inside a map of ``shape``."""
    out: list[tuple[int, int]] = []
    for text in texts or []:
        for part in filter(None, (p.strip() for p in text.split(";"))):
            try:
                rows, cols = (_span(x) for x in part.split(","))
            except ValueError:
                raise _usage(f"{part!r}: cells are ROW,COL or R0:R1,C0:C1, whole numbers",
                             "update") from None
            if rows.stop > shape[0] or cols.stop > shape[1]:
                raise _usage(f"{flag}: cell {(rows.stop - 1, cols.stop - 1)} is outside the "
                             f"{shape[0]} x {shape[1]} map", "update")
            out += [(r, c) for r in rows for c in cols]
    return out


def _span(text: str) -> range:
    low, colon, high = text.strip().partition(":")
    start = int(low)
    stop = int(high) if colon else start + 1
    if start < 0 or stop <= start:
        raise ValueError(text)
    return range(start, stop)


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

    up = tsub.add_parser("update", help="update the rooms of a segmented map after cells change "
                                        "(a door closes, furniture moves)")
    up.add_argument("dir", type=Path, help="the output directory of a segment command")
    up.add_argument("--set", action="append", metavar="CELLS",
                    help="cells that became occupied: ROW,COL or R0:R1,C0:C1 (half-open), "
                         "several separated by ';' (repeatable)")
    up.add_argument("--clear", action="append", metavar="CELLS",
                    help="cells that became free, the same way (repeatable)")
    up.add_argument("--memory", type=Path, metavar="DIR",
                    help="also replace the rooms stored in this memory")
    up.set_defaults(func=_cmd_update)

    ev = tsub.add_parser("eval", help="score the segmentation on a benchmark folder")
    ev.add_argument("dir", type=Path, help="a folder like ../shared/maps/bormann")
    ev.add_argument("--merge", choices=["auto", "oracle", "none"], default="auto")
    ev.add_argument("--resolution", type=_metres, metavar="M",
                    help="resample every map and its ground truth to M metres a cell first "
                         "(a whole multiple or fraction of 0.05)")
    ev.add_argument("--json", action="store_true", help="print one JSON object")
    ev.set_defaults(func=_cmd_eval)
