"""Training one type's recall policy on labelled frames, without a timeline.

The frame-level training API of the induction experiments (thesis 6.2;
``prolog/training.pl``): a type is started from an exemplar frame with no
policy of its own, so it concludes ``no_match`` for every frame; it is
trained on frames labelled ``match`` or ``no_match``; its policy can be
asked about any frame and printed as clauses.

Examples
--------
>>> from pyengine.kb import KnowledgeBase
>>> with KnowledgeBase() as kb:
...     first = kb.new("time", values={"weekday": "monday", "part_of_day": "morning", "hour": 9})
...     trainer = TypeTrainer(kb, "monday_mornings", first)
...     trainer.ask(first)
...     changed = trainer.train(kb.new("time", values={"weekday": "monday",
...                                                    "part_of_day": "morning", "hour": 10}), "match")
...     trainer.ask(kb.new("time", values={"weekday": "monday", "part_of_day": "morning",
...                                        "hour": 11}))
'no_match'
'match'
"""
from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Sequence
from typing import Literal

from .bridge import query_once
from .frames.terms import Compound, Value, format_term, to_prolog
from .kb import KnowledgeBase
from .vote import vote_slots

__all__ = ["TypeTrainer", "MODES", "Mode", "Label"]

Mode = Literal["project", "thesis"]
Label = Literal["match", "no_match"]
Path = tuple[str, ...]        # a leaf path: slots and selectors from the frame down

MODES: tuple[Mode, ...] = ("project", "thesis")
"""``project``: what the memory does with a labelled occurrence (the README's
deviations from the thesis); ``thesis``: chapter 5 as written."""

_Q_START = ("pyterm:py_decode(E0, _E), pyterm:py_decode(T0, _T), "
            "training:training_start(_E, _T)")
_Q_ASK = ("pyterm:py_decode(T0, _T), pyterm:py_decode(F0, _F), "
          "training:training_ask(_T, _F, C)")
_Q_ASK_LIST = ("pyterm:py_decode(T0, _T), pyterm:py_decode(F0, _Fs), "
               "training:training_ask_list(_T, _Fs, Cs)")
_Q_TRAIN = ("pyterm:py_decode(T0, _T), pyterm:py_decode(F0, _F), pyterm:py_decode(L0, _L), "
            "pyterm:py_decode(O0, _O), training:training_train(_T, _F, _L, [changed(C)|_O])")
_Q_RULES = "pyterm:py_decode(T0, _T), training:training_rules(_T, Lines)"
_Q_WITH = ("pyterm:py_decode(F0, _F), pyterm:py_decode(P0, _Ps0), pyterm:py_decode(V0, _Vs0), "
           "maplist(maplist(term_to_atom), _Ps, _Ps0), maplist(maplist(term_to_atom), _Vs, _Vs0), "
           "pairs_keys_values(_Es, _Ps, _Vs), training:training_with(_F, _Es, C)")
_Q_RESTART = ("pyterm:py_decode(T0, _T), pyterm:py_decode(E0, _E), "
              "training:training_restart(_T, _E)")
_Q_LEAF_VALUES = ("pyterm:py_decode(F0, _Fs), training:training_leaf_values(_Fs, _PVs), "
                  "pairs_keys_values(_PVs, _Ps, VLs), maplist(maplist(term_to_atom), _Ps, Ps)")


_NUMBERED = re.compile(r"#[0-9]+$")


def _occurrences(values: Sequence[Value]) -> list[str]:
    """The Prolog texts of ``values``, the second and later occurrences of
    one value numbered (``beer``, ``beer#2``): a value at a leaf path once
    for each list item that has it, so that a vote counts the items too."""
    seen: Counter[str] = Counter()
    out = []
    for v in values:
        text = format_term(v)
        seen[text] += 1
        out.append(text if seen[text] == 1 else f"{text}#{seen[text]}")
    return out


def _texts(occurrences: Sequence[str]) -> list[str]:
    """The values of :func:`_occurrences` as Prolog texts again, numbering dropped."""
    return [_NUMBERED.sub("", t) for t in occurrences]     # a quoted atom ends in a quote


_ALTERNATIVE_P = 0.01
"""How unlikely by chance the agreement of the observations without a
consensus value must be for them to be taken as a genuine alternative
(:meth:`TypeTrainer._alternatives`)."""


def _tail(k: int, n: int, p: float) -> float:
    """The chance of ``k`` or more successes in ``n`` trials of chance ``p``."""
    return sum(math.comb(n, j) * p ** j * (1 - p) ** (n - j) for j in range(k, n + 1))


