#!/usr/bin/env bash
# Set up a fresh machine (Debian packages, Release build), then run the main job: with a display,
# the trainer's window on the default scene; without one (or if the window cannot open), a short
# headless video and report of it in out/.
set -euo pipefail
cd "$(dirname "$0")"
source tools/setup.sh
mkdir -p out
scene=assets/scenes/pendulum.yaml
bin="$SUTURESIM_BUILD/app/suturesim"
if [[ -n "${DISPLAY:-}" ]]; then
  status=0
  "$bin" run "$scene" --report out/session.json "$@" 2>out/window.err || status=$?
  cat out/window.err >&2
  if ! grep -q "running headless" out/window.err; then
    ((status == 0)) && echo "run.sh: window closed; session report in out/session.json"
    exit "$status"
  fi
fi
"$bin" run "$scene" --headless --duration 3 --video out/pendulum.mp4 --report out/pendulum.json "$@"
echo "run.sh: no display; headless video in out/pendulum.mp4, report in out/pendulum.json"
