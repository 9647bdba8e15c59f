"""The memory's store (pyengine/store.py) refuses damage, survives failed writes, has one writer.

Each test is one of the failures issue 9 lists, tried as a user would meet it.
"""
from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys
import textwrap
import zlib
from pathlib import Path

import pytest

from pyengine.cli.main import main
from pyengine.errors import EngineError, EnginePermissionError, ExistenceError
from pyengine.kb import KnowledgeBase
from pyengine.memory import Memory
from pyengine.store import DB_NAME, Store, check, recover

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"


def _memory(directory: Path, n: int = 5) -> None:
    with KnowledgeBase(directory) as kb:
        for i in range(n):
            kb.new("time", name=f"t{i}", values={"hour": i % 24})


def _sql(directory: Path, *statements: str) -> None:
    db = sqlite3.connect(directory / DB_NAME)
    for statement in statements:
        db.execute(statement)
    db.commit()
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)")       # the damage in the file itself
    db.close()


def _crc(*parts: object) -> int:
    return zlib.crc32(":".join(str(p) for p in parts).encode("utf-8"))


def _hours(directory: Path, n: int) -> list[int | None]:
    with KnowledgeBase(directory, read_only=True) as kb:
        return [kb.get(f"t{i}", "hour") if kb.exists(f"t{i}") else None for i in range(n)]


