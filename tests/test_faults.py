"""The fault-injection suite (issue 9): faults of every kind, none may lose or invent data.

Each test injects one kind of fault (tests/faultlib.py) into memories of
its own and asserts that no fault lost an acknowledged transaction, opened
a damaged memory with other data, crashed, or was reported in more than
one line.  The whole suite runs in well under a minute; ``make soak`` runs
the same faults for an hour (scripts/soak.py).
"""
from __future__ import annotations

import random
import shutil
from pathlib import Path

import pytest

import faultlib

pytestmark = pytest.mark.skipif(not faultlib.SCENARIOS.is_dir(),
                                reason="needs ../shared/scenarios")


def _check(tally: faultlib.Tally, *good: str) -> None:
    assert tally.injected > 0
    assert tally.bad == 0, tally.as_dict()
    assert set(tally.outcomes) <= set(good), tally.as_dict()


def test_truncation_at_every_byte(tmp_path: Path) -> None:
    tally = faultlib.truncations(tmp_path)
    _check(tally, "refused", "same")
    assert tally.outcomes.get("refused", 0) > 0


def test_random_bit_flips(tmp_path: Path) -> None:
    tally = faultlib.flips(tmp_path, random.Random(9), 1500)
    _check(tally, "refused", "same")
    assert tally.outcomes.get("refused", 0) > 0       # some hit what is read


@pytest.mark.parametrize("compact", [False, True], ids=["writes", "compaction"])
def test_kill_9_at_random_moments(tmp_path: Path, compact: bool) -> None:
    _check(faultlib.kills(tmp_path, random.Random(3), 4, compact=compact), "kept")


def test_full_disk_then_go_on(tmp_path: Path) -> None:
    _check(faultlib.full_disk(tmp_path, 3), "refused")


@pytest.mark.skipif(shutil.which("cc") is None,
                    reason="no C compiler (cc) to build the fsync shim with")
def test_failed_fsync_is_never_durable(tmp_path: Path) -> None:
    _check(faultlib.failed_fsync(tmp_path, 2), "refused")


def test_mutated_scenarios(tmp_path: Path) -> None:
    tally = faultlib.scenario_mutations(tmp_path, random.Random(5), 24)
    _check(tally, "refused", "accepted")
    assert tally.outcomes.get("refused", 0) > 0
