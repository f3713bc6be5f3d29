#pragma once
// The bench's chart: a gnuplot script (pngcairo) with one panel per error measure, ms per step
// on a log x axis, one colour per method (its runs as points, its Pareto front as a line),
// failed runs as black crosses (at their last value, or at the panel's top when they have none).

#include <string>
#include <vector>

#include "app/bench/bench_case.h"

namespace app::bench {

std::string gnuplotScript(const std::vector<Result>& results, const std::string& pngPath);

// Empty when gnuplot ($SUTURESIM_GNUPLOT, else gnuplot on the PATH) runs; else what is wrong.
std::string checkGnuplot();

// Runs gnuplot ($SUTURESIM_GNUPLOT, else gnuplot on the PATH) on the script. Returns an empty
// string, or what went wrong.
std::string renderPlot(const std::vector<Result>& results, const std::string& pngPath);

}  // namespace app::bench
