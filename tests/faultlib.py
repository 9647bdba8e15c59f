"""Faults injected into memories, counted: what tests/test_faults.py runs on every CI
run, and what ``make soak`` (scripts/soak.py) runs for an hour.

Every function makes its own memories under ``workdir``, injects one kind
of fault a number of times and returns a :class:`Tally`: how many faults
were injected, and how each ended.  The outcomes that must never happen
are ``lost`` (an acknowledged transaction missing after the fault) and
``different`` (a damaged memory opened with other data than it held);
``refused`` (the damage detected, one line naming the file) and ``same``
(the memory opened with exactly what it held) are the good ends.
"""
from __future__ import annotations

import os
import random
import re
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyengine.errors import EngineError
from pyengine.kb import KnowledgeBase
from pyengine.memory import Memory
from pyengine.store import DB_NAME, Store, StoreError

__all__ = ["Tally", "truncations", "flips", "kills", "full_disk", "failed_fsync",
           "scenario_mutations", "SCENARIOS"]

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"


@dataclass
class Tally:
    """How the faults of one kind ended."""

    kind: str
    injected: int = 0
    outcomes: dict[str, int] = field(default_factory=dict)
    examples: list[str] = field(default_factory=list)

    def add(self, outcome: str, example: str = "") -> None:
        self.injected += 1
        self.outcomes[outcome] = self.outcomes.get(outcome, 0) + 1
        if outcome in ("lost", "different", "crashed", "not_one_line") and len(self.examples) < 5:
            self.examples.append(example)

    @property
    def bad(self) -> int:
        """Faults that lost or invented data, crashed, or were not reported in one line."""
        return sum(self.outcomes.get(k, 0)
                   for k in ("lost", "different", "crashed", "not_one_line"))

    def as_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "injected": self.injected, "outcomes": dict(self.outcomes),
                "bad": self.bad, "examples": self.examples}


def _records(directory: Path) -> list[tuple[Any, ...]] | str:
    """Everything the store holds, or the one-line message of its refusal."""
    try:
        with Store(directory, writer=False) as store:
            return list(store.records())
    except StoreError as err:
        return str(err)


def _small_memory(directory: Path, frames: int = 6) -> None:
    """A memory with a snapshot and transactions after it."""
    with KnowledgeBase(directory) as kb:
        for i in range(frames):
            kb.new("time", name=f"t{i}", values={"hour": i % 24})
            if i == frames // 2:
                kb.compact()


def _judge(tally: Tally, original: list[tuple[Any, ...]], got: list[tuple[Any, ...]] | str,
           what: str) -> None:
    if isinstance(got, str):
        tally.add("refused" if "\n" not in got else "not_one_line", f"{what}: {got}")
    else:
        tally.add("same" if got == original else "different", what)


def _damaged_copies(workdir: Path, name: str) -> tuple[list[tuple[Any, ...]], bytes, Path]:
    """A small memory's records and store bytes, and an empty directory to
    write damaged copies of the store into."""
    workdir.mkdir(parents=True, exist_ok=True)
    source = workdir / f"{name}-source"
    _small_memory(source)
    original = _records(source)
    assert isinstance(original, list), original
    target = workdir / name
    target.mkdir()
    return original, (source / DB_NAME).read_bytes(), target


def truncations(workdir: Path, *, stride: int = 1) -> Tally:
    """The store of a small memory cut at every ``stride``-th byte."""
    tally = Tally("truncation")
    original, data, target = _damaged_copies(workdir, "truncation")
    for n in range(0, len(data), stride):
        (target / DB_NAME).write_bytes(data[:n])
        _judge(tally, original, _records(target), f"cut at byte {n} of {len(data)}")
    return tally


def flips(workdir: Path, rng: random.Random, n: int) -> Tally:
    """``n`` times, one random bit of a small memory's store flipped."""
    tally = Tally("byte flip")
    original, data, target = _damaged_copies(workdir, "flip")
    for _ in range(n):
        i, bit = rng.randrange(len(data)), 1 << rng.randrange(8)
        damaged = bytearray(data)
        damaged[i] ^= bit
        (target / DB_NAME).write_bytes(bytes(damaged))
        _judge(tally, original, _records(target), f"bit {bit} of byte {i} flipped")
    return tally


_KILLED_CHILD = """
    import sys
    from pyengine.kb import KnowledgeBase
    kb = KnowledgeBase(sys.argv[1])
    i = int(sys.argv[2])
    while True:
        if not kb.exists(f"ack{i}"):          # the kill may have come after it was stored
            kb.new("object", name=f"ack{i}", values={"class": "x" * (i % 300)})
        print(i, flush=True)                  # acknowledged: the call returned
        if sys.argv[3] == "compact" and i % 3 == 0:
            kb.compact()
        i += 1
"""


