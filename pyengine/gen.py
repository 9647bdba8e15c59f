"""Seeded, reproducible generators of scenario files and of long household lives.

A scenario file (``../shared/scenarios/FORMAT.md``) is Prolog text, one
clause a line: background clauses (regions, objects, classes, critical
states), then ``snapshot(Time, Region, Atoms)`` and ``label(Time, Type)``
in non-decreasing time order.  This module writes such files and reads
them back with a small tokenizer and term reader of its own (never
through Prolog), so that a generator can check what it makes:

- :func:`add_clutter` adds random moves of clutter objects onto furniture
  to every snapshot of an existing file and keeps everything else
  byte-identical;
- :func:`two_friends` makes a timeline where two friends visit on the same
  weekday, part of day and room, so that only the person tells their
  visits apart;
- :func:`household_life` yields the steps of a long household life
  incrementally (100,000 events fit in memory), with event types that grow
  with the number of events; :func:`household_background` and
  :func:`write_background` give its background as a file for
  :meth:`pyengine.memory.Memory.load_background`;
- :class:`World` applies snapshots with the semantics of FORMAT.md and
  reports which critical states appeared or were resolved; the generators
  use it to guarantee that every labelled snapshot makes exactly one
  critical change and no other snapshot makes any.

The same seed gives the same text, byte for byte.

Examples
--------
>>> text = two_friends(seed=1, weeks=3)
>>> text.count("label(") >= 6
True
>>> steps = household_life(seed=1, events=50)
>>> kind, clauses = next(steps)
>>> kind
'background'
"""
from __future__ import annotations

import bisect
import datetime as _dt
import os
import random
import re
from collections import Counter
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Union

from .frames.terms import Compound, Value, format_term

__all__ = [
    "Var", "PString", "Clause", "parse_term", "parse_clauses", "format_clause",
    "World", "Change", "add_clutter", "two_friends", "household_life",
    "household_background", "write_background", "write_scenario", "Step",
    "CLUTTER_CLASSES", "FURNITURE",
]

Step = Union[tuple[str, list[str]], tuple[str, str, str, list[Compound]], tuple[str, str, str]]
"""A step of :func:`household_life`: ``("background", clauses)``, then
``("snapshot", iso_time, region, atoms)`` and ``("label", iso_time, type)``."""

CLUTTER_CLASSES: tuple[str, ...] = (
    "remote", "book", "magazine", "keys", "phone", "plant", "lamp", "pen",
    "newspaper", "charger", "cushion", "toy")
"""Classes of the objects that :func:`add_clutter` moves about."""

FURNITURE: tuple[str, ...] = (
    "bookshelf", "desk", "sofa", "coffee_table", "kitchen_table", "dining_table",
    "nightstand", "shelf", "sideboard", "armchair", "hall_table", "dresser")
"""Object names taken as furniture places even when their class is not
declared below ``furniture``."""


# ---------------------------------------------------------------------------
# Reading Prolog text: a tokenizer and an operator-precedence term reader
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Var:
    """A Prolog variable in a parsed term (``_`` is anonymous)."""

    name: str

    def __str__(self) -> str:
        return self.name


class PString(str):
    """A Prolog string (``"..."``), told apart from an atom (a plain ``str``)."""


@dataclass(frozen=True)
class _Tok:
    kind: str          # name, var, num, qatom, str, punct, sym, end
    text: str          # the value (unquoted for qatom/str)
    start: int
    end: int
    layout_before: bool  # whitespace or a comment just before it


_NAME = re.compile(r"[a-z][A-Za-z0-9_]*")
_VARIABLE = re.compile(r"[A-Z_][A-Za-z0-9_]*")
_NUMBER = re.compile(r"\d+(\.\d+([eE][+-]?\d+)?)?")
_HEX_ESCAPE = re.compile(r"x([0-9a-fA-F]+)\\?")
_OCTAL_ESCAPE = re.compile(r"([0-7]+)\\?")
_SYMBOL_CHARS = set("+-*/\\^<>=~:.?@#&$")
_ESCAPES = {"n": "\n", "t": "\t", "\\": "\\", "'": "'", '"': '"', "`": "`",
            "a": "\a", "b": "\b", "f": "\f", "v": "\v", "r": "\r", "e": "\x1b",
            "s": " "}


class ParseError(ValueError):
    """Text that is not a term this reader understands (with its offset)."""


def _read_quoted(text: str, i: int, quote: str) -> tuple[str, int]:
    """Read a quoted item starting at ``text[i] == quote``; (value, end)."""
    out: list[str] = []
    j = i + 1
    n = len(text)
    while j < n:
        c = text[j]
        if c == quote:
            if j + 1 < n and text[j + 1] == quote:
                out.append(quote)
                j += 2
                continue
            return "".join(out), j + 1
        if c == "\\":
            if j + 1 >= n:
                break
            e = text[j + 1]
            if e == "\n":                       # continuation line
                j += 2
                continue
            if e in _ESCAPES:
                out.append(_ESCAPES[e])
                j += 2
                continue
            m = _HEX_ESCAPE.match(text, j + 1)
            if m:
                out.append(chr(int(m.group(1), 16)))
                j = m.end()
                continue
            m = _OCTAL_ESCAPE.match(text, j + 1)
            if m:
                out.append(chr(int(m.group(1), 8)))
                j = m.end()
                continue
            raise ParseError(f"unknown escape \\{e} at offset {j}")
        out.append(c)
        j += 1
    raise ParseError(f"unterminated quoted item at offset {i}")


def _tokens(text: str) -> Iterator[_Tok]:
    """Tokens of Prolog text; a clause-ending full stop is kind ``end``."""
    i, n = 0, len(text)
    layout = True
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
            layout = True
            continue
        if c == "%":
            j = text.find("\n", i)
            i = n if j < 0 else j + 1
            layout = True
            continue
        if c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ParseError(f"unterminated comment at offset {i}")
            i = j + 2
            layout = True
            continue
        start = i
        if c.isalpha() and c.islower():
            m = _NAME.match(text, i)
            assert m
            i = m.end()
            yield _Tok("name", m.group(), start, i, layout)
        elif c.isupper() or c == "_":
            m = _VARIABLE.match(text, i)
            assert m
            i = m.end()
            yield _Tok("var", m.group(), start, i, layout)
        elif c.isdigit():
            m = _NUMBER.match(text, i)
            assert m
            i = m.end()
            yield _Tok("num", m.group(), start, i, layout)
        elif c == "'":
            value, i = _read_quoted(text, i, "'")
            yield _Tok("qatom", value, start, i, layout)
        elif c == '"':
            value, i = _read_quoted(text, i, '"')
            yield _Tok("str", value, start, i, layout)
        elif c in "()[]{},|":
            i += 1
            yield _Tok("punct", c, start, i, layout)
        elif c == "!" or c == ";":
            i += 1
            yield _Tok("name", c, start, i, layout)
        elif c in _SYMBOL_CHARS:
            if c == "." and (i + 1 >= n or text[i + 1].isspace() or text[i + 1] == "%"):
                i += 1
                yield _Tok("end", ".", start, i, layout)
            else:
                j = i
                while j < n and text[j] in _SYMBOL_CHARS:
                    j += 1
                i = j
                yield _Tok("sym", text[start:j], start, i, layout)
        else:
            raise ParseError(f"unexpected character {c!r} at offset {i}")
        layout = False


