"""Baselines of the induction experiments: case retrieval, a decision tree, Soar's episodic memory.

Each baseline sees an event as a *case*, the set of its leaves as
``Path=Value`` texts (:func:`pyengine.benchmark.leaves`), learns from
cases labelled with their event type (``None``: "no type", a training
instance said to be ``no_match``) and recalls a type, or ``None``, for new
cases.  The *slot* of a leaf is its text before the last ``=``.

- :class:`NearestNeighbour`: the label of the most similar stored case
  (Jaccard over leaves, or weighted by slot with gain ratio);
- :class:`DecisionTree`: scikit-learn's CART over the leaves as binary features;
- :class:`SoarEpmem`: Soar's episodic memory, one episode a case.

:func:`evaluate` gives a baseline's false-positive and false-negative rates
per type at checkpoints of the training streams, as the experiments do for
the learned policies.

Examples
--------
>>> train = [frozenset({"action/name=arrives", "who=jack"}),
...          frozenset({"action/name=breaks", "what=glass"})]
>>> knn = NearestNeighbour(weighted=False, threshold=0.3)
>>> knn.fit(train, ["visit", "glass_breaks"])
>>> knn.predict([frozenset({"action/name=arrives", "who=mia"}), frozenset({"x=1"})])
['visit', None]
"""
from __future__ import annotations

import logging
import time
import warnings
from abc import ABC, abstractmethod
from collections import Counter, defaultdict
from collections.abc import Mapping, Sequence
from types import TracebackType
from typing import Any

import numpy as np
import scipy.sparse as sp

from .soar import SoarMemory, import_sml

__all__ = ["Case", "Baseline", "NearestNeighbour", "DecisionTree", "SoarEpmem", "evaluate",
           "baselines", "slot", "gain_ratios"]

log = logging.getLogger(__name__)

Case = frozenset[str]
"""A frame as the set of its leaves, ``"path=value"`` texts."""


def slot(leaf: str) -> str:
    """The slot of a leaf: its text before the last ``=`` (all of it without one)."""
    head, sep, _ = leaf.rpartition("=")
    return head if sep else leaf


def _entropy(counts: Sequence[int] | np.ndarray) -> float:
    c = np.asarray(counts, dtype=float)
    c = c[c > 0]
    if c.size == 0:
        return 0.0
    p = c / c.sum()
    return float(-(p * np.log2(p)).sum())


def gain_ratios(cases: Sequence[Case], labels: Sequence[str | None]) -> dict[str, float]:
    """Each slot's gain ratio: how well its value tells the labels apart.

    A slot's value in a case is the set of the values its leaves have
    there (the empty set when the case has none).  The gain ratio is the
    information gain of the labels given the value, divided by the
    entropy of the value (its split information), so that a slot with many
    values (an hour, a name) is not favoured for that alone (Quinlan 1993,
    *C4.5*, section 2.2; the feature weighting of memory-based learning,
    Daelemans and van den Bosch 2005, *Memory-Based Language Processing*,
    section 3.1, and Wettschereck, Aha and Mohri 1997, *AI Review* 11).
    A slot with one value in every case weighs 0.
    """
    n = len(cases)
    totals = Counter(labels)
    present: Counter[tuple[str, tuple[str, ...], str | None]] = Counter()
    # every loop in a fixed order (a case is a set, whose order depends on
    # the process's hash seed): the sums, and so the ties, are the same in
    # every run
    for case, label in zip(cases, labels):
        values: dict[str, list[str]] = defaultdict(list)
        for leaf in sorted(case):
            values[slot(leaf)].append(leaf)
        for s, vs in values.items():
            present[(s, tuple(sorted(vs)), label)] += 1
    groups: dict[str, dict[tuple[str, ...], Counter[str | None]]] = defaultdict(dict)
    for (s, value, label), count in sorted(present.items(),
                                          key=lambda kv: (kv[0][0], kv[0][1], str(kv[0][2]))):
        groups[s].setdefault(value, Counter())[label] = count
    h_labels = _entropy(list(totals.values()))
    out: dict[str, float] = {}
    for s, by_value in groups.items():
        sizes, conditional = [], 0.0
        absent = Counter(totals)
        for counter in by_value.values():
            absent.subtract(counter)
            size = sum(counter.values())
            sizes.append(size)
            conditional += size / n * _entropy(list(counter.values()))
        n_absent = sum(absent.values())
        if n_absent:
            sizes.append(n_absent)
            conditional += n_absent / n * _entropy([c for c in absent.values() if c > 0])
        split = _entropy(sizes)
        out[s] = max(0.0, h_labels - conditional) / split if split > 0 else 0.0
    return out


