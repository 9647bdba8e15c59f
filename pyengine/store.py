"""The durable store of a memory directory: one SQLite file, every record checksummed.

A memory directory holds ``memory.db``, an SQLite database (Python's
standard ``sqlite3``) in WAL mode with ``synchronous=FULL``: a transaction
of the journal (``prolog/journal.pl``) is one SQLite transaction, on disk
when :meth:`Store.append` returns, and nothing of it is when it raises (a
full disk, a failed write or sync, a kill at any instruction).  SQLite was
chosen over a journal file of our own because its atomic commit is the
most tested there is; what it does not do, this module adds:

- every record carries a CRC-32 of its kind, its number and its text, and
  the ``head`` row names the last transaction and the snapshot's parts,
  so damage anywhere (a flipped byte, a lost or repeated row) is refused
  with the file, the place and what to do, never loaded as partial data;
- one writer: the writer holds an exclusive ``flock(2)`` on the directory
  itself, which no file deletion defeats and which the kernel releases
  however the process ends; readers take no lock and read a consistent
  state while the writer writes (WAL), on a read-only directory too;
- what is loaded at open (the ontology, the default policies) is the
  journal's business: it never reaches the store.

The tables::

    meta(key, value)                 format = 1; run = SEQ:CRC while a run is under way
    head(one, seq, parts, crc)       the last transaction, the snapshot's parts
    snapshot(part, covers, facts, crc)
    packed(part, covers, text_crc, prolog, data, crc)
    tx(seq, ops, crc)

A snapshot part is the text of facts (``fact(M:H).`` and ``gone(M:H).``
terms, as journal.pl writes them) as of transaction ``covers``; the
transactions after it follow in ``seq`` order, each the text of its list
of operations.  Compaction replaces the snapshot and drops the
transactions it covers in one SQLite transaction.

The text is what a memory is: any SWI-Prolog reads it.  Beside each part,
``packed`` holds the same facts in SWI-Prolog's binary term format
(``fast_term_serialized/2``, zlib-compressed), which is read four to five
times faster but promised to no other version: ``prolog`` names the
version and architecture that wrote it, and a part is read from it only
by that one (and only when it packs the text there now: the same
transaction covered, the same checksum); any other reads the text.
Stores written before the table came have none, and get it at their next
compaction.  The Prolog reader takes 3.2 s on the 83 MB of text of a
100,000-event memory, the packed parts 0.75 s.

The journal reaches a store by its directory (:func:`open_store`,
:func:`append`, ... take the directory's absolute path), so that Prolog
needs no handle on a Python object.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as d:
...     with Store(d) as s:
...         s.append("[+(user:likes(mary,wine))]")
...     with Store(d, writer=False) as s:
...         [r[0] for r in s.records()]
1
['tx']
"""
from __future__ import annotations

import fcntl
import logging
import os
import sqlite3
import zlib
from collections.abc import Iterable, Iterator
from pathlib import Path
from types import TracebackType
from typing import Any, Literal

__all__ = ["Store", "StoreError", "StoreDamaged", "StoreInUse", "NoStore", "DB_NAME",
           "FORMAT", "SYNC_MODES", "open_store", "sizes", "close_store", "append", "records",
           "compact_part", "compact", "compact_abort", "begin_run", "end_run", "rollback_run",
           "check", "recover"]

log = logging.getLogger(__name__)

DB_NAME = "memory.db"
"""The store's file in a memory directory."""

FORMAT = "1"
"""The format this version writes and reads (``meta.format``)."""

Sync = Literal["fsync", "flush", "none"]

SYNC_MODES: dict[str, str] = {"fsync": "FULL", "flush": "NORMAL", "none": "OFF"}
"""SQLite's ``synchronous`` for each of the journal's sync options: ``FULL``
survives a power cut, ``NORMAL`` (in WAL mode) a killed process."""

