// Verification of the wing structural model built from a planform: the virtual bending test of
// Combes & Daniel (2003a) on plates of known EI, the wing's mass from the assembled mass
// matrices, and the anisotropy a wing without veins shows (none).
#include <fmt/format.h>

#include <cmath>

#include "flexfly/core/check.hpp"
#include "flexfly/core/paths.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/shell/loads.hpp"
#include "flexfly/shell/static_solver.hpp"
#include "flexfly/shell/verify.hpp"
#include "flexfly/shell/wing_zones.hpp"
#include "verify_common.hpp"

namespace flexfly::shell {
namespace {

// Combes & Daniel 2003a, J. Exp. Biol. 206:2979-2987. Eq. 1: EI = F L^3 / (3 delta). p. 2985,
// on a finite-element model plate of known EI with point forces at the free end: "Equation 1
// slightly overestimates flexural stiffness (by up to 12%) when the plate is longer than it is
// wide ... and underestimates flexural stiffness (by up to 80%) when plates are wider than
// they are long". Abstract: "In all species tested, spanwise flexural stiffness is 1-2 orders
// of magnitude larger than chordwise flexural stiffness. A finite element model of an insect
// wing demonstrates that leading edge veins are crucial in generating this ... anisotropy."
const char* kCombes = "Combes & Daniel 2003a, J. Exp. Biol. 206:2979-2987";

// Manduca's aspect R / c_m (thesis Table 4.1: 48.8 mm / 18.6 mm): the shape of the spanwise
// test; its inverse is the shape of the chordwise one.
constexpr double kAspect = 48.8 / 18.6;

// EI from Eq. 1 over the plate's beam value E w t^3 / 12: a plate of length `len` (clamped
// edge x = 0) and width `width`, a point force at the middle of the free edge, delta the
// deflection under the force (linear analysis).
double eq1_over_beam(double len, double width, int nx, int ny) {
  const double e = 1e9, nu = 0.3, t = 1e-4, force = 1e-6;
  ShellMesh mesh = rectangle_mesh(len, width, nx, ny);
  set_uniform(mesh, t, Material::isotropic(e, nu, 1000));
  ModelOptions lin;
  lin.nonlinear = false;
  ShellModel m(mesh, lin);
  for (int n = 0; n < m.num_nodes(); ++n)
    if (mesh.nodes[n].x() < 1e-12 * len) m.clamp(n);
  const int tip = detail::node_near(mesh, Vec3(len, 0.5 * width, 0));
  ShellLoads l;
  l.nodal = VecX::Zero(m.num_dofs());
  l.nodal(6 * tip + 2) = force;
  solve_static(m, l);
  const double delta = m.displacements()[tip].z();
  return force * len * len * len / (3 * delta) / (e * width * t * t * t / 12);
}

// Hawkmoth forewing outline (data/hawkmoth_wing.toml, "hawkmoth1") scaled to Table 4.1.
model::Planform hawkmoth_forewing() {
  const auto f = model::read_fourier_outline(source_path("data/hawkmoth_wing.toml"), "hawkmoth1");
  return model::make_fourier_planform(f, model::PlanformScale{0.0488, 0.0186}, 4096);
}

// Total translational mass of the assembled mass matrix: 1^T M_xx 1.
double assembled_mass(const ShellMesh& mesh, MassKind kind) {
  ModelOptions o;
  o.nonlinear = false;
  o.mass = kind;
  const ShellModel m(mesh, o);
  const SpMat mm = m.mass_matrix();
  double s = 0;
  for (int k = 0; k < mm.outerSize(); ++k)
    for (SpMat::InnerIterator it(mm, k); it; ++it)
      if (it.row() % 6 == 0 && it.col() % 6 == 0) s += it.value();
  return s;
}

}  // namespace

std::vector<CheckResult> verify_wing_structure(const SuiteOptions& opt) {
  std::vector<CheckResult> rows;
  {  // Eq. 1 on plates of Manduca's two test shapes.
    const int n = opt.full ? 2 : 1;
    const double w = 0.01;
    const double lng = eq1_over_beam(kAspect * w, w, 24 * n, 10 * n);
    const double wide = eq1_over_beam(w / kAspect, w, 8 * n, 20 * n);
    rows.push_back(check_abs(
        "shell.wing.eq1_plate.longer_than_wide", lng, 1.06, 0.06,
        fmt::format("{}, p. 2985: Eq. 1 overestimates EI by 0 to 12% on plates longer than wide",
                    kCombes),
        fmt::format("EI(Eq. 1) / (E w t^3/12), L/w = {:.3f}, nu = 0.3, force at mid free edge, "
                    "{}x{} cells; pass = within [1, 1.12]",
                    kAspect, 24 * n, 10 * n)));
    rows.push_back(check_abs(
        "shell.wing.eq1_plate.wider_than_long", wide, 0.6, 0.4,
        fmt::format("{}, p. 2985: Eq. 1 underestimates EI by up to 80% on plates wider than long",
                    kCombes),
        fmt::format("EI(Eq. 1) / (E w t^3/12), L/w = {:.3f}, nu = 0.3, {}x{} cells; pass = "
                    "within [0.2, 1]",
                    1 / kAspect, 8 * n, 20 * n)));
  }

  const model::Planform p = hawkmoth_forewing();
  // A wing of one isotropic cuticle, uniform thickness (no veins). The modulus and thickness
  // scale out of both quantities checked (the ratio of two linear tests; the mass, fixed by
  // the density), so they are placeholders of the right order, not data. The anisotropy of a
  // vein-zoned wing is not a row: its value depends on the zoning, which we could not take from
  // published Manduca data (docs/shell.md, section 8).
  ZonedWingOptions uo;
  uo.mesh.span_intervals = opt.full ? 48 : 24;
  uo.modulus = 1e9;
  uo.membrane_thickness = 1e-5;
  uo.vein_band = 0;
  uo.vein_thickness_factor = 1;
  const ZonedWing uw = build_zoned_wing(p, uo);
  const std::string mesh_note = fmt::format(
      "hawkmoth1 forewing scaled to R = 48.8 mm, c_m = 18.6 mm, {} elements", uw.mesh.triangles.size());
  rows.push_back(check_rel("shell.wing.mass.consistent", assembled_mass(uw.mesh, MassKind::consistent),
                           35e-6, 1e-10, "thesis Table 4.1 (35 mg per wing)",
                           "1^T M_xx 1 of the assembled consistent mass matrix, kg; " + mesh_note));
  rows.push_back(check_rel("shell.wing.mass.lumped", assembled_mass(uw.mesh, MassKind::lumped),
                           35e-6, 1e-10, "thesis Table 4.1 (35 mg per wing)",
                           "same, lumped mass matrix, kg"));
  rows.push_back(check_max(
      "shell.wing.anisotropy.uniform_plate", uw.test.spanwise_ei / uw.test.chordwise_ei, 10,
      fmt::format("{}, abstract: spanwise EI 1-2 orders above chordwise in all 16 species; "
                  "leading-edge veins crucial for it",
                  kCombes),
      "EI_span / EI_chord of the virtual tests on the wing without veins (uniform isotropic "
      "plate): must stay below the published range (< 10); " + mesh_note));
  return rows;
}

}  // namespace flexfly::shell
