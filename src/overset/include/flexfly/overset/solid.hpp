#pragma once
// Inside-the-body test for the cells of other blocks. The wall face of an O-grid (periodic in
// i, wall on jmin or jmax) is a tube; it is closed at its two ends by triangle fans about the
// centroid of each end ring, and a point is inside when rays from it cross the closed surface an
// odd number of times (three rays in fixed, generic directions, majority vote, so that a ray
// grazing an edge cannot decide alone). Wall faces of other shapes are not closed surfaces:
// they are reported as unsupported and give no solid cells.
#include <array>
#include <vector>

#include "flexfly/overset/block.hpp"
#include "flexfly/overset/box_tree.hpp"

namespace flexfly::overset {

class SolidTest {
public:
  SolidTest() = default;
  explicit SolidTest(const Block& b);
  bool empty() const { return tri_.empty(); }
  bool supported() const { return supported_; }
  bool inside(const Vec3& p) const;
  std::size_t triangles() const { return tri_.size(); }

private:
  std::vector<std::array<Vec3, 3>> tri_;
  Box box_;
  bool supported_ = true;
};

}  // namespace flexfly::overset
