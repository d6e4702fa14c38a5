#include <gtest/gtest.h>
#include <numbers>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include <fstream>

#include "flexfly/core/error.hpp"
#include "flexfly/io/vtk.hpp"
#include "flexfly/model/model_io.hpp"

using namespace flexfly;
using namespace flexfly::model;

namespace {
std::string temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "flexfly_model_io_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(ModelIo, OutlineCsvGivesTheScaledPolygon) {
  const std::string f = temp_file("rect.csv", "# rectangle\nx,y\n0,1\n4,1\n4,-3\n0,-3\n");
  const Planform p = read_outline_csv(f, {0.05, 0.01});
  EXPECT_NEAR(p.area(), 0.05 * 0.01, 1e-18);
  EXPECT_NEAR(p.station(0.02).leading, 0.25 * 0.01, 1e-15);
  EXPECT_THROW(read_outline_csv(temp_file("bad.csv", "x,z\n0,1\n1,1\n1,0\n"), {0.05, 0.01}),
               InputError);
}

TEST(ModelIo, TabulatedAnglesInDegrees) {
  std::string text = "phase,phi_deg,alpha_deg\n";
  for (int i = 0; i < 8; ++i)
    text += fmt::format("{},{},{}\n", i / 8.0, 60 * std::cos(2 * std::numbers::pi * i / 8.0), 90.0);
  const TabulatedParams p = read_tabulated_angles(temp_file("angles.csv", text), 26, 0.4);
  ASSERT_EQ(p.phase.size(), 8u);
  EXPECT_NEAR(p.phi[0], std::numbers::pi / 3, 1e-15);
  EXPECT_EQ(p.theta[3], 0.0);
  const auto k = make_kinematics(p);
  EXPECT_NEAR(k->angles(0).alpha.q, std::numbers::pi / 2, 1e-14);
}

TEST(ModelIo, MeshWritesAsVtp) {
  const Planform e = make_ellipse_planform({0.05, 0.018}, 512);
  const WingMesh m = mesh_planform(e, {10, 6});
  Pose pose;
  pose.position = Vec3(1, 2, 3);
  const io::SurfaceMesh s = to_surface_mesh(m, pose);
  EXPECT_NEAR((s.points[0] - (m.points[0] + Vec3(1, 2, 3))).norm(), 0, 1e-15);
  const auto dir = std::filesystem::temp_directory_path() / "flexfly_model_io_test";
  std::filesystem::create_directories(dir);
  io::write_vtp((dir / "wing.vtp").string(), s);
  EXPECT_GT(std::filesystem::file_size(dir / "wing.vtp"), 100u);
}
