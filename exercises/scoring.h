#pragma once
// Colour-cue thresholds and score weights of an exercise (its config's `cues` and `scoring`).

#include "engine/math/types.h"

namespace exercises {

struct CueThresholds {
  engine::Real tensionWarning = 0.5;          ///< thread tension / rupture force where the cue turns yellow [-]
  engine::Real instrumentForceWarning = 5.0;  ///< force on an instrument from contacts [N]
  engine::Real domeForceWarning = 2.0;        ///< contact force on the dome or an eyelet [N]
};

// Score = maxScore minus the weighted penalties, never below 0 (the FLS/FRS form
// "max time - time - penalties", CSV rows fls5_score_formula and tassl_formula).
struct ScoringWeights {
  engine::Real maxScore = 600;           ///< points of a perfect run [points]
  engine::Real time = 1;                 ///< per second of the run [points/s]
  engine::Real timeOverWarning = 10;     ///< per second with the thread tension above the warning [points/s]
  engine::Real breakage = 100;           ///< per thread rupture [points]
  engine::Real collision = 5;            ///< per instrument collision (contact begun) [points]
  engine::Real collisionTime = 10;       ///< per second of instrument contact [points/s]
  engine::Real pathLength = 20;          ///< per metre of instrument tip path, all instruments [points/m]
  engine::Real airKnot = 50;             ///< knot tightened away from the ring [points]
  engine::Real loop = 20;                ///< per accidental loop formed [points]
  engine::Real cutBeforeTied = 100;      ///< per scissors cut of the suture before the knot is tied [points]
};

}  // namespace exercises
