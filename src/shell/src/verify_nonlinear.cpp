// Geometrically nonlinear verification: the cantilever strip rolled up by an end moment and
// bent by an end shear force (Sze, Liu & Lo 2004, Finite Elem. Anal. Des. 40:1551-1569).
#include <cmath>
#include <numbers>

#include "flexfly/shell/loads.hpp"
#include "flexfly/shell/static_solver.hpp"
#include "flexfly/shell/verify.hpp"
#include "verify_common.hpp"

namespace flexfly::shell {
namespace {

const char* kSze = "Sze, Liu & Lo 2004, Finite Elem. Anal. Des. 40:1551-1569";

struct Strip {
  ShellModel model;
  int nx, ny;
  int tip(int j) const { return j * (nx + 1) + nx; }
};

// Strip L x 1, t = 0.1, E = 1.2e6, nu = 0, clamped at x = 0.
Strip make_strip(double len, int nx, int ny) {
  ShellMesh mesh = rectangle_mesh(len, 1.0, nx, ny);
  set_uniform(mesh, 0.1, Material::isotropic(1.2e6, 0.0, 1.0));
  Strip s{ShellModel(mesh), nx, ny};
  for (int j = 0; j <= ny; ++j) s.model.clamp(j * (nx + 1));
  return s;
}

// Mean tip displacement.
Vec3 tip_displacement(const Strip& s) {
  Vec3 u = Vec3::Zero();
  for (int j = 0; j <= s.ny; ++j) u += s.model.displacements()[s.tip(j)];
  return u / (s.ny + 1);
}

// Tip load shared by the tip nodes with trapezoidal weights (uniform along the width).
ShellLoads tip_load(const Strip& s, int dof, double total) {
  ShellLoads l;
  l.nodal = VecX::Zero(s.model.num_dofs());
  for (int j = 0; j <= s.ny; ++j)
    l.nodal(6 * s.tip(j) + dof) = total / s.ny * (j == 0 || j == s.ny ? 0.5 : 1.0);
  return l;
}

}  // namespace

std::vector<CheckResult> verify_large_deflection(const SuiteOptions& opt) {
  std::vector<CheckResult> rows;
  const double ei = 1.2e6 * 0.1 * 0.1 * 0.1 / 12;  // = 100
  {  // End moment: M_max = 2 pi E I / L rolls the strip into a full circle.
    const double len = 12;
    const int nx = opt.full ? 48 : 24, ny = 1;
    Strip s = make_strip(len, nx, ny);
    const double mmax = 2 * std::numbers::pi * ei / len;
    // Moment about -y: the strip curls up towards +z.
    const ShellLoads loads = tip_load(s, 4, -mmax);
    StaticOptions so;
    so.increments = opt.full ? 40 : 20;
    Vec3 half = Vec3::Zero();
    const StaticResult res = solve_static(s.model, loads, so, [&](double lambda) {
      if (std::abs(lambda - 0.5) < 1e-12) half = tip_displacement(s);
    });
    const Vec3 full_tip = tip_displacement(s) + Vec3(len, 0, 0);  // tip position from the root
    const std::string note = fmt::format("{} x {} cells, {} increments, {} Newton iterations",
                                         nx, ny, res.increments, res.iterations);
    rows.push_back(check_rel("shell.end_moment.half.minus_u", -half.x(), 12.00, 0.02, kSze,
                             "M = M_max / 2 (semicircle); " + note));
    rows.push_back(check_rel("shell.end_moment.half.w", half.z(), 7.639, 0.02, kSze,
                             "M = M_max / 2 (semicircle); exact 2 L / pi"));
    rows.push_back(check_max("shell.end_moment.full.tip_to_root", full_tip.norm() / len, 0.01,
                             "exact: M = 2 pi E I / L bends the strip into a full circle",
                             "distance of the tip from the root / L"));
    detail::maybe_write(opt, "end_moment", s.model);
  }
  {  // End shear P = 4 (P L^2 / E I = 4).
    const double len = 10;
    const int nx = opt.full ? 32 : 16, ny = 1;
    Strip s = make_strip(len, nx, ny);
    StaticOptions so;
    so.increments = opt.full ? 20 : 8;
    const StaticResult res = solve_static(s.model, tip_load(s, 2, 4.0), so);
    const Vec3 u = tip_displacement(s);
    const std::string note = fmt::format("{} x {} cells, {} increments, {} Newton iterations",
                                         nx, ny, res.increments, res.iterations);
    rows.push_back(check_rel("shell.end_shear.w", u.z(), 6.698, 0.02, kSze, "P = 4; " + note));
    rows.push_back(check_rel("shell.end_shear.minus_u", -u.x(), 3.286, 0.02, kSze, "P = 4"));
    detail::maybe_write(opt, "end_shear", s.model);
  }
  return rows;
}

}  // namespace flexfly::shell
