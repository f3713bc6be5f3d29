#pragma once
// AABB tree over the segments of a thread (Jourdes 2022, section 3.4.3). Consecutive segments
// are neighbours in space, so the tree halves the index range: its topology never changes and
// only the boxes are refitted every step.

#include <utility>
#include <vector>

#include "engine/collision/aabb.h"

namespace engine {

class SegmentBvh {
 public:
  // Rebuilds the topology for `segments` leaves (cheap; only needed when the count changes).
  void build(int segments);
  int leafCount() const { return leaves_; }
  // Sets the leaf boxes, then refits the inner nodes bottom-up.
  void refit(const std::vector<Aabb>& leafBoxes);

  // Pairs (i, j), j - i >= minGap, of segments whose boxes overlap, in a fixed order.
  void selfPairs(int minGap, std::vector<std::pair<int, int>>& out) const;
  // Pairs (i, j) of segment i of this tree and j of the other whose boxes overlap.
  void crossPairs(const SegmentBvh& other, std::vector<std::pair<int, int>>& out) const;
  // Segments whose boxes overlap `box`.
  void query(const Aabb& box, std::vector<int>& out) const;

 private:
  struct Node {
    Aabb box;
    int first = 0, last = 0;    // segment range [first, last]
    int left = -1, right = -1;  // children, -1 for a leaf
  };
  int buildRange(int first, int last);
  void selfRecurse(int node, int minGap, std::vector<std::pair<int, int>>& out) const;
  // minGap > 0: pairs within this tree, at least minGap segments apart.
  void crossRecurse(const SegmentBvh& bTree, int a, int b, int minGap, std::vector<std::pair<int, int>>& out) const;

  std::vector<Node> nodes_;
  std::vector<int> leafNode_;  // node index of each segment's leaf
  int leaves_ = 0;
};

}  // namespace engine
