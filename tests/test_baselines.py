"""The baselines of the induction experiments: kNN, decision tree, Soar's episodic memory, evaluate()."""
from __future__ import annotations

import sys
from collections.abc import Iterator, Sequence

import pytest

from pyengine.baselines import (Baseline, Case, DecisionTree, NearestNeighbour, SoarEpmem,
                                baselines, evaluate, gain_ratios, slot)
from pyengine.benchmark import EXAMPLE, leaves, load_benchmark, synthesise
from pyengine.kb import KnowledgeBase
from pyengine.soar import SoarMemory




Data = dict[str, list[Case]]


def case(*leaves: str) -> Case:
    return frozenset(leaves)


@pytest.fixture(scope="module")
def example() -> Data:
    """20 synthesised instances a type of the example benchmark, as cases."""
    with KnowledgeBase() as kb:
        types = load_benchmark(kb, EXAMPLE)
        return {t: [leaves(kb, f) for f in synthesise(kb, t, 20, others=types, seed=1).instances]
                for t in types}


@pytest.fixture
def each(request: pytest.FixtureRequest) -> Iterator[Baseline]:
    b = {"knn_jaccard": lambda: NearestNeighbour(weighted=False),
         "knn_gain_ratio": lambda: NearestNeighbour(weighted=True),
         "decision_tree": lambda: DecisionTree(seed=1),
         "soar_epmem": SoarEpmem}[request.param]()
    with b:
        yield b


def split(data: Data, n: int = 10) -> tuple[Data, dict[str, list[str | None]], Data]:
    train = {t: cases[:n] for t, cases in data.items()}
    return train, {t: [t] * n for t in data}, {t: cases[n:] for t, cases in data.items()}


# ---------------------------------------------------------------------------
# every baseline
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("each", ["knn_jaccard", "knn_gain_ratio", "decision_tree", "soar_epmem"],
                         indirect=True)
def test_baseline_learns_the_example_benchmark(each: Baseline, example: Data) -> None:
    # chance (or always one type, or always none) is a mean fp + fn of 1 with
    # three types; a third of it is one type in three wholly confused
    train, labels, tests = split(example)
    run = evaluate(each, train, labels, tests, [10])
    assert run["baseline"] == each.name
    assert run["checkpoints"][0]["mean_error"] < 1 / 3
    said = each.predict([c for cases in tests.values() for c in cases])
    assert set(said) >= set(example)                      # not always None, nor one type


def test_baselines_are_the_four_defaults() -> None:
    bs = baselines(seed=3)
    try:
        assert [b.name for b in bs] == ["knn_jaccard", "knn_gain_ratio", "decision_tree",
                                        "soar_epmem"]
        assert isinstance(bs[2], DecisionTree) and bs[2].seed == 3
    finally:
        for b in bs:
            b.close()


@pytest.mark.parametrize("each", ["knn_jaccard", "knn_gain_ratio", "decision_tree", "soar_epmem"],
                         indirect=True)
def test_baseline_not_fitted_says_none(each: Baseline) -> None:
    assert each.predict([case("a=1")]) == [None]
    each.fit([], [])
    assert each.predict([case("a=1")]) == [None]


def test_fit_needs_a_label_a_case() -> None:
    with pytest.raises(ValueError, match="one label a case"):
        NearestNeighbour().fit([case("a=1")], [])


# ---------------------------------------------------------------------------
# nearest neighbour
# ---------------------------------------------------------------------------

def test_slot_is_the_text_before_the_last_equals() -> None:
    assert slot("action/effects/at(1)/name=jack") == "action/effects/at(1)/name"
    assert slot("a=b=c") == "a=b"
    assert slot("flag") == "flag"


def test_gain_ratio_by_hand() -> None:
    cases = [case("k=a", "n=1", "c=0"), case("k=a", "n=2", "c=0"),
             case("k=b", "n=1", "c=0"), case("k=b", "n=2", "c=0", "only=1")]
    w = gain_ratios(cases, ["A", "A", "B", "B"])
    assert w["k"] == pytest.approx(1.0)       # tells A from B wholly: gain 1 bit, split 1 bit
    assert w["n"] == pytest.approx(0.0)       # the same values in A and B
    assert w["c"] == 0.0                      # one value everywhere: no split
    # 'only' present once: gain 1 - 3/4 H(1/3) = 0.3113, split H(1/4) = 0.8113
    assert w["only"] == pytest.approx(0.3113 / 0.8113, abs=1e-3)


def test_similarities_by_hand_jaccard_and_weighted() -> None:
    cases = [case("k=a", "n=1"), case("k=b", "n=1"), case("k=a", "n=2"), case("k=b", "n=2")]
    labels = ["A", "B", "A", "B"]
    q = [case("k=a", "n=1", "new=1")]                   # 'new' unseen: in the union for Jaccard
    plain = NearestNeighbour(weighted=False, threshold=0.0)
    plain.fit(cases, labels)
    assert plain.similarities(q)[0].tolist() == pytest.approx([2 / 3, 1 / 4, 1 / 4, 0.0])
    weighted = NearestNeighbour(weighted=True, threshold=0.0)
    weighted.fit(cases, labels)                          # k weighs 1, n 0, 'new' (unseen slot) 0
    assert weighted.similarities(q)[0].tolist() == pytest.approx([1.0, 0.0, 1.0, 0.0])


