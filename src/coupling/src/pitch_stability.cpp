#include "flexfly/coupling/pitch_stability.hpp"

#include <algorithm>
#include <array>

#include "flexfly/beam/measures.hpp"
#include "flexfly/coupling/wingbeat.hpp"

namespace flexfly::coupling {

using namespace detail;

LongitudinalModel linearise_hover(const FreeFlightParams& P, const model::Planform& planform) {
  const FlightSetup S = make_setup(P, planform);
  const BeatKinematics k0 = baseline_kinematics(P, S);
  const int samples = std::max(200, P.steps_per_wingbeat);
  const Vec3 c = beam::centre_of_mass(S.body.model, S.s);
  LongitudinalModel m;
  m.period = 1 / k0.frequency;
  m.mass = beam::total_mass(S.body.model);
  m.pitch_inertia = beam::inertia_about_com(S.body.model, S.s)(1, 1);
  // Generalised force (F_x, F_z, M_theta), M_theta = -M_y (nose-up about -Y).
  auto gen = [&](const Mean& q) { return Eigen::Vector3d(q.force.x(), q.force.z(), -q.moment.y()); };
  auto column = [&](auto&& mean_at, double d) {
    return Eigen::Vector3d((gen(mean_at(d)) - gen(mean_at(-d))) / (2 * d));
  };
  Eigen::Matrix<double, 3, 6> dF = Eigen::Matrix<double, 3, 6>::Zero();  // d(F)/d(s)
  Eigen::Matrix<double, 3, 4> dC;                                        // d(F)/d(c)
  // Pitch angle: the body turned about the CoM (the stroke plane turns with it).
  dF.col(2) = column([&](double d) {
    beam::State r = S.s;
    const Mat3 Q = exp_so3(Vec3(0, -d, 0));
    for (beam::NodeState& n : r.nodes) {
      n.x = c + Q * (n.x - c);
      n.R = Q * n.R;
    }
    return wingbeat_mean(P, k0, S, r, samples);
  }, 1e-4);
  dF.col(3) = column([&](double d) { return wingbeat_mean(P, k0, S, S.s, samples, Vec3(d, 0, 0)); }, 1e-3);
  dF.col(4) = column([&](double d) { return wingbeat_mean(P, k0, S, S.s, samples, Vec3(0, 0, d)); }, 1e-3);
  dF.col(5) = column([&](double d) {
    return wingbeat_mean(P, k0, S, S.s, samples, Vec3::Zero(), Vec3(0, -d, 0));
  }, 1e-2);
  for (int j = 0; j < 4; ++j) {
    const double d = j == 3 ? 1e-3 * k0.frequency : 1e-4;
    dC.col(j) = column([&](double e) {
      BeatKinematics k = k0;
      (j == 0 ? k.positional_offset : j == 1 ? k.feathering_offset
                                    : j == 2 ? k.stroke_plane : k.frequency) += e;
      return wingbeat_mean(P, k, S, S.s, samples);
    }, d);
  }
  const Eigen::Vector3d inv(1 / m.mass, 1 / m.mass, 1 / m.pitch_inertia);
  m.A.block<3, 3>(0, 3).setIdentity();
  m.A.block<3, 6>(3, 0) = inv.asDiagonal() * dF;
  m.B.block<3, 4>(3, 0) = inv.asDiagonal() * dC;
  return m;
}

SampledModel sample(const LongitudinalModel& m, double T, int substeps) {
  // Augmented linear system y = (s, integral of s, c), c constant: one RK4 run per unit column.
  using Mat = Eigen::Matrix<double, 16, 16>;
  Mat F = Mat::Zero();
  F.block<6, 6>(0, 0) = m.A;
  F.block<6, 4>(0, 12) = m.B;
  F.block<6, 6>(6, 0).setIdentity();
  const double h = T / substeps;
  // One RK4 step of a linear system is the matrix polynomial I + hF + (hF)^2/2 + (hF)^3/6 + (hF)^4/24.
  const Mat hF = h * F;
  const Mat step = Mat::Identity() + hF + hF * hF / 2 + hF * hF * hF / 6 + hF * hF * hF * hF / 24;
  Mat E = Mat::Identity();
  for (int i = 0; i < substeps; ++i) E = step * E;
  SampledModel s;
  s.period = T;
  s.Phi = E.block<6, 6>(0, 0);
  s.Gam = E.block<6, 4>(0, 12);
  s.Mbar = E.block<6, 6>(6, 0) / T;
  s.Nbar = E.block<6, 4>(6, 12) / T;
  return s;
}

Eigen::MatrixXd closed_loop_map(const SampledModel& m, const beam::PdGains& g,
                                const Eigen::Matrix<double, 4, 3>& ki) {
  // Measured (X, Z, theta): rows 0..2 of the state. e = -(mean deviation), de = -(change)/T.
  const double T = m.period;
  const Eigen::Matrix<double, 3, 6> Es = -m.Mbar.topRows<3>();
  const Eigen::Matrix<double, 3, 4> Ec = -m.Nbar.topRows<3>();
  const Eigen::Matrix<double, 3, 6> Ds =
      -(m.Phi - Eigen::Matrix<double, 6, 6>::Identity()).topRows<3>() / T;
  const Eigen::Matrix<double, 3, 4> Dc = -m.Gam.topRows<3>() / T;
  // z = (s 6, c 4, I 3); I(k+1) = I(k) + T e(k); c(k+1) = Kp e + Kd de + Ki I(k+1).
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(13, 13);
  Z.block<6, 6>(0, 0) = m.Phi;
  Z.block<6, 4>(0, 6) = m.Gam;
  Z.block<3, 6>(10, 0) = T * Es;
  Z.block<3, 4>(10, 6) = T * Ec;
  Z.block<3, 3>(10, 10).setIdentity();
  Z.block<4, 6>(6, 0) = g.kp * Es + g.kd * Ds + ki * Z.block<3, 6>(10, 0);
  Z.block<4, 4>(6, 6) = g.kp * Ec + g.kd * Dc + ki * Z.block<3, 4>(10, 6);
  Z.block<4, 3>(6, 10) = ki;
  // Without an integral term its three states are decoupled (eigenvalue 1): leave them out.
  if (ki.isZero(0)) return Z.topLeftCorner(10, 10);
  return Z;
}

double spectral_radius(const Eigen::MatrixXd& map) {
  return map.eigenvalues().cwiseAbs().maxCoeff();
}

namespace {

using Gains6 = Eigen::Matrix<double, 6, 1>;
const int kRow[6] = {0, 0, 2, 2, 3, 3}, kCol[6] = {2, 2, 0, 0, 1, 1};

beam::PdGains to_gains(const Gains6& x) {
  beam::PdGains g;
  for (int i = 0; i < 6; ++i) (i % 2 == 0 ? g.kp : g.kd)(kRow[i], kCol[i]) = x(i);
  return g;
}

}  // namespace

beam::PdGains design_pd_gains(const SampledModel& m, const beam::PdGains& start, double* rho,
                              int iterations) {
  auto f = [&](const Gains6& x) { return spectral_radius(closed_loop_map(m, to_gains(x))); };
  Gains6 x0;
  for (int i = 0; i < 6; ++i) x0(i) = (i % 2 == 0 ? start.kp : start.kd)(kRow[i], kCol[i]);
  // Nelder & Mead (1965), standard coefficients (reflection 1, expansion 2, contraction and
  // shrink 1/2), initial simplex 30% steps along each gain.
  std::array<Gains6, 7> v;
  std::array<double, 7> fv;
  for (int i = 0; i < 7; ++i) {
    v[i] = x0;
    if (i > 0) v[i](i - 1) += 0.3 * (x0(i - 1) != 0 ? x0(i - 1) : 1.0);
    fv[i] = f(v[i]);
  }
  for (int it = 0; it < iterations; ++it) {
    std::array<int, 7> o{0, 1, 2, 3, 4, 5, 6};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return fv[a] < fv[b]; });
    const int worst = o[6];
    Gains6 c = Gains6::Zero();
    for (int i = 0; i < 6; ++i) c += v[o[i]] / 6;
    const Gains6 xr = 2 * c - v[worst];
    const double fr = f(xr);
    if (fr < fv[o[0]]) {
      const Gains6 xe = 3 * c - 2 * v[worst];
      const double fe = f(xe);
      v[worst] = fe < fr ? xe : xr;
      fv[worst] = std::min(fe, fr);
    } else if (fr < fv[o[5]]) {
      v[worst] = xr;
      fv[worst] = fr;
    } else {
      const Gains6 xc = 0.5 * (c + v[worst]);
      const double fc = f(xc);
      if (fc < fv[worst]) {
        v[worst] = xc;
        fv[worst] = fc;
      } else {
        for (int i = 1; i < 7; ++i) {
          v[o[i]] = 0.5 * (v[o[0]] + v[o[i]]);
          fv[o[i]] = f(v[o[i]]);
        }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(fv.begin(), fv.end()) - fv.begin());
  if (rho) *rho = fv[best];
  return to_gains(v[best]);
}

}  // namespace flexfly::coupling
