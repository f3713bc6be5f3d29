#pragma once
// Draws a WorldSnapshot into the bound framebuffer of the current GL 3.3 context: the GLFW
// window's default framebuffer and the EGL offscreen Framebuffer use this same code.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/render/camera.h"
#include "app/render/color_cues.h"
#include "app/render/gl.h"
#include "app/render/shader.h"
#include "app/render/snapshot.h"
#include "app/render/tube.h"

namespace app {

// An instrument target: a small sphere with its jaw axis, drawn in the hand's colour.
struct TargetMarker {
  bool visible = false;
  Vec3f position = Vec3f::Zero();
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  bool selected = false;
  bool grasping = false;
};

struct RenderOptions {
  TubeSettings tube;
  bool shadows = true;
  float minThreadPixels = 1.6f;  ///< the thread's on-screen radius is at least this [px]
  std::array<TargetMarker, 2> targets;  ///< left, right
};

class Renderer {
 public:
  // Needs a current GL 3.3 core context; null with `error` set on failure.
  static std::unique_ptr<Renderer> create(const std::string& shaderDir, std::string& error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void setColorCues(const ColorCues& cues) { cues_ = cues; }
  const ColorCues& colorCues() const { return cues_; }

  // Draws into the bound framebuffer, viewport (0, 0, width, height). `bounds` places the floor
  // and the shadow map (the framing box, fixed for a session, so shadows do not swim).
  void render(const WorldSnapshot& snapshot, const Bounds& bounds, const OrbitCamera& camera, int width,
              int height, const RenderOptions& options);

 private:
  Renderer() = default;
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei count = 0;
  };
  void upload(GpuMesh& mesh, const void* vertices, std::size_t vertexBytes, const std::vector<std::uint32_t>& indices,
              bool tube);
  void release(GpuMesh& mesh);
  // A shape's triangles in a shape mesh, for its own colour.
  struct ShapeRange {
    int shape = 0;  // index in the snapshot
    GLsizei first = 0, count = 0;
  };
  void drawShapes(const GpuMesh& mesh, const std::vector<ShapeRange>& ranges, bool shadowPass);
  void drawScene(bool shadowPass, const Mat4f& viewProj, const Vec3f& eye, float minRadiusPerDistance,
                 const RenderOptions& options);
  void setLightUniforms(const ShaderProgram& p, const Vec3f& eye, const Mat4f& lightViewProj, bool shadows);

  ColorCues cues_;
  ShaderProgram background_, mesh_, tube_, floor_, meshDepth_, tubeDepth_;
  GLuint emptyVao_ = 0;
  GpuMesh tubes_, shapes_, movingShapes_, floorMesh_, marker_;
  // Static shapes are uploaded when they change; instruments and needles every frame.
  std::vector<engine::Shape> staticShapes_;
  std::vector<ShapeRange> staticRanges_, movingRanges_;
  std::vector<Rgb> shapeColors_;  // this frame's, per snapshot shape
  std::vector<char> shapeMetal_;  // per snapshot shape: an instrument or needle
  GLuint shadowFbo_ = 0, shadowTex_ = 0, gridTex_ = 0;
  int shadowSize_ = 2048;
  std::vector<TubeVertex> tubeVertices_;
  std::vector<std::uint32_t> tubeIndices_;
  Vec3f lightDir_ = Vec3f(-0.35f, -0.55f, 1.0f).normalized();
  Vec3f fillDir_ = Vec3f(0.7f, 0.3f, 0.35f).normalized();
  Bounds floorBounds_;
  bool haveFloor_ = false;
};

}  // namespace app
