#include "app/run_command.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/atomic_file.h"
#include "app/headless_video.h"
#include "app/input/target_driver.h"
#include "app/render/camera.h"
#include "app/render/color_cues.h"
#include "app/render/offscreen.h"
#include "app/run_report.h"
#include "app/session.h"
#include "app/text_file.h"
#include "app/validate_command.h"
#include "app/video/ffmpeg_encoder.h"
#include "app/video/frame_clock.h"
#include "app/window/simulation_loop.h"
#include "app/window/window_session.h"
#include "engine/scene/scene.h"
#include "engine/solver/world.h"
#include "exercises/exercise_config.h"
#include "exercises/frs_dome_knot/config.h"
#include "exercises/frs_dome_knot/exercise.h"
#include "exercises/recording.h"
#include "exercises/trajectory.h"
#include "exercises/world_metrics.h"

namespace app {
namespace {

// More steps than this is a typo in the duration or the time step.
constexpr double kMaxSteps = 1e12;

bool hasDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

HeadlessVideoOptions videoOptions(const CliOptions& o) {
  HeadlessVideoOptions v;
  v.video = o.video;
  v.screenshot = o.screenshot;
  v.screenshotAt = o.screenshotAt;
  v.width = o.width;
  v.height = o.height;
  v.fps = o.fps;
  return v;
}

// Headless run of a session; with --video or --screenshot every frame is rendered offscreen
// (EGL) at its simulated time (HeadlessVideo). The targets rest where the instruments start, or
// follow the script; --record writes them as the run goes (see exercises/recording.h).
int runHeadless(Session& session, double duration, std::int64_t steps, const CliOptions& options,
                const ColorCues& cues, const exercises::Trajectory* script, const std::string& configFile,
                const std::optional<Bounds>& focus, std::ostream& out, std::ostream& err) {
  const engine::World& world = session.world();
  RunReport report = session.makeReport(duration);
  exercises::InstrumentTargets targets = session.restingTargets();

  std::unique_ptr<exercises::RecordingWriter> recorder;
  if (!options.record.empty()) {
    exercises::RecordingHeader header;
    header.timeStep = session.timeStep();
    header.exercise = options.scene;
    readTextFile(configFile, header.configText);  // loaded just before, so it is there
    header.overrides = options.overrides;
    header.initialStateHash = world.stateHash();
    recorder = std::make_unique<exercises::RecordingWriter>(options.record, header);
    if (!recorder->error().empty()) {
      err << "suturesim: --record: " << recorder->error() << "\n";
      return kExitRunFailed;
    }
  }

  std::string error;
  HeadlessVideoOptions vo = videoOptions(options);
  vo.focus = focus;
  std::unique_ptr<HeadlessVideo> video = HeadlessVideo::open(vo, cues, world, duration, session.timeStep(), error);
  if (!video && !error.empty()) {
    err << "suturesim: " << error << "\n";
    return kExitRunFailed;
  }

  for (std::int64_t i = 0; i < steps; ++i) {
    if (video && !video->renderDue(world, error)) {
      err << "suturesim: " << error << "\n";
      return kExitRunFailed;
    }
    if (script) script->sample(world.time(), targets);
    const auto start = std::chrono::steady_clock::now();
    const engine::StepReport step = session.step(targets);
    const auto stop = std::chrono::steady_clock::now();
    report.addStep(step, world.breakEvents(), std::chrono::duration<double, std::milli>(stop - start).count());
    if (recorder && !recorder->addStep(targets, [&] { return world.stateHash(); })) {
      err << "suturesim: --record: " << recorder->error() << "\n";
      return kExitRunFailed;
    }
  }
  if (recorder && !recorder->finish(world.stateHash())) {
    err << "suturesim: --record: " << recorder->error() << "\n";
    return kExitRunFailed;
  }
  if (video && !video->finish(world, error)) {
    err << "suturesim: " << error << "\n";
    return kExitRunFailed;
  }
  session.finish(report);
  out << report.summary();
  const int status = writeRunReport(report, options.report, out, err);
  if (video) video->describe(out);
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
  // An exercise config (its top-level `exercise` key) or a scene.
  const std::string configFile = resolveConfigPath(options.scene);
  const bool isExercise = exercises::isExerciseConfig(configFile);
  std::optional<engine::Scene> scene;
  std::optional<exercises::FrsDomeKnotConfig> exercise;
  if (isExercise) {
    exercises::FrsDomeKnotLoad load = exercises::loadFrsDomeKnotConfig(configFile, options.overrides);
    if (!load.config) {
      for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    exercise = std::move(load.config);
  } else {
    engine::SceneLoad load = engine::loadScene(options.scene, options.overrides);
    if (!load.scene) {
      for (const engine::ConfigError& e : load.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    scene = std::move(load.scene);
  }
  const engine::Real timeStep = isExercise ? exercise->timeStep : scene->world.timeStep;

  std::optional<exercises::Trajectory> script;
  if (!options.script.empty()) {
    exercises::TrajectoryLoad t = exercises::loadTrajectory(options.script);
    if (!t.trajectory) {
      for (const engine::ConfigError& e : t.errors) err << e.str() << "\n";
      return kExitBadInput;
    }
    script = std::move(t.trajectory);
  } else if (isExercise && exercise->script) {
    script = exercise->script;
  }
  // An exercise runs to the end of its script and half a second more (the thread settles and the
  // last observation is made), else to its time limit; a scene for its duration.
  const engine::Real defaultDuration =
      isExercise ? (script ? script->endTime() + 0.5 : exercise->timeLimit) : scene->duration;
  const engine::Real duration = options.duration.value_or(defaultDuration);
  const double stepCount = std::round(duration / timeStep);
  if (!(stepCount <= kMaxSteps)) {
    err << "suturesim: duration " << duration << " s at time step " << timeStep << " s needs " << stepCount
        << " steps, more than " << kMaxSteps << "\n";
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
  // The exercise's own thresholds: the tension warning and the forces where jaws and dome turn.
  if (isExercise)
    cues = withExerciseWarnings(cues, exercise->cues.tensionWarning, exercise->cues.instrumentForceWarning,
                                exercise->cues.domeForceWarning);

  const bool window = !options.headless && hasDisplay();
  if (!options.script.empty() && window) {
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
  std::string error;
  std::unique_ptr<exercises::FrsDomeKnotExercise> ex;
  if (isExercise) {
    ex = exercises::FrsDomeKnotExercise::create(*exercise, error);
    if (!ex) {
      err << "suturesim: " << configFile << ": " << error << "\n";
      return kExitBadInput;
    }
  }
  if (window) {
    WindowResult w;
    if (isExercise) {
      // The window's physics thread builds the exercise afresh on every reset.
      WindowSource source;
      source.name = exercises::kFrsDomeKnotName;
      source.timeStep = timeStep;
      source.duration = exercise->timeLimit;
      source.configFile = configFile;
      const exercises::FrsDomeKnotConfig config = *exercise;
      const std::string name = options.scene;
      source.makeSession = [config, name]() -> std::unique_ptr<Session> {
        std::string why;
        return std::make_unique<ExerciseSession>(exercises::FrsDomeKnotExercise::create(config, why), name);
      };
      source.focus = ExerciseSession(std::move(ex), options.scene).focus();
      w = runWindowSession(source, options, cues, out, err);
      if (!w.opened) ex = exercises::FrsDomeKnotExercise::create(*exercise, error);
    } else {
      w = runWindowSession(*scene, options, cues, out, err);
    }
    if (w.opened) return w.status;
    err << "suturesim: no window (" << w.error << "); running headless\n";
  }
  if (options.screenshotAt && *options.screenshotAt > duration + 0.5 * timeStep) {
    err << "suturesim: --at " << *options.screenshotAt << " is after the end of the run (" << duration << " s)\n";
    return kExitBadInput;
  }
  if (options.udpPort) {
    err << "suturesim: --udp-port drives the window session; a headless run is not in real time\n";
    return kExitBadInput;
  }
  if (options.measureFpsFrames) {
    if (isExercise) {
      err << "suturesim: --measure-fps measures scenes; exercises run headless at their own pace\n";
      return kExitBadInput;
    }
    return runHeadlessBenchmark(*scene, options, out, err, cues);
  }
  const auto steps = static_cast<std::int64_t>(stepCount);
  if (!isExercise) {
    SceneSession session(*scene, cues.tension.warningFraction);
    return runHeadless(session, duration, steps, options, cues, script ? &*script : nullptr, options.scene,
                       std::nullopt, out, err);
  }
  ExerciseSession session(std::move(ex), options.scene);
  return runHeadless(session, duration, steps, options, cues, script ? &*script : nullptr, configFile,
                     session.focus(), out, err);
}

}  // namespace app
