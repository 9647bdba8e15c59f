"""``episodic experiment``: induction experiments on a benchmark (thesis 6.2.3).

::

    episodic experiment learn [--benchmark FILE] [--seeds N] [--per-type N] [--train N]
                              [--learner L ...] [--baselines] [--workers N]
                              [--missing P] [--distraction P] [--misclassified P]
                              [--json] [--plot PNG]
    episodic experiment sweep KIND LEVEL,LEVEL,... [the options of learn but stress]
    episodic experiment critical SCENARIO... [--json]
"""
from __future__ import annotations

import argparse
import importlib.util
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .common import Parser, SubParsers, UsageError, existing_file

__all__ = ["register"]


def _benchmark(args: argparse.Namespace) -> Path:
    from ..experiments import EXAMPLE

    if args.train >= args.per_type:
        raise UsageError(f"episodic experiment: --train {args.train} must be less than "
                         f"--per-type {args.per_type} (the rest are the test positives)")
    return existing_file(args.benchmark, "benchmark file") if args.benchmark else EXAMPLE


def _experiment(args: argparse.Namespace, run: Callable[..., dict[str, Any]],
                **options: Any) -> tuple[Path, list[str], dict[str, Any]]:
    """Run ``run`` (learning_experiment or stress_sweep) with the common
    options; a protocol the experiment refuses is a usage error."""
    from ..experiments import DEFAULT_LEARNERS

    benchmark = _benchmark(args)
    learners = args.learner or list(DEFAULT_LEARNERS)
    _check_extras(args)
    if args.plot and not args.plot.parent.is_dir():
        raise UsageError(f"episodic: {args.plot.parent}: no such folder for the plot")
    try:
        result = run(benchmark, seeds=list(range(1, args.seeds + 1)), per_type=args.per_type,
                     train=args.train, learners=learners, baselines=args.baselines,
                     workers=args.workers, **options)
    except ValueError as err:
        raise UsageError(f"episodic experiment: {err}") from None
    if args.json:                       # before the plot: a failed plot loses no result
        print(json.dumps(result), flush=True)
    if args.plot:
        from ..plots import plot
        try:
            plot(result, args.plot)
        except OSError as err:
            raise UsageError(f"episodic: {args.plot}: {err.strerror or err}") from None
    return benchmark, learners, result


def _check_extras(args: argparse.Namespace) -> None:
    """The baselines and the plot need the ``experiments`` extra: say so
    before anything runs."""
    needed = (["soar_sml", "sklearn"] if args.baselines else []) + (["matplotlib"] if args.plot else [])
    for module in needed:
        if importlib.util.find_spec(module) is None:
            raise UsageError(f"episodic experiment: {module} is not installed: "
                             "pip install 'pyengine[experiments]' (make setup does)")


def _cmd_learn(args: argparse.Namespace) -> int:
    from ..experiments import Stress, learning_experiment

    stress = Stress(missing=args.missing, distraction=args.distraction,
                    misclassified=args.misclassified)
    benchmark, learners, result = _experiment(args, learning_experiment, stress=stress)
    if args.json:
        return 0
    print(f"{benchmark}: {len(result['runs'])} seeds, {args.per_type} instances a type, "
          f"{args.train} of them for training")
    print(_HEADER)
    for name, s in result["summary"].items():
        print(_summary_line(name, s))
    print(f"\n{'ESL':>3s} {'ANSC':>5s} " + " ".join(f"{m + ' ANTE':>18s}" for m in learners)
          + f" {'table 6.1 ANTE':>15s}")
    for row in result["by_esl"]:
        cells = " ".join(f"{_ante(row[m]):>18s}" for m in learners)
        paper = row["thesis_table_6_1"]["ante"] if row["thesis_table_6_1"] else "-"
        print(f"{row['esl']:>3d} {row['ansc']:>5d} {cells} {paper:>15}")
    return 0


def _cmd_sweep(args: argparse.Namespace) -> int:
    from ..experiments import stress_sweep

    benchmark, _, result = _experiment(args, stress_sweep, kind=args.kind, levels=args.levels)
    if args.json:
        return 0
    print(f"{benchmark}: {args.kind}, {args.seeds} seeds")
    print(f"{'level':>6s} {_HEADER}")
    for row in result["levels"]:
        for name, s in row["summary"].items():
            print(f"{row['level']:6.2f} {_summary_line(name, s)}")
    return 0


