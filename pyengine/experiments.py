"""Induction experiments on a benchmark (thesis 6.2.3): learning curves and policy recreation.

For each seed a benchmark is loaded into a fresh in-memory knowledge base
and every event type gets ``per_type`` synthesised instances that the
hand-crafted policies agree on (:func:`pyengine.benchmark.synthesise`).
The protocol decisions the thesis leaves open:

- per type, the first ``train`` instances (shuffled with the seed) are the
  training stream, the rest the test positives; the test negatives are the
  other types' test instances;
- a learner is a type started from the stream's first instance with no
  policy of its own (:class:`pyengine.training.TypeTrainer`), then trained
  on the rest of the stream, every instance labelled ``match``;
- after the start and after each training instance, the false-positive
  rate (negatives it matches) and the false-negative rate (positives it
  does not) on the test set;
- stress (thesis 6.2.3.1) is put on the training stream only, the test
  sets stay clean: ``missing`` and ``distraction`` make each training
  instance a noisy copy (:func:`pyengine.benchmark.noisy`), and
  ``misclassified`` labels each training instance after the first
  ``no_match`` with that probability;
- ANTE counts the training instances after the first until the learned
  policy decides like the hand-crafted one on every test instance and
  stays so to the end of the stream; a run that never gets there counts as
  not recreated (``None``), and is reported, not averaged.

Examples
--------
>>> run = learning_run(EXAMPLE, seed=1, per_type=12, train=6)
>>> sorted(run["types"]) == ['glass_breaks', 'jack_visits_friday_evening', 'jack_visits_monday_morning']
True
>>> run["types"]["glass_breaks"]["project"]["curve"][0]["fn"]     # no policy yet: every positive missed
1.0
"""
from __future__ import annotations

import logging
import os
import random
import statistics
from dataclasses import asdict, dataclass
from collections.abc import Iterable, Sequence
from typing import Any

from .benchmark import EXAMPLE, hand_crafted, load_benchmark, noisy, sequences, synthesise
from .kb import KnowledgeBase
from .training import MODES, Mode, TypeTrainer

__all__ = ["learning_run", "learning_experiment", "stress_sweep", "Stress", "EXAMPLE",
           "THESIS_TABLE_6_1"]

THESIS_TABLE_6_1: dict[int, dict[str, float]] = {
    1: {"ansc": 7, "aisc": 1061, "ante": 2.03}, 2: {"ansc": 7, "aisc": 545, "ante": 2.83},
    3: {"ansc": 4, "aisc": 421, "ante": 4.02}, 4: {"ansc": 2, "aisc": 412, "ante": 4.665},
    5: {"ansc": 2, "aisc": 412, "ante": 4.35}, 6: {"ansc": 2, "aisc": 113, "ante": 6.5},
    7: {"ansc": 1, "aisc": 106, "ante": 5.27}, 8: {"ansc": 1, "aisc": 85, "ante": 4.375},
    9: {"ansc": 1, "aisc": 105, "ante": 5.5}}
"""Table 6.1 of the thesis: by event-sequence length, the number of sequence
types (ANSC), instances per type (AISC) and training examples to recreate
the hand-crafted policy (ANTE)."""

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Stress:
    """The stress put on a training stream (each a share between 0 and 1)."""

    missing: float = 0.0
    distraction: float = 0.0
    misclassified: float = 0.0

    def __post_init__(self) -> None:
        for name in ("missing", "distraction", "misclassified"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name}={value}: a share between 0 and 1")


def _rates(trainer: TypeTrainer, positives: Sequence[str], negatives: Sequence[str],
           expected: dict[str, str]) -> dict[str, Any]:
    frames = [*positives, *negatives]
    said = dict(zip(frames, trainer.ask_all(frames)))
    fn = sum(said[f] != "match" for f in positives) / len(positives) if positives else 0.0
    fp = sum(said[f] == "match" for f in negatives) / len(negatives) if negatives else 0.0
    return {"fp": round(fp, 4), "fn": round(fn, 4),
            "agrees": all(said[f] == expected[f] for f in said)}


