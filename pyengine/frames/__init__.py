"""Frames on the Python side: Prolog terms as Python values, frame views."""
from __future__ import annotations

from .terms import Compound, Value, format_term, from_prolog, to_prolog
from .view import Frame, Slot, render

__all__ = ["Compound", "Value", "format_term", "from_prolog", "to_prolog",
           "Frame", "Slot", "render"]
