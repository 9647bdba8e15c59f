"""The knowledge base: frames in SWI-Prolog, seen from Python.

Examples
--------
>>> from pyengine.kb import KnowledgeBase
>>> with KnowledgeBase() as kb:                        # in memory
...     t = kb.new("time", values={"weekday": "monday", "part_of_day": "morning"})
...     kb.get(t, "weekday")
'monday'

With a directory, what is asserted survives the process::

    with KnowledgeBase("memory/") as kb:
        kb.define("drink", parents=["object"], slots={"volume": {"type": "number"}})
"""
from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

from .errors import EngineError, EnginePermissionError
from .frames.terms import Compound, Value, from_prolog, to_prolog
from .frames.view import Frame
from .bridge import query_once

__all__ = ["KnowledgeBase", "SlotSpec"]

log = logging.getLogger(__name__)

SlotSpec = Mapping[str, Any]
"""Facets of a slot: ``multivalued`` (bool), ``type``, ``one_of``, ``default``,
``if_new``, ``if_needed`` (a Prolog closure as ``"module:name"``) and ``doc``."""

_open_kb: "KnowledgeBase | None" = None

# Fixed query texts: inputs are bound to X0 variables and decoded into _X
# (names with a leading underscore are not returned by janus).
_Q_OPEN = "pyterm:py_decode(D0, _D), pyterm:py_decode(O0, _O), kb:kb_open(_D, _O)"
_Q_RUN_BEGIN = "journal:journal_run_begin"
_Q_RUN_END = "journal:journal_run_end"
_Q_RUN_ROLLBACK = "journal:journal_run_rollback(N)"
_Q_OPEN_MEMORY = "pyterm:py_decode(O0, _O), kb:kb_open_memory(_O)"
_Q_CLOSE = "kb:kb_close"
_Q_COMPACT = "kb:kb_compact"
_Q_DEFINE = ("pyterm:py_decode(N0, _N), pyterm:py_decode(P0, _P), pyterm:py_decode(S0, _S), "
             "frames:frame_define(_N, _P, _S)")
_Q_NEW = ("pyterm:py_decode(G0, _G), pyterm:py_decode(V0, _V), "
          "( Name0 = [_N1] -> pyterm:py_decode(_N1, Name) ; true ), "
          "frames:frame_new(_G, Name, _V)")
_Q_PUT = ("pyterm:py_decode(F0, _F), pyterm:py_decode(S0, _S), pyterm:py_decode(V0, _V), "
          "frames:frame_put(_F, _S, _V)")
_Q_SET = ("pyterm:py_decode(F0, _F), pyterm:py_decode(S0, _S), pyterm:py_decode(V0, _V), "
          "frames:frame_set(_F, _S, _V)")
_Q_REMOVE = ("pyterm:py_decode(F0, _F), pyterm:py_decode(S0, _S), pyterm:py_decode(V0, _V), "
             "frames:frame_remove(_F, _S, _V)")
_Q_VALUES = ("pyterm:py_decode(F0, _F), pyterm:py_decode(S0, _S), "
             "frames:frame_values(_F, _S, _Vs), pyterm:py_encode(_Vs, Vs)")
_Q_MULTI = ("pyterm:py_decode(F0, _F), pyterm:py_decode(S0, _S), "
            "( frames:slot_multivalued(_F, _S) -> M = true ; M = false )")
_Q_FRAME = "pyterm:py_decode(F0, _F), pyterm:py_frame(_F, D)"
_Q_EXISTS = "pyterm:py_decode(F0, _F), frames:frame_exists(_F)"
_Q_KIND = "pyterm:py_decode(F0, _F), frames:frame_kind(_F, K)"
_Q_ANCESTORS = "pyterm:py_decode(F0, _F), frames:frame_ancestors(_F, A)"
_Q_ISA = "pyterm:py_decode(F0, _F), pyterm:py_decode(A0, _A), frames:frame_isa(_F, _A)"
_Q_SUBCLASS = ("pyterm:py_decode(I0, _I), ( N0 = [_N1] -> pyterm:py_decode(_N1, _N) ; true ), "
               "frames:frame_subclass(_I, _N, G)")
_Q_ADD_PARENT = ("pyterm:py_decode(F0, _F), pyterm:py_decode(P0, _P), "
                 "frames:frame_add_parent(_F, _P)")
_Q_ORIGIN = "pyterm:py_decode(G0, _G), frames:frame_origin(_G, I)"
_Q_FRAMES = "findall(_F-_K, frames:frame_kind(_F, _K), _Ps), pairs_keys_values(_Ps, Fs, Ks)"
_Q_MATCH = ("pyterm:py_decode(M0, _M), pyterm:py_decode(A0, _A), pyterm:py_decode(B0, _B), "
            "( frames:values_match(_M, _A, _B) -> R = true ; R = false )")

_FACETS = ("multivalued", "type", "one_of", "default", "if_new", "if_needed", "doc")