# (priority, type) of the operators this reader knows
_INFIX: dict[str, tuple[int, str]] = {
    ":-": (1200, "xfx"), "-->": (1200, "xfx"), ";": (1100, "xfy"), "|": (1100, "xfy"),
    "->": (1050, "xfy"), ",": (1000, "xfy"),
    "=": (700, "xfx"), "\\=": (700, "xfx"), "==": (700, "xfx"), "\\==": (700, "xfx"),
    "=..": (700, "xfx"), "is": (700, "xfx"), "<": (700, "xfx"), ">": (700, "xfx"),
    "=<": (700, "xfx"), ">=": (700, "xfx"), "=:=": (700, "xfx"), "=\\=": (700, "xfx"),
    "@<": (700, "xfx"), "@>": (700, "xfx"), "=@=": (700, "xfx"),
    ":": (200, "xfy"), "+": (500, "yfx"), "-": (500, "yfx"), "*": (400, "yfx"),
    "/": (400, "yfx"), "//": (400, "yfx"), "mod": (400, "yfx"), "^": (200, "xfy"),
}
_PREFIX: dict[str, tuple[int, str]] = {
    ":-": (1200, "fx"), "\\+": (900, "fy"), "-": (200, "fy"), "+": (200, "fy"),
    "\\": (200, "fy"),
}


class _Reader:
    def __init__(self, toks: list[_Tok]) -> None:
        self.toks = toks
        self.i = 0

    def peek(self) -> _Tok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def next(self) -> _Tok:
        t = self.peek()
        if t is None:
            raise ParseError("unexpected end of clause")
        self.i += 1
        return t

    def expect(self, text: str) -> None:
        t = self.next()
        if t.text != text or t.kind not in ("punct", "end"):
            raise ParseError(f"expected {text!r} at offset {t.start}, found {t.text!r}")

    def term(self, max_prec: int) -> Value:
        left, left_prec = self.primary(max_prec)
        while True:
            t = self.peek()
            if t is None or t.kind == "end":
                break
            name = t.text if t.kind in ("name", "sym") or (t.kind == "punct" and t.text in ",|") else None
            if name is None or name not in _INFIX:
                break
            prec, typ = _INFIX[name]
            if prec > max_prec:
                break
            lmax = prec if typ == "yfx" else prec - 1
            if left_prec > lmax:
                break
            self.i += 1
            rmax = prec if typ == "xfy" else prec - 1
            right = self.term(rmax)
            left, left_prec = Compound(name, (left, right)), prec
        return left

    def args(self) -> list[Value]:
        return self.items(")", "',' or ')'")[0]

    def items(self, closers: str, expected: str) -> tuple[list[Value], str]:
        """Comma-separated arguments up to one of ``closers``: the terms and the closer."""
        out = [self.term(999)]
        while True:
            t = self.next()
            if t.kind == "punct" and t.text == ",":
                out.append(self.term(999))
            elif t.kind == "punct" and t.text in closers:
                return out, t.text
            else:
                raise ParseError(f"expected {expected} at offset {t.start}")

    def primary(self, max_prec: int) -> tuple[Value, int]:
        t = self.next()
        nxt = self.peek()
        functional = (nxt is not None and nxt.kind == "punct" and nxt.text == "("
                      and not nxt.layout_before)
        if t.kind == "num":
            return (float(t.text) if "." in t.text else int(t.text)), 0
        if t.kind == "var":
            return Var(t.text), 0
        if t.kind == "str":
            return PString(t.text), 0
        if t.kind == "punct" and t.text == "(":
            v = self.term(1200)
            self.expect(")")
            return v, 0
        if t.kind == "punct" and t.text == "[":
            n = self.peek()
            if n is not None and n.kind == "punct" and n.text == "]":
                self.i += 1
                return "[]", 0
            items, closer = self.items("]|", "',', '|' or ']'")
            if closer == "]":
                return items, 0
            tail = self.term(999)
            self.expect("]")
            if tail == "[]":
                return items, 0
            return Compound("'[|]'", (items, tail)), 0   # partial list, kept opaque
        if t.kind == "punct" and t.text == "{":
            v = self.term(1200)
            self.expect("}")
            return Compound("{}", (v,)), 0
        if t.kind in ("name", "qatom", "sym"):
            name = t.text
            if functional:
                self.i += 1
                return Compound(name, tuple(self.args())), 0
            if t.kind != "qatom" and name in _PREFIX and nxt is not None and not (
                    nxt.kind in ("end",) or (nxt.kind == "punct" and nxt.text in ",)|]}")
                    or (nxt.kind in ("name", "sym") and nxt.text in _INFIX and nxt.text not in _PREFIX)):
                if name == "-" and nxt.kind == "num" and not nxt.layout_before:
                    self.i += 1
                    return -(float(nxt.text) if "." in nxt.text else int(nxt.text)), 0
                prec, typ = _PREFIX[name]
                if prec > max_prec:
                    prec = 999
                arg = self.term(prec if typ == "fy" else prec - 1)
                return Compound(name, (arg,)), prec
            prec = max(_INFIX.get(name, (0, ""))[0], _PREFIX.get(name, (0, ""))[0])
            return name, (prec if t.kind != "qatom" and prec <= max_prec else 0)
        raise ParseError(f"unexpected {t.text!r} at offset {t.start}")


@dataclass(frozen=True)
class Clause:
    """One clause of a file: its term, where it is and its tokens' spans.

    Attributes
    ----------
    term : Value
        The clause as Python values (:class:`Compound`, ``str`` atoms,
        :class:`PString`, :class:`Var`, numbers, lists).
    start, end : int
        Character offsets of the clause's first token and just after its
        full stop.
    line : int
        The 1-based line of its first token.
    close_list : int or None
        For ``snapshot/3``, the offset of the ``]`` closing its atom list.
    """

    term: Value
    start: int
    end: int
    line: int
    close_list: int | None = None


def parse_term(text: str) -> Value:
    """Read one term (without a full stop) from ``text``.

    Examples
    --------
    >>> parse_term("on(cup_1, 'Kitchen table')")
    Compound(name='on', args=('cup_1', 'Kitchen table'))
    """
    toks = list(_tokens(text))
    r = _Reader(toks)
    v = r.term(1200)
    if r.peek() is not None:
        raise ParseError(f"text after the term at offset {r.peek().start}")  # type: ignore[union-attr]
    return v


def parse_clauses(text: str) -> list[Clause]:
    """Read every clause of a Prolog text (a scenario file).

    Raises
    ------
    ParseError
        On text this reader does not understand, with the line.
    """
    toks = list(_tokens(text))
    clauses: list[Clause] = []
    newlines = [m.start() for m in re.finditer("\n", text)]

    def line_of(offset: int) -> int:
        return bisect.bisect_left(newlines, offset) + 1

    i = 0
    while i < len(toks):
        j = i
        while j < len(toks) and toks[j].kind != "end":
            j += 1
        if j == len(toks):
            raise ParseError(f"line {line_of(toks[i].start)}: clause without a full stop")
        body = toks[i:j]
        try:
            r = _Reader(body)
            term = r.term(1200)
            if r.peek() is not None:
                raise ParseError(f"operator expected at offset {r.peek().start}")  # type: ignore[union-attr]
        except ParseError as err:
            raise ParseError(f"line {line_of(toks[i].start)}: {err}") from None
        close = None
        if (isinstance(term, Compound) and term.name == "snapshot" and len(term.args) == 3
                and len(body) >= 2 and body[-1].text == ")" and body[-2].text == "]"):
            close = body[-2].start
        clauses.append(Clause(term, toks[i].start, toks[j].end, line_of(toks[i].start), close))
        i = j + 1
    return clauses


