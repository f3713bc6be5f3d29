#include "app/window/window_session.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <iterator>
#include <memory>

#include "app/atomic_file.h"
#include "app/input/console.h"
#include "app/input/gamepad.h"
#include "app/input/keyboard_mouse.h"
#include "app/input/udp_pose.h"
#include "app/render/camera.h"
#include "app/render/image.h"
#include "app/render/renderer.h"
#include "app/video/ffmpeg_encoder.h"
#include "app/video/frame_clock.h"
#include "app/session.h"
#include "app/window/simulation_loop.h"
#include "app/window/ui_panel.h"

namespace app {
namespace {

std::string glfwErrorText;

void onGlfwError(int, const char* description) { glfwErrorText = description ? description : "unknown GLFW error"; }

Key mapKey(int key) {
  switch (key) {
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_1: return Key::Digit1;
    case GLFW_KEY_2: return Key::Digit2;
    case GLFW_KEY_Q: return Key::Q;
    case GLFW_KEY_E: return Key::E;
    case GLFW_KEY_W: return Key::W;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_A: return Key::A;
    case GLFW_KEY_D: return Key::D;
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_C: return Key::C;
    default: return Key::Other;
  }
}

// What the GLFW callbacks collect between frames.
struct EventQueue {
  std::deque<InputEvent> events;
  bool pauseKey = false;
  bool screenshotKey = false;
  bool swapKey = false;  ///< 3: the right hand swaps between its needle driver and the scissors
};

EventQueue& queueOf(GLFWwindow* w) { return *static_cast<EventQueue*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_REPEAT) return;
  if (action == GLFW_PRESS && key == GLFW_KEY_P) queueOf(w).pauseKey = true;
  if (action == GLFW_PRESS && key == GLFW_KEY_F12) queueOf(w).screenshotKey = true;
  if (action == GLFW_PRESS && key == GLFW_KEY_3) queueOf(w).swapKey = true;
  if (action == GLFW_PRESS && key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
  InputEvent e;
  e.type = action == GLFW_PRESS ? InputEvent::Type::KeyDown : InputEvent::Type::KeyUp;
  e.key = mapKey(key);
  e.shift = (mods & GLFW_MOD_SHIFT) != 0;
  queueOf(w).events.push_back(e);
}

void onButton(GLFWwindow* w, int button, int action, int mods) {
  InputEvent e;
  e.type = action == GLFW_PRESS ? InputEvent::Type::ButtonDown : InputEvent::Type::ButtonUp;
  e.button = button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
             : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                  : MouseButton::Left;
  e.shift = (mods & GLFW_MOD_SHIFT) != 0;
  queueOf(w).events.push_back(e);
}

void onCursor(GLFWwindow* w, double x, double y) {
  InputEvent e;
  e.type = InputEvent::Type::MouseMove;
  e.x = x;
  e.y = y;
  queueOf(w).events.push_back(e);
}

void onScroll(GLFWwindow* w, double dx, double dy) {
  InputEvent e;
  e.type = InputEvent::Type::Scroll;
  e.x = dx;
  e.y = dy;
  e.shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  queueOf(w).events.push_back(e);
}

ViewBasis viewBasis(const OrbitCamera& camera, int height) {
  ViewBasis v;
  v.right = camera.right().cast<double>();
  v.up = camera.up().cast<double>();
  v.forward = camera.forward().cast<double>();
  v.metresPerPixel = camera.pixelWorld(height) * camera.distance;
  return v;
}

TargetMarker marker(const InstrumentTarget& t, bool selected, bool holding) {
  TargetMarker m;
  m.visible = true;
  m.position = t.position.cast<float>();
  m.rotation = t.orientation.toRotationMatrix().cast<float>();
  m.selected = selected;
  m.grasping = holding || t.grasping();
  return m;
}

}  // namespace

WindowResult runWindowSession(const engine::Scene& scene, const CliOptions& options, const ColorCues& cues,
                              std::ostream& out, std::ostream& err) {
  WindowSource source;
  source.name = scene.name;
  source.timeStep = scene.world.timeStep;
  source.duration = scene.duration;
  source.configFile = options.scene;
  source.makeSession = [&scene] { return std::make_unique<SceneSession>(scene, ColorCues{}.tension.warningFraction); };
  return runWindowSession(source, options, cues, out, err);
}

WindowResult runWindowSession(const WindowSource& source, const CliOptions& options, const ColorCues& initialCues,
                              std::ostream& out, std::ostream& err) {
  WindowResult result;
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    result.error = "GLFW: " + glfwErrorText;
    return result;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  const std::string title = "SutureSim - " + source.name;
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (!window) {
    result.error = "GLFW: " + glfwErrorText;
    glfwTerminate();
    return result;
  }
  glfwMakeContextCurrent(window);
  const bool benchmark = options.measureFpsFrames.has_value();
  glfwSwapInterval(benchmark ? 0 : 1);

  std::string error;
  std::unique_ptr<Renderer> renderer = Renderer::create(findShaderDir(), error);
  if (!renderer) {
    glfwDestroyWindow(window);
    glfwTerminate();
    result.error = error;
    return result;
  }
  result.opened = true;
  ColorCues cues = initialCues;
  renderer->setColorCues(cues);

  EventQueue queue;
  glfwSetWindowUserPointer(window, &queue);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 6;
  ImGui::GetStyle().FrameRounding = 4;
  ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 330 core");

  UdpPoseReceiver udp;
  if (options.udpPort) {
    error = udp.open(*options.udpPort);
    if (!error.empty()) {
      err << "suturesim: " << error << "\n";
      result.status = kExitBadInput;
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
      renderer.reset();
      glfwDestroyWindow(window);
      glfwTerminate();
      return result;
    }
  }

  SimulationLoop loop(source.makeSession, source.duration, options.duration);
  WorldSnapshot snapshot;
  loop.latest(snapshot);
  int fbWidth = 0, fbHeight = 0;
  glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
  const Bounds bounds = sceneBounds(snapshot);
  OrbitCamera camera = frameBounds(source.focus.value_or(bounds), static_cast<float>(fbWidth) / static_cast<float>(std::max(fbHeight, 1)));

  FfmpegEncoder encoder;
  if (!options.video.empty()) {
    // The video keeps the window's first framebuffer size (rounded down to even numbers); after a
    // resize, frames are read at that size from the bottom-left corner.
    error = encoder.open(options.video, fbWidth - fbWidth % 2, fbHeight - fbHeight % 2, options.fps);
    if (!error.empty()) {
      err << "suturesim: " << error << "\n";
      result.status = kExitRunFailed;
    }
  }
  const int videoWidth = fbWidth - fbWidth % 2, videoHeight = fbHeight - fbHeight % 2;

  KeyboardMouseMapper mapper;
  MotionSettings motion;
  std::array<ConsoleHand, 2> consoles;
  TargetPair targets = loop.initialTargets();
  exercises::Instrument rightHand = exercises::Instrument::RightDriver;
  RenderOptions renderOptions;
  PanelState panel;
  panel.sceneName = source.name;
  panel.udpPort = udp.port();
  panel.motion = &motion;
  panel.cues = &cues;
  panel.render = &renderOptions;
  panel.recording = encoder.isOpen();
  std::deque<float> history;
  std::vector<PosePacket> packets;
  bool orbiting = false, panning = false;
  double lastX = 0, lastY = 0;
  std::int64_t nextVideoFrame = 0;
  bool shotDone = options.screenshot.empty();
  bool shotRequested = false;
  int frames = 0;
  auto last = std::chrono::steady_clock::now();
  const auto benchStart = last;
  double lastHistoryTime = -1;

  if (result.status == kExitOk && !options.record.empty()) {
    exercises::RecordingHeader header;
    header.timeStep = source.timeStep;
    header.exercise = options.scene;
    std::ifstream in(source.configFile, std::ios::binary);
    header.configText.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    header.overrides = options.overrides;
    error = loop.record(options.record, header);
    if (!error.empty()) {
      err << "suturesim: --record: " << error << "\n";
      result.status = kExitRunFailed;
    }
  }
  if (result.status == kExitOk) loop.start();
  while (result.status == kExitOk && !glfwWindowShouldClose(window)) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
    const ViewBasis view = viewBasis(camera, std::max(fbHeight, 1));
    const ImGuiIO& io = ImGui::GetIO();

    // Devices to targets; what the instruments do not take moves the camera.
    while (!queue.events.empty()) {
      const InputEvent e = queue.events.front();
      queue.events.pop_front();
      const bool mouse = e.type != InputEvent::Type::KeyDown && e.type != InputEvent::Type::KeyUp;
      if (mouse ? io.WantCaptureMouse && !mapper.dragging() && !orbiting && !panning : io.WantCaptureKeyboard) continue;
      if (mapper.handle(e, view, motion, targets)) continue;
      if (e.type == InputEvent::Type::ButtonDown || e.type == InputEvent::Type::ButtonUp) {
        const bool down = e.type == InputEvent::Type::ButtonDown;
        if (e.button == MouseButton::Left) orbiting = down;
        if (e.button == MouseButton::Middle) panning = down;
      } else if (e.type == InputEvent::Type::MouseMove) {
        const double dx = e.x - lastX, dy = e.y - lastY;
        lastX = e.x;
        lastY = e.y;
        if (orbiting) camera.orbit(static_cast<float>(-0.006 * dx), static_cast<float>(0.006 * dy));
        if (panning) camera.pan(static_cast<float>(-dx * view.metresPerPixel / camera.distance),
                                static_cast<float>(dy * view.metresPerPixel / camera.distance));
      } else if (e.type == InputEvent::Type::Scroll) {
        camera.zoom(static_cast<float>(std::pow(0.9, e.y)));
      }
    }
    if (mapper.dragging() || !orbiting) {
      double x = 0, y = 0;
      glfwGetCursorPos(window, &x, &y);
      lastX = x;
      lastY = y;
    }
    mapper.update(dt, motion, targets);
    bool clutch = mapper.clutch();
    panel.gamepad.clear();
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
      GLFWgamepadstate state;
      if (!glfwJoystickIsGamepad(j) || !glfwGetGamepadState(j, &state)) continue;
      GamepadState pad;
      std::copy(std::begin(state.axes), std::end(state.axes), pad.axes.begin());
      std::copy(std::begin(state.buttons), std::end(state.buttons), pad.buttons.begin());
      if (!clutch) clutch |= applyGamepad(pad, dt, view, motion, targets);
      panel.gamepad = glfwGetGamepadName(j);
      break;
    }
    packets.clear();
    udp.poll(packets);
    for (const PosePacket& p : packets) {
      MasterSample sample = p.sample;
      sample.clutch |= clutch;
      consoles[p.device].apply(sample, motion.consoleScale, targets[p.device]);
    }
    // 3 swaps the right hand onto the scissors and back, as a console swaps an arm (an exercise
    // has them); the hand picks the instrument up where it stands.
    if (queue.swapKey && panel.exercise) {
      rightHand = rightHand == exercises::Instrument::RightDriver ? exercises::Instrument::Scissors
                                                                  : exercises::Instrument::RightDriver;
      target(targets, Hand::Right) = loop.appliedTarget(rightHand);
      consoles[static_cast<int>(Hand::Right)].reset();
    }
    queue.swapKey = false;
    loop.setTargets(targets, rightHand);
    loop.setSpeed(panel.speed);

