#pragma once
// Agglomeration coarse-grid correction of the LU-SGS preconditioner (docs/fluid.md,
// "Coarse-grid correction"). One LU-SGS sweep damps the error locally; the smooth part of the
// pressure error, elliptic in the dual-time system, decays at a rate that worsens with the
// number of cells (the fine revolving-wing grid drops its residual by only ~0.05 in 30 GMRES
// iterations, the coarse one by ~0.008). The correction solves the first-order operator of
// LU-SGS, A1 = D + L + U, on 2x2x2 agglomerates of each block (Galerkin: the coarse 4x4 blocks
// are sums of the fine ones, piecewise-constant prolongation, summing restriction), as a
// V-cycle of block symmetric Gauss-Seidel sweeps, then LU-SGS smooths what it leaves
// (multiplicative two-level preconditioner; Mavriplis 1998, AIAA J. 36:1415, for agglomeration
// multigrid of the same first-order operators).
#include <array>
#include <vector>

#include "line_relaxation.hpp"
#include "residual.hpp"

namespace flexfly::fluid {

// One agglomerated level: cell (I, J, K) holds the cells (2I..2I+1, 2J..2J+1, 2K..2K+1) of the
// level below (one cell where that level has an odd count). 4x4 blocks row-major, unknowns
// (p, u, v, w); off[2 d + s] couples a cell to its neighbour in direction d, lower (s = 0) or
// upper (s = 1), zero where there is none.
struct CoarseLevel {
  int ni = 0, nj = 0, nk = 0;
  std::vector<double> diag, diag_inv;  // the diagonal block is kept for the coarser level's sums
  std::array<std::vector<double>, 6> off;
  std::vector<double> r, e;  // 4 per cell: right-hand side, correction
  std::size_t cells() const { return std::size_t(ni) * std::size_t(nj) * std::size_t(nk); }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(ni) * (std::size_t(j) + std::size_t(nj) * std::size_t(k));
  }
};

struct CoarseHierarchy {
  std::vector<CoarseLevel> levels;  // levels[0] agglomerates the block's own cells
  Fields z;  // the prolonged correction on the block's cells
};

// Builds up to `nlevels` levels (fewer when a level reaches a few cells) from the operator of
// LU-SGS at the block's current state and spectral radii (rad).
void build_coarse_hierarchy(const Block& b, const FluidSettings& s, const TimeContext& tc, int nlevels,
                            CoarseHierarchy& h);

// dq = M2^-1 (-R) with the hierarchy built at the same state and radii: the same contract as
// lusgs_solve (reads res, writes dq); res is overwritten. The smoothing sweep is the line sweep
// where `lines` holds the block's line factors (line_relaxation.hpp), else LU-SGS.
void multilevel_solve(Block& b, const FluidSettings& s, const TimeContext& tc, CoarseHierarchy& h,
                      const LineFactors* lines);

}  // namespace flexfly::fluid
