#pragma once
// H.264 MP4 encoding by piping raw RGB frames into the `ffmpeg` program:
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p OUT.mp4

#include <cstdint>
#include <string>
#include <vector>

#include <sys/types.h>

namespace app {

// The ffmpeg executable: $SUTURESIM_FFMPEG if set, else `ffmpeg` on the PATH; empty if none.
std::string findFfmpeg();

class FfmpegEncoder {
 public:
  FfmpegEncoder() = default;
  ~FfmpegEncoder();  ///< an encoder still open is finished (its status is then lost)
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  // Starts ffmpeg writing `path`. Empty on success, else a one-line reason.
  std::string open(const std::string& path, int width, int height, double fps);
  // One frame of width * height * 3 bytes, top row first. Empty on success.
  std::string writeFrame(const std::vector<std::uint8_t>& rgb);
  // Closes the pipe and waits for ffmpeg; empty when it exited with status 0, else why not.
  std::string finish();

  bool isOpen() const { return pid_ > 0; }
  int framesWritten() const { return frames_; }

 private:
  pid_t pid_ = -1;
  int pipe_ = -1;
  int width_ = 0, height_ = 0, frames_ = 0;
  std::string path_, logPath_;
};

}  // namespace app
