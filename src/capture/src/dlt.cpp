#include "flexfly/capture/dlt.hpp"

#include <fmt/format.h>

#include <cmath>

#include "flexfly/core/error.hpp"

namespace flexfly::capture {
namespace {

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;
using Mat34 = Eigen::Matrix<double, 3, 4>;

std::array<double, 11> from_projection(const Mat34& P, const std::string& where) {
  const double scale = P.row(2).head<3>().norm();
  if (!(std::abs(P(2, 3)) > 1e-12 * scale))
    throw InputError(fmt::format(
        "{}: the origin of the world frame lies in this camera's principal plane (P34 = {:.3g}); "
        "the 11-parameter DLT normalises by P34, move the origin of the calibration frame",
        where, P(2, 3)));
  std::array<double, 11> L{};
  for (int k = 0; k < 4; ++k) L[k] = P(0, k) / P(2, 3);
  for (int k = 0; k < 4; ++k) L[4 + k] = P(1, k) / P(2, 3);
  for (int k = 0; k < 3; ++k) L[8 + k] = P(2, k) / P(2, 3);
  return L;
}

// Reprojection residuals (u_hat - u, v_hat - v) of every point, and their Jacobian in L.
void residuals(const std::array<double, 11>& L, const std::vector<Vec3>& X,
               const std::vector<Vec2>& x, VecX& r, MatX* J) {
  const int n = static_cast<int>(X.size());
  r.resize(2 * n);
  if (J) J->setZero(2 * n, 11);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = X[i];
    const double D = L[8] * p.x() + L[9] * p.y() + L[10] * p.z() + 1;
    const double u = (L[0] * p.x() + L[1] * p.y() + L[2] * p.z() + L[3]) / D;
    const double v = (L[4] * p.x() + L[5] * p.y() + L[6] * p.z() + L[7]) / D;
    r(2 * i) = u - x[i].x();
    r(2 * i + 1) = v - x[i].y();
    if (!J) continue;
    for (int k = 0; k < 3; ++k) {
      (*J)(2 * i, k) = p(k) / D;
      (*J)(2 * i + 1, 4 + k) = p(k) / D;
      (*J)(2 * i, 8 + k) = -u * p(k) / D;
      (*J)(2 * i + 1, 8 + k) = -v * p(k) / D;
    }
    (*J)(2 * i, 3) = 1 / D;
    (*J)(2 * i + 1, 7) = 1 / D;
  }
}

double rms(const VecX& r) { return std::sqrt(r.squaredNorm() / static_cast<double>(r.size())); }

// Similarity transform that moves the centroid to 0 and makes the mean distance sqrt(dim)
// (Hartley 1997, "In defense of the eight-point algorithm", IEEE PAMI 19:580).
template <int D>
Eigen::Matrix<double, D + 1, D + 1> normaliser(const std::vector<Eigen::Matrix<double, D, 1>>& p) {
  Eigen::Matrix<double, D, 1> c = Eigen::Matrix<double, D, 1>::Zero();
  for (const auto& q : p) c += q;
  c /= static_cast<double>(p.size());
  double d = 0;
  for (const auto& q : p) d += (q - c).norm();
  d /= static_cast<double>(p.size());
  const double s = d > 0 ? std::sqrt(static_cast<double>(D)) / d : 1.0;
  Eigen::Matrix<double, D + 1, D + 1> T = Eigen::Matrix<double, D + 1, D + 1>::Identity();
  T.template topLeftCorner<D, D>() *= s;
  T.template topRightCorner<D, 1>() = -s * c;
  return T;
}

std::array<double, 11> linear_normalised(const std::vector<Vec3>& X, const std::vector<Vec2>& x,
                                         const std::string& where) {
  const int n = static_cast<int>(X.size());
  const Eigen::Matrix4d T3 = normaliser<3>(X);
  const Eigen::Matrix3d T2 = normaliser<2>(x);
  MatX A = MatX::Zero(2 * n, 12);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d P = T3 * X[i].homogeneous();
    const Eigen::Vector3d q = T2 * x[i].homogeneous();
    A.block<1, 4>(2 * i, 0) = P.transpose();
    A.block<1, 4>(2 * i, 8) = -q.x() * P.transpose();
    A.block<1, 4>(2 * i + 1, 4) = P.transpose();
    A.block<1, 4>(2 * i + 1, 8) = -q.y() * P.transpose();
  }
  // The null vector of A: right singular vector of the smallest singular value.
  Eigen::JacobiSVD<MatX> svd(A, Eigen::ComputeFullV);
  const VecX p = svd.matrixV().col(11);
  Mat34 Pn;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) Pn(r, c) = p(4 * r + c);
  const Mat34 P = T2.inverse() * Pn * T3;
  return from_projection(P, where);
}