def _ante(curve: Sequence[dict[str, Any]]) -> int | None:
    """Training instances after the first until the policy agrees and stays so."""
    last = None
    for k in range(len(curve) - 1, -1, -1):
        if not curve[k]["agrees"]:
            break
        last = k
    return last


def learning_run(benchmark: str | os.PathLike[str], *, seed: int, per_type: int = 60,
                 train: int = 30, modes: Sequence[Mode] = MODES,
                 stress: Stress = Stress()) -> dict[str, Any]:
    """One seed of the experiment: every type's curve and ANTE, in each mode.

    Parameters
    ----------
    benchmark : path
        A benchmark file (``ontology/benchmark/``).
    seed : int
        Seeds the synthesis and the shuffles.
    per_type, train : int
        Instances synthesised a type, and how many of them are its
        training stream (the rest are test positives).
    modes : sequence of {"project", "thesis"}
        The training modes to run, each on the same instances.
    stress : Stress
        What is put on the training streams.
    """
    if not 1 <= train < per_type:
        raise ValueError(f"train={train}, per_type={per_type}: need 1 <= train < per_type")
    for mode in modes:
        if mode not in MODES:
            raise ValueError(f"mode {mode!r}: one of {', '.join(MODES)}")
    rng = random.Random(seed)
    out: dict[str, Any] = {"seed": seed, "per_type": per_type, "train": train,
                           "stress": asdict(stress), "types": {}}
    with KnowledgeBase() as kb:
        types = load_benchmark(kb, benchmark)
        if len(types) < 2:
            raise ValueError(f"{benchmark}: {len(types)} event types; the experiment "
                             "needs two or more (the negatives are the other types')")
        out["sequences"] = sequences(kb)
        streams: dict[str, list[str]] = {}
        tests: dict[str, list[str]] = {}
        rejected: dict[str, int] = {}
        for k, t in enumerate(types):
            batch = synthesise(kb, t, per_type, others=types, seed=seed * 1000 + k)
            items = list(batch.instances)
            rng.shuffle(items)
            streams[t], tests[t], rejected[t] = items[:train], items[train:], batch.rejected
        labels: dict[str, list[str]] = {}
        for t in types:
            if stress.missing or stress.distraction:
                streams[t] = [noisy(kb, f, missing=stress.missing,
                                    distraction=stress.distraction) for f in streams[t]]
            labels[t] = ["match"] + ["no_match" if rng.random() < stress.misclassified
                                     else "match" for _ in streams[t][1:]]
        for t in types:
            positives = tests[t]
            negatives = [f for u in types if u != t for f in tests[u]]
            expected = {f: hand_crafted(kb, t, f) for f in [*positives, *negatives]}
            row: dict[str, Any] = {"rejected": rejected[t]}
            for mode in modes:
                trainer = TypeTrainer(kb, f"learned_{mode}_{t}", streams[t][0], mode=mode)
                curve = [_rates(trainer, positives, negatives, expected)]
                for frame, label in zip(streams[t][1:], labels[t][1:]):
                    changed = trainer.train(frame, label)  # type: ignore[arg-type]
                    curve.append(_rates(trainer, positives, negatives, expected)
                                 if changed else curve[-1])
                row[mode] = {"curve": curve, "ante": _ante(curve),
                             "final_error": round(curve[-1]["fp"] + curve[-1]["fn"], 4)}
            out["types"][t] = row
            log.info("seed %d: %s done", seed, t)
    return out


