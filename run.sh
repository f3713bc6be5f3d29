#!/usr/bin/env bash
# Set up a fresh machine (Debian packages, Release build), then run the main job, the FRS dome
# knot-tying exercise: with a display, in the trainer's window (the devices drive the needle
# drivers); without one (or if the window cannot open), played headless by its shipped trajectory
# into a video and a report in out/.
set -euo pipefail
cd "$(dirname "$0")"
source tools/setup.sh
mkdir -p out
bin="$SUTURESIM_BUILD/app/suturesim"
if [[ -n "${DISPLAY:-}" ]]; then
  status=0
  "$bin" run frs-dome-knot --report out/session.json "$@" 2>out/window.err || status=$?
  cat out/window.err >&2
  if ! grep -q "running headless" out/window.err; then
    ((status == 0)) && echo "run.sh: window closed; session report in out/session.json"
    exit "$status"
  fi
fi
# The shipped trajectory ties the knot's first throw (README, Exercises); it needs 120 segments.
traj=assets/trajectories/frs-dome-knot-first-throw.yaml
"$bin" run frs-dome-knot --headless --set thread.segments=120 --script "$traj" --video out/frs-dome-knot.mp4 \
  --size 960x540 --report out/frs-dome-knot.json "$@"
echo "run.sh: no display; the FRS dome knot exercise played headless by $traj:" \
  "video out/frs-dome-knot.mp4, report out/frs-dome-knot.json"
