"""A knowledge base on a directory survives its process, a kill -9, and a failed call."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from pyengine.errors import EngineError
from pyengine.kb import KnowledgeBase
from pyengine.store import Store

AWKWARD = ["it's", "a:-b", "X", "ünï"]


def _child(code: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_survives_normal_exit(kb_dir: Path) -> None:
    proc = _child(f"""
        from pyengine.kb import KnowledgeBase
        with KnowledgeBase({str(kb_dir)!r}) as kb:
            kb.define("drink", ["object"], {{"volume": {{"type": "number"}}}})
            for a in {AWKWARD!r}:
                kb.new("drink", name=a, values={{"class": a, "volume": 0.5}})
    """)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    with KnowledgeBase(kb_dir) as kb:
        assert kb.kind("drink") == "generic"
        for a in AWKWARD:
            assert kb.get(a, "class") == a and kb.get(a, "volume") == 0.5


def test_survives_kill_9_after_the_call_returned(kb_dir: Path) -> None:
    proc = _child(f"""
        import sys, time
        from pyengine.kb import KnowledgeBase
        kb = KnowledgeBase({str(kb_dir)!r})
        for i in range(20):
            kb.new("time", name=f"t{{i}}", values={{"hour": i}})
        print("stored", flush=True)
        time.sleep(600)
    """)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    assert line.strip() == "stored", proc.stderr.read() if proc.stderr else ""
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    with KnowledgeBase(kb_dir) as kb:
        assert [kb.get(f"t{i}", "hour") for i in range(20)] == list(range(20))


def _transactions(directory: Path) -> int:
    with Store(directory, writer=False) as store:
        return sum(1 for r in store.records() if r[0] == "tx")


def test_failed_call_writes_nothing(kb_dir: Path) -> None:
    with KnowledgeBase(kb_dir) as kb:
        kb.new("time", name="t", values={"hour": 1})
        before = _transactions(kb_dir)
        with pytest.raises(EngineError):       # a time is no action: the whole call is undone
            kb.new("event", values={"start_time": kb.nested("time", {"hour": 5}), "action": "t"})
        assert _transactions(kb_dir) == before
    with KnowledgeBase(kb_dir) as kb:
        assert sorted(f for f, k in kb.frames().items() if k == "instance") == ["t"]


def test_compact_then_reopen(kb_dir: Path) -> None:
    with KnowledgeBase(kb_dir) as kb:
        for i in range(5):
            kb.new("time", name=f"t{i}", values={"minute": i})
        kb.compact()
        kb.new("time", name="t5", values={"minute": 5})
    with KnowledgeBase(kb_dir) as kb:
        assert [kb.get(f"t{i}", "minute") for i in range(6)] == list(range(6))


def test_many_transactions_replay(kb_dir: Path) -> None:
    with KnowledgeBase(kb_dir, sync="flush") as kb:
        for i in range(300):
            kb.new("time", values={"minute": i % 60})
    with KnowledgeBase(kb_dir) as kb:
        assert sum(1 for k in kb.frames().values() if k == "instance") == 300
        assert kb.get("time_300", "minute") == 299 % 60
