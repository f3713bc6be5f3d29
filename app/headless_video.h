#pragma once
// The headless run's pictures: every video frame rendered offscreen (EGL) at its simulated time,
// frame k at k / fps, and the screenshot at --at (default: the end). Runs and replays share it.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "app/render/camera.h"
#include "app/render/color_cues.h"
#include "app/render/offscreen.h"
#include "app/video/ffmpeg_encoder.h"
#include "engine/solver/world.h"

namespace app {

struct HeadlessVideoOptions {
  std::string video;                   ///< empty: no video
  std::string screenshot;              ///< empty: no screenshot
  std::optional<double> screenshotAt;  ///< [s]; default the end
  int width = 1280, height = 720;
  double fps = 30;
  std::optional<Bounds> focus;         ///< what the camera frames; default the whole scene
};

class HeadlessVideo {
 public:
  // Nothing to do when neither a video nor a screenshot is asked for. Otherwise the renderer and
  // encoder are opened, framing the world as it is; on failure `error` says why (nullptr).
  static std::unique_ptr<HeadlessVideo> open(const HeadlessVideoOptions& options, const ColorCues& cues,
                                             const engine::World& world, double duration, double timeStep,
                                             std::string& error);

  // Renders what is due at the world's current time. False with `error` if writing failed.
  bool renderDue(const engine::World& world, std::string& error);
  // After the last step: what is still due, frames left by rounding (the final state), the end
  // of the video. False with `error` if writing failed.
  bool finish(const engine::World& world, std::string& error);
  // Lines saying what was written.
  void describe(std::ostream& out) const;

 private:
  HeadlessVideo() = default;

  HeadlessVideoOptions options_;
  std::unique_ptr<OffscreenRenderer> gfx_;
  FfmpegEncoder encoder_;
  OrbitCamera camera_;
  Bounds bounds_;
  std::int64_t frames_ = 0, nextFrame_ = 0;
  double shotTime_ = 0, halfStep_ = 0;
  bool shotDone_ = true;
};

}  // namespace app
