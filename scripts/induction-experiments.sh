#!/usr/bin/env bash
# The induction experiments of the README (issue 8), end to end: table 6.1
# on the household benchmark with the baselines, and the stress sweeps
# (every learner and baseline, on the same splits).  JSON and PNG files
# go to docs/experiments/ (or $1); progress on stderr.  About 25 minutes
# on 2 cores (1970 s at 17e10ce, 1532 s at bd8f8d1, 1561 s at 1927a13).
set -euo pipefail
out=${1:-docs/experiments}
mkdir -p "$out"
episodic=${EPISODIC:-.venv/bin/episodic}
household=ontology/benchmark/household.pl
workers=${WORKERS:-2}
run() { local name=$1 start=$SECONDS; shift; echo "# $name: episodic $*" >&2
        "$episodic" -v "$@" --workers "$workers" --baselines \
            --json --plot "$out/$name.png" > "$out/$name.json"
        echo "# $name: $((SECONDS - start)) s" >&2; }

# table 6.1: 40 types, 10 seeds, 40 instances a type (30 for training),
# without stress: the two modes (training by vote, for noise, is in the
# sweeps, at level 0 too)
run table_6_1 experiment learn --benchmark "$household" --seeds 10 --per-type 40 --train 30 \
    --learner project --learner thesis
# the sweeps on the example's three types, 10 seeds
run example_distraction experiment sweep distraction 0,0.3,0.6,0.9 --seeds 10
run example_missing experiment sweep missing 0,0.05,0.1,0.2,0.4 --seeds 10
run example_misclassified experiment sweep misclassified 0,0.01,0.05 --seeds 10
# the household benchmark at the levels of the goals: distraction on 2
# seeds (7 minutes), missing data and misclassified labels on 1 seed each,
# the two side by side
run household_distraction experiment sweep distraction 0.6 --benchmark "$household" --seeds 2 --per-type 40
workers=1
run household_missing experiment sweep missing 0.1 --benchmark "$household" --seeds 1 --per-type 40 &
missing=$!
run household_misclassified experiment sweep misclassified 0.05 --benchmark "$household" --seeds 1 --per-type 40 &
misclassified=$!
wait "$missing"; wait "$misclassified"
# 6.2.3.2: event-sequence lengths with critical states and with every action critical
scenarios=${SCENARIOS:-../shared/scenarios}
echo "# critical: episodic experiment critical $scenarios/*.pl" >&2
"$episodic" experiment critical "$scenarios"/*.pl --json > "$out/critical.json"
echo "# all: $SECONDS s" >&2
