#include "app/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "app/atomic_file.h"
#include "app/run_report.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"

namespace app {
namespace {

// More steps than this is a typo in the duration or the time step.
constexpr double kMaxSteps = 1e12;

// Empty when the report can be written there, else why not.
std::string checkReportPath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "--report '" + path + "' is a directory";
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    return "--report '" + path + "': directory '" + dir.string() + "' does not exist";
  return {};
}

}  // namespace

int runCommand(const CliOptions& options, std::ostream& out, std::ostream& err) {
  const engine::SceneLoad load = engine::loadScene(options.scene, options.overrides);
  if (!load.scene) {
    for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
    return kExitBadInput;
  }
  const engine::Scene& scene = *load.scene;
  const engine::Real duration = options.duration.value_or(scene.duration);
  const double stepCount = std::round(duration / scene.world.timeStep);
  if (!(stepCount <= kMaxSteps)) {
    err << "suturesim: duration " << duration << " s at time step " << scene.world.timeStep << " s needs "
        << stepCount << " steps, more than " << kMaxSteps << "\n";
    return kExitBadInput;
  }
  if (!options.report.empty()) {
    const std::string problem = checkReportPath(options.report);
    if (!problem.empty()) {
      err << "suturesim: " << problem << "\n";
      return kExitBadInput;
    }
  }

  engine::World world(scene.world);
  for (const engine::ThreadDef& t : scene.threads) world.createThread(t);
  RunReport report(scene, duration);
  const auto steps = static_cast<std::int64_t>(stepCount);
  for (std::int64_t i = 0; i < steps; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const engine::StepReport step = world.step();
    const auto stop = std::chrono::steady_clock::now();
    report.addStep(step, world.breakEvents(),
                   std::chrono::duration<double, std::milli>(stop - start).count());
  }
  report.setFinalState(world);

  out << report.summary();
  if (!options.report.empty()) {
    const std::string problem = writeFileAtomically(options.report, report.json());
    if (!problem.empty()) {
      err << "suturesim: cannot write the report: " << problem << "\n";
      return kExitRunFailed;
    }
    out << "report: " << options.report << "\n";
  }
  if (report.failed()) {
    err << "suturesim: " << report.failureReason() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace app
