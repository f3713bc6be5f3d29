#!/usr/bin/env bash
# Set up a fresh machine (Debian packages, Release build), then run the whole test suite.
# Extra arguments go to ctest, e.g. ./test.sh -R Cantilever
set -euo pipefail
cd "$(dirname "$0")"
source tools/setup.sh
cd "$SUTURESIM_BUILD"
ctest --output-on-failure -j "$(nproc)" --timeout 900 "$@"
