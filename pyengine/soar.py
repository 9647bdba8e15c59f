"""Soar's episodic memory (epmem) through soar-sml: store labelled episodes, recall a label.

A :class:`SoarMemory` is one Soar agent whose top state holds, for one
decision cycle each, an item described on its input-link; epmem stores
that cycle as an episode.  A query puts the same description, without the
label, under a cue; a rule makes the cue epmem's query and another copies
the label of the episode epmem retrieves to the output-link.  What an item
looks like as working memory is the caller's: a callback
``describe(root, item)`` makes its WMEs under ``root`` (an SML
``Identifier``), for storing and for querying alike.

The set-up (:data:`SETUP`): ``soar wait-snc on`` and ``soar stop-phase
input`` (one ``RunSelf(1)`` is one decision cycle, from input to input),
epmem learning on, encoding in the selection phase, graph-match off, and
``trigger none`` except for the one cycle an item is stored in
(``trigger dc``), so that queries store nothing.

Soar cannot delete episodes; to forget, close the memory and open another.
Every memory is an agent of one kernel per process (two kernels in one
process crash soar-sml 9.6.5 when the second shuts down); the kernel is
shut down with the last agent.

Examples
--------
>>> def describe(root, item):
...     for leaf in sorted(item):
...         root.CreateStringWME("leaf", leaf)
>>> with SoarMemory(describe) as soar:
...     _ = soar.store({"colour=red", "shape=round"}, "apple")
...     _ = soar.store({"colour=yellow", "shape=long"}, "banana")
...     soar.query({"colour=red"})[0], soar.episodes()
('apple', 2)
"""
from __future__ import annotations

import itertools
import logging
import time
from collections.abc import Callable
from types import TracebackType
from typing import Any, Generic, TypeVar

__all__ = ["SoarMemory", "SETUP", "RULES", "import_sml"]

log = logging.getLogger(__name__)

T = TypeVar("T")

SETUP: tuple[str, ...] = (
    "soar wait-snc on", "soar stop-phase input", "watch 0",
    "epmem --set learning on", "epmem --set phase selection",
    # graph-match on (the default) makes a cue with a perfect leaf match
    # unify structurally: exponential in the cue's same-attribute children
    # (21 s for one 8-effect event among 40 episodes), so it is off
    "epmem --set graph-match off",
    "epmem --set timers two",          # epmem_query: Soar's own query time
    "epmem --set trigger none")
"""The Soar commands every memory starts with."""

RULES = r"""
sp {epmem*query
   (state <s> ^superstate nil ^io.input-link.cue <c> ^epmem.command <cmd>)
-->
   (<cmd> ^query <c>)}
sp {epmem*result
   (state <s> ^superstate nil ^epmem.result.retrieved <r> ^io.output-link <ol>)
   (<r> ^io.input-link.event.label <l>)
-->
   (<ol> ^label <l>)}
sp {epmem*failure
   (state <s> ^superstate nil ^epmem.result.failure <f> ^io.output-link <ol>)
-->
   (<ol> ^failure true)}
"""
"""The productions: the cue becomes the query; the retrieved episode's label
(``^io.input-link.event.label``) goes to the output-link."""

_kernel: Any = None
_agents = 0
_names = itertools.count(1)


def import_sml() -> Any:
    """The ``soar_sml`` module, or an ImportError that says how to install it."""
    try:
        import soar_sml
    except ImportError as err:
        raise ImportError("Soar's episodic memory needs soar-sml: install the 'experiments' "
                          "extra (pip install -e '.[experiments]', or make setup)") from err
    return soar_sml


def _open_agent(sml: Any, name: str) -> tuple[Any, Any]:
    """A new agent in the process's kernel (created if there is none)."""
    global _kernel, _agents
    if _kernel is None:
        kernel = sml.Kernel.CreateKernelInCurrentThread(True, sml.Kernel.kSuppressListener)
        if kernel.HadError():
            raise RuntimeError(f"soar: {kernel.GetLastErrorDescription()}")
        _kernel = kernel
    agent = _kernel.CreateAgent(name)
    if agent is None:
        error = _kernel.GetLastErrorDescription()
        if _agents == 0:
            _kernel.Shutdown()
            _kernel = None
        raise RuntimeError(f"soar: {error}")
    _agents += 1
    return _kernel, agent


