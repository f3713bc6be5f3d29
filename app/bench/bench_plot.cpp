#include "app/bench/bench_plot.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include <sys/wait.h>

namespace app::bench {
namespace {

// Zero errors (an exact constraint, no contact) are drawn at this floor of the log axes.
constexpr double kFloor = 1e-12;

// One distinct colour per method (gnuplot's default cycle repeats after eight).
const std::array<const char*, 10> kColours = {"#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#ff7f0e",
                                              "#d62728", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};

struct Panel {
  std::string title, ylabel;
  std::function<bool(const Result&)> in;
  std::function<double(const Result&)> value;  ///< negative: none
};

std::vector<Panel> panels() {
  const auto stretch = [](const Result& r) {
    return r.c.scene == SceneKind::Stretch5 || r.c.scene == SceneKind::Stretch15;
  };
  const auto contact = [](const Result& r) { return sceneHasContacts(r.c.scene); };
  return {
      {"hanging pendulum: tip trajectory error against Bezier, 160 segments, h = 0.25 ms", "max tip error [m]",
       [](const Result& r) { return r.c.scene == SceneKind::Pendulum; },
       [](const Result& r) { return r.trajectoryError; }},
      {"5 N and 15 N stretch: steady elongation (real F/EA: 1.5e-2, 4.4e-2)", "|L/L0 - 1|", stretch,
       [](const Result& r) { return r.elongation; }},
      {"cylinder wrap, knot, fast pull: deepest penetration", "penetration [m]", contact,
       [](const Result& r) { return r.penetration; }},
      {"cylinder wrap, knot, fast pull: max segment elongation", "max |l/l0 - 1|", contact,
       [](const Result& r) { return r.elongation; }},
  };
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

}  // namespace

std::string gnuplotScript(const std::vector<Result>& results, const std::string& pngPath) {
  std::vector<std::string> methods;
  for (const Result& r : results)
    if (std::find(methods.begin(), methods.end(), r.c.method.name) == methods.end()) methods.push_back(r.c.method.name);

  std::string data, plots;
  const std::vector<Panel> ps = panels();
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const Panel& panel = ps[p];
    double top = kFloor;
    for (const Result& r : results)
      if (panel.in(r) && r.msPerStep > 0) top = std::max(top, panel.value(r));
    std::string terms;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      // Real material as filled circles, the paper's inflated one as triangles; one front over both.
      std::vector<std::pair<double, double>> all;
      const std::string lc = std::string(" lc rgb '") + kColours[m % kColours.size()] + "'";
      bool titled = false;
      for (int paper = 0; paper < 2; ++paper) {
        std::vector<std::pair<double, double>> pts;
        for (const Result& r : results)
          if (panel.in(r) && !r.failed && r.c.method.name == methods[m] && r.c.paperMaterial == (paper == 1) &&
              r.msPerStep > 0 && panel.value(r) >= 0)
            pts.push_back({r.msPerStep, std::max(panel.value(r), kFloor)});
        if (pts.empty()) continue;
        const std::string name = "$p" + std::to_string(p) + "m" + std::to_string(m) + (paper ? "paper" : "real");
        data += name + " << EOD\n";
        for (const auto& [x, y] : pts) data += num(x) + " " + num(y) + "\n";
        data += "EOD\n";
        terms += (terms.empty() ? "" : ", ") + name + " with points pt " + (paper ? "9" : "7") + " ps 0.9" + lc +
                 (titled ? std::string(" notitle") : " title " + quoted(methods[m]));
        titled = true;
        all.insert(all.end(), pts.begin(), pts.end());
      }
      if (all.empty()) continue;
      std::sort(all.begin(), all.end());
      const std::string front = "$p" + std::to_string(p) + "m" + std::to_string(m) + "front";
      data += front + " << EOD\n";
      double best = 1e300;
      for (const auto& [x, y] : all)
        if (y < best) {
          best = y;
          data += num(x) + " " + num(y) + "\n";
        }
      data += "EOD\n";
      terms += ", " + front + " with lines lw 1.5" + lc + " notitle";
    }
    std::vector<std::pair<double, double>> failed;
    for (const Result& r : results)
      if (panel.in(r) && r.failed && r.msPerStep > 0)
        failed.push_back({r.msPerStep, panel.value(r) > kFloor ? std::min(panel.value(r), 3 * top) : 3 * top});
    if (!failed.empty()) {
      const std::string name = "$p" + std::to_string(p) + "fail";
      data += name + " << EOD\n";
      for (const auto& [x, y] : failed) data += num(x) + " " + num(y) + "\n";
      data += "EOD\n";
      terms += (terms.empty() ? "" : ", ") + name +
               " with points pt 2 ps 1.6 lw 2 lc rgb 'black' title 'failed (NaN, diverged, exploded, penetrated, topology, rupture, timeout)'";
    }
    plots += "set title " + quoted(panel.title) + "\nset ylabel " + quoted(panel.ylabel + " (0 drawn at 1e-12)") + "\n";
    plots += terms.empty() ? "set label 1 'no runs' at graph 0.45, 0.5\nplot [1e-3:1e2] [1e-12:1] 1/0 notitle\nunset label 1\n"
                           : "plot " + terms + "\n";
  }
  std::string script = "set terminal pngcairo size 1800,1200 font ',10'\nset output " + quoted(pngPath) + "\n";
  script += data;
  script += "set multiplot layout 2,2 title 'suturesim bench: speed against accuracy (median wall time of a step; "
            "circles real vicryl 3-0, triangles the paper''s inflated set; lines: each method''s Pareto front)'\n";
  script += "set logscale xy\nset format y '%.0e'\nset grid\nset key top right font ',8'\nset xlabel 'ms per step'\n";
  script += plots + "unset multiplot\n";
  return script;
}

namespace {

std::string gnuplotProgram() {
  const char* env = std::getenv("SUTURESIM_GNUPLOT");
  return env != nullptr && *env != '\0' ? env : "gnuplot";
}

}  // namespace

std::string checkGnuplot() {
  const std::string program = gnuplotProgram();
  if (program.find('\'') != std::string::npos) return "the gnuplot path must not contain a quote: " + program;
  const int status = std::system(("'" + program + "' --version >/dev/null 2>&1").c_str());
  if (status != 0) return "cannot run " + program + " (install gnuplot-nox, or set SUTURESIM_GNUPLOT)";
  return {};
}

std::string renderPlot(const std::vector<Result>& results, const std::string& pngPath) {
  const std::string program = gnuplotProgram();
  if (const std::string problem = checkGnuplot(); !problem.empty()) return problem;
  // gnuplot's own messages go to stderr, with ours.
  FILE* pipe = ::popen(("'" + program + "' 1>&2").c_str(), "w");
  if (pipe == nullptr) return "could not start " + program;
  const std::string script = gnuplotScript(results, pngPath);
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0) return program + " failed on the chart's script (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  FILE* png = std::fopen(pngPath.c_str(), "rb");
  if (png == nullptr) return program + " wrote no " + pngPath;
  std::fclose(png);
  return {};
}

}  // namespace app::bench
