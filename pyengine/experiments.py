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
  not recreated (``None``), and is reported, not averaged;
- a *learner* is a training mode, alone or with training by vote
  (:data:`LEARNERS`); every learner of a run sees the same streams;
- the baselines (:mod:`pyengine.baselines`) see each frame as its leaves
  and are given every type's training stream (case 1 of every type, then
  case 2, ...; a label misclassified as ``no_match`` is "no type"): they
  learn all types at once, where a learner sees its own type's stream
  only.  A baseline's false positives for a type are the other types'
  test instances it recalls as that type, its false negatives the type's
  own it does not; they are scored after :data:`CHECKPOINTS` training
  instances a type;
- a seed's instances are synthesised once and shared by every stress
  level of a sweep (the noise differs by level, the instances do not).

Examples
--------
>>> run = learning_run(EXAMPLE, seed=1, per_type=12, train=6)
>>> sorted(run["types"]) == ['glass_breaks', 'jack_visits_friday_evening', 'jack_visits_monday_morning']
True
>>> run["types"]["glass_breaks"]["project"]["curve"][0]["fn"]     # no policy yet: every positive missed
1.0
"""
from __future__ import annotations

import concurrent.futures
import contextlib
import logging
import multiprocessing
import os
import random
import statistics
import zlib
from dataclasses import asdict, dataclass
from collections.abc import Iterable, Sequence
from typing import Any

from .benchmark import EXAMPLE, hand_crafted, leaves, load_benchmark, noisy, sequences, synthesise
from .kb import KnowledgeBase
from .training import Mode, TypeTrainer

__all__ = ["learning_run", "learning_experiment", "seed_runs", "stress_sweep", "summarise",
           "Stress", "EXAMPLE", "THESIS_TABLE_6_1", "LEARNERS", "DEFAULT_LEARNERS", "CHECKPOINTS"]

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


LEARNERS: tuple[str, ...] = ("project", "thesis", "project+vote", "thesis+vote")
"""The learners an experiment can train: a training mode, alone or with
training by vote (:class:`pyengine.training.TypeTrainer`, ``vote=True``)."""

DEFAULT_LEARNERS: tuple[str, ...] = ("project", "thesis", "project+vote")

CHECKPOINTS: tuple[int, ...] = (1, 2, 3, 5, 10, 20, 30)
"""Training instances a type after which the baselines are scored."""


def _learner(name: str) -> tuple[Mode, bool]:
    if name not in LEARNERS:
        raise ValueError(f"learner {name!r}: one of {', '.join(LEARNERS)}")
    mode, _, vote = name.partition("+")
    return mode, bool(vote)  # type: ignore[return-value]


def learning_run(benchmark: str | os.PathLike[str], *, seed: int, per_type: int = 60,
                 train: int = 30, learners: Sequence[str] = DEFAULT_LEARNERS,
                 stress: Stress = Stress(), baselines: bool = False) -> dict[str, Any]:
    """One seed of the experiment: every type's curve and ANTE, for each learner.

    Parameters
    ----------
    benchmark : path
        A benchmark file (``ontology/benchmark/``).
    seed : int
        Seeds the synthesis and the shuffles.
    per_type, train : int
        Instances synthesised a type, and how many of them are its
        training stream (the rest are test positives).
    learners : sequence of str
        The learners to train (:data:`LEARNERS`), each on the same instances.
    stress : Stress
        What is put on the training streams.
    baselines : bool
        Score the baselines too (:mod:`pyengine.baselines`), on the same
        training streams and test sets, after :data:`CHECKPOINTS`
        training instances a type.
    """
    return seed_runs(benchmark, seed=seed, per_type=per_type, train=train, learners=learners,
                     stresses=[stress], baselines=baselines)[0]


def seed_runs(benchmark: str | os.PathLike[str], *, seed: int, per_type: int, train: int,
              learners: Sequence[str], stresses: Sequence[Stress],
              baselines: bool = False) -> list[dict[str, Any]]:
    """:func:`learning_run` at each of ``stresses``, on one synthesis: the
    instances of a seed are the same at every stress level."""
    if not 1 <= train < per_type:
        raise ValueError(f"train={train}, per_type={per_type}: need 1 <= train < per_type")
    parsed = [_learner(name) for name in learners]
    rng = random.Random(seed)
    out = []
    with KnowledgeBase() as kb:
        types = load_benchmark(kb, benchmark)
        if len(types) < 2:
            raise ValueError(f"{benchmark}: {len(types)} event types; the experiment "
                             "needs two or more (the negatives are the other types')")
        seqs = sequences(kb)
        clean: dict[str, list[str]] = {}
        tests: dict[str, list[str]] = {}
        rejected: dict[str, int] = {}
        for k, t in enumerate(types):
            batch = synthesise(kb, t, per_type, others=types, seed=seed * 1000 + k)
            items = list(batch.instances)
            rng.shuffle(items)
            clean[t], tests[t], rejected[t] = items[:train], items[train:], batch.rejected
        expected = {t: {f: hand_crafted(kb, t, f) for u in types for f in tests[u]}
                    for t in types}
        test_cases = ({t: [leaves(kb, f) for f in tests[t]] for t in types}
                      if baselines else {})
        for level, stress in enumerate(stresses):
            # the noise of a level depends on the seed and the stress only,
            # not on the levels before it
            level_seed = zlib.crc32(f"{seed}:{stress.missing}:{stress.distraction}:"
                                    f"{stress.misclassified}".encode())
            srng = random.Random(level_seed)
            streams: dict[str, list[str]] = {}
            labels: dict[str, list[str]] = {}
            for k, t in enumerate(types):
                streams[t] = ([noisy(kb, f, missing=stress.missing, distraction=stress.distraction,
                                     seed=level_seed * 1000 + k * 100 + i)
                               for i, f in enumerate(clean[t])]
                              if stress.missing or stress.distraction else list(clean[t]))
                labels[t] = ["match"] + ["no_match" if srng.random() < stress.misclassified
                                         else "match" for _ in streams[t][1:]]
            run: dict[str, Any] = {"seed": seed, "per_type": per_type, "train": train,
                                   "stress": asdict(stress), "sequences": seqs, "types": {}}
            for t in types:
                positives = tests[t]
                negatives = [f for u in types if u != t for f in tests[u]]
                row: dict[str, Any] = {"rejected": rejected[t]}
                for name, (mode, vote) in zip(learners, parsed):
                    trainer = TypeTrainer(kb, f"learned_{level}_{name.replace('+', '_')}_{t}",
                                          streams[t][0], mode=mode, vote=vote)
                    curve = [_rates(trainer, positives, negatives, expected[t])]
                    for frame, label in zip(streams[t][1:], labels[t][1:]):
                        changed = trainer.train(frame, label)  # type: ignore[arg-type]
                        curve.append(_rates(trainer, positives, negatives, expected[t])
                                     if changed else curve[-1])
                    row[name] = {"curve": curve, "ante": _ante(curve),
                                 "final_error": round(curve[-1]["fp"] + curve[-1]["fn"], 4)}
                run["types"][t] = row
                log.info("seed %d, %s: %s done", seed, _stress_text(stress), t)
            if baselines:
                run["baselines"] = _baselines(kb, seed, streams, labels, test_cases, train)
            out.append(run)
    return out


def _stress_text(stress: Stress) -> str:
    parts = [f"{k} {v:g}" for k, v in asdict(stress).items() if v]
    return ", ".join(parts) or "no stress"


def _baselines(kb: KnowledgeBase, seed: int, streams: dict[str, list[str]],
               labels: dict[str, list[str]], test_cases: dict[str, list[Any]],
               train: int) -> dict[str, Any]:
    """Every baseline scored on the run's training streams and test sets."""
    from .baselines import baselines as make_baselines, evaluate

    cases = {t: [leaves(kb, f) for f in fs] for t, fs in streams.items()}
    said = {t: [t if label == "match" else None for label in ls] for t, ls in labels.items()}
    checkpoints = [k for k in CHECKPOINTS if k <= train]
    out = {}
    with contextlib.ExitStack() as stack:         # Soar's agent closed on any error
        for baseline in [stack.enter_context(b) for b in make_baselines(seed)]:
            result = evaluate(baseline, cases, said, test_cases, checkpoints)
            out[result["baseline"]] = result["checkpoints"]
    return out


