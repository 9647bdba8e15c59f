"""Benchmark files, the synthesiser and the induction experiments from Python."""
from __future__ import annotations

import doctest
import subprocess
import sys
from pathlib import Path

import pytest

import pyengine.benchmark
import pyengine.experiments
import pyengine.sequences
from pyengine.benchmark import EXAMPLE, hand_crafted, load_benchmark, synthesise
from pyengine.errors import EngineError
from pyengine.experiments import learning_experiment, learning_run
from pyengine.kb import KnowledgeBase


def test_synthesised_instances_agree_with_the_hand_crafted_policies(kb: KnowledgeBase) -> None:
    types = load_benchmark(kb, EXAMPLE)
    for t in types:
        batch = synthesise(kb, t, 10, others=types, seed=4)
        assert len(batch.instances) == 10 and batch.rejected >= 0
        for i in batch.instances:
            assert [hand_crafted(kb, u, i) for u in types] == \
                ["match" if u == t else "no_match" for u in types]


@pytest.mark.parametrize("name", ["care_home", "hotel", "workshop"])
def test_the_unseen_benchmarks_load_and_synthesise(kb: KnowledgeBase, name: str) -> None:
    """The benchmarks written without the learners' code (the README's
    figures on unseen data): every type synthesises instances that only
    its own hand-crafted policy matches, and every sequence names types."""
    types = load_benchmark(kb, EXAMPLE.parent / f"{name}.pl")
    assert len(types) >= 12
    seqs = pyengine.benchmark.sequences(kb)
    assert {t for ts in seqs.values() for t in ts} == set(types)
    for t in types:
        batch = synthesise(kb, t, 5, others=types, seed=2)
        assert len(batch.instances) == 5
        for i in batch.instances:
            assert [hand_crafted(kb, u, i) for u in types] == \
                ["match" if u == t else "no_match" for u in types]


def test_a_bad_benchmark_names_its_line(kb: KnowledgeBase, tmp_path) -> None:
    bad = tmp_path / "bad.pl"
    bad.write_text("frame(a, object, []).\nlegal(a, class, sometimes).\n")
    with pytest.raises(EngineError, match=r"bad\.pl:2"):
        load_benchmark(kb, bad)
    assert not kb.exists("a")


def test_a_run_is_reproducible() -> None:
    a = learning_run(EXAMPLE, seed=3, per_type=12, train=6)
    b = learning_run(EXAMPLE, seed=3, per_type=12, train=6)
    assert a == b


def test_curves_start_with_every_positive_missed_and_the_project_recreates() -> None:
    result = learning_experiment(EXAMPLE, seeds=[1, 2], per_type=40, train=30)
    for run in result["runs"]:
        for row in run["types"].values():
            for mode in ("project", "thesis"):
                assert row[mode]["curve"][0] == {"fp": 0.0, "fn": 1.0, "agrees": False}
                assert len(row[mode]["curve"]) == 30
    project = result["summary"]["project"]
    assert project["runs"] == 6 and project["not_recreated"] == 0
    assert project["final_error_mean"] == 0.0
    assert 1 <= project["ante_mean"] <= 29
    assert result["summary"]["thesis"]["runs"] == 6
    # table 6.1: the example's three sequences are one event long
    [row] = result["by_esl"]
    assert row["esl"] == 1 and row["ansc"] == 3 and row["aisc"] == 40
    assert row["thesis_table_6_1"]["ante"] == 2.03
    assert row["project"]["not_recreated"] == 0


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="train"):
        learning_run(EXAMPLE, seed=1, per_type=5, train=5)
    with pytest.raises(ValueError, match="greedy"):
        learning_run(EXAMPLE, seed=1, learners=["greedy"])


@pytest.mark.parametrize("module", [pyengine.benchmark, pyengine.experiments,
                                    pyengine.sequences])
def test_the_module_examples_run(module: object) -> None:
    result = doctest.testmod(module)  # type: ignore[arg-type]
    assert result.attempted > 0 and result.failed == 0


def test_the_command_prints_json() -> None:
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "learn",
                           "--seeds", "2", "--per-type", "10", "--train", "4", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    import json
    out = json.loads(proc.stdout)
    assert set(out["summary"]) == {"project", "thesis", "project+vote"}
    assert out["seeds"] == [1, 2]


def test_the_command_refuses_a_missing_file() -> None:
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "learn",
                           "--benchmark", "/nonexistent.pl"], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["episodic: /nonexistent.pl: no such benchmark file"]


def test_stress_is_put_on_the_training_stream_only() -> None:
    clean = learning_run(EXAMPLE, seed=2, per_type=20, train=10)
    noisy = learning_run(EXAMPLE, seed=2, per_type=20, train=10,
                         stress=pyengine.experiments.Stress(missing=0.4, misclassified=0.3))
    assert noisy["stress"] == {"missing": 0.4, "distraction": 0.0, "misclassified": 0.3}
    # the same test sets: a learner that has seen only the first (clean or
    # noisy) instance rejects every positive in both
    for t in clean["types"]:
        assert clean["types"][t]["project"]["curve"][0]["fn"] == 1.0
        assert noisy["types"][t]["project"]["curve"][0]["fn"] == 1.0
    assert clean != noisy


def test_a_sweep_reports_every_level() -> None:
    result = pyengine.experiments.stress_sweep(EXAMPLE, kind="distraction", levels=[0.0, 0.9],
                                               seeds=[1], per_type=12, train=6)
    assert [row["level"] for row in result["levels"]] == [0.0, 0.9]
    for row in result["levels"]:
        assert set(row["summary"]) == {"project", "thesis", "project+vote"}
        assert len(row["mean_curves"]["project"]) == 6
    with pytest.raises(ValueError, match="noise"):
        pyengine.experiments.stress_sweep(EXAMPLE, kind="noise", levels=[0.1], seeds=[1])
    with pytest.raises(ValueError, match="missing"):
        pyengine.experiments.Stress(missing=1.5)