_PACKED = """CREATE TABLE packed(part INTEGER PRIMARY KEY, covers INTEGER NOT NULL,
                   text_crc INTEGER NOT NULL, prolog TEXT NOT NULL, data BLOB NOT NULL,
                   crc INTEGER NOT NULL)"""
"""The ``packed`` table (made by a writer of a store from before it, too)."""

_SCHEMA = """
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE head(one INTEGER PRIMARY KEY CHECK (one = 1), seq INTEGER NOT NULL,
                  parts INTEGER NOT NULL, crc INTEGER NOT NULL);
CREATE TABLE snapshot(part INTEGER PRIMARY KEY, covers INTEGER NOT NULL,
                      facts TEXT NOT NULL, crc INTEGER NOT NULL);
CREATE TABLE tx(seq INTEGER PRIMARY KEY, ops TEXT NOT NULL, crc INTEGER NOT NULL);
""" + _PACKED + ";\n"

_DAMAGE = (sqlite3.DatabaseError, UnicodeDecodeError)
"""What reading a damaged file raises: SQLite's errors, and a text column
(or an error message quoting one) that is no longer UTF-8."""

_ADVICE = ("run `episodic memory check DIR` for the damage and `episodic memory recover "
           "DIR --out NEW` to salvage what is intact")


class StoreError(Exception):
    """A store that cannot be used; the message is one line naming the file."""


class StoreDamaged(StoreError):
    """The store's file is damaged: refused, never loaded in part.

    Attributes
    ----------
    problem : str
        What is damaged and where, without the advice of the message.
    """

    def __init__(self, problem: str) -> None:
        problem = _one_line(problem)
        super().__init__(f"{problem}; {_ADVICE}")
        self.problem = problem


def _one_line(text: str, limit: int = 300) -> str:
    """``text`` on one line, cut to ``limit`` characters (SQLite's messages
    may quote a damaged record whole)."""
    line = " ".join(text.split())
    return line if len(line) <= limit else line[:limit - 3] + "..."


class StoreInUse(StoreError):
    """Another process writes to the memory."""


class NoStore(StoreError):
    """A reader found no memory in the directory."""


def _crc(*parts: object) -> int:
    return zlib.crc32(":".join(str(p) for p in parts).encode("utf-8"))


def _packed_crc(part: int, covers: int, text_crc: int, prolog: str, data: bytes) -> int:
    """A packed part's checksum: of its fields and its data."""
    return zlib.crc32(data, _crc("packed", part, covers, text_crc, prolog))


