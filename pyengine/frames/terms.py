"""Prolog terms as Python values.

Atoms, numbers and lists map to ``str``, ``int``/``float`` and ``list``; a
compound term ``f(a, 1)`` is a :class:`Compound`.  Python strings always
arrive in Prolog as atoms, whatever characters they hold: ``"it's"``,
``"a:-b"`` and ``"X"`` are the atoms ``'it''s'``, ``'a:-b'`` and ``'X'``,
never code.

Examples
--------
>>> on = Compound("on", ("cup", "table"))
>>> str(on)
'on(cup,table)'
>>> from_prolog(to_prolog(on)) == on
True
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

__all__ = ["Compound", "Value", "to_prolog", "from_prolog", "format_term", "MAX_DEPTH"]

Value = Any
"""A Python value that stands for a ground Prolog term."""

_COMPOUND_KEY = "$c"


@dataclass(frozen=True)
class Compound:
    """A compound Prolog term ``name(args...)``.

    Parameters
    ----------
    name : str
        The functor name.
    args : tuple
        The arguments, themselves Python values for terms.
    """

    name: str
    args: tuple[Value, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise TypeError(f"Compound name must be a str, not {type(self.name).__name__}")
        object.__setattr__(self, "args", tuple(self.args))
        if not self.args:
            raise ValueError("a Compound needs at least one argument; use a str for an atom")

    def __str__(self) -> str:
        return format_term(self)


MAX_DEPTH = 1000
"""How deep a term may nest, its leaves counted (``f(a)`` is 2 deep): what a
scenario file may hold too (``prolog/scenario.pl``)."""


def to_prolog(value: Value) -> Any:
    """Encode ``value`` for a janus binding (see ``prolog/pyterm.pl``).

    Raises
    ------
    TypeError
        For values with no Prolog counterpart (``None``, dicts, sets, ...).
    EngineError
        For a term nested deeper than :data:`MAX_DEPTH` (``resource_error``).
    """
    # a walk with a stack of what is left, so that no depth reaches
    # Python's recursion limit: each entry is a value being built and
    # the arguments still to encode
    def leaf(v: Value) -> Any:
        if isinstance(v, (bool, str, int, float)):
            return v
        raise TypeError(f"no Prolog term for a {type(v).__name__}: {v!r}")

    def children(v: Value) -> tuple[Value, ...] | None:
        if isinstance(v, Compound):
            return v.args
        if isinstance(v, (list, tuple)):
            return tuple(v)
        return None

    def build(v: Value, done: list[Any]) -> Any:
        return {_COMPOUND_KEY: v.name, "args": done} if isinstance(v, Compound) else done

    top = children(value)
    if top is None:
        return leaf(value)
    stack: list[tuple[Value, tuple[Value, ...], list[Any]]] = [(value, top, [])]
    while True:
        v, todo, done = stack[-1]
        if len(done) == len(todo):
            stack.pop()
            built = build(v, done)
            if not stack:
                return built
            stack[-1][2].append(built)
            continue
        nxt = todo[len(done)]
        kids = children(nxt)
        if kids is None:
            done.append(leaf(nxt))
        elif len(stack) + 1 >= MAX_DEPTH:          # with a leaf below it, one deeper
            from ..errors import EngineError
            raise EngineError(f"a term nested deeper than {MAX_DEPTH}", "resource_error")
        else:
            stack.append((nxt, kids, []))


def from_prolog(value: Any) -> Value:
    """Decode a value produced by ``py_encode/2`` in Prolog."""
    if isinstance(value, list):
        return [from_prolog(v) for v in value]
    if isinstance(value, dict) and _COMPOUND_KEY in value:
        return Compound(str(value[_COMPOUND_KEY]), tuple(from_prolog(a) for a in value["args"]))
    return value


_PLAIN_ATOM = re.compile(r"[a-z][a-zA-Z0-9_]*\Z")


def format_term(value: Value) -> str:
    """Write ``value`` as Prolog would with ``writeq`` (close enough to read back)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        if _PLAIN_ATOM.match(value) or value == "[]":
            return value
        escaped = value.replace("\\", "\\\\").replace("'", "\\'").replace("\n", "\\n")
        return f"'{escaped}'"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, Compound):
        return f"{format_term(value.name)}({','.join(format_term(a) for a in value.args)})"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(format_term(v) for v in value) + "]"
    return repr(value)
