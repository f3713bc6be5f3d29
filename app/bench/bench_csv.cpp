#include "app/bench/bench_csv.h"

#include <cstdio>

namespace app::bench {
namespace {

std::string number(double v, const char* format = "%.6g") {
  if (v < 0) return {};
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::string csvHeader() {
  return "scene,method,iterations,substeps,material,segments,dt_ms,duration_s,steps,ms_per_step,"
         "trajectory_error_m,elongation,penetration_m,failed,reason";
}

std::string csvText(const std::vector<Result>& results) {
  std::string out = csvHeader() + "\n";
  for (const Result& r : results) {
    const Case& c = r.c;
    out += std::string(sceneName(c.scene)) + "," + c.method.name + "," + std::to_string(c.method.iterations) + "," +
           std::to_string(c.method.substeps) + "," + (c.paperMaterial ? "paper-vicryl-3-0" : "vicryl-3-0") + "," +
           std::to_string(c.segments) + "," + number(c.timeStep * 1e3) + "," + number(c.duration) + "," +
           std::to_string(r.steps) + "," + number(r.msPerStep, "%.5g") + "," + number(r.trajectoryError) + "," +
           number(r.elongation) + "," + number(r.penetration) + "," + (r.failed ? "1" : "0") + "," + r.reason + "\n";
  }
  return out;
}

}  // namespace app::bench
