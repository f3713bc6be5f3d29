#include "app/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "app/render/shape_color.h"
#include "app/render/shape_mesh.h"

namespace app {
namespace {

Mat4f lookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& upHint) {
  const Vec3f f = (target - eye).normalized();
  Vec3f r = f.cross(upHint);
  if (r.norm() < 1e-6f) r = f.cross(Vec3f::UnitX());
  r.normalize();
  const Vec3f u = r.cross(f);
  Mat4f m = Mat4f::Identity();
  m.row(0).head<3>() = r;
  m.row(1).head<3>() = u;
  m.row(2).head<3>() = -f;
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4f ortho(float halfWidth, float nearZ, float farZ) {
  Mat4f m = Mat4f::Identity();
  m(0, 0) = 1 / halfWidth;
  m(1, 1) = 1 / halfWidth;
  m(2, 2) = -2 / (farZ - nearZ);
  m(2, 3) = -(farZ + nearZ) / (farZ - nearZ);
  return m;
}

void setMat4(const ShaderProgram& p, const char* name, const Mat4f& m) {
  glUniformMatrix4fv(p.location(name), 1, GL_FALSE, m.data());
}
void setVec3(const ShaderProgram& p, const char* name, const Vec3f& v) { glUniform3f(p.location(name), v.x(), v.y(), v.z()); }
void setRgb(const ShaderProgram& p, const char* name, const Rgb& c) { glUniform3f(p.location(name), c[0], c[1], c[2]); }

Vec3f toF(const engine::Vec3& v) { return v.cast<float>(); }

// Instruments and needles move every step; obstacles stay where they are.
bool moving(const WorldSnapshot& s, std::size_t i) {
  const ShapeCueState* cue = i < s.shapeCues.size() ? &s.shapeCues[i] : nullptr;
  return cue && (cue->role != ShapeRole::Obstacle || cue->loadFraction);
}

bool sameShape(const engine::Shape& a, const engine::Shape& b) {
  return a.type == b.type && a.pose.position == b.pose.position && a.pose.rotation == b.pose.rotation &&
         a.radius == b.radius && a.halfLength == b.halfLength && a.ringRadius == b.ringRadius && a.mesh == b.mesh;
}

// Appends shape i's surface to `into` and records its index range.
void appendShape(const engine::Shape& shape, int i, double planeExtent, const engine::Vec3& centre, MeshData& into,
                 std::vector<std::pair<int, std::pair<std::size_t, std::size_t>>>& ranges) {
  const MeshData m = shapeMesh(shape, planeExtent, centre);
  const auto base = static_cast<std::uint32_t>(into.vertices.size());
  const std::size_t first = into.indices.size();
  into.vertices.insert(into.vertices.end(), m.vertices.begin(), m.vertices.end());
  for (std::uint32_t k : m.indices) into.indices.push_back(base + k);
  ranges.push_back({i, {first, m.indices.size()}});
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const std::string& shaderDir, std::string& error) {
  if (shaderDir.empty()) {
    error = "cannot find the shaders folder (set SUTURESIM_SHADERS to the project's shaders/)";
    return nullptr;
  }
  std::unique_ptr<Renderer> r(new Renderer);
  if (!r->background_.build(shaderDir, "background.vert", "background.frag", error) ||
      !r->mesh_.build(shaderDir, "mesh.vert", "lit.frag", error) ||
      !r->tube_.build(shaderDir, "tube.vert", "lit.frag", error) ||
      !r->floor_.build(shaderDir, "mesh.vert", "floor.frag", error) ||
      !r->meshDepth_.build(shaderDir, "mesh.vert", "depth.frag", error) ||
      !r->tubeDepth_.build(shaderDir, "tube.vert", "depth.frag", error))
    return nullptr;
  glGenVertexArrays(1, &r->emptyVao_);

  glGenTextures(1, &r->shadowTex_);
  glBindTexture(GL_TEXTURE_2D, r->shadowTex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, r->shadowSize_, r->shadowSize_, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &r->shadowFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, r->shadowFbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, r->shadowTex_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the shadow-map framebuffer is incomplete";
    return nullptr;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  // The floor's grid: one tile of 5 x 5 minor cells, minor lines in red, the major line in green,
  // mipmapped so that it fades smoothly with distance (one texture fetch a pixel).
  constexpr int kTile = 512, kCell = kTile / 5;
  std::vector<std::uint8_t> grid(2 * kTile * kTile);
  for (int y = 0; y < kTile; ++y)
    for (int x = 0; x < kTile; ++x) {
      auto near = [](int v, int period, int width) { const int m = v % period; return m < width || m >= period - width; };
      grid[2 * (y * kTile + x)] = near(x, kCell, 2) || near(y, kCell, 2) ? 255 : 0;
      grid[2 * (y * kTile + x) + 1] = near(x, kTile, 3) || near(y, kTile, 3) ? 255 : 0;
    }
  glGenTextures(1, &r->gridTex_);
  glBindTexture(GL_TEXTURE_2D, r->gridTex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, kTile, kTile, 0, GL_RG, GL_UNSIGNED_BYTE, grid.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);

  // The target marker: a unit sphere, scaled per draw.
  engine::Shape sphere;
  sphere.radius = 1;
  const MeshData m = shapeMesh(sphere);
  r->upload(r->marker_, m.vertices.data(), m.vertices.size() * sizeof(MeshVertex), m.indices, false);
  return r;
}

Renderer::~Renderer() {
  for (GpuMesh* m : {&tubes_, &shapes_, &movingShapes_, &floorMesh_, &marker_}) release(*m);
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
  if (shadowFbo_) glDeleteFramebuffers(1, &shadowFbo_);
  if (shadowTex_) glDeleteTextures(1, &shadowTex_);
  if (gridTex_) glDeleteTextures(1, &gridTex_);
}

void Renderer::release(GpuMesh& m) {
  if (m.vao) glDeleteVertexArrays(1, &m.vao);
  if (m.vbo) glDeleteBuffers(1, &m.vbo);
  if (m.ebo) glDeleteBuffers(1, &m.ebo);
  m = GpuMesh{};
}

void Renderer::upload(GpuMesh& m, const void* vertices, std::size_t vertexBytes,
                      const std::vector<std::uint32_t>& indices, bool tube) {
  if (!m.vao) {
    glGenVertexArrays(1, &m.vao);
    glGenBuffers(1, &m.vbo);
    glGenBuffers(1, &m.ebo);
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    if (tube) {
      const auto stride = static_cast<GLsizei>(sizeof(TubeVertex));
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(TubeVertex, centre)));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(TubeVertex, normal)));
      glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(TubeVertex, color)));
      glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(TubeVertex, radius)));
      for (GLuint i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
    } else {
      const auto stride = static_cast<GLsizei>(sizeof(MeshVertex));
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
      glEnableVertexAttribArray(0);
      glEnableVertexAttribArray(1);
    }
  }
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertexBytes), vertices, GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STREAM_DRAW);
  m.count = static_cast<GLsizei>(indices.size());
  glBindVertexArray(0);
}