class Store:
    """The store of one memory directory.

    Parameters
    ----------
    directory : path
        The memory directory (created, with an empty store, by a writer).
    writer : bool
        Open to write (the one writer: an exclusive lock on the directory)
        or to read (no lock, nothing created, the state as of the open).
    sync : {"fsync", "flush", "none"}
        How a writer's transactions reach the disk (:data:`SYNC_MODES`).

    Raises
    ------
    StoreInUse
        A writer when another process writes to the memory.
    NoStore
        A reader when the directory holds no memory.
    StoreDamaged
        When the file is no SQLite database of this format.
    """

    def __init__(self, directory: str | os.PathLike[str], *, writer: bool = True,
                 sync: Sync = "fsync") -> None:
        if sync not in SYNC_MODES:
            raise ValueError(f"sync {sync!r}: one of {', '.join(SYNC_MODES)}")
        self.directory = Path(directory).absolute()
        self.path = self.directory / DB_NAME
        self.writer = writer
        self._lock: int | None = None
        self._db: sqlite3.Connection | None = None
        self._sync = SYNC_MODES[sync]
        self._head: tuple[int, int] | None = None     # the writer's, known after the first read
        if writer:
            self.directory.mkdir(parents=True, exist_ok=True)
            self._lock = _lock_directory(self.directory)
            try:
                self._db = self._connect_writer()
            except BaseException:
                self._unlock()
                raise
        else:
            self._db = self._connect_reader()
        try:
            self._check_format()
            if writer and not self._has_packed():
                with _transaction(self._conn):
                    self._conn.execute(_PACKED)
            if writer and self.run() is not None:
                undone = self.rollback_run()
                log.warning("%s: a run did not finish (the process ended in it): its %d "
                            "transactions are undone", self.path, undone)
        except BaseException:
            self.close()
            raise

    # -- opening ----------------------------------------------------------

    def _connect_writer(self) -> sqlite3.Connection:
        wal = self.path.with_name(DB_NAME + "-wal")
        if not self.path.exists():
            if wal.exists() and wal.stat().st_size > 0:
                raise StoreDamaged(f"{self.path}: missing, but its WAL {wal.name} is there")
            self._create()
        elif self.path.stat().st_size == 0:
            raise StoreDamaged(f"{self.path}: empty (a memory store is never empty)")
        db = sqlite3.connect(self.path, isolation_level=None, check_same_thread=False)
        try:
            self._pragma(db, "PRAGMA journal_mode=WAL")
            self._pragma(db, f"PRAGMA synchronous={self._sync}")
        except _DAMAGE as err:
            db.close()
            raise StoreDamaged(f"{self.path}: not a memory store ({err})") from None
        except BaseException:
            db.close()
            raise
        return db

    def _create(self) -> None:
        """An empty store, made beside and renamed into place: a kill while
        it is made leaves no store, never a half-made one."""
        tmp = self.path.with_name(DB_NAME + ".new")
        tmp.unlink(missing_ok=True)
        db = sqlite3.connect(tmp, isolation_level=None)
        try:
            # pages a compaction frees go back to the file system
            self._pragma(db, "PRAGMA auto_vacuum=INCREMENTAL")
            with _transaction(db):
                for statement in _SCHEMA.strip().split(";"):
                    if statement.strip():
                        db.execute(statement)
                db.execute("INSERT INTO meta VALUES ('format', ?)", (FORMAT,))
                db.execute("INSERT INTO head VALUES (1, 0, 0, ?)", (_crc("head", 0, 0),))
        finally:
            db.close()
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, self.path)
        fd = os.open(self.directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)

    def _connect_reader(self) -> sqlite3.Connection:
        if not self.path.is_file():
            raise NoStore(f"{self.directory}: no memory here (no {DB_NAME})")
        try:
            return _read_connection(self.path, "mode=ro")
        except sqlite3.OperationalError as err:
            # a WAL database on a directory we cannot write to: with no
            # writer possible there (it could not write its WAL either),
            # the file is read as it is
            if os.access(self.directory, os.W_OK):
                raise StoreDamaged(f"{self.path}: cannot be read ({err})") from None
        except _DAMAGE as err:
            raise StoreDamaged(f"{self.path}: cannot be read ({err})") from None
        try:
            return _read_connection(self.path, "immutable=1")
        except _DAMAGE as err:
            raise StoreDamaged(f"{self.path}: cannot be read ({err})") from None

    @staticmethod
    def _pragma(db: sqlite3.Connection, text: str) -> None:
        db.execute(text).fetchall()

    def _check_format(self) -> None:
        try:
            row = self._conn.execute("SELECT value FROM meta WHERE key = 'format'").fetchone()
        except _DAMAGE as err:
            raise StoreDamaged(f"{self.path}: not a memory store ({err})") from None
        if row is None:
            raise StoreDamaged(f"{self.path}: the store names no format")
        if row[0] != FORMAT:
            raise StoreError(f"{self.path}: a memory of format {row[0]!r}; this version "
                             f"reads format {FORMAT!r}")

    def _has_packed(self) -> bool:
        try:
            return self._conn.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' "
                                      "AND name = 'packed'").fetchone() is not None
        except _DAMAGE as err:
            raise StoreDamaged(f"{self.path}: not a memory store ({err})") from None

    @property
    def _conn(self) -> sqlite3.Connection:
        if self._db is None:
            raise StoreError(f"{self.path}: the store is closed")
        return self._db

    # -- reading ----------------------------------------------------------

    def head(self) -> tuple[int, int]:
        """The last transaction's number and the snapshot's parts, checked
        (a writer, the one process that changes them, reads them once)."""
        if self._head is not None:
            return self._head
        try:
            row = self._conn.execute("SELECT seq, parts, crc FROM head WHERE one = 1").fetchone()
        except _DAMAGE as err:
            raise self._damaged("the head", err) from None
        if row is None or row[2] != _crc("head", row[0], row[1]):
            raise self._damaged("the head", "its checksum is wrong" if row else "it is missing")
        head = int(row[0]), int(row[1])
        if self.writer:
            self._head = head
        return head

    def _set_head(self, seq: int, parts: int) -> None:
        """Write the head (inside the caller's SQLite transaction)."""
        self._conn.execute("UPDATE head SET seq = ?, parts = ?, crc = ? WHERE one = 1",
                           (seq, parts, _crc("head", seq, parts)))

    def records(self, prolog: str = "") -> Iterator[tuple[Any, ...]]:
        """Everything stored, checked, in order: for each snapshot part
        ``("packed", data)`` (the binary term format as a string of
        bytes 0-255) when it has a packed part written by ``prolog`` (the
        reader's SWI-Prolog, as :meth:`compact` was told it), else
        ``("facts", text)``; then ``("tx", seq, ops)`` for each transaction
        after it.  Raises :class:`StoreDamaged` at the first damage (before
        anything of the damaged record is given): every text is checked,
        read or not, and every packed part that is read."""
        seq, parts = self.head()
        covers = 0
        packed = prolog != "" and self._has_packed()
        try:
            query = ("SELECT s.part, s.covers, s.facts, s.crc, p.covers, p.text_crc, p.prolog, "
                     "p.data, p.crc FROM snapshot s LEFT JOIN packed p USING (part) "
                     "ORDER BY s.part" if packed
                     else "SELECT part, covers, facts, crc, NULL, NULL, NULL, NULL, NULL "
                          "FROM snapshot ORDER BY part")
            for expected, row in enumerate(self._conn.execute(query), start=1):
                part, cov, facts, crc, p_cov, p_text, p_prolog, data, p_crc = row
                if part != expected or part > parts:
                    raise self._damaged(f"snapshot part {expected}", f"found part {part}")
                if crc != _crc("snapshot", part, cov, facts):
                    raise self._damaged(f"snapshot part {part}", "its checksum is wrong")
                if expected > 1 and cov != covers:
                    raise self._damaged(f"snapshot part {part}", "it covers another transaction")
                covers = cov
                if p_prolog == prolog and p_cov == cov and p_text == crc:
                    yield ("packed", self._unpack(part, cov, crc, prolog, data, p_crc))
                else:
                    yield ("facts", facts)
            count = self._conn.execute("SELECT count(*) FROM snapshot").fetchone()[0]
            if count != parts:
                raise self._damaged("the snapshot", f"{count} parts of {parts}")
            expected = covers
            cur = self._conn.execute("SELECT seq, ops, crc FROM tx WHERE seq > ? ORDER BY seq",
                                     (covers,))
            for s, ops, crc in cur:
                expected += 1
                if s != expected:
                    raise self._damaged(f"transaction {expected}", f"found {s} in its place")
                if crc != _crc("tx", s, ops):
                    raise self._damaged(f"transaction {s}", "its checksum is wrong")
                yield ("tx", s, ops)
        except _DAMAGE as err:
            raise self._damaged("a record", err) from None
        if expected != seq:
            raise self._damaged(f"transaction {expected + 1}",
                                f"missing (the head names {seq} transactions)")

    def _unpack(self, part: int, covers: int, text_crc: int, prolog: str, data: bytes,
                crc: int) -> str:
        """A packed part's data, checked and uncompressed, as a string of bytes."""
        if crc != _packed_crc(part, covers, text_crc, prolog, data):
            raise self._damaged(f"packed snapshot part {part}", "its checksum is wrong")
        try:
            return zlib.decompress(data).decode("latin-1")
        except zlib.error as err:
            raise self._damaged(f"packed snapshot part {part}", err) from None

    def _damaged(self, where: str, what: object) -> StoreDamaged:
        return StoreDamaged(f"{self.path}: {where} is damaged ({what})")

    # -- writing ----------------------------------------------------------

    def append(self, ops: str) -> int:
        """Commit one transaction (the text of its operations); its number.
        On disk when this returns; if it raises, nothing of it is."""
        db = self._writable()
        seq, parts = self.head()
        seq += 1
        try:
            with _transaction(db):
                db.execute("INSERT INTO tx VALUES (?, ?, ?)", (seq, ops, _crc("tx", seq, ops)))
                self._set_head(seq, parts)
            self._head = (seq, parts)
        except sqlite3.Error as err:
            raise StoreError(f"{self.path}: the transaction was not written "
                             f"({_one_line(str(err))}); nothing of it is stored") from None
        return seq

    def compact(self, parts: Iterable[str | tuple[str, str]], prolog: str = "") -> None:
        """Replace the snapshot by ``parts`` (fact texts as of the last
        transaction, each alone or with its packed form: the binary term
        format as a string of bytes 0-255, written by ``prolog``) and drop
        the transactions it covers, in one SQLite transaction: a kill at
        any point leaves the old state or the new."""
        db = self._writable()
        try:
            with _transaction(db):
                if self.run() is not None:
                    raise StoreError(f"{self.path}: no compaction while a run is under way")
                seq, _ = self.head()
                db.execute("DELETE FROM snapshot")
                db.execute("DELETE FROM packed")
                n = 0
                for n, item in enumerate(parts, start=1):
                    facts, packed = (item, "") if isinstance(item, str) else item
                    crc = _crc("snapshot", n, seq, facts)
                    db.execute("INSERT INTO snapshot VALUES (?, ?, ?, ?)", (n, seq, facts, crc))
                    if packed and prolog:
                        data = zlib.compress(packed.encode("latin-1"), 1)
                        db.execute("INSERT INTO packed VALUES (?, ?, ?, ?, ?, ?)",
                                   (n, seq, crc, prolog, data,
                                    _packed_crc(n, seq, crc, prolog, data)))
                db.execute("DELETE FROM tx WHERE seq <= ?", (seq,))
                self._set_head(seq, n)
            self._head = (seq, n)
            db.executescript("PRAGMA incremental_vacuum;")    # stepped to its end
            self._pragma(db, "PRAGMA wal_checkpoint(TRUNCATE)")
        except sqlite3.Error as err:
            raise StoreError(f"{self.path}: compaction failed ({_one_line(str(err))}); "
                             "the memory is as it was") from None

    # -- runs: many transactions undone together ----------------------------

    def run(self) -> int | None:
        """The transaction a run started after, when one is under way."""
        row = self._conn.execute("SELECT value FROM meta WHERE key = 'run'").fetchone()
        if row is None:
            return None
        seq, _, crc = str(row[0]).partition(":")
        if not seq.isdigit() or crc != str(_crc("run", seq)):
            raise self._damaged("the run under way", "its checksum is wrong")
        return int(seq)

    def begin_run(self) -> None:
        """Start a run: the transactions from here on are undone together
        by :meth:`rollback_run`, or at the next open if the process dies
        before :meth:`end_run`.  They need not reach the disk one by one
        (a power cut in the run undoes it anyway): each is written with
        ``synchronous=NORMAL``, and :meth:`end_run` syncs them all."""
        db = self._writable()
        with _transaction(db):
            if self.run() is not None:
                raise StoreError(f"{self.path}: a run is under way already")
            seq, _ = self.head()
            db.execute("INSERT INTO meta VALUES ('run', ?)", (f"{seq}:{_crc('run', seq)}",))
        if self._sync == "FULL":
            self._pragma(db, "PRAGMA synchronous=NORMAL")

    def end_run(self) -> None:
        """End the run: its transactions stay, on disk when this returns."""
        db = self._writable()
        self._pragma(db, f"PRAGMA synchronous={self._sync}")
        with _transaction(db):
            db.execute("DELETE FROM meta WHERE key = 'run'")

    def rollback_run(self) -> int:
        """Undo every transaction of the run under way (nothing when none
        is); how many were undone."""
        db = self._writable()
        self._pragma(db, f"PRAGMA synchronous={self._sync}")
        seq, parts = self.head()
        with _transaction(db):
            start = self.run()
            if start is None:
                return 0
            db.execute("DELETE FROM tx WHERE seq > ?", (start,))
            self._set_head(start, parts)
            db.execute("DELETE FROM meta WHERE key = 'run'")
        self._head = (start, parts)
        return seq - start

    def _writable(self) -> sqlite3.Connection:
        if not self.writer:
            raise StoreError(f"{self.path}: opened to read only")
        return self._conn

    # -- sizes and checks -------------------------------------------------

    def sizes(self) -> dict[str, int]:
        """The transactions after the snapshot and their characters, the
        snapshot's characters, and the bytes of the file and its WAL."""
        seq, _ = self.head()
        db = self._conn
        covers = db.execute("SELECT coalesce(max(covers), 0) FROM snapshot").fetchone()[0]
        tx_chars = db.execute("SELECT coalesce(sum(length(ops)), 0) FROM tx WHERE seq > ?",
                              (covers,)).fetchone()[0]
        snapshot = db.execute("SELECT coalesce(sum(length(facts)), 0) FROM snapshot").fetchone()[0]
        wal = self.path.with_name(DB_NAME + "-wal")
        return {"transactions": seq - covers, "transaction_chars": int(tx_chars),
                "snapshot_chars": int(snapshot), "file_bytes": self.path.stat().st_size,
                "wal_bytes": wal.stat().st_size if wal.exists() else 0}

    def packed_problems(self) -> list[str]:
        """The packed parts that are damaged (a wrong checksum, data that
        does not uncompress).  One that packs another text than the one
        there now (left by a version that knew no packed parts) is never
        read, and no problem."""
        if not self._has_packed():
            return []
        out = []
        try:
            rows = self._conn.execute("SELECT part, covers, text_crc, prolog, data, crc "
                                      "FROM packed ORDER BY part")
            for part, cov, text_crc, prolog, data, crc in rows:
                try:
                    self._unpack(part, cov, text_crc, prolog, data, crc)
                except StoreDamaged as err:
                    out.append(err.problem)
        except _DAMAGE as err:
            out.append(f"{self.path}: the packed snapshot is damaged ({_one_line(str(err))})")
        return out

    def integrity(self) -> list[str]:
        """SQLite's own check of the file (``PRAGMA quick_check``): its
        problems, none when intact."""
        try:
            rows = self._conn.execute("PRAGMA quick_check").fetchall()
        except _DAMAGE as err:
            return [str(err)]
        return [] if rows == [("ok",)] else [str(r[0]) for r in rows]

    # -- closing ----------------------------------------------------------

    def close(self) -> None:
        """Close the store (a writer checkpoints its WAL first); idempotent."""
        db, self._db = self._db, None
        try:
            if db is not None:
                if self.writer:
                    try:
                        self._pragma(db, "PRAGMA wal_checkpoint(TRUNCATE)")
                    except sqlite3.Error as err:          # readers still reading: later
                        log.debug("%s: no checkpoint at close (%s)", self.path, err)
                db.close()
        finally:
            self._unlock()

    def _unlock(self) -> None:
        if self._lock is not None:
            fd, self._lock = self._lock, None
            os.close(fd)

    def __enter__(self) -> Store:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


