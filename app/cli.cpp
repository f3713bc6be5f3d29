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

bool parseInt(const std::string& s, long lo, long hi, int& out) {
  long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}

// "1280x720": both even (H.264 with 4:2:0 chroma), 16 to 8192 pixels.
bool parseSize(const std::string& s, int& width, int& height) {
  const std::size_t x = s.find('x');
  if (x == std::string::npos) return false;
  return parseInt(s.substr(0, x), 16, 8192, width) && parseInt(s.substr(x + 1), 16, 8192, height) &&
         width % 2 == 0 && height % 2 == 0;
}

bool parseSeconds(const std::string& s, double& out) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v) || v < 0)
    return false;
  out = v;
  return true;
}

// bench [--quick] [--csv OUT.csv] [--plot OUT.png]
CliParse parseBench(const std::vector<std::string>& args) {
  CliOptions o;
  o.command = Command::Bench;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string arg = args[i], value;
    bool haveValue = false;
    if (const std::size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      haveValue = true;
    }
    if (arg == "-h" || arg == "--help") {
      CliOptions help;
      return CliParse{help, {}};
    }
    if (arg == "--quick") {
      if (haveValue) return fail("--quick takes no value");
      o.quick = true;
      continue;
    }
    if (arg != "--csv" && arg != "--plot") {
      if (!arg.empty() && arg[0] == '-') return fail("bench: unknown option '" + arg + "' (try 'suturesim --help')");
      return fail("bench: unexpected argument '" + arg + "' (bench takes no scene)");
    }
    if (!haveValue) {
      if (i + 1 >= args.size()) return fail("bench: option '" + arg + "' needs a value");
      value = args[++i];
    }
    if (value.empty()) return fail(arg + ": the path is empty");
    (arg == "--csv" ? o.csv : o.plot) = value;
  }
  return CliParse{o, {}};
}

}  // namespace

