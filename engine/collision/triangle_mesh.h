#pragma once
// A static triangle mesh with an AABB tree over its triangles (top-down median split), loaded
// with assimp from OBJ, STL or glTF.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/collision/aabb.h"
#include "engine/math/types.h"

namespace engine {

class TriangleMesh {
 public:
  TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  // Indices of the triangles whose boxes overlap `box` (in the mesh's own coordinates), sorted.
  void query(const Aabb& box, std::vector<int>& out) const;
  Aabb bounds() const { return nodes_.empty() ? Aabb{} : nodes_[0].box; }

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf range in order_
  };
  int build(int first, int count);

  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// Loads a mesh file; scale converts its units to metres (e.g. 1e-3 for millimetres). On failure
// returns null and sets `error` to a sentence naming the file and the problem.
std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path, Real scale, std::string& error);

}  // namespace engine