def test_weighted_neighbour_looks_past_an_uninformative_slot() -> None:
    # 'k' tells A from B; 'n' hardly does (the same values in both, but for
    # one B case); the query shares two n leaves with that B case and only
    # k with the A ones
    cases = [case("k=a", "n=1"), case("k=a", "n=2"), case("k=b", "n=1"), case("k=b", "n=2"),
             case("k=b", "n=3", "n=4", "n=5")]
    labels = ["A", "A", "B", "B", "B"]
    q = [case("k=a", "n=3", "n=4", "n=6")]
    plain, weighted = NearestNeighbour(False, 0.0), NearestNeighbour(True, 0.0)
    plain.fit(cases, labels)
    weighted.fit(cases, labels)
    assert plain.predict(q) == ["B"]                     # Jaccard: 2/6 against 1/5
    assert weighted.predict(q) == ["A"]
    assert weighted.weights_["k"] == pytest.approx(1.0)
    assert weighted.weights_["n"] < 0.2


@pytest.mark.parametrize("weighted", [False, True])
def test_nearest_neighbour_says_none_for_an_unrelated_case(weighted: bool, example: Data) -> None:
    train, labels, _ = split(example)
    knn = NearestNeighbour(weighted=weighted)           # threshold by leave-one-out
    knn.fit([c for cs in train.values() for c in cs], [y for ys in labels.values() for y in ys])
    assert knn.predict([case("colour=red", "shape=round")]) == [None]


def test_nearest_neighbour_says_none_below_its_threshold() -> None:
    cases, labels = [case("a=1", "b=1", "c=1", "d=1")], ["A"]
    near, far = case("a=1", "b=1", "c=1"), case("a=1", "x=1", "y=1")       # 3/4 and 1/6
    knn = NearestNeighbour(weighted=False, threshold=0.5)
    knn.fit(cases, labels)
    assert knn.predict([near, far]) == ["A", None]


def test_nearest_neighbour_best_case_without_type_says_none() -> None:
    knn = NearestNeighbour(weighted=False, threshold=0.0)
    knn.fit([case("a=1", "b=1"), case("a=2", "b=2")], ["A", None])
    assert knn.predict([case("a=1"), case("a=2")]) == ["A", None]


def test_leave_one_out_threshold_rejects_where_retrieval_is_more_often_wrong() -> None:
    # two tight pairs (similarity 1 within each) and two loose cases whose
    # nearest neighbour (similarity 1/3) has the other type: answering at 1/3
    # costs 2 each (a wrong type), "none" 1, so the threshold goes above 1/3
    cases = [case("p=1", "q=1"), case("p=1", "q=1"), case("r=1", "s=1"), case("r=1", "s=1"),
             case("p=1", "x=1"), case("r=1", "y=1")]
    labels = ["A", "A", "B", "B", "B", "A"]
    knn = NearestNeighbour(weighted=False)
    knn.fit(cases, labels)
    assert knn.threshold_ == pytest.approx(1.0)
    single = NearestNeighbour(weighted=False)
    single.fit(cases[::2][:2], ["A", "B"])               # one case a type: nothing to learn from
    assert single.threshold_ == 0.0


def test_threshold_must_be_a_similarity() -> None:
    with pytest.raises(ValueError, match="between 0 and 1"):
        NearestNeighbour(threshold=1.5)


# ---------------------------------------------------------------------------
# decision tree
# ---------------------------------------------------------------------------

def test_decision_tree_maps_none_labels_back() -> None:
    cases = [case("k=a", "x=1"), case("k=a", "x=2"), case("k=none", "x=1"), case("k=b", "x=2")]
    tree = DecisionTree(seed=1)
    tree.fit(cases, ["A", "A", None, "B"])
    assert tree.predict(cases) == ["A", "A", None, "B"]
    assert tree.predict([case("k=none", "unseen=1")]) == [None]          # unseen leaf ignored


def test_decision_tree_is_reproducible(example: Data) -> None:
    train, labels, tests = split(example, 2)
    cases = [c for cs in train.values() for c in cs]
    ys = [y for y_s in labels.values() for y in y_s]
    queries = [c for cs in tests.values() for c in cs]
    said = []
    for _ in range(2):
        tree = DecisionTree(seed=7)
        tree.fit(cases, ys)
        said.append(tree.predict(queries))
    assert said[0] == said[1]


# ---------------------------------------------------------------------------
# Soar
# ---------------------------------------------------------------------------

