#pragma once
// Which runs the bench makes: scenes x methods x segment counts x time steps x materials.

#include <vector>

#include "app/bench/bench_case.h"

namespace app::bench {

// The accuracy runs; quick is a subset that finishes in about two minutes on two cores.
std::vector<Case> sweepCases(bool quick);
// Time per step of the free pendulum against segment count (20 to 640), h = 1 ms.
std::vector<Case> scalingCases(bool quick);

}  // namespace app::bench
