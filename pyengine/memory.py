"""The episodic memory from Python.

Examples
--------
>>> from pyengine.memory import Memory
>>> with Memory() as memory:                                   # doctest: +SKIP
...     for record in memory.replay("friend_visits.pl"):
...         print(record["time"], record["recalled"], record["label"])
...     print(memory.rules("jack_visits_monday_morning"))

A robot feeds its own observations instead::

    memory.load_background("my_world.pl")        # objects, classes, critical states
    event = memory.observe("2026-03-02T08:40:00", "hallway",
                           [Compound("at_house", ("jack",))])
    if event is not None:
        print(event.recall.type, memory.explain(event))
        memory.label(event, "jack_visits_monday_morning")
"""
from __future__ import annotations

import logging
import os
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import episodes as _episodes
from .bridge import query_once
from .episodes import Episode, Expectation, Match
from .errors import EngineError
from .frames.terms import Compound, Value, from_prolog, to_prolog
from .kb import KnowledgeBase

__all__ = ["Memory", "Event", "Recall", "Score", "score_records", "terminal_asker"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Recall:
    """What the memory recalled for an event.

    Attributes
    ----------
    type : str or None
        The recalled event type, or ``None`` (a new type).
    candidates : list of str
        The types the shallow indexed query found.
    matches : list of str
        The candidates whose policy concluded ``match``.
    collection : str
        ``semantic``, ``episodic`` or ``none``.
    explanation : list of str
        The rules that fired and the slots that matched.
    """

    type: str | None
    candidates: list[str]
    matches: list[str]
    collection: str
    explanation: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class Event:
    """An event the memory made from a critical action."""

    id: str
    time: str
    critical: str
    kind: str
    recall: Recall
    _term: Any = field(default=None, repr=False, compare=False)
    """The recall as Prolog gave it, to train with what was recalled."""


def _id(event: "Event | Episode | str") -> str:
    return event.id if isinstance(event, (Event, Episode)) else event


def _recall(term: Any, lines: Any) -> Recall:
    # recall(Event, Type, Candidates, Matches, Collection)
    _event, type_, candidates, matches, collection = term.args
    return Recall(type=None if type_ == "none" else str(type_),
                  candidates=[str(c) for c in candidates],
                  matches=[str(m.args[0]) for m in matches] if matches else [],
                  collection=str(collection), explanation=[str(x) for x in lines])


@dataclass
class Score:
    """Scores of a replay, as FORMAT.md defines them."""

    events: int = 0
    correct: int = 0
    false_positive: int = 0
    false_negative: int = 0
    unscored: int = 0
    after_three: int = 0
    after_three_correct: int = 0

    def as_dict(self) -> dict[str, Any]:
        """The scores, with the share of later occurrences recalled correctly."""
        d = dict(self.__dict__)
        d["after_three_rate"] = (round(self.after_three_correct / self.after_three, 4)
                                 if self.after_three else None)
        return d


def score_records(records: Sequence[dict[str, Any]]) -> Score:
    """Score event records: correct, false positives, false negatives, unscored.

    ``after_three`` counts the occurrences of a type after its first three
    labelled ones, and ``after_three_correct`` how many of them were
    recalled as that type.
    """
    s = Score()
    seen: Counter[str] = Counter()
    for r in records:
        s.events += 1
        label, recalled = r.get("label"), r.get("recalled")
        if label is None:
            continue
        if recalled == label:
            s.correct += 1
        elif recalled is not None:
            s.false_positive += 1
        elif seen[label]:
            s.false_negative += 1
        else:
            s.unscored += 1
        if seen[label] >= 3:
            s.after_three += 1
            s.after_three_correct += recalled == label
        seen[label] += 1
    return s


_Q_BACKGROUND = ("pyterm:py_decode(F0, _F), scenario:scenario_read(_F, _S), "
                 "episodic:memory_background(_S)")
_Q_OBSERVE = ("pyterm:py_decode(T0, _T), pyterm:py_decode(R0, _R), pyterm:py_decode(A0, _A), "
              "episodic:memory_observe_recall(_T, _R, _A, _Out), pyterm:py_encode(_Out, Out)")
_Q_LABEL = "pyterm:py_decode(E0, _E), pyterm:py_decode(L0, _L), episodic:memory_train(_E, _L)"
_Q_LABEL_RECALLED = ("pyterm:py_decode(E0, _E), pyterm:py_decode(L0, _L), pyterm:py_decode(R0, _R), "
                     "episodic:memory_train(_E, _L, _R)")
_Q_RULES = ("pyterm:py_decode(T0, _T), episodic:memory_rules(_T, Lines)")
_Q_TYPES = "episodic:memory_types(_Ts), pyterm:py_encode(_Ts, Ts)"
_Q_READ = "pyterm:py_decode(F0, _F), replay:replay_read(_F, N)"
_Q_BACKGROUND_OF_REPLAY = "replay:replay_background"
_Q_TRAIN = ("pyterm:py_decode(G0, _G), pyterm:py_decode(O0, _O), "
            "trainer:train_manual(_G, _O, pyterm:py_ask, _Qs), pyterm:py_encode(_Qs, Qs)")
_Q_GENERIC = "pyterm:py_decode(T0, _T), episodic:memory_type(_T, G, _)"
_Q_FORGET_TYPE = "pyterm:py_decode(T0, _T), episodic:memory_forget_type(_T)"
_Q_FORGET_ABOUT = "pyterm:py_decode(O0, _O), episodic:memory_forget_about(_O, N)"
_Q_FORGET_BEFORE = "pyterm:py_decode(T0, _T), episodic:memory_forget_before(_T, N)"
_Q_EVENTS = "aggregate_all(count, episodic:memory_event(_, _, _, _, _), N)"

# The callables of the trainings under way (Memory.train); pyterm:py_ask/2
# calls _ask with each question.
_asker: list[Any] = []
_asker_errors: list[BaseException] = []


def _ask(question: Any) -> str:
    """Called from Prolog during Memory.train: put the question to the asker.

    An exception of the asker is kept, to be raised again by Memory.train
    once Prolog has unwound the training.
    """
    q = from_prolog(question)
    try:
        if q.name == "same":
            answer = _asker[-1]({"question": "same", "type": q.args[0], "event": q.args[1]})
        elif q.name == "confirm":
            answer = _asker[-1]({"question": "confirm", "rule": str(q.args[0]),
                                 "cases": [str(c) for c in q.args[1]]})
        else:
            frame, slot, matches = q.args
            answer = _asker[-1]({"question": "relevant", "frame": frame, "slot": slot,
                                 "matches": matches == "true"})
    except BaseException as err:
        _asker_errors.append(err)
        raise
    return "yes" if answer else "no"


def terminal_asker(question: dict[str, Any]) -> bool:
    """Ask a person at the terminal (for :meth:`Memory.train`)."""
    if question["question"] == "same":
        text = f"Is event {question['event']} of type {question['type']}?"
    elif question["question"] == "confirm":
        text = (f"The new rule {question['rule']} changes the conclusion for the stored "
                f"cases {', '.join(question['cases'])}. Keep it?")
    elif question["matches"]:
        text = f"{question['frame']}: the {question['slot']} slot matches. Is that relevant?"
    else:
        text = (f"{question['frame']}: the {question['slot']} slot differs. "
                "May the difference be ignored?")
    while True:
        reply = input(text + " [y/n] ").strip().lower()
        if reply in ("y", "yes", "n", "no"):
            return reply.startswith("y")
_Q_STEP = "replay:replay_step(I, _R), pyterm:py_encode(_R, R)"


class Memory:
    """An episodic memory: events, recall by per-type policies, training.

    Parameters
    ----------
    path : str or Path, optional
        A directory to keep the memory in; without it the memory lives in
        this process only.  A later Memory on the same directory continues
        from it.
    ontology : iterable of paths
        Ontology files of your own (see :class:`pyengine.kb.KnowledgeBase`).
    sync : {"fsync", "flush", "none"}
        How each change is written (see :class:`pyengine.kb.KnowledgeBase`).
    read_only : bool
        Open ``path`` to read only, beside its one writer (see
        :class:`pyengine.kb.KnowledgeBase`): queries, recall and rules; a
        call that would change the memory raises.
    """

    def __init__(self, path: str | os.PathLike[str] | None = None, *,
                 ontology: Sequence[str | os.PathLike[str]] = (), sync: str = "fsync",
                 read_only: bool = False) -> None:
        self.kb = KnowledgeBase(path, ontology=ontology, sync=sync, read_only=read_only)
        self.unmatched_labels: list[dict[str, Any]] = []
        """Labels of the last replay that named a snapshot which made no event."""

    def close(self) -> None:
        """Close the memory (its journal is synced)."""
        self.kb.close()

    def __enter__(self) -> "Memory":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- feeding observations --------------------------------------------

    def load_background(self, scenario: str | os.PathLike[str]) -> None:
        """Add the background knowledge of a scenario file (objects, classes,
        critical states); its snapshots and labels are not replayed."""
        query_once(_Q_BACKGROUND, F0=str(Path(scenario).resolve()))

    def observe(self, time: str, region: str | tuple[float, float],
                atoms: Sequence[Value]) -> Event | None:
        """Feed one snapshot: the robot in ``region`` (a name, or its
        position ``(x, y)`` in the map's metres, grounded to the room of the
        loaded map there) at ``time`` (local ISO 8601) observes ``atoms``
        (Compounds; ``Compound("not", (atom,))`` for one that stopped
        holding).  Returns the event a critical action made, already
        recalled, or ``None``."""
        if isinstance(atoms, (str, bytes)) or not isinstance(atoms, Sequence):
            raise EngineError(f"atoms must be a list of terms, not {type(atoms).__name__}",
                              "type_error")
        for a in atoms:
            if not isinstance(a, (str, Compound)):
                raise EngineError(f"{a!r} is not an atom or a Compound", "type_error", repr(a))
        place: Value = region
        if isinstance(region, tuple):
            place = Compound("at", (float(region[0]), float(region[1])))
        answer = query_once(_Q_OBSERVE, T0=time, R0=to_prolog(place), A0=to_prolog(list(atoms)))
        assert answer is not None
        out = from_prolog(answer["Out"])
        if out == "none":
            return None
        e, critical, kind, rec, lines = out.args
        return Event(str(e), time, str(critical), str(kind), _recall(rec, lines),
                     answer["Out"]["args"][3])

    def label(self, event: Event | str, type: str) -> None:
        """The trainer's label for an event: train the memory with it.

        Given the :class:`Event` that :meth:`observe` returned, the types
        that were recalled for it wrongly are corrected; given an event's
        id, those that match it now."""
        if isinstance(event, Event) and event._term is not None:
            query_once(_Q_LABEL_RECALLED, E0=event.id, L0=type, R0=event._term)
        else:
            query_once(_Q_LABEL, E0=event.id if isinstance(event, Event) else event, L0=type)

    def recall(self, event: Event) -> Recall:
        """What was recalled for ``event`` before its label."""
        return event.recall

    def explain(self, event: Event) -> list[str]:
        """Why the event was recalled as it was: the rules that fired and the
        slots that matched."""
        return list(event.recall.explanation)

    def train(self, event: Event | str, type: str, ask: Any = terminal_asker) -> list[dict[str, Any]]:
        """Train the policy of ``type`` on ``event`` with a person (algorithms
        37 to 39): ``ask(question) -> bool`` answers each question (a dict:
        ``{"question": "same", ...}`` whether they match, ``{"question":
        "relevant", "frame", "slot", "matches"}`` about one slot).  Returns the
        slot questions asked.  Use :func:`terminal_asker` for a person at a
        terminal, a function with scripted answers in tests."""
        answer = query_once(_Q_GENERIC, T0=type)
        if answer is None:
            raise EngineError(f"event type {type!r} does not exist", "existence_error", type)
        eid = event.id if isinstance(event, Event) else event
        if query_once("pyterm:py_decode(E0, _E), episodic:memory_event(_E, _, _, _, _)", E0=eid) is None:
            raise EngineError(f"event {eid!r} does not exist", "existence_error", eid)
        _asker.append(ask)
        _asker_errors.clear()
        try:
            out = query_once(_Q_TRAIN, G0=str(answer["G"]),
                             O0=event.id if isinstance(event, Event) else event)
        except EngineError:
            if _asker_errors:                    # the asker's own exception, not Prolog's
                raise _asker_errors.pop() from None
            raise
        finally:
            _asker.pop()
        assert out is not None
        return [{"frame": q.args[0], "slot": q.args[1], "matches": q.args[2] == "true"}
                for q in from_prolog(out["Qs"])]

    # -- what it has learned ---------------------------------------------

    def rules(self, type: str) -> str:
        """The recall policy of an event type (and of its nested frames) as
        Prolog clauses, with exceptions and cornerstones."""
        answer = query_once(_Q_RULES, T0=type)
        assert answer is not None
        return "\n".join(str(x) for x in answer["Lines"])

    def types(self) -> dict[str, int]:
        """Event types with how many labelled occurrences made them."""
        answer = query_once(_Q_TYPES)
        assert answer is not None
        return {str(p.args[0]): int(p.args[1]) for p in from_prolog(answer["Ts"])}

    def episode_count(self) -> int:
        """How many episodes (events) the memory holds."""
        answer = query_once(_Q_EVENTS)
        assert answer is not None
        return int(answer["N"])

    # -- asking about episodes -------------------------------------------

    def episodes(self, *, type: str | None = None, since: str | None = None,
                 until: str | None = None, weekday: str | None = None,
                 part_of_day: str | None = None, where: str | tuple[float, float] | None = None,
                 about: str | None = None, critical: str | None = None, kind: str | None = None,
                 sequence: str | None = None, order: str = "asc", limit: int | None = None,
                 offset: int = 0) -> list[Episode]:
        """The stored episodes that pass every filter given, in time order.

        Parameters
        ----------
        type : str, optional
            Of this event type or a type below it (an episode's type is its
            label, else the type recalled for it when it was made).
        since, until : str, optional
            Ended at or after ``since`` and before ``until`` (local ISO 8601
            times, or dates ``YYYY-MM-DD``).
        weekday, part_of_day : str, optional
            Ended on this weekday (``monday``) or in this part of the day
            (``morning``, ``afternoon``, ``evening``, ``night``).
        where : str or (float, float), optional
            Started or ended in this room, or in the room of the map at this
            point (metres).
        about : str, optional
            This object or person is an argument of a literal of its action
            or of its intermediate actions.
        critical : str, optional
            Made by a critical state of this class or a class below it.
        kind : {"appears", "resolves"}, optional
            The critical state appeared or was resolved.
        sequence : str, optional
            In the sequence of this episode (linked through connected events).
        order : {"asc", "desc"}
            Oldest first or newest first.
        limit, offset : int, optional
            At most ``limit`` episodes after skipping ``offset``.

        Examples
        --------
        >>> memory.episodes(about="mia", where="kitchen", order="desc", limit=1)  # doctest: +SKIP
        """
        return _episodes.query(type=type, since=since, until=until, weekday=weekday,
                               part_of_day=part_of_day, where=where, about=about,
                               critical=critical, kind=kind, sequence=sequence, order=order,
                               limit=limit, offset=offset)

    def episode(self, episode: Event | Episode | str) -> Episode:
        """The stored episode of an event (or of an episode's id)."""
        return _episodes.episode(_id(episode))

    def retrieve(self, effects: Sequence[Value] = (), *, time: str | None = None,
                 weekday: str | None = None, part_of_day: str | None = None,
                 where: str | tuple[float, float] | None = None, about: str | None = None,
                 limit: int = 3, prohibit: Sequence[Event | Episode | str] = (),
                 before: Event | Episode | str | None = None,
                 after: Event | Episode | str | None = None) -> list[Match]:
        """The stored episodes most like a partial event, best first.

        The cue is what is known: ``effects`` (literals observed to start
        holding, ``Compound("not", (atom,))`` for one that stopped), a
        ``time``, a ``weekday`` or ``part_of_day``, a place ``where``, an
        object ``about``.  Episodes of the types whose recall policy
        matches the cue (recalled as an event would be) come first; within
        them, the graded overlap of the cue with each episode ranks them,
        and ties go to the most recent.  ``prohibit`` names episodes never
        to return; ``before`` and ``after`` bound their end time (a time or
        an episode).  Each :class:`~pyengine.episodes.Match` explains its
        score slot by slot.
        """
        cue = _episodes.cue_terms(effects, time=time, weekday=weekday,
                                  part_of_day=part_of_day, where=where, about=about)
        return _episodes.retrieve(cue, limit=limit, prohibit=[_id(e) for e in prohibit],
                                  before=None if before is None else _id(before),
                                  after=None if after is None else _id(after))

    def next(self, episode: Event | Episode | str, *, within: str = "time") -> str | None:
        """The episode after this one in time (``within="time"``) or in its
        sequence (``within="sequence"``); None after the last."""
        return self._step(episode, within, 1)

    def previous(self, episode: Event | Episode | str, *, within: str = "time") -> str | None:
        """The episode before this one in time or in its sequence; None
        before the first."""
        return self._step(episode, within, -1)

    def _step(self, episode: Event | Episode | str, within: str, step: int) -> str | None:
        eid = _id(episode)
        if within == "time":
            return _episodes.neighbour(eid, step)
        if within != "sequence":
            raise EngineError(f"within must be 'time' or 'sequence', not {within!r}",
                              "domain_error", within)
        seq = _episodes.sequence(eid)
        i = seq.index(eid) + step
        return seq[i] if 0 <= i < len(seq) else None

    def sequence(self, episode: Event | Episode | str) -> list[str]:
        """The episodes of this one's sequence (linked through connected
        events), in time order."""
        return _episodes.sequence(_id(episode))

    def expect(self, event: Event | Episode | str, *, window: int = 100) -> Expectation:
        """What usually follows an event of this one's type: the types of the
        later episodes of past occurrences' sequences (``follows``) and of
        those that resolved their critical state (``resolved_by``), each
        with how many past occurrences it followed and the median delay.
        The past occurrences are the latest ``window`` of the type before
        the event.

        Examples
        --------
        >>> [f.type for f in memory.expect(event).follows]      # doctest: +SKIP
        ['serve_tea']
        """
        return _episodes.expect(_id(event), window)

    # -- forgetting ------------------------------------------------------

    def forget(self, *, type: str | None = None, about: str | None = None,
               before: str | None = None) -> int:
        """Forget, as one transaction, exactly one of:

        ``type``
            an event type: its generic frames and policies; its episodes
            stay, unlabelled.  Returns 1.
        ``about``
            every episode that involves this object or person (an argument
            of its action or intermediate actions), kept nowhere, not even
            as a policy's cornerstone case; the types keep their rules.
        ``before``
            every episode that ended before this local ISO 8601 time; what
            the types learned from them stays (an episode that is a
            cornerstone case is kept as that case).

        Returns how many episodes (or types) were forgotten.

        Examples
        --------
        >>> memory.forget(about="mia")                    # doctest: +SKIP
        4
        """
        given = [(k, v) for k, v in (("type", type), ("about", about), ("before", before))
                 if v is not None]
        if len(given) != 1:
            raise EngineError("forget takes exactly one of type, about or before", "usage")
        kind, value = given[0]
        if kind == "type":
            query_once(_Q_FORGET_TYPE, T0=value)
            return 1
        if kind == "about":
            answer = query_once(_Q_FORGET_ABOUT, O0=value)
        else:
            answer = query_once(_Q_FORGET_BEFORE, T0=value)
        assert answer is not None
        return int(answer["N"])

    # -- scenarios -------------------------------------------------------

    def replay(self, scenario: str | os.PathLike[str]) -> Iterator[dict[str, Any]]:
        """Replay a scenario file, yielding one record per event.

        A record is ``{"time", "event", "recalled", "candidates", "label",
        "critical", "explanation", "expect"}``: the type is recalled before
        the event's label is read (``expect`` is :meth:`expect` of the
        event then, as a dict), and the memory is trained on the label
        afterwards.  The whole file is checked before anything is fed in:
        a malformed one raises an EngineError naming the file and line and
        leaves the memory unchanged.  The replay is one run
        (:meth:`pyengine.kb.KnowledgeBase.run`): if it fails part-way, the
        process dies in it, or the records are not read to the end (the
        generator closed early), the memory is as it was before it.
        """
        self.unmatched_labels = []
        answer = query_once(_Q_READ, F0=str(Path(scenario).resolve()))
        assert answer is not None                 # a refused file changes nothing, not even a run
        try:
            with self.kb.run():
                query_once(_Q_BACKGROUND_OF_REPLAY)
                yield from self._replay_steps(scenario, int(answer["N"]))
        finally:
            query_once("replay:replay_close")

    def _replay_steps(self, scenario: str | os.PathLike[str], steps: int) -> Iterator[dict[str, Any]]:
        pending: dict[str, Any] | None = None
        pending_term: Any = None              # its recall, as Prolog gave it
        for i in range(1, steps + 1):
            step = query_once(_Q_STEP, I=i)
            assert step is not None
            r = from_prolog(step["R"])
            if r.name == "snapshot" and r.args[2] != "none":
                if pending is not None:
                    yield pending
                e, critical, _kind, rec, lines = r.args[2].args
                recall = _recall(rec, lines)
                pending_term = step["R"]["args"][2]["args"][3]
                pending = {"time": str(r.args[0]), "event": str(e), "recalled": recall.type,
                           "candidates": recall.candidates, "label": None,
                           "critical": str(critical), "explanation": recall.explanation,
                           "expect": _episodes.expect(str(e)).as_dict()}
            elif r.name == "label":
                time, label = str(r.args[0]), str(r.args[2])
                if pending is None or pending["time"] != time:
                    log.warning("%s:%s: the label %s at %s names a snapshot that made no event",
                                scenario, r.args[1], label, time)
                    self.unmatched_labels.append({"line": int(r.args[1]), "time": time,
                                                  "label": label})
                    continue
                query_once(_Q_LABEL_RECALLED, E0=pending["event"], L0=label, R0=pending_term)
                pending["label"] = label
                yield pending
                pending = None
        if pending is not None:
            yield pending
