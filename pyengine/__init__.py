"""pyengine: episodic memory for cognitive robots.

The knowledge lives in SWI-Prolog (frames, events, recall policies), reached
through janus; the geometry of topological mapping is done in Python
(:mod:`pyengine.topo`); choice and optimisation problems go to clingo.
"""
from __future__ import annotations

__version__ = "0.1.0"
__all__ = ["__version__"]