def _fmt(value: Value) -> str:
    """Write a value as Prolog text (writeq quoting, ``, `` between arguments)."""
    if isinstance(value, Var):
        return value.name
    if isinstance(value, PString):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(value, Compound):
        if value.name in ("\\+",) and len(value.args) == 1:
            return f"\\+ {_fmt(value.args[0])}"
        if value.name == "/" and len(value.args) == 2:
            return f"{_fmt(value.args[0])}/{_fmt(value.args[1])}"
        return f"{format_term(value.name)}({', '.join(_fmt(a) for a in value.args)})"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    return format_term(value)


def format_clause(value: Value) -> str:
    """A clause as one line of a scenario file (with its full stop).

    Examples
    --------
    >>> format_clause(Compound("object", ("it's", "cup")))
    "object('it\\\\'s', cup)."
    """
    return _fmt(value) + "."


# ---------------------------------------------------------------------------
# The world of FORMAT.md, to check what the generators make
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Change:
    """What one snapshot did to a :class:`World`.

    Attributes
    ----------
    preconditions, effects : list of Compound
        The action as FORMAT.md defines it (``not(P)`` for an atom that
        started or stopped holding); both empty when nothing changed.
    appeared, resolved : set of (str, Compound)
        Critical-state bindings (class, atom) that started and stopped
        holding.
    """

    preconditions: list[Compound]
    effects: list[Compound]
    appeared: set[tuple[str, Compound]] = field(default_factory=set)
    resolved: set[tuple[str, Compound]] = field(default_factory=set)

    @property
    def critical(self) -> bool:
        """Whether the snapshot made or resolved a critical state."""
        return bool(self.appeared or self.resolved)


def _unify(pattern: Value, term: Value, env: dict[str, Value]) -> dict[str, Value] | None:
    """Match a pattern (with :class:`Var`) against a ground term."""
    if isinstance(pattern, Var):
        if pattern.name.startswith("_"):
            return env
        if pattern.name in env:
            return env if env[pattern.name] == term else None
        out = dict(env)
        out[pattern.name] = term
        return out
    if isinstance(pattern, Compound):
        if not (isinstance(term, Compound) and term.name == pattern.name
                and len(term.args) == len(pattern.args)):
            return None
        for p, t in zip(pattern.args, term.args):
            env2 = _unify(p, t, env)
            if env2 is None:
                return None
            env = env2
        return env
    if isinstance(pattern, list):
        if not (isinstance(term, list) and len(term) == len(pattern)):
            return None
        for p, t in zip(pattern, term):
            env2 = _unify(p, t, env)
            if env2 is None:
                return None
            env = env2
        return env
    return env if pattern == term else None


def _functor(t: Value) -> tuple[str, int]:
    if isinstance(t, Compound):
        return t.name, len(t.args)
    return str(t), 0


class World:
    """The world of FORMAT.md: atoms held, applied one snapshot at a time.

    An observed atom replaces the held atom with the same name, arity and
    primary argument; ``not(A)`` removes ``A``.  The critical-state
    bindings of the world before and after each snapshot tell which
    states appeared and which were resolved (the engine's
    ``world_observe/4`` and ``checkIsCritical``).

    Parameters
    ----------
    clauses : iterable of Value
        Background clause terms (``object/2``, ``subclass/2``,
        ``critical_state/3``, ``primary_argument/2``; others are ignored).
    """

    def __init__(self, clauses: Iterable[Value]) -> None:
        self.classes: dict[str, str] = {}
        self.parents: dict[str, list[str]] = {}
        self.states: list[tuple[str, Compound, list[Value]]] = []
        self.primary: dict[tuple[str, int], int] = {}
        for c in clauses:
            if not isinstance(c, Compound):
                continue
            if c.name == "object" and len(c.args) == 2:
                self.classes.setdefault(str(c.args[0]), str(c.args[1]))
            elif c.name == "subclass" and len(c.args) == 2:
                self.parents.setdefault(str(c.args[0]), []).append(str(c.args[1]))
            elif c.name == "critical_state" and len(c.args) == 3:
                conds = c.args[2] if isinstance(c.args[2], list) else []
                self.states.append((str(c.args[0]), c.args[1], list(conds)))
            elif (c.name == "primary_argument" and len(c.args) == 2
                  and isinstance(c.args[0], Compound) and c.args[0].name == "/"):
                self.primary[(str(c.args[0].args[0]), int(c.args[0].args[1]))] = int(c.args[1])
        self._held: dict[tuple[Any, ...], Compound] = {}
        self._by_functor: dict[tuple[str, int], set[Compound]] = {}
        self._bindings: set[tuple[str, Compound]] = set()

    @classmethod
    def from_text(cls, text: str) -> "World":
        """A world with the background of a scenario file's text."""
        return cls(c.term for c in parse_clauses(text))

    # -- classes -----------------------------------------------------------

    def class_of(self, obj: str) -> str:
        """An object's class (an undeclared name is its own class)."""
        return self.classes.get(obj, obj)

    def ancestors(self, cls: str) -> set[str]:
        """A class and every class above it."""
        seen = {cls}
        todo = [cls]
        while todo:
            for p in self.parents.get(todo.pop(), []):
                if p not in seen:
                    seen.add(p)
                    todo.append(p)
        return seen

    def isa(self, obj: str, cls: str) -> bool:
        """An object (or class) is ``cls`` or below it; everything isa ``thing``."""
        return cls == "thing" or cls in self.ancestors(self.class_of(obj))

    # -- atoms ---------------------------------------------------------------

    def _key(self, atom: Compound) -> tuple[Any, ...]:
        name, arity = _functor(atom)
        if arity == 0:
            return (name, 0, None)
        return (name, arity, atom.args[self.primary.get((name, arity), 1) - 1])

    @property
    def atoms(self) -> set[Compound]:
        """The atoms held now."""
        return set(self._held.values())

    def holds(self, atom: Compound) -> bool:
        """Whether ``atom`` is held."""
        return self._held.get(self._key(atom)) == atom

    def _solve(self, conds: Sequence[Value], env: dict[str, Value]) -> Iterator[dict[str, Value]]:
        if not conds:
            yield env
            return
        c, rest = conds[0], conds[1:]
        if isinstance(c, Compound) and c.name == "isa" and len(c.args) == 2:
            v = c.args[0]
            obj = env.get(v.name) if isinstance(v, Var) else v
            if obj is not None and self.isa(str(obj), str(c.args[1])):
                yield from self._solve(rest, env)
            return
        if isinstance(c, Compound) and c.name == "\\+" and len(c.args) == 1:
            if next(self._solve([c.args[0]], env), None) is None:
                yield from self._solve(rest, env)
            return
        for atom in list(self._by_functor.get(_functor(c), ())):
            env2 = _unify(c, atom, env)
            if env2 is not None:
                yield from self._solve(rest, env2)

    def bindings(self) -> set[tuple[str, Compound]]:
        """The critical-state bindings (class, atom) of the world now."""
        out: set[tuple[str, Compound]] = set()
        for cls, pattern, conds in self.states:
            for atom in self._by_functor.get(_functor(pattern), ()):
                env = _unify(pattern, atom, {})
                if env is not None and next(self._solve(conds, env), None) is not None:
                    out.add((cls, atom))
        return out

    def apply(self, atoms: Iterable[Compound]) -> Change:
        """Apply one snapshot's observed atoms; what it changed."""
        before = dict(self._held)
        for a in atoms:
            if isinstance(a, Compound) and a.name == "not" and len(a.args) == 1:
                p = a.args[0]
                k = self._key(p)
                if self._held.get(k) == p:
                    del self._held[k]
            else:
                self._held[self._key(a)] = a
        w0, w1 = set(before.values()), set(self._held.values())
        started, stopped = w1 - w0, w0 - w1
        if not started and not stopped:
            return Change([], [])
        for a in stopped:
            self._by_functor[_functor(a)].discard(a)
        for a in started:
            self._by_functor.setdefault(_functor(a), set()).add(a)
        b0, b1 = self._bindings, self.bindings()
        self._bindings = b1
        neg = lambda p: Compound("not", (p,))  # noqa: E731
        pre = sorted([neg(p) for p in started] + list(stopped), key=_fmt)
        eff = sorted(list(started) + [neg(p) for p in stopped], key=_fmt)
        return Change(pre, eff, b1 - b0, b0 - b1)


