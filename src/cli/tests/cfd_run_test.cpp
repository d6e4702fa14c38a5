// `flexfly run` on the default case, the CFD revolving wing on overset grids, for a few steps
// (a verify-labelled executable: too heavy for the sanitizer build's unit tests).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flexfly/io/csv.hpp"

namespace fs = std::filesystem;

namespace {
int run_flexfly(const std::string& args) {
  return std::system((std::string(FLEXFLY_EXE) + " " + args + " > /dev/null 2>&1").c_str());
}
}  // namespace

// The default case is the CFD revolving wing: two steps with few sub-iterations, straight and
// restarted after the first; the restarted run reproduces the straight run's forces.
TEST(Run, CfdDefaultCaseRunsAndRestartsReproducibly) {
  const fs::path tmp = fs::temp_directory_path();
  const std::string quick = " --set cfd.subiterations=3 --set 'cfd.flow_vtk_angles=[0.05]' --set cfd.checkpoint_steps=0";
  const fs::path straight = tmp / "flexfly_cfd_straight", first = tmp / "flexfly_cfd_first",
                 restarted = tmp / "flexfly_cfd_restarted";
  for (const auto& d : {straight, first, restarted}) fs::remove_all(d);
  // Step 1 ends at 0.02 deg, step 2 at 0.10 deg (Eq. 2.1 acceleration, dt = 0.05).
  ASSERT_EQ(run_flexfly("run --set cfd.end_angle=0.05" + quick + " --output " + straight.string()), 0);
  for (const char* f : {"forces.csv", "summary.json", "case.resolved.toml", "checkpoint.chk", "flow.pvd", "surface.pvd",
                        "section_0.5R.pvd", "section_0.8R.pvd"})
    EXPECT_TRUE(fs::exists(straight / f)) << f;
  ASSERT_EQ(run_flexfly("run --set cfd.end_angle=0.01" + quick + " --output " + first.string()), 0);
  ASSERT_EQ(run_flexfly("run --set cfd.end_angle=0.05" + quick + " --set cfd.restart=" +
                        (first / "checkpoint.chk").string() + " --output " + restarted.string()),
            0);
  const auto a = flexfly::io::read_csv((straight / "forces.csv").string());
  const auto b = flexfly::io::read_csv((restarted / "forces.csv").string());
  ASSERT_EQ(a.rows.size(), 3u);  // t = 0 and two steps
  ASSERT_EQ(b.rows.size(), a.rows.size());
  for (const char* col : {"Fz_N", "Q_Nm", "Cv", "Ch", "Cv_viscous", "Ch_viscous"}) {
    const double x = a.values(col).back(), y = b.values(col).back();
    EXPECT_NEAR(x, y, 1e-9 * std::abs(x)) << col;
  }
  // The earlier run's row keeps its sub-iteration count and residual in the restarted file.
  EXPECT_EQ(b.values("subiterations")[1], a.values("subiterations")[1]);
  EXPECT_NEAR(b.values("residual")[1], a.values("residual")[1], 1e-9 * std::abs(a.values("residual")[1]));
  EXPECT_GT(b.values("subiterations")[1], 0);
  EXPECT_NEAR(b.values("Ch_viscous")[1], a.values("Ch_viscous")[1], 1e-9 * std::abs(a.values("Ch_viscous")[1]));
  // Skin friction resists the revolution: a positive share of C_h, smaller than C_h itself
  // while the start's added-mass pressure dominates.
  EXPECT_GT(a.values("Ch_viscous").back(), 0);
  EXPECT_LT(a.values("Ch_viscous").back(), a.values("Ch").back());
  nlohmann::json j;
  std::ifstream(straight / "summary.json") >> j;
  EXPECT_EQ(j["aero"], "cfd");
  EXPECT_GT(j["cells"]["wing"].get<double>(), 0);
}

TEST(Run, CfdRejectsFlappingKinematics) {
  const fs::path dir = fs::temp_directory_path() / "flexfly_cfd_bad";
  fs::remove_all(dir);
  EXPECT_NE(run_flexfly("run --set kinematics.type=flapping --output " + dir.string()), 0);
  EXPECT_FALSE(fs::exists(dir));
}
