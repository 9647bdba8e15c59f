"""Asking the memory about its episodes: queries, retrieval by cue, navigation, expectations.

The semantics are Prolog's (``prolog/episodes.pl``); this module gives
them typed records.  Use them through :class:`pyengine.memory.Memory`:

>>> with Memory() as memory:                                   # doctest: +SKIP
...     _ = list(memory.replay("friend_visits.pl"))
...     last = memory.episodes(type="jack_visits_monday_morning", order="desc", limit=1)[0]
...     memory.expect(last).follows[0].type
'serve_tea'
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from .bridge import query_once
from .errors import EngineError
from .frames.terms import Compound, Value, format_term, from_prolog, to_prolog

__all__ = ["Episode", "Match", "Slot", "Follower", "Expectation", "query", "episode",
           "retrieve", "neighbour", "sequence", "expect", "query_terms", "cue_terms"]


@dataclass(frozen=True)
class Episode:
    """One stored episode (an event the memory made).

    Attributes
    ----------
    id : str
        The event's name, ``event_N``.
    time : str
        When it ended, local ISO 8601 as observed.
    seconds : float
        The same as seconds (local time read as UTC).
    type : str or None
        Its label, else the type recalled for it when it was made.
    label, recalled : str or None
        The trainer's label and the type recalled, each when there is one.
    critical : str
        The class of the critical state that made it.
    kind : str
        ``appears`` or ``resolves``.
    place, start_place : str or None
        Where it ended and where it started (the robot's room).
    weekday, part_of_day : str
        Of its end time.
    effects : list of Value
        The literals of its action's effects.
    objects : list of str
        The objects and people of its action and intermediate actions.
    connected : list of tuple
        ``(episode, relation)`` for each connected event (the one that made
        the critical state it resolves appear), with their Allen relation.
    """

    id: str
    time: str
    seconds: float
    type: str | None
    label: str | None
    recalled: str | None
    critical: str
    kind: str
    place: str | None
    start_place: str | None
    weekday: str
    part_of_day: str
    effects: list[Value]
    objects: list[str]
    connected: list[tuple[str, str]]

    def as_dict(self) -> dict[str, Any]:
        """The episode as JSON-ready data (literals as Prolog text)."""
        d = dict(self.__dict__)
        d["effects"] = [str(e) for e in self.effects]
        d["connected"] = [list(c) for c in self.connected]
        return d


@dataclass(frozen=True)
class Slot:
    """One item of a cue and how an episode matched it.

    ``item`` is the cue's item as Prolog text (``effect(at_house(jack))``,
    ``weekday(friday)``); ``how`` is ``effect`` (an effect of the
    episode), ``intermediate`` (of its intermediate actions),
    ``like(Literal)`` (the same predicate on objects of the same classes),
    ``same``, ``differs(Value)`` or ``missing``; ``weight`` what it added to
    the score.
    """

    item: str
    how: str
    weight: float


@dataclass(frozen=True)
class Match:
    """An episode a cue retrieved: its score, the type whose policy matched
    the cue (``None`` when none did) and the slots of the match."""

    episode: str
    score: float
    typed: str | None
    slots: list[Slot]

    def as_dict(self) -> dict[str, Any]:
        """The match as JSON-ready data."""
        return {"episode": self.episode, "score": self.score, "typed": self.typed,
                "slots": [s.__dict__ for s in self.slots]}


@dataclass(frozen=True)
class Follower:
    """A type that followed past episodes: in how many (``count``), that share
    of them, and the median delay in seconds."""

    type: str | None
    count: int
    share: float
    delay: float


@dataclass(frozen=True)
class Expectation:
    """What usually follows an episode's type (``episode_expect/2``)."""

    type: str | None
    occurrences: int
    follows: list[Follower]
    resolved_by: list[Follower]

    def as_dict(self) -> dict[str, Any]:
        """The expectation as JSON-ready data."""
        return {"type": self.type, "occurrences": self.occurrences,
                "follows": [f.__dict__ for f in self.follows],
                "resolved_by": [f.__dict__ for f in self.resolved_by]}


_Q_QUERY = "pyterm:py_decode(Q0, _Q), episodes:episode_records(_Q, _Rs), pyterm:py_encode(_Rs, Rs)"
_Q_EPISODE = ("pyterm:py_decode(E0, _E), episodes:episode(_E, _R), pyterm:py_encode(_R, R)")
_Q_RETRIEVE = ("pyterm:py_decode(C0, _C), pyterm:py_decode(O0, _O), "
               "episodes:episodes_retrieve(_C, _O, _Ms), pyterm:py_encode(_Ms, Ms)")
_Q_NEXT = "pyterm:py_decode(E0, _E), episodes:episode_next(_E, N)"
_Q_PREVIOUS = "pyterm:py_decode(E0, _E), episodes:episode_previous(_E, N)"
_Q_SEQUENCE = "pyterm:py_decode(E0, _E), episodes:episode_sequence(_E, Es)"
_Q_EXPECT = ("pyterm:py_decode(E0, _E), pyterm:py_decode(O0, _O), "
             "episodes:episode_expect(_E, _O, _X), pyterm:py_encode(_X, X)")

_FILTERS = ("type", "since", "until", "weekday", "part_of_day", "where", "about",
            "critical", "kind", "sequence", "order", "limit", "offset")


