#pragma once
// Scripted instrument trajectories: keyframed tip poses and jaw angles per instrument, read from
// YAML and interpolated smoothly (C1) in time.
//
// File format (positions in metres, times in seconds, jaw in radians, 0 closed):
//   keyframes:
//     - time: 0.5
//       instrument: left_driver            # left_driver, right_driver or scissors
//       position: [0.01, -0.02, 0.10]
//       orientation: {axis: [0, 0, 1], angle: 0.3}   # rotation vector as axis + angle [rad]
//       jaw: 0.6
//     - {time: 1.0, instrument: scissors, position: [0, 0, 0.1],
//        orientation: {quaternion: [1, 0, 0, 0]}, jaw: 0.1}       # or a unit quaternion [w, x, y, z]
// Every key is required. Per instrument the times must increase strictly (instruments may be
// interleaved in any order).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/config_error.h"
#include "exercises/instrument_target.h"

namespace exercises {

struct Keyframe {
  double time = 0;  ///< [s]
  Instrument instrument = Instrument::LeftDriver;
  InstrumentTarget target;
};

// Interpolation between an instrument's keys, each evaluated on one key interval:
//  - position: cubic Hermite with Catmull-Rom tangents for uneven times (the slope of the parabola
//    through the neighbouring keys), zero at the first and last key, made monotone per coordinate
//    (Fritsch-Carlson): zero where a coordinate turns back or rests, so the tip never passes a key
//    and a repeated key holds it still;
//  - orientation: the cumulative cubic Bezier quaternion curve of Kim, Kim and Shin (SIGGRAPH 1995)
//    with angular velocities chosen the same way (zero at the ends and next to a held orientation):
//    C1 in angular velocity;
//  - jaw: smoothstep between keys (zero rate at every key).
// Before the first key and after the last one the target is held, so the motion is C1 there too.
class Trajectory {
 public:
  // keyframes: as validated by the loader (per instrument strictly increasing times, unit
  // quaternions), in any instrument order.
  explicit Trajectory(std::vector<Keyframe> keyframes);

  bool has(Instrument i) const { return !tracks_[static_cast<int>(i)].keys.empty(); }
  // The target at time t [s]; the instrument must have keyframes.
  InstrumentTarget sample(Instrument i, double t) const;
  // Writes the targets at time t of every instrument that has keyframes; the others are left alone.
  void sample(double t, InstrumentTargets& targets) const;
  // Time of the last keyframe of any instrument [s] (0 when there is none).
  double endTime() const;
  const std::vector<Keyframe>& keyframes(Instrument i) const { return tracks_[static_cast<int>(i)].keys; }

 private:
  struct Track {
    std::vector<Keyframe> keys;
    std::vector<engine::Vec3> velocity;         ///< position tangent per key [m/s]
    std::vector<engine::Vec3> angularVelocity;  ///< body-frame, per key [rad/s]
  };
  static void prepare(Track& track);
  std::array<Track, kInstrumentCount> tracks_;
};

// trajectory is set exactly when errors is empty.
struct TrajectoryLoad {
  std::optional<Trajectory> trajectory;
  std::vector<engine::ConfigError> errors;
};

// Reads a trajectory file; every problem is a ConfigError at file:line:column. Never throws.
TrajectoryLoad loadTrajectory(const std::string& path);
// The same from text; `file` names it in errors.
TrajectoryLoad parseTrajectory(const std::string& text, const std::string& file);

}  // namespace exercises