    loop.latest(snapshot, &panel.exercise);
    if (snapshot.time > lastHistoryTime + 0.02 || snapshot.time < lastHistoryTime) {
      history.push_back(static_cast<float>(snapshot.maxTension()));
      if (history.size() > 250) history.pop_front();
      lastHistoryTime = snapshot.time;
    }

    // The scene, then the panel over it.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::array<bool, 2> holding = loop.holding();
    for (int h = 0; h < 2; ++h)
      renderOptions.targets[h] = marker(targets[h], static_cast<int>(mapper.selected()) == h, holding[h]);
    renderer->setColorCues(cues);
    renderer->render(snapshot, bounds, camera, fbWidth, fbHeight, renderOptions);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    panel.frameMs = 1e3 * dt;
    panel.loop = loop.stats();
    panel.paused = loop.paused();
    panel.failed = loop.failed();
    panel.selected = mapper.selected();
    panel.holding = holding;
    panel.rightOnScissors = rightHand == exercises::Instrument::Scissors;
    panel.clutch = clutch;
    panel.udp = udp.stats();
    panel.tensionHistory.assign(history.begin(), history.end());
    const PanelActions actions = drawPanel(snapshot, panel);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (actions.togglePause || queue.pauseKey) loop.setPaused(!loop.paused());
    if (actions.step) {
      loop.setPaused(true);
      loop.requestStep();
    }
    if (actions.reset) {
      loop.requestReset();
      targets = loop.initialTargets();
      rightHand = exercises::Instrument::RightDriver;
      for (ConsoleHand& c : consoles) c.reset();
      history.clear();
    }
    shotRequested |= actions.screenshot || queue.screenshotKey;
    queue.pauseKey = queue.screenshotKey = false;
    ++frames;

