// suturesim: the command-line entry point; parses the arguments and dispatches to a command.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/bench/bench_command.h"
#include "app/cli.h"
#include "app/replay_command.h"
#include "app/run_command.h"
#include "app/validate_command.h"

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const app::CliParse parse = app::parseCli(args);
    if (!parse.options) {
      std::cerr << "suturesim: " << parse.error << "\n";
      return app::kExitBadInput;
    }
    const app::CliOptions& options = *parse.options;
    switch (options.command) {
      case app::Command::Help:
        std::cout << app::usageText();
        return app::kExitOk;
      case app::Command::Version:
        std::cout << app::versionText();
        return app::kExitOk;
      case app::Command::Run:
        return app::runCommand(options, std::cout, std::cerr);
      case app::Command::Validate:
        return app::validateCommand(options, std::cout, std::cerr);
      case app::Command::Bench:
        return app::benchCommand(options, std::cout, std::cerr);
      case app::Command::Replay:
        return app::replayCommand(options, std::cout, std::cerr);
    }
  } catch (const std::exception& e) {
    std::cerr << "suturesim: internal error: " << e.what() << "\n";
  }
  return app::kExitRunFailed;
}
