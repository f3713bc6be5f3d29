#pragma once
// The bench's CSV file: one row per run, columns as in csvHeader() (schema in README.md):
//   scene, method, iterations, substeps, material, segments, dt_ms, duration_s, steps,
//   ms_per_step, trajectory_error_m, elongation, penetration_m, failed, reason
// A measure that does not apply to the scene is an empty field; failed is 0 or 1.

#include <string>
#include <vector>

#include "app/bench/bench_case.h"

namespace app::bench {

std::string csvHeader();  ///< the first line, without its newline
std::string csvText(const std::vector<Result>& results);

}  // namespace app::bench
