"""The ``episodic`` command line: output, and one line with exit code 2 on bad input."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from pyengine.store import Store


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pyengine", *args],
                          capture_output=True, text=True, timeout=300)


def assert_one_line_error(proc: subprocess.CompletedProcess[str], *needles: str) -> None:
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0]


def test_frames_show_event() -> None:
    proc = run("frames", "show", "event")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("event  (generic frame)")
    for slot in ("action", "start_time", "end_time", "start_location", "end_location",
                 "other_information", "connected_events"):
        assert any(line.split()[:1] == [slot] for line in proc.stdout.splitlines())


def test_frames_show_from_memory_and_ontology(tmp_path: Path) -> None:
    onto = tmp_path / "drinks.pl"
    onto.write_text("generic(drink, [object], [volume-[type(number)]]).\n"
                    "instance(beer, drink, [class=beer, volume=0.5]).\n")
    Store(tmp_path / "m").close()                     # an empty memory
    proc = run("frames", "show", "beer", "--ontology", str(onto), "--memory", str(tmp_path / "m"))
    assert proc.returncode == 0, proc.stderr
    rows = {line.split()[0]: line.split() for line in proc.stdout.splitlines()[4:]}
    assert "isa: drink" in proc.stdout
    assert rows["volume"][-1] == "0.5" and rows["volume"][-2] == "drink"
    assert rows["class"][-2:] == ["object", "beer"]


def test_unknown_frame_is_one_line() -> None:
    assert_one_line_error(run("frames", "show", "glass"), "glass", "does not exist")


@pytest.mark.parametrize("text, needle", [
    ("generic(a, [], [x]).\nfoo(bar).\n", ":2: Domain error: `ontology_term'"),
    ("generic(a, [] [x]).\n", ":1:"),
    ("generic(a, [nothing], []).\n", "frame `nothing' does not exist"),
    ("generic(a, [], [x-[colourful]]).\n", "slot_facet"),
])
def test_malformed_ontology_is_one_line(tmp_path: Path, text: str, needle: str) -> None:
    onto = tmp_path / "bad.pl"
    onto.write_text(text)
    assert_one_line_error(run("frames", "show", "event", "--ontology", str(onto)), needle, "bad.pl")


def test_missing_ontology_file_is_one_line(tmp_path: Path) -> None:
    assert_one_line_error(run("frames", "show", "event", "--ontology", str(tmp_path / "no.pl")),
                          "no.pl", "no such ontology file")


def test_bad_arguments_are_one_line() -> None:
    assert_one_line_error(run("frames", "shw"), "invalid choice")
    assert_one_line_error(run(), "required")


def _imports(path: Path) -> set[str]:
    """The pyengine modules a source file imports (relative imports resolved)."""
    import ast

    package = ".".join(path.relative_to(ROOT).with_suffix("").parts)
    if path.name == "__init__.py":
        package = package.rsplit(".", 1)[0] + ".__init__"
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")[: -node.level] if node.level else []
            module = ".".join([*base, *(node.module.split(".") if node.module else [])])
            out.add(module)
            out.update(f"{module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m.startswith("pyengine")}


ROOT = Path(__file__).resolve().parents[1]


def test_the_library_never_imports_the_command_line() -> None:
    for path in sorted((ROOT / "pyengine").rglob("*.py")):
        rel = path.relative_to(ROOT / "pyengine")
        if rel.parts[0] == "cli" or rel.name == "__main__.py":
            continue
        assert not any(m == "pyengine.cli" or m.startswith("pyengine.cli.")
                       for m in _imports(path)), rel


def test_command_groups_import_only_the_shared_helpers() -> None:
    groups = [p for p in sorted((ROOT / "pyengine" / "cli").glob("*.py"))
              if p.stem not in ("__init__", "main", "common")]
    assert {p.stem for p in groups} >= {"frames", "memory", "topo"}
    for path in groups:
        cli = {m for m in _imports(path) if m.startswith("pyengine.cli.")}
        assert cli <= {"pyengine.cli.common"} | {f"pyengine.cli.common.{n}" for n in
                                                 ("Parser", "SubParsers", "UsageError",
                                                  "add_memory_options", "existing_memory",
                                                  "existing_file")}, (path.name, cli)
