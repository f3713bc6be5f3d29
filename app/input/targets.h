#pragma once
// Instrument targets of the two hands. The target itself is exercises::InstrumentTarget (one
// definition for devices, scripted trajectories and recordings); a hand drives the left or the
// right needle driver. Until the instruments exist a grasping target drives a thread end (see
// TargetDriver).

#include <array>

#include "exercises/instrument_target.h"

namespace app {

enum class Hand { Left = 0, Right = 1 };

using exercises::InstrumentTarget;
using exercises::kJawGrasp;
using exercises::kJawOpen;

using TargetPair = std::array<InstrumentTarget, 2>;  ///< indexed by Hand

inline InstrumentTarget& target(TargetPair& t, Hand h) { return t[static_cast<int>(h)]; }

// The instrument that a hand drives.
inline exercises::Instrument instrumentOf(Hand h) {
  return h == Hand::Left ? exercises::Instrument::LeftDriver : exercises::Instrument::RightDriver;
}

// The two hands' targets as the instruments' (the scissors at rest).
inline exercises::InstrumentTargets instrumentTargets(const TargetPair& pair) {
  exercises::InstrumentTargets t;
  t[static_cast<int>(instrumentOf(Hand::Left))] = pair[static_cast<int>(Hand::Left)];
  t[static_cast<int>(instrumentOf(Hand::Right))] = pair[static_cast<int>(Hand::Right)];
  return t;
}

}  // namespace app
