#pragma once
// Bounding-box tree (a bounding-volume hierarchy with median splits on the longest axis) over
// axis-aligned boxes: the candidates for a point are the boxes that contain it.
#include <cstdint>
#include <functional>
#include <vector>

#include "flexfly/core/rotation.hpp"

namespace flexfly::overset {

struct Box {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  void add(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void add(const Box& b) { lo = lo.cwiseMin(b.lo); hi = hi.cwiseMax(b.hi); }
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  bool empty() const { return (lo.array() > hi.array()).any(); }
};

class BoxTree {
public:
  BoxTree() = default;
  explicit BoxTree(std::vector<Box> boxes, int leaf_size = 4);

  // Calls visit(index) for each box that contains p, until visit returns true (found).
  // Returns whether a visit returned true.
  bool query(const Vec3& p, const std::function<bool(int)>& visit) const;
  std::size_t size() const { return boxes_.size(); }

private:
  struct Node {
    Box box;
    int left = -1, right = -1;  // children, -1 for a leaf
    int begin = 0, end = 0;     // leaf range in order_
  };
  int build(int begin, int end, int leaf_size);
  std::vector<Box> boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace flexfly::overset