def _none(x: Any) -> Any:
    return None if x == "none" else x


def _place_term(place: str | tuple[float, float]) -> Value:
    if isinstance(place, tuple):
        return Compound("at", (float(place[0]), float(place[1])))
    return place


def query_terms(**filters: Any) -> list[Compound]:
    """The Prolog query (a list of filter terms) for keyword filters; a
    filter given as None is left out."""
    terms = []
    for name, value in filters.items():
        if name not in _FILTERS:
            raise EngineError(f"{name!r} is no filter of an episode query (filters: "
                              f"{', '.join(_FILTERS)})", "domain_error", name)
        if value is None:
            continue
        if name == "where":
            value = _place_term(value)
        terms.append(Compound(name, (value,)))
    return terms


def _episode(d: dict[str, Any]) -> Episode:
    return Episode(
        id=str(d["id"]), time=str(d["time"]), seconds=float(d["seconds"]),
        type=_none(d["type"]), label=_none(d["label"]), recalled=_none(d["recalled"]),
        critical=str(d["critical"]), kind=str(d["kind"]), place=_none(d["place"]),
        start_place=_none(d["start_place"]), weekday=str(d["weekday"]),
        part_of_day=str(d["part_of_day"]), effects=[from_prolog(e) for e in d["effects"]],
        objects=[str(o) for o in d["objects"]],
        connected=[(str(c.args[0]), str(c.args[1])) for c in map(from_prolog, d["connected"])])


def query(**filters: Any) -> list[Episode]:
    """The episodes that pass every filter, in time order (see
    :meth:`pyengine.memory.Memory.episodes`)."""
    answer = query_once(_Q_QUERY, Q0=to_prolog(query_terms(**filters)))
    assert answer is not None
    return [_episode(d) for d in answer["Rs"]]


def episode(eid: str) -> Episode:
    """The episode named ``eid``."""
    answer = query_once(_Q_EPISODE, E0=eid)
    if answer is None:
        raise EngineError(f"episode {eid!r} does not exist", "existence_error", eid)
    return _episode(answer["R"])


def cue_terms(effects: Sequence[Value] = (), time: str | None = None,
              weekday: str | None = None, part_of_day: str | None = None,
              where: str | tuple[float, float] | None = None,
              about: str | None = None) -> list[Compound]:
    """The Prolog cue (a list of items) of a partial event."""
    if isinstance(effects, (str, bytes)) or not isinstance(effects, Sequence):
        raise EngineError(f"effects must be a list of terms, not {type(effects).__name__}",
                          "type_error")
    items: list[Compound] = []
    if effects:
        items.append(Compound("effects", (list(effects),)))
    for name, value in (("time", time), ("weekday", weekday), ("part_of_day", part_of_day),
                        ("about", about)):
        if value is not None:
            items.append(Compound(name, (value,)))
    if where is not None:
        items.append(Compound("where", (_place_term(where),)))
    return items


def _slot(t: Compound) -> Slot:
    item, how, weight = t.args
    return Slot(item=format_term(item), how=format_term(how), weight=round(float(weight), 3))


def retrieve(cue: list[Compound], *, limit: int = 3, prohibit: Sequence[str] = (),
             before: str | None = None, after: str | None = None,
             strategy: str = "auto") -> list[Match]:
    """The episodes most like a cue, best first (``episodes_retrieve/3``;
    ``strategy`` is how candidates are visited, the matches are the same)."""
    options: list[Compound] = [Compound("limit", (limit,)),
                               Compound("prohibit", (list(prohibit),)),
                               Compound("strategy", (strategy,))]
    if before is not None:
        options.append(Compound("before", (before,)))
    if after is not None:
        options.append(Compound("after", (after,)))
    answer = query_once(_Q_RETRIEVE, C0=to_prolog(cue), O0=to_prolog(options))
    assert answer is not None
    matches = []
    for m in map(from_prolog, answer["Ms"]):
        e, score, typed, slots = m.args
        matches.append(Match(episode=str(e), score=float(score), typed=_none(str(typed)),
                             slots=[_slot(s) for s in slots]))
    return matches


def neighbour(eid: str, step: int) -> str | None:
    """The episode after (``step`` 1) or before (-1) ``eid`` in time, or None."""
    answer = query_once(_Q_NEXT if step > 0 else _Q_PREVIOUS, E0=eid)
    return None if answer is None else str(answer["N"])


def sequence(eid: str) -> list[str]:
    """The episodes of ``eid``'s sequence, in time order."""
    answer = query_once(_Q_SEQUENCE, E0=eid)
    assert answer is not None
    return [str(e) for e in answer["Es"]]


def _followers(fs: list[dict[str, Any]]) -> list[Follower]:
    return [Follower(type=_none(str(f["type"])), count=int(f["count"]),
                     share=float(f["share"]), delay=float(f["delay"])) for f in fs]


def expect(eid: str, window: int = 100) -> Expectation:
    """What usually follows ``eid``'s type, from its latest ``window`` past
    occurrences (``episode_expect/3``)."""
    answer = query_once(_Q_EXPECT, E0=eid, O0=to_prolog([Compound("window", (window,))]))
    assert answer is not None
    x = answer["X"]
    return Expectation(type=_none(str(x["type"])), occurrences=int(x["occurrences"]),
                       follows=_followers(x["follows"]), resolved_by=_followers(x["resolved_by"]))