def _closure(text: str | Compound) -> Value:
    if isinstance(text, Compound):
        return text
    module, sep, name = str(text).partition(":")
    return Compound(":", (module, name)) if sep else str(text)


def _facets(slot: str, spec: SlotSpec | None) -> list[Value]:
    facets: list[Value] = []
    for key, value in (spec or {}).items():
        if key not in _FACETS:
            raise EngineError(f"slot {slot}: unknown facet {key!r} (facets are {', '.join(_FACETS)})",
                              "domain_error", key)
        if key == "multivalued":
            if value:
                facets.append("multivalued")
        elif key in ("if_new", "if_needed"):
            facets.append(Compound(key, (_closure(value),)))
        else:
            facets.append(Compound(key, (value,)))
    return facets


class KnowledgeBase:
    """The frames of the engine, kept in SWI-Prolog.

    Parameters
    ----------
    path : str or Path, optional
        A directory to keep the knowledge base in (created if missing).
        Without it the knowledge base lives in memory only.
    ontology : iterable of paths, optional
        Ontology files loaded after the core ontology (see
        ``prolog/ontology.pl`` for the format).
    sync : {"fsync", "flush", "none"}
        How each change is written: ``fsync`` survives a power cut,
        ``flush`` a killed process.
    read_only : bool
        Open ``path`` to read: no lock (any number of readers, beside the
        one writer), nothing created or written; a change raises
        :class:`EnginePermissionError`.

    Notes
    -----
    One knowledge base is open in a process at a time (SWI-Prolog holds one
    database per process).  Every mutating call is one transaction: it is
    on disk when the call returns, or, if it raises, nothing of it is.
    """

    def __init__(self, path: str | os.PathLike[str] | None = None, *,
                 ontology: Iterable[str | os.PathLike[str]] = (),
                 sync: str = "fsync", read_only: bool = False) -> None:
        global _open_kb
        if _open_kb is not None:
            raise EnginePermissionError("a knowledge base is open in this process already; close it first",
                              "permission_error")
        files = [str(Path(f).resolve()) for f in ontology]
        for f in files:
            if not Path(f).is_file():
                raise EngineError(f"{f}: no such ontology file", "existence_error", f)
        self._options = [Compound("ontology", (files,)), Compound("sync", (sync,)),
                         Compound("read_only", ("true" if read_only else "false",))]
        self.path = Path(path).resolve() if path is not None else None
        self.read_only = read_only
        self._open()

    def _open(self) -> None:
        global _open_kb
        if self.path is None:
            query_once(_Q_OPEN_MEMORY, O0=to_prolog(self._options))
        else:
            query_once(_Q_OPEN, D0=str(self.path), O0=to_prolog(self._options))
        _open_kb = self
        log.debug("knowledge base open (%s)", self.path or "in memory")

    @contextlib.contextmanager
    def run(self) -> Iterator[None]:
        """A block whose changes to the stored memory stand or fall
        together: when it raises (or the process dies in it, or a generator
        in it is closed before its end), the memory is as it was before it,
        on disk and here (the knowledge base is opened again).  In memory
        only, the changes stay."""
        self.check_open()
        query_once(_Q_RUN_BEGIN)
        try:
            yield
        except BaseException:
            if _open_kb is self:
                answer = query_once(_Q_RUN_ROLLBACK)
                undone = int(answer["N"]) if answer else 0
                if self.path is not None:
                    query_once(_Q_CLOSE)
                    self._open()
                    log.info("%s: the run failed; its %d transactions are undone",
                             self.path, undone)
            raise
        else:
            query_once(_Q_RUN_END)

    # -- life cycle -----------------------------------------------------

    def close(self) -> None:
        """Close the knowledge base; its journal is synced and closed."""
        global _open_kb
        if _open_kb is self:
            query_once(_Q_CLOSE)
            _open_kb = None

    def __enter__(self) -> "KnowledgeBase":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def closed(self) -> bool:
        """True once :meth:`close` has been called."""
        return _open_kb is not self

    def check_open(self) -> None:
        """Raise :class:`EnginePermissionError` if the knowledge base is closed."""
        if self.closed:
            raise EnginePermissionError("the knowledge base is closed", "permission_error")

    def compact(self) -> None:
        """Rewrite the directory as one snapshot (faster to open)."""
        self.check_open()
        query_once(_Q_COMPACT)

    # -- frames ---------------------------------------------------------

    def define(self, name: str, parents: Sequence[str] = (),
               slots: Mapping[str, SlotSpec | None] | Sequence[str] = ()) -> str:
        """Create a generic frame; ``slots`` maps slot names to facets."""
        self.check_open()
        items = slots.items() if isinstance(slots, Mapping) else ((s, None) for s in slots)
        specs = [Compound("-", (s, _facets(s, spec))) for s, spec in items]
        query_once(_Q_DEFINE, N0=name, P0=list(parents), S0=to_prolog(specs))
        return name

    def new(self, generic: str, name: str | None = None,
            values: Mapping[str, Value] | None = None) -> str:
        """Create an instance of ``generic`` and return its name.

        For a multivalued slot the value is the list of its items.  A value
        ``Compound("new", (generic, [Compound("=", (slot, v)), ...]))`` makes a
        nested instance; :meth:`nested` builds one.
        """
        self.check_open()
        pairs = [Compound("=", (k, v)) for k, v in (values or {}).items()]
        answer = query_once(_Q_NEW, G0=generic, V0=to_prolog(pairs),
                            Name0=[] if name is None else [name])
        assert answer is not None
        return str(answer["Name"])

    @staticmethod
    def nested(generic: str, values: Mapping[str, Value] | None = None) -> Compound:
        """A nested instance to create with its parent in :meth:`new`."""
        pairs = [Compound("=", (k, v)) for k, v in (values or {}).items()]
        return Compound("new", (generic, pairs))

    def subclass(self, instance: str, name: str | None = None) -> str:
        """createFrameSubclass (algorithm 14): a generic frame made from ``instance``."""
        self.check_open()
        answer = query_once(_Q_SUBCLASS, I0=instance, N0=[] if name is None else [name])
        assert answer is not None
        return str(answer["G"])

    def add_parent(self, frame: str, parent: str) -> None:
        """Add ``parent`` to the parents of ``frame`` (refuses a cycle)."""
        self.check_open()
        query_once(_Q_ADD_PARENT, F0=frame, P0=parent)

    def put(self, frame: str, slot: str, value: Value) -> None:
        """Set a single-valued slot, or add an item to a multivalued one."""
        self.check_open()
        query_once(_Q_PUT, F0=frame, S0=slot, V0=to_prolog(value))

    def set(self, frame: str, slot: str, values: Sequence[Value]) -> None:
        """Replace all own values of a slot."""
        self.check_open()
        query_once(_Q_SET, F0=frame, S0=slot, V0=to_prolog(list(values)))

    def remove(self, frame: str, slot: str, value: Value) -> None:
        """Remove one own value (item) of a slot, if present."""
        self.check_open()
        query_once(_Q_REMOVE, F0=frame, S0=slot, V0=to_prolog(value))

    def values(self, frame: str, slot: str) -> list[Value]:
        """The values of a slot: own, inherited, needed or default."""
        self.check_open()
        answer = query_once(_Q_VALUES, F0=frame, S0=slot)
        assert answer is not None
        return from_prolog(answer["Vs"])

    def get(self, frame: str, slot: str) -> Value | None:
        """The value of a single-valued slot (or the first item), or ``None``."""
        values = self.values(frame, slot)
        return values[0] if values else None

    def multivalued(self, frame: str, slot: str) -> bool:
        """Whether ``slot`` of ``frame`` is multivalued."""
        self.check_open()
        answer = query_once(_Q_MULTI, F0=frame, S0=slot)
        assert answer is not None
        return answer["M"] == "true"

    def frame(self, name: str) -> Frame:
        """A view of the frame with its own and inherited slots."""
        self.check_open()
        answer = query_once(_Q_FRAME, F0=name)
        assert answer is not None
        return Frame.from_prolog(answer["D"])

    def exists(self, name: str) -> bool:
        """Whether a frame of that name exists."""
        self.check_open()
        return query_once(_Q_EXISTS, F0=name) is not None

    def kind(self, name: str) -> str | None:
        """``generic``, ``instance`` or ``None`` for no such frame."""
        self.check_open()
        answer = query_once(_Q_KIND, F0=name)
        return None if answer is None else str(answer["K"])

    def ancestors(self, name: str) -> list[str]:
        """The frames above ``name``, nearest first (the inheritance order)."""
        self.check_open()
        answer = query_once(_Q_ANCESTORS, F0=name)
        assert answer is not None
        return [str(a) for a in answer["A"]]

    def isa(self, name: str, ancestor: str) -> bool:
        """Whether ``ancestor`` is ``name`` or above it."""
        self.check_open()
        return query_once(_Q_ISA, F0=name, A0=ancestor) is not None

    def origin(self, generic: str) -> str | None:
        """The instance a generic frame was made from by :meth:`subclass`."""
        self.check_open()
        answer = query_once(_Q_ORIGIN, G0=generic)
        return None if answer is None else str(answer["I"])

    def frames(self) -> dict[str, str]:
        """Every frame's name with its kind."""
        self.check_open()
        answer = query_once(_Q_FRAMES)
        assert answer is not None
        return {str(f): str(k) for f, k in zip(answer["Fs"], answer["Ks"])}

    @staticmethod
    def values_match(multivalued: bool, values1: Sequence[Value],
                     values2: Sequence[Value]) -> bool:
        """The slot semantics of section 4.3.1 (see ``values_match/3``)."""
        answer = query_once(_Q_MATCH, M0="true" if multivalued else "false",
                            A0=to_prolog(list(values1)), B0=to_prolog(list(values2)))
        assert answer is not None
        return answer["R"] == "true"
