#include "app/bench/bench_command.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "app/atomic_file.h"
#include "app/bench/bench_csv.h"
#include "app/bench/bench_plot.h"
#include "app/bench/bench_sweep.h"

namespace app {
namespace {

// The folder an output file goes into must exist (we do not create folders behind the user).
std::string checkOutput(const std::string& option, const std::string& path) {
  if (path.empty()) return {};
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    return option + " '" + path + "': the folder " + parent.string() + " does not exist";
  return {};
}

std::string line(const bench::Result& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-13s %-11s %-16s %4d seg %5.2f ms: %9.4f ms/step", bench::sceneName(r.c.scene),
                r.c.method.name.c_str(), r.c.paperMaterial ? "paper-vicryl-3-0" : "vicryl-3-0", r.c.segments,
                r.c.timeStep * 1e3, r.msPerStep);
  std::string s = buf;
  if (r.trajectoryError >= 0) s += "  tip error " + std::to_string(r.trajectoryError);
  if (r.elongation >= 0) {
    std::snprintf(buf, sizeof buf, "  elongation %.3e", r.elongation);
    s += buf;
  }
  if (r.penetration >= 0) {
    std::snprintf(buf, sizeof buf, "  penetration %.3e m", r.penetration);
    s += buf;
  }
  if (r.failed) s += "  FAILED (" + r.reason + ")";
  return s;
}

}  // namespace

int benchCommand(const CliOptions& o, std::ostream& out, std::ostream& err) {
  for (const auto& [option, path] : {std::pair{"--csv", o.csv}, std::pair{"--plot", o.plot}}) {
    const std::string problem = checkOutput(option, path);
    if (!problem.empty()) {
      err << "suturesim: bench: " << problem << "\n";
      return kExitBadInput;
    }
  }
  // Before the sweep, not after it.
  if (!o.plot.empty()) {
    if (const std::string problem = bench::checkGnuplot(); !problem.empty()) {
      err << "suturesim: bench: " << problem << "\n";
      return kExitRunFailed;
    }
  }
  if (const std::string problem = bench::loadBenchMaterials(); !problem.empty()) {
    err << "suturesim: bench: " << problem << "\n";
    return kExitRunFailed;
  }
  std::vector<bench::Case> cases = bench::sweepCases(o.quick);
  const std::vector<bench::Case> scaling = bench::scalingCases(o.quick);
  out << "bench: " << cases.size() << " accuracy runs and " << scaling.size() << " scaling runs"
      << (o.quick ? " (quick)" : "") << "\n";
  std::map<bool, std::vector<engine::Vec3>> references;
  std::vector<bench::Result> results;
  for (const bench::Case& c : cases) {
    const std::vector<engine::Vec3>* reference = nullptr;
    if (c.scene == bench::SceneKind::Pendulum) {
      if (!references.count(c.paperMaterial)) references[c.paperMaterial] = bench::pendulumReference(c.paperMaterial);
      reference = &references[c.paperMaterial];
    }
    results.push_back(bench::runCase(c, reference));
    out << line(results.back()) << "\n" << std::flush;
  }

  // Scaling table: ms per step against segment count, one column per method.
  std::vector<bench::Result> scaled;
  for (const bench::Case& c : scaling) scaled.push_back(bench::runCase(c));
  out << "\ntime per step [ms], free pendulum, h = 1 ms, real vicryl 3-0\nsegments";
  std::vector<std::string> names;
  for (const bench::Result& r : scaled)
    if (r.c.segments == scaled.front().c.segments) names.push_back(r.c.method.name);
  for (const std::string& n : names) out << "  " << n;
  out << "\n";
  for (std::size_t i = 0; i < scaled.size(); i += names.size()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%8d", scaled[i].c.segments);
    out << buf;
    for (std::size_t k = 0; k < names.size() && i + k < scaled.size(); ++k) {
      std::snprintf(buf, sizeof buf, "  %*.4f%s", static_cast<int>(names[k].size()), scaled[i + k].msPerStep,
                    scaled[i + k].failed ? "!" : "");
      out << buf;
    }
    out << "\n";
  }
  results.insert(results.end(), scaled.begin(), scaled.end());

  int failed = 0;
  for (const bench::Result& r : results) failed += r.failed;
  out << "\n" << results.size() << " runs, " << failed << " failed (expected: the alternatives' failure modes)\n";
  if (!o.csv.empty()) {
    const std::string problem = writeFileAtomically(o.csv, bench::csvText(results));
    if (!problem.empty()) {
      err << "suturesim: bench: " << problem << "\n";
      return kExitRunFailed;
    }
    out << "wrote " << o.csv << "\n";
  }
  if (!o.plot.empty()) {
    const std::string problem = bench::renderPlot(results, o.plot);
    if (!problem.empty()) {
      err << "suturesim: bench: " << problem << "\n";
      return kExitRunFailed;
    }
    out << "wrote " << o.plot << "\n";
  }
  return kExitOk;
}

}  // namespace app
