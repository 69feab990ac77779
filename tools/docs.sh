#!/usr/bin/env bash
# Build the SPAM manual (doc/) as HTML into build/html, warnings as errors and every reference
# checked (-n).  Needs Debian's python3-sphinx, python3-myst-parser and python3-sphinx-rtd-theme
# (tools/setup.sh installs them).  Options pass through to sphinx-build.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${SPAM_BUILD:-$repo/build}/html
/usr/bin/python3 -m sphinx -W -n --keep-going -q -b html -d "$out/.doctrees" "$repo/doc" "$out" "$@"
echo "docs: $out/index.html"
