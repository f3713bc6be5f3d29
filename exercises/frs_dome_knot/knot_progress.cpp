#include "exercises/frs_dome_knot/knot_progress.h"

#include <cstdio>
#include <cstdlib>

namespace exercises {

const char* knotPhaseName(KnotPhase p) {
  switch (p) {
    case KnotPhase::Threading: return "threading";
    case KnotPhase::Threaded: return "threaded";
    case KnotPhase::Throwing: return "throwing";
    case KnotPhase::Tied: return "tied";
    case KnotPhase::Complete: return "complete";
    case KnotPhase::TimedOut: return "timed-out";
  }
  return "?";
}

const char* knotEventName(KnotEventKind k) {
  switch (k) {
    case KnotEventKind::Threaded: return "threaded";
    case KnotEventKind::Unthreaded: return "unthreaded";
    case KnotEventKind::ThrowTied: return "throw-tied";
    case KnotEventKind::ThrowUndone: return "throw-undone";
    case KnotEventKind::KnotClass: return "knot-class";
    case KnotEventKind::LoopFormed: return "loop-formed";
    case KnotEventKind::Tightened: return "tightened";
    case KnotEventKind::AirKnot: return "air-knot";
    case KnotEventKind::Seated: return "seated";
    case KnotEventKind::CutBeforeTied: return "cut-before-tied";
    case KnotEventKind::TailCut: return "tail-cut";
    case KnotEventKind::ThreadBroken: return "thread-broken";
    case KnotEventKind::Completed: return "completed";
    case KnotEventKind::TimedOut: return "timed-out";
  }
  return "?";
}

namespace {

std::string describeThrow(const engine::Throw& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %s throw, %.2f turns", t.isDouble ? "double" : "single",
                t.handedness == engine::Handedness::Right ? "right-handed" : "left-handed", t.turns);
  return buf;
}

// Two readings of one knot: as many throws, of one class.
bool sameKnot(const engine::SurgicalKnotReport& a, const engine::SurgicalKnotReport& b) {
  return a.throws.size() == b.throws.size() && a.knotClass == b.knotClass;
}

}  // namespace

bool KnotProgress::knotIsRight(const engine::SurgicalKnotReport& r) const {
  if (static_cast<int>(r.throws.size()) < rules_.requiredThrows) return false;
  // The analyser's classes already check the alternation of hands and the first throw.
  if (rules_.requiredThrows == 1)
    return r.knotClass == (rules_.firstThrowDouble ? engine::SurgicalKnotClass::DoubleThrow
                                                   : engine::SurgicalKnotClass::HalfKnot);
  return r.knotClass == (rules_.firstThrowDouble ? engine::SurgicalKnotClass::Surgeons : engine::SurgicalKnotClass::Square);
}

void KnotProgress::emit(std::vector<KnotEvent>& out, double t, KnotEventKind k, std::string detail) {
  out.push_back(KnotEvent{t, k, std::move(detail)});
  events_.push_back(out.back());
}