def _close_agent(agent: Any) -> None:
    global _kernel, _agents
    _kernel.DestroyAgent(agent)
    _agents -= 1
    if _agents == 0:
        _kernel.Shutdown()
        _kernel = None


class SoarMemory(Generic[T]):
    """One Soar agent's episodic memory, an episode per stored item.

    Parameters
    ----------
    describe : callable ``(root, item) -> None``
        Makes the item's WMEs under ``root``, an SML ``Identifier``: under
        ``^io.input-link.event`` to store it, under
        ``^io.input-link.cue.io.input-link.event`` to query with it.

    Attributes
    ----------
    version : str
        Soar's kernel version.
    """

    def __init__(self, describe: Callable[[Any, T], None]) -> None:
        self.sml = import_sml()
        self.describe = describe
        self.name = f"memory{next(_names)}"
        self.kernel, self.agent = _open_agent(self.sml, self.name)
        self._open = True
        try:
            for cmd in SETUP:
                self.command(cmd)
            self.command(RULES)
        except BaseException:
            self.close()
            raise
        self.input = self.agent.GetInputLink()
        self.version = str(self.kernel.GetSoarKernelVersion())
        log.debug("soar %s: agent %s open", self.version, self.name)

    def command(self, cmd: str) -> str:
        """Run a Soar command line; its output.

        Raises
        ------
        RuntimeError
            When Soar says the command failed.
        """
        out = self.agent.ExecuteCommandLine(cmd)
        if not self.agent.GetLastCommandLineResult():
            raise RuntimeError(f"soar: {cmd!r}: {out.strip()}")
        return str(out)

    def store(self, item: T, label: str | None) -> float:
        """Record ``item`` (with ``^label``, unless None) as one episode; the wall time it took."""
        t0 = time.perf_counter()
        self.command("epmem --set trigger dc")
        w = self.input.CreateIdWME("event")
        self.describe(w, item)
        if label is not None:
            w.CreateStringWME("label", label)
        self.agent.Commit()
        self.agent.RunSelf(1)
        self.command("epmem --set trigger none")
        elapsed = time.perf_counter() - t0
        w.DestroyWME()
        self.agent.Commit()
        return elapsed

    def query(self, item: T) -> tuple[str | None, float]:
        """The label of the episode epmem retrieves for ``item`` as a cue (None
        when it retrieves none, or one without a label); and the wall time."""
        t0 = time.perf_counter()
        cue = self.input.CreateIdWME("cue")
        ev = cue.CreateIdWME("io").CreateIdWME("input-link").CreateIdWME("event")
        self.describe(ev, item)
        self.agent.Commit()
        self.agent.RunSelf(1)
        label = None
        out = self.agent.GetOutputLink()
        if out is not None:
            for i in range(out.GetNumberChildren()):
                w = out.GetChild(i)
                if w.GetAttribute() == "label":
                    label = str(w.GetValueAsString())
        elapsed = time.perf_counter() - t0
        cue.DestroyWME()
        self.agent.Commit()
        self.agent.RunSelf(1)            # the query and its result retract (nothing stored)
        return label, elapsed

    def query_seconds(self) -> float:
        """Soar's own cumulative epmem query time (its timer, 0.1 ms steps)."""
        return float(self.command("epmem --timers epmem_query").split()[-1])

    def stats(self) -> str:
        """The text of ``epmem --stats``."""
        return self.command("epmem --stats")

    def episodes(self) -> int:
        """How many episodes are stored (epmem's ``Time`` less one)."""
        line = next(x for x in self.stats().splitlines() if x.startswith("Time:"))
        return int(line.split()[-1]) - 1

    def close(self) -> None:
        """Destroy the agent (and the kernel with the last agent); idempotent."""
        if self._open:
            self._open = False
            _close_agent(self.agent)
            log.debug("soar: agent %s closed", self.name)

    def __enter__(self) -> SoarMemory[T]:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
