#pragma once
// What one time step reports: health figures and events. The engine never aborts on numerical
// trouble; it flags it here and keeps the last good state.

#include "engine/math/types.h"

namespace engine {

struct StepReport {
  Real time = 0;            ///< simulated time at the end of the step [s]
  Real maxElongation = 0;   ///< max over segments of |L - L_rest| / L_rest at the end of the step
  Real maxTension = 0;      ///< max segment tension [N]
  int iterations = 0;       ///< constraint solver iterations (1 for the direct solve)
  Real residual = 0;        ///< max constraint residual |H v - C' mu - r| [m/s]
  int nanCount = 0;         ///< threads whose step produced non-finite values (state restored)
  bool diverged = false;    ///< non-finite values or speeds beyond any physical motion
  bool solverFailed = false;  ///< a factorisation met a zero or non-finite pivot (state kept)
  int breaks = 0;           ///< threads that broke in this step (see World::breakEvents)
  int substeps = 1;         ///< violent steps are subdivided (World::step)
  int contacts = 0;         ///< contacts found at the start of the step
  Real maxThreadPenetration = 0;  ///< deepest overlap of two thread surfaces, start or end [m]
  Real maxShapePenetration = 0;   ///< deepest overlap of a thread with a shape, start or end [m]
  bool contactOverrun = false;    ///< a contact ended deeper than allowed (the step is redone)
  int pinched = 0;                ///< instrument and needle contacts let through: no room for the thread against a shape
  int stalledJaws = 0;  ///< instruments whose jaws stopped where they were: opening asked more than their drive gives
  Real maxGraspError = 0;  ///< largest distance of a grasped thread point from its jaw point, end of step [m]
};

struct BreakEvent {
  Real time = 0;      ///< [s]
  int thread = 0;     ///< index of the thread that broke; its tail becomes a new thread
  int newThread = 0;  ///< index of the tail
  int segment = 0;    ///< the segment that broke, in the original thread's numbering
  Real tension = 0;   ///< tension at rupture [N]
};

}  // namespace engine
