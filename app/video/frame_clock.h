#pragma once
// When video frames are taken: frame k shows the simulation at time k / fps, and a run of
// duration T gives round(T * fps) frames, so the video lasts as long as the simulated time.

#include <cmath>
#include <cstdint>

namespace app {

inline std::int64_t videoFrameCount(double duration, double fps) {
  return static_cast<std::int64_t>(std::llround(duration * fps));
}

inline double videoFrameTime(std::int64_t frame, double fps) { return static_cast<double>(frame) / fps; }

}  // namespace app