class _transaction:
    """``BEGIN IMMEDIATE`` ... ``COMMIT``, or ``ROLLBACK`` on any error."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db

    def __enter__(self) -> None:
        self.db.execute("BEGIN IMMEDIATE")

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if exc_type is None:
            try:
                self.db.execute("COMMIT")
                return
            except BaseException:
                self._rollback()
                raise
        self._rollback()

    def _rollback(self) -> None:
        try:
            if self.db.in_transaction:
                self.db.execute("ROLLBACK")
        except sqlite3.Error as err:                     # the next BEGIN will say
            log.warning("rollback failed: %s", err)


def _read_connection(path: Path, mode: str) -> sqlite3.Connection:
    """A connection that reads ``path`` (``mode`` a URI parameter), tried
    on the schema; closed again when that fails."""
    db = sqlite3.connect(f"{path.as_uri()}?{mode}", uri=True, isolation_level=None,
                         check_same_thread=False)
    try:
        db.execute("SELECT count(*) FROM sqlite_master").fetchone()
    except BaseException:
        db.close()
        raise
    return db


def _lock_directory(directory: Path) -> int:
    """An exclusive, non-blocking flock on the directory; its descriptor."""
    fd = os.open(directory, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        raise StoreInUse(f"{directory}: the memory is in use by another process "
                         "(one writer at a time; readers need no lock)") from None
    return fd


# -- the journal's calls (prolog/journal.pl), by directory ---------------------

_open: dict[str, Store] = {}


def _key(directory: str | os.PathLike[str]) -> str:
    """The journal's name for the store of ``directory``."""
    return str(Path(directory).absolute())