def _cmd_critical(args: argparse.Namespace) -> int:
    from ..sequences import sequence_lengths

    results = [sequence_lengths(existing_file(p, "scenario file")) for p in args.scenarios]
    if args.json:
        print(json.dumps(results))
        return 0
    print(f"{'scenario':28s} {'':13s} {'events':>7s} {'sequences':>10s} {'mean ESL':>9s} "
          f"{'longest':>8s}")
    for r in results:
        for key, title in (("critical", "critical"), ("every_action", "every action")):
            c = r[key]
            print(f"{Path(r['scenario']).name:28s} {title:13s} {c['events']:7d} "
                  f"{c['sequences']:10d} {c['mean_esl'] or 0:9.2f} {c['longest']:8d}")
    return 0


def _ante_text(mean: float | None) -> str:
    return "n/a" if mean is None else f"{mean:.2f}"


def _ante(cell: dict[str, Any]) -> str:
    ante = _ante_text(cell["ante_mean"])
    return f"{ante} ({cell['not_recreated']} not)" if cell["not_recreated"] else ante


_HEADER = f"{'learner':14s} {'ANTE':>6s} {'not recreated':>14s} {'final error':>12s}"


def _summary_line(name: str, s: dict[str, Any]) -> str:
    if "ante_mean" not in s:                # a baseline: its error only
        return f"{name:14s} {'-':>6s} {'-':>14s} {s['final_error_mean']:12.4f}"
    return (f"{name:14s} {_ante_text(s['ante_mean']):>6s} {s['not_recreated']:>7d} of "
            f"{s['runs']:<4d} {s['final_error_mean']:12.4f}")


def _share(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: not a number") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{text}: a share between 0 and 1")
    return value


def _shares(text: str) -> list[float]:
    return [_share(t) for t in text.split(",") if t.strip()]


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text}: at least 1")
    return value


def register(sub: SubParsers) -> None:
    """Add the ``experiment`` command group to the ``episodic`` parser."""
    exp = sub.add_parser("experiment", help="induction experiments on a benchmark (6.2.3)")
    esub = exp.add_subparsers(dest="experiment_command", required=True, parser_class=Parser)
    learn = esub.add_parser("learn", help="learning curves and ANTE of every type, for each learner")
    _add_run_options(learn)
    learn.add_argument("--missing", type=_share, default=0.0, metavar="P",
                       help="training leaves and items the policies test wrong or missing")
    learn.add_argument("--distraction", type=_share, default=0.0, metavar="P",
                       help="irrelevant objects added, a share of the generic's leaves")
    learn.add_argument("--misclassified", type=_share, default=0.0, metavar="P",
                       help="training labels given as no_match")
    learn.set_defaults(func=_cmd_learn)

    sweep = esub.add_parser("sweep", help="the summary at each level of one kind of stress")
    sweep.add_argument("kind", choices=["missing", "distraction", "misclassified"])
    sweep.add_argument("levels", type=_shares, help="comma-separated shares, e.g. 0,0.3,0.6,0.9")
    _add_run_options(sweep)
    sweep.set_defaults(func=_cmd_sweep)

    critical = esub.add_parser("critical", help="event-sequence lengths with critical states "
                                                "and with every action critical (6.2.3.2)")
    critical.add_argument("scenarios", nargs="+", type=Path, metavar="SCENARIO")
    critical.add_argument("--json", action="store_true", help="print one JSON list")
    critical.set_defaults(func=_cmd_critical)


def _add_run_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--benchmark", type=Path, metavar="FILE",
                   help="a benchmark file (default: the example, ontology/benchmark/example.pl)")
    p.add_argument("--seeds", type=_positive, default=10, metavar="N",
                   help="seeds 1..N (default 10)")
    p.add_argument("--per-type", type=_positive, default=60, metavar="N",
                   help="instances synthesised a type (default 60)")
    p.add_argument("--train", type=_positive, default=30, metavar="N",
                   help="of them, the training stream (default 30)")
    p.add_argument("--learner", action="append", metavar="L",
                   help="a learner: project, thesis, project+vote or thesis+vote "
                        "(repeatable; default project, thesis, project+vote)")
    p.add_argument("--baselines", action="store_true",
                   help="score Soar's episodic memory, nearest neighbours and a decision "
                        "tree on the same splits")
    p.add_argument("--workers", type=_positive, default=1, metavar="N",
                   help="seeds run in N processes (default 1)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", type=Path, metavar="PNG", help="write the plot to PNG")
