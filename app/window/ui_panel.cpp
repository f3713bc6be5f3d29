#include "app/window/ui_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace app {
namespace {

ImVec4 toImGui(const Rgb& c, float a = 1.0f) { return ImVec4(c[0], c[1], c[2], a); }

void row(const char* label, const char* fmt, double value) {
  ImGui::TextDisabled("%s", label);
  ImGui::SameLine(150);
  ImGui::Text(fmt, value);
}

// The exercise's goals as the knot recogniser reads them from the thread, its faults, the score
// (nothing until complete, as in FLS/FRS; the penalties so far meanwhile) and the last events.
void drawExercise(const exercises::ExerciseOutcome& o) {
  if (!ImGui::CollapsingHeader("Exercise", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const ImVec4 good(0.45f, 0.9f, 0.45f, 1), bad(1, 0.4f, 0.3f, 1);
  const char* phase = exercises::knotPhaseName(o.phase);
  if (o.phase == exercises::KnotPhase::Complete)
    ImGui::TextColored(good, "%s in %.1f s", phase, o.completionTime);
  else if (o.phase == exercises::KnotPhase::TimedOut)
    ImGui::TextColored(bad, "%s", phase);
  else
    ImGui::Text("%s", phase);
  ImGui::TextDisabled("%s, %.1f mm apart", o.threaded ? "through both eyelets" : "not through both eyelets",
                      o.eyeletGap * 1e3);
  ImGui::Text("knot: %s", engine::surgicalKnotClassName(o.knotClass));
  for (std::size_t i = 0; i < o.throws.size(); ++i) {
    const engine::Throw& t = o.throws[i];
    ImGui::BulletText("%s %s-handed (%.1f turns)", t.isDouble ? "double" : "single",
                      t.handedness == engine::Handedness::Right ? "right" : "left", t.turns);
  }
  if (!o.throws.empty())
    ImGui::TextDisabled("tightness %.1f r%s%s", o.tightness, o.tight ? ", tight" : "", o.airKnot ? ", in the air" : "");
  if (o.loops > 0 || o.ruptures > 0 || o.cutsBeforeTied > 0)
    ImGui::TextColored(bad, "loops %d, breaks %d, cuts before tied %d", o.loops, o.ruptures, o.cutsBeforeTied);
  ImGui::TextDisabled("tails cut %d", o.tailCuts);
  const exercises::ExerciseScore& sc = o.score;
  if (sc.complete)
    ImGui::TextColored(good, "score %.1f", sc.total);
  else
    ImGui::TextDisabled("score when complete; penalties so far %.1f",
                        sc.metrics.penalties() + sc.airKnot + sc.loops + sc.cutBeforeTied);
  const std::size_t shown = std::min<std::size_t>(o.events.size(), 3);
  for (std::size_t i = o.events.size() - shown; i < o.events.size(); ++i) {
    const exercises::KnotEvent& e = o.events[i];
    ImGui::TextDisabled("%6.2f s %s %s", e.time, exercises::knotEventName(e.kind), e.detail.c_str());
  }
}

}  // namespace

PanelActions drawPanel(const WorldSnapshot& snapshot, PanelState& s) {
  PanelActions a;
  ImGui::SetNextWindowPos(ImVec2(12, 12), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.82f);
  ImGui::Begin("SutureSim", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("%s", s.sceneName.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("t = %.3f s", snapshot.time);
  if (s.failed) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "numerical trouble: paused (Reset to restart)");

  // Session.
  if (ImGui::Button(s.paused ? "Resume" : "Pause", ImVec2(80, 0))) a.togglePause = true;
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(60, 0))) a.step = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(60, 0))) a.reset = true;
  ImGui::SameLine();
  if (ImGui::Button("Shot")) a.screenshot = true;
  float speed = static_cast<float>(s.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.05f, 2.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) s.speed = speed;

  // The tension gauge (Jourdes 2022, section 3.5): the largest segment tension against rupture.
  ImGui::Separator();
  const double tension = snapshot.maxTension(), rupture = snapshot.ruptureOfMaxTension();
  const float fraction = rupture > 0 ? static_cast<float>(std::clamp(tension / rupture, 0.0, 1.0)) : 0.0f;
  const Rgb own = s.cues->threadColor(snapshot.threads.empty() ? std::string() : snapshot.threads[0].material);
  TensionCue gaugeCue = s.cues->tension;
  gaugeCue.enabled = true;
  const Rgb barColor = tensionColor(gaugeCue, own, tension, rupture);
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%.2f N / %.1f N", tension, rupture);
  ImGui::TextDisabled("thread tension");
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, toImGui(barColor));
  ImGui::ProgressBar(fraction, ImVec2(-1, 22), overlay);
  ImGui::PopStyleColor();
  if (!s.tensionHistory.empty())
    ImGui::PlotLines("##history", s.tensionHistory.data(), static_cast<int>(s.tensionHistory.size()), 0,
                     "last 5 s", 0.0f, static_cast<float>(std::max(rupture, 1e-3)), ImVec2(-1, 42));
  if (snapshot.breaks > 0) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "thread broken (%d)", snapshot.breaks);
  if (s.exercise) drawExercise(*s.exercise);

  // Material.
  if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen) && !snapshot.threads.empty()) {
    const ThreadView& t = snapshot.threads[0];
    ImGui::ColorButton("##own", toImGui(own), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    ImGui::Text("%s", t.material.empty() ? "(custom)" : t.material.c_str());
    row("diameter", "%.3f mm", 2e3 * t.collisionRadius);
    row("rupture force", "%.1f N", t.ruptureForce);
    row("length", "%.1f mm", 1e3 * t.totalRestLength());
  }

  // Colour cues.
  if (ImGui::CollapsingHeader("Colour cues", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("tension colours", &s.render->tube.tensionCue);
    float warning = static_cast<float>(s.cues->tension.warningFraction);
    if (ImGui::SliderFloat("warning at", &warning, 0.1f, 0.95f, "%.2f of rupture"))
      s.cues->tension.warningFraction = warning;
    ImGui::ColorButton("##warn", toImGui(s.cues->tension.warningColor), 0, ImVec2(14, 14));
    ImGui::SameLine();
    ImGui::TextDisabled("warning");
    ImGui::SameLine();
    ImGui::ColorButton("##rupt", toImGui(s.cues->tension.ruptureColor), 0, ImVec2(14, 14));
    ImGui::SameLine();
    ImGui::TextDisabled("rupture");
    // Force on rigid parts (Jourdes 2022, section 4.3.2).
    ImGui::Checkbox("instrument force", &s.cues->instrumentForce.enabled);
    float full = static_cast<float>(s.cues->instrumentForce.fullLoad);
    if (ImGui::SliderFloat("orange at", &full, 0.5f, 20.0f, "%.1f N")) s.cues->instrumentForce.fullLoad = full;
    ImGui::Checkbox("dome / eyelet force", &s.cues->obstacleForce.enabled);
    full = static_cast<float>(s.cues->obstacleForce.fullLoad);
    if (ImGui::SliderFloat("pink at", &full, 0.5f, 20.0f, "%.1f N")) s.cues->obstacleForce.fullLoad = full;
    ImGui::Checkbox("needle load", &s.cues->needleLoad.enabled);
    ImGui::Checkbox("shadows", &s.render->shadows);
  }

  // Solver statistics.
  if (ImGui::CollapsingHeader("Solver", ImGuiTreeNodeFlags_DefaultOpen)) {
    row("step time", "%.3f ms", snapshot.stepMs);
    row("steps / s", "%.0f", s.loop.stepsPerSecond);
    row("real time", "%.2fx", s.loop.realTimeFactor);
    row("iterations", "%.0f", snapshot.lastStep.iterations);
    row("residual", "%.2e m/s", snapshot.lastStep.residual);
    row("contacts", "%.0f", snapshot.lastStep.contacts);
    row("max elongation", "%.2e", snapshot.lastStep.maxElongation);
    row("frame", "%.1f ms", s.frameMs);
  }

  // Instruments.
  if (ImGui::CollapsingHeader("Instruments")) {
    for (int h = 0; h < 2; ++h) {
      const bool sel = static_cast<int>(s.selected) == h;
      const bool scissors = h == 1 && s.rightOnScissors;
      ImGui::TextColored(toImGui(h == 0 ? s.cues->leftTargetColor : s.cues->rightTargetColor), "%s %s%s%s",
                         sel ? ">" : " ", h == 0 ? "left" : "right", scissors ? " (scissors)" : "",
                         !scissors && s.holding[h] ? "  holding the thread" : "");
    }
    // Each instrument's contact force, in its tip's cue colour.
    for (const InstrumentView& v : snapshot.instruments) {
      const Rgb c = loadColor(s.cues->instrumentForce, s.cues->instrumentColor, v.force());
      ImGui::TextColored(toImGui(c), "instrument %d: %.2f N (thread %.2f, obstacles %.2f)", v.id, v.force(),
                         v.threadForce, v.obstacleForce);
    }
    if (s.clutch) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "clutch");
    float scale = static_cast<float>(s.motion->consoleScale);
    if (ImGui::SliderFloat("motion scale", &scale, 0.1f, 1.0f, "%.2f")) s.motion->consoleScale = scale;
    ImGui::TextDisabled("gamepad: %s", s.gamepad.empty() ? "none" : s.gamepad.c_str());
    if (s.udpPort > 0)
      ImGui::TextDisabled("UDP :%d  %lld ok, %lld dropped", s.udpPort, static_cast<long long>(s.udp.accepted),
                          static_cast<long long>(s.udp.dropped()));
    ImGui::TextDisabled("1/2 select, right-drag move, wheel depth");
    ImGui::TextDisabled("Q/E W/S A/D wrist, Space jaw, C clutch");
    if (s.exercise) ImGui::TextDisabled("3 swaps the right hand to the scissors and back");
    ImGui::TextDisabled("left-drag orbit, middle-drag pan, Shift+wheel zoom");
  }
  if (s.recording) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording");
  ImGui::End();
  return a;
}

}  // namespace app
