#!/usr/bin/env bash
# Every result of Nugent & Posch (2000) as figures and a "paper vs this run" table:
#   bash tools/reproduce.sh quick [--out DIR] [--np N] [--jobs J]  # minutes
#   bash tools/reproduce.sh full  [--out DIR] [--np N]      # the paper's parameters: hours (doc/reproduce.md)
#   bash tools/reproduce.sh full --only drops --np 2        # one group (drops: 31 min on 2 cores)
#   bash tools/reproduce.sh full --estimate                 # time a few hundred steps per job
#   bash tools/reproduce.sh full --only 3d --np 2           # the 3d group (quick mode: only when asked)
#   bash tools/reproduce.sh full --np 8 --plan              # DIR/jobs.json for workflow/Snakefile, and
#                                                           # how long each group takes (no run)
# J runs at a time on N ranks each (default J = cores / N).  Interrupted, the same command goes
# on: a finished run whose script, variables, rank count and binary are unchanged is reused,
# an unfinished one resumes from its last checkpoint.
# Builds build/lmp first if it is missing.  See doc/reproduce.md.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SPAM_BUILD:-$repo/build}
[ -x "$build/lmp" ] || bash "$repo/tools/setup.sh" --no-example
export SPAM_LMP=${SPAM_LMP:-$build/lmp}
export PYTHONPATH=$repo/python:$build/python${PYTHONPATH:+:$PYTHONPATH}
exec /usr/bin/python3 -m spam_analysis.reproduce "$@"