std::array<double, 11> linear_direct(const std::vector<Vec3>& X, const std::vector<Vec2>& x) {
  // The 11 unknowns directly (as DLTcal / easyWand do), solved by QR.
  const int n = static_cast<int>(X.size());
  MatX M = MatX::Zero(2 * n, 11);
  VecX b(2 * n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      M(2 * i, k) = X[i](k);
      M(2 * i + 1, 4 + k) = X[i](k);
      M(2 * i, 8 + k) = -x[i].x() * X[i](k);
      M(2 * i + 1, 8 + k) = -x[i].y() * X[i](k);
    }
    M(2 * i, 3) = 1;
    M(2 * i + 1, 7) = 1;
    b(2 * i) = x[i].x();
    b(2 * i + 1) = x[i].y();
  }
  const VecX s = M.colPivHouseholderQr().solve(b);
  std::array<double, 11> L{};
  for (int k = 0; k < 11; ++k) L[k] = s(k);
  return L;
}

}  // namespace

double DltCamera::denominator(const Vec3& X) const {
  return L[8] * X.x() + L[9] * X.y() + L[10] * X.z() + 1;
}

Vec2 DltCamera::project(const Vec3& X) const {
  const double D = denominator(X);
  return {(L[0] * X.x() + L[1] * X.y() + L[2] * X.z() + L[3]) / D,
          (L[4] * X.x() + L[5] * X.y() + L[6] * X.z() + L[7]) / D};
}

DltCamera pinhole_dlt(double f_px, double cx, double cy, const Vec3& centre,
                      const Mat3& world_to_camera) {
  Mat3 K;
  K << f_px, 0, cx, 0, f_px, cy, 0, 0, 1;
  Mat34 Rt;
  Rt.leftCols<3>() = world_to_camera;
  Rt.col(3) = -world_to_camera * centre;
  DltCamera cam;
  cam.L = from_projection(K * Rt, "pinhole camera");
  return cam;
}

