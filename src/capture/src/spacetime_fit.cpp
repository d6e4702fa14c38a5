#include "flexfly/capture/spacetime_fit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "flexfly/core/error.hpp"

namespace flexfly::capture {

int SpaceTimeBasis::size() const {
  int nk = 0;
  for (int k = k_min; k <= k_max; ++k) nk += k == 0 ? 1 : 2;
  return (i_max - i_min + 1) * (j_max - j_min + 1) * nk;
}

void SpaceTimeBasis::validate() const {
  if (i_min < 0 || i_max < i_min || j_min < 0 || j_max < j_min || k_min < 0 || k_max < k_min)
    throw InputError(fmt::format("space-time basis: expected 0 <= min <= max for i, j, k, found "
                                 "{}",
                                 describe()));
  if (!(T > 0)) throw InputError(fmt::format("space-time basis: expected T > 0 s, found {}", T));
  if (!(x_scale > 0 && y_scale > 0))
    throw InputError("space-time basis: expected positive x_scale and y_scale");
}

std::string SpaceTimeBasis::describe() const {
  return fmt::format("i = {}..{}, j = {}..{}, k = {}..{}, T = {:.6g} s ({} functions)", i_min,
                     i_max, j_min, j_max, k_min, k_max, T, size());
}

namespace {
template <bool Rate>
void eval(const SpaceTimeBasis& b, double x, double y, double t, double* out) {
  const double xs = x / b.x_scale, ys = y / b.y_scale;
  int n = 0;
  for (int i = b.i_min; i <= b.i_max; ++i)
    for (int j = b.j_min; j <= b.j_max; ++j) {
      const double s = std::pow(xs, i) * std::pow(ys, j);
      for (int k = b.k_min; k <= b.k_max; ++k) {
        const double w = k * std::numbers::pi / b.T;
        if constexpr (Rate) {
          out[n++] = -w * std::sin(w * t) * s;
          if (k > 0) out[n++] = w * std::cos(w * t) * s;
        } else {
          out[n++] = std::cos(w * t) * s;
          if (k > 0) out[n++] = std::sin(w * t) * s;
        }
      }
    }
}
}  // namespace

void SpaceTimeBasis::evaluate(double x, double y, double t, double* out) const {
  eval<false>(*this, x, y, t, out);
}
void SpaceTimeBasis::evaluate_rate(double x, double y, double t, double* out) const {
  eval<true>(*this, x, y, t, out);
}

LsqSolver parse_solver(const std::string& s) {
  if (s == "qr") return LsqSolver::qr;
  if (s == "svd") return LsqSolver::svd;
  throw InputError(fmt::format("solver: expected 'qr' or 'svd', found '{}'", s));
}

Vec3 SpaceTimeFit::displacement(double x, double y, double t) const {
  Eigen::VectorXd phi(basis.size());
  basis.evaluate(x, y, t, phi.data());
  return coefficients.transpose() * phi;
}

Vec3 SpaceTimeFit::rate(double x, double y, double t) const {
  Eigen::VectorXd phi(basis.size());
  basis.evaluate_rate(x, y, t, phi.data());
  return coefficients.transpose() * phi;
}

namespace {
// Least-squares coefficients from a rank-revealing decomposition (QR or SVD) of the basis matrix;
// the data must determine every coefficient.
template <class Decomposition>
void solve_full_rank(Decomposition& dec, const Eigen::MatrixX3d& B, SpaceTimeFit& fit) {
  dec.setThreshold(1e-10);
  fit.rank = static_cast<int>(dec.rank());
  if (fit.rank < fit.basis.size())
    throw SolverError(fmt::format("space-time fit: the data determine only {} of the {} "
                                  "coefficients ({}); reduce the index ranges or add markers",
                                  fit.rank, fit.basis.size(), fit.basis.describe()));
  fit.coefficients = dec.solve(B);
}
}  // namespace

SpaceTimeFit fit_space_time(const std::vector<Vec3>& xyt, const std::vector<Vec3>& d,
                            const SpaceTimeBasis& basis, LsqSolver solver) {
  basis.validate();
  const int n = static_cast<int>(xyt.size()), m = basis.size();
  if (n < m)
    throw SolverError(fmt::format("space-time fit: {} observations for {} coefficients ({}); "
                                  "reduce the index ranges",
                                  n, m, basis.describe()));
  Eigen::MatrixXd A(n, m);
  Eigen::MatrixX3d B(n, 3);
  std::vector<double> row(m);
  for (int r = 0; r < n; ++r) {
    basis.evaluate(xyt[r].x(), xyt[r].y(), xyt[r].z(), row.data());
    for (int c = 0; c < m; ++c) A(r, c) = row[c];
    B.row(r) = d[r].transpose();
  }
  SpaceTimeFit fit;
  fit.basis = basis;
  fit.observations = n;
  if (solver == LsqSolver::qr) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    solve_full_rank(qr, B, fit);
  } else {
    Eigen::BDCSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    solve_full_rank(svd, B, fit);
  }
  const Eigen::MatrixX3d R = A * fit.coefficients - B;
  for (int k = 0; k < 3; ++k) fit.rms(k) = std::sqrt(R.col(k).squaredNorm() / n);
  return fit;
}

}  // namespace flexfly::capture