class _Vocabulary:
    """The leaves of the training cases, each a column; cases as sparse 0/1 rows."""

    def __init__(self, cases: Sequence[Case]) -> None:
        self.leaves = sorted(set().union(*cases)) if cases else []
        self.index = {leaf: i for i, leaf in enumerate(self.leaves)}

    def matrix(self, cases: Sequence[Case]) -> sp.csr_matrix:
        """The cases as rows over the vocabulary; leaves not in it are left out."""
        indptr, indices = [0], []
        for case in cases:
            indices.extend(self.index[x] for x in sorted(case) if x in self.index)
            indptr.append(len(indices))
        data = np.ones(len(indices), dtype=np.float64)
        return sp.csr_matrix((data, np.asarray(indices, dtype=np.int64), indptr),
                             shape=(len(cases), len(self.leaves)))


class Baseline(ABC):
    """A learner of event types from labelled cases.

    A baseline is also a context manager; :meth:`close` frees what it holds.
    """

    name: str

    @abstractmethod
    def fit(self, cases: Sequence[Case], labels: Sequence[str | None]) -> None:
        """Learn from ``cases`` labelled with their types (``None``: no type);
        what an earlier call learned is replaced."""

    @abstractmethod
    def predict(self, cases: Sequence[Case]) -> list[str | None]:
        """The type recalled for each case, or None."""

    def close(self) -> None:
        """Free what the baseline holds (nothing, unless it says otherwise)."""

    def __enter__(self) -> Baseline:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name}>"


def _check(cases: Sequence[Case], labels: Sequence[str | None]) -> None:
    if len(cases) != len(labels):
        raise ValueError(f"{len(cases)} cases, {len(labels)} labels: one label a case")