def _one_line_error(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    return err


def test_an_unknown_operation_is_refused_not_opened_in_part(kb_dir: Path,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    # `retract` damaged to `retracE`, with a checksum that fits (a record
    # another program wrote): refused with the file and the transaction
    _memory(kb_dir)
    ops = "[retracE(:(frames,frame_(t0,instance)))]"
    _sql(kb_dir, f"UPDATE tx SET ops = '{ops}', crc = {_crc('tx', 3, ops)} WHERE seq = 3")
    with pytest.raises(EngineError, match=r"memory.db: transaction\(3\).*journal_operation"):
        KnowledgeBase(kb_dir)
    err = _one_line_error(capsys, ["frames", "show", "t1", "--memory", str(kb_dir)])
    assert "memory.db" in err


@pytest.mark.parametrize("damage", [
    "UPDATE tx SET ops = replace(ops, 'hour', 'houR') WHERE seq = 4",  # a letter changed
    "DELETE FROM tx WHERE seq = 4",                                    # a line deleted
    "UPDATE tx SET ops = '' WHERE seq = 4",                            # a line blanked
    "DELETE FROM tx WHERE seq = (SELECT max(seq) FROM tx)",            # the last one lost
])
def test_damage_is_refused_checked_and_recovered(kb_dir: Path, tmp_path: Path, damage: str,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    _memory(kb_dir)
    before = (kb_dir / DB_NAME).read_bytes()
    _sql(kb_dir, damage)
    assert (kb_dir / DB_NAME).read_bytes() != before
    with pytest.raises(EngineError, match="is damaged|missing"):
        KnowledgeBase(kb_dir)
    # check names the damage and changes nothing; recover keeps what is before it
    damaged = (kb_dir / DB_NAME).read_bytes()
    assert main(["memory", "check", str(kb_dir)]) == 1
    out = capsys.readouterr().out
    assert "damaged" in out and "memory recover" in out
    assert (kb_dir / DB_NAME).read_bytes() == damaged
    new = tmp_path / "recovered"
    assert main(["memory", "recover", str(kb_dir), "--out", str(new)]) == 0
    assert check(new)["intact"]
    hours = _hours(new, 5)
    kept = [h for h in hours if h is not None]
    assert hours[:len(kept)] == [i % 24 for i in range(len(kept))] and len(kept) >= 1


def test_a_duplicated_transaction_is_refused(kb_dir: Path) -> None:
    _memory(kb_dir)
    db = sqlite3.connect(kb_dir / DB_NAME)
    seq, ops = db.execute("SELECT seq, ops FROM tx ORDER BY seq DESC LIMIT 1").fetchone()
    db.execute("INSERT INTO tx VALUES (?, ?, ?)", (seq + 1, ops, _crc("tx", seq + 1, ops)))
    db.commit()
    db.close()
    with pytest.raises(EngineError, match="head"):
        KnowledgeBase(kb_dir)


def test_a_write_that_fails_changes_nothing_and_the_memory_goes_on(kb_dir: Path) -> None:
    # a full disk in a long-running process that then goes on (SQLite's
    # page limit makes the disk full at the next page)
    from pyengine import store

    with KnowledgeBase(kb_dir) as kb:
        kb.new("time", name="t0", values={"hour": 0})
        db = store._open[str(kb_dir)]._db
        assert db is not None
        pages = db.execute("PRAGMA page_count").fetchone()[0]
        db.execute(f"PRAGMA max_page_count = {pages}")
        failed = 0
        with pytest.raises(EngineError, match=f"{DB_NAME}.*not written.*full"):
            for i in range(1, 200):
                kb.new("object", name=f"big{i}", values={"class": "x" * 2000})
                failed = i
        assert not kb.exists(f"big{failed + 1}")           # undone in memory too
        db.execute("PRAGMA max_page_count = 1073741823")
        kb.new("time", name="t1", values={"hour": 1})
    with KnowledgeBase(kb_dir) as kb:
        assert kb.get("t1", "hour") == 1 and kb.exists(f"big{failed}") == (failed > 0)
        assert not kb.exists(f"big{failed + 1}")


def test_compaction_changes_nothing_but_size(kb_dir: Path) -> None:
    # the ontology and the default policies are loaded at every open and
    # never written into the stored state
    with Memory(kb_dir) as memory:
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        types = memory.types()
    sizes, rules = [], []
    for _ in range(3):
        with Memory(kb_dir) as memory:
            memory.kb.compact()
            rules.append({t: memory.rules(t) for t in types})
        with Store(kb_dir, writer=False) as s:
            sizes.append(s.sizes()["snapshot_chars"])
    assert sizes[0] == sizes[1] == sizes[2]
    assert rules[0] == rules[1] == rules[2]
    with Memory(kb_dir, read_only=True) as memory:
        assert memory.types() == types


@pytest.mark.parametrize("how", ["empty", "half", "no_file"])
def test_a_missing_or_cut_store_is_refused(kb_dir: Path, how: str) -> None:
    _memory(kb_dir, 50)
    with KnowledgeBase(kb_dir) as kb:
        kb.compact()
    path = kb_dir / DB_NAME
    data = path.read_bytes()
    if how == "empty":
        path.write_bytes(b"")
    elif how == "half":
        path.write_bytes(data[: len(data) // 2])
    else:                                   # the file gone, its WAL still there
        (kb_dir / (DB_NAME + "-wal")).write_bytes(b"\x37" * 4096)
        path.unlink()
    with pytest.raises(EngineError, match="memory.db"):
        KnowledgeBase(kb_dir)
    assert not check(kb_dir)["intact"]


def _writer(directory: Path) -> subprocess.Popen[str]:
    code = f"""
        import sys, time
        from pyengine.kb import KnowledgeBase
        kb = KnowledgeBase({str(directory)!r})
        kb.new("time", name="held", values={{"hour": 7}})
        print("open", flush=True)
        for line in sys.stdin:
            i = int(line)
            kb.new("time", name=f"w{{i}}", values={{"hour": i % 24}})
            print("stored", i, flush=True)
    """
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "open", proc.stderr.read() if proc.stderr else ""
    return proc


def test_one_writer_however_the_directory_is_tampered_with(kb_dir: Path) -> None:
    _memory(kb_dir)
    proc = _writer(kb_dir)
    try:
        for f in kb_dir.iterdir():          # no lock file to delete: none defeats the lock
            assert f.name.startswith(DB_NAME)
        with pytest.raises(EnginePermissionError, match="in use by another process"):
            KnowledgeBase(kb_dir)
        # readers read beside the writer, each the state as of its open
        assert proc.stdin is not None and proc.stdout is not None
        for i in range(3):
            proc.stdin.write(f"{i}\n")
            proc.stdin.flush()
            assert proc.stdout.readline().split() == ["stored", str(i)]
            with KnowledgeBase(kb_dir, read_only=True) as kb:
                assert kb.get("held", "hour") == 7 and kb.get(f"w{i}", "hour") == i
                with pytest.raises(EnginePermissionError, match="read only"):
                    kb.new("time", name="x", values={"hour": 1})
    finally:
        proc.kill()
        proc.wait(timeout=60)
    with KnowledgeBase(kb_dir) as kb:       # the kill released the lock
        assert [kb.get(f"w{i}", "hour") for i in range(3)] == [0, 1, 2]


def test_read_only_commands_create_nothing(tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    err = _one_line_error(capsys, ["rules", "show", "serve_tea", "--memory", str(empty)])
    assert "no memory" in err
    assert list(empty.iterdir()) == []
    with pytest.raises(ExistenceError, match="no memory here"):
        KnowledgeBase(empty, read_only=True)
    assert list(empty.iterdir()) == []


def test_rules_show_reads_beside_a_writer(kb_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with Memory(kb_dir) as memory:
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        expected = memory.rules("jack_visits_monday_morning")
    proc = _writer(kb_dir)
    try:
        assert main(["rules", "show", "jack_visits_monday_morning", "--memory", str(kb_dir)]) == 0
        assert capsys.readouterr().out.strip() == expected.strip()
    finally:
        proc.kill()
        proc.wait(timeout=60)


def test_check_of_an_intact_memory(kb_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _memory(kb_dir)
    assert main(["memory", "check", str(kb_dir), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["intact"] and report["transactions"] >= 5 and report["problems"] == []


def test_recover_refuses_a_memory_as_target(kb_dir: Path, tmp_path: Path) -> None:
    _memory(kb_dir)
    other = tmp_path / "other"
    _memory(other)
    before = (other / DB_NAME).read_bytes()
    with pytest.raises(Exception, match="holds a memory already"):
        recover(kb_dir, other)
    assert (other / DB_NAME).read_bytes() == before


def test_the_earlier_format_is_converted(kb_dir: Path) -> None:
    kb_dir.mkdir(parents=True, exist_ok=True)
    (kb_dir / "journal.pl").write_text(
        "journal('1-2').\n"
        "tx([+(frames:frame_(old,instance)),+(frames:isa_(old,time)),"
        "+(frames:value_(old,hour,5))]).")       # ends in `.` with no newline
    with KnowledgeBase(kb_dir) as kb:
        assert kb.get("old", "hour") == 5
        kb.new("time", name="new", values={"hour": 6})
    assert (kb_dir / "journal.pl.converted").exists() and not (kb_dir / "journal.pl").exists()
    with KnowledgeBase(kb_dir) as kb:
        assert kb.get("old", "hour") == 5 and kb.get("new", "hour") == 6
    assert os.path.exists(kb_dir / DB_NAME)


def _state(memory: Memory) -> tuple[dict[str, int], int]:
    return memory.types(), memory.episode_count()


def test_a_run_that_fails_part_way_leaves_the_memory_as_it_was(kb_dir: Path) -> None:
    with Memory(kb_dir) as memory:
        list(memory.replay(SCENARIOS / "fallen_fruit.pl"))
        before = _state(memory)
    with Memory(kb_dir) as memory:
        with pytest.raises(RuntimeError, match="stop"):
            for i, _ in enumerate(memory.replay(SCENARIOS / "friend_visits.pl")):
                if i == 3:
                    raise RuntimeError("stop")
        assert _state(memory) == before              # here too, not only on disk
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        after = _state(memory)
    assert after != before
    with Memory(kb_dir, read_only=True) as memory:
        assert _state(memory) == after


def test_a_run_killed_part_way_is_undone_at_the_next_open(kb_dir: Path) -> None:
    with Memory(kb_dir) as memory:
        list(memory.replay(SCENARIOS / "fallen_fruit.pl"))
        before = _state(memory)
    code = f"""
        import time
        from pyengine.memory import Memory
        m = Memory({str(kb_dir)!r})
        for i, r in enumerate(m.replay({str(SCENARIOS / 'household.pl')!r})):
            print("record", i, flush=True)
            if i == 5:
                time.sleep(600)
    """
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    for i in range(6):
        assert proc.stdout.readline().split() == ["record", str(i)], proc.stderr.read() if proc.stderr else ""
    proc.kill()
    proc.wait(timeout=60)
    with Memory(kb_dir) as memory:
        assert _state(memory) == before


def test_a_read_only_memory_is_read(tmp_path: Path) -> None:
    # a directory the reader cannot write to (as root, a child that drops
    # to an unprivileged user: root may write anywhere)
    import shutil
    import tempfile

    base = Path(tempfile.mkdtemp(prefix="episodic-ro-"))
    try:
        memory = base / "memory"
        with Memory(memory) as m:
            list(m.replay(SCENARIOS / "friend_visits.pl"))
            expected = m.rules("jack_visits_monday_morning")
        for p in [base, memory, *memory.iterdir()]:
            p.chmod(0o555 if p.is_dir() else 0o444)
        before = sorted(p.name for p in memory.iterdir())
        code = textwrap.dedent(f"""
            import os, sys, sqlite3, logging
            from pyengine.bridge import query_once
            from pyengine.memory import Memory
            import pyengine.store
            query_once("true")                  # the engine loaded before the user changes
            if os.geteuid() == 0:
                os.setgid(65534); os.setuid(65534)
            assert not os.access({str(memory)!r}, os.W_OK)
            with Memory({str(memory)!r}, read_only=True) as m:
                sys.stdout.write(m.rules("jack_visits_monday_morning"))
        """)
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              timeout=300, cwd="/")
        assert proc.returncode == 0, proc.stderr
        assert proc.stdout.strip() == expected.strip()
        assert sorted(p.name for p in memory.iterdir()) == before      # nothing created
    finally:
        for p in [base, *base.rglob("*")]:
            p.chmod(0o755 if p.is_dir() else 0o644)
        shutil.rmtree(base)


def _state(memory: Memory) -> tuple[object, ...]:
    types = memory.types()
    return (types, {t: memory.rules(t) for t in types},
            [repr(e) for e in memory.episodes()])


def _compacted(directory: Path) -> tuple[object, ...]:
    with Memory(directory) as memory:
        list(memory.replay(SCENARIOS / "friend_visits.pl"))
        memory.kb.compact()
        return _state(memory)


def test_a_compacted_memory_is_read_from_its_packed_parts(kb_dir: Path) -> None:
    state = _compacted(kb_dir)
    db = sqlite3.connect(kb_dir / DB_NAME)
    parts = db.execute("SELECT count(*) FROM snapshot").fetchone()[0]
    rows = db.execute("SELECT part, covers, text_crc, prolog, data FROM packed").fetchall()
    db.close()
    assert parts >= 1 and len(rows) == parts
    prolog = rows[0][3]
    assert prolog.startswith("swipl ")
    with Store(kb_dir, writer=False) as s:
        assert [r[0] for r in s.records(prolog)] == ["packed"] * parts
        assert [r[0] for r in s.records()] == ["facts"] * parts
    with Memory(kb_dir, read_only=True) as memory:
        assert _state(memory) == state
    # packed parts another SWI-Prolog wrote (checksums that fit) are not
    # read: the text is, and gives the same memory
    from pyengine.store import _packed_crc

    statements = [f"UPDATE packed SET prolog = 'swipl 1 elsewhere', crc = "
                  f"{_packed_crc(part, cov, text_crc, 'swipl 1 elsewhere', data)} WHERE part = {part}"
                  for part, cov, text_crc, _, data in rows]
    _sql(kb_dir, *statements)
    with Store(kb_dir, writer=False) as s:
        assert [r[0] for r in s.records(prolog)] == ["facts"] * parts
    assert check(kb_dir)["intact"]
    with Memory(kb_dir, read_only=True) as memory:
        assert _state(memory) == state


def test_a_damaged_packed_part_is_refused_and_its_text_recovered(kb_dir: Path,
                                                                tmp_path: Path) -> None:
    state = _compacted(kb_dir)
    _sql(kb_dir, "UPDATE packed SET data = zeroblob(length(data)) WHERE part = 1")
    # refused by the journal, which reads the packed parts (a reader of the
    # text alone would not have seen the damage)
    with pytest.raises(EngineError, match="packed snapshot part 1 is damaged"):
        Memory(kb_dir)
    result = check(kb_dir)
    assert not result["intact"] and any("packed" in p for p in result["problems"])
    new = tmp_path / "recovered"
    recover(kb_dir, new)
    assert check(new)["intact"]
    with Memory(new, read_only=True) as memory:
        assert _state(memory) == state


def test_a_store_from_before_packed_parts_is_read_and_given_them(kb_dir: Path) -> None:
    state = _compacted(kb_dir)
    _sql(kb_dir, "DROP TABLE packed")
    with Memory(kb_dir, read_only=True) as memory:         # a reader changes nothing
        assert _state(memory) == state
    with Store(kb_dir, writer=False) as s:
        assert not s._has_packed()
    with Memory(kb_dir) as memory:
        assert _state(memory) == state
        memory.kb.compact()
    db = sqlite3.connect(kb_dir / DB_NAME)
    assert db.execute("SELECT count(*) FROM packed").fetchone()[0] >= 1
    db.close()
    with Memory(kb_dir, read_only=True) as memory:
        assert _state(memory) == state
