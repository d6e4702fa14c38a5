// Timings of the overset layer: wing grid regeneration (flat and deformed), the search
// structures of one block, and one moving-grid assembly step. Run from the repository root
// (reads data/hawkmoth_wing.toml). Timings are printed, never tested.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "flexfly/overset/assembly.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/overset/hawkmoth.hpp"

using namespace flexfly;
using namespace flexfly::overset;

namespace {
const model::Planform& planform() {
  static const model::Planform p = hawkmoth_planform();
  return p;
}
Block wing_at(const WingGridGenerator& g, double angle) {
  Block w = g.generate();
  transform(w, revolving_wing_rotation(40 * kDeg, angle * kDeg), Vec3::Zero());
  return w;
}
}  // namespace

static void BM_WingGridFlat(benchmark::State& s) {
  const WingGridGenerator g(planform());
  for (auto _ : s) benchmark::DoNotOptimize(g.generate());
}
BENCHMARK(BM_WingGridFlat)->Unit(benchmark::kMillisecond);

static void BM_WingGridDeformed(benchmark::State& s) {
  const WingGridGenerator g(planform());
  const double R = planform().R();
  const MidSurface mid = [R](double x, double y) {
    return Vec3(x, y, 0.1 * R * std::pow(x / R, 2) + 0.02 * y);
  };
  for (auto _ : s) benchmark::DoNotOptimize(g.generate(mid));
}
BENCHMARK(BM_WingGridDeformed)->Unit(benchmark::kMillisecond);

// One step of a moving wing in a fixed background (default grids; background h = 0.1 c_m).
static void BM_MovingAssemblyStep(benchmark::State& s) {
  const WingGridGenerator g(planform());
  const double c_m = planform().mean_chord();
  const std::vector<Block> ends{wing_at(g, 0), wing_at(g, 10)};
  OversetAssembler a;
  a.set_block(0, ends[0]);
  a.set_block(1, make_background_grid(background_around(ends, 0.2 * c_m, 0.1 * c_m, 1.2,
                                                        10 * planform().R())));
  double angle = 0;
  for (auto _ : s) {
    angle = std::fmod(angle + 1, 10);
    a.set_block(0, wing_at(g, angle));
    benchmark::DoNotOptimize(a.assemble());
  }
  s.counters["background_cells"] = double(a.block(1).cells());
  s.counters["wing_cells"] = double(a.block(0).cells());
}
BENCHMARK(BM_MovingAssemblyStep)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