def test_soar_fit_stores_only_the_new_cases() -> None:
    cases = [case(f"k={i}", f"n={i}") for i in range(6)]
    labels: list[str | None] = ["A", "B", "A", None, "B", "A"]
    with SoarEpmem() as soar:
        soar.fit(cases[:3], labels[:3])
        assert soar.episodes() == 3
        soar.fit(cases[:5], labels[:5])                  # extends: two more episodes
        assert soar.episodes() == 5
        assert soar.predict([case("k=1"), case("n=3"), case("k=9")]) == ["B", None, None]
        soar.fit(cases[1:3], labels[1:3])                # not an extension: starts again
        assert soar.episodes() == 2
        assert soar.predict([case("k=0")]) == [None]     # forgotten
    assert soar.episodes() == 0                          # closed


def test_soar_memories_share_a_kernel_and_close_in_any_order() -> None:
    def describe(root, item: Case) -> None:
        for leaf in sorted(item):
            root.CreateStringWME("leaf", leaf)

    first, second = SoarMemory(describe), SoarMemory(describe)
    try:
        first.store(case("a=1"), "A")
        second.store(case("a=1"), "B")
        assert first.query(case("a=1"))[0] == "A"
        assert second.query(case("a=1"))[0] == "B"
        assert (first.episodes(), second.episodes()) == (1, 1)
    finally:
        first.close()
        second.close()
    with SoarMemory(describe) as third:                  # a fresh kernel after the last closed
        assert third.episodes() == 0


def test_soar_missing_names_the_experiments_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "soar_sml", None)
    with pytest.raises(ImportError, match="experiments"):
        SoarEpmem()


# ---------------------------------------------------------------------------
# evaluate
# ---------------------------------------------------------------------------

class Lookup(Baseline):
    """Says what a table says, and records what it was fitted on."""

    name = "lookup"

    def __init__(self, table: dict[Case, str | None]) -> None:
        self.table = table
        self.fits: list[tuple[list[Case], list[str | None]]] = []

    def fit(self, cases: Sequence[Case], labels: Sequence[str | None]) -> None:
        self.fits.append((list(cases), list(labels)))

    def predict(self, cases: Sequence[Case]) -> list[str | None]:
        return [self.table[c] for c in cases]


def test_evaluate_rates_by_hand() -> None:
    a1, a2, b1, b2, c1 = (case(f"x={i}") for i in range(5))
    tests = {"A": [a1, a2], "B": [b1, b2], "C": [c1]}
    table: dict[Case, str | None] = {a1: "A", a2: "B", b1: "B", b2: None, c1: "A"}
    t = {"A": [case("ta=1"), case("ta=2")], "B": [case("tb=1")], "C": [case("tc=1")]}
    labels: dict[str, list[str | None]] = {"A": ["A", None], "B": ["B"], "C": ["C"]}
    lookup = Lookup(table)
    run = evaluate(lookup, t, labels, tests, [1, 2])
    rates = run["checkpoints"][0]["types"]
    # A: c1 of the three others said A (fp 1/3); a2 not A (fn 1/2)
    assert rates["A"] == {"fp": 0.3333, "fn": 0.5}
    # B: a2 of the three others (fp 1/3); b2 said None (fn 1/2)
    assert rates["B"] == {"fp": 0.3333, "fn": 0.5}
    # C: never said (fp 0), c1 missed (fn 1)
    assert rates["C"] == {"fp": 0.0, "fn": 1.0}
    assert run["checkpoints"][0]["mean_error"] == round((5 / 6 + 5 / 6 + 1) / 3, 4)
    assert [c["k"] for c in run["checkpoints"]] == [1, 2]
    # case 1 of every type, then case 2 (of the types that have one): the
    # larger set extends the smaller, labels alongside
    assert lookup.fits[0] == ([t["A"][0], t["B"][0], t["C"][0]], ["A", "B", "C"])
    assert lookup.fits[1] == ([t["A"][0], t["B"][0], t["C"][0], t["A"][1]],
                              ["A", "B", "C", None])


def test_evaluate_checks_its_arguments() -> None:
    lookup = Lookup({})
    with pytest.raises(ValueError, match="labels"):
        evaluate(lookup, {"A": [case("a=1")]}, {"A": []}, {}, [1])
    with pytest.raises(ValueError, match="at least 1"):
        evaluate(lookup, {"A": [case("a=1")]}, {"A": ["A"]}, {}, [0])


def test_baselines_do_not_depend_on_the_hash_seed() -> None:
    # a case is a set of leaves, whose order follows the process's hash
    # seed: the scores must not (a seeded experiment reproduces exactly)
    import subprocess
    import sys

    code = ("import json\n"
            "from pyengine.experiments import learning_run, Stress, EXAMPLE\n"
            "r = learning_run(EXAMPLE, seed=1, per_type=60, train=30, learners=['project'],\n"
            "                 stress=Stress(missing=0.2), baselines=True)\n"
            "print(json.dumps({b: [p['types'] for p in r['baselines'][b]]\n"
            "                  for b in ('knn_jaccard', 'knn_gain_ratio', 'decision_tree')}))\n")
    outs = set()
    for seed in ("1", "2"):           # these two gave other scores before the order was fixed
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              timeout=600, env={**__import__("os").environ, "PYTHONHASHSEED": seed})
        assert proc.returncode == 0, proc.stderr
        outs.add(proc.stdout)
    assert len(outs) == 1
