#include "app/render/camera.h"

#include <algorithm>
#include <cmath>

namespace app {

Vec3f OrbitCamera::eye() const {
  const Vec3f dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  return target + distance * dir;
}

Vec3f OrbitCamera::forward() const { return (target - eye()).normalized(); }

Vec3f OrbitCamera::right() const {
  const Vec3f r = forward().cross(Vec3f::UnitZ());
  return r.norm() > 1e-6f ? r.normalized() : Vec3f::UnitX();
}

Vec3f OrbitCamera::up() const { return right().cross(forward()); }

Mat4f OrbitCamera::view() const {
  const Vec3f f = forward(), r = right(), u = up(), e = eye();
  Mat4f m = Mat4f::Identity();
  m.row(0).head<3>() = r;
  m.row(1).head<3>() = u;
  m.row(2).head<3>() = -f;
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Mat4f OrbitCamera::projection(float aspect) const {
  const float n = nearPlane(), f = farPlane();
  const float t = 1.0f / std::tan(0.5f * fovY);
  Mat4f m = Mat4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

float OrbitCamera::pixelWorld(int height) const {
  return 2 * std::tan(0.5f * fovY) / static_cast<float>(std::max(1, height));
}

void OrbitCamera::orbit(float dYaw, float dPitch) {
  yaw += dYaw;
  pitch = std::clamp(pitch + dPitch, -1.5f, 1.5f);
}

void OrbitCamera::pan(float dx, float dy) { target += distance * (dx * right() + dy * up()); }

void OrbitCamera::zoom(float factor) { distance = std::clamp(distance * factor, 1e-3f, 1e3f); }

OrbitCamera frameBounds(const Bounds& box, float aspect, float yaw, float pitch) {
  OrbitCamera c;
  c.yaw = yaw;
  c.pitch = pitch;
  c.target = (0.5 * (box.lo + box.hi)).cast<float>();
  c.distance = 1;
  const Vec3f r = c.right(), u = c.up(), f = c.forward();
  const float ty = std::tan(0.5f * c.fovY), tx = ty * aspect;
  constexpr float kMargin = 1.12f;
  // Each corner at (x, y, z) in the camera basis around the target fits when
  // |x| <= (d + z) tan(fovX / 2) and |y| <= (d + z) tan(fovY / 2).
  float d = 1e-3f;
  for (int k = 0; k < 8; ++k) {
    const Vec3f corner = engine::Vec3((k & 1 ? box.hi : box.lo).x(), (k & 2 ? box.hi : box.lo).y(),
                                      (k & 4 ? box.hi : box.lo).z())
                             .cast<float>();
    const Vec3f q = corner - c.target;
    const float x = kMargin * std::abs(q.dot(r)), y = kMargin * std::abs(q.dot(u)), z = q.dot(f);
    d = std::max({d, x / tx - z, y / ty - z});
  }
  c.distance = d;
  return c;
}

Vec2f projectToPixel(const OrbitCamera& camera, int width, int height, const Vec3f& p) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Vector4f clip = camera.projection(aspect) * camera.view() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Vec2f(0.5f * (x + 1) * static_cast<float>(width), 0.5f * (1 - y) * static_cast<float>(height));
}

}  // namespace app
