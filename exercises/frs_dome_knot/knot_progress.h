#pragma once
// The FRS dome knot task's goals as a state machine over what the thread's geometry shows, never
// over the gestures that made it: the suture through both eyelets, the throws in the order tied
// (engine/topology/surgical_knot.h), the knot seated at the ring or tightened in the air, loops,
// tightness, the tails cut by the scissors, the time limit. Pure: observations in, events out.
// The knot's throws and class flicker while a throw forms, so a new knot is accepted only once it
// has been read for KnotRules::throwHoldTime; ruptures, cuts and threading count at once.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/topology/surgical_knot.h"

namespace exercises {

// What the thread looks like after a step (built by observeKnot from the world, or in tests from
// constructed curves).
struct KnotObservation {
  double time = 0;                          ///< [s]
  std::array<int, 2> eyeletLinking{0, 0};   ///< rounded linking of the suture with each eyelet
  engine::SurgicalKnotReport knot;          ///< of the suture, with the ring between the eyelets
  int ruptures = 0;                         ///< thread breaks by tension so far (not cuts)
  int cuts = 0;                             ///< scissors cuts so far
};

enum class KnotPhase {
  Threading,  ///< the suture is not through both eyelets
  Threaded,   ///< through both, no throw yet
  Throwing,   ///< throws tied, the knot not yet complete
  Tied,       ///< the required knot is tied tight (seated or in the air); tails not cut
  Complete,   ///< tied and both tails cut
  TimedOut,   ///< the time limit passed first
};
const char* knotPhaseName(KnotPhase p);

struct KnotRules {
  int requiredThrows = 3;  ///< FRS: a surgeon's knot (a double throw, then a single) and one more throw
  bool firstThrowDouble = true;  ///< the first throw must be a double throw (surgeon's knot)
  // Tight: the knot's tightness (engine::SurgicalKnotReport::tightness: its radius about its axis
  // or half its length per turn, in thread radii) at most this. Three throws with touching
  // strands measure 6.6, the same drawn loose (0.25 mm wrap radius, 2 mm between throws) 26.1
  // (tests/exercises/frs_dome_knot/knot_progress_test.cpp); from the simulation, a double locked
  // across the eyelets' gap 13.7, a slack half knot lying along the strand 45.6
  // (tests/engine/topology/surgical_knot_test.cpp). 16 is between them.
  double maxTightness = 16;
  // A tight knot reads loose again only beyond this: a closed throw pulled on reads 15.3 to 17.5
  // as its strands settle (the air-knot probes, README "Exercises"), which must not tighten it
  // again and again; the loose knot above reads 28.1.
  double looseTightness = 20;
  // A loop counts once it has been read this long on end [s]: while a throw forms, its wraps read
  // as a loop whenever a reading misses the throw (up to 0.5 s on end in an earlier first throw).
  double loopHoldTime = 1.0;
  // A knot with another number of throws or class is accepted once it has been read this long on
  // end [s]. In the shipped first throw the throw is missed for up to 4 readings on end (9.10 to
  // 9.25 s) and held from 9.30 to 11.85 s; before its spiral was lowered, for up to 6 (0.25 s).
  // Twice that longest miss, and short against the seconds a throw takes. A tight knot reads
  // loose once read loose this long on end.
  double throwHoldTime = 0.5;
  int requiredCuts = 2;     ///< both tails
  double timeLimit = 600;   ///< [s]
};

enum class KnotEventKind {
  Threaded,        ///< the suture went through both eyelets
  Unthreaded,      ///< it left an eyelet
  ThrowTied,       ///< the accepted number of throws grew (detail: the new throw)
  ThrowUndone,     ///< it fell
  KnotClass,       ///< the accepted knot's class changed
  LoopFormed,      ///< an accidental loop appeared and stayed (KnotRules::loopHoldTime)
  Tightened,       ///< the accepted knot became tight
  AirKnot,         ///< tightened away from the ring
  Seated,          ///< tightened at the ring
  CutBeforeTied,   ///< the scissors cut the suture before the knot was tied (a fault)
  TailCut,         ///< a tail cut after the knot was tied
  ThreadBroken,    ///< a rupture by tension
  Completed,
  TimedOut,
};
const char* knotEventName(KnotEventKind k);

struct KnotEvent {
  double time = 0;  ///< [s]
  KnotEventKind kind = KnotEventKind::Threaded;
  std::string detail;
};

class KnotProgress {
 public:
  explicit KnotProgress(const KnotRules& rules = {}) : rules_(rules) {}

  // One observation, in time order; returns the events it caused (also kept in events()).
  std::vector<KnotEvent> update(const KnotObservation& o);

  KnotPhase phase() const { return phase_; }
  bool complete() const { return phase_ == KnotPhase::Complete; }
  const std::vector<KnotEvent>& events() const { return events_; }
  // The accepted knot: the last reading of the throws and class held for throwHoldTime (its
  // turns, tightness and ring distance from that reading). Phase, tightness and events follow it.
  const engine::SurgicalKnotReport& acceptedKnot() const { return knot_; }
  // The last observation's knot as read, flicker and all.
  const engine::SurgicalKnotReport& lastReading() const { return reading_; }
  bool threaded() const { return threaded_; }
  bool tight() const { return tight_; }
  bool airKnot() const { return airKnot_; }  ///< the knot was last tightened away from the ring
  int loopsFormed() const { return loopsFormed_; }
  int tailCuts() const { return tailCuts_; }
  int cutsBeforeTied() const { return cutsBeforeTied_; }
  int ruptures() const { return ruptures_; }
  double completionTime() const { return completionTime_; }  ///< [s], when Complete
  const KnotRules& rules() const { return rules_; }

  // The knot of `report` meets the rules: the throw count, the first a double throw if required,
  // each single throw after it opposite-handed to the one before (a surgeon's or square knot).
  bool knotIsRight(const engine::SurgicalKnotReport& report) const;

 private:
  void emit(std::vector<KnotEvent>& out, double t, KnotEventKind k, std::string detail = {});

  KnotRules rules_;
  KnotPhase phase_ = KnotPhase::Threading;
  engine::SurgicalKnotReport knot_;     ///< accepted
  engine::SurgicalKnotReport reading_;  ///< last read
  // [s] since when readings of reading_'s throws and class, not knot_'s, have come on end
  std::optional<double> newKnotSince_;
  std::vector<KnotEvent> events_;
  bool threaded_ = false, tight_ = false, airKnot_ = false, tied_ = false;
  std::size_t loopCount_ = 0;      ///< loops counted and still read
  std::optional<double> newLoopsSince_;  ///< [s] since when more than loopCount_ have been read
  std::optional<double> looseSince_;     ///< [s] since when the tight knot has been read loose
  int loopsFormed_ = 0;
  int cuts_ = 0, tailCuts_ = 0, cutsBeforeTied_ = 0, ruptures_ = 0;
  double completionTime_ = 0;
};

}  // namespace exercises
