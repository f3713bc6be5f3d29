#pragma once
// The simulated world: threads and rigid shapes stepped with a fixed time step. No wall clock and
// no unordered containers, so the same inputs give the same state bit for bit.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "engine/collision/contact.h"
#include "engine/collision/shape.h"
#include "engine/rigid/instrument.h"
#include "engine/rigid/needle.h"
#include "engine/solver/constraint_problem.h"
#include "engine/solver/settings.h"
#include "engine/solver/shape_mount.h"
#include "engine/solver/step_report.h"
#include "engine/solver/thread_solver.h"
#include "engine/thread/thread.h"

namespace engine {

struct Energy {
  Real kinetic = 0;    ///< [J]
  Real potential = 0;  ///< gravity, zero at the origin [J]
  Real elastic = 0;    ///< beams and compliant constraints [J]
  Real total() const { return kinetic + potential + elastic; }
};

class World {
 public:
  explicit World(const WorldDef& def) : def_(def) {}

  // Adds a thread; def must pass validateThreadDef. Returns its index.
  int createThread(const ThreadDef& def);
  // Adds a static rigid shape. Returns its index.
  int addShape(const Shape& shape);
  // Puts shape `shape` on a spring (shape_mount.h) whose rest position is where it is now; the
  // mount must pass validateShapeMount. Returns the mount's index in mounts().
  int mountShape(int shape, const ShapeMount& mount);
  const std::vector<MountedShape>& mounts() const { return mounts_; }

  // Adds a kinematic instrument; def must pass validateInstrumentDef. Returns its id (ids are
  // never reused). It starts at rest at def.pose, with that pose as its target.
  int addInstrument(const InstrumentDef& def);
  // Removes it; a grasp it held is dropped (a Drop event until the next step).
  void removeInstrument(int id);
  // The pose the instrument moves towards from the next step on, within its limits.
  void setInstrumentTarget(int id, const InstrumentPose& target);
  bool hasInstrument(int id) const { return instruments_.count(id) > 0; }
  // Pose, grasp and the last step's contact and grasp forces (id must exist).
  const InstrumentState& instrument(int id) const { return instruments_.at(id); }
  const std::map<int, InstrumentState>& instruments() const { return instruments_; }
  // Grasps, releases, drops and cuts of the last step, in order.
  const std::vector<InstrumentEvent>& instrumentEvents() const { return instrumentEvents_; }
  // The static shapes, then each instrument's capsules (in id order) at its current pose: the
  // shapes contacts().shape refers to.
  const std::vector<Shape>& collisionShapes() const { return collisionShapes_; }
  // The instrument id a collision shape belongs to, -1 for a static shape or a needle's.
  int shapeOwner(int collisionShape) const { return shapeOwner_[collisionShape]; }

  // Adds a needle at def.pose; def must pass validateNeedleDef (checkNeedle says why not).
  // With a thread (its index), that thread's first or last point is tied to the swage by three
  // bilateral rows; the first step closes any distance between them. It starts free (resting).
  // Returns its id (ids are never reused). Its capsules follow the instruments' in
  // collisionShapes().
  int addNeedle(const NeedleDef& def, int thread = -1, ThreadEnd end = ThreadEnd::First);
  // Empty when addNeedle may take these; otherwise a sentence naming the problem.
  std::string checkNeedle(const NeedleDef& def, int thread, ThreadEnd end = ThreadEnd::First) const;
  bool hasNeedle(int id) const { return needles_.count(id) > 0; }
  // Pose, grasp, attachment and the last step's loads (id must exist).
  const NeedleState& needle(int id) const { return needles_.at(id); }
  const std::map<int, NeedleState>& needles() const { return needles_; }
  // Grasps, releases, bends and detachments of the last step, in order.
  const std::vector<NeedleEvent>& needleEvents() const { return needleEvents_; }
  // The needle id a collision shape belongs to, -1 for any other shape.
  int shapeNeedle(int collisionShape) const { return shapeNeedle_[collisionShape]; }

  // Advances by one time step and reports its health. Events of this step are in breakEvents().
  StepReport step();

