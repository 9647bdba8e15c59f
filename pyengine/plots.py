"""PNG plots of the induction experiments (:mod:`pyengine.experiments`).

:func:`plot` draws the result of :func:`~pyengine.experiments.learning_experiment`
(the learning curves, false positives and false negatives after each
training instance, mean and standard deviation over types and seeds, the
baselines' error at their checkpoints; and the ANTE by event-sequence
length beside table 6.1) or of :func:`~pyengine.experiments.stress_sweep`
(the final error of every learner and baseline at each stress level, and
each learner's curves at each level).  matplotlib is drawn without a
display (the Agg backend).
"""
from __future__ import annotations

import os
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["plot"]


def plot(result: dict[str, Any], path: str | os.PathLike[str]) -> Path:
    """Write the plot of an experiment's ``result`` to the PNG file ``path``.

    Raises
    ------
    ValueError
        When ``result`` is neither a learning experiment nor a sweep.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(path)
    if "levels" in result:
        fig = _sweep(plt, result)
    elif "by_esl" in result:
        fig = _learning(plt, result)
    else:
        raise ValueError("not the result of a learning experiment or a stress sweep")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _curve(runs: Sequence[dict[str, Any]], learner: str, key: str) -> tuple[list[float], list[float]]:
    """Mean and deviation of ``key`` (fp or fn) after each training instance."""
    curves = [r["types"][t][learner]["curve"] for r in runs for t in r["types"]]
    means, sds = [], []
    for k in range(len(curves[0])):
        values = [c[k][key] for c in curves]
        means.append(statistics.mean(values))
        sds.append(statistics.pstdev(values))
    return means, sds


def _learning(plt: Any, result: dict[str, Any]) -> Any:
    runs, learners = result["runs"], result["learners"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 4.8))
    for i, name in enumerate(learners):
        colour = f"C{i}"
        for key, style in (("fp", "--"), ("fn", "-")):
            mean, sd = _curve(runs, name, key)
            xs = range(1, len(mean) + 1)
            ax.plot(xs, mean, style, color=colour, label=f"{name} {key}")
            ax.fill_between(xs, [max(0.0, m - s) for m, s in zip(mean, sd)],
                            [m + s for m, s in zip(mean, sd)], color=colour, alpha=0.12)
    for j, (name, s) in enumerate(_baselines(result["summary"])):
        ks = [int(k) for k in s["mean_error"]]
        ax.plot(ks, list(s["mean_error"].values()), ":o", color=f"C{len(learners) + j}",
                markersize=3, label=f"{name} fp+fn")
    ax.set_xlabel("training instances")
    ax.set_ylabel("rate on the test set")
    ax.set_title(f"learning curves ({len(runs)} seeds)")
    ax.legend(fontsize=7, ncol=2)
    rows = result["by_esl"]
    width = 0.8 / (len(learners) + 1)
    xs = [row["esl"] for row in rows]
    for i, name in enumerate(learners):
        ys = [row[name]["ante_mean"] or 0.0 for row in rows]
        bx.bar([x + i * width for x in xs], ys, width, label=name, color=f"C{i}")
    paper = [(row["thesis_table_6_1"] or {}).get("ante", 0.0) for row in rows]
    bx.bar([x + len(learners) * width for x in xs], paper, width, label="thesis table 6.1",
           color="grey")
    bx.set_xlabel("event-sequence length")
    bx.set_ylabel("ANTE")
    bx.set_title("training examples to recreate the policy")
    bx.legend(fontsize=7)
    return fig


def _baselines(summary: dict[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    return [(name, s) for name, s in summary.items() if "mean_error" in s]


def _sweep(plt: Any, result: dict[str, Any]) -> Any:
    levels, learners = result["levels"], result["learners"]
    fig, axes = plt.subplots(1, 1 + len(learners), figsize=(4.3 * (1 + len(learners)), 4.3))
    ax = axes[0]
    xs = [row["level"] for row in levels]
    names = list(levels[0]["summary"])
    for i, name in enumerate(names):
        ys = [row["summary"][name]["final_error_mean"] for row in levels]
        style = "-o" if name in learners else ":s"
        ax.plot(xs, ys, style, color=f"C{i}", markersize=3, label=name)
    ax.axhline(0.02, color="black", linewidth=0.6, linestyle="--")
    ax.set_xlabel(f"{result['kind']} (share)")
    ax.set_ylabel("final error (fp + fn)")
    ax.set_title(f"{result['kind']}: error after training")
    ax.legend(fontsize=7)
    for bx, name in zip(axes[1:], learners):
        for j, row in enumerate(levels):
            curve = row["mean_curves"][name]
            error = [p["fp"] + p["fn"] for p in curve]
            bx.plot(range(1, len(error) + 1), error, color=f"C{j}", label=f"{row['level']:g}")
        bx.set_xlabel("training instances")
        bx.set_ylabel("fp + fn (mean)")
        bx.set_title(f"{name}, by {result['kind']}")
        bx.legend(fontsize=7, title=result["kind"], title_fontsize=7)
    return fig