def kills(workdir: Path, rng: random.Random, trials: int, *, compact: bool) -> Tally:
    """A writer killed (SIGKILL) at a random moment, ``trials`` times on one
    memory; after each, every transaction it acknowledged must be there."""
    tally = Tally("kill -9 during compaction" if compact else "kill -9 during writes")
    directory = workdir / ("kill-compact" if compact else "kill-write")
    acked = -1
    for trial in range(trials):
        proc = subprocess.Popen(
            [sys.executable, "-c", textwrap.dedent(_KILLED_CHILD), str(directory),
             str(acked + 1), "compact" if compact else "write"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert proc.stdout is not None
        first = proc.stdout.readline()           # the child is writing
        if not first.strip():
            err = proc.stderr.read() if proc.stderr else ""
            raise RuntimeError(f"the writer did not start: {err}")
        acked = max(acked, int(first))
        time.sleep(rng.uniform(0.0, 0.4))
        proc.send_signal(signal.SIGKILL)
        out, _ = proc.communicate(timeout=60)
        for line in out.split():
            acked = max(acked, int(line))
        try:
            with KnowledgeBase(directory, read_only=True) as kb:
                missing = [i for i in range(acked + 1) if not kb.exists(f"ack{i}")]
        except EngineError as err:
            tally.add("different", f"trial {trial}: the memory does not open: {err.message}")
            continue
        tally.add("lost" if missing else "kept",
                  f"trial {trial}: acknowledged {acked}, missing {missing[:5]}")
    return tally


def full_disk(workdir: Path, trials: int) -> Tally:
    """The disk full at the next page (SQLite's page limit), in a writer that
    then goes on: the failed transaction undone, every other one kept."""
    from pyengine import store

    tally = Tally("full disk")
    directory = workdir / "full-disk"
    with KnowledgeBase(directory) as kb:
        db = store._open[str(directory)]._db
        assert db is not None
        for trial in range(trials):
            pages = db.execute("PRAGMA page_count").fetchone()[0]
            db.execute(f"PRAGMA max_page_count = {pages}")
            refused = None
            for i in range(400):
                name = f"full{trial}_{i}"
                try:
                    kb.new("object", name=name, values={"class": "y" * 1500})
                except EngineError as err:
                    refused = (name, err.message)
                    break
            db.execute("PRAGMA max_page_count = 1073741823")
            if refused is None:
                tally.add("never_full", f"trial {trial}")
                continue
            name, message = refused
            ok = (not kb.exists(name) and DB_NAME in message and "\n" not in message)
            kb.new("object", name=f"after{trial}", values={"class": "z"})
            tally.add("refused" if ok else "not_one_line", f"trial {trial}: {message}")
    with KnowledgeBase(directory, read_only=True) as kb:
        for trial in range(trials):
            if not kb.exists(f"after{trial}"):
                tally.add("lost", f"after{trial} missing")
    return tally


_SHIM = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <unistd.h>
static int failing(void) {
    const char *flag = getenv("FAULT_FSYNC_FLAG");
    return flag && access(flag, F_OK) == 0;
}
int fsync(int fd) {
    static int (*real)(int);
    if (failing()) { errno = EIO; return -1; }
    if (!real) real = (int (*)(int)) dlsym(RTLD_NEXT, "fsync");
    return real(fd);
}
int fdatasync(int fd) {
    static int (*real)(int);
    if (failing()) { errno = EIO; return -1; }
    if (!real) real = (int (*)(int)) dlsym(RTLD_NEXT, "fdatasync");
    return real(fd);
}
"""

_FSYNC_CHILD = """
    import os, sys
    from pyengine.errors import EngineError
    from pyengine.kb import KnowledgeBase
    flag = os.environ["FAULT_FSYNC_FLAG"]
    with KnowledgeBase(sys.argv[1]) as kb:
        kb.new("time", name="before", values={"hour": 1})
        open(flag, "w").close()
        try:
            kb.new("time", name="during", values={"hour": 2})
            print("accepted")
        except EngineError as err:
            print("refused", err.message.replace("\\n", " "))
        os.unlink(flag)
        kb.new("time", name="after", values={"hour": 3})
"""


def failed_fsync(workdir: Path, trials: int) -> Tally:
    """fsync and fdatasync failing (an LD_PRELOAD shim, built with ``cc``) for
    one transaction: it must be refused, never reported as durable; the
    transactions around it are kept."""
    tally = Tally("failed fsync")
    workdir.mkdir(parents=True, exist_ok=True)
    shim = workdir / "fsync_shim.so"
    source = workdir / "fsync_shim.c"
    source.write_text(_SHIM)
    subprocess.run(["cc", "-shared", "-fPIC", "-o", str(shim), str(source), "-ldl"], check=True)
    for trial in range(trials):
        directory = workdir / f"fsync{trial}"
        flag = workdir / f"fsync{trial}.flag"
        env = {**os.environ, "LD_PRELOAD": str(shim), "FAULT_FSYNC_FLAG": str(flag)}
        proc = subprocess.run([sys.executable, "-c", textwrap.dedent(_FSYNC_CHILD), str(directory)],
                              capture_output=True, text=True, env=env, timeout=120)
        if proc.returncode != 0:
            tally.add("crashed", proc.stderr.strip().splitlines()[-1] if proc.stderr else "")
            continue
        said = proc.stdout.strip()
        with KnowledgeBase(directory, read_only=True) as kb:
            kept = kb.exists("before") and kb.exists("after")
        if not kept:
            tally.add("lost", said)
        elif said.startswith("accepted"):
            tally.add("different", "a failed sync reported as durable")
        else:
            tally.add("refused" if DB_NAME in said else "not_one_line", said)
    return tally


def _mutants(lines: list[str], rng: random.Random) -> tuple[str, bytes]:
    """One random mutation of a scenario's lines: its kind and the bytes."""
    kinds = ["delete", "duplicate", "swap", "garbage", "non-utf8", "deep", "directive",
             "non-atom argument", "unterminated comment", "unterminated quote"]
    kind = rng.choice(kinds)
    out = list(lines)
    i = rng.randrange(len(out))
    if kind == "delete":
        del out[i]
    elif kind == "duplicate":
        out.insert(i, out[i])
    elif kind == "swap":
        j = min(i + 1, len(out) - 1)
        out[i], out[j] = out[j], out[i]
    elif kind == "garbage":
        junk = "".join(rng.choice("()[]{},.'\"%/*\\ abcXYZ019:-") for _ in range(rng.randint(1, 12)))
        k = rng.randrange(len(out[i]) + 1)
        out[i] = out[i][:k] + junk + out[i][k:]
    elif kind == "non-utf8":
        data = "\n".join(out).encode()
        k = rng.randrange(len(data))
        return kind, data[:k] + bytes([rng.choice([0xff, 0xc0, 0x80, 0xed])]) + data[k:]
    elif kind == "deep":
        n = rng.choice([1001, 5000, 100000])
        out.insert(i, "snapshot('2026-03-02T08:40:00', kitchen, [" + "f(" * n + "a" + ")" * n + "]).")
    elif kind == "directive":
        out.insert(i, rng.choice([":- halt.", ":- shell('touch /tmp/pwned').", ":- initialization(halt)."]))
    elif kind == "non-atom argument":
        snapshots = [k for k, line in enumerate(out) if re.search(r"\[[a-z_]+\(", line)]
        if snapshots:
            k = rng.choice(snapshots)
            bad = rng.choice(["3", '"s"', "[a]", "f(x)", "1.5"])
            out[k] = re.sub(r"\[([a-z_]+)\(", lambda m: f"[{m.group(1)}({bad}, ", out[k], count=1)
    elif kind == "unterminated comment":
        out.insert(i, "/* never closed")
    else:
        out.insert(i, "region('never closed).")
    return kind, ("\n".join(out) + "\n").encode()


def scenario_mutations(workdir: Path, rng: random.Random, n: int) -> Tally:
    """``n`` mutated copies of a shared scenario replayed into a memory that
    holds a run already: each is accepted, or refused with one line naming
    the file and its line, the memory's file unchanged byte for byte."""
    tally = Tally("mutated scenario")
    directory = workdir / "mutations"
    base = (SCENARIOS / "friend_visits.pl").read_text().splitlines()
    with Memory(directory) as memory:
        list(memory.replay(SCENARIOS / "fallen_fruit.pl"))
    for k in range(n):
        kind, data = _mutants(base, rng)
        scenario = workdir / f"mutant{k}.pl"
        scenario.write_bytes(data)
        before = (directory / DB_NAME).read_bytes()
        records = _records(directory)
        with Memory(directory) as memory:
            try:
                list(memory.replay(scenario))
                tally.add("accepted")
                continue
            except EngineError as err:
                message = err.message
        where = f"{scenario}:"
        if "\n" in message or where not in message:
            tally.add("not_one_line", f"{kind}: {message[:200]}")
        elif (directory / DB_NAME).read_bytes() == before:
            tally.add("refused")
        elif _records(directory) == records:
            tally.add("refused")          # undone: a run that failed part-way
        else:
            tally.add("different", f"{kind}: the memory changed after {message[:120]}")
        scenario.unlink()
    return tally


def clean(workdir: Path) -> None:
    """Remove what the faults made."""
    shutil.rmtree(workdir, ignore_errors=True)
