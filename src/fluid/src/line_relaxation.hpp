#pragma once
// Line-implicit symmetric Gauss-Seidel (docs/fluid.md, "Line-implicit relaxation"): the
// first-order operator of LU-SGS, A1 = D + L + U, split into the block-tridiagonal part of the
// lines normal to the wall, D_l = D + (the couplings along the lines), and the couplings across
// them. One application is
//   (D_l + L_t) dq* = -R,   (D_l + U_t) dq = D_l dq*,
// the lines swept in hyperplanes of their two transverse indices, forward and back. On grids
// stretched towards a wall the couplings along the wall normal dominate (aspect ratios of 10^2
// to 10^3), and a point sweep converges only at the rate of the transverse ones; the line solve
// removes that stiffness (Mavriplis 1998, AIAA J. 36:1415, for line-implicit smoothing on
// stretched grids).
#include <vector>

#include "residual.hpp"

namespace flexfly::fluid {

// The Thomas factors of the lines of one block along direction `dir`: for cell t of a line,
// M_t^{-1} (M_t = D_t - L_t C_{t-1}), C_t = M_t^{-1} U_t and L_t, 4x4 row-major, unknowns
// (p, u, v, w). Lines are numbered a1 + n(e1) a2 over the transverse indices along
// e1 = dir + 1, e2 = dir + 2 (mod 3).
struct LineFactors {
  int dir = -1;  // -1: no lines (the block uses the point sweep)
  std::vector<double> minv, c, l;
};

// The wall-normal direction of a block: the direction of its first wall face, or -1.
int wall_normal_direction(const Block& b);

// Factors the line operators at the block's current state and spectral radii (rad), as
// lusgs_solve would use them. Throws SolverError when a line block is singular.
void build_line_factors(const Block& b, const FluidSettings& s, const TimeContext& tc, int dir, LineFactors& f);

// dq = -M^{-1} R with the line SGS operator M = (D_l + L_t) D_l^{-1} (D_l + U_t) factored at
// the same state and radii: the contract of lusgs_solve (reads res and q, writes dq).
void line_sgs_solve(Block& b, const FluidSettings& s, const LineFactors& f);

// The relaxation of the preconditioner: the line sweep where the block has line factors, the
// point LU-SGS sweep otherwise.
void relaxation_solve(Block& b, const FluidSettings& s, const TimeContext& tc, const LineFactors* f);

}  // namespace flexfly::fluid