    // Recording reads the finished frame (panel included) before it is shown.
    if (encoder.isOpen()) {
      Image image;
      while (videoFrameTime(nextVideoFrame, options.fps) <= snapshot.time + 1e-9) {
        if (image.width == 0) {
          glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
          glReadBuffer(GL_BACK);
          image = readPixels(videoWidth, videoHeight);
        }
        error = encoder.writeFrame(image.rgb);
        if (!error.empty()) {
          err << "suturesim: " << error << "\n";
          result.status = kExitRunFailed;
          break;
        }
        ++nextVideoFrame;
      }
    }
    const bool lastFrame = options.frames && frames >= *options.frames;
    const bool shotDue = !shotDone && (options.screenshotAt ? snapshot.time >= *options.screenshotAt : lastFrame);
    if (shotDue || shotRequested) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
      glReadBuffer(GL_BACK);
      const Image image = readPixels(fbWidth, fbHeight);
      const std::string path = !options.screenshot.empty() ? options.screenshot : "suturesim-screenshot.png";
      error = writePng(path, image);
      if (!error.empty()) {
        err << "suturesim: --screenshot: " << error << "\n";
        result.status = kExitRunFailed;
      } else {
        out << "screenshot: " << path << " (t = " << snapshot.time << " s, frame " << frames << ")\n";
      }
      shotDone = shotDone || shotDue;
      shotRequested = false;
    }
    glfwSwapBuffers(window);
    if (lastFrame || (benchmark && frames >= *options.measureFpsFrames)) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - benchStart).count();
  loop.stop();
  if (!options.record.empty() && result.status == kExitOk) {
    error = loop.finishRecording();
    if (!error.empty()) {
      err << "suturesim: --record: " << error << "\n";
      result.status = kExitRunFailed;
    } else {
      out << "recording: " << options.record << " (" << loop.recordedSteps() << " steps)\n";
    }
  }
  loop.latest(snapshot);
  if (benchmark)
    out << "measure-fps: window " << fbWidth << "x" << fbHeight << ", " << frames << " frames in " << wall
        << " s: " << frames / wall << " FPS (ImGui panel included, no vsync)\n"
        << "measure-fps: physics " << snapshot.steps << " steps in the same time, " << snapshot.time / wall
        << " simulated s per wall s\n";
  if (encoder.isOpen()) {
    error = encoder.finish();
    if (!error.empty()) {
      err << "suturesim: " << error << "\n";
      if (result.status == kExitOk) result.status = kExitRunFailed;
    } else {
      out << "video: " << options.video << " (" << encoder.framesWritten() << " frames, " << videoWidth << "x"
          << videoHeight << ")\n";
    }
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  renderer.reset();
  glfwDestroyWindow(window);
  glfwTerminate();

  const RunReport& report = loop.report();
  out << report.summary();
  if (!options.report.empty()) {
    error = writeFileAtomically(options.report, report.json());
    if (!error.empty()) {
      err << "suturesim: cannot write the report: " << error << "\n";
      if (result.status == kExitOk) result.status = kExitRunFailed;
    } else {
      out << "report: " << options.report << "\n";
    }
  }
  if (report.failed() && result.status == kExitOk) {
    err << "suturesim: " << report.failureReason() << "\n";
    result.status = kExitRunFailed;
  }
  return result;
}

}  // namespace app
