"""The ``episodic`` command line (``main``), one module per command group.

:mod:`~pyengine.cli.common` holds what the groups share;
:mod:`~pyengine.cli.frames`, :mod:`~pyengine.cli.memory` and
:mod:`~pyengine.cli.topo` each register a group; :mod:`~pyengine.cli.main`
builds the parser from them.  The groups import ``common`` only, and the
library (``pyengine``) never imports the command line.
"""
from __future__ import annotations

from .main import build_parser, main

__all__ = ["main", "build_parser"]