class NearestNeighbour(Baseline):
    """Case retrieval: the label of the most similar stored case (1-NN).

    Parameters
    ----------
    weighted : bool
        False: the similarity of two cases is the Jaccard index of their
        leaves, ``|a & b| / |a | b|``.  True: each leaf weighs its slot's
        gain ratio on the training cases (:func:`gain_ratios`), and the
        similarity is the weighted overlap over the weighted union; a slot
        the training cases never had weighs 0.  When every slot weighs 0
        (one label only), every leaf weighs 1.
    threshold : float or None
        A best similarity below it (or a best case labelled None) is "none".
        None (the default) chooses it in :meth:`fit` by leave-one-out on the
        training cases: each case whose label another case has is recalled
        from the others, and the threshold is the one that minimises the
        error these recalls would count in the experiments (a wrong type is
        a false positive and a false negative, "none" a false negative
        only), the lowest of equals; so "none" is said where a retrieval at
        that similarity was more often wrong than right.  With no such case
        (one case a label) it is 0.  (The slot weights in these recalls
        are those of all the training cases.)  A best similarity of 0
        (nothing in common) is always "none".

    Ties between equally similar stored cases go to the first stored.

    Attributes
    ----------
    threshold_ : float
        The threshold in use after :meth:`fit`.
    weights_ : dict[str, float]
        The slot weights after :meth:`fit` (weighted only).
    """

    def __init__(self, weighted: bool = False, threshold: float | None = None) -> None:
        if threshold is not None and not 0.0 <= threshold <= 1.0:
            raise ValueError(f"threshold={threshold}: a similarity between 0 and 1")
        self.weighted = weighted
        self.threshold = threshold
        self.name = "knn_gain_ratio" if weighted else "knn_jaccard"
        self.threshold_ = 0.0 if threshold is None else threshold
        self.weights_: dict[str, float] = {}
        self._labels: list[str | None] = []
        self._vocab = _Vocabulary([])
        self._scaled_t = sp.csc_matrix((0, 0))
        self._sizes = np.zeros(0)
        self._w = np.zeros(0)

    def _weight(self, leaf: str) -> float:
        return self.weights_.get(slot(leaf), 0.0) if self.weighted else 1.0

    def fit(self, cases: Sequence[Case], labels: Sequence[str | None]) -> None:
        _check(cases, labels)
        self._labels = list(labels)
        self._vocab = _Vocabulary(cases)
        if not cases:
            self.weights_, self.threshold_ = {}, self.threshold or 0.0
            return
        if self.weighted:
            self.weights_ = gain_ratios(cases, labels)
            if not any(self.weights_.values()):
                self.weights_ = dict.fromkeys(self.weights_, 1.0)
            self._w = np.array([self._weight(x) for x in self._vocab.leaves])
        else:
            self._w = np.ones(len(self._vocab.leaves))
        x = self._vocab.matrix(cases)
        self._scaled_t = (x @ sp.diags(self._w)).T.tocsc()
        self._sizes = x @ self._w
        if self.threshold is None:
            self.threshold_ = self._leave_one_out(x)
        log.debug("%s: %d cases, %d leaves, threshold %.4f", self.name, len(cases),
                  len(self._vocab.leaves), self.threshold_)

    def _similarity(self, x: sp.csr_matrix, sizes: np.ndarray) -> np.ndarray:
        inter = np.asarray((x @ self._scaled_t).todense())
        union = sizes[:, None] + self._sizes[None, :] - inter
        return np.divide(inter, union, out=np.zeros_like(inter), where=union > 0)

    def _leave_one_out(self, x: sp.csr_matrix) -> float:
        n = len(self._labels)
        counts = Counter(self._labels)
        eligible = np.array([y is not None and counts[y] >= 2 for y in self._labels])
        if n < 2 or not eligible.any():
            return 0.0
        sim = self._similarity(x, self._sizes)
        np.fill_diagonal(sim, -1.0)
        best = sim.argmax(axis=1)
        s = sim[np.arange(n), best][eligible]
        said = [self._labels[j] for j in best]
        truth = [y for y, e in zip(self._labels, eligible) if e]
        said = [p for p, e in zip(said, eligible) if e]
        # the cost of answering: 0 when right, 1 for None, 2 for a wrong type
        # (a best similarity of 0 is None whatever the threshold)
        answer = np.array([1 if p is None or v <= 0 else 0 if p == y else 2
                           for p, y, v in zip(said, truth, s)])
        candidates = np.unique(np.concatenate([[0.0], s]))
        accepted = s[None, :] >= candidates[:, None]
        cost = np.where(accepted, answer[None, :], 1).sum(axis=1)
        return float(candidates[int(np.argmin(cost))])

    def similarities(self, cases: Sequence[Case]) -> np.ndarray:
        """The similarity of each case (rows) to each stored case (columns)."""
        x = self._vocab.matrix(cases)
        extra = np.array([sum(self._weight(leaf) for leaf in sorted(case)
                              if leaf not in self._vocab.index)
                          for case in cases], dtype=float)
        return self._similarity(x, x @ self._w + extra)

    def predict(self, cases: Sequence[Case]) -> list[str | None]:
        if not self._labels:
            return [None] * len(cases)
        if not cases:
            return []
        sim = self.similarities(cases)
        best = sim.argmax(axis=1)
        score = sim[np.arange(len(cases)), best]
        return [self._labels[j] if s > 0 and s >= self.threshold_ else None
                for j, s in zip(best, score)]


