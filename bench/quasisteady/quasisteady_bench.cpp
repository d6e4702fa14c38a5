// Timings of the pieces a quasi-steady run is made of. Run from the repository root (reads
// data/hawkmoth_wing.toml). Timings are printed, never tested.
#include <benchmark/benchmark.h>

#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform_builders.hpp"
#include "flexfly/model/wing_mesh.hpp"
#include "flexfly/quasisteady/simulate.hpp"

using namespace flexfly;

namespace {
const model::Planform& hawkmoth() {
  static const model::Planform p = model::make_fourier_planform(
      model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2"), {0.0505, 0.0183});
  return p;
}
}  // namespace

static void BM_FourierPlanform(benchmark::State& s) {
  const auto f = model::read_fourier_outline("data/hawkmoth_wing.toml", "hawkmoth2");
  for (auto _ : s) benchmark::DoNotOptimize(model::make_fourier_planform(f, {0.0505, 0.0183}));
}
BENCHMARK(BM_FourierPlanform)->Unit(benchmark::kMillisecond);

static void BM_WingMesh(benchmark::State& s) {
  model::WingMeshOptions o;
  o.span_intervals = static_cast<int>(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(model::mesh_planform(hawkmoth(), o));
}
BENCHMARK(BM_WingMesh)->Arg(40)->Arg(160)->Unit(benchmark::kMillisecond);

static void BM_FlappingPose(benchmark::State& s) {
  const auto k = model::make_kinematics(
      model::harmonic_flapping(26, 1.71, 0.42, M_PI / 2, -0.87));
  double t = 0;
  for (auto _ : s) benchmark::DoNotOptimize(k->pose(t += 1e-5));
}
BENCHMARK(BM_FlappingPose);

static void BM_BladeElementLoads(benchmark::State& s) {
  quasisteady::QuasiSteadyParams q;
  q.strips = static_cast<int>(s.range(0));
  const quasisteady::BladeElementModel be(hawkmoth(), q);
  const auto k = model::make_kinematics(
      model::harmonic_flapping(26, 1.71, 0.42, M_PI / 2, -0.87));
  const Pose p = k->pose(0.01);
  for (auto _ : s) benchmark::DoNotOptimize(be.loads(p));
}
BENCHMARK(BM_BladeElementLoads)->Arg(40)->Arg(200);

static void BM_RevolvingRun(benchmark::State& s) {
  const quasisteady::BladeElementModel be(hawkmoth(), {});
  model::RevolvingParams rp;
  const auto k = model::make_kinematics(rp);
  const auto times = time_grid(0, k->end_time(), 20000);
  for (auto _ : s) benchmark::DoNotOptimize(quasisteady::simulate(*k, be, times, {rp.omega}));
}
BENCHMARK(BM_RevolvingRun)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
