#!/usr/bin/env bash
# SPAM's whole test suite: builds what is missing (incrementally), then runs the C++ unit
# tests (ctest) and the physics, MPI, restart, error and example tests (pytest).
set -uo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SPAM_BUILD:-$repo/build}
bash "$repo/tools/setup.sh" --no-example || exit 1

status=0
ctest --test-dir "$build" --output-on-failure || status=1
export SPAM_BUILD=$build
export PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH}
/usr/bin/python3 -m pytest -q -p no:cacheprovider "$repo/unittest/python" "$@" || status=1
exit $status