def open_store(directory: str, writer: bool, sync: str) -> list[int]:
    """Open the store of ``directory`` for the journal: its :func:`sizes`."""
    key = _key(directory)
    if key in _open:
        raise StoreError(f"{key}: the store is open already")
    _open[key] = Store(key, writer=writer, sync=sync)  # type: ignore[arg-type]
    return sizes(key)


def sizes(directory: str) -> list[int]:
    """``[transactions after the snapshot, their characters, the snapshot's
    characters]`` of the journal's store of ``directory``."""
    s = _store(directory).sizes()
    return [s["transactions"], s["transaction_chars"], s["snapshot_chars"]]


def _store(directory: str) -> Store:
    try:
        return _open[_key(directory)]
    except KeyError:
        raise StoreError(f"{directory}: no store is open there") from None


def close_store(directory: str) -> None:
    """Close the journal's store of ``directory`` (nothing when none is open)."""
    store = _open.pop(_key(directory), None)
    if store is not None:
        store.close()


def append(directory: str, ops: str) -> int:
    """:meth:`Store.append` on the journal's store of ``directory``."""
    return _store(directory).append(ops)


def begin_run(directory: str) -> None:
    """:meth:`Store.begin_run` on the journal's store of ``directory``."""
    _store(directory).begin_run()


