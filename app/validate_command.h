#pragma once
// suturesim validate SCENE [--set ...]: check a scene file.

#include <ostream>

#include "app/cli.h"

namespace app {

// Prints every problem to err (file:line:column: message) and returns kExitBadInput, or prints
// "SCENE: ok (N segments, duration S s)" to out and returns kExitOk.
int validateCommand(const CliOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