def learning_experiment(benchmark: str | os.PathLike[str], *, seeds: Sequence[int],
                        per_type: int = 60, train: int = 30,
                        learners: Sequence[str] = DEFAULT_LEARNERS, stress: Stress = Stress(),
                        baselines: bool = False, workers: int = 1) -> dict[str, Any]:
    """:func:`learning_run` over ``seeds`` (in ``workers`` processes), with
    the summaries of :func:`summarise` and table 6.1 by event-sequence length."""
    runs = [rs[0] for rs in _over_seeds(benchmark, seeds, per_type, train, learners,
                                         [stress], baselines, workers)]
    return {"benchmark": str(benchmark), "seeds": list(seeds), "stress": asdict(stress),
            "learners": list(learners), "summary": summarise(runs, learners),
            "by_esl": _by_esl(runs, learners), "runs": runs}


def _over_seeds(benchmark: str | os.PathLike[str], seeds: Sequence[int], per_type: int,
                train: int, learners: Sequence[str], stresses: Sequence[Stress],
                baselines: bool, workers: int) -> list[list[dict[str, Any]]]:
    """:func:`seed_runs` for each seed, in order; in ``workers`` processes
    (each its own Prolog) when more than one."""
    for name in learners:
        _learner(name)
    options = dict(per_type=per_type, train=train, learners=list(learners),
                   stresses=list(stresses), baselines=baselines)
    if workers <= 1 or len(seeds) <= 1:
        results = []
        for i, seed in enumerate(seeds, start=1):
            log.info("seed %d (%d of %d)", seed, i, len(seeds))
            results.append(seed_runs(benchmark, seed=seed, **options))  # type: ignore[arg-type]
        return results
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        level = logging.getLogger().getEffectiveLevel()
        futures = [pool.submit(_seed_runs_job, str(benchmark), seed, options, level)
                   for seed in seeds]
        results = []
        try:
            for i, future in enumerate(futures, start=1):
                results.append(future.result())
                log.info("seed %d done (%d of %d)", seeds[i - 1], i, len(seeds))
        except BaseException:
            pool.shutdown(cancel_futures=True)    # a failed seed: the others are not awaited
            raise
        return results


