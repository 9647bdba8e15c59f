"""Shared fixtures: a fresh knowledge base per test (one per process at a time)."""
from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from pyengine.kb import KnowledgeBase


@pytest.fixture
def kb() -> Iterator[KnowledgeBase]:
    """An in-memory knowledge base with the core ontology."""
    with KnowledgeBase() as base:
        yield base


@pytest.fixture
def kb_dir(tmp_path: Path) -> Path:
    """A directory for a persistent knowledge base."""
    return tmp_path / "memory"
