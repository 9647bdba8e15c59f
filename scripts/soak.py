"""An hour (or --seconds) of random faults on memories: the counts the README reports.

Rounds of the faults of tests/faultlib.py, each round with new seeds, until
the time is up; one JSON object on stdout: how many faults of each kind were
injected and how they ended (``bad`` counts the ones that lost or invented
data, crashed or were not one line: it must be 0).  Progress on stderr.

    .venv/bin/python scripts/soak.py [--seconds 3600] [--seed 1]
"""
from __future__ import annotations

import argparse
import json
import logging
import random
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import faultlib  # noqa: E402

log = logging.getLogger("soak")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3600.0, help="how long (default an hour)")
    parser.add_argument("--seed", type=int, default=1, help="the first round's seed")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="soak: %(message)s")
    totals: dict[str, faultlib.Tally] = {}
    start = time.monotonic()
    rounds = 0
    while time.monotonic() - start < args.seconds:
        rng = random.Random(args.seed + rounds)
        with tempfile.TemporaryDirectory(prefix="soak-") as d:
            work = Path(d)
            for i, tally in enumerate([
                    faultlib.truncations(work / "t", stride=rng.randint(1, 3)),
                    faultlib.flips(work / "f", rng, 1000),
                    faultlib.kills(work / "k", rng, 3, compact=False),
                    faultlib.kills(work / "c", rng, 3, compact=True),
                    faultlib.full_disk(work / "d", 2),
                    faultlib.failed_fsync(work / "s", 1),
                    faultlib.scenario_mutations(work / "m", rng, 10)]):
                total = totals.setdefault(tally.kind, faultlib.Tally(tally.kind))
                total.injected += tally.injected
                for k, v in tally.outcomes.items():
                    total.outcomes[k] = total.outcomes.get(k, 0) + v
                total.examples += tally.examples[:5 - len(total.examples)]
        rounds += 1
        bad = sum(t.bad for t in totals.values())
        log.info("round %d done, %.0f s, %d faults, %d bad", rounds, time.monotonic() - start,
                 sum(t.injected for t in totals.values()), bad)
    report = {"seconds": round(time.monotonic() - start), "rounds": rounds,
              "faults": [t.as_dict() for t in totals.values()],
              "bad": sum(t.bad for t in totals.values())}
    print(json.dumps(report, indent=1))
    return 0 if report["bad"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