void Renderer::setLightUniforms(const ShaderProgram& p, const Vec3f& eye, const Mat4f& lightViewProj, bool shadows) {
  setVec3(p, "uEye", eye);
  setVec3(p, "uLightDir", lightDir_);
  setVec3(p, "uFillDir", fillDir_);
  setMat4(p, "uLightViewProj", lightViewProj);
  glUniform1i(p.location("uShadowMap"), 0);
  glUniform1f(p.location("uShadowTexel"), 1.0f / static_cast<float>(shadowSize_));
  glUniform1i(p.location("uShadows"), shadows ? 1 : 0);
}

void Renderer::drawShapes(const GpuMesh& mesh, const std::vector<ShapeRange>& ranges, bool shadowPass) {
  if (mesh.count == 0) return;
  glBindVertexArray(mesh.vao);
  if (shadowPass) {
    glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
    return;
  }
  const ShaderProgram& p = mesh_;
  for (const ShapeRange& r : ranges) {
    if (r.count == 0) continue;
    setRgb(p, "uColor", shapeColors_[r.shape]);
    // Instruments and needles are polished steel; obstacles a satin plastic.
    const bool metal = shapeMetal_[r.shape] != 0;
    glUniform1f(p.location("uSpecular"), metal ? 0.7f : 0.35f);
    glUniform1f(p.location("uShininess"), metal ? 64.0f : 48.0f);
    glDrawElements(GL_TRIANGLES, r.count, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(static_cast<std::uintptr_t>(r.first) * sizeof(std::uint32_t)));
  }
}

