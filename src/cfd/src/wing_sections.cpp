#include "flexfly/cfd/wing_sections.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "flexfly/fluid/forces.hpp"
#include "flexfly/fluid/output.hpp"
#include "flexfly/io/vtk.hpp"

namespace flexfly::cfd {

std::vector<std::string> write_wing_sections(const fluid::FluidSolver& solver, int wing_block,
                                             const Vec3& pivot, const Vec3& span_axis, double R,
                                             const std::vector<double>& stations, const std::string& dir,
                                             const std::string& base) {
  std::filesystem::create_directories(dir);
  const fluid::Block& b = solver.block(wing_block);
  std::vector<std::string> files;
  // Wall surface (jmin): one quadrilateral per wall face, the pressure of its cell and the
  // skin friction (the viscous force per unit area on the wall).
  {
    io::StructuredGrid g;
    g.ni = b.ni + 1;
    g.nj = 1;
    g.nk = b.nk + 1;
    for (int k = 0; k <= b.nk; ++k)
      for (int i = 0; i <= b.ni; ++i) g.points.push_back(b.x[b.node(i, 0, k)]);
    io::DataArray p{"pressure", 1, {}};
    io::DataArray tau{"wall_shear_stress", 3, {}};
    const fluid::WallTraction t = fluid::wall_traction(solver, wing_block, fluid::jmin);  // a1 = k, a2 = i
    for (int k = 0; k < b.nk; ++k)
      for (int i = 0; i < b.ni; ++i) {
        p.values.push_back(b.q[fluid::kP][b.cell(i, 0, k)]);
        for (int m = 0; m < 3; ++m) tau.values.push_back(t.viscous[std::size_t(i * t.n1 + k)][m]);
      }
    g.cell_data = {p, tau};
    files.push_back(base + "_surface.vts");
    io::write_vts((std::filesystem::path(dir) / files.back()).string(), g);
  }
  const Vec3 e = span_axis.normalized();
  for (double r : stations) {
    // The k-layer nearest r R, by the span coordinate of its wall cells' centres.
    int best = 0;
    double dist = 1e300;
    for (int k = 0; k < b.nk; ++k) {
      double s = 0;
      for (int i = 0; i < b.ni; ++i) s += (b.cell_centre(i, 0, k) - pivot).dot(e);
      s /= b.ni;
      if (std::abs(s - r * R) < dist) {
        dist = std::abs(s - r * R);
        best = k;
      }
    }
    io::StructuredGrid g;
    g.ni = b.ni + 1;
    g.nj = b.nj + 1;
    g.nk = 2;
    for (int k = best; k <= best + 1; ++k)
      for (int j = 0; j <= b.nj; ++j)
        for (int i = 0; i <= b.ni; ++i) g.points.push_back(b.x[b.node(i, j, k)]);
    io::DataArray p{"pressure", 1, {}}, w{"vorticity", 3, {}}, ws{"spanwise_vorticity", 1, {}};
    for (int j = 0; j < b.nj; ++j)
      for (int i = 0; i < b.ni; ++i) {
        p.values.push_back(b.q[fluid::kP][b.cell(i, j, best)]);
        const Mat3 G = fluid::cell_velocity_gradient(b, i, j, best);
        const Vec3 om(G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1));
        w.values.insert(w.values.end(), {om.x(), om.y(), om.z()});
        ws.values.push_back(om.dot(e));
      }
    g.cell_data = {p, w, ws};
    files.push_back(fmt::format("{}_section_{:g}R.vts", base, r));
    io::write_vts((std::filesystem::path(dir) / files.back()).string(), g);
  }
  return files;
}

}  // namespace flexfly::cfd
