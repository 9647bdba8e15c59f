"""SWI-Prolog through janus: loading the engine and calling it.

Every call uses a fixed query text; data go in as bindings, encoded by
:func:`pyengine.frames.terms.to_prolog`.  A Prolog exception becomes the
matching :class:`pyengine.errors.EngineError`.
"""
from __future__ import annotations

import importlib.resources
import logging
import threading
from typing import Any

import janus_swi as janus

from .errors import EngineError, from_prolog_error

__all__ = ["ensure_loaded", "query_once", "query_all", "prolog_dir", "swipl_executable"]

log = logging.getLogger(__name__)

_lock = threading.Lock()
_loaded = False

_MODULES = ("engine.pl", "pyterm.pl")


def prolog_dir() -> str:
    """The directory of the engine's Prolog files (package data)."""
    return str(importlib.resources.files("pyengine.prolog"))


def swipl_executable() -> str:
    """The ``swipl`` program of the SWI-Prolog that janus runs on."""
    import os
    answer = janus.query_once("current_prolog_flag(home, H), current_prolog_flag(arch, A)")
    home, arch = str(answer["H"]), str(answer["A"])
    for candidate in (os.path.join(home, "bin", arch, "swipl"),
                      os.path.join(home, "..", "..", "bin", "swipl")):
        if os.access(candidate, os.X_OK):
            return os.path.realpath(candidate)
    raise EngineError(f"no swipl program under the SWI-Prolog home {home}")


def ensure_loaded() -> None:
    """Load the engine's Prolog modules into this process, once."""
    global _loaded
    if _loaded:
        return
    with _lock:
        if _loaded:
            return
        base = importlib.resources.files("pyengine.prolog")
        for name in _MODULES:
            _run("use_module(File)", {"File": str(base / name)})
        _run("asserta(user:file_search_path(library, Dir))", {"Dir": prolog_dir()})
        log.debug("engine Prolog code loaded from %s", prolog_dir())
        _loaded = True


def _translate(err: janus.PrologError) -> EngineError:
    try:
        info = janus.query_once(
            "pyterm:error_info(E, Kind, Formal, Culprit, Message)", {"E": err.term})
    except janus.PrologError:  # pragma: no cover - the error term itself is broken
        return EngineError(str(err))
    if not info.get("truth"):
        return EngineError(str(err))
    return from_prolog_error(str(info["Kind"]), str(info["Formal"]),
                             str(info["Culprit"]), str(info["Message"]))


def _run(query: str, bindings: dict[str, Any]) -> dict[str, Any] | None:
    try:
        result = janus.query_once(query, bindings)
    except janus.PrologError as err:
        raise _translate(err) from None
    return result if result.get("truth") else None


def query_once(query: str, **bindings: Any) -> dict[str, Any] | None:
    """Run ``query`` once with ``bindings``; its answer, or ``None`` if it failed."""
    ensure_loaded()
    return _run(query, bindings)


def query_all(query: str, **bindings: Any) -> list[dict[str, Any]]:
    """All answers of ``query`` with ``bindings``."""
    ensure_loaded()
    try:
        return list(janus.query(query, bindings))
    except janus.PrologError as err:
        raise _translate(err) from None
