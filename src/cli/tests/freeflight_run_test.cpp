// `flexfly run` of a free-flight case (freeflight.enabled): outputs, and bad input stopping
// before anything runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "flexfly/io/csv.hpp"

namespace fs = std::filesystem;

namespace {
int run_flexfly(const std::string& args) {
  return std::system((std::string(FLEXFLY_EXE) + " " + args + " > /dev/null 2>&1").c_str());
}
}  // namespace

TEST(FreeFlightRun, ShortCaseWritesStepsWingbeatsAndVtk) {
  const fs::path dir = fs::temp_directory_path() / "flexfly_run_freeflight";
  fs::remove_all(dir);
  ASSERT_EQ(run_flexfly("run cases/freeflight.toml --set freeflight.wingbeats=3 --set "
                        "freeflight.steps_per_wingbeat=16 --set freeflight.free_trim=false "
                        "--output " + dir.string()), 0);
  for (const char* f : {"free_flight_steps.csv", "free_flight_wingbeats.csv",
                        "case.resolved.toml", "vtk/free_flight.pvd"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto steps = flexfly::io::read_csv((dir / "free_flight_steps.csv").string());
  const auto beats = flexfly::io::read_csv((dir / "free_flight_wingbeats.csv").string());
  EXPECT_EQ(steps.rows.size(), 48u);
  EXPECT_EQ(beats.rows.size(), 3u);
  EXPECT_TRUE(steps.has("thoracic_angle_deg"));
  EXPECT_TRUE(beats.has("stroke_plane_deg"));
  fs::remove_all(dir);
}

TEST(FreeFlightRun, BadGainsAndTargetsStopBeforeRunning) {
  const fs::path dir = fs::temp_directory_path() / "flexfly_run_freeflight_bad";
  fs::remove_all(dir);
  const std::string base = "run cases/freeflight.toml --output " + dir.string() + " ";
  EXPECT_NE(run_flexfly(base + "--set freeflight.kp_pitch=high"), 0);       // not a number
  EXPECT_NE(run_flexfly(base + "--set freeflight.target_pitch=120"), 0);    // out of range
  EXPECT_NE(run_flexfly(base + "--set freeflight.limit_frequency=0"), 0);   // must be > 0
  EXPECT_NE(run_flexfly(base + "--set freeflight.tethered_wingbeats=30"), 0);  // > wingbeats
  EXPECT_NE(run_flexfly(base + "--set kinematics.type=revolving"), 0);
  EXPECT_FALSE(fs::exists(dir / "free_flight_steps.csv"));
  fs::remove_all(dir);
}

TEST(FreeFlightRun, RestartFromTheCheckpointContinuesTheRows) {
  // Three wingbeats straight, and the same in two runs: two wingbeats, then the third from the
  // first run's checkpoint.flight into another folder. The rows are the same, bit for bit.
  const fs::path a = fs::temp_directory_path() / "flexfly_run_freeflight_a";
  const fs::path b = fs::temp_directory_path() / "flexfly_run_freeflight_b";
  const fs::path c = fs::temp_directory_path() / "flexfly_run_freeflight_c";
  for (const auto& d : {a, b, c}) fs::remove_all(d);
  const std::string base = "run cases/freeflight.toml --set freeflight.steps_per_wingbeat=16 --set "
                           "freeflight.free_trim=false ";
  ASSERT_EQ(run_flexfly(base + "--set freeflight.wingbeats=3 --output " + a.string()), 0);
  ASSERT_EQ(run_flexfly(base + "--set freeflight.wingbeats=2 --output " + b.string()), 0);
  ASSERT_TRUE(fs::exists(b / "checkpoint.flight"));
  ASSERT_EQ(run_flexfly(base + "--set freeflight.wingbeats=3 --set freeflight.restart=" +
                        (b / "checkpoint.flight").string() + " --output " + c.string()),
            0);
  const auto straight = flexfly::io::read_csv((a / "free_flight_steps.csv").string());
  const auto resumed = flexfly::io::read_csv((c / "free_flight_steps.csv").string());
  ASSERT_EQ(resumed.rows.size(), 48u);
  for (std::size_t r = 0; r < 48; ++r) EXPECT_EQ(resumed.rows[r], straight.rows[r]) << "row " << r;
  EXPECT_EQ(flexfly::io::read_csv((c / "free_flight_wingbeats.csv").string()).rows.size(), 3u);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(FreeFlightRun, WithoutAirTheBodyFallsAndBadRestartsAreRefused) {
  const fs::path dir = fs::temp_directory_path() / "flexfly_run_freeflight_none";
  fs::remove_all(dir);
  ASSERT_EQ(run_flexfly("run cases/freeflight.toml --set aero=none --set freeflight.wingbeats=2 --set "
                        "freeflight.tethered_wingbeats=0 --set freeflight.steps_per_wingbeat=16 --set "
                        "freeflight.trim=false --set freeflight.free_trim=false --set freeflight.controller=false "
                        "--output " + dir.string()),
            0);
  const auto steps = flexfly::io::read_csv((dir / "free_flight_steps.csv").string());
  EXPECT_LT(steps.rows.back()[steps.column("com_vz_m_per_s")], -0.5);  // falling: -g t, t = 2 T
  fs::remove_all(dir);
  const std::string base = "run cases/freeflight.toml --output " + dir.string() + " ";
  EXPECT_NE(run_flexfly(base + "--set freeflight.restart=no/such/checkpoint.flight"), 0);
  EXPECT_NE(run_flexfly(base + "--set aero=cfd --set cfd.restart=cases/freeflight.toml"), 0);
  EXPECT_NE(run_flexfly("run cases/revolving.toml --set aero=none --output " + dir.string()), 0);
  EXPECT_FALSE(fs::exists(dir / "free_flight_steps.csv"));
  fs::remove_all(dir);
}