def learning_experiment(benchmark: str | os.PathLike[str], *, seeds: Sequence[int],
                        per_type: int = 60, train: int = 30, modes: Sequence[Mode] = MODES,
                        stress: Stress = Stress()) -> dict[str, Any]:
    """:func:`learning_run` over ``seeds``, with the mean and standard
    deviation of each mode's ANTE (over the runs that recreated the policy),
    how many did not, and the final error's mean and deviation."""
    runs = []
    for i, seed in enumerate(seeds, start=1):
        log.info("run %d/%d (seed %d)", i, len(seeds), seed)
        runs.append(learning_run(benchmark, seed=seed, per_type=per_type, train=train,
                                 modes=modes, stress=stress))
    summary: dict[str, Any] = {}
    for mode in modes:
        antes = [r["types"][t][mode]["ante"] for r in runs for t in r["types"]]
        errors = [r["types"][t][mode]["final_error"] for r in runs for t in r["types"]]
        summary[mode] = {**_antes(antes), "runs": len(antes),
                         "final_error_mean": round(statistics.mean(errors), 4),
                         "final_error_sd": round(statistics.pstdev(errors), 4)}
    return {"benchmark": str(benchmark), "seeds": list(seeds), "stress": asdict(stress),
            "summary": summary, "by_esl": _by_esl(runs, modes), "runs": runs}


def _antes(antes: Sequence[int | None]) -> dict[str, Any]:
    """Mean and deviation of the ANTEs of the runs that recreated the
    policy, and how many did not."""
    reached = [a for a in antes if a is not None]
    return {"ante_mean": round(statistics.mean(reached), 3) if reached else None,
            "ante_sd": round(statistics.pstdev(reached), 3) if reached else None,
            "not_recreated": len(antes) - len(reached)}


def _by_esl(runs: Sequence[dict[str, Any]], modes: Sequence[Mode]) -> list[dict[str, Any]]:
    """Table 6.1: by event-sequence length, the sequence types, and the ANTE
    of the type that ends each sequence (its policy carries the chain),
    averaged over sequences and seeds; the thesis's figures beside."""
    seqs: dict[str, list[str]] = runs[0]["sequences"] if runs else {}
    rows = []
    for esl in sorted({len(ts) for ts in seqs.values()}):
        names = sorted(n for n, ts in seqs.items() if len(ts) == esl)
        row: dict[str, Any] = {"esl": esl, "ansc": len(names),
                               "aisc": runs[0]["per_type"],
                               "thesis_table_6_1": THESIS_TABLE_6_1.get(esl)}
        for mode in modes:
            antes = [r["types"][seqs[n][-1]][mode]["ante"] for r in runs for n in names]
            row[mode] = {k: v for k, v in _antes(antes).items() if k != "ante_sd"}
        rows.append(row)
    return rows


def _mean_sd(points: Iterable[dict[str, Any]]) -> dict[str, float]:
    """Mean and (population) standard deviation of fp and fn over curve points."""
    pts = list(points)
    out: dict[str, float] = {}
    for key in ("fp", "fn"):
        values = [p[key] for p in pts]
        out[key] = round(statistics.mean(values), 4)
        out[f"{key}_sd"] = round(statistics.pstdev(values), 4)
    return out


def stress_sweep(benchmark: str | os.PathLike[str], *, kind: str, levels: Sequence[float],
                 seeds: Sequence[int], per_type: int = 60, train: int = 30,
                 modes: Sequence[Mode] = MODES) -> dict[str, Any]:
    """:func:`learning_experiment` at each level of one kind of stress
    (``missing``, ``distraction`` or ``misclassified``): the summary of each
    level, and every level's mean curve (false-positive and false-negative
    rates after each training instance, mean and standard deviation over
    types and seeds)."""
    if kind not in ("missing", "distraction", "misclassified"):
        raise ValueError(f"kind {kind!r}: missing, distraction or misclassified")
    rows = []
    for level in levels:
        log.info("%s %.2f", kind, level)
        result = learning_experiment(benchmark, seeds=seeds, per_type=per_type, train=train,
                                     modes=modes, stress=Stress(**{kind: float(level)}))
        curves: dict[str, list[dict[str, float]]] = {}
        for mode in modes:
            all_curves = [r["types"][t][mode]["curve"] for r in result["runs"] for t in r["types"]]
            curves[mode] = [_mean_sd(c[k] for c in all_curves) for k in range(len(all_curves[0]))]
        rows.append({"level": level, "summary": result["summary"], "mean_curves": curves})
    return {"benchmark": str(benchmark), "kind": kind, "seeds": list(seeds), "levels": rows}
