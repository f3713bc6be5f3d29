#pragma once
// suturesim run SCENE [--duration S] [--report OUT.json] [--set ...]: a headless run.

#include <ostream>

#include "app/cli.h"

namespace app {

// Runs the scene for its duration (or --duration), prints a summary to out and writes the
// report. Returns kExitOk, kExitRunFailed (NaN, divergence, solver failure; the report is still
// written) with a one-line reason on err, or kExitBadInput with every problem on err.
int runCommand(const CliOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
