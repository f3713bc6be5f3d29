#include "exercises/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/math/so3.h"
#include "engine/scene/yaml_reader.h"

namespace exercises {
namespace {

using engine::Quat;
using engine::Vec3;

constexpr std::string_view kRootKeys[] = {"keyframes"};
constexpr std::string_view kKeyframeKeys[] = {"time", "instrument", "position", "orientation", "jaw"};
constexpr std::string_view kOrientationKeys[] = {"axis", "angle", "quaternion"};
// A quaternion written with rounded components (0.7071) is normalised; farther off is a mistake.
constexpr double kUnitTolerance = 1e-3;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Slope of the parabola through three keys at the middle one: Catmull-Rom for uneven times.
template <class T>
T threePointSlope(const T& before, const T& after, double dtBefore, double dtAfter) {
  return (before * dtAfter + after * dtBefore) / (dtBefore + dtAfter);
}

// The Catmull-Rom slope of one coordinate made monotone (Fritsch and Carlson, SIAM J. Numer.
// Anal. 17, 1980): zero where the keys turn back or rest (a repeated pose is a stop, not a pass),
// and at most 3 times either side's secant, so no interval leaves the range of its two keys. An
// instrument never swings past a key it was sent to: next to tissue that matters.
double monotoneSlope(double before, double after, double dtBefore, double dtAfter) {
  if (before * after <= 0) return 0;
  const double m = threePointSlope(before, after, dtBefore, dtAfter);
  const double limit = 3 * std::min(std::abs(before), std::abs(after));
  return std::abs(m) > limit ? std::copysign(limit, m) : m;
}

class TrajectoryParser {
 public:
  TrajectoryParser(const std::string& file, std::vector<engine::ConfigError>& errors) : reader_(file, errors) {}

  std::vector<Keyframe> parse(const YAML::Node& root) {
    std::vector<Keyframe> keys;
    reader_.forEachEntry(root, "the trajectory", kRootKeys, [&](const std::string&, const YAML::Node& list) {
      if (list.IsSequence() && list.size() == 0) {
        reader_.error(list, "keyframes is empty; a trajectory needs at least one keyframe");
        return;
      }
      reader_.forEachItem(list, "keyframes", [&](int i, const YAML::Node& item) { parseKeyframe(i, item, keys); });
    });
    reader_.requireKeys(root, "the trajectory", kRootKeys);
    return keys;
  }

 private:
  void parseKeyframe(int index, const YAML::Node& item, std::vector<Keyframe>& keys) {
    const std::string what = "keyframes[" + std::to_string(index) + "]";
    const int errorsBefore = reader_.errorCount();
    Keyframe k;
    bool haveTime = false, haveInstrument = false;
    YAML::Node timeNode;
    reader_.forEachEntry(item, what, kKeyframeKeys, [&](const std::string& key, const YAML::Node& v) {
      if (key == "time") {
        haveTime = reader_.readReal(v, what + ".time", k.time, engine::isNonNegative, "be at least 0");
        timeNode.reset(v);
      } else if (key == "instrument") {
        int i = 0;
        haveInstrument = reader_.readChoice(v, what + ".instrument", kInstrumentNames, i);
        k.instrument = static_cast<Instrument>(i);
      } else if (key == "position") {
        reader_.readVec3(v, what + ".position", k.target.position);
      } else if (key == "orientation") {
        parseOrientation(v, what + ".orientation", k.target.orientation);
      } else if (key == "jaw") {
        double jaw = 0;
        if (reader_.readReal(v, what + ".jaw", jaw)) {
          if (jaw < 0 || jaw > kJawOpen)
            reader_.error(v, what + ".jaw must be from 0 (closed) to " + number(kJawOpen) + " rad (open), got " +
                                 engine::describeNode(v));
          else
            k.target.jaw = jaw;
        }
      }
    });
    reader_.requireKeys(item, what, kKeyframeKeys);
    if (haveTime && haveInstrument) {
      const int track = static_cast<int>(k.instrument);
      if (previous_[track] >= 0 && !(k.time > times_[track])) {
        reader_.error(timeNode, what + ".time " + number(k.time) + " s must be greater than the previous " +
                                    std::string(instrumentName(k.instrument)) + " keyframe's " +
                                    number(times_[track]) + " s (keyframes[" + std::to_string(previous_[track]) +
                                    "])");
      }
      previous_[track] = index;
      times_[track] = k.time;
    }
    if (reader_.errorCount() == errorsBefore) keys.push_back(k);
  }

