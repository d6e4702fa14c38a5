#pragma once
// Donor search in one block. Values live at cell centres, so a donor is a cell of the dual
// grid whose 8 corners are neighbouring cell centres (wrapping around in i for an O-grid);
// the weights are the trilinear shape functions at the local coordinates found by Newton.
// Points in the half-cell layer between a wall and the first cell centres are not inside any
// dual cell: they get the nearest wall-layer dual cell with the wall-normal coordinate clamped
// (flagged `clamped`; only ever used for cells that become holes or for fringe cells there).
#include <array>
#include <optional>
#include <vector>

#include "flexfly/overset/block.hpp"
#include "flexfly/overset/box_tree.hpp"
#include "flexfly/overset/trilinear.hpp"

namespace flexfly::overset {

struct Donor {
  int block = -1;                    // donor block index (set by the assembly)
  std::array<int, 3> base{0, 0, 0};  // dual cell: the cell centres base + (bi, bj, bk)
  std::array<std::size_t, 8> cells{};  // linear cell indices of the 8 stencil cells
  std::array<double, 8> weights{};     // trilinear weights, sum 1
  Vec3 xi = Vec3::Zero();              // local coordinates in the dual cell
  double volume = 0;                   // dual-cell volume: the donor grid's local cell size
  bool clamped = false;                // wall-layer fallback (see above)
};

class DonorSearch {
public:
  DonorSearch() = default;
  // `centres` as from cell_centres(b).
  DonorSearch(const Block& b, const std::vector<Vec3>& centres);

  // The dual cell containing p, if any (tree + Newton).
  std::optional<Donor> find(const Vec3& p) const;
  // The same by testing every dual cell (for verification).
  std::optional<Donor> find_brute_force(const Vec3& p) const;
  // The corners of dual cell (i, j, k).
  Hex dual_hex(int i, int j, int k) const;

private:
  std::optional<Donor> try_cell(int dual, const Vec3& p) const;
  std::optional<Donor> wall_fallback(const Vec3& p) const;
  Donor make_donor(int i, int j, int k, const Vec3& xi, const Hex& h) const;
  const Block* b_ = nullptr;
  const std::vector<Vec3>* c_ = nullptr;
  int di_ = 0, dj_ = 0, dk_ = 0;
  BoxTree tree_;
  // Wall layers: primary cells touching a wall face, with the face (0..5).
  std::vector<std::array<int, 4>> wall_cells_;  // i, j, k, face
  BoxTree wall_tree_;
};

}  // namespace flexfly::overset
