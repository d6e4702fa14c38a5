#pragma once
// Geometry of the cells: face area vectors, volumes, swept volumes (GCL), ghost nodes.
#include <vector>

#include "flexfly/fluid/block.hpp"
#include "time_scheme.hpp"

namespace flexfly::fluid {

// Area vector of a quadrilateral face p00, p10, p11, p01 (counter-clockwise seen from where
// it points): half the cross product of the diagonals. The six faces of any hexahedron built
// this way sum to zero exactly, for planar and warped faces alike.
inline Vec3 face_vector(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01) {
  return 0.5 * (p11 - p00).cross(p01 - p10);
}

// Volume of the hexahedron p[a][b][c] (a, b, c local i, j, k; right-handed) by the divergence
// theorem with face-local terms (1/3) xbar_f . S_f. Face-local terms make the volume additive:
// the swept hexahedra of a cell's faces add up to the change of its volume exactly (GCL).
double hex_volume(const Vec3 (&p)[2][2][2]);

// Index ranges of the three directions in the ghost pass of direction d (cells: [lo, hi),
// nodes: [lo, hi]): the directions before d extend over the ghosts the earlier passes filled.
inline void pass_ranges(const int (&n)[3], int d, int (&lo)[3], int (&hi)[3]) {
  for (int e = 0; e < 3; ++e) {
    lo[e] = e < d ? -Block::ng : 0;
    hi[e] = e < d ? n[e] + Block::ng : n[e];
  }
}

// Fill the ghost nodes of direction d of every block (periodic copies, interface copies from
// the neighbour, or point reflection through the boundary node). Call for d = 0, 1, 2 in turn.
void fill_ghost_nodes(std::vector<Block>& blocks, int d);
void fill_all_ghost_nodes(std::vector<Block>& blocks);

// Cell volumes and centres, face area vectors of the extended box from the current nodes.
void compute_geometry(Block& b);

// Grid volume fluxes wf of every face from the swept volumes of the node levels:
// order 1: dV(n+1/2)/dt; order 2: (a0 dV(n+1/2) - a2 dV(n-1/2)) / dt with the BDF2 coefficients
// of the step (constant step: (3 dV(n+1/2) - dV(n-1/2)) / (2 dt)); static: zero.
void compute_grid_fluxes(Block& b, int order, double dt, const Bdf& bdf);

// First interior cell with volume <= 0 as (i, j, k), or false when there is none.
bool find_bad_volume(const Block& b, int& i, int& j, int& k, double& volume);

// Face centre (mean of its four nodes) of face d at the lower side of cell (i, j, k), at the
// node level xs.
Vec3 face_centre(const Block& b, const std::vector<Vec3>& xs, int d, int i, int j, int k);

}  // namespace flexfly::fluid
