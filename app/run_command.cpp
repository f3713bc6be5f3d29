#include "app/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/input/target_driver.h"
#include "app/render/camera.h"
#include "app/render/color_cues.h"
#include "app/render/offscreen.h"
#include "app/run_report.h"
#include "app/text_file.h"
#include "app/validate_command.h"
#include "app/video/ffmpeg_encoder.h"
#include "app/video/frame_clock.h"
#include "app/window/simulation_loop.h"
#include "app/window/window_session.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "exercises/exercise_config.h"
#include "exercises/recording.h"
#include "exercises/trajectory.h"
#include "exercises/world_metrics.h"

namespace app {
namespace {

// More steps than this is a typo in the duration or the time step.
constexpr double kMaxSteps = 1e12;

// Empty when a file can be written at `path`, else why not (for --report, --video, ...).
std::string checkOutputPath(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return option + " '" + path + "' is a directory";
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    return option + " '" + path + "': directory '" + dir.string() + "' does not exist";
  return {};
}

bool hasDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

// Headless run; with --video or --screenshot every frame is rendered offscreen (EGL) at its
// simulated time: frame k at k / fps, the screenshot at --at (default: the end).
int runHeadless(const engine::Scene& scene, double duration, std::int64_t steps, const CliOptions& options,
                const ColorCues& cues, const exercises::Trajectory* script, std::ostream& out, std::ostream& err) {
  engine::World world(scene.world);
  for (const engine::ThreadDef& t : scene.threads) world.createThread(t);
  for (const engine::Shape& s : scene.shapes) world.addShape(s);
  RunReport report(scene, duration);

  // The instruments' targets: at rest on the thread ends with open jaws, or scripted.
  TargetDriver driver(world);
  exercises::InstrumentTargets targets = restingTargets(driver, world);
  // No instrument bodies yet, so no instrument contacts.
  exercises::WorldMetrics metrics(scene.world.timeStep, cues.tension.warningFraction);

  // --record: written as the run goes (see exercises/recording.h), the targets of every step.
  std::unique_ptr<exercises::RecordingWriter> recorder;
  if (!options.record.empty()) {
    exercises::RecordingHeader header;
    header.timeStep = scene.world.timeStep;
    header.exercise = options.scene;
    readTextFile(options.scene, header.configText);  // loaded just above, so it is there
    header.overrides = options.overrides;
    header.initialStateHash = world.stateHash();
    recorder = std::make_unique<exercises::RecordingWriter>(options.record, header);
    if (!recorder->error().empty()) {
      err << "suturesim: --record: " << recorder->error() << "\n";
      return kExitRunFailed;
    }
  }

  const bool video = !options.video.empty(), shot = !options.screenshot.empty();
  std::unique_ptr<OffscreenRenderer> gfx;
  FfmpegEncoder encoder;
  OrbitCamera camera;
  Bounds bounds;
  if (video || shot) {
    std::string error;
    gfx = OffscreenRenderer::create(options.width, options.height, 4, error);
    if (!gfx) {
      err << "suturesim: cannot render headless: " << error << "\n";
      return kExitRunFailed;
    }
    gfx->renderer().setColorCues(cues);
    bounds = sceneBounds(takeSnapshot(world));
    camera = frameBounds(bounds, static_cast<float>(options.width) / static_cast<float>(options.height));
  }
  if (video) {
    const std::string error = encoder.open(options.video, options.width, options.height, options.fps);
    if (!error.empty()) {
      err << "suturesim: " << error << "\n";
      return kExitRunFailed;
    }
  }
  const std::int64_t frames = video ? videoFrameCount(duration, options.fps) : 0;
  const double shotTime = options.screenshotAt.value_or(duration);
  std::int64_t nextFrame = 0;
  bool shotDone = !shot;
  const double halfStep = 0.5 * scene.world.timeStep;
  const RenderOptions renderOptions;

  // Renders what is due at the current simulated time; false (with the message on err) if
  // writing failed.
  auto renderDue = [&]() -> bool {
    const double t = world.time();
    const bool frameDue = nextFrame < frames && videoFrameTime(nextFrame, options.fps) <= t + halfStep;
    const bool shotDue = !shotDone && shotTime <= t + halfStep;
    if (!frameDue && !shotDue) return true;
    const WorldSnapshot snapshot = takeSnapshot(world);
    const Image image = gfx->render(snapshot, bounds, camera, renderOptions);
    while (nextFrame < frames && videoFrameTime(nextFrame, options.fps) <= t + halfStep) {
      const std::string error = encoder.writeFrame(image.rgb);
      if (!error.empty()) {
        err << "suturesim: " << error << "\n";
        return false;
      }
      ++nextFrame;
    }
    if (shotDue) {
      const std::string error = writePng(options.screenshot, image);
      if (!error.empty()) {
        err << "suturesim: --screenshot: " << error << "\n";
        return false;
      }
      shotDone = true;
    }
    return true;
  };

  for (std::int64_t i = 0; i < steps; ++i) {
    if (gfx && !renderDue()) return kExitRunFailed;
    if (script) script->sample(world.time(), targets);
    const auto start = std::chrono::steady_clock::now();
    const engine::StepReport step = stepWithTargets(driver, targets, world);
    const auto stop = std::chrono::steady_clock::now();
    report.addStep(step, world.breakEvents(), std::chrono::duration<double, std::milli>(stop - start).count());
    metrics.addStep(world, targets, {});
    if (recorder && !recorder->addStep(targets, [&] { return world.stateHash(); })) {
      err << "suturesim: --record: " << recorder->error() << "\n";
      return kExitRunFailed;
    }
  }
  if (recorder && !recorder->finish(world.stateHash())) {
    err << "suturesim: --record: " << recorder->error() << "\n";
    return kExitRunFailed;
  }
  if (gfx) {
    if (!renderDue()) return kExitRunFailed;
    // Frames left by rounding show the final state.
    while (nextFrame < frames) {
      const Image image = gfx->render(takeSnapshot(world), bounds, camera, renderOptions);
      const std::string error = encoder.writeFrame(image.rgb);
      if (!error.empty()) {
        err << "suturesim: " << error << "\n";
        return kExitRunFailed;
      }
      ++nextFrame;
    }
  }
  report.setFinalState(world);
  report.setMetrics(metrics.metrics());
  if (video) {
    const std::string error = encoder.finish();
    if (!error.empty()) {
      err << "suturesim: " << error << "\n";
      return kExitRunFailed;
    }
  }
  out << report.summary();
  const int status = writeRunReport(report, options.report, out, err);
  if (video) out << "video: " << options.video << " (" << frames << " frames, " << options.width << "x"
                 << options.height << ", " << options.fps << " fps)\n";
  if (shot) out << "screenshot: " << options.screenshot << " (t = " << shotTime << " s)\n";
  if (recorder) out << "recording: " << options.record << " (" << recorder->stepCount() << " steps)\n";
  return status;
}

// --measure-fps N --headless: the physics runs in its own thread in real time while N frames
// are rendered offscreen as fast as they go.
int runHeadlessBenchmark(const engine::Scene& scene, const CliOptions& options, std::ostream& out, std::ostream& err,
                         const ColorCues& cues) {
  std::string error;
  auto gfx = OffscreenRenderer::create(options.width, options.height, 4, error);
  if (!gfx) {
    err << "suturesim: cannot render headless: " << error << "\n";
    return kExitRunFailed;
  }
  gfx->renderer().setColorCues(cues);
  SimulationLoop loop(scene, std::nullopt);
  WorldSnapshot snapshot;
  loop.latest(snapshot);
  const Bounds bounds = sceneBounds(snapshot);
  const OrbitCamera camera = frameBounds(bounds, static_cast<float>(options.width) / static_cast<float>(options.height));
  gfx->render(snapshot, bounds, camera, RenderOptions{});  // warm-up: shader compilation
  loop.start();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < *options.measureFpsFrames; ++i) {
    loop.latest(snapshot);
    gfx->render(snapshot, bounds, camera, RenderOptions{});
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  loop.latest(snapshot);
  loop.stop();
  const double fps = *options.measureFpsFrames / wall;
  out << "measure-fps: headless " << options.width << "x" << options.height << ", " << *options.measureFpsFrames
      << " frames in " << wall << " s: " << fps << " FPS (" << 1e3 / fps << " ms a frame, read back included)\n"
      << "measure-fps: physics " << snapshot.steps << " steps in the same time, "
      << snapshot.time / wall << " simulated s per wall s\n";
  return kExitOk;
}

}  // namespace

int runCommand(const CliOptions& options, std::ostream& out, std::ostream& err) {
  if (const std::string config = resolveConfigPath(options.scene); exercises::isExerciseConfig(config)) {
    // The exercise's instruments are not in the engine yet; say so instead of a scene error.
    err << "suturesim: " << config << " is an exercise config; exercises cannot run yet (the instruments "
        << "are in progress), 'suturesim validate " << options.scene << "' checks it\n";
    return kExitBadInput;
  }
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
  for (const auto& [option, path] : {std::pair<std::string, std::string>{"--report", options.report},
                                     {"--video", options.video},
                                     {"--screenshot", options.screenshot},
                                     {"--record", options.record}}) {
    if (path.empty()) continue;
    const std::string problem = checkOutputPath(option, path);
    if (!problem.empty()) {
      err << "suturesim: " << problem << "\n";
      return kExitBadInput;
    }
  }
  ColorCues cues;
  if (!options.colorCues.empty()) {
    const ColorCuesLoad c = loadColorCues(options.colorCues);
    if (!c.cues) {
      err << c.error << "\n";
      return kExitBadInput;
    }
    cues = *c.cues;
  }

  if (!options.script.empty() && !options.headless && hasDisplay()) {
    err << "suturesim: --script drives headless runs (in the window the devices drive); add --headless\n";
    return kExitBadInput;
  }
  for (const auto& [option, value] : {std::pair<std::string, std::string>{"--record", options.record},
                                      {"--script", options.script}}) {
    if (!value.empty() && options.measureFpsFrames) {
      err << "suturesim: " << option << " and --measure-fps do not go together (the physics runs in real time)\n";
      return kExitBadInput;
    }
  }
  if (!options.headless && hasDisplay()) {
    const WindowResult w = runWindowSession(scene, options, cues, out, err);
    if (w.opened) return w.status;
    err << "suturesim: no window (" << w.error << "); running headless\n";
  }
  if (options.screenshotAt && *options.screenshotAt > duration + 0.5 * scene.world.timeStep) {
    err << "suturesim: --at " << *options.screenshotAt << " is after the end of the run (" << duration << " s)\n";
    return kExitBadInput;
  }
  if (options.udpPort) {
    err << "suturesim: --udp-port drives the window session; a headless run is not in real time\n";
    return kExitBadInput;
  }
  if (options.measureFpsFrames) return runHeadlessBenchmark(scene, options, out, err, cues);
  std::optional<exercises::Trajectory> script;
  if (!options.script.empty()) {
    exercises::TrajectoryLoad t = exercises::loadTrajectory(options.script);
    if (!t.trajectory) {
      for (const engine::ConfigError& e : t.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    script = std::move(t.trajectory);
  }
  return runHeadless(scene, duration, static_cast<std::int64_t>(stepCount), options, cues, script ? &*script : nullptr,
                     out, err);
}

}  // namespace app
