#!/usr/bin/env python3
"""Print the README's tables of the induction experiments from the JSON
files that scripts/induction-experiments.sh writes (default
docs/experiments/), as Markdown."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any


def _ante(cell: dict[str, Any]) -> str:
    mean = cell.get("ante_mean")
    text = "n/a" if mean is None else f"{mean:.2f}"
    return f"{text} ({cell['not_recreated']} not)" if cell.get("not_recreated") else text


def table_6_1(result: dict[str, Any]) -> list[str]:
    learners = result["learners"]
    lines = ["| ESL | sequence types | " + " | ".join(f"{n} ANTE" for n in learners)
             + " | table 6.1 ANTE |",
             "| --- | --- | " + " | ".join("---" for _ in learners) + " | --- |"]
    for row in result["by_esl"]:
        paper = (row["thesis_table_6_1"] or {}).get("ante", "-")
        lines.append(f"| {row['esl']} | {row['ansc']} | "
                     + " | ".join(_ante(row[n]) for n in learners) + f" | {paper} |")
    return lines


def summary(result: dict[str, Any]) -> list[str]:
    lines = ["| learner | ANTE (sd) | not recreated | final error (sd) | fp | fn |",
             "| --- | --- | --- | --- | --- | --- |"]
    runs = result["runs"]
    for name, s in result["summary"].items():
        if "ante_mean" in s:
            fp = _mean(r["types"][t][name]["curve"][-1]["fp"] for r in runs for t in r["types"])
            fn = _mean(r["types"][t][name]["curve"][-1]["fn"] for r in runs for t in r["types"])
            ante = "n/a" if s["ante_mean"] is None else f"{s['ante_mean']:.2f} ({s['ante_sd']:.2f})"
            lines.append(f"| {name} | {ante} | {s['not_recreated']} of {s['runs']} | "
                         f"{s['final_error_mean']:.4f} ({s['final_error_sd']:.4f}) | "
                         f"{fp:.4f} | {fn:.4f} |")
        else:
            key = next(k for k in s if k.startswith("k_to_reach"))
            fp = _mean(v["fp"] for r in runs for v in r["baselines"][name][-1]["types"].values())
            fn = _mean(v["fn"] for r in runs for v in r["baselines"][name][-1]["types"].values())
            lines.append(f"| {name} | reaches the {key.removeprefix('k_to_reach_')} "
                         f"learner's final error after "
                         f"{s[key] if s[key] is not None else 'never'} | - | "
                         f"{s['final_error_mean']:.4f} | {fp:.4f} | {fn:.4f} |")
    return lines


def _mean(values: Any) -> float:
    vs = list(values)
    return sum(vs) / len(vs) if vs else 0.0


def sweep(results: list[dict[str, Any]]) -> list[str]:
    names = list(results[0]["levels"][0]["summary"])
    lines = ["| stress | " + " | ".join(names) + " |",
             "| --- | " + " | ".join("---" for _ in names) + " |"]
    for result in results:
        for row in result["levels"]:
            cells = []
            for n in names:
                s = row["summary"][n]
                cell = f"{s['final_error_mean']:.3f}"
                if "not_recreated" in s:
                    cell += f" ({s['runs'] - s['not_recreated']}/{s['runs']})"
                cells.append(cell)
            lines.append(f"| {result['kind']} {row['level']:g} | " + " | ".join(cells) + " |")
    return lines


def critical(results: list[dict[str, Any]]) -> list[str]:
    lines = ["| scenario | events, critical | mean ESL | longest | events, every action | "
             "mean ESL | longest |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in results:
        c, e = r["critical"], r["every_action"]
        lines.append(f"| {Path(r['scenario']).name} | {c['events']} | {c['mean_esl']:.2f} | "
                     f"{c['longest']} | {e['events']} | {e['mean_esl']:.2f} | {e['longest']} |")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("folder", nargs="?", type=Path, default=Path("docs/experiments"))
    args = parser.parse_args()
    load = lambda name: json.loads((args.folder / f"{name}.json").read_text())  # noqa: E731
    try:
        table = load("table_6_1")
        print("Table 6.1 (household)\n")
        print("\n".join(table_6_1(table)) + "\n")
        print("Summary (household, no stress)\n")
        print("\n".join(summary(table)) + "\n")
        for bench in ("example", "household"):
            found = [load(f"{bench}_{k}") for k in ("distraction", "missing", "misclassified")
                     if (args.folder / f"{bench}_{k}.json").exists()]
            if found:
                print(f"Sweeps ({bench}): final error (recreated of runs)\n")
                print("\n".join(sweep(found)) + "\n")
        if (args.folder / "critical.json").exists():
            print("Critical states (6.2.3.2)\n")
            print("\n".join(critical(load("critical"))))
    except (OSError, json.JSONDecodeError, KeyError) as err:
        print(f"experiment-tables: {args.folder}: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