# ---------------------------------------------------------------------------
# add_clutter
# ---------------------------------------------------------------------------

def _constants(value: Value, out: set[str]) -> None:
    if isinstance(value, Compound):
        for a in value.args:
            _constants(a, out)
    elif isinstance(value, list):
        for a in value:
            _constants(a, out)
    elif isinstance(value, str) and not isinstance(value, PString):
        out.add(value)


def _literals(value: Value) -> Iterator[Compound]:
    """The atoms of a critical state's pattern and conditions (``\\+`` unwrapped)."""
    if isinstance(value, Compound):
        if value.name == "\\+" and len(value.args) == 1:
            yield from _literals(value.args[0])
        else:
            yield value


def _clutter_is_safe(world: World, obj: str, place: str) -> bool:
    """Whether ``on(obj, place)`` (or its removal) can take part in no
    critical state of the world's background: every critical-state literal
    ``on(A, B)`` either does not unify with it, or constrains ``A`` to a
    class that ``obj`` is not of."""
    target = Compound("on", (obj, place))
    for _cls, pattern, conds in world.states:
        isa = [(c.args[0], str(c.args[1])) for c in conds
               if isinstance(c, Compound) and c.name == "isa" and len(c.args) == 2]
        for lit in [*_literals(pattern), *(lt for c in conds for lt in _literals(c))]:
            if lit.name == "isa" or _functor(lit) != ("on", 2):
                continue
            if _unify(lit, target, {}) is None:
                continue
            first = lit.args[0]
            if isinstance(first, Var) and any(v == first and not world.isa(obj, c)
                                              for v, c in isa):
                continue
            return False
    return True


def add_clutter(text: str, seed: int, moves: int = 2) -> str:
    """Add ``moves`` random clutter moves to every snapshot of a scenario.

    A clutter move is an atom ``on(Object, Place)`` appended to a
    snapshot's atom list: ``Object`` is a clutter object (a remote, a book,
    a magazine, keys, a phone, a plant, a lamp, a pen, ...: the classes of
    :data:`CLUTTER_CLASSES`) and ``Place`` a piece of furniture declared as
    an object (its class below ``furniture``, or one of the names of
    :data:`FURNITURE`), never ``floor``.  Each move puts its object
    somewhere other than where clutter last put it, and the ``moves``
    objects of one snapshot are distinct.

    Clutter never creates or resolves a critical state: only objects that
    no snapshot of the file mentions are moved (an object the scenario
    moves itself is left alone), people, glasses and fruit are never
    clutter, and a move is refused for an object and place whose ``on/2``
    atom could take part in any ``critical_state`` of the file.  Declared
    objects of clutter classes that no snapshot mentions are used first;
    new ones (``remote_2``, ``book_2``, ... the first free index of each
    class) are declared with ``object/2`` lines after the file's last
    ``object/2`` clause (or before the first snapshot).

    Everything else, comments and layout included, is kept byte for byte.

    Parameters
    ----------
    text : str
        The scenario file's text (one clause a line, as in
        ``../shared/scenarios``).
    seed : int
        The seed: the same text and seed give the same result.
    moves : int
        Clutter atoms added to each snapshot (0 returns ``text``).

    Returns
    -------
    str
        The scenario with clutter.

    Raises
    ------
    ValueError
        If the file declares no furniture place, or ``moves`` is negative.
    ParseError
        If the text is not Prolog this module can read.
    """
    if moves < 0:
        raise ValueError("moves must be 0 or more")
    clauses = parse_clauses(text)
    if moves == 0:
        return text
    world = World(c.term for c in clauses)
    snapshots = [c for c in clauses if isinstance(c.term, Compound) and c.term.name == "snapshot"
                 and len(c.term.args) == 3]
    mentioned: set[str] = set()
    for c in snapshots:
        _constants(c.term.args[2], mentioned)
    declared = list(world.classes)
    forbidden = {"person", "glass", "fruit", "floor"}

    def usable(obj: str) -> bool:
        return (obj not in mentioned and obj != "floor"
                and not any(world.isa(obj, f) for f in forbidden))

    places = [o for o in declared if o != "floor"
              and (world.isa(o, "furniture") or o in FURNITURE)
              and not any(world.isa(o, f) for f in forbidden - {"floor"})]
    if not places:
        raise ValueError("the scenario declares no furniture to put clutter on")
    pool_size = max(8, 2 * moves)
    pool = [o for o in declared if world.class_of(o) in CLUTTER_CLASSES and usable(o)]
    new_objects: list[tuple[str, str]] = []
    taken = set(declared) | mentioned
    index = {cls: 1 for cls in CLUTTER_CLASSES}
    k = 0
    while len(pool) < pool_size:
        cls = CLUTTER_CLASSES[k % len(CLUTTER_CLASSES)]
        k += 1
        while f"{cls}_{index[cls]}" in taken:
            index[cls] += 1
        name = f"{cls}_{index[cls]}"
        taken.add(name)
        world.classes[name] = cls
        pool.append(name)
        new_objects.append((name, cls))
    allowed = {o: [p for p in places if _clutter_is_safe(world, o, p)] for o in pool}
    pool = [o for o in pool if allowed[o]]
    if len(pool) < moves:
        raise ValueError("too few clutter objects can be moved safely in this scenario")
    new_objects = [(n, c) for n, c in new_objects if n in set(pool)]

    rng = random.Random(seed)
    where: dict[str, str] = {}
    inserts: list[tuple[int, str]] = []
    for c in snapshots:
        if c.close_list is None:
            raise ParseError(f"line {c.line}: a snapshot whose atoms are not a list")
        chosen = rng.sample(pool, moves)
        atoms = []
        for o in chosen:
            options = [p for p in allowed[o] if p != where.get(o)] or allowed[o]
            p = rng.choice(options)
            where[o] = p
            atoms.append(_fmt(Compound("on", (o, p))))
        existing = c.term.args[2]
        sep = ", " if isinstance(existing, list) and existing else ""
        inserts.append((c.close_list, sep + ", ".join(atoms)))
    if new_objects:
        objs = [c for c in clauses if isinstance(c.term, Compound) and c.term.name == "object"]
        decl = "".join(format_clause(Compound("object", (n, cl))) + "\n" for n, cl in new_objects)
        if objs:
            nl = text.find("\n", objs[-1].end)
            at = len(text) if nl < 0 else nl + 1
            if nl < 0:
                decl = "\n" + decl
        else:
            first = snapshots[0].start if snapshots else len(text)
            at = text.rfind("\n", 0, first) + 1
        inserts.append((at, decl))
    out = text
    for pos, s in sorted(inserts, key=lambda x: x[0], reverse=True):
        out = out[:pos] + s + out[pos:]
    return out


