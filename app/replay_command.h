#pragma once
// suturesim replay REC [--verify] [--report OUT.json]: redo a recorded session headless.

#include <ostream>

#include "app/cli.h"

namespace app {

// Reads the recording, loads its scene file (which must still have the recorded text) with the
// recorded --set overrides and steps it the recorded number of steps, comparing the state hash
// at every recorded mark. Prints a summary to out; returns kExitBadInput for an unreadable
// recording or a missing or changed scene, kExitRunFailed (with a one-line reason on err) for a
// failed run, or with --verify for a divergence or a damaged recording, else kExitOk.
int replayCommand(const CliOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
