"""Input checked whole before anything changes (issue 9): scenarios, ontologies, API terms."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from pyengine.errors import EngineError
from pyengine.frames import Compound
from pyengine.memory import Memory
from pyengine.store import DB_NAME

SCENARIOS = Path(__file__).resolve().parents[2] / "shared" / "scenarios"
needs_scenarios = pytest.mark.skipif(not SCENARIOS.is_dir(), reason="needs ../shared/scenarios")

SNAP = "snapshot('2026-03-02T08:40:00', kitchen, [{}])."

BAD = {
    "nested 100,000 deep": (SNAP.format("f(" * 100000 + "a" + ")" * 100000), "term_depth(1000)"),
    "nested through operators": (SNAP.format("- " * 5000 + "a"), "term_depth(1000)"),
    "a number argument": (SNAP.format("on(3, floor)"), "scenario_clause"),
    "a string argument": (SNAP.format('on("s", floor)'), "scenario_clause"),
    "a list argument": (SNAP.format("on([a], floor)"), "scenario_clause"),
    "a compound argument": (SNAP.format("on(f(x), floor)"), "scenario_clause"),
    "an unterminated comment": ("/* never closed", "unterminated_block_comment"),
    # a quote closed by one a later line opens: the reader's own syntax
    # error, where it finds it (the next line)
    "a quote closed later": ("region('kitchen).", "Syntax error", 2),
    "a directive": (":- halt.", "scenario_clause"),
}


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args], capture_output=True,
                          text=True, timeout=300)


@needs_scenarios
@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_is_refused_in_one_line_before_anything_changes(tmp_path: Path,
                                                                  case: str) -> None:
    text, why, *offset = BAD[case]
    good = (SCENARIOS / "fallen_fruit.pl").read_text().splitlines()
    # the bad clause after some good snapshots: nothing before it may be fed in
    i = next(k for k, line in enumerate(good) if line.startswith("snapshot(")) + 6
    bad = tmp_path / "bad.pl"
    bad.write_text("\n".join(good[:i] + [text] + good[i:]) + "\n")
    memory = tmp_path / "memory"
    assert _run("run", str(SCENARIOS / "friend_visits.pl"), "--memory", str(memory)).returncode == 0
    before = (memory / DB_NAME).read_bytes()
    proc = _run("run", str(bad), "--memory", str(memory))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    line = i + (offset[0] if offset else 1)
    assert f"{bad}:{line}:" in lines[0] and why in lines[0], lines[0]     # :LINE: or :LINE:COL:
    assert (memory / DB_NAME).read_bytes() == before


@pytest.mark.parametrize("text, why", [("region('kitchen).", "unterminated_quoted_atom"),
                                       ('region(k).\nscenario(s, "no end).', "unterminated_string")])
def test_a_quote_never_closed_names_its_line(tmp_path: Path, text: str, why: str) -> None:
    bad = tmp_path / "bad.pl"
    bad.write_text("region(a).\n" + text + "\n")
    proc = _run("run", str(bad))
    assert proc.returncode == 2
    line = len(text.splitlines()) + 1
    assert proc.stderr.strip().splitlines() == [f"episodic: {bad}:{line}: Syntax error: {why}"]


def test_non_utf8_is_one_line_without_warnings(tmp_path: Path) -> None:
    bad = tmp_path / "latin1.pl"
    bad.write_bytes(b"region(kitchen).\nregion(k\xfcche).\n")
    proc = _run("run", str(bad))
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        f"episodic: {bad}:2: Domain error: `utf8_text' expected, found `byte('0xfc')'"]


def test_an_ontology_is_checked_as_a_scenario_is(tmp_path: Path) -> None:
    onto = tmp_path / "onto.pl"
    onto.write_text("generic(drink, [object], []).\n/* no end\n")
    proc = _run("frames", "show", "drink", "--ontology", str(onto))
    assert proc.returncode == 2 and f"{onto}:2:" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_the_api_refuses_what_a_scenario_may_not_hold() -> None:
    with Memory() as memory:
        with pytest.raises(EngineError, match="observed_atom"):
            memory.observe("2026-03-02T08:40:00", "kitchen", [Compound("on", (3, "floor"))])
        deep: object = "a"
        for _ in range(500):
            deep = Compound("f", (deep,))
        with pytest.raises(EngineError, match="nested deeper than 1000"):
            for _ in range(600):
                deep = Compound("f", (deep,))
            memory.observe("2026-03-02T08:40:00", "kitchen", [deep])
        assert memory.episode_count() == 0
