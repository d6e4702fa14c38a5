#include <gtest/gtest.h>

#include <iostream>

#include "flexfly/shell/corotational.hpp"
#include "flexfly/shell/material.hpp"

using namespace flexfly;
using namespace flexfly::shell;

namespace {
CrReference make_ref(const std::array<Vec3, 3>& x) {
  CrReference r;
  const Tri2 xy = set_reference_geometry(r, x);
  const Mat3 q = plane_stress_matrix(Material::isotropic(1e6, 0.3, 1), 0.0);
  r.stiffness = shell_stiffness(xy, 0.05 * q, 0.05 * 0.05 * 0.05 / 12 * q, 0.01);
  return r;
}
const std::array<Vec3, 3> kX0 = {Vec3(0, 0, 0), Vec3(1.0, 0.2, 0.1), Vec3(0.3, 0.8, -0.2)};
}  // namespace

TEST(Corotational, LargeRigidMotionHasNoForce) {
  const CrReference ref = make_ref(kX0);
  const Mat3 q = exp_so3(Vec3(0.9, -2.1, 1.4));
  std::array<Vec3, 3> x;
  std::array<Mat3, 3> r;
  for (int i = 0; i < 3; ++i) {
    x[i] = Vec3(3, -1, 2) + q * kX0[i];
    r[i] = q;
  }
  Vec18 f;
  double energy = 1;
  cr_internal_force(ref, x, r, f, nullptr, &energy);
  EXPECT_LT(f.norm(), 1e-9);
  EXPECT_LT(std::abs(energy), 1e-20);
}

TEST(Corotational, TangentMatchesForceDifferences) {
  const CrReference ref = make_ref(kX0);
  std::array<Vec3, 3> x = kX0;
  std::array<Mat3, 3> r;
  // A deformed, rotated state.
  x[1] += Vec3(0.05, -0.03, 0.2);
  x[2] += Vec3(-0.02, 0.04, -0.1);
  r[0] = exp_so3(Vec3(0.3, -0.2, 0.1));
  r[1] = exp_so3(Vec3(-0.1, 0.5, 0.05));
  r[2] = exp_so3(Vec3(0.2, 0.1, -0.3));
  Vec18 f;
  Mat18 k;
  cr_internal_force(ref, x, r, f, &k);
  const double h = 1e-6;
  double err = 0;
  for (int c = 0; c < 18; ++c) {
    auto xp = x, xm = x;
    auto rp = r, rm = r;
    const int n = c / 6, j = c % 6;
    if (j < 3) {
      xp[n](j) += h;
      xm[n](j) -= h;
    } else {
      rp[n] = exp_so3(h * Vec3::Unit(j - 3)) * r[n];
      rm[n] = exp_so3(-h * Vec3::Unit(j - 3)) * r[n];
    }
    Vec18 fp, fm;
    cr_internal_force(ref, xp, rp, fp, nullptr);
    cr_internal_force(ref, xm, rm, fm, nullptr);
    err = std::max(err, ((fp - fm) / (2 * h) - k.col(c)).norm());
  }
  EXPECT_LT(err, 1e-5 * k.norm());
}

TEST(Corotational, ForceIsEnergyGradient) {
  const CrReference ref = make_ref(kX0);
  std::array<Vec3, 3> x = kX0;
  std::array<Mat3, 3> r = {exp_so3(Vec3(0.1, 0.2, 0.3)), exp_so3(Vec3(0.0, -0.2, 0.1)),
                           exp_so3(Vec3(0.2, 0.0, -0.1))};
  x[2] += Vec3(0.03, 0.02, 0.1);
  Vec18 f;
  cr_internal_force(ref, x, r, f, nullptr);
  const double h = 1e-6;
  for (int c = 0; c < 18; ++c) {
    auto xp = x, xm = x;
    auto rp = r, rm = r;
    const int n = c / 6, j = c % 6;
    if (j < 3) {
      xp[n](j) += h;
      xm[n](j) -= h;
    } else {
      rp[n] = exp_so3(h * Vec3::Unit(j - 3)) * r[n];
      rm[n] = exp_so3(-h * Vec3::Unit(j - 3)) * r[n];
    }
    Vec18 dummy;
    double ep = 0, em = 0;
    cr_internal_force(ref, xp, rp, dummy, nullptr, &ep);
    cr_internal_force(ref, xm, rm, dummy, nullptr, &em);
    EXPECT_NEAR((ep - em) / (2 * h), f(c), 1e-6 * f.norm()) << c;
  }
}

// The analytic geometric stiffness against the central-difference one (the earlier
// implementation): large and small node rotations (both branches of J_l^{-1}'s derivative),
// translated and rotated elements.
TEST(Corotational, AnalyticTangentMatchesDifferencedTangent) {
  const CrReference ref = make_ref(kX0);
  const double scales[] = {1.0, 1e-3, 1e-6};
  double worst = 0;
  for (double sc : scales)
    for (int rigid = 0; rigid < 2; ++rigid) {
      const Mat3 q = rigid ? exp_so3(Vec3(1.1, -0.7, 2.0)) : Mat3::Identity();
      std::array<Vec3, 3> x;
      std::array<Mat3, 3> r;
      const Vec3 dx[3] = {Vec3(0.01, 0.02, -0.03), Vec3(0.05, -0.03, 0.2), Vec3(-0.02, 0.04, -0.1)};
      const Vec3 th[3] = {Vec3(0.3, -0.2, 0.1), Vec3(-0.1, 0.5, 0.05), Vec3(0.2, 0.1, -0.3)};
      for (int i = 0; i < 3; ++i) {
        x[i] = Vec3(0.5, -2, 1) + q * (kX0[i] + sc * dx[i]);
        r[i] = q * exp_so3(sc * th[i]);
      }
      Vec18 fa, ff;
      Mat18 ka, kf;
      cr_internal_force(ref, x, r, fa, &ka);
      cr_internal_force_fd(ref, x, r, ff, &kf);
      Vec18 fo;
      cr_internal_force(ref, x, r, fo, nullptr);
      EXPECT_LT((fa - ff).norm(), 1e-13 * ff.norm() + 1e-300);
      EXPECT_LT((fo - ff).norm(), 1e-13 * ff.norm() + 1e-300);
      // Geometric parts alone (the material part J^T K J is common to both).
      Vec18 d;
      Mat18 j;
      cr_deformation(ref, x, r, d, &j);
      const Mat18 km = j.transpose() * ref.stiffness * j;
      const double rel = (ka - kf).norm() / (kf - km).norm();
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-8) << "deformation scale " << sc << ", rigid rotation " << rigid;
    }
  std::cout << "analytic vs differenced geometric stiffness, worst relative difference: "
            << worst << "\n";
}