# ---------------------------------------------------------------------------
# Shared background (that of ../shared/scenarios/friend_visits.pl)
# ---------------------------------------------------------------------------

_REGIONS = ("kitchen", "living_room", "dining_room", "hallway", "bedroom", "bathroom", "office")

_BASE_OBJECTS: tuple[tuple[str, str], ...] = (
    ("robot", "robot"), ("anna", "occupant"), ("ben", "occupant"), ("jack", "friend"),
    ("mia", "friend"), ("floor", "floor"), ("bin", "bin"), ("brush", "brush"), ("mop", "mop"),
    ("fridge", "fridge"), ("kettle", "kettle"), ("sofa", "sofa"), ("tv", "television"),
    ("bookshelf", "bookshelf"), ("fruit_bowl", "bowl"), ("sink", "sink"), ("desk", "desk"),
    ("whiteboard", "whiteboard"), ("kitchen_table", "table"), ("dining_table", "table"),
    ("coffee_table", "table"), ("book_1", "book"), ("remote_1", "remote"),
    ("magazine_1", "magazine"), ("keys_1", "keys"), ("phone_1", "phone"), ("plant_1", "plant"),
    ("lamp_1", "lamp"), ("pen_1", "pen"))

_BASE_SUBCLASSES: tuple[tuple[str, str], ...] = (
    ("occupant", "person"), ("friend", "person"), ("apple", "fruit"), ("banana", "fruit"),
    ("orange", "fruit"), ("table", "furniture"), ("sofa", "furniture"),
    ("bookshelf", "furniture"), ("desk", "furniture"), ("glass", "container"),
    ("cup", "container"), ("beer_bottle", "drink"), ("mug", "container"))

_BASE_CRITICAL = """\
critical_class(hazard, 1, none).
critical_class(slip_hazard, 1, hazard).
critical_class(trip_hazard, 1, hazard).
critical_class(hospitality, 2, none).
critical_class(inconvenience, 3, none).

critical_state(hazard, on(G, floor), [isa(G, glass), broken(G)]).
critical_state(slip_hazard, spilled(W, floor), [isa(W, water)]).
critical_state(trip_hazard, on(F, floor), [isa(F, fruit)]).
critical_state(hospitality, at_house(P), [isa(P, friend), \\+ holding(P, _)]).
critical_state(inconvenience, switched_on(T), [isa(T, television), \\+ watching(_, T)]).
critical_state(inconvenience, due(M), [isa(M, meeting)]).

primary_argument(holding/2, 1).
"""

_BASE_CLUTTER = ("book_1", "remote_1", "magazine_1", "keys_1", "phone_1", "plant_1", "lamp_1", "pen_1")
_BASE_PLACES = ("bookshelf", "desk", "sofa", "coffee_table", "kitchen_table")


def _iso(t: _dt.datetime) -> str:
    return t.strftime("%Y-%m-%dT%H:%M:%S")


def _on(o: str, p: str) -> Compound:
    return Compound("on", (o, p))


def _not(a: Compound) -> Compound:
    return Compound("not", (a,))


class _Clutter:
    """Clutter moves: each move puts an object elsewhere than it was."""

    def __init__(self, rng: random.Random, objects: Sequence[str], places: Sequence[str]) -> None:
        self.rng, self.objects, self.places = rng, list(objects), list(places)
        self.where: dict[str, str] = {}

    def moves(self, n: int) -> list[Compound]:
        out = []
        for o in self.rng.sample(self.objects, n):
            p = self.rng.choice([p for p in self.places if p != self.where.get(o)])
            self.where[o] = p
            out.append(_on(o, p))
        return out


def _check(world: World, atoms: list[Compound], labelled: bool, where: str) -> Change:
    change = world.apply(atoms)
    n = len(change.appeared) + len(change.resolved)
    if labelled and n != 1:
        raise RuntimeError(f"generator bug: the labelled snapshot at {where} makes {n} "
                           f"critical changes ({change.appeared} / {change.resolved})")
    if not labelled and n:
        raise RuntimeError(f"generator bug: the unlabelled snapshot at {where} is critical "
                           f"({change.appeared} / {change.resolved})")
    return change


# ---------------------------------------------------------------------------
# two_friends
# ---------------------------------------------------------------------------

def two_friends(seed: int, weeks: int = 12, *, serve: bool = True,
                start: str = "2026-02-02") -> str:
    """Two friends of one class who visit on the same weekday, part of day and room.

    Jack and Mia (both ``friend``) arrive on Monday mornings in the
    hallway.  Each Monday has Jack alone, Mia alone or both one after the
    other (in a random order), until each has at least ``weeks`` visits;
    Tuesdays to Sundays have a few snapshots of clutter only.  A visit's
    arrival, ``at_house(P)`` for a friend holding nothing, is labelled
    ``jack_visits`` or ``mia_visits``; with ``serve`` the friend then gets
    a cup of tea, which resolves the hospitality state (labelled
    ``serve_tea``), and leaves (``not(at_house(P))``, no event); without
    it the departure resolves the state and is labelled ``jack_leaves`` or
    ``mia_leaves``.  Only the person tells ``jack_visits`` and
    ``mia_visits`` apart.

    The background is that of ``../shared/scenarios/friend_visits.pl``
    (regions, objects, classes, critical classes and states, primary
    arguments) with one ``cup_N`` object per cup served.  Every snapshot
    has two clutter moves of the shared clutter objects.

    Parameters
    ----------
    seed : int
        The seed: the same arguments give the same text.
    weeks : int
        The fewest visits of each friend.
    serve : bool
        Serve tea during each visit (see above).
    start : str
        The first Monday (``YYYY-MM-DD``).

    Returns
    -------
    str
        The scenario file's text.
    """
    if weeks < 1:
        raise ValueError("weeks must be 1 or more")
    rng = random.Random(seed)
    day = _dt.datetime.fromisoformat(start)
    if day.weekday() != 0:
        raise ValueError(f"{start} is not a Monday")
    clutter = _Clutter(rng, _BASE_CLUTTER, _BASE_PLACES)
    lines: list[str] = []          # snapshots and labels
    cups = 0
    counts: Counter[str] = Counter()
    steps: list[tuple[str, list[Compound], str | None]] = []

    def snap(t: _dt.datetime, region: str, atoms: list[Compound], label: str | None = None) -> None:
        atoms = atoms + clutter.moves(2)
        lines.append(format_clause(Compound("snapshot", (_iso(t), region, atoms))))
        steps.append((_iso(t), atoms, label))
        if label is not None:
            lines.append(format_clause(Compound("label", (_iso(t), label))))

    def visit(person: str, t: _dt.datetime) -> _dt.datetime:
        nonlocal cups
        snap(t, "hallway", [Compound("at_house", (person,)), Compound("in_room", (person, "hallway"))],
             f"{person}_visits")
        counts[person] += 1
        t += _dt.timedelta(minutes=3)
        snap(t, "living_room", [Compound("in_room", (person, "living_room"))])
        if serve:
            t += _dt.timedelta(minutes=3)
            snap(t, "kitchen", [Compound("switched_on", ("kettle",))])
            t += _dt.timedelta(minutes=4)
            cups += 2
            guest, host = f"cup_{cups - 1}", f"cup_{cups}"
            snap(t, "living_room", [Compound("holding", (person, guest)),
                                    Compound("holding", ("anna", host)),
                                    _not(Compound("switched_on", ("kettle",)))], "serve_tea")
        t += _dt.timedelta(minutes=rng.randint(35, 55))
        gone = [_not(Compound("at_house", (person,))),
                _not(Compound("in_room", (person, "living_room")))]
        if serve:
            gone.append(_not(Compound("holding", (person, f"cup_{cups - 1}"))))
        snap(t, "hallway", gone, None if serve else f"{person}_leaves")
        return t

    while min(counts["jack"], counts["mia"]) < weeks:
        r = rng.random()
        behind = [p for p in ("jack", "mia") if counts[p] < weeks]
        if len(behind) == 1 and r < 0.5:
            who = behind
        elif r < 0.3:
            who = ["jack"]
        elif r < 0.6:
            who = ["mia"]
        else:
            who = ["jack", "mia"]
            rng.shuffle(who)
        t = day.replace(hour=8, minute=rng.randint(0, 50))
        for person in who:
            t = visit(person, t) + _dt.timedelta(minutes=rng.randint(5, 20))
        for d in sorted(rng.sample(range(1, 7), rng.randint(1, 3))):
            t = (day + _dt.timedelta(days=d)).replace(hour=rng.randint(7, 21),
                                                      minute=rng.randint(0, 59))
            snap(t, rng.choice(_REGIONS), [])
        day += _dt.timedelta(days=7)

    background = _friend_visits_background(cups, f"Jack and Mia, both friends, visit on Monday "
                                                 f"mornings (seed {seed}, {weeks} weeks)")
    world = World.from_text(background)
    for iso, atoms, label in steps:
        _check(world, atoms, label is not None, iso)
    return background + "\n" + "\n".join(lines) + "\n"


