#include "flexfly/cfd/overset_flow.hpp"

#include <gtest/gtest.h>

#include "flexfly/core/error.hpp"
#include "flexfly/fluid/grid.hpp"

namespace {
using flexfly::Vec3;
using flexfly::cfd::OversetFlow;
using flexfly::overset::FaceKind;
namespace fluid = flexfly::fluid;

constexpr std::array<FaceKind, 6> kFar{FaceKind::farfield, FaceKind::farfield, FaceKind::farfield,
                                       FaceKind::farfield, FaceKind::farfield, FaceKind::farfield};
constexpr std::array<FaceKind, 6> kOverset{FaceKind::overset, FaceKind::overset, FaceKind::overset,
                                           FaceKind::overset, FaceKind::overset, FaceKind::overset};

fluid::FluidSettings settings() {
  fluid::FluidSettings s;
  s.reynolds = 50;
  s.dt = 0.05;
  s.max_subiterations = 10;
  s.freestream_velocity = Vec3(1, 0, 0);
  return s;
}

// A vortex-like field so that interpolation is not trivial.
fluid::State field(const Vec3& x) {
  return {0.1 * x.x() * x.y(), 1 + 0.2 * std::sin(x.y()), 0.2 * std::cos(x.x()), 0.05 * x.z()};
}

TEST(OversetFlow, BlanksTheBackgroundUnderTheFinerBlockAndForcesFringeCells) {
  OversetFlow flow(settings());
  flow.add_block(fluid::cartesian_grid(12, 12, 12, Vec3::Constant(-2), Vec3::Constant(2)), "bg", kFar);
  // The fine block's computed part must span more than four background cells for the middle
  // ones to be holes rather than fringe (two fringe layers on each side).
  flow.add_block(fluid::cartesian_grid(20, 20, 20, Vec3::Constant(-1.5), Vec3::Constant(1.5)), "fine", kOverset);
  flow.initialise(field);
  const auto& rep = flow.assembly().report;
  ASSERT_EQ(rep.blocks.size(), 2u);
  EXPECT_EQ(rep.total_orphans, 0u);
  EXPECT_GT(rep.blocks[0].holes, 0u);     // background cells under the fine block
  EXPECT_GT(rep.blocks[1].fringe, 0u);    // the fine block's two outer layers
  // iblank and sigma are in the fluid blocks, and fringe cells hold q_f from the start.
  std::size_t holes = 0;
  const fluid::Block& b = flow.solver().block(0);
  for (int k = 0; k < b.nk; ++k)
    for (int j = 0; j < b.nj; ++j)
      for (int i = 0; i < b.ni; ++i) {
        const std::size_t c = b.cell(i, j, k);
        if (b.iblank[c] == 0) ++holes;
        EXPECT_EQ(b.sigma[c] > 0, b.iblank[c] != 1);
      }
  EXPECT_EQ(holes, rep.blocks[0].holes);
  EXPECT_LT(flow.max_fringe_defect(), 1e-14);
}

TEST(OversetFlow, ReassemblesOnlyWhenBlocksMove) {
  OversetFlow flow(settings());
  flow.add_block(fluid::cartesian_grid(10, 10, 10, Vec3::Constant(-2), Vec3::Constant(2)), "bg", kFar);
  const int m = flow.add_block(fluid::cartesian_grid(10, 10, 10, Vec3::Constant(-0.6), Vec3::Constant(0.6)),
                               "moving", kOverset);
  flow.initialise(field);
  EXPECT_EQ(flow.timings().assemblies, 1);
  flow.step();
  EXPECT_EQ(flow.timings().assemblies, 1);  // no motion: nothing to redo
  flow.set_motion([&](double t, int b, const std::vector<Vec3>& ref, std::vector<Vec3>& cur) {
    for (std::size_t n = 0; n < ref.size(); ++n) cur[n] = b == m ? ref[n] + Vec3(0.1 * t, 0, 0) : ref[n];
  });
  flow.step();
  flow.step();
  EXPECT_EQ(flow.timings().assemblies, 3);
}

// overlap_layers keeps the background computing further under the fine block.
TEST(OversetFlow, OverlapLayersWidenTheOverlap) {
  auto computed_background = [](int overlap) {
    flexfly::cfd::OversetFlowSettings s;
    s.assembly.overlap_layers = overlap;
    OversetFlow flow(settings(), s);
    flow.add_block(fluid::cartesian_grid(12, 12, 12, Vec3::Constant(-2), Vec3::Constant(2)), "bg", kFar);
    flow.add_block(fluid::cartesian_grid(20, 20, 20, Vec3::Constant(-1.5), Vec3::Constant(1.5)), "fine", kOverset);
    flow.initialise(field);
    EXPECT_EQ(flow.assembly().report.total_orphans, 0u);
    return flow.assembly().report.blocks[0].computed;
  };
  EXPECT_LT(computed_background(0), computed_background(3));
}

// With the fortified targets q_f re-interpolated inside the Newton-Krylov operator, one Newton
// step solves the blocks together; held at their values from the start of the step (lagged),
// the blocks only see each other's new state at the next Newton step. Measured against the
// converged step: the residual of the computed cells cannot show it (it is evaluated with the
// fringe values the step left, whatever they are).
TEST(OversetFlow, ImplicitCouplingConvergesTheBlocksWithinANewtonStep) {
  auto velocity_after_step = [](bool implicit, int newton_steps) {
    fluid::FluidSettings fs = settings();
    fs.krylov_dim = 30;
    fs.max_subiterations = 31 * newton_steps;
    fs.residual_drop = 1e-14;
    fs.residual_abs = 1e-13;
    flexfly::cfd::OversetFlowSettings s;
    s.implicit_coupling = implicit;
    OversetFlow flow(fs, s);
    flow.add_block(fluid::cartesian_grid(8, 8, 8, Vec3::Constant(-2), Vec3::Constant(2)), "bg", kFar);
    flow.add_block(fluid::cartesian_grid(12, 12, 12, Vec3::Constant(-1.5), Vec3::Constant(1.5)), "fine", kOverset);
    flow.initialise(field);
    flow.step();
    std::vector<double> u;
    for (const auto& b : flow.solver().blocks())
      for (int k = 0; k < b.nk; ++k)
        for (int j = 0; j < b.nj; ++j)
          for (int i = 0; i < b.ni; ++i)
            if (b.iblank[b.cell(i, j, k)] == 1) u.push_back(b.q[fluid::kU][b.cell(i, j, k)]);
    return u;
  };
  const auto converged = velocity_after_step(true, 6);
  auto error = [&](const std::vector<double>& u) {
    double e = 0;
    for (std::size_t n = 0; n < u.size(); ++n) e = std::max(e, std::abs(u[n] - converged[n]));
    return e;
  };
  const double implicit = error(velocity_after_step(true, 1)), lagged = error(velocity_after_step(false, 1));
  // Measured: 2.9e-4 against 2.9e-2; six lagged Newton steps still leave 9e-3.
  EXPECT_LT(implicit, 0.05 * lagged);
  EXPECT_LT(error(velocity_after_step(false, 6)), 0.5 * lagged);  // towards the same solution, slowly
}

TEST(OversetFlow, RejectsANonPositiveSigma) {
  flexfly::cfd::OversetFlowSettings s;
  s.sigma = 0;
  EXPECT_THROW(OversetFlow(settings(), s), flexfly::InputError);
}

}  // namespace
