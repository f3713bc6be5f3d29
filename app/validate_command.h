#pragma once
// suturesim validate SCENE|EXERCISE|TRAJ [--set ...]: check a scene file, an exercise config or a
// scripted trajectory.

#include <ostream>
#include <string>

#include "app/cli.h"

namespace app {

// The file for a command-line argument: the path itself when it exists, else the config of the
// shipped exercise of that name (frs-dome-knot), else the argument unchanged.
std::string resolveConfigPath(const std::string& argument);

// An exercise config (a YAML file with a top-level `exercise` key) is checked with everything it
// names, a trajectory (top-level `keyframes`) as one; anything else is read as a scene. Prints every problem to err (file:line:column:
// message) and returns kExitBadInput, or prints "FILE: ok (...)" to out and returns kExitOk.
int validateCommand(const CliOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
