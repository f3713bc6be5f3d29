#pragma once
// Instrument targets: where the two hands want their instrument tips. Until the instruments
// exist (exercise issue) a grasping target drives a thread end (see TargetDriver).

#include <array>

#include "engine/math/types.h"

namespace app {

enum class Hand { Left = 0, Right = 1 };

inline constexpr double kJawOpen = 0.6;    ///< fully open jaw angle [rad]
inline constexpr double kJawGrasp = 0.15;  ///< below this angle the jaw holds what it touches [rad]

struct InstrumentTarget {
  engine::Vec3 position = engine::Vec3::Zero();       ///< tip [m]
  engine::Quat orientation = engine::Quat::Identity();  ///< wrist; its x axis is the jaw axis
  double jaw = kJawOpen;                                ///< opening angle [rad], 0 closed
  bool grasping() const { return jaw < kJawGrasp; }
};

using TargetPair = std::array<InstrumentTarget, 2>;  ///< indexed by Hand

inline InstrumentTarget& target(TargetPair& t, Hand h) { return t[static_cast<int>(h)]; }

}  // namespace app
