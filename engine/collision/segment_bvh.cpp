#include "engine/collision/segment_bvh.h"

namespace engine {

void SegmentBvh::build(int segments) {
  nodes_.clear();
  leafNode_.assign(segments, -1);
  leaves_ = segments;
  if (segments > 0) buildRange(0, segments - 1);
}

int SegmentBvh::buildRange(int first, int last) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{Aabb{}, first, last, -1, -1});
  if (first == last) {
    leafNode_[first] = index;
    return index;
  }
  const int mid = (first + last) / 2;
  const int left = buildRange(first, mid);
  const int right = buildRange(mid + 1, last);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void SegmentBvh::refit(const std::vector<Aabb>& leafBoxes) {
  // Children always come after their parent, so a reverse sweep is bottom-up.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    Node& n = nodes_[i];
    if (n.left < 0) {
      n.box = leafBoxes[n.first];
    } else {
      n.box = nodes_[n.left].box;
      n.box.grow(nodes_[n.right].box);
    }
  }
}

void SegmentBvh::selfPairs(int minGap, std::vector<std::pair<int, int>>& out) const {
  out.clear();
  if (!nodes_.empty()) selfRecurse(0, minGap, out);
}

void SegmentBvh::selfRecurse(int node, int minGap, std::vector<std::pair<int, int>>& out) const {
  const Node& n = nodes_[node];
  if (n.left < 0) return;
  selfRecurse(n.left, minGap, out);
  selfRecurse(n.right, minGap, out);
  crossRecurse(*this, n.left, n.right, minGap, out);
}

void SegmentBvh::crossPairs(const SegmentBvh& other, std::vector<std::pair<int, int>>& out) const {
  out.clear();
  if (!nodes_.empty() && !other.nodes_.empty()) crossRecurse(other, 0, 0, 0, out);
}

void SegmentBvh::crossRecurse(const SegmentBvh& bTree, int a, int b, int minGap,
                              std::vector<std::pair<int, int>>& out) const {
  const Node& na = nodes_[a];
  const Node& nb = bTree.nodes_[b];
  // Within one thread, a's range lies before b's: nothing far enough apart below here.
  if (minGap > 0 && nb.last - na.first < minGap) return;
  if (!na.box.overlaps(nb.box)) return;
  if (na.left < 0 && nb.left < 0) {
    if (minGap == 0 || nb.first - na.first >= minGap) out.emplace_back(na.first, nb.first);
    return;
  }
  const bool splitA = nb.left < 0 || (na.left >= 0 && na.last - na.first >= nb.last - nb.first);
  if (splitA) {
    crossRecurse(bTree, na.left, b, minGap, out);
    crossRecurse(bTree, na.right, b, minGap, out);
  } else {
    crossRecurse(bTree, a, nb.left, minGap, out);
    crossRecurse(bTree, a, nb.right, minGap, out);
  }
}

void SegmentBvh::query(const Aabb& box, std::vector<int>& out) const {
  out.clear();
  if (nodes_.empty()) return;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!n.box.overlaps(box)) continue;
    if (n.left < 0) {
      out.push_back(n.first);
    } else {
      stack.push_back(n.right);
      stack.push_back(n.left);
    }
  }
}

}  // namespace engine