def _friend_visits_background(cups: int, description: str) -> str:
    out = ["% Generated by pyengine.gen.two_friends; format: ../shared/scenarios/FORMAT.md.",
           format_clause(Compound("scenario", ("two_friends", PString(description)))), ""]
    out += [format_clause(Compound("region", (r,))) for r in _REGIONS] + [""]
    out += [format_clause(Compound("object", o)) for o in _BASE_OBJECTS]
    out += [format_clause(Compound("object", (f"cup_{i}", "cup"))) for i in range(1, cups + 1)]
    out += [""] + [format_clause(Compound("subclass", s)) for s in _BASE_SUBCLASSES] + [""]
    return "\n".join(out) + "\n" + _BASE_CRITICAL


# ---------------------------------------------------------------------------
# household_life
# ---------------------------------------------------------------------------

_FRIENDS = ("jack", "mia", "noah", "olivia", "liam", "emma", "lucas", "sofia", "oscar",
            "zoe", "max", "lily")
_OCCUPANTS = ("anna", "ben", "clara", "david", "eva", "felix")
_WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
# the engine's parts of the day (episodic.pl): morning 5-12, afternoon
# 12-17, evening 17-21, night otherwise; the windows used here lie inside
_PARTS = (("morning", 7, 12), ("afternoon", 12, 17), ("evening", 17, 21), ("night", 21, 24))
# drink kind -> the class of what it is served in
_DRINKS = (("tea", "cup"), ("coffee", "mug"), ("beer", "beer_bottle"), ("wine", "wine_glass"),
           ("juice", "tumbler"), ("water", "water_bottle"))
_GLASSES = ("glass", "wine_glass", "tumbler")          # what can break (isa glass)
_FRUITS = ("apple", "banana", "orange", "pear")
# appliance -> (class, region, the predicate of its use)
_APPLIANCES = (("tv", "television", "living_room", "watching"),
               ("bedroom_tv", "television", "bedroom", "watching"),
               ("oven", "oven", "kitchen", "using"), ("stove", "stove", "kitchen", "using"),
               ("iron", "iron", "bedroom", "using"), ("heater", "heater", "office", "using"),
               ("hair_dryer", "hair_dryer", "bathroom", "using"),
               ("washing_machine", "washing_machine", "bathroom", "using"),
               ("coffee_machine", "coffee_machine", "kitchen", "using"),
               ("computer", "computer", "office", "using"),
               ("radio", "radio", "kitchen", "using"),
               ("fan", "fan", "living_room", "using"))
# the furniture of each room (where things stand before they fall)
_ROOM_FURNITURE = (("kitchen", "kitchen_table"), ("living_room", "coffee_table"),
                   ("dining_room", "dining_table"), ("hallway", "hall_table"),
                   ("bedroom", "nightstand"), ("bathroom", "shelf"), ("office", "desk"))
_CLUTTER_PLACES = ("bookshelf", "desk", "sofa", "coffee_table", "kitchen_table",
                   "dining_table", "nightstand", "sideboard", "armchair", "hall_table")
_POOL = 6                       # objects of each container and fruit class


def household_background(friends: int = 6, occupants: int = 3) -> list[str]:
    """The background clauses of :func:`household_life` (one line each).

    It keeps the critical classes and states of the shared scenarios
    (hazard, trip hazard, hospitality, inconvenience) and adds one of its
    own, ``energy_waste`` (below ``inconvenience``): an appliance
    ``switched_on`` that nobody is ``using``.

    Parameters
    ----------
    friends, occupants : int
        How many people of class ``friend`` (3 to 12) and ``occupant``
        (2 to 6).

    Returns
    -------
    list of str
        Clauses as text, each with its full stop.
    """
    if not 3 <= friends <= len(_FRIENDS):
        raise ValueError(f"friends must be 3 to {len(_FRIENDS)}")
    if not 2 <= occupants <= len(_OCCUPANTS):
        raise ValueError(f"occupants must be 2 to {len(_OCCUPANTS)}")
    C = Compound
    out = [format_clause(C("scenario", ("household_life", PString(
        f"A long household life: {friends} friends, {occupants} occupants, "
        "hazards, visits, appliances, clutter"))))]
    out += [format_clause(C("region", (r,))) for r in _REGIONS]
    objects: list[tuple[str, str]] = [("robot", "robot")]
    objects += [(p, "occupant") for p in _OCCUPANTS[:occupants]]
    objects += [(p, "friend") for p in _FRIENDS[:friends]]
    objects += [("floor", "floor"), ("bin", "bin"), ("brush", "brush"), ("fridge", "fridge"),
                ("kettle", "kettle"), ("sink", "sink"), ("cupboard", "cupboard"),
                ("fruit_bowl", "bowl"), ("sofa", "sofa"), ("bookshelf", "bookshelf"),
                ("desk", "desk"), ("kitchen_table", "table"), ("dining_table", "table"),
                ("coffee_table", "table"), ("hall_table", "table"), ("nightstand", "nightstand"),
                ("shelf", "shelf"), ("sideboard", "sideboard"), ("armchair", "armchair")]
    objects += [(a, cls) for a, cls, _r, _p in _APPLIANCES]
    for cls in sorted({c for _d, c in _DRINKS} | set(_GLASSES)) + list(_FRUITS):
        objects += [(f"{cls}_{i}", cls) for i in range(1, _POOL + 1)]
    objects += [(f"{cls}_1", cls) for cls in CLUTTER_CLASSES]
    out += [format_clause(C("object", o)) for o in objects]
    subs = [("occupant", "person"), ("friend", "person"), ("table", "furniture"),
            ("sofa", "furniture"), ("bookshelf", "furniture"), ("desk", "furniture"),
            ("nightstand", "furniture"), ("shelf", "furniture"), ("sideboard", "furniture"),
            ("armchair", "furniture"), ("glass", "container"), ("wine_glass", "glass"),
            ("tumbler", "glass"), ("cup", "container"), ("mug", "container"),
            ("beer_bottle", "container"), ("water_bottle", "container")]
    subs += [(f, "fruit") for f in _FRUITS]
    subs += [(cls, "appliance") for cls in sorted({c for _a, c, _r, _p in _APPLIANCES} - {"television"})]
    out += [format_clause(C("subclass", s)) for s in subs]
    out += [line for line in _BASE_CRITICAL.splitlines() if line]
    out.insert(out.index("critical_class(inconvenience, 3, none).") + 1,
               "critical_class(energy_waste, 1, inconvenience).")
    out.append("critical_state(energy_waste, switched_on(A), [isa(A, appliance), \\+ using(_, A)]).")
    return out


