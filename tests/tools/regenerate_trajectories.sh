#!/usr/bin/env bash
# The shipped knot trajectories are tools/knot_trajectory.py's output: regenerate each (its header
# names the shipped path, so it is written under a scratch copy of that path) and compare byte for
# byte, so that a change to the tool that moves a shipped key fails here, not in a long physics test.
set -euo pipefail
root="$1"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/assets/trajectories"
status=0
for name in first-throw tightened-throw air-knot cut-tails; do
  file="assets/trajectories/frs-dome-knot-$name.yaml"
  (cd "$scratch" && python3 "$root/tools/knot_trajectory.py" "$name" "$file")
  if ! cmp -s "$scratch/$file" "$root/$file"; then
    echo "$file differs from 'python3 tools/knot_trajectory.py $name $file':" >&2
    diff "$root/$file" "$scratch/$file" | head -n 6 >&2 || true
    status=1
  fi
done
exit $status
