"""Exceptions raised by the engine.

Every error raised in Prolog is an ISO error term; on the Python side it
becomes an :class:`EngineError` subclass chosen by the kind of the error,
carrying the message SWI-Prolog prints for it.

Examples
--------
>>> from pyengine.kb import KnowledgeBase
>>> with KnowledgeBase() as kb:            # doctest: +SKIP
...     kb.frame("glass")
Traceback (most recent call last):
UnknownFrameError: frame `glass' does not exist
"""
from __future__ import annotations

__all__ = [
    "EngineError",
    "UnknownFrameError",
    "UnknownSlotError",
    "ExistenceError",
    "EngineTypeError",
    "EngineDomainError",
    "IsaCycleError",
    "NotGroundError",
    "EnginePermissionError",
    "OntologyError",
    "from_prolog_error",
]


class EngineError(Exception):
    """An error reported by the engine.

    Attributes
    ----------
    message : str
        The message, as SWI-Prolog prints it.
    kind : str
        The ISO error kind (``existence_error``, ``type_error``, ...).
    culprit : str
        The offending term as Prolog text, or ``""``.
    """

    def __init__(self, message: str, kind: str = "", culprit: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.kind = kind
        self.culprit = culprit


class ExistenceError(EngineError, LookupError):
    """Something named does not exist."""


class UnknownFrameError(ExistenceError):
    """No frame has that name."""


class UnknownSlotError(ExistenceError):
    """The frame has no slot of that name."""


class EngineTypeError(EngineError, TypeError):
    """A value of the wrong type."""


class EngineDomainError(EngineError, ValueError):
    """A value of the right type outside its domain."""


class IsaCycleError(EngineDomainError):
    """An isa link that would make a cycle."""


class NotGroundError(EngineError, ValueError):
    """A term with variables where a ground term is needed."""


class EnginePermissionError(EngineError):
    """An operation that is not allowed (a frame that exists already, ...)."""


class OntologyError(EngineError):
    """A malformed ontology (or journal) file."""


def from_prolog_error(kind: str, formal: str, culprit: str, message: str) -> EngineError:
    """Choose the exception class for a Prolog error.

    Parameters
    ----------
    kind : str
        The ISO error kind, e.g. ``existence_error``.
    formal : str
        The first argument of the formal term for existence and domain
        errors (``frame``, ``slot``, ``acyclic_isa``...), else ``""``.
    culprit, message : str
        As in :class:`EngineError`.
    """
    cls: type[EngineError] = EngineError
    if kind == "existence_error":
        cls = {"frame": UnknownFrameError, "slot": UnknownSlotError}.get(formal, ExistenceError)
    elif kind == "type_error":
        cls = EngineTypeError
    elif kind == "domain_error":
        cls = {"acyclic_isa": IsaCycleError, "ontology_term": OntologyError}.get(
            formal, EngineDomainError)
    elif kind == "instantiation_error":
        cls = NotGroundError
    elif kind == "permission_error":
        cls = EnginePermissionError
    elif kind == "syntax_error":
        cls = OntologyError
    return cls(message, kind, culprit)
