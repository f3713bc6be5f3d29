#pragma once
// The FRS dome knot-tying exercise at run time: the world built from its config (dome, eyelets,
// thread, two needle drivers and the scissors as engine instruments), stepped with instrument
// targets, its goals followed from the thread's geometry (KnotProgress), its metrics and score.
// The config's needle is swaged to the thread's last end, resting beside it until a driver takes it.
// Runs, replays, the window and tests all step it through step(), so they step alike.

#include <array>
#include <memory>
#include <string>

#include "engine/solver/world.h"
#include "engine/topology/surgical_knot.h"
#include "exercises/frs_dome_knot/config.h"
#include "exercises/frs_dome_knot/knot_observer.h"
#include "exercises/frs_dome_knot/knot_progress.h"
#include "exercises/instrument_target.h"
#include "exercises/metrics.h"
#include "exercises/world_metrics.h"

namespace exercises {

// The score: the metrics' penalties, the knot's faults, and zero for a task not completed
// (FLS/FRS: an incomplete task scores nothing).
struct ExerciseScore {
  Score metrics;               ///< time, tension, breakage, collisions, path
  double airKnot = 0;          ///< [points]
  double loops = 0;            ///< [points]
  double cutBeforeTied = 0;    ///< [points]
  bool complete = false;
  double total = 0;            ///< max(0, maxScore - all penalties) when complete, else 0
};

// Where the exercise stands, for reports: the knot state (the knot as accepted,
// KnotProgress::acceptedKnot), completion and score.
struct ExerciseOutcome {
  std::string exercise;
  KnotPhase phase = KnotPhase::Threading;
  bool threaded = false;
  std::vector<engine::Throw> throws;
  engine::SurgicalKnotClass knotClass = engine::SurgicalKnotClass::None;
  bool tight = false;
  double tightness = 0;      ///< engine::SurgicalKnotReport::tightness [thread radii]
  bool airKnot = false;
  double ringDistance = 0;   ///< knot to the ring between the eyelets [m]
  double seatDistance = 0;   ///< knot to that ring or an eyelet, what the air knot is judged by [m]
  // Between the eyelets' wires along the line of their centres: their centres' distance less both
  // wire radii [m], 0 when the facing rings touch, as the FRS task draws them (CSV frs_knot_task),
  // below 0 once drawn on past each other (the tightened throw ends at -0.54 mm).
  double eyeletGap = 0;
  int loops = 0;             ///< accidental loops formed
  int tailCuts = 0, cutsBeforeTied = 0, ruptures = 0;
  bool complete = false;
  double completionTime = 0;  ///< [s]
  ExerciseScore score;
  std::vector<KnotEvent> events;
};

class FrsDomeKnotExercise {
 public:
  // The thread's knot is read every this many seconds of simulated time (and after the last step):
  // 50 ms, ten times faster than a throw can be tied at the instruments' speed limits.
  static constexpr double kObservePeriod = 0.05;

  // Empty with `error` when the dome mesh cannot be loaded.
  static std::unique_ptr<FrsDomeKnotExercise> create(const FrsDomeKnotConfig& config, std::string& error);

  engine::World& world() { return *world_; }
  const engine::World& world() const { return *world_; }
  const FrsDomeKnotConfig& config() const { return config_; }
  // Engine instrument ids in Instrument order.
  const std::array<int, kInstrumentCount>& instruments() const { return ids_; }
  // The engine needle swaged to the thread's last end.
  int needle() const { return needle_; }
  // The instruments' initial poses as targets.
  InstrumentTargets restingTargets() const;

  // Sets the instruments' targets, steps the world once, adds the step to the metrics and, when
  // an observation is due, updates the knot state.
  engine::StepReport step(const InstrumentTargets& targets);
  // A last observation of the final state (after the last step).
  void finish();

  const KnotProgress& progress() const { return progress_; }
  Metrics metrics() const { return metrics_.metrics(); }
  ExerciseScore score() const;
  ExerciseOutcome outcome() const;
  int observations() const { return observations_; }
  // The current suture piece (a thread index; -1 before the first observation).
  int suturePiece() const { return suturePiece_; }

 private:
  explicit FrsDomeKnotExercise(const FrsDomeKnotConfig& config);
  void observe();

  FrsDomeKnotConfig config_;
  std::unique_ptr<engine::World> world_;
  std::array<int, kInstrumentCount> ids_{-1, -1, -1};
  int needle_ = -1;
  KnotRings rings_;
  engine::SurgicalKnotOptions knotOptions_;
  KnotProgress progress_;
  WorldMetrics metrics_;
  std::int64_t observeEvery_ = 50;
  int observations_ = 0;
  int suturePiece_ = -1;
  int cuts_ = 0, ruptures_ = 0;
};

}  // namespace exercises