def _seed_runs_job(benchmark: str, seed: int, options: dict[str, Any],
                   level: int) -> list[dict[str, Any]]:
    """A worker process's job: its log at the parent's level, to stderr."""
    logging.basicConfig(level=level, format="%(message)s")
    return seed_runs(benchmark, seed=seed, **options)


def summarise(runs: Sequence[dict[str, Any]], learners: Sequence[str]) -> dict[str, Any]:
    """Over runs: each learner's ANTE (mean and deviation over the runs that
    recreated the policy, and how many did not) and final error (false
    positives plus false negatives, mean and deviation); each baseline's
    mean error after each checkpoint, and the training instances a type it
    needs to reach (and keep) the first learner's final error
    (``k_to_reach_<learner>``)."""
    summary: dict[str, Any] = {}
    for name in learners:
        antes = [r["types"][t][name]["ante"] for r in runs for t in r["types"]]
        errors = [r["types"][t][name]["final_error"] for r in runs for t in r["types"]]
        summary[name] = {**_antes(antes), "runs": len(antes),
                         "final_error_mean": round(statistics.mean(errors), 4),
                         "final_error_sd": round(statistics.pstdev(errors), 4)}
    if runs and "baselines" in runs[0]:
        target = summary[learners[0]]["final_error_mean"]
        for b in runs[0]["baselines"]:
            by_k: dict[int, list[float]] = {}
            for r in runs:
                for point in r["baselines"][b]:
                    by_k.setdefault(point["k"], []).extend(
                        v["fp"] + v["fn"] for v in point["types"].values())
            curve = {k: round(statistics.mean(v), 4) for k, v in sorted(by_k.items())}
            reach = [k for k in curve if all(curve[j] <= target for j in curve if j >= k)]
            summary[b] = {"mean_error": curve, "final_error_mean": curve[max(curve)],
                          f"k_to_reach_{learners[0]}": reach[0] if reach else None}
    return summary


def _antes(antes: Sequence[int | None]) -> dict[str, Any]:
    """Mean and deviation of the ANTEs of the runs that recreated the
    policy, and how many did not."""
    reached = [a for a in antes if a is not None]
    return {"ante_mean": round(statistics.mean(reached), 3) if reached else None,
            "ante_sd": round(statistics.pstdev(reached), 3) if reached else None,
            "not_recreated": len(antes) - len(reached)}


def _by_esl(runs: Sequence[dict[str, Any]], learners: Sequence[str]) -> list[dict[str, Any]]:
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
        for name in learners:
            antes = [r["types"][seqs[n][-1]][name]["ante"] for r in runs for n in names]
            row[name] = {k: v for k, v in _antes(antes).items() if k != "ante_sd"}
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
                 learners: Sequence[str] = DEFAULT_LEARNERS, baselines: bool = False,
                 workers: int = 1) -> dict[str, Any]:
    """:func:`learning_run` at each level of one kind of stress (``missing``,
    ``distraction`` or ``misclassified``), a seed's instances the same at
    every level: the summary of each level, and every level's mean curve
    (false-positive and false-negative rates after each training instance,
    mean and standard deviation over types and seeds)."""
    if kind not in ("missing", "distraction", "misclassified"):
        raise ValueError(f"kind {kind!r}: missing, distraction or misclassified")
    stresses = [Stress(**{kind: float(level)}) for level in levels]
    by_seed = _over_seeds(benchmark, seeds, per_type, train, learners, stresses,
                          baselines, workers)
    rows = []
    for i, level in enumerate(levels):
        runs = [rs[i] for rs in by_seed]
        curves: dict[str, list[dict[str, float]]] = {}
        for name in learners:
            all_curves = [r["types"][t][name]["curve"] for r in runs for t in r["types"]]
            curves[name] = [_mean_sd(c[k] for c in all_curves) for k in range(len(all_curves[0]))]
        rows.append({"level": level, "summary": summarise(runs, learners),
                     "mean_curves": curves})
    return {"benchmark": str(benchmark), "kind": kind, "seeds": list(seeds),
            "learners": list(learners), "levels": rows}