def test_the_command_refuses_a_split_with_no_test_set() -> None:
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "learn",
                           "--per-type", "5", "--train", "5"], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "--train 5 must be less than --per-type 5" in lines[0]



def test_the_command_refuses_a_benchmark_of_one_type(tmp_path) -> None:
    one = tmp_path / "one.pl"
    one.write_text("frame(t, event, []).\npolicy(t, if([], no_match, [])).\nevent_type(t).\n")
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "learn",
                           "--benchmark", str(one)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "needs two or more" in lines[0], proc.stderr


HOUSEHOLD = EXAMPLE.parent / "household.pl"


def test_the_household_benchmark_has_the_shape_of_table_6_1(kb: KnowledgeBase) -> None:
    before = sum(1 for k in kb.frames().values() if k == "generic")
    types = load_benchmark(kb, HOUSEHOLD)
    added = sum(1 for k in kb.frames().values() if k == "generic") - before
    assert len(types) == 40
    seqs = pyengine.benchmark.sequences(kb)
    by_length: dict[int, int] = {}
    for ts in seqs.values():
        by_length[len(ts)] = by_length.get(len(ts), 0) + 1
    assert by_length == {1: 7, 2: 7, 3: 4, 4: 2, 5: 2, 6: 2, 7: 1, 8: 1, 9: 1}
    assert {t for ts in seqs.values() for t in ts} == set(types)
    assert 300 <= added <= 360
    # every type can be synthesised, and its instances are no other type's
    for t in types:
        batch = synthesise(kb, t, 1, others=types, seed=1)
        assert len(batch.instances) == 1


def test_smoke_sweep_with_baselines_in_two_processes_and_a_plot(tmp_path) -> None:
    """The full run's commands, small: every learner and baseline is
    reported at every level, on splits of the asked size, and the plot is a PNG."""
    png = tmp_path / "sweep.png"
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "sweep",
                           "misclassified", "0,0.05", "--seeds", "2", "--per-type", "12",
                           "--train", "6", "--baselines", "--workers", "2",
                           "--plot", str(png), "--json"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    import json
    out = json.loads(proc.stdout)
    assert [row["level"] for row in out["levels"]] == [0.0, 0.05]
    for row in out["levels"]:
        assert set(row["summary"]) == {"project", "thesis", "project+vote", "knn_jaccard",
                                       "knn_gain_ratio", "decision_tree", "soar_epmem"}
        assert row["summary"]["project"]["runs"] == 6          # 3 types, 2 seeds
        assert sorted(row["summary"]["soar_epmem"]["mean_error"]) == ["1", "2", "3", "5"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_bad_learner_is_one_line() -> None:
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "learn",
                           "--learner", "greedy"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "greedy" in lines[0], proc.stderr


SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"


def test_critical_states_shorten_the_sequences() -> None:
    """6.2.3.2 on falling_glass: with its critical states every event is
    labelled (a glass breaks, it is swept up: one sequence of two); with
    every action critical there are more events and longer sequences."""
    from pyengine.gen import parse_clauses
    from pyengine.sequences import sequence_lengths

    path = SCENARIOS / "falling_glass.pl"
    clauses = parse_clauses(path.read_text())
    labels = [c.term for c in clauses if getattr(c.term, "name", None) == "label"]
    result = sequence_lengths(path)
    critical, every = result["critical"], result["every_action"]
    assert critical["events"] == len(labels)
    assert critical["by_length"] == {"2": len(labels) // 2}
    assert every["events"] > critical["events"]
    assert every["mean_esl"] > critical["mean_esl"] and every["longest"] > 2


def test_the_critical_command_names_a_missing_file() -> None:
    proc = subprocess.run([sys.executable, "-m", "pyengine", "experiment", "critical",
                           "/nonexistent.pl"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["episodic: /nonexistent.pl: no such scenario file"]


def test_k_to_reach_is_the_first_checkpoint_from_which_a_baseline_stays_there() -> None:
    def run(errors: dict[int, float]) -> dict:
        return {"types": {"a": {"project": {"ante": 1, "final_error": 0.1}}},
                "baselines": {"knn": [{"k": k, "types": {"a": {"fp": e, "fn": 0.0}}}
                                      for k, e in errors.items()],
                              "tree": [{"k": k, "types": {"a": {"fp": 0.0, "fn": 0.3}}}
                                       for k in errors]}}
    # at 0.1 after 2 instances, above it after 3: it reaches it for good after 5
    summary = pyengine.experiments.summarise([run({1: 0.5, 2: 0.05, 3: 0.2, 5: 0.1})],
                                             ["project"])
    assert summary["knn"]["k_to_reach_project"] == 5
    assert summary["knn"]["mean_error"] == {1: 0.5, 2: 0.05, 3: 0.2, 5: 0.1}
    assert summary["tree"]["k_to_reach_project"] is None


def test_seeds_in_worker_processes_give_the_serial_result() -> None:
    options = {"seeds": [1, 2], "per_type": 12, "train": 6,
               "learners": ["project", "thesis+vote"]}
    serial = learning_experiment(EXAMPLE, workers=1, **options)
    parallel = learning_experiment(EXAMPLE, workers=2, **options)
    assert parallel == serial
    assert serial["summary"]["thesis+vote"]["runs"] == 6