def end_run(directory: str) -> None:
    """:meth:`Store.end_run` on the journal's store of ``directory``."""
    _store(directory).end_run()


def rollback_run(directory: str) -> int:
    """:meth:`Store.rollback_run` on the journal's store of ``directory``."""
    return _store(directory).rollback_run()


def records(directory: str, prolog: str = "") -> Iterator[tuple[Any, ...]]:
    """:meth:`Store.records` of the journal's store of ``directory``; an
    error ends it as a last record, ``("error", class name, message)``
    (janus's ``py_iter/3`` would take an exception for the end)."""
    try:
        yield from _store(directory).records(prolog)
    except StoreError as err:
        yield ("error", type(err).__name__, str(err))
    except Exception as err:                     # noqa: BLE001 - handed on as a record
        yield ("error", "StoreError", f"{directory}/{DB_NAME}: {err}")


_compacting: dict[str, list[tuple[str, str]]] = {}


def compact_part(directory: str, facts: str, packed: str = "") -> None:
    """Collect one part of the snapshot the journal is writing (its text,
    and its packed form)."""
    _compacting.setdefault(_key(directory), []).append((facts, packed))


def compact(directory: str, prolog: str = "") -> None:
    """Write the collected parts as the snapshot (:meth:`Store.compact`;
    ``prolog`` wrote their packed forms)."""
    key = _key(directory)
    parts = _compacting.pop(key, [])
    _store(directory).compact(parts, prolog)


