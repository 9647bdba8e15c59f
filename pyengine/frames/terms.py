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

__all__ = ["Compound", "Value", "to_prolog", "from_prolog", "format_term"]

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


def to_prolog(value: Value) -> Any:
    """Encode ``value`` for a janus binding (see ``prolog/pyterm.pl``).

    Raises
    ------
    TypeError
        For values with no Prolog counterpart (``None``, dicts, sets, ...).
    """
    if isinstance(value, bool):
        return value
    if isinstance(value, (str, int, float)):
        return value
    if isinstance(value, Compound):
        return {_COMPOUND_KEY: value.name, "args": [to_prolog(a) for a in value.args]}
    if isinstance(value, (list, tuple)):
        return [to_prolog(v) for v in value]
    raise TypeError(f"no Prolog term for a {type(value).__name__}: {value!r}")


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