void Renderer::drawScene(bool shadowPass, const Mat4f& viewProj, const Vec3f& eye, float minRadiusPerDistance,
                         const RenderOptions& options) {
  const Mat4f identity = Mat4f::Identity();
  // Shapes, each in its cue's colour.
  {
    const ShaderProgram& p = shadowPass ? meshDepth_ : mesh_;
    p.use();
    setMat4(p, "uViewProj", viewProj);
    setMat4(p, "uModel", identity);
    if (!shadowPass) glUniform1f(p.location("uAlpha"), 1.0f);
    drawShapes(shapes_, staticRanges_, shadowPass);
    drawShapes(movingShapes_, movingRanges_, shadowPass);
  }
  // Threads.
  if (tubes_.count > 0) {
    const ShaderProgram& p = shadowPass ? tubeDepth_ : tube_;
    p.use();
    setMat4(p, "uViewProj", viewProj);
    setVec3(p, "uEye", eye);
    glUniform1f(p.location("uMinRadiusPerDistance"), minRadiusPerDistance);
    if (!shadowPass) {
      glUniform1f(p.location("uSpecular"), 0.55f);
      glUniform1f(p.location("uShininess"), 40.0f);
      glUniform1f(p.location("uAlpha"), 1.0f);
    }
    glBindVertexArray(tubes_.vao);
    glDrawElements(GL_TRIANGLES, tubes_.count, GL_UNSIGNED_INT, nullptr);
  }
  // Target markers: small glossy spheres, brighter when selected.
  if (!shadowPass) {
    const ShaderProgram& p = mesh_;
    p.use();
    setMat4(p, "uViewProj", viewProj);
    glUniform1f(p.location("uSpecular"), 0.8f);
    glUniform1f(p.location("uShininess"), 64.0f);
    glBindVertexArray(marker_.vao);
    for (int hand = 0; hand < 2; ++hand) {
      const TargetMarker& t = options.targets[hand];
      if (!t.visible) continue;
      const float radius = std::max(2.0e-3f, 7.0f * minRadiusPerDistance * (t.position - eye).norm());
      Mat4f model = Mat4f::Identity();
      model.topLeftCorner<3, 3>() = radius * t.rotation;
      model.topRightCorner<3, 1>() = t.position;
      setMat4(p, "uModel", model);
      Rgb c = hand == 0 ? cues_.leftTargetColor : cues_.rightTargetColor;
      const float k = t.grasping ? 1.0f : 0.55f;
      for (float& x : c) x *= k;
      setRgb(p, "uColor", c);
      glUniform1f(p.location("uAlpha"), t.selected ? 1.0f : 0.8f);
      glDrawElements(GL_TRIANGLES, marker_.count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
}

void Renderer::render(const WorldSnapshot& snapshot, const Bounds& bounds, const OrbitCamera& camera, int width,
                      int height, const RenderOptions& options) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);

  // Geometry of this frame: tubes always, shapes when the set changes (they are static).
  tubeVertices_.clear();
  tubeIndices_.clear();
  for (const ThreadView& t : snapshot.threads) appendTube(t, cues_, options.tube, tubeVertices_, tubeIndices_);
  upload(tubes_, tubeVertices_.data(), tubeVertices_.size() * sizeof(TubeVertex), tubeIndices_, true);

  const Vec3f lo = toF(bounds.lo), hi = toF(bounds.hi);
  const Vec3f centre = 0.5f * (lo + hi);
  const float size = std::max((hi - lo).norm(), 1e-2f);
  // Static shapes (and the floor) when they or the framing change; moving ones every frame.
  std::vector<engine::Shape> statics;
  for (std::size_t i = 0; i < snapshot.shapes.size(); ++i)
    if (!moving(snapshot, i)) statics.push_back(snapshot.shapes[i]);
  const bool staticsChanged =
      statics.size() != staticShapes_.size() ||
      !std::equal(statics.begin(), statics.end(), staticShapes_.begin(), sameShape);
  using Ranges = std::vector<std::pair<int, std::pair<std::size_t, std::size_t>>>;
  auto toRanges = [](const Ranges& in) {
    std::vector<ShapeRange> out;
    for (const auto& [i, r] : in) out.push_back({i, static_cast<GLsizei>(r.first), static_cast<GLsizei>(r.second)});
    return out;
  };
  if (staticsChanged || !haveFloor_ || (floorBounds_.lo - bounds.lo).norm() > 0 ||
      (floorBounds_.hi - bounds.hi).norm() > 0) {
    MeshData all, floor;
    Ranges ranges, floorRanges;
    bool scenePlane = false;
    for (std::size_t i = 0; i < snapshot.shapes.size(); ++i) {
      const engine::Shape& s = snapshot.shapes[i];
      if (moving(snapshot, i)) continue;
      const bool plane = s.type == engine::ShapeType::Plane;
      scenePlane |= plane;
      appendShape(s, static_cast<int>(i), 3.0 * size, centre.cast<double>(), plane ? floor : all,
                  plane ? floorRanges : ranges);
    }
    if (!scenePlane) {
      // No floor in the scene: a drape a little below everything.
      engine::Shape plane;
      plane.type = engine::ShapeType::Plane;
      plane.pose.position = engine::Vec3(centre.x(), centre.y(), lo.z() - 0.04 * size);
      floor = shapeMesh(plane, 3.0 * size, centre.cast<double>());
    }
    upload(shapes_, all.vertices.data(), all.vertices.size() * sizeof(MeshVertex), all.indices, false);
    upload(floorMesh_, floor.vertices.data(), floor.vertices.size() * sizeof(MeshVertex), floor.indices, false);
    staticRanges_ = toRanges(ranges);
    staticShapes_ = std::move(statics);
    floorBounds_ = bounds;
    haveFloor_ = true;
  }
  {
    MeshData all;
    Ranges ranges;
    for (std::size_t i = 0; i < snapshot.shapes.size(); ++i)
      if (moving(snapshot, i)) appendShape(snapshot.shapes[i], static_cast<int>(i), 3.0 * size, centre.cast<double>(), all, ranges);
    if (!all.indices.empty() || movingShapes_.count > 0)
      upload(movingShapes_, all.vertices.data(), all.vertices.size() * sizeof(MeshVertex), all.indices, false);
    movingRanges_ = toRanges(ranges);
  }
  shapeColors_.assign(snapshot.shapes.size(), cues_.shapeColor);
  shapeMetal_.assign(snapshot.shapes.size(), 0);
  for (std::size_t i = 0; i < snapshot.shapes.size() && i < snapshot.shapeCues.size(); ++i) {
    shapeColors_[i] = shapeCueColor(cues_, snapshot.shapeCues[i]);
    shapeMetal_[i] = moving(snapshot, i) ? 1 : 0;
  }

  const Mat4f viewProj = camera.projection(aspect) * camera.view();
  const Vec3f eye = camera.eye();
  const float minRadiusPerDistance = options.minThreadPixels * camera.pixelWorld(height);

  // Shadow pass: an orthographic key light around the framing box.
  const float radius = 0.75f * size;
  const Vec3f lightEye = centre + 3.0f * radius * lightDir_;
  const Mat4f lightViewProj = ortho(radius, 0.5f * radius, 6.0f * radius) * lookAt(lightEye, centre, Vec3f::UnitZ());
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  if (options.shadows) {
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
    glViewport(0, 0, shadowSize_, shadowSize_);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    drawScene(true, lightViewProj, eye, minRadiusPerDistance, options);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  }
  glViewport(0, 0, width, height);

  // Backdrop.
  glDisable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  background_.use();
  setRgb(background_, "uTop", cues_.backgroundTop);
  setRgb(background_, "uBottom", cues_.backgroundBottom);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);

  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadowTex_);
  // Floor.
  floor_.use();
  setMat4(floor_, "uViewProj", viewProj);
  setMat4(floor_, "uModel", Mat4f::Identity());
  setLightUniforms(floor_, eye, lightViewProj, options.shadows);
  setRgb(floor_, "uColor", cues_.floorColor);
  setRgb(floor_, "uTop", cues_.backgroundTop);
  setRgb(floor_, "uBottom", cues_.backgroundBottom);
  glUniform2f(floor_.location("uViewport"), static_cast<float>(width), static_cast<float>(height));
  const Vec3f floorCentre(centre.x(), centre.y(), lo.z());
  setVec3(floor_, "uFloorCentre", floorCentre);
  glUniform1f(floor_.location("uFloorRadius"), 1.6f * size);
  setVec3(floor_, "uAxisU", Vec3f::UnitX());
  setVec3(floor_, "uAxisV", Vec3f::UnitY());
  glUniform1f(floor_.location("uGridSpacing"), size > 0.5f ? 0.05f : 0.01f);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, gridTex_);
  glUniform1i(floor_.location("uGrid"), 1);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(floorMesh_.vao);
  glDrawElements(GL_TRIANGLES, floorMesh_.count, GL_UNSIGNED_INT, nullptr);

  for (const ShaderProgram* p : {&mesh_, &tube_}) {
    p->use();
    setLightUniforms(*p, eye, lightViewProj, options.shadows);
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  drawScene(false, viewProj, eye, minRadiusPerDistance, options);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace app
