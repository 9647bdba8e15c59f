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
_Q_RESTART = ("pyterm:py_decode(T0, _T), pyterm:py_decode(E0, _E), "
              "training:training_restart(_T, _E)")
_Q_LEAF_VALUES = ("pyterm:py_decode(F0, _Fs), training:training_leaf_values(_Fs, _PVs), "
                  "pairs_keys_values(_PVs, _Ps, VLs), maplist(term_to_atom, _Ps, Ps)")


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
    explains).  Where the vote keeps one value only and more than half of
    the observations have it,
    the path is the type's *consensus*, and an observation without that
    value is outvoted.  The type is trained on the observations no path
    outvotes, and started again without one it was trained on
    (``training_restart/2``) once the vote outvotes it, so that a wrong
    weekday or name seen early is dropped when enough observations disagree
    with it.  A frame labelled ``no_match`` that has the consensus value at
    every consensus path is outvoted too (a misclassified label) and
    changes nothing (a negative taken before it is replayed after a
    restart only while the consensus does not outvote it).  The
    observations are kept by this object: training by
    vote lasts as long as it does.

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
        self._consensus: dict[str, list[Value]] = {}
        self._leaves: dict[str, dict[str, list[Value]]] = {}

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
            return any(changed)
        # an observation trained on is outvoted now: start again without it
        self._trusted = trusted
        self.kb.check_open()
        query_once(_Q_RESTART, T0=self.type, E0=trusted[0])
        for f in trusted[1:]:
            self._step(f, "match")
        self._negatives = [f for f in self._negatives if not self._has_consensus(f)]
        for f in self._negatives:
            self._step(f, "no_match")
        return True

    def _frame_leaves(self, frame: str) -> dict[str, list[Value]]:
        """``frame``'s values at each of its leaf paths (kept: an observed
        frame does not change)."""
        if frame not in self._leaves:
            self.kb.check_open()
            answer = query_once(_Q_LEAF_VALUES, F0=[frame])
            assert answer is not None
            self._leaves[frame] = {str(p): vls[0] for p, vls in zip(answer["Ps"], answer["VLs"])}
        return self._leaves[frame]

    def _voted(self) -> list[str]:
        """The positives no consensus path outvotes (all of them if every
        one is outvoted somewhere); notes the consensus.  A path where
        every observation has the same one value is its consensus without a
        vote; a path where no value is held by more than half of them
        cannot be one, and is not voted on."""
        obs = [self._frame_leaves(f) for f in self._positives]
        n = len(obs)
        self._consensus = {}
        contested: dict[str, list[list[Value]]] = {}
        for path in sorted({p for o in obs for p in o}):
            values = [o.get(path, []) for o in obs]
            counts = Counter(t for vs in values for t in {format_term(v) for v in vs})
            _, held = counts.most_common(1)[0]
            if held == n and len(counts) == 1:
                self._consensus[path] = values[0][:1]
            elif 2 * held > n:
                contested[path] = values
        outvoted: set[int] = set()
        for path, keep in vote_slots(contested, min_share=self.min_share).items():
            if len(keep) != 1:
                continue
            having = [keep[0] in vs for vs in contested[path]]
            if 2 * sum(having) > n:
                self._consensus[path] = keep
                outvoted.update(k for k, has in enumerate(having) if not has)
        trusted = [f for k, f in enumerate(self._positives) if k not in outvoted]
        return trusted or list(self._positives)

    def _has_consensus(self, frame: str) -> bool:
        leaves = self._frame_leaves(frame)
        return all(keep[0] in leaves.get(path, []) for path, keep in self._consensus.items())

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
