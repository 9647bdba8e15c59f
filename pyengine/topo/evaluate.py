"""Room segmentation scored as in Bormann et al. (``../shared/maps/README.md``).

A segmentation is a label image the size of the map, 0 unassigned.  Segments
are labels with more than 100 pixels; ground-truth rooms are the
8-connected regions of grey > 250 in the ground-truth image, of more than
100 pixels.  With o(s, g) the pixels shared by segment s and room g:

- precision = mean over segments of max_g o(s, g) / |s|
- recall = mean over rooms of max_s o(s, g) / |g|
- the pooled variants divide the summed best overlaps by the summed areas.

Examples
--------
>>> import numpy as np
>>> gt = np.zeros((20, 40), np.int32); gt[:, :20] = 1; gt[:, 20:] = 2
>>> seg = np.ones((20, 40), np.int32)            # one segment over both rooms
>>> s = score(seg, gt)
>>> round(s.precision, 2), round(s.recall, 2)
(0.5, 1.0)
"""
from __future__ import annotations

import logging
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from .grid import MapError, load_map, resample, resample_factor
from .pipeline import segment

__all__ = ["Score", "score", "region_overlaps", "score_merged", "ground_truth_rooms",
           "resample_truth", "read_truth_image", "evaluate_folder", "MIN_AREA"]

log = logging.getLogger(__name__)

MIN_AREA = 100
"""Segments and rooms of this many pixels or fewer do not count."""

_EIGHT = np.ones((3, 3), bool)


@dataclass(frozen=True)
class Score:
    """Precision and recall of one segmentation."""

    precision: float
    recall: float
    precision_pooled: float
    recall_pooled: float
    segments: int
    rooms: int

    def as_dict(self) -> dict[str, float | int]:
        """The fields as a dict (for JSON)."""
        return asdict(self)


def ground_truth_rooms(path_or_grey: str | os.PathLike[str] | np.ndarray, *,
                       min_area: int = MIN_AREA) -> np.ndarray:
    """Label the rooms of a ground-truth image: 8-connected grey > 250, > ``min_area`` px."""
    if isinstance(path_or_grey, np.ndarray):
        grey = path_or_grey
    else:
        grey = read_truth_image(Path(path_or_grey))
    labels, n = ndimage.label(grey > 250, structure=_EIGHT)
    if n == 0:
        return labels.astype(np.int32)
    sizes = np.bincount(labels.ravel(), minlength=n + 1)
    keep = sizes > min_area
    keep[0] = False
    remap = np.zeros(n + 1, np.int32)
    remap[keep] = np.arange(1, int(keep.sum()) + 1, dtype=np.int32)
    return remap[labels]


def _compact(labels: np.ndarray, min_area: int = MIN_AREA) -> tuple[np.ndarray, np.ndarray]:
    """Relabel 1..K keeping labels with > ``min_area`` pixels; returns labels and sizes."""
    flat = labels.ravel().astype(np.int64)
    uniq, inverse, counts = np.unique(flat, return_inverse=True, return_counts=True)
    keep = (uniq != 0) & (counts > min_area)
    remap = np.zeros(len(uniq), np.int64)
    remap[keep] = np.arange(1, int(keep.sum()) + 1)
    return remap[inverse].reshape(labels.shape), counts[keep]


def score(segmentation: np.ndarray, rooms: np.ndarray, *, min_area: int = MIN_AREA) -> Score:
    """Score ``segmentation`` against ground-truth ``rooms`` (both label images).

    ``rooms`` should come from :func:`ground_truth_rooms`; ``segmentation`` may
    use any integer labels (0 = unassigned).  Segments and rooms of
    ``min_area`` pixels or fewer do not count (the protocol's 100 at 0.05 m
    a pixel: scale it for another resolution).
    """
    if segmentation.shape != rooms.shape:
        raise ValueError(f"segmentation {segmentation.shape} and ground truth {rooms.shape} differ in size")
    seg, seg_sizes = _compact(segmentation, min_area)
    gt, gt_sizes = _compact(rooms, min_area)
    ns, ng = len(seg_sizes), len(gt_sizes)
    both = (seg > 0) & (gt > 0)
    pair = seg[both] * (ng + 1) + gt[both]
    overlap = np.bincount(pair, minlength=(ns + 1) * (ng + 1)).reshape(ns + 1, ng + 1)[1:, 1:]
    return _figures(overlap, seg_sizes, gt_sizes)


def _figures(overlap: np.ndarray, seg_sizes: np.ndarray, gt_sizes: np.ndarray) -> Score:
    """The protocol's figures from o(s, g) of the segments and rooms that
    count, and their sizes."""
    ns, ng = len(seg_sizes), len(gt_sizes)
    if ns == 0 or ng == 0:
        return Score(0.0, 0.0, 0.0, 0.0, ns, ng)
    best_s = overlap.max(axis=1)          # per segment
    best_g = overlap.max(axis=0)          # per room
    return Score(
        precision=float(np.mean(best_s / seg_sizes)),
        recall=float(np.mean(best_g / gt_sizes)),
        precision_pooled=float(best_s.sum() / seg_sizes.sum()),
        recall_pooled=float(best_g.sum() / gt_sizes.sum()),
        segments=ns,
        rooms=ng,
    )


