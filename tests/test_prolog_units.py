"""Run the plunit suites that live beside the Prolog code, one pytest test each."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from pyengine.bridge import prolog_dir, swipl_executable

PROLOG = Path(prolog_dir())
SUITES = sorted(p.stem for p in PROLOG.glob("*.plt"))


@pytest.mark.parametrize("suite", SUITES)
def test_plunit_suite(suite: str, tmp_path: Path) -> None:
    goal = (f"load_files(['{suite}.pl'], [if(not_loaded)]), "
            f"load_test_files([]), (run_tests({suite}) -> halt(0) ; halt(1))")
    # the suite's temporary files go to a folder of the test's own, which
    # it must leave empty
    env = {**os.environ, "TMP": str(tmp_path), "TMPDIR": str(tmp_path)}
    proc = subprocess.run([swipl_executable(), "-q", "-g", goal, "-t", "halt(2)"],
                          cwd=PROLOG, capture_output=True, text=True, timeout=600, env=env)
    failures = "\n".join(line for line in (proc.stdout + proc.stderr).splitlines()
                         if "passed" not in line)
    assert proc.returncode == 0, f"plunit suite {suite} failed:\n{failures}"
    assert list(tmp_path.iterdir()) == [], f"plunit suite {suite} left files behind"


def test_every_module_has_a_suite_or_is_covered() -> None:
    # the suites found must be the ones we expect to run, so a missing or
    # renamed .plt file shows up as a failure here rather than silently
    assert {"frames", "journal", "ontology"} <= set(SUITES)
