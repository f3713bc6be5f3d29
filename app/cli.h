#pragma once
// The command line: parsed into a CliOptions, or a one-line error.

#include <optional>
#include <string>
#include <vector>

namespace app {

// Exit status of the executable.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed =
    1;  ///< NaN, divergence or solver failure (or the report could not be written)
inline constexpr int kExitBadInput = 2;  ///< bad command line or scene

enum class Command {
  Help,      ///< print the usage text
  Version,   ///< print the version
  Run,       ///< run a scene headless
  Validate,  ///< check a scene file
  Bench,     ///< the speed against accuracy sweep
  Replay,    ///< replay a recording headless (and check its state hashes)
};

struct CliOptions {
  Command command = Command::Help;
  std::string scene;                   ///< the scene file (run, validate), the recording (replay)
  std::optional<double> duration;      ///< --duration: overrides the scene's [s] (run)
  std::string report;                  ///< --report: JSON report path (run)
  std::string record;                  ///< --record OUT.rec: session recording (headless run)
  std::string script;                  ///< --script TRAJ.yaml: scripted instrument targets (headless run)
  bool verify = false;                 ///< --verify: a replay fails unless every state hash matches
  std::vector<std::string> overrides;  ///< --set key=value, in order

  // Window, rendering and video (run).
  bool headless = false;               ///< --headless: no window even with a display
  std::string video;                   ///< --video OUT.mp4
  double fps = 30;                     ///< --fps: video frames per simulated second
  int width = 1280;                    ///< --size WxH [px]
  int height = 720;
  std::string screenshot;              ///< --screenshot OUT.png
  std::optional<double> screenshotAt;  ///< --at T: simulated time of the screenshot [s]
  std::optional<int> udpPort;          ///< --udp-port N: pose stream on 127.0.0.1:N (window)
  std::optional<int> frames;           ///< --frames N: the window closes after N frames
  std::optional<int> measureFpsFrames;  ///< --measure-fps N: render N frames, print FPS
  std::string colorCues;               ///< --cues FILE.yaml: colour cues instead of the defaults

  // Bench.
  bool quick = false;  ///< --quick: the two-minute subset
  std::string csv;     ///< --csv OUT.csv
  std::string plot;    ///< --plot OUT.png
};

// options is set exactly when error is empty.
struct CliParse {
  std::optional<CliOptions> options;
  std::string error;  ///< one line, without the program name
};

// args are the arguments after the program name.
CliParse parseCli(const std::vector<std::string>& args);

std::string usageText();
std::string versionText();

}  // namespace app
