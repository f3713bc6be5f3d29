#!/usr/bin/env bash
# Set up a fresh machine (Debian packages, Release build), then run the main job: for now the
# headless validation run of the 5 N stretch scene, which writes out/stretch-5n.json.
set -euo pipefail
cd "$(dirname "$0")"
source tools/setup.sh
mkdir -p out
"$SUTURESIM_BUILD/app/suturesim" run assets/scenes/stretch-5n.yaml --report out/stretch-5n.json "$@"
echo "run.sh: report written to out/stretch-5n.json"
