#include "flexfly/model/model_io.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::model {

Planform read_outline_csv(const std::string& path, const PlanformScale& scale) {
  const io::CsvTable t = io::read_csv(path);
  const std::vector<double> x = t.values("x"), y = t.values("y");
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw InputError(fmt::format("{}: data row {}: outline point needs finite x and y", path,
                                   i + 1));
    pts.emplace_back(x[i], y[i]);
  }
  return make_polygon_planform(pts, scale, path);
}

TabulatedParams read_tabulated_angles(const std::string& path, double frequency,
                                      double stroke_plane, WingSide side) {
  const io::CsvTable t = io::read_csv(path);
  TabulatedParams p;
  p.frequency = frequency;
  p.stroke_plane = stroke_plane;
  p.side = side;
  p.phase = t.values("phase");
  auto angle = [&](const std::string& name, bool required) {
    if (t.has(name + "_deg")) {
      std::vector<double> v = t.values(name + "_deg");
      for (double& a : v) a *= kDeg;
      return v;
    }
    if (t.has(name + "_rad")) return t.values(name + "_rad");
    if (required)
      throw InputError(fmt::format("{}: needs a column {}_deg or {}_rad", path, name, name));
    return std::vector<double>(p.phase.size(), 0.0);
  };
  p.phi = angle("phi", true);
  p.theta = angle("theta", false);
  p.alpha = angle("alpha", true);
  for (std::size_t i = 0; i < p.phase.size(); ++i)
    if (!std::isfinite(p.phase[i]) || !std::isfinite(p.phi[i]) || !std::isfinite(p.theta[i]) ||
        !std::isfinite(p.alpha[i]))
      throw InputError(fmt::format("{}: data row {}: phase and angles must be finite", path,
                                   i + 1));
  return p;
}

io::SurfaceMesh to_surface_mesh(const WingMesh& m, const Pose& pose) {
  io::SurfaceMesh s;
  s.triangles = m.triangles;
  io::DataArray boundary{"boundary", 1, {}}, xw{"x_wing", 3, {}};
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    s.points.push_back(pose.to_global(m.points[i]));
    boundary.values.push_back(m.boundary[i]);
    for (int c = 0; c < 3; ++c) xw.values.push_back(m.points[i][c]);
  }
  s.point_data = {boundary, xw};
  return s;
}

}  // namespace flexfly::model
