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
...     changed = trainer.train(kb.new("time", values={"weekday": "monday", "part_of_day": "morning",
...                                          "hour": 10}), "match")
...     trainer.ask(kb.new("time", values={"weekday": "monday", "part_of_day": "morning",
...                                        "hour": 11}))
'no_match'
'match'
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from .bridge import query_once
from .frames.terms import Compound, to_prolog
from .kb import KnowledgeBase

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

    Raises
    ------
    EngineError
        When ``type`` exists already or ``exemplar`` is not an instance.
    """

    def __init__(self, kb: KnowledgeBase, type: str, exemplar: str, *,
                 mode: Mode = "project") -> None:
        if mode not in MODES:
            raise ValueError(f"mode {mode!r}: one of {', '.join(MODES)}")
        self.kb = kb
        self.type = type
        self.mode: Mode = mode
        self.kb.check_open()
        query_once(_Q_START, E0=exemplar, T0=type)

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
        """Train the policy on ``frame`` labelled ``label`` (one transaction).

        Returns whether the step changed anything stored (when it did not,
        every conclusion is what it was)."""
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