def compact_abort(directory: str) -> None:
    """Forget the collected parts (the journal's compaction failed)."""
    _compacting.pop(_key(directory), None)


def check(directory: str | os.PathLike[str]) -> dict[str, Any]:
    """Check a memory without changing it: ``{"intact": bool, "problems":
    [...], "transactions": n, "snapshot_parts": n}``."""
    out: dict[str, Any] = {"memory": str(directory), "problems": []}
    try:
        with Store(directory, writer=False) as store:
            out["problems"] += [f"{store.path}: SQLite: {p}" for p in store.integrity()]
            out["problems"] += store.packed_problems()
            txs = parts = 0
            try:
                for record in store.records():
                    if record[0] == "tx":
                        txs += 1
                    else:
                        parts += 1
            except StoreDamaged as err:
                out["problems"].append(err.problem)
            out.update(transactions=txs, snapshot_parts=parts)
    except StoreDamaged as err:
        out["problems"].append(err.problem)
    except StoreError as err:
        out["problems"].append(str(err))
    out["intact"] = not out["problems"]
    return out


def recover(directory: str | os.PathLike[str], out: str | os.PathLike[str]) -> dict[str, Any]:
    """Salvage a damaged memory into a new one: every intact snapshot part,
    and every intact transaction after them up to the first damaged or
    missing one.  ``out`` must hold no memory.  Returns what was kept and
    what was lost."""
    target = Path(out)
    if (target / DB_NAME).exists():
        raise StoreError(f"{target}: holds a memory already; recover into a new directory")
    source = Path(directory)
    if not (source / DB_NAME).is_file():
        raise NoStore(f"{source}: no memory here (no {DB_NAME})")
    db = sqlite3.connect(f"{(source / DB_NAME).absolute().as_uri()}?mode=ro", uri=True)
    kept: list[str] = []
    lost: list[int] = []
    txs: list[str] = []
    stopped = None
    try:
        covers = 0
        for part in range(1, _last(db, "SELECT max(part) FROM snapshot") + 1):
            row = _row(db, "SELECT part, covers, facts, crc FROM snapshot WHERE part = ?", part)
            if row is not None and row[3] == _crc("snapshot", *row[:3]):
                kept.append(row[2])
                covers = max(covers, int(row[1]))
            else:
                lost.append(part)
        seq = covers
        while stopped is None:
            seq += 1
            row = _row(db, "SELECT seq, ops, crc FROM tx WHERE seq = ?", seq)
            if row is None:
                last = _last(db, "SELECT max(seq) FROM tx")
                stopped = None if seq > last else f"transaction {seq} is missing or unreadable"
                break
            if row[2] != _crc("tx", row[0], row[1]):
                stopped = f"transaction {seq} is damaged"
            else:
                txs.append(row[1])
    finally:
        db.close()
    with Store(target) as new:
        if kept:
            new.compact(kept)
        for ops in txs:
            new.append(ops)
    return {"memory": str(source), "out": str(target), "snapshot_parts_kept": len(kept),
            "snapshot_parts_lost": lost, "transactions_kept": len(txs), "stopped_at": stopped}


def _row(db: sqlite3.Connection, sql: str, key: int) -> tuple[Any, ...] | None:
    """One row, or None when it is missing or cannot be read."""
    try:
        row = db.execute(sql, (key,)).fetchone()
    except _DAMAGE:
        return None
    return None if row is None else tuple(row)


def _last(db: sqlite3.Connection, sql: str) -> int:
    """A ``max(...)`` query's answer, 0 when none or unreadable."""
    try:
        row = db.execute(sql).fetchone()
    except _DAMAGE:
        return 0
    return 0 if row is None or row[0] is None else int(row[0])
