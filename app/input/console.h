#pragma once
// Master-console semantics for pose devices: clutch and motion scaling. While the clutch is
// held, the master moves freely and the instrument stays; released, the instrument follows the
// master's displacement times the motion scale (a console's 2:1 or 3:1 is 0.5 or 0.33), and its
// rotation 1:1. Pure state machine, one per hand.

#include "app/input/targets.h"

namespace app {

struct MasterSample {
  engine::Vec3 position = engine::Vec3::Zero();       ///< master tip in its own frame [m]
  engine::Quat orientation = engine::Quat::Identity();
  double jaw = kJawOpen;  ///< [rad]
  bool clutch = false;    ///< held: the instrument does not follow
  bool absolute = false;  ///< the pose is the target itself (world frame), not a master motion
};

class ConsoleHand {
 public:
  // Applies one sample to `target`. The first relative sample (and the first after a clutch
  // release) only anchors the master.
  void apply(const MasterSample& sample, double motionScale, InstrumentTarget& target);
  void reset() { anchored_ = false; }

 private:
  bool anchored_ = false;
  engine::Vec3 lastPosition_ = engine::Vec3::Zero();
  engine::Quat lastOrientation_ = engine::Quat::Identity();
};

}  // namespace app
