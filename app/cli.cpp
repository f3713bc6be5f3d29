#include "app/cli.h"

#include <charconv>
#include <cmath>

#include "engine/scene/scene.h"

#ifndef SUTURESIM_VERSION
#define SUTURESIM_VERSION "unknown"
#endif

namespace app {
namespace {

CliParse fail(std::string message) { return CliParse{std::nullopt, std::move(message)}; }

bool parseSeconds(const std::string& s, double& out) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v) || v < 0)
    return false;
  out = v;
  return true;
}

}  // namespace

std::string usageText() {
  return "usage: suturesim <command> [options]\n"
         "\n"
         "commands:\n"
         "  run SCENE [--duration S] [--report OUT.json] [--set key=value ...]\n"
         "        run the scene headless for S seconds (default: the scene's duration), print a\n"
         "        summary and write the JSON report\n"
         "  validate SCENE [--set key=value ...]\n"
         "        check the scene file; print every problem as file:line:column: message\n"
         "\n"
         "options:\n"
         "  --set key=value   change a value of the scene file before it is read, e.g.\n"
         "                    --set thread.segments=80 or --set loads.0.force=[0,0,-15]\n"
         "  --duration S      simulated time [s], instead of the scene's duration\n"
         "  --report OUT.json write the run report (health, timings, breaks, final state)\n"
         "  -h, --help        print this help\n"
         "  --version         print the version\n"
         "\n"
         "exit status: 0 success, 1 failed run (NaN, divergence or solver failure),\n"
         "             2 bad command line or scene\n";
}

std::string versionText() { return std::string("suturesim ") + SUTURESIM_VERSION + "\n"; }

CliParse parseCli(const std::vector<std::string>& args) {
  if (args.empty()) return fail("missing command (try 'suturesim --help')");
  CliOptions o;
  const std::string& command = args[0];
  if (command == "-h" || command == "--help" || command == "help") {
    o.command = Command::Help;
    return CliParse{o, {}};
  }
  if (command == "--version") {
    o.command = Command::Version;
    return CliParse{o, {}};
  }
  if (command == "run") {
    o.command = Command::Run;
  } else if (command == "validate") {
    o.command = Command::Validate;
  } else if (!command.empty() && command[0] == '-') {
    return fail("unknown option '" + command + "' (try 'suturesim --help')");
  } else {
    return fail("unknown command '" + command + "' (commands: run, validate; try 'suturesim --help')");
  }

  const bool run = o.command == Command::Run;
  bool onlyPositional = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string arg = args[i];
    if (!onlyPositional && arg == "--") {
      onlyPositional = true;
      continue;
    }
    if (onlyPositional || arg.empty() || arg[0] != '-' || arg == "-") {
      if (!o.scene.empty()) return fail(command + ": unexpected argument '" + arg + "' (one scene only)");
      o.scene = arg;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      CliOptions help;
      help.command = Command::Help;
      return CliParse{help, {}};
    }
    // --name=value or --name value.
    std::string value;
    bool haveValue = false;
    if (const std::size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      haveValue = true;
    }
    const bool known = arg == "--set" || (run && (arg == "--duration" || arg == "--report"));
    if (!known) {
      if (arg == "--duration" || arg == "--report")
        return fail(command + ": option '" + arg + "' is only for 'run'");
      return fail(command + ": unknown option '" + arg + "' (try 'suturesim --help')");
    }
    if (!haveValue) {
      if (i + 1 >= args.size()) return fail(command + ": option '" + arg + "' needs a value");
      value = args[++i];
    }
    if (arg == "--set") {
      std::string why;
      if (!engine::isOverrideSyntaxValid(value, &why)) return fail("--set '" + value + "': " + why);
      o.overrides.push_back(value);
    } else if (arg == "--duration") {
      double d = 0;
      if (!parseSeconds(value, d))
        return fail("--duration '" + value + "': expected a non-negative number of seconds");
      o.duration = d;
    } else if (arg == "--report") {
      if (value.empty()) return fail("--report: the path is empty");
      o.report = value;
    }
  }
  if (o.scene.empty()) return fail(command + ": missing the SCENE argument (a scene .yaml file)");
  return CliParse{o, {}};
}

}  // namespace app
