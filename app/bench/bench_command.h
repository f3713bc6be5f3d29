#pragma once
// suturesim bench [--quick] [--csv OUT.csv] [--plot OUT.png]: the speed against accuracy sweep.

#include <ostream>

#include "app/cli.h"

namespace app {

int benchCommand(const CliOptions& options, std::ostream& out, std::ostream& err);

}  // namespace app
