#include "flexfly/fluid/output.hpp"

#include <filesystem>
#include <fmt/format.h>

#include "flexfly/io/vtk.hpp"

namespace flexfly::fluid {

Mat3 cell_velocity_gradient(const Block& b, int i, int j, int k) {
  const std::size_t c = b.cell(i, j, k);
  Mat3 G = Mat3::Zero();
  for (int d = 0; d < 3; ++d) {
    const std::size_t up = c + std::size_t(b.stride(d)), dn = c - std::size_t(b.stride(d));
    const Vec3 s_lo(b.sx[d][c], b.sy[d][c], b.sz[d][c]);
    const Vec3 s_hi(b.sx[d][up], b.sy[d][up], b.sz[d][up]);
    const Vec3 u0 = velocity(b.q, c);
    const Vec3 u_hi = 0.5 * (u0 + velocity(b.q, up));
    const Vec3 u_lo = 0.5 * (u0 + velocity(b.q, dn));
    G += u_hi * s_hi.transpose() - u_lo * s_lo.transpose();
  }
  return G / b.vol[c];
}

std::string write_vtk(const FluidSolver& solver, const std::string& dir, const std::string& base) {
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> entries;
  for (const Block& b : solver.blocks()) {
    io::StructuredGrid g;
    g.ni = b.ni + 1;
    g.nj = b.nj + 1;
    g.nk = b.nk + 1;
    for (int k = 0; k <= b.nk; ++k)
      for (int j = 0; j <= b.nj; ++j)
        for (int i = 0; i <= b.ni; ++i) g.points.push_back(b.x[b.node(i, j, k)]);
    io::DataArray vel{"velocity", 3, {}}, pres{"pressure", 1, {}}, vort{"vorticity", 3, {}}, q{"Q", 1, {}};
    for (int k = 0; k < b.nk; ++k)
      for (int j = 0; j < b.nj; ++j)
        for (int i = 0; i < b.ni; ++i) {
          const std::size_t c = b.cell(i, j, k);
          const Vec3 u = velocity(b.q, c);
          vel.values.insert(vel.values.end(), {u.x(), u.y(), u.z()});
          pres.values.push_back(b.q[kP][c]);
          const Mat3 G = cell_velocity_gradient(b, i, j, k);
          vort.values.insert(vort.values.end(), {G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1)});
          const Mat3 S = 0.5 * (G + G.transpose()), W = 0.5 * (G - G.transpose());
          q.values.push_back(0.5 * (W.squaredNorm() - S.squaredNorm()));
        }
    g.cell_data = {vel, pres, vort, q};
    const std::string file = fmt::format("{}_{}.vts", base, b.name);
    io::write_vts((std::filesystem::path(dir) / file).string(), g);
    entries.emplace_back(b.name, file);
  }
  const std::string vtm = (std::filesystem::path(dir) / (base + ".vtm")).string();
  io::write_vtm(vtm, entries);
  return vtm;
}

}  // namespace flexfly::fluid
