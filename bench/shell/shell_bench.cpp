// Cost of one Newton iteration of the wing shell: assembly (internal force + consistent
// tangent with its geometric part + follower pressure), sparse LU factorisation (UMFPACK) and
// solve, for a wing mesh of about 500, 2,000 and 8,000 nodes. Run:
//   build-bench/bench/shell/shell_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <ctime>

#include "flexfly/model/planform_builders.hpp"
#include "flexfly/model/wing_mesh.hpp"
#include "flexfly/shell/corotational.hpp"
#include "flexfly/shell/loads.hpp"
#include "flexfly/shell/sparse_solver.hpp"

using namespace flexfly;
using namespace flexfly::shell;

namespace {

// Hawkmoth-sized beta-distribution planform (R = 48.8 mm, c_m = 18.6 mm, Table 4.1) meshed by
// model/, uniform membrane, clamped over the inner 5% of the span.
ShellModel wing_model(int span_intervals) {
  const model::Planform p =
      model::make_beta_planform({}, model::PlanformScale{0.0488, 0.0186});
  model::WingMeshOptions mo;
  mo.span_intervals = span_intervals;
  const model::WingMesh wm = model::mesh_planform(p, mo);
  ShellMesh mesh;
  mesh.nodes = wm.points;
  mesh.triangles = wm.triangles;
  set_uniform(mesh, 5e-5, Material::isotropic(5e9, 0.3, 1200));
  ShellModel m(mesh);
  for (int n = 0; n < m.num_nodes(); ++n)
    if (mesh.nodes[n].x() < 0.05 * 0.0488) m.clamp(n);
  return m;
}

// range(1) = 0: the consistent (unsymmetric) tangent with UMFPACK LU; 1: its symmetric part
// with CHOLMOD supernodal Cholesky (cheaper, but Newton loses its quadratic rate).
void newton_iteration(benchmark::State& state) {
  ShellModel m = wing_model(static_cast<int>(state.range(0)));
  const bool symmetric = state.range(1) == 1;
  ShellLoads loads;
  loads.pressure.assign(m.num_elements(), 1.0);
  SparseSolver solver(symmetric);
  VecX f, fext;
  SpMat k;
  // Phases timed in process CPU time: the build machine is shared, wall time is not ours.
  double t_asm = 0, t_fac = 0, t_sol = 0;
  auto cpu = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  for (auto _ : state) {
    const double t0 = cpu();
    m.internal_force(f, &k);
    fext = VecX::Zero(m.num_dofs());
    add_external_force(m, loads, 1.0, fext, &k);
    VecX r = fext - f;
    if (symmetric) k = 0.5 * (k + SpMat(k.transpose()));
    m.apply_constraints(k, &r);
    const double t1 = cpu();
    solver.factorize(k);
    const double t2 = cpu();
    const VecX dq = solver.solve(r);
    const double t3 = cpu();
    benchmark::DoNotOptimize(dq.data());
    t_asm += t1 - t0;
    t_fac += t2 - t1;
    t_sol += t3 - t2;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["nodes"] = m.num_nodes();
  state.counters["elements"] = m.num_elements();
  state.counters["assembly_cpu_s"] = t_asm / n;
  state.counters["factorize_cpu_s"] = t_fac / n;
  state.counters["solve_cpu_s"] = t_sol / n;
}

// One element's force and consistent tangent in a deformed, rotated state: range(0) = 0 with
// the analytic geometric stiffness, 1 with the central-difference one (cr_internal_force_fd).
void element_tangent(benchmark::State& state) {
  const std::array<Vec3, 3> x0 = {Vec3(0, 0, 0), Vec3(1e-3, 2e-4, 0), Vec3(3e-4, 8e-4, 0)};
  CrReference ref;
  ref.frame0 = element_frame(x0);
  Tri2 xy;
  for (int i = 0; i < 3; ++i) {
    ref.local0[i] = ref.frame0.transpose() * (x0[i] - (x0[0] + x0[1] + x0[2]) / 3);
    xy[i] = ref.local0[i].head<2>();
  }
  const Mat3 q = plane_stress_matrix(Material::isotropic(5e9, 0.3, 1200), 0.0);
  ref.stiffness = shell_stiffness(xy, 5e-5 * q, 5e-5 * 5e-5 * 5e-5 / 12 * q, 0.01);
  std::array<Vec3, 3> x = x0;
  x[1] += Vec3(1e-5, -2e-5, 1e-4);
  x[2] += Vec3(-2e-5, 1e-5, -5e-5);
  const std::array<Mat3, 3> r = {exp_so3(Vec3(0.1, -0.2, 0.05)), exp_so3(Vec3(-0.1, 0.3, 0.0)),
                                 exp_so3(Vec3(0.2, 0.1, -0.1))};
  Vec18 f;
  Mat18 k;
  const bool fd = state.range(0) == 1;
  for (auto _ : state) {
    if (fd)
      cr_internal_force_fd(ref, x, r, f, &k);
    else
      cr_internal_force(ref, x, r, f, &k);
    benchmark::DoNotOptimize(k.data());
  }
}

}  // namespace

BENCHMARK(element_tangent)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
// span_intervals 33, 66, 133: about 500, 2,000 and 8,000 nodes.
BENCHMARK(newton_iteration)
    ->ArgsProduct({{33, 66, 133}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