class DecisionTree(Baseline):
    """scikit-learn's decision tree (CART, Gini) over the leaves as binary features.

    The features are the training cases' leaves (a leaf a case has is 1);
    leaves first seen at :meth:`predict` are ignored.  None labels are a
    class of their own, recalled as None.

    Parameters
    ----------
    seed : int
        The tree's ``random_state`` (the order its features are tried in):
        the same seed and cases give the same tree.
    """

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed
        self.name = "decision_tree"
        self.tree_: Any = None
        self._classes: list[str | None] = []
        self._vocab = _Vocabulary([])

    def fit(self, cases: Sequence[Case], labels: Sequence[str | None]) -> None:
        from sklearn.tree import DecisionTreeClassifier
        _check(cases, labels)
        if not cases:
            self.tree_, self._classes = None, []
            return
        self._classes = list(dict.fromkeys(labels))
        number = {label: i for i, label in enumerate(self._classes)}
        self._vocab = _Vocabulary(cases)
        self.tree_ = DecisionTreeClassifier(random_state=self.seed)
        with warnings.catch_warnings():
            # a case or few a type is the point at the first checkpoints
            warnings.filterwarnings("ignore", message="The number of unique classes")
            self.tree_.fit(self._vocab.matrix(cases), np.array([number[y] for y in labels]))
        log.debug("%s: %d cases, %d leaves, depth %d", self.name, len(cases),
                  len(self._vocab.leaves), self.tree_.get_depth())

    def predict(self, cases: Sequence[Case]) -> list[str | None]:
        if self.tree_ is None:
            return [None] * len(cases)
        if not cases:
            return []
        return [self._classes[int(i)] for i in self.tree_.predict(self._vocab.matrix(cases))]


def _describe_case(root: Any, case: Case) -> None:
    """A case as Soar WMEs: one ``^leaf |path=value|`` string each, in order."""
    for leaf in sorted(case):
        root.CreateStringWME("leaf", leaf)


class SoarEpmem(Baseline):
    """Soar's episodic memory (soar-sml): an episode a training case, a cue a test case.

    An episode is ``^io.input-link.event`` with one ``^leaf |path=value|``
    WME a leaf and ``^label`` (none for a None label); a query is the same
    without the label, and the recall is the label of the episode Soar
    retrieves (set-up and rules: :mod:`pyengine.soar`).  With graph-match
    off, epmem scores an episode by how many of the cue's leaf WMEs it
    has; the leaf texts carry their whole path, so one WME matches exactly
    where the case-retrieval baselines see a shared leaf.  Nested WMEs
    (one identifier a path step) would give the same leaf literals through
    more WMEs, and their structure would only count with graph-match on,
    which is exponential in a cue's same-attribute children; flat leaves
    are the cue Soar scores best and fastest.  Ties go to the most recent
    episode (Soar's rule).

    Soar cannot forget, so :meth:`fit` is incremental: when the new cases
    and labels extend the stored ones, only the new ones are stored; else
    the memory starts again (a new agent, with an empty episodic memory).

    Raises
    ------
    ImportError
        When soar-sml is not installed (the ``experiments`` extra).
    """

    def __init__(self) -> None:
        import_sml()
        self.name = "soar_epmem"
        self._memory: SoarMemory[Case] | None = None
        self._stored: list[tuple[Case, str | None]] = []

    def fit(self, cases: Sequence[Case], labels: Sequence[str | None]) -> None:
        _check(cases, labels)
        pairs = [(frozenset(c), y) for c, y in zip(cases, labels)]
        n = len(self._stored)
        if self._memory is None or pairs[:n] != self._stored:
            self.close()
            self._memory = SoarMemory(_describe_case)
            n = 0
        for case, label in pairs[n:]:
            self._memory.store(case, label)
        log.debug("%s: %d episodes stored, %d new", self.name, len(pairs), len(pairs) - n)
        self._stored = pairs

    def predict(self, cases: Sequence[Case]) -> list[str | None]:
        if self._memory is None:
            return [None] * len(cases)
        return [self._memory.query(frozenset(c))[0] for c in cases]

    def episodes(self) -> int:
        """How many episodes Soar holds (``epmem --stats``)."""
        return 0 if self._memory is None else self._memory.episodes()

    def close(self) -> None:
        if self._memory is not None:
            self._memory.close()
        self._memory, self._stored = None, []