class TypeTrainer:
    """One type, trained on frames.

    Parameters
    ----------
    kb : KnowledgeBase
        The open knowledge base holding the frames.
    type : str
        The new type's name (a generic frame made from ``exemplar``).
    exemplar : str
        An instance frame: the type's first observation.
    mode : {"project", "thesis"}
        How training generalises and specialises (see :data:`MODES`).
    vote : bool
        Train by vote over the stored observations (thesis 5.2.4,
        ``asp/vote.lp``), for noisy data and wrong labels: see below.
    min_share : float
        With ``vote``: the share of the observations under which a value
        counts as noise.  A genuine alternative of a type seen less often
        than that is taken for noise too (the price of the vote).

    Notes
    -----
    Training by vote keeps every frame labelled ``match`` and votes, leaf
    path by leaf path (those induction can make conditions of), on the
    values they have there (:func:`pyengine.vote.vote_slots`: a value seen
    in less than ``min_share`` of them is never kept, and the others are
    kept while keeping one costs less than the observations it alone
    explains).  When every value the vote keeps at a path is held by more
    than half of the observations that reach it, the values so held are
    the type's *consensus* there, and an observation without them is
    outvoted, unless
    it is one of a genuine alternative (:meth:`_voted`,
    :meth:`_alternatives`); one of those that noise changed elsewhere too
    is trained through a stand-in (:meth:`_stand_in`).  The type is
    trained on the observations that lack the fewest consensus values and,
    when those lack none, on every other as the vote corrects it
    (:meth:`_repair`), and started again without one it was trained on
    (``training_restart/2``) once the vote outvotes it, so that a wrong
    weekday or name seen early is dropped when enough observations
    disagree with it; a value those observations share at a path the vote
    finds without a consensus is dropped by training on a copy without it
    (:meth:`_generalise`).  A frame labelled ``no_match`` that has every
    consensus value is outvoted too (a misclassified label) and changes
    nothing (a negative taken before it is replayed after a restart only
    while the consensus does not outvote it).  The observations are kept
    by this object: training by vote lasts as long as it does.

    Raises
    ------
    EngineError
        When ``type`` exists already or ``exemplar`` is not an instance.
    """

    def __init__(self, kb: KnowledgeBase, type: str, exemplar: str, *,
                 mode: Mode = "project", vote: bool = False, min_share: float = 0.2) -> None:
        if mode not in MODES:
            raise ValueError(f"mode {mode!r}: one of {', '.join(MODES)}")
        if not 0.0 < min_share < 0.5:
            raise ValueError(f"min_share={min_share}: a share between 0 and 0.5")
        self.kb = kb
        self.type = type
        self.mode: Mode = mode
        self.vote = vote
        self.min_share = min_share
        self.kb.check_open()
        query_once(_Q_START, E0=exemplar, T0=type)
        self._positives = [exemplar]      # every frame labelled match
        self._trusted = [exemplar]        # those the type is trained on, in order
        self._negatives: list[str] = []   # frames labelled no_match and not outvoted
        self._consensus: dict[Path, list[str]] = {}
        self._irrelevant: set[Path] = set()   # reached paths without a consensus
        self._dropped: set[Path] = set()      # those the type was generalised at
        self._leaves: dict[str, dict[Path, list[str]]] = {}
        self._stand_ins: dict[tuple[str, Path, tuple[Path, ...]], str] = {}
        self._repairs: dict[tuple[str, str], str] = {}

    def ask(self, frame: str) -> Label:
        """The policy's conclusion for ``frame``: ``"match"`` or ``"no_match"``."""
        self.kb.check_open()
        answer = query_once(_Q_ASK, T0=self.type, F0=frame)
        assert answer is not None
        return "match" if str(answer["C"]) == "match" else "no_match"

    def ask_all(self, frames: Sequence[str]) -> list[Label]:
        """The policy's conclusion for each of ``frames``, in one call."""
        self.kb.check_open()
        answer = query_once(_Q_ASK_LIST, T0=self.type, F0=list(frames))
        assert answer is not None
        return ["match" if str(c) == "match" else "no_match" for c in answer["Cs"]]

    def train(self, frame: str, label: Label) -> bool:
        """Train the policy on ``frame`` labelled ``label``.

        Returns whether the step changed anything stored (when it did not,
        every conclusion is what it was)."""
        if not self.vote or label not in ("match", "no_match"):
            return self._step(frame, label)      # training_train/4 checks the label
        if label == "no_match":
            if self._consensus and self._has_consensus(frame):
                return False                  # outvoted: a misclassified label
            self._negatives.append(frame)
            return self._step(frame, label)
        self._positives.append(frame)
        trusted = self._voted()
        kept = set(trusted)
        if all(f in kept for f in self._trusted):
            # nothing trained on is outvoted: train on what the vote adds
            before = set(self._trusted)
            added = [f for f in trusted if f not in before]
            self._trusted += added
            changed = [self._step(f, "match") for f in added]
            return self._generalise() or any(changed)
        # an observation trained on is outvoted now: start again without it
        self._trusted = trusted
        self._dropped = set()
        self.kb.check_open()
        query_once(_Q_RESTART, T0=self.type, E0=trusted[0])
        for f in trusted[1:]:
            self._step(f, "match")
        self._generalise()
        self._negatives = [f for f in self._negatives if not self._has_consensus(f)]
        for f in self._negatives:
            self._step(f, "no_match")
        return True

    def _generalise(self) -> bool:
        """Train on a copy of the first trusted observation without its
        values at the paths the vote found irrelevant (no consensus) that
        are not dropped yet: a few trusted observations may share a value
        the others show to vary (where they differ, intersection dropped it
        already).  The copy stays, as an observation the type may keep as a
        cornerstone.  Returns whether the step changed anything."""
        first = self._frame_leaves(self._trusted[0])
        paths = sorted(p for p in self._irrelevant - self._dropped if p in first)
        if not paths:
            return False
        self._dropped.update(paths)
        return self._step(self._copy(self._trusted[0], {p: [] for p in paths}), "match")

    def _copy(self, frame: str, edits: dict[Path, list[str]]) -> str:
        """A new instance like ``frame`` but with the values (Prolog texts)
        ``edits`` gives at its paths, none removing them (``training_with/3``)."""
        self.kb.check_open()
        paths = sorted(edits)
        answer = query_once(_Q_WITH, F0=frame, P0=[list(p) for p in paths],
                            V0=[edits[p] for p in paths])
        assert answer is not None
        return str(answer["C"])

    def _frame_leaves(self, frame: str) -> dict[Path, list[str]]:
        """``frame``'s values at each of its leaf paths, as
        :func:`_occurrences` (kept: an observed frame does not change)."""
        if frame not in self._leaves:
            self.kb.check_open()
            answer = query_once(_Q_LEAF_VALUES, F0=[frame])
            assert answer is not None
            self._leaves[frame] = {tuple(str(x) for x in p): _occurrences(vls[0])
                                   for p, vls in zip(answer["Ps"], answer["VLs"])}
        return self._leaves[frame]

    def _voted(self) -> list[str]:
        """The positives that lack the fewest consensus values (those that
        lack none, when there are such); notes the consensus and the paths
        without one.

        A path is voted on among the observations that reach it, those
        with a leaf under its parent (a nested frame or list item that
        noise removed or changed in one observation does not count against
        every leaf below it), and only while each step down to it is
        reached by more than half of the observations reaching the step
        above.  Where every such observation has the same values, they are
        the path's consensus without a vote; where no value is held by
        more than half of them, it cannot have one; elsewhere, when every
        value the vote keeps is held by more than half of them, its
        consensus is every value held by more than half of them (one value,
        or a list's items: the vote keeps what covers the observations,
        ``robot`` of ``robot, robot#2``, and the majority is both), if more
        than half of them hold all those values together (two plates put on
        one of two trolleys, each drawn alone, are on ``trolley_1`` in three
        of four observations and on ``trolley_2`` in three of four, on both
        in one of two: no consensus).  A value is
        counted once for each list item that has it (:func:`_occurrences`).
        An observation without a consensus value, whether it reaches the
        path or not, is outvoted there, unless it is one of an alternative
        there and at no other consensus path (:meth:`_alternatives`: three
        frames alike in every way but labelled wrongly are not one).
        Observations are ranked by the consensus paths they lack, each
        counted once; when some lack none, each of the others is trusted
        as the vote corrects it (:meth:`_repair`), unless it is one of an
        alternative with a stand-in."""
        obs = [self._frame_leaves(f) for f in self._positives]
        n = len(obs)
        reaching: dict[Path, set[int]] = {(): set(range(n))}
        for k, o in enumerate(obs):
            for path in o:
                for depth in range(1, len(path)):
                    reaching.setdefault(path[:depth], set()).add(k)
        voted = [path for path in sorted({p for o in obs for p in o})
                 if all(2 * len(reaching[path[:d]]) > len(reaching[path[:d - 1]])
                        for d in range(1, len(path)))]
        self._consensus = {}
        contested: dict[Path, list[list[str]]] = {}
        for path in voted:
            group = sorted(reaching[path[:-1]])
            values = [obs[k].get(path, []) for k in group]
            counts = Counter(t for vs in values for t in vs)
            if all(held == len(group) for held in counts.values()):
                self._consensus[path] = list(values[0])
            elif any(2 * held > len(group) for held in counts.values()):
                contested[path] = values
        for path, keep in vote_slots(contested, min_share=self.min_share).items():
            values = contested[path]
            counts = Counter(t for vs in values for t in vs)
            majority = sorted(t for t, held in counts.items() if 2 * held > len(values))
            # several values (list items) are a consensus only together:
            # an observation without one of them is outvoted
            together = sum(set(majority) <= set(vs) for vs in values)
            if keep and set(keep) <= set(majority) and 2 * together > len(values):
                self._consensus[path] = majority
        self._irrelevant = {p for p in voted if p not in self._consensus}
        misses = [self._missed(o) for o in obs]
        found = self._alternatives(obs, misses)
        at = Counter(k for ks in found.values() for k in ks)
        alternative: dict[int, tuple[Path, set[Path]]] = {}
        for path, ks in found.items():
            for k, shared in ks.items():
                if at[k] == 1:          # an alternative varies at one place
                    misses[k].discard(path)
                    alternative[k] = (path, shared)
        fewest = min(len(m) for m in misses)
        trusted = [f for f, m in zip(self._positives, misses) if len(m) == fewest]
        if fewest == 0:
            trusted += [c for k, (path, shared) in sorted(alternative.items()) if misses[k]
                        if (c := self._stand_in(k, obs, trusted, path, shared)) is not None]
            stood_in = {k for k in alternative if misses[k]}
            trusted += [self._repair(k, obs, trusted[0]) for k, m in enumerate(misses)
                        if m and k not in stood_in]
        return trusted

    def _repair(self, k: int, obs: list[dict[Path, list[str]]], base: str) -> str:
        """The ``k``-th positive as the vote corrects it: the first trusted
        observation ``base`` with the ``k``-th's values at the paths
        without a consensus that both reach with one value each, and
        without values at the other such paths (where the ``k``-th has
        none, or list items with several: two suitcases' names), so that
        it never repeats what ``base`` holds there.  An
        outvoted observation is so still an occurrence of the type, with
        what the vote says it should hold where noise changed it; the type
        learns from it that the values there vary, and who an effect is
        about (one individual in every occurrence, as the induction asks
        of three cornerstones or more).  Made once and kept, as an
        observation of the type, while it has every consensus value (a
        path the vote decides later may need another)."""
        key = (self._positives[k], base)
        made = self._repairs.get(key)
        if made is None or not self._has_consensus(made):
            first = self._frame_leaves(base)
            edits: dict[Path, list[str]] = {}
            for q in sorted(self._irrelevant & first.keys()):
                values = _texts(obs[k].get(q, []))
                one = len(set(values)) == 1 and len(set(_texts(first[q]))) == 1
                edits[q] = values if one else []
            made = self._repairs[key] = self._copy(base, edits)
        return made

    def _stand_in(self, k: int, obs: list[dict[Path, list[str]]], trusted: list[str],
                  path: Path, shared: set[Path]) -> str | None:
        """A frame standing in for the ``k``-th positive, an observation of a
        genuine alternative that noise changed elsewhere too: the first
        trusted observation that reaches ``path`` and the ``shared`` paths
        (where the alternative's observations agree), with the ``k``-th's
        values there.  ``None`` when no trusted observation reaches them,
        or when list items of the ``k``-th differ at one of them.
        A stand-in is made once and kept, as an observation of the type."""
        key = (self._positives[k], path, tuple(sorted(shared)))
        if key not in self._stand_ins:
            wanted = [path, *sorted(shared)]
            if any(len(set(_texts(obs[k][q]))) > 1 for q in wanted):
                return None     # list items that differ there: no one value to set
            base = next((f for f in trusted
                         if all(q in self._frame_leaves(f) for q in wanted)), None)
            if base is None:
                return None
            self._stand_ins[key] = self._copy(base, {q: _texts(obs[k][q]) for q in wanted})
        return self._stand_ins[key]

    def _alternatives(self, obs: list[dict[Path, list[str]]],
                      misses: list[set[Path]]) -> dict[Path, dict[int, set[Path]]]:
        """For a consensus path, the observations with another value there
        that are a genuine alternative of the type rather than noise (an
        observation without a value there is not one): three or more of
        them that agree on a value at another path, with or without a
        consensus, which
        most of the others reach too, more often than chance would have
        them (a binomial tail, the chance the share of that value among the
        others gives, Laplace-smoothed, under :data:`_ALTERNATIVE_P`).  A
        friend who comes on Friday evenings, or at seven on another
        evening: the other evenings have another weekday, and share the
        hour.  A drink served any evening or on a Saturday at any time,
        each rule as often: most are evenings and most are Saturdays (two
        consensus paths), the Saturdays outside the evening are all
        Saturdays, a third of the evenings are.  Or, where they are more
        than noise would make (:meth:`_too_many`), more than half of them
        that agree on a value at another consensus path: when a third of
        such drinks are Saturday evenings, the Saturdays outside the
        evening are hardly more often Saturdays than the evenings are, but
        nearly half the drinks are outside the evening.  Returns, for each such
        consensus path, the alternative's observations, each with the
        paths where it agrees with the others."""
        found: dict[Path, dict[int, set[Path]]] = {}
        for path in sorted(self._consensus):
            keep = self._consensus[path]
            group = [k for k, m in enumerate(misses)
                     if path in m and any(t not in keep for t in obs[k].get(path, []))]
            if len(group) < 3:
                continue
            too_many = self._too_many(len(group), len(obs))
            others = [o for k, o in enumerate(obs) if path not in misses[k]]
            for q in sorted((self._irrelevant | set(self._consensus)) - {path}):
                reach = [o for o in others if q in o]
                if 2 * len(reach) <= len(others):
                    continue        # a path noise makes (a predicate without its name)
                for v in sorted({t for k in group for t in obs[k].get(q, [])}):
                    having = [k for k in group if v in obs[k].get(q, [])]
                    if len(having) < 3:
                        continue
                    # the share among the others, as if each value had been
                    # seen once more (one that none of a few has is not rare)
                    share = (sum(v in o[q] for o in reach) + 1) / (len(reach) + 2)
                    if (_tail(len(having), len(group), share) < _ALTERNATIVE_P
                            or (q in self._consensus and 2 * len(having) > len(group)
                                and too_many)):
                        for k in having:
                            found.setdefault(path, {}).setdefault(k, set()).add(q)
        return found

    def _too_many(self, k: int, n: int) -> bool:
        """Whether ``k`` of the ``n`` observations with another value at a
        consensus path are more than noise would give: the vote
        takes a value held by fewer than ``min_share`` of them for noise, so
        a share of other values clearly above the middle of that band,
        ``min_share / 2`` (a binomial tail under :data:`_ALTERNATIVE_P`),
        is not noise.  (The share of other values at the type's other
        consensus paths says nothing: noise need not reach every path
        alike, and a benchmark's changes only what its policy tests.)"""
        return _tail(k, n, self.min_share / 2) < _ALTERNATIVE_P

    def _lacks(self, leaves: dict[Path, list[str]], path: Path) -> bool:
        """Whether an observation lacks a consensus value at ``path``."""
        return any(v not in leaves.get(path, []) for v in self._consensus[path])

    def _missed(self, leaves: dict[Path, list[str]]) -> set[Path]:
        """The consensus paths where an observation lacks a consensus value."""
        return {path for path in self._consensus if self._lacks(leaves, path)}

    def _has_consensus(self, frame: str) -> bool:
        return not self._missed(self._frame_leaves(frame))

    def _step(self, frame: str, label: Label) -> bool:
        """One training step in Prolog (one transaction); whether it changed anything."""
        self.kb.check_open()
        options = [Compound("mode", (self.mode,))]
        answer = query_once(_Q_TRAIN, T0=self.type, F0=frame, L0=label, O0=to_prolog(options))
        assert answer is not None
        return str(answer["C"]) == "true"

    def rules(self) -> str:
        """The type's policy, and those of its nested frames, as Prolog clauses."""
        self.kb.check_open()
        answer = query_once(_Q_RULES, T0=self.type)
        assert answer is not None
        return "\n".join(str(x) for x in answer["Lines"])
