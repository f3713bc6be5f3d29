#include "engine/collision/triangle_mesh.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace engine {
namespace {

constexpr int kLeafSize = 4;

Aabb triangleBox(const std::vector<Vec3>& v, const std::array<int, 3>& t) {
  Aabb b;
  for (int i : t) b.grow(v[i]);
  return b;
}

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  order_.resize(triangles_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
}

int TriangleMesh::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, centres;
  for (int i = first; i < first + count; ++i) {
    const Aabb b = triangleBox(vertices_, triangles_[order_[i]]);
    box.grow(b);
    centres.grow(b.center());
  }
  nodes_[index].box = box;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split along the widest extent of the triangle centres; ties broken by index, so the
  // tree is the same on every run.
  int axis = 0;
  (centres.hi - centres.lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int b) {
                     const Real ca = triangleBox(vertices_, triangles_[a]).center()(axis);
                     const Real cb = triangleBox(vertices_, triangles_[b]).center()(axis);
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void TriangleMesh::query(const Aabb& box, std::vector<int>& out) const {
  out.clear();
  if (nodes_.empty()) return;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!n.box.overlaps(box)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (triangleBox(vertices_, triangles_[order_[i]]).overlaps(box)) out.push_back(order_[i]);
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  std::sort(out.begin(), out.end());
}

std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path, Real scale, std::string& error) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) {
    error = path + ": cannot load mesh: " + importer.GetErrorString();
    return nullptr;
  }
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                           base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (triangles.empty()) {
    error = path + ": mesh has no triangles";
    return nullptr;
  }
  for (const Vec3& v : vertices) {
    if (!v.allFinite()) {
      error = path + ": mesh has a non-finite vertex";
      return nullptr;
    }
  }
  return std::make_shared<TriangleMesh>(std::move(vertices), std::move(triangles));
}

}  // namespace engine