  void parseOrientation(const YAML::Node& map, const std::string& what, Quat& out) {
    Vec3 axis = Vec3::Zero();
    double angle = 0;
    bool haveAxis = false, haveAngle = false, haveQuat = false;
    Quat q = Quat::Identity();
    reader_.forEachEntry(map, what, kOrientationKeys, [&](const std::string& key, const YAML::Node& v) {
      if (key == "axis") {
        if (reader_.readVec3(v, what + ".axis", axis)) {
          haveAxis = true;
          if (!(axis.norm() > 1e-12)) {
            reader_.error(v, what + ".axis must not be zero");
            haveAxis = false;
          }
        }
      } else if (key == "angle") {
        haveAngle = reader_.readReal(v, what + ".angle", angle);
      } else if (key == "quaternion") {
        haveQuat = readQuaternion(v, what + ".quaternion", q);
      }
    });
    if (!map.IsMap()) return;
    const auto present = [&](std::string_view key) { return !engine::findKey(map, key).IsNull(); };
    const bool axisKey = present("axis"), angleKey = present("angle"), quatKey = present("quaternion");
    if (quatKey && (axisKey || angleKey)) {
      reader_.error(engine::findKey(map, "quaternion"),
                    what + " takes either 'quaternion' or 'axis' and 'angle', not both");
      return;
    }
    if (!quatKey && axisKey != angleKey) {
      reader_.error(map, what + (axisKey ? " has 'axis' but no 'angle'" : " has 'angle' but no 'axis'") +
                             " (both give the rotation vector, axis times angle [rad])");
      return;
    }
    if (!quatKey && !axisKey) {
      reader_.error(map, what + " needs 'quaternion' [w, x, y, z] or 'axis' [x, y, z] and 'angle' [rad]");
      return;
    }
    if (haveQuat) out = q;
    if (haveAxis && haveAngle) out = engine::expQuat(axis.normalized() * angle);
  }

  bool readQuaternion(const YAML::Node& node, const std::string& what, Quat& out) {
    if (!node.IsSequence() || node.size() != 4) {
      reader_.error(node, what + " must be a list of 4 numbers [w, x, y, z], got " +
                              (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                                 : engine::describeNode(node)));
      return false;
    }
    double c[4] = {0, 0, 0, 0};
    bool ok = true;
    for (std::size_t i = 0; i < 4; ++i) ok = reader_.readReal(node[i], what + "[" + std::to_string(i) + "]", c[i]) && ok;
    if (!ok) return false;
    const Quat q(c[0], c[1], c[2], c[3]);
    if (std::abs(q.norm() - 1) > kUnitTolerance) {
      reader_.error(node, what + " must be a unit quaternion, its norm is " + number(q.norm()));
      return false;
    }
    out = q.normalized();
    return true;
  }

