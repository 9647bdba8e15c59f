"""Recall latency against the number of events in memory; prints one JSON object.

For 100, 1,000, 10,000 and 100,000 events in memory (one in ten a semantic
type with an induced policy, the others single episodes), the median and
95th percentile of a two-phase recall (indexed shallow query, then the
candidates' policies) of a fresh observation, beside a linear scan that
evaluates every stored policy.  Times are Prolog CPU seconds of the recall
alone.

    .venv/bin/python bench/recall.py [--sizes 100,1000,10000,100000] [--queries 200]
"""
from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from pathlib import Path

from pyengine.bridge import query_once
from pyengine.kb import KnowledgeBase

log = logging.getLogger("bench.recall")
HELPER = Path(__file__).resolve().parent / "recall_bench.pl"


def percentile(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def bench(n: int, queries: int, scans: int) -> dict:
    with KnowledgeBase():
        query_once("load_files(F, [if(not_loaded)])", F=str(HELPER))
        start = time.perf_counter()
        query_once("recall_bench:bench_build(N, 7)", N=n)
        built = time.perf_counter() - start
        log.info("%d events built in %.1f s", n, built)
        times, cands = [], []
        for q in range(queries):
            a = query_once("recall_bench:bench_query_event(S, _E), recall_bench:bench_recall(_E, T, C)",
                           S=1000 + q)
            assert a is not None
            times.append(float(a["T"]))
            cands.append(int(a["C"]))
        scan = []
        for q in range(scans):
            a = query_once("recall_bench:bench_query_event(S, _E), recall_bench:bench_scan(_E, T, _)",
                           S=5000 + q)
            assert a is not None
            scan.append(float(a["T"]))
    return {"events": n, "build_seconds": round(built, 2),
            "recall_ms_median": round(1000 * statistics.median(times), 3),
            "recall_ms_p95": round(1000 * percentile(times, 0.95), 3),
            "candidates_median": statistics.median(cands),
            "scan_ms_median": round(1000 * statistics.median(scan), 2),
            "scan_ms_p95": round(1000 * percentile(scan, 0.95), 2),
            "queries": queries, "scans": scans}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="100,1000,10000,100000")
    ap.add_argument("--queries", type=int, default=200)
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s", stream=sys.stderr)
    rows = []
    for n in (int(x) for x in args.sizes.split(",")):
        scans = max(3, min(50, 200_000 // max(n, 1)))
        rows.append(bench(n, args.queries, scans))
        log.info("%s", rows[-1])
    json.dump({"bench": "recall", "rows": rows}, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
