#include "app/input/console.h"

#include <algorithm>

namespace app {

void ConsoleHand::apply(const MasterSample& sample, double motionScale, InstrumentTarget& target) {
  if (sample.absolute) {
    target.position = sample.position;
    target.orientation = sample.orientation.normalized();
    target.jaw = std::clamp(sample.jaw, 0.0, kJawOpen);
    anchored_ = false;
    return;
  }
  if (sample.clutch) {
    // Clutched: the master is repositioned; the instrument (and its jaw) hold still.
    anchored_ = false;
    return;
  }
  if (anchored_) {
    target.position += motionScale * (sample.position - lastPosition_);
    const engine::Quat delta = sample.orientation * lastOrientation_.conjugate();
    target.orientation = (delta * target.orientation).normalized();
  }
  target.jaw = std::clamp(sample.jaw, 0.0, kJawOpen);
  lastPosition_ = sample.position;
  lastOrientation_ = sample.orientation.normalized();
  anchored_ = true;
}

}  // namespace app