  const WorldDef& def() const { return def_; }
  Real time() const { return time_; }
  std::int64_t stepCount() const { return steps_; }
  const std::vector<Thread>& threads() const { return threads_; }
  std::vector<Thread>& threads() { return threads_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  // Contacts of the last step with their solved impulses (force = impulse / h).
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<BreakEvent>& breakEvents() const { return breakEvents_; }
  Energy energy() const;
  // FNV-1a hash of the time and every node's state, for determinism checks.
  std::uint64_t stateHash() const;

 private:
  // The dynamic state a step changes (when no thread breaks), to redo a step.
  struct Snapshot {
    std::vector<std::vector<ThreadNode>> nodes;
    std::vector<std::vector<Real>> tensions;
    std::map<std::uint64_t, Vec3> warmStart;
    std::map<int, InstrumentState> instruments;
    std::map<int, NeedleState> needles;
    std::vector<MountedShape> mounts;
    std::vector<Vec3> mountPositions;
    std::set<std::tuple<int, int, int>> passing;
    Real time = 0;
    std::size_t events = 0;
    std::size_t instrumentEvents = 0;
    std::size_t needleEvents = 0;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  StepReport advance(Real h, int depth);
  // One step of length def.timeStep; a thread whose step is not finite gets its nodes back from
  // `before`.
  StepReport stepOnce(const WorldDef& def, const Snapshot& before);
  // The instruments whose jaws opened in the step just taken from `before` against a thread
  // pushing back with more than their drive's moment (InstrumentDef::maxJawTorque).
  std::vector<int> stalledJaws(const Snapshot& before, Real h) const;
  static StepReport merge(const StepReport& a, const StepReport& b);
  void buildRows(Real h);
  std::pair<Vec3, Vec3> contactTangents(const Contact& c) const;
  struct Row;
  // The row d . (p_a(u) - p_b(v)) of a contact at the curve points a and b (b only between
  // threads; a shape is still).
  Row contactRow(const Contact& c, const CurveLocation& a, const CurveLocation& b, const Vec3& d, bool polyline) const;
  void solveContacts(const WorldDef& def, StepReport& report);
  // The mounted shapes' share of the Delassus operator: each sees its contact rows through its
  // effective mass.
  void addMountResponses(Real h);
  // The mounted shapes' velocities from the solved contact impulses, and their move over h.
  void moveMounts(Real h);
  // The rows' Delassus operator W = J K^-1 J^T and each thread's responses to them.
  struct RowResponses {
    std::vector<std::vector<int>> rowsOf;  // per thread: the rows that touch it
    std::vector<std::vector<Eigen::Matrix<Real, 6, Eigen::Dynamic>>> dv;  // per thread and node
    std::vector<MatX> dmu;  // per thread: length multiplier changes
  };
  void assembleDelassus(const std::vector<Row>& rows, MatX& W, RowResponses& out);
  // A contact re-measured on the current curves: its closest points, normal and gap, and the
  // penetration allowed (10% of the thinner radius).
  struct EndGap {
    CurveLocation a, b;
    Vec3 normal;
    Real gap, allowed;
  };
  EndGap endGap(const Contact& c, const WorldDef& def) const;
  // Moves the nodes (not the velocities) so that the contacts end outside: see world.cpp.
  void projectContacts(const WorldDef& def);
  void breakThreads(StepReport& report);
  // Collision shapes: the static ones, then the instruments' capsules at their poses (id order),
  // moving to `next` in h (h = 0 or no entry: at rest).
  void buildCollisionShapes(const std::map<int, InstrumentPose>& next, Real h);
  // Which of its instrument's kInstrumentShapes parts a collision shape is (0 shaft, 1 upper jaw,
  // 2 lower jaw): buildCollisionShapes puts each instrument's parts after the static shapes.
  int instrumentPart(int shape) const { return (shape - static_cast<int>(shapes_.size())) % kInstrumentShapes; }
  // Drops the contacts of a grasped thread inside the jaws that hold it, on the stretch that runs
  // through them from the grasped point (the attachment holds it there), and those between the
  // two ends of a cut until they part.
  void dropHeldContacts();
  // Drops the contacts of a moving body that presses the thread against a higher-ranked surface
  // with no room between them, and of those passing through the thread since (see world.cpp);
  // returns how many.
  int dropPinchedContacts(Real h);
  std::set<std::tuple<int, int, int>> passing_;  // (thread, collision shape, segment) passing through
  // Forgets the cuts whose two ends have parted (their contacts count again); at the start of a
  // (sub)step only, so that a step redone in halves starts from the same cuts.
  void forgetPartedCutEnds();
  // The ends of a cut (the head thread's last segment, the tail thread's first) until they part.
  struct CutEnds {
    int head, tail;
  };
  std::vector<CutEnds> cutEnds_;
  // After a thread split into `thread` and `tail` (numbering of the tail: old segment
  // `firstTail` is its segment 0): grasps follow the piece; a grasp on `lost` (a removed
  // segment, or -1) is dropped.
  void remapGrasps(int thread, int tail, int firstTail, int lost);
  // Jaw transitions at the end of a step: grasp, release, cut.
  void updateJaws(const std::map<int, Real>& jawBefore);
  // The contacts' gaps at the end of the step, along their normals: adds them to the report's
  // penetrations and flags the step when one went deeper than allowed.
  void checkEndGaps(const WorldDef& def, StepReport& report) const;
  // The contacts at the end positions, those no row held among them: one that ends deeper than
  // the allowance and than the step began marks the step for halves.
  void checkNewContacts(const WorldDef& def, Real startThread, Real startShape, StepReport& report);

  // Needles (engine/rigid/needle.h). Where a needle ends the (sub)step whose instrument poses
  // are `next`: with its driver, or where it rests.
  Pose needlePoseAfter(const NeedleState& n, const std::map<int, InstrumentPose>& next) const;
  // The thread point at a thread's end (anchor zero).
  Grasp swagedEnd(int thread, ThreadEnd end) const;
  // The needle a driver holds, -1 for none.
  int needleHeldBy(int instrument) const;
  // Contacts of the attached thread at the swage, where the thread enters the needle.
  void dropSwageContacts();
  // This (sub)step's swage and contact impulses on each needle, in its frame (after the solve).
  void collectNeedleLoads();
  // Needles follow their drivers to the end of the (sub)step; the swage error is measured.
  void moveNeedles();
  // Forces and bending moments of the step, and the Bent event.
  void finishNeedleLoads(Real h);
  // Jaw transitions for needles: a closing driver grasps a needle between its jaws, an opening
  // one lets it go.
  void updateNeedleJaws(const std::map<int, Real>& jawBefore);
  // remapGrasps for the swage attachments; a lost swage segment detaches the thread.
  void remapNeedles(int thread, int tail, int firstTail, int lost);

  WorldDef def_;
  std::vector<Thread> threads_;
  std::vector<Shape> shapes_;
  std::vector<MountedShape> mounts_;
  std::map<int, InstrumentState> instruments_;
  int nextInstrument_ = 0;
  std::vector<InstrumentEvent> instrumentEvents_;
  std::vector<Shape> collisionShapes_;
  std::vector<int> shapeOwner_;
  std::map<int, InstrumentPose> nextPose_;  // instruments at the end of the (sub)step being solved
  int contactRowStart_ = 0;                // first contact row, after the length rows
  int planeRows_ = 0;                      // jaw-plane rows, between the contacts and the grasps
  std::vector<int> graspRows_;             // instrument of each grasp row triple, in row order
  Real stepEnd_ = 0;                       // time at which the instruments reach their goal [s]
  std::vector<BreakEvent> breakEvents_;
  std::map<int, NeedleState> needles_;
  int nextNeedle_ = 0;
  std::vector<NeedleEvent> needleEvents_;
  std::vector<int> shapeNeedle_;  // needle id of each collision shape, -1 for others
  std::vector<int> needleRows_;   // needle of each swage row triple, in row order (after the grasps)
  std::vector<ThreadSolver> solvers_;
  std::vector<char> prepared_;
  ContactDetector detector_;
  std::vector<Contact> contacts_;
  std::vector<std::vector<Vec3>> motion_;  // per thread and node: the step's predicted velocity
  std::vector<Contact> endContacts_;      // checkNewContacts' contacts at the step's end
  std::map<std::uint64_t, Vec3> warmStart_;  // contact key -> last world-frame impulse

  // Constraint rows for the Gauss-Seidel solve: entries, kinds and targets.
  struct Row {
    RowEntry entries[4];
    int count = 0;
  };
  std::vector<Row> rows_;
  RowResponses responses_, projection_;
  ConstraintProblem problem_;
  VecX lambda_;
  std::vector<std::vector<Vec6>> dv_;
  std::vector<std::vector<Real>> dmu_, lengthImpulse_;

  Real time_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace engine
