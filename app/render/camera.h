#pragma once
// An orbit camera around a target point, z up, and its projection to pixels.

#include <Eigen/Core>

#include "app/render/snapshot.h"

namespace app {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Mat4f = Eigen::Matrix4f;

struct OrbitCamera {
  Vec3f target = Vec3f::Zero();  ///< [m]
  float distance = 0.3f;         ///< eye to target [m]
  float yaw = -1.25f;            ///< azimuth of the eye about +z from +x [rad]
  float pitch = 0.32f;           ///< elevation of the eye [rad]
  float fovY = 0.62f;            ///< vertical field of view [rad]

  Vec3f eye() const;
  Vec3f forward() const;  ///< unit, eye towards target
  Vec3f right() const;    ///< unit, screen right
  Vec3f up() const;       ///< unit, screen up
  Mat4f view() const;
  Mat4f projection(float aspect) const;
  float nearPlane() const { return distance * 0.02f; }
  float farPlane() const { return distance * 30.0f; }
  // World size of one pixel at unit distance from the eye, for a viewport `height` pixels high.
  float pixelWorld(int height) const;

  // Mouse-style controls: angles [rad], pan in units of the distance, zoom as a factor.
  void orbit(float dYaw, float dPitch);
  void pan(float dx, float dy);
  void zoom(float factor);
};

// The camera at (yaw, pitch) that sees the whole box, with a margin, in a viewport of `aspect`.
OrbitCamera frameBounds(const Bounds& box, float aspect, float yaw = -1.25f, float pitch = 0.32f);

// Pixel coordinates (x right, y down from the top-left corner) of a world point.
Vec2f projectToPixel(const OrbitCamera& camera, int width, int height, const Vec3f& p);

}  // namespace app
