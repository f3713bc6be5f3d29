#!/usr/bin/env bash
# Set up a fresh machine (Debian packages, Release build), then run the main job: the FRS dome
# knot-tying exercise played headless by its shipped trajectory, into a video and a report in
# out/. The exercise's window session is not built yet (its physics thread steps scenes only), so
# with a display too it runs headless; `run.sh --window` opens the window on the pendulum scene.
set -euo pipefail
cd "$(dirname "$0")"
source tools/setup.sh
mkdir -p out
bin="$SUTURESIM_BUILD/app/suturesim"
if [[ "${1:-}" == "--window" ]]; then
  shift
  "$bin" run assets/scenes/pendulum.yaml --report out/session.json "$@"
  exit
fi
traj=assets/trajectories/frs-dome-knot-attempt.yaml
"$bin" run frs-dome-knot --headless --script "$traj" --video out/frs-dome-knot.mp4 --size 960x540 \
  --report out/frs-dome-knot.json "$@"
echo "run.sh: FRS dome knot exercise played headless by $traj: video out/frs-dome-knot.mp4, report out/frs-dome-knot.json"