def write_background(path: str | os.PathLike[str], clauses: Sequence[str] | None = None) -> Path:
    """Write background clauses as a scenario file for ``Memory.load_background``.

    Parameters
    ----------
    path : str or PathLike
        The file to write.
    clauses : sequence of str, optional
        Clauses as text (default: :func:`household_background` ``()``).

    Returns
    -------
    Path
        The file written.
    """
    p = Path(path)
    lines = list(household_background() if clauses is None else clauses)
    p.write_text("% Generated by pyengine.gen; format: ../shared/scenarios/FORMAT.md.\n"
                 + "\n".join(lines) + "\n", encoding="utf-8")
    return p


def write_scenario(path: str | os.PathLike[str], steps: Iterable[Step]) -> Path:
    """Write the steps of :func:`household_life` as one scenario file.

    The ``("background", clauses)`` step must come first.

    Returns
    -------
    Path
        The file written.
    """
    p = Path(path)
    with p.open("w", encoding="utf-8") as f:
        f.write("% Generated by pyengine.gen.household_life; format: ../shared/scenarios/FORMAT.md.\n")
        for step in steps:
            if step[0] == "background":
                f.write("\n".join(step[1]) + "\n")  # type: ignore[arg-type]
            elif step[0] == "snapshot":
                _, iso, region, atoms = step  # type: ignore[misc]
                f.write(format_clause(Compound("snapshot", (iso, region, list(atoms)))) + "\n")
            elif step[0] == "label":
                _, iso, typ = step  # type: ignore[misc]
                f.write(format_clause(Compound("label", (iso, typ))) + "\n")
            else:
                raise ValueError(f"unknown step {step[0]!r}")
    return p


def _zipf(rng: random.Random, items: Sequence[Any], s: float) -> list[tuple[Any, float]]:
    """Items in a random order, weighted 1/rank**s."""
    order = list(items)
    rng.shuffle(order)
    return [(x, 1.0 / (r + 1) ** s) for r, x in enumerate(order)]


def _draw(rng: random.Random, weighted: Sequence[tuple[Any, float]]) -> Any:
    return rng.choices([x for x, _ in weighted], weights=[w for _, w in weighted])[0]


class _Life:
    """The state of a household life between snapshots."""

    def __init__(self, seed: int, friends: int, occupants: int, clutter: int) -> None:
        self.rng = random.Random(seed)
        rng = self.rng
        self.background = household_background(friends, occupants)
        self.world = World(parse_term(c[:-1]) for c in self.background)
        self.friends = list(_FRIENDS[:friends])
        self.occupants = list(_OCCUPANTS[:occupants])
        self.n_clutter = clutter
        self.clutter = _Clutter(rng, [f"{c}_1" for c in CLUTTER_CLASSES], _CLUTTER_PLACES)
        # habits: how likely each friend visits in each (weekday, part) slot
        slots = [(w, p) for w in range(7) for p in range(len(_PARTS))]
        self.visit_p: dict[tuple[str, int, int], float] = {}
        for f in self.friends:
            for (slot, w) in _zipf(rng, slots, 2.2):
                self.visit_p[(f, *slot)] = min(0.9, 0.8 * w)
        self.drinks = {f: _zipf(rng, _DRINKS, 2.2) for f in self.friends}
        rooms = [r for r, _ in _ROOM_FURNITURE]
        self.hazards = _zipf(rng, [("glass", c, r) for c in _GLASSES for r in rooms]
                             + [("fruit", c, r) for c in _FRUITS for r in rooms], 2.0)
        self.appliances = _zipf(rng, list(_APPLIANCES), 1.8)
        # what is free to use: containers in the cupboard, fruit in the bowl
        self.free: dict[str, list[str]] = {}
        self.steps: list[Step] = []
        self.labels = 0
        self.t = _dt.datetime(2026, 2, 2, 6, 0)

    # one snapshot (with clutter) and maybe its label
    def snap(self, t: _dt.datetime, region: str, atoms: list[Compound], label: str | None = None) -> None:
        if t <= self.t:
            t = self.t + _dt.timedelta(minutes=1)
        self.t = t
        atoms = atoms + self.clutter.moves(self.n_clutter)
        iso = _iso(t)
        _check(self.world, atoms, label is not None, iso)
        self.steps.append(("snapshot", iso, region, atoms))
        if label is not None:
            self.steps.append(("label", iso, label))
            self.labels += 1

    def later(self, lo: int, hi: int) -> _dt.datetime:
        return self.t + _dt.timedelta(minutes=self.rng.randint(lo, hi))

    def take(self, cls: str) -> str:
        return self.free[cls].pop(self.rng.randrange(len(self.free[cls])))

    def setup(self) -> None:
        """The first snapshot: everything in its place (nothing critical)."""
        atoms: list[Compound] = []
        for cls in sorted({c for _d, c in _DRINKS} | set(_GLASSES)):
            self.free[cls] = [f"{cls}_{i}" for i in range(1, _POOL + 1)]
            atoms += [Compound("in", (o, "cupboard")) for o in self.free[cls]]
        for cls in _FRUITS:
            self.free[cls] = [f"{cls}_{i}" for i in range(1, _POOL + 1)]
            atoms += [_on(o, "fruit_bowl") for o in self.free[cls]]
        atoms += [Compound("in_room", (p, self.rng.choice(_REGIONS))) for p in self.occupants]
        self.snap(self.t, "kitchen", atoms)

    def noise(self) -> None:
        """A snapshot of clutter and an occupant moving about."""
        p = self.rng.choice(self.occupants)
        r = self.rng.choice(_REGIONS)
        self.snap(self.later(1, 20), r, [Compound("in_room", (p, r))])

    def visit(self, friend: str, weekday: str, part: str) -> None:
        rng = self.rng
        self.snap(self.later(1, 10), "hallway", [Compound("at_house", (friend,)),
                                                  Compound("in_room", (friend, "hallway"))],
                  f"{friend}_visits_{weekday}_{part}")
        room = _draw(rng, [("living_room", 7), ("dining_room", 2), ("kitchen", 1)])
        self.snap(self.later(1, 4), room, [Compound("in_room", (friend, room))])
        drink, container = _draw(rng, self.drinks[friend])
        c = self.take(container)
        host = rng.choice(self.occupants)
        self.snap(self.later(2, 8), room, [Compound("holding", (friend, c)),
                                           Compound("not", (Compound("in", (c, "cupboard")),)),
                                           Compound("in_room", (host, room))],
                  f"serve_{drink}_to_{friend}")
        self.snap(self.later(20, 70), "hallway",
                  [_not(Compound("at_house", (friend,))), _not(Compound("in_room", (friend, room))),
                   _not(Compound("holding", (friend, c))), _on(c, "sink")])
        self.snap(self.later(5, 40), "kitchen", [_not(_on(c, "sink")), Compound("in", (c, "cupboard"))])
        self.free[container].append(c)

    def hazard(self, kind: str, cls: str, room: str) -> None:
        rng = self.rng
        furniture = dict(_ROOM_FURNITURE)[room]
        o = self.take(cls)
        if kind == "glass":
            self.snap(self.later(1, 30), room, [_not(Compound("in", (o, "cupboard"))), _on(o, furniture)])
            self.snap(self.later(1, 20), room, [_on(o, "floor"), Compound("broken", (o,))],
                      f"{cls}_breaks_in_{room}")
            who = rng.choice(self.occupants)
            self.snap(self.later(1, 5), room, [Compound("holding", (who, "brush"))])
            self.snap(self.later(1, 5), room, [_not(_on(o, "floor")), Compound("in", (o, "bin"))],
                      f"{cls}_swept_in_{room}")
            self.snap(self.later(1, 5), room, [_not(Compound("holding", (who, "brush")))])
            # a new one of its kind takes its place in the cupboard
            self.snap(self.later(30, 600), "kitchen",
                      [_not(Compound("broken", (o,))), _not(Compound("in", (o, "bin"))),
                       Compound("in", (o, "cupboard"))])
        else:
            who = rng.choice(self.occupants)
            self.snap(self.later(1, 30), room, [_on(o, furniture)])
            self.snap(self.later(1, 20), room, [_on(o, "floor")], f"{cls}_falls_in_{room}")
            self.snap(self.later(1, 10), room, [_not(_on(o, "floor")), Compound("holding", (who, o))],
                      f"{cls}_picked_up_in_{room}")
            self.snap(self.later(1, 10), "kitchen", [_not(Compound("holding", (who, o))),
                                                     _on(o, "fruit_bowl")])
        self.free[cls].append(o)

    def appliance(self, name: str, use: str, room: str) -> None:
        who = self.rng.choice(self.occupants)
        self.snap(self.later(1, 30), room, [Compound("switched_on", (name,)),
                                            Compound(use, (who, name)), Compound("in_room", (who, room))])
        self.snap(self.later(5, 90), room, [_not(Compound(use, (who, name)))], f"{name}_left_on")
        self.snap(self.later(1, 60), room, [_not(Compound("switched_on", (name,)))],
                  f"{name}_switched_off")

    def day(self, date: _dt.date) -> None:
        """The episodes of one day, part by part, laid out one after another."""
        rng = self.rng
        weekday = date.weekday()
        for p, (part, h0, h1) in enumerate(_PARTS):
            start = _dt.datetime(date.year, date.month, date.day, h0, rng.randint(0, 20))
            end = _dt.datetime(date.year, date.month, date.day, h1 - 1, 0)
            if self.t < start:
                self.t = start
            episodes: list[tuple[str, Any]] = []
            for f in self.friends:
                if rng.random() < self.visit_p[(f, weekday, p)]:
                    episodes.append(("visit", f))
            for _ in range(rng.choice((0, 1, 1, 2))):
                episodes.append(("hazard", _draw(rng, self.hazards)))
            for _ in range(rng.choice((0, 1, 1, 2))):
                episodes.append(("appliance", _draw(rng, self.appliances)))
            for _ in range(rng.randint(1, 3)):
                episodes.append(("noise", None))
            rng.shuffle(episodes)
            for kind, what in episodes:
                if self.t >= end:
                    break
                if kind == "visit":
                    self.visit(what, _WEEKDAYS[weekday], part)
                elif kind == "hazard":
                    self.hazard(*what)
                elif kind == "appliance":
                    name, _cls, room, use = what
                    self.appliance(name, use, room)
                else:
                    self.noise()