def region_overlaps(regions: np.ndarray, rooms: np.ndarray, *,
                    min_area: int = MIN_AREA) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What :func:`score_merged` needs of regions (a label image of ids
    0..n, 0 none) and ground-truth ``rooms``: o(r, g) for every region r
    (row 0: no region) and every room g that counts, the regions' sizes and
    the rooms' sizes."""
    if regions.shape != rooms.shape:
        raise ValueError(f"regions {regions.shape} and ground truth {rooms.shape} differ in size")
    gt, gt_sizes = _compact(rooms, min_area)
    n = int(regions.max(initial=0)) + 1
    ng = len(gt_sizes)
    sizes = np.bincount(regions.ravel(), minlength=n)
    inside = gt > 0
    overlap = np.bincount(regions[inside].astype(np.int64) * ng + (gt[inside] - 1),
                          minlength=n * ng).reshape(n, ng)
    return overlap, sizes, gt_sizes


def score_merged(overlaps: tuple[np.ndarray, np.ndarray, np.ndarray], room_of: np.ndarray, *,
                 min_area: int = MIN_AREA) -> Score:
    """:func:`score` of the rooms that merge regions, from the regions'
    :func:`region_overlaps` and each region's room (``room_of[r]``, 0 for
    none; ``room_of[0]`` is 0): what ``score(room_of[regions], rooms)``
    gives, without the images, so that many merges of one map's regions
    are scored at the cost of their region graph."""
    overlap, sizes, gt_sizes = overlaps
    room_of = np.asarray(room_of, np.int64)
    m = int(room_of.max(initial=0)) + 1
    room_overlap = np.zeros((m, overlap.shape[1]), np.int64)
    np.add.at(room_overlap, room_of, overlap)
    room_sizes = np.bincount(room_of, weights=sizes, minlength=m).astype(np.int64)
    keep = room_sizes > min_area
    keep[0] = False
    return _figures(room_overlap[keep], room_sizes[keep], gt_sizes)


def read_truth_image(path: Path) -> np.ndarray:
    """A ground-truth image's grey levels (what :func:`ground_truth_rooms` labels)."""
    from PIL import Image

    with Image.open(path) as img:
        return np.asarray(img.convert("L"))


def resample_truth(grey: np.ndarray, old: float, new: float) -> np.ndarray:
    """A ground-truth image resampled as :func:`pyengine.topo.grid.resample`
    resamples its map: a coarser pixel is as dark as the darkest it covers
    (a wall stays a wall), a finer one the pixel it lies in."""
    k, coarser = resample_factor(old, new)
    if k == 1:
        return grey
    if not coarser:
        return np.repeat(np.repeat(grey, k, axis=0), k, axis=1)
    h, w = grey.shape
    padded = np.zeros((-(-h // k) * k, -(-w // k) * k), grey.dtype)
    padded[:h, :w] = grey
    return padded.reshape(padded.shape[0] // k, k, padded.shape[1] // k, k).min(axis=(1, 3))


def evaluate_folder(folder: Path, merge: str = "auto", *,
                    resolution: float | None = None) -> dict[str, Any]:
    """Score every map of a benchmark folder (names as in ../shared/maps/bormann).

    For each ``M_gt_segmentation.png`` the maps ``M.png`` (variant plain) and
    ``M_furnitures.png`` (variant furnished) are segmented and scored against
    it.  With ``resolution`` (a whole multiple or fraction of the maps'
    0.05 m), every map and its ground truth are resampled to it first
    (:func:`pyengine.topo.grid.resample`, :func:`resample_truth`) and the
    protocol's smallest area is kept in square metres.  Returns the JSON
    object of ``episodic topo eval``.
    """
    if not folder.is_dir():
        raise MapError(folder, "no such folder")
    base = 0.05
    target = base if resolution is None else resolution
    resample_factor(base, target)                  # a ValueError before any work
    min_area = int(round(MIN_AREA * (base / target) ** 2))
    truths = sorted(folder.glob("*_gt_segmentation.png"))
    if not truths:
        raise MapError(folder, "holds no *_gt_segmentation.png ground truth")
    rows = []
    for k, gt_path in enumerate(truths, start=1):
        name = gt_path.name[: -len("_gt_segmentation.png")]
        grey = read_truth_image(gt_path)
        for variant, suffix in (("plain", ""), ("furnished", "_furnitures")):
            path = folder / f"{name}{suffix}.png"
            if not path.is_file():
                continue
            grid = load_map(path, resolution=base)
            if grid.shape != grey.shape:
                raise MapError(path, f"is {grid.shape} but its ground truth is {grey.shape}")
            grid = resample(grid, target)
            gt = ground_truth_rooms(resample_truth(grey, base, target), min_area=min_area)
            start = time.perf_counter()
            seg = segment(grid, merge=merge, ground_truth=gt)  # type: ignore[arg-type]
            seconds = time.perf_counter() - start
            s = score(seg.rooms.labels, gt, min_area=min_area)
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
    return {"merge": merge, "resolution": target, "maps": rows, "mean": mean}
