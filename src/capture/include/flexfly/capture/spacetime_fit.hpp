#pragma once
// Least-squares space-time fit of the wing displacement in wing coordinates, thesis Eqs. 3.1-3.3
// (read x^i y^i there as x^i y^j; design notes 3):
//   f(x, y, t) = sum_{i,j,k} a1(i,j,k) cos(k pi t / T) x^i y^j + a2(i,j,k) sin(k pi t / T) x^i y^j
// one such sum per displacement component (u, v, w). x and y enter scaled, x/x_scale and
// y/y_scale, so that the columns are of order one. The sin column of k = 0 is identically zero
// and is left out. The thesis's own setting is i, j, k = 1..n (n_i, n_j, n_k) with T the wingbeat
// period; our default T = half the wingbeat period makes k the wingbeat harmonic.
// Eqs. 3.3 are the normal equations of Eq. 3.2; we minimise Eq. 3.2 by QR (or SVD) of the design
// matrix instead, which squares no condition number.
#include <string>
#include <vector>

#include "flexfly/core/rotation.hpp"

namespace flexfly::capture {

struct SpaceTimeBasis {
  int i_min = 0, i_max = 3;  // powers of x (span)
  int j_min = 0, j_max = 2;  // powers of y (chord)
  int k_min = 0, k_max = 4;  // time harmonics
  double T = 0;              // s, the T of Eq. 3.1; 0 = half the wingbeat period
  double x_scale = 1, y_scale = 1;  // m

  int size() const;
  // The values of all basis functions at (x, y, t), in the order of the coefficients:
  // for i, for j, for k: cos term, then sin term (k > 0).
  void evaluate(double x, double y, double t, double* out) const;
  void evaluate_rate(double x, double y, double t, double* out) const;  // d/dt
  std::string describe() const;
  void validate() const;  // throws InputError on empty or inverted ranges, T <= 0
};

enum class LsqSolver { qr, svd };
LsqSolver parse_solver(const std::string& s);

struct SpaceTimeFit {
  SpaceTimeBasis basis;
  Eigen::MatrixX3d coefficients;  // size() x 3: columns u, v, w
  int rank = 0;
  int observations = 0;
  Vec3 rms = Vec3::Zero();  // residual RMS per component, m

  Vec3 displacement(double x, double y, double t) const;
  Vec3 rate(double x, double y, double t) const;
};

// Fits the displacements d_n observed at reference positions (x_n, y_n) and times t_n.
// Throws SolverError when the data do not determine every coefficient (rank deficient).
SpaceTimeFit fit_space_time(const std::vector<Vec3>& xyt, const std::vector<Vec3>& displacement,
                            const SpaceTimeBasis& basis, LsqSolver solver);

}  // namespace flexfly::capture