def household_life(seed: int, events: int, *, friends: int = 6, occupants: int = 3,
                   clutter: int = 2) -> Iterator[Step]:
    """The steps of a long household life, made as they are consumed.

    The first step is ``("background", clauses)`` (see
    :func:`household_background`; :func:`write_background` writes it as a
    file); then come ``("snapshot", iso_time, region, atoms)`` steps, the
    atoms :class:`~pyengine.frames.terms.Compound` values ready for
    :meth:`pyengine.memory.Memory.observe` (``Compound("not", (a,))`` for
    one that stopped holding), each critical one followed by its
    ``("label", iso_time, type)``.  The life ends after ``events``
    labels.  Steps are made a day at a time, so a life of 100,000 events
    is never held in memory whole.

    Day by day (from Monday 2 February 2026) and part of the day by part
    (morning, afternoon, evening, night), the life is made of episodes
    laid out one after the other:

    - visits: each friend has habits, a probability of visiting in each
      (weekday, part of day) slot, falling off as 1/rank**1.6 over the 28
      slots; the arrival (``at_house``, hospitality) is labelled
      ``{friend}_visits_{weekday}_{part}``; the friend is served a drink
      (``holding``, the hospitality state resolved), labelled
      ``serve_{drink}_to_{friend}`` from the friend's own taste over six
      drinks, each served in a class of its own (tea in a cup, coffee in a
      mug, beer, wine in a wine glass, juice in a tumbler, water); then
      leaves, and the dishes go back to the cupboard (not critical);
    - hazards by object class and room (a Zipf popularity over the 49
      pairs): a glass, wine glass or tumbler breaks on the floor
      (``{class}_breaks_in_{room}``) and is swept into the bin
      (``{class}_swept_in_{room}``), or a fruit falls
      (``{class}_falls_in_{room}``) and is picked up
      (``{class}_picked_up_in_{room}``);
    - appliances left on (twelve of them, Zipf): someone uses it, leaves it
      on (``{appliance}_left_on``: inconvenience for a television,
      energy_waste otherwise) and it is switched off
      (``{appliance}_switched_off``);
    - noise: an occupant moves to another room.

    Every snapshot also moves ``clutter`` clutter objects (``on/2`` onto
    furniture).  The number of types grows with the memory as habits and
    rare hazards turn up: tens at 1,000 events, a few hundred at 100,000.
    Every labelled snapshot makes exactly one critical change and no
    other snapshot makes one (checked with :class:`World` as the life is
    made).

    Parameters
    ----------
    seed : int
        The seed: the same arguments give the same steps.
    events : int
        How many labelled events to make.
    friends, occupants : int
        People of class ``friend`` (3 to 12) and ``occupant`` (2 to 6).
    clutter : int
        Clutter moves in every snapshot (at most 12).

    Yields
    ------
    Step
        The background, then snapshots and labels in time order.
    """
    if events < 0:
        raise ValueError("events must be 0 or more")
    if not 0 <= clutter <= len(CLUTTER_CLASSES):
        raise ValueError(f"clutter must be 0 to {len(CLUTTER_CLASSES)}")
    life = _Life(seed, friends, occupants, clutter)
    yield ("background", list(life.background))
    if events == 0:
        return
    life.setup()
    date = life.t.date()
    taken = 0
    while True:
        # a day's episodes are made whole, then handed out up to the last label wanted
        for step in life.steps:
            yield step
            if step[0] == "label":
                taken += 1
                if taken >= events:
                    return
        life.steps = []
        life.day(date)
        date += _dt.timedelta(days=1)