  engine::YamlReader reader_;
  std::array<int, kInstrumentCount> previous_ = {-1, -1, -1};  ///< index of each track's last keyframe
  std::array<double, kInstrumentCount> times_ = {0, 0, 0};
};

TrajectoryLoad finish(std::vector<Keyframe> keys, std::vector<engine::ConfigError> errors) {
  TrajectoryLoad load;
  load.errors = std::move(errors);
  if (load.errors.empty()) load.trajectory.emplace(std::move(keys));
  return load;
}

}  // namespace

Trajectory::Trajectory(std::vector<Keyframe> keyframes) {
  for (const Keyframe& k : keyframes) tracks_[static_cast<int>(k.instrument)].keys.push_back(k);
  for (Track& t : tracks_) prepare(t);
}

void Trajectory::prepare(Track& t) {
  const std::size_t n = t.keys.size();
  // Neighbouring keys on the same hemisphere, so that each interval turns the short way.
  for (std::size_t i = 1; i < n; ++i)
    if (t.keys[i - 1].target.orientation.dot(t.keys[i].target.orientation) < 0)
      t.keys[i].target.orientation.coeffs() = -t.keys[i].target.orientation.coeffs();
  t.velocity.assign(n, Vec3::Zero());
  t.angularVelocity.assign(n, Vec3::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Keyframe &a = t.keys[i - 1], &b = t.keys[i], &c = t.keys[i + 1];
    const double dtBefore = b.time - a.time, dtAfter = c.time - b.time;
    const Vec3 before = (b.target.position - a.target.position) / dtBefore;
    const Vec3 after = (c.target.position - b.target.position) / dtAfter;
    for (int d = 0; d < 3; ++d) t.velocity[i][d] = monotoneSlope(before[d], after[d], dtBefore, dtAfter);
    // The relative rotations' axes are the same in the frames at both of their ends, so both
    // slopes are body-frame angular velocities at key i.
    const Vec3 turnBefore = engine::logQuat(a.target.orientation.conjugate() * b.target.orientation);
    const Vec3 turnAfter = engine::logQuat(b.target.orientation.conjugate() * c.target.orientation);
    // A held orientation on either side is a stop, as for the position (1e-9 rad: rounding).
    const bool held = turnBefore.norm() < 1e-9 || turnAfter.norm() < 1e-9;
    t.angularVelocity[i] = held ? Vec3::Zero() : threePointSlope<Vec3>(turnBefore / dtBefore, turnAfter / dtAfter, dtBefore, dtAfter);
  }
}

InstrumentTarget Trajectory::sample(Instrument instrument, double time) const {
  const Track& t = tracks_[static_cast<int>(instrument)];
  if (time <= t.keys.front().time) return t.keys.front().target;
  if (time >= t.keys.back().time) return t.keys.back().target;
  // The interval [k, k + 1] with key k at or before `time`.
  const auto after = std::upper_bound(t.keys.begin(), t.keys.end(), time,
                                      [](double v, const Keyframe& k) { return v < k.time; });
  const std::size_t k = static_cast<std::size_t>(after - t.keys.begin()) - 1;
  const Keyframe &a = t.keys[k], &b = t.keys[k + 1];
  const double dt = b.time - a.time;
  const double s = (time - a.time) / dt, s2 = s * s, s3 = s2 * s;

  InstrumentTarget out;
  // Cubic Hermite basis.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  out.position = h00 * a.target.position + (h10 * dt) * t.velocity[k] + h01 * b.target.position +
                 (h11 * dt) * t.velocity[k + 1];

  // Kim-Kim-Shin: q(s) = q0 exp(w1 B1(s)) exp(w2 B2(s)) exp(w3 B3(s)) with the cumulative
  // Bernstein basis and the Bezier control rotations q1 = q0 exp(dt w_a / 3),
  // q2 = q3 exp(-dt w_b / 3); its angular velocity is w_a at s = 0 and w_b at s = 1.
  const Quat& q0 = a.target.orientation;
  const Quat& q3 = b.target.orientation;
  const Vec3 w1 = t.angularVelocity[k] * (dt / 3);
  const Vec3 w3 = t.angularVelocity[k + 1] * (dt / 3);
  const Quat q1 = q0 * engine::expQuat(w1);
  const Quat q2 = q3 * engine::expQuat(-w3);
  const Vec3 w2 = engine::logQuat(q1.conjugate() * q2);
  const double u = 1 - s;
  const double b1 = 1 - u * u * u, b2 = 3 * s2 - 2 * s3, b3 = s3;
  out.orientation = (q0 * engine::expQuat(w1 * b1) * engine::expQuat(w2 * b2) * engine::expQuat(w3 * b3)).normalized();

  out.jaw = a.target.jaw + (b.target.jaw - a.target.jaw) * (3 * s2 - 2 * s3);
  return out;
}

void Trajectory::sample(double time, InstrumentTargets& targets) const {
  for (int i = 0; i < kInstrumentCount; ++i)
    if (has(static_cast<Instrument>(i))) targets[static_cast<std::size_t>(i)] = sample(static_cast<Instrument>(i), time);
}

double Trajectory::endTime() const {
  double end = 0;
  for (const Track& t : tracks_)
    if (!t.keys.empty()) end = std::max(end, t.keys.back().time);
  return end;
}

TrajectoryLoad loadTrajectory(const std::string& path) {
  std::vector<engine::ConfigError> errors;
  YAML::Node root;
  if (!engine::loadYamlFile(path, "trajectory file", root, errors)) return finish({}, std::move(errors));
  TrajectoryParser parser(path, errors);
  std::vector<Keyframe> keys = parser.parse(root);
  return finish(std::move(keys), std::move(errors));
}

TrajectoryLoad parseTrajectory(const std::string& text, const std::string& file) {
  std::vector<engine::ConfigError> errors;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    errors.push_back(engine::errorAtMark(file, e.mark, "YAML syntax error: " + e.msg));
    return finish({}, std::move(errors));
  }
  TrajectoryParser parser(file, errors);
  std::vector<Keyframe> keys = parser.parse(root);
  return finish(std::move(keys), std::move(errors));
}

}  // namespace exercises