std::vector<KnotEvent> KnotProgress::update(const KnotObservation& o) {
  std::vector<KnotEvent> out;
  const double t = o.time;
  if (phase_ == KnotPhase::Complete || phase_ == KnotPhase::TimedOut) return out;

  for (; ruptures_ < o.ruptures; ++ruptures_) emit(out, t, KnotEventKind::ThreadBroken);

  const bool threaded = std::abs(o.eyeletLinking[0]) == 1 && std::abs(o.eyeletLinking[1]) == 1;
  if (threaded != threaded_) emit(out, t, threaded ? KnotEventKind::Threaded : KnotEventKind::Unthreaded);
  threaded_ = threaded;

  // A reading whose throws do not make the thread's own knot, while that knot is still the
  // accepted one's, misreads it: a knot pulled flat reads fewer throws than it holds (README, "Not
  // done yet"), and the thread cannot pass through itself, so nothing changed. The accepted knot
  // stands as last read, and the missed throws' wraps are not taken for loops.
  const bool misread = !engine::throwsMatchTopology(o.knot) && engine::throwsMatchTopology(knot_) &&
                       o.knot.topology.sameKnot(knot_.topology);
  // Another knot is accepted once read for throwHoldTime on end (its readings restart the wait
  // when they change); a reading of the accepted one refreshes it and ends the wait.
  if (misread) {
    newKnotSince_.reset();
  } else if (sameKnot(o.knot, knot_)) {
    knot_ = o.knot;
    newKnotSince_.reset();
  } else {
    if (!newKnotSince_ || !sameKnot(o.knot, reading_)) newKnotSince_ = t;
    if (t - *newKnotSince_ >= rules_.throwHoldTime - 1e-9) {
      char since[32];
      std::snprintf(since, sizeof since, " (read since %.2f s)", *newKnotSince_);
      const std::vector<engine::Throw>& read = o.knot.throws;
      for (std::size_t i = knot_.throws.size(); i < read.size(); ++i)
        emit(out, t, KnotEventKind::ThrowTied,
             "throw " + std::to_string(i + 1) + ": " + describeThrow(read[i]) + since);
      if (read.size() < knot_.throws.size())
        emit(out, t, KnotEventKind::ThrowUndone, std::to_string(read.size()) + " throws left" + since);
      if (o.knot.knotClass != knot_.knotClass)
        emit(out, t, KnotEventKind::KnotClass, engine::surgicalKnotClassName(o.knot.knotClass));
      knot_ = o.knot;
      newKnotSince_.reset();
    }
  }
  reading_ = o.knot;

  // New loops count once they have been read for loopHoldTime on end; fewer lower the count.
  const std::size_t loops = misread ? loopCount_ : o.knot.loops.size();
  if (loops <= loopCount_) {
    loopCount_ = loops;
    newLoopsSince_.reset();
  } else {
    if (!newLoopsSince_) newLoopsSince_ = t;
    if (t - *newLoopsSince_ >= rules_.loopHoldTime - 1e-9) {
      loopsFormed_ += static_cast<int>(loops - loopCount_);
      loopCount_ = loops;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%zu loops (read since %.2f s)", loops, *newLoopsSince_);
      emit(out, t, KnotEventKind::LoopFormed, buf);
      newLoopsSince_.reset();
    }
  }

  // Tight: the accepted knot drawn together; seated or in the air is judged when it tightens.
  // A tight knot reads loose once read loose for throwHoldTime on end, as a throw is accepted:
  // its tightness jumps as the crossings that bound it come and go (14.2 to 24.0 r and back with
  // nothing moving, README "Exercises"). A knot whose throws are gone is loose at once (that was
  // held already).
  const double limit = tight_ ? rules_.looseTightness : rules_.maxTightness;
  const bool readTight = !knot_.throws.empty() && knot_.tightness > 0 && knot_.tightness <= limit;
  bool tight = readTight;
  if (tight_ && !readTight && !knot_.throws.empty()) {
    if (!looseSince_) looseSince_ = t;
    tight = t - *looseSince_ < rules_.throwHoldTime - 1e-9;
  }
  if (readTight || !tight) looseSince_.reset();
  if (tight && !tight_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "tightness %.1f, %.2f mm from the ring, %.2f mm from the ring or an eyelet",
                  knot_.tightness, knot_.ringDistance * 1e3, knot_.seatDistance * 1e3);
    emit(out, t, KnotEventKind::Tightened, buf);
    airKnot_ = knot_.airKnot;
    emit(out, t, airKnot_ ? KnotEventKind::AirKnot : KnotEventKind::Seated);
  }
  tight_ = tight;

  const bool wasTied = tied_;
  tied_ = threaded && tight && knotIsRight(knot_);
  // A cut counts as a tail's when the knot was tied before it or is tied after it.
  for (; cuts_ < o.cuts; ++cuts_) {
    if (wasTied || tied_) {
      ++tailCuts_;
      emit(out, t, KnotEventKind::TailCut, "tail " + std::to_string(tailCuts_));
    } else {
      ++cutsBeforeTied_;
      emit(out, t, KnotEventKind::CutBeforeTied);
    }
  }

  if (tied_ && tailCuts_ >= rules_.requiredCuts) {
    phase_ = KnotPhase::Complete;
    completionTime_ = t;
    emit(out, t, KnotEventKind::Completed);
  } else if (t >= rules_.timeLimit) {
    phase_ = KnotPhase::TimedOut;
    emit(out, t, KnotEventKind::TimedOut);
  } else if (!threaded) {
    phase_ = KnotPhase::Threading;
  } else if (knot_.throws.empty()) {
    phase_ = KnotPhase::Threaded;
  } else {
    phase_ = tied_ ? KnotPhase::Tied : KnotPhase::Throwing;
  }
  return out;
}

}  // namespace exercises