namespace {

// The calibration points seen by this camera (finite point and pixels); at least 6.
void seen_points(const std::vector<Vec3>& points_in, const std::vector<Vec2>& pixels_in,
                 const std::string& where, std::vector<Vec3>& X, std::vector<Vec2>& x) {
  if (points_in.size() != pixels_in.size())
    throw InputError(fmt::format("{}: {} calibration points but {} pixel pairs", where,
                                 points_in.size(), pixels_in.size()));
  for (std::size_t i = 0; i < points_in.size(); ++i) {
    if (!points_in[i].allFinite() || !pixels_in[i].allFinite()) continue;
    X.push_back(points_in[i]);
    x.push_back(pixels_in[i]);
  }
  if (X.size() < 6)
    throw InputError(fmt::format(
        "{}: expected at least 6 calibration points seen by this camera (11 DLT parameters, 2 "
        "equations per point), found {}",
        where, X.size()));
}

// Non-coplanarity: the smallest principal extent of the points against the largest.
void check_not_coplanar(const std::vector<Vec3>& X, const std::string& where) {
  const int n = static_cast<int>(X.size());
  Vec3 c = Vec3::Zero();
  for (const auto& p : X) c += p;
  c /= n;
  MatX C(n, 3);
  for (int i = 0; i < n; ++i) C.row(i) = (X[i] - c).transpose();
  Eigen::JacobiSVD<MatX> svd(C);
  const Vec3 s = svd.singularValues();
  if (!(s(2) > 1e-6 * s(0)))
    throw InputError(fmt::format(
        "{}: the {} calibration points are coplanar (principal extents {:.3g}, {:.3g}, {:.3g} m); "
        "the 3-D DLT needs points that are not all in one plane",
        where, n, s(0), s(1), s(2)));
}

// Levenberg-Marquardt on the reprojection error, with column scaling; each step solves the
// damped least-squares problem [J S; sqrt(lambda) I] d = [-r; 0] by QR (no normal equations).
// Returns the iterations taken.
int refine(std::array<double, 11>& L, const std::vector<Vec3>& X, const std::vector<Vec2>& x,
           int max_iterations) {
  const int n = static_cast<int>(X.size());
  int iterations = 0;
  double lambda = 1e-3;
  VecX r;
  MatX J;
  residuals(L, X, x, r, &J);
  double cost = r.squaredNorm();
  for (int it = 0; it < max_iterations; ++it) {
    VecX scale(11);
    for (int k = 0; k < 11; ++k) scale(k) = J.col(k).norm() > 0 ? 1 / J.col(k).norm() : 1;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      MatX A(2 * n + 11, 11);
      A.topRows(2 * n) = J * scale.asDiagonal();
      A.bottomRows(11) = std::sqrt(lambda) * MatX::Identity(11, 11);
      VecX b = VecX::Zero(2 * n + 11);
      b.head(2 * n) = -r;
      const VecX d = scale.cwiseProduct(A.colPivHouseholderQr().solve(b));
      std::array<double, 11> trial = L;
      for (int k = 0; k < 11; ++k) trial[k] += d(k);
      VecX rt;
      residuals(trial, X, x, rt, nullptr);
      if (rt.squaredNorm() < cost) {
        const double drop = cost - rt.squaredNorm();
        L = trial;
        cost = rt.squaredNorm();
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
        iterations = it + 1;
        if (drop <= 1e-14 * cost) it = max_iterations;  // converged
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
    residuals(L, X, x, r, &J);
  }
  return iterations;
}

}  // namespace

CameraCalibration calibrate_camera(const std::vector<Vec3>& points_in,
                                   const std::vector<Vec2>& pixels_in,
                                   const CalibrationOptions& options, const std::string& where) {
  std::vector<Vec3> X;
  std::vector<Vec2> x;
  seen_points(points_in, pixels_in, where, X, x);
  check_not_coplanar(X, where);
  CameraCalibration out;
  out.points = static_cast<int>(X.size());
  std::array<double, 11> L = options.normalise ? linear_normalised(X, x, where) : linear_direct(X, x);
  VecX r;
  residuals(L, X, x, r, nullptr);
  out.rms_linear_px = rms(r);
  if (options.refine) {
    out.iterations = refine(L, X, x, options.max_iterations);
    residuals(L, X, x, r, nullptr);
  }
  out.camera.L = L;
  out.rms_px = rms(r);
  return out;
}

Triangulated triangulate_point(const std::vector<DltCamera>& cameras,
                               const std::vector<Vec2>& pixels) {
  Triangulated t;
  std::vector<int> seen;
  for (std::size_t c = 0; c < cameras.size() && c < pixels.size(); ++c)
    if (pixels[c].allFinite()) seen.push_back(static_cast<int>(c));
  t.cameras = static_cast<int>(seen.size());
  if (seen.size() < 2) return t;
  const int m = static_cast<int>(seen.size());
  Eigen::MatrixX3d A(2 * m, 3);
  VecX b(2 * m);
  for (int j = 0; j < m; ++j) {
    const auto& L = cameras[seen[j]].L;
    const double u = pixels[seen[j]].x(), v = pixels[seen[j]].y();
    A.row(2 * j) << u * L[8] - L[0], u * L[9] - L[1], u * L[10] - L[2];
    A.row(2 * j + 1) << v * L[8] - L[4], v * L[9] - L[5], v * L[10] - L[6];
    b(2 * j) = L[3] - u;
    b(2 * j + 1) = L[7] - v;
  }
  t.xyz = A.colPivHouseholderQr().solve(b);
  t.residual = std::sqrt((b - A * t.xyz).squaredNorm() / (2.0 * m - 3));
  return t;
}

}  // namespace flexfly::capture
