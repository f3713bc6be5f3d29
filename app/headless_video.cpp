#include "app/headless_video.h"

#include <ostream>

#include "app/render/image.h"
#include "app/render/snapshot.h"
#include "app/video/frame_clock.h"

namespace app {

std::unique_ptr<HeadlessVideo> HeadlessVideo::open(const HeadlessVideoOptions& options, const ColorCues& cues,
                                                   const engine::World& world, double duration, double timeStep,
                                                   std::string& error) {
  const bool video = !options.video.empty(), shot = !options.screenshot.empty();
  if (!video && !shot) return nullptr;
  std::unique_ptr<HeadlessVideo> v(new HeadlessVideo());
  v->options_ = options;
  v->gfx_ = OffscreenRenderer::create(options.width, options.height, 4, error);
  if (!v->gfx_) {
    error = "cannot render headless: " + error;
    return nullptr;
  }
  v->gfx_->renderer().setColorCues(cues);
  v->bounds_ = sceneBounds(takeSnapshot(world));
  v->camera_ = frameBounds(options.focus.value_or(v->bounds_), static_cast<float>(options.width) / static_cast<float>(options.height));
  if (video) {
    error = v->encoder_.open(options.video, options.width, options.height, options.fps);
    if (!error.empty()) return nullptr;
  }
  v->frames_ = video ? videoFrameCount(duration, options.fps) : 0;
  v->shotTime_ = options.screenshotAt.value_or(duration);
  v->shotDone_ = !shot;
  v->halfStep_ = 0.5 * timeStep;
  return v;
}

bool HeadlessVideo::renderDue(const engine::World& world, std::string& error) {
  const double t = world.time();
  const bool frameDue = nextFrame_ < frames_ && videoFrameTime(nextFrame_, options_.fps) <= t + halfStep_;
  const bool shotDue = !shotDone_ && shotTime_ <= t + halfStep_;
  if (!frameDue && !shotDue) return true;
  const Image image = gfx_->render(takeSnapshot(world), bounds_, camera_, RenderOptions{});
  while (nextFrame_ < frames_ && videoFrameTime(nextFrame_, options_.fps) <= t + halfStep_) {
    error = encoder_.writeFrame(image.rgb);
    if (!error.empty()) return false;
    ++nextFrame_;
  }
  if (shotDue) {
    error = writePng(options_.screenshot, image);
    if (!error.empty()) {
      error = "--screenshot: " + error;
      return false;
    }
    shotDone_ = true;
  }
  return true;
}

bool HeadlessVideo::finish(const engine::World& world, std::string& error) {
  if (!renderDue(world, error)) return false;
  while (nextFrame_ < frames_) {
    const Image image = gfx_->render(takeSnapshot(world), bounds_, camera_, RenderOptions{});
    error = encoder_.writeFrame(image.rgb);
    if (!error.empty()) return false;
    ++nextFrame_;
  }
  if (!options_.video.empty()) {
    error = encoder_.finish();
    if (!error.empty()) return false;
  }
  return true;
}

void HeadlessVideo::describe(std::ostream& out) const {
  if (!options_.video.empty())
    out << "video: " << options_.video << " (" << frames_ << " frames, " << options_.width << "x" << options_.height
        << ", " << options_.fps << " fps)\n";
  if (!options_.screenshot.empty()) out << "screenshot: " << options_.screenshot << " (t = " << shotTime_ << " s)\n";
}

}  // namespace app
