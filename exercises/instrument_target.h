#pragma once
// Instrument targets: where each instrument's tip should be and how far its jaw is open. Input
// devices, scripted trajectories and recordings all produce them; the engine's kinematic
// instruments follow them.

#include <array>
#include <optional>
#include <string_view>

#include "engine/math/types.h"

namespace exercises {

// The instruments of an exercise, in the fixed order of InstrumentTargets and of recordings.
enum class Instrument { LeftDriver = 0, RightDriver = 1, Scissors = 2 };

inline constexpr int kInstrumentCount = 3;
// Names as written in trajectory files and configs, indexed by Instrument.
inline constexpr std::array<std::string_view, kInstrumentCount> kInstrumentNames = {"left_driver", "right_driver",
                                                                                    "scissors"};

inline constexpr double kJawOpen = 0.6;    ///< fully open jaw angle [rad]
inline constexpr double kJawGrasp = 0.15;  ///< below this angle the jaw holds what it touches [rad]

struct InstrumentTarget {
  engine::Vec3 position = engine::Vec3::Zero();         ///< tip [m]
  engine::Quat orientation = engine::Quat::Identity();  ///< wrist; its x axis is the jaw axis
  double jaw = kJawOpen;                                ///< opening angle [rad], 0 closed
  bool grasping() const { return jaw < kJawGrasp; }
};

using InstrumentTargets = std::array<InstrumentTarget, kInstrumentCount>;  ///< indexed by Instrument

inline InstrumentTarget& target(InstrumentTargets& t, Instrument i) { return t[static_cast<int>(i)]; }
inline const InstrumentTarget& target(const InstrumentTargets& t, Instrument i) { return t[static_cast<int>(i)]; }
inline std::string_view instrumentName(Instrument i) { return kInstrumentNames[static_cast<int>(i)]; }

// The instrument of that name, or nothing.
std::optional<Instrument> instrumentFromName(std::string_view name);

}  // namespace exercises