std::string usageText() {
  return "usage: suturesim <command> [options]\n"
         "\n"
         "commands:\n"
         "  run SCENE [--duration S] [--report OUT.json] [--set key=value ...]\n"
         "        run the scene headless for S seconds (default: the scene's duration), print a\n"
         "        summary and write the JSON report\n"
         "        With a display (DISPLAY set) and without --headless it opens the trainer's\n"
         "        window; the session's report is written when the window closes.\n"
         "  run EXERCISE [--script TRAJ.yaml] [--record OUT.rec] [--video OUT.mp4] [--report OUT.json]\n"
         "        run an exercise (a config path, or frs-dome-knot) headless: to the end of its\n"
         "        script plus 0.5 s, else to its time limit; the report adds its phase, knot,\n"
         "        completion and score; with a display and without --headless, in the window\n"
         "  validate SCENE|EXERCISE|TRAJ [--set key=value ...]\n"
         "        check a scene file, an exercise config (a YAML path, or a shipped exercise:\n"
         "        frs-dome-knot) or a scripted trajectory; print every problem as\n"
         "        file:line:column: message\n"
         "  replay REC [--verify] [--report OUT.json] [--video OUT.mp4 [--fps F] [--size WxH]]\n"
         "        replay a recording (run --record) headless from its scene file or exercise\n"
         "        config; --verify fails unless every recorded state hash matches and the\n"
         "        recording is intact; --video renders it as a headless run does\n"
         "  bench [--quick] [--csv OUT.csv] [--plot OUT.png]\n"
         "        speed against accuracy: this method and its alternatives on the validation\n"
         "        scenes; a CSV row per run and a PNG chart (gnuplot); --quick: about 30 s\n"
         "\n"
         "options:\n"
         "  --set key=value   change a value of the scene file before it is read, e.g.\n"
         "                    --set thread.segments=80 or --set loads.0.force=[0,0,-15]\n"
         "  --duration S      simulated time [s], instead of the scene's duration\n"
         "  --report OUT.json write the run report (health, timings, breaks, final state)\n"
         "  --script TRAJ.yaml  headless: drive the instruments by a scripted trajectory (until\n"
         "                    the instruments exist, a closed left / right driver jaw holds the\n"
         "                    thread's first / last node)\n"
         "  --record OUT.rec  record the session (config text, time step, instrument targets of\n"
         "                    every step, state hash every simulated second); headless or\n"
         "                    the window (the session since the last reset)\n"
         "  --headless        no window, even with a display\n"
         "  --video OUT.mp4   record H.264 video (ffmpeg), one frame per 1/FPS of simulated time\n"
         "  --fps N           video frames per simulated second (default 30)\n"
         "  --size WxH        image size in pixels, even numbers (default 1280x720)\n"
         "  --screenshot OUT.png  write one frame; --at T picks its simulated time (default:\n"
         "                    the end; in the window: the last frame)\n"
         "  --frames N        close the window after N frames\n"
         "  --udp-port N      window: read instrument poses from UDP datagrams on 127.0.0.1:N\n"
         "  --measure-fps N  render N frames with the physics in its own thread, print FPS\n"
         "  --cues FILE.yaml  colour cues (see assets/colour_cues.yaml)\n"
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
  } else if (command == "replay") {
    o.command = Command::Replay;
  } else if (command == "bench") {
    return parseBench(args);
  } else if (!command.empty() && command[0] == '-') {
    return fail("unknown option '" + command + "' (try 'suturesim --help')");
  } else {
    return fail("unknown command '" + command + "' (commands: run, validate, replay, bench; try 'suturesim --help')");
  }

  const bool run = o.command == Command::Run;
  const bool replay = o.command == Command::Replay;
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
    static const char* const kRunOptions[] = {"--duration", "--report", "--headless", "--video", "--fps",
                                              "--size", "--screenshot", "--at", "--udp-port", "--frames",
                                              "--measure-fps", "--cues", "--record", "--script"};
    bool runOption = false;
    for (const char* name : kRunOptions) runOption |= arg == name;
    if (replay) {
      // replay REC [--headless] [--verify] [--report OUT.json] [--video OUT.mp4 --fps F --size WxH]
      if (arg == "--headless" || arg == "--verify") {
        if (haveValue) return fail(arg + " takes no value");
        (arg == "--verify" ? o.verify : o.headless) = true;
        continue;
      }
      if (arg != "--report" && arg != "--video" && arg != "--fps" && arg != "--size")
        return fail("replay: option '" + arg +
                    "' is not for 'replay' (it takes --verify, --report, --headless, --video, --fps, --size)");
    } else if (arg == "--verify") {
      return fail(command + ": option '--verify' is only for 'replay'");
    } else if (!(arg == "--set" || (run && runOption))) {
      if (runOption) return fail(command + ": option '" + arg + "' is only for 'run'");
      return fail(command + ": unknown option '" + arg + "' (try 'suturesim --help')");
    }
    if (arg == "--headless") {
      if (haveValue) return fail("--headless takes no value");
      o.headless = true;
      continue;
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
    } else if (arg == "--report" || arg == "--record") {
      if (value.empty()) return fail(arg + ": the path is empty");
      (arg == "--report" ? o.report : o.record) = value;
    } else if (arg == "--video" || arg == "--screenshot" || arg == "--cues" || arg == "--script") {
      if (value.empty()) return fail(arg + ": the path is empty");
      (arg == "--video" ? o.video : arg == "--screenshot" ? o.screenshot : arg == "--cues" ? o.colorCues : o.script) = value;
    } else if (arg == "--fps") {
      double f = 0;
      if (!parseSeconds(value, f) || !(f >= 1 && f <= 240))
        return fail("--fps '" + value + "': expected a number of frames per second from 1 to 240");
      o.fps = f;
    } else if (arg == "--size") {
      if (!parseSize(value, o.width, o.height))
        return fail("--size '" + value + "': expected WxH with even numbers from 16 to 8192, e.g. 1280x720");
    } else if (arg == "--at") {
      double t = 0;
      if (!parseSeconds(value, t)) return fail("--at '" + value + "': expected a non-negative number of seconds");
      o.screenshotAt = t;
    } else if (arg == "--udp-port") {
      int port = 0;
      if (!parseInt(value, 1, 65535, port)) return fail("--udp-port '" + value + "': expected a port from 1 to 65535");
      o.udpPort = port;
    } else if (arg == "--frames" || arg == "--measure-fps") {
      int n = 0;
      if (!parseInt(value, 1, 100000000, n)) return fail(arg + " '" + value + "': expected a positive number of frames");
      (arg == "--frames" ? o.frames : o.measureFpsFrames) = n;
    }
  }
  if (o.scene.empty() && replay) return fail("replay: missing the REC argument (a .rec recording)");
  if (o.scene.empty()) return fail(command + ": missing the SCENE argument (a scene .yaml file)");
  if (o.screenshotAt && o.screenshot.empty()) return fail("--at needs --screenshot OUT.png");
  return CliParse{o, {}};
}

}  // namespace app