def baselines(seed: int) -> list[Baseline]:
    """The four baselines with their defaults: Jaccard and gain-ratio nearest
    neighbour, the decision tree seeded with ``seed``, Soar's episodic memory
    (close them, or the Soar one at least, when done)."""
    return [NearestNeighbour(weighted=False), NearestNeighbour(weighted=True),
            DecisionTree(seed), SoarEpmem()]


def evaluate(baseline: Baseline, train: Mapping[str, Sequence[Case]],
             train_labels: Mapping[str, Sequence[str | None]],
             tests: Mapping[str, Sequence[Case]], checkpoints: Sequence[int]) -> dict[str, Any]:
    """A baseline's error rates per type after the first ``k`` training cases of every type.

    At each checkpoint ``k`` the baseline is fitted on the first ``k``
    cases of every type's stream (with their labels), in the order case 1
    of every type, then case 2, ..., so that the training set of a larger
    ``k`` extends that of a smaller one; then every test case is
    predicted.  For each type ``t`` of ``tests``, ``fp`` is the share of
    the other types' test cases predicted ``t`` and ``fn`` the share of
    ``t``'s test cases not predicted ``t`` (0 when there are none).

    Parameters
    ----------
    baseline : Baseline
    train, train_labels : mapping type -> sequence
        Each type's training stream of cases and their labels (the type,
        or None for one said to be no match).
    tests : mapping type -> sequence of cases
        Each type's test cases.
    checkpoints : sequence of int
        Training cases a type to fit on, each at least 1.

    Returns
    -------
    dict
        ``{"baseline": name, "checkpoints": [{"k": k, "types": {t: {"fp":
        .., "fn": ..}}, "mean_error": mean over types of fp + fn,
        "fit_s": .., "predict_s": ..}, ...]}``, rates rounded to 4 places.
    """
    for t, stream in train.items():
        if len(stream) != len(train_labels.get(t, ())):
            raise ValueError(f"type {t}: {len(stream)} training cases, "
                             f"{len(train_labels.get(t, ()))} labels")
    for k in checkpoints:
        if k < 1:
            raise ValueError(f"checkpoint {k}: at least 1 training case a type")
    truth = [t for t, cases in tests.items() for _ in cases]
    test_cases = [c for cases in tests.values() for c in cases]
    per_type = Counter(truth)
    longest = max((len(s) for s in train.values()), default=0)
    out: dict[str, Any] = {"baseline": baseline.name, "checkpoints": []}
    for k in checkpoints:
        cases: list[Case] = []
        labels: list[str | None] = []
        for i in range(min(k, longest)):
            for t, stream in train.items():
                if i < len(stream):
                    cases.append(stream[i])
                    labels.append(train_labels[t][i])
        t0 = time.perf_counter()
        baseline.fit(cases, labels)
        t1 = time.perf_counter()
        said = baseline.predict(test_cases)
        t2 = time.perf_counter()
        rates: dict[str, dict[str, float]] = {}
        errors = []
        for t in tests:
            n_t, n_other = per_type[t], len(truth) - per_type[t]
            fn = sum(y == t and p != t for y, p in zip(truth, said)) / n_t if n_t else 0.0
            fp = sum(y != t and p == t for y, p in zip(truth, said)) / n_other if n_other else 0.0
            rates[t] = {"fp": round(fp, 4), "fn": round(fn, 4)}
            errors.append(fp + fn)
        mean = sum(errors) / len(errors) if errors else 0.0
        out["checkpoints"].append({"k": k, "types": rates, "mean_error": round(mean, 4),
                                   "fit_s": round(t1 - t0, 3), "predict_s": round(t2 - t1, 3)})
        log.info("%s: k=%d, %d training cases: mean error %.4f (fit %.2f s, predict %.2f s)",
                 baseline.name, k, len(cases), mean, t1 - t0, t2 - t1)
    return out
