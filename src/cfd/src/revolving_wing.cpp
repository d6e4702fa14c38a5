#include "flexfly/cfd/revolving_wing.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <fmt/format.h>

#include "flexfly/cfd/overset_flow.hpp"
#include "flexfly/cfd/wing_sections.hpp"
#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/fluid/forces.hpp"
#include "flexfly/fluid/output.hpp"
#include "flexfly/io/vtk.hpp"
#include "flexfly/overset/hawkmoth.hpp"

namespace flexfly::cfd {
namespace {

fluid::NodeBox to_fluid(const overset::Block& b, const Vec3& origin, double length) {
  fluid::NodeBox g;
  g.ni = b.ni - 1;
  g.nj = b.nj - 1;
  g.nk = b.nk - 1;
  g.x.reserve(b.x.size());
  for (const Vec3& p : b.x) g.x.push_back((p - origin) / length);
  return g;
}

// Phase average of the viscous shares: the series' averaging with C_v, C_h replaced by them.
ViscousShare viscous_average(const quasisteady::TimeSeries& series, const std::vector<ViscousShare>& viscous,
                             double from, double to) {
  quasisteady::TimeSeries v = series;
  for (std::size_t n = 0; n < v.samples.size(); ++n) {
    v.samples[n].cv = viscous[n].cv;
    v.samples[n].ch = viscous[n].ch;
  }
  const quasisteady::PhaseAverage a = quasisteady::phase_average(v, from, to);
  return {a.cv, a.ch};
}

}  // namespace

RevolvingGrid revolving_grid_level(const std::string& name) {
  // Each level refines the last by about 1.5 in every direction of the wing grid and of the
  // background's core; the first wall spacing keeps y+ below 1 at Re = 6,400.
  struct Level {
    const char* name;
    int around, normal, span, edge_cells;
    double first_spacing, background_spacing, background_ratio;
  };
  static constexpr Level levels[] = {{"coarse", 65, 33, 25, 8, 2e-3, 0.15, 1.3},
                                     {"medium", 97, 49, 37, 12, 1e-3, 0.1, 1.25},
                                     {"fine", 129, 65, 49, 16, 7e-4, 0.07, 1.2}};
  for (const Level& l : levels) {
    if (name != l.name) continue;
    RevolvingGrid g;
    g.wing.points_around = l.around;
    g.wing.points_normal = l.normal;
    g.wing.points_span = l.span;
    g.wing.edge_cells = l.edge_cells;
    g.wing.first_spacing = l.first_spacing;
    g.background_spacing = l.background_spacing;
    g.background_ratio = l.background_ratio;
    return g;
  }
  throw InputError(fmt::format("cfd: unknown grid level '{}' (expected coarse, medium or fine)", name));
}

Scales revolving_scales(const model::Planform& wing, const model::RevolvingParams& k, double rho, double nu) {
  Scales s;
  s.length = wing.mean_chord();
  s.velocity = k.omega * wing.R();
  s.density = rho;
  s.viscosity = nu;
  validate(s);
  return s;
}

overset::BackgroundSettings revolving_background(const overset::Block& wing_grid, const Vec3& pivot,
                                                 const RevolvingCfdSettings& s, double c, double R) {
  std::vector<overset::Block> covered{wing_grid};
  if (!s.rotating_background && !s.swept_core)
    throw InputError("cfd: a fixed background needs the swept core (the wing leaves a core that holds it only)");
  if (s.swept_core) {
    // The core holds the wing grid at every position it takes (every 5 deg, one turn at most):
    // ahead of it for a fixed background, behind it for one that turns with the wing, where
    // the wake of the earlier positions stays.
    const double swept = std::min(s.end_angle, 2 * M_PI);
    const double sense = s.rotating_background ? -1 : 1;
    for (double a = 0; a < swept + 0.1; a += 5 * M_PI / 180) {
      overset::Block p = wing_grid;
      const Mat3 turn = rot_z(sense * std::min(a, swept));
      for (Vec3& x : p.x) x = pivot + turn * (x - pivot);
      covered.push_back(std::move(p));
    }
  }
  overset::BackgroundSettings bg = overset::background_around(
      covered, s.grid.background_margin * c, s.grid.background_spacing * c, s.grid.background_ratio,
      s.grid.far_field * R);
  // The wake descends below the disc: a deeper core keeps more of it on uniform cells.
  bg.core_lo.z() -= s.grid.core_depth * R;
  return bg;
}

RevolvingCfdResult run_revolving_cfd(const model::Planform& wing, const model::RevolvingParams& kin, double rho,
                                     double nu, const RevolvingCfdSettings& s, const RevolvingStepCallback& on_step,
                                     const std::vector<quasisteady::Sample>& earlier,
                                     const std::vector<ViscousShare>& earlier_viscous) {
  using overset::FaceKind;
  const auto t_start = std::chrono::steady_clock::now();
  if (!(s.dt > 0)) throw InputError(fmt::format("cfd: time step must be > 0 (found {})", s.dt));
  if (!(s.dt_after >= 0)) throw InputError(fmt::format("cfd: later time step must be >= 0 (found {})", s.dt_after));
  if (!(s.end_angle > 0)) throw InputError(fmt::format("cfd: end angle must be > 0 (found {})", s.end_angle));
  const Scales sc = revolving_scales(wing, kin, rho, nu);
  const double c = sc.length;

  // Grids (metres, global, wing at revolution angle 0).
  const overset::WingGridGenerator gen(wing, s.grid.wing);
  overset::Block wb = gen.generate();
  overset::transform(wb, overset::revolving_wing_rotation(kin.aoa, 0), kin.pivot);
  const overset::Block bg =
      overset::make_background_grid(revolving_background(wb, kin.pivot, s, c, wing.R()));

  fluid::FluidSettings fs;
  fs.reynolds = sc.reynolds();
  fs.dt = s.dt;
  fs.beta = s.beta;
  fs.cfl = s.cfl;
  fs.max_subiterations = s.max_subiterations;
  fs.residual_drop = s.residual_drop;
  fs.residual_abs = 1e-12;
  fs.krylov_dim = s.krylov_dim;
  fs.coarse_levels = s.coarse_levels;
  fs.extrapolate = s.extrapolate;
  if (!s.output_dir.empty()) fs.failure_dir = s.output_dir;
  OversetFlowSettings os;
  os.reassemble = !s.rotating_background;
  os.implicit_coupling = s.implicit_coupling;
  os.assembly.interpolation = s.interpolation;
  os.assembly.overlap_layers = s.overlap_layers;
  OversetFlow flow(fs, os);
  const int w = flow.add_block(to_fluid(wb, kin.pivot, c), "wing",
                               {FaceKind::periodic, FaceKind::periodic, FaceKind::wall, FaceKind::overset,
                                FaceKind::overset, FaceKind::overset});
  flow.solver().set_periodic(w, 0);
  fluid::BoundaryCondition wall;
  wall.type = fluid::BcType::wall;
  flow.solver().set_bc(w, fluid::jmin, wall);
  const int b = flow.add_block(to_fluid(bg, kin.pivot, c), "background",
                               {FaceKind::farfield, FaceKind::farfield, FaceKind::farfield, FaceKind::farfield,
                                FaceKind::farfield, FaceKind::farfield});
  const bool rotating = s.rotating_background;
  flow.set_motion([&](double t, int block, const std::vector<Vec3>& ref, std::vector<Vec3>& cur) {
    if (block != w && !rotating) return;
    const Mat3 R = rot_z(model::revolving_angle(kin, t * sc.time()));
    for (std::size_t n = 0; n < ref.size(); ++n) cur[n] = R * ref[n];
  });
  flow.initialise([](const Vec3&) { return fluid::State{0, 0, 0, 0}; });
  if (!s.restart.empty()) {
    flow.read_checkpoint(s.restart);
    // Past the switch angle a restart goes on with the step that led to the checkpoint, as the
    // straight run would (the loop below then grows it on to dt_after as before).
    const double last = flow.solver().last_time_step();
    const double angle = model::revolving_angle(kin, flow.solver().time() * sc.time());
    if (s.dt_after > 0 && last > 0 && angle >= s.dt_after_angle - 1e-12) flow.solver().set_time_step(last);
  }

  RevolvingCfdResult res;
  res.wing_cells = flow.solver().block(w).interior_cells();
  res.background_cells = flow.solver().block(b).interior_cells();
  log::info("cfd: revolving wing, Re = {:.0f}, AoA {:.1f} deg; wing grid {} cells, background {} cells ({}); "
            "dt = {} c_m/U_ref, up to {} sub-iterations per step",
            fs.reynolds, kin.aoa * 180 / M_PI, res.wing_cells, res.background_cells,
            rotating ? (s.swept_core ? "turning with the wing, core holding the swept region" : "turning with the wing")
                     : "fixed, assembly every step", s.dt, s.max_subiterations);
  log::info("cfd: overset assembly: {}", flow.assembly().report.summary());

  const double omega = kin.omega;
  const double S2 = wing.S2(), S3 = wing.S3();
  ViscousShare viscous;  // of the last sample()
  auto sample = [&]() {
    quasisteady::Sample q;
    q.t = flow.solver().time() * sc.time();
    q.revolution_angle = model::revolving_angle(kin, q.t);
    const fluid::WallLoads L =
        fluid::wall_loads(flow.solver(), Vec3::Zero(), [&](int blk, fluid::BlockFace) { return blk == w; });
    q.force = L.force() * sc.force();
    q.torque_base = L.moment() * sc.moment();
    q.vertical_force = q.force.z();
    q.axis_torque = -q.torque_base.z();
    q.power_aero = L.power() * sc.power();
    q.cv = 2 * q.vertical_force / (rho * omega * omega * S2);
    q.ch = 2 * q.axis_torque / (rho * omega * omega * S3);
    viscous.cv = 2 * L.force_viscous.z() * sc.force() / (rho * omega * omega * S2);
    viscous.ch = 2 * -L.moment_viscous.z() * sc.moment() / (rho * omega * omega * S3);
    return q;
  };
  for (std::size_t n = 0; n < earlier.size(); ++n)
    if (earlier[n].t < flow.solver().time() * sc.time() - 1e-12 * sc.time()) {
      res.series.samples.push_back(earlier[n]);
      res.viscous.push_back(n < earlier_viscous.size() ? earlier_viscous[n] : ViscousShare{});
      res.subiterations.push_back(0);
      res.residual.push_back(0);
    }
  res.series.samples.push_back(sample());
  res.viscous.push_back(viscous);
  res.subiterations.push_back(0);
  res.residual.push_back(0);
  if (on_step) on_step(res.series.samples.back(), viscous, flow.solver().step_count(), 0, 0.0);

  std::optional<io::PvdWriter> pvd;
  if (!s.output_dir.empty() && !s.flow_vtk_angles.empty()) {
    std::filesystem::create_directories(std::filesystem::path(s.output_dir) / "flow");
    pvd.emplace((std::filesystem::path(s.output_dir) / "flow.pvd").string());
  }
  std::map<std::string, io::PvdWriter> section_pvds;
  std::size_t next_vtk = 0;
  std::vector<double> vtk_angles = s.flow_vtk_angles;
  std::sort(vtk_angles.begin(), vtk_angles.end());
  while (next_vtk < vtk_angles.size() && vtk_angles[next_vtk] < res.series.samples.back().revolution_angle)
    ++next_vtk;

  while (res.series.samples.back().revolution_angle < s.end_angle - 1e-12) {
    if (s.dt_after > 0 && res.series.samples.back().revolution_angle >= s.dt_after_angle - 1e-12) {
      // At most doubling per step keeps the BDF2 step ratio below its stability limit.
      const double now = flow.solver().settings().dt;
      const double next = s.dt_after > now ? std::min(s.dt_after, 2 * now) : s.dt_after;
      if (next != now) flow.solver().set_time_step(next);
    }
    const auto t_step = std::chrono::steady_clock::now();
    const fluid::StepReport rep = flow.step();
    res.step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_step).count();
    ++res.steps;
    res.series.samples.push_back(sample());
    res.viscous.push_back(viscous);
    res.subiterations.push_back(rep.subiterations);
    res.residual.push_back(rep.residual);
    const double angle = res.series.samples.back().revolution_angle;
    log::debug("cfd step {}: angle {:.2f} deg, {} sub-iterations, residual {:.3e} -> {:.3e}, C_v {:.3f}, C_h {:.3f}",
               rep.step, angle * 180 / M_PI, rep.subiterations, rep.residual0, rep.residual,
               res.series.samples.back().cv, res.series.samples.back().ch);
    if (pvd && next_vtk < vtk_angles.size() && angle >= vtk_angles[next_vtk]) {
      const std::string base = fmt::format("flow_{:04.0f}deg", angle * 180 / M_PI);
      const std::string vtm = fluid::write_vtk(flow.solver(), (std::filesystem::path(s.output_dir) / "flow").string(), base);
      pvd->add(res.series.samples.back().t, "flow/" + std::filesystem::path(vtm).filename().string());
      pvd->write();
      // Figs. 2.8-2.11: surface pressure, sections at 0.5 R and 0.8 R (span axis turned with the wing).
      const Vec3 span = rot_z(angle) * (overset::revolving_wing_rotation(kin.aoa, 0) * Vec3::UnitX());
      const auto files = write_wing_sections(flow.solver(), w, Vec3::Zero(), span, wing.R() / c, {0.5, 0.8},
                                             (std::filesystem::path(s.output_dir) / "flow").string(), base);
      // One time series per kind (surface.pvd, section_0.5R.pvd, ...) next to flow.pvd.
      for (const std::string& f : files) {
        const std::string kind = f.substr(base.size() + 1, f.size() - base.size() - 5);
        auto it = section_pvds.find(kind);
        if (it == section_pvds.end())
          it = section_pvds.emplace(kind, io::PvdWriter((std::filesystem::path(s.output_dir) / (kind + ".pvd")).string()))
                   .first;
        it->second.add(res.series.samples.back().t, "flow/" + f);
        it->second.write();
      }
      while (next_vtk < vtk_angles.size() && vtk_angles[next_vtk] <= angle) ++next_vtk;
    }
    if (!s.output_dir.empty() && s.checkpoint_steps > 0 && res.steps % s.checkpoint_steps == 0)
      flow.solver().write_checkpoint((std::filesystem::path(s.output_dir) / "checkpoint.chk").string());
    if (on_step) on_step(res.series.samples.back(), viscous, rep.step, rep.subiterations, rep.residual);
    if (s.stop && s.stop->load()) {
      res.stopped = true;
      break;
    }
  }
  if (!s.output_dir.empty())
    flow.solver().write_checkpoint((std::filesystem::path(s.output_dir) / "checkpoint.chk").string());

  // A phase is averaged only where the series covers all of it (a stopped run may not).
  const double first = res.series.samples.front().revolution_angle;
  const double reached = res.series.samples.back().revolution_angle + 1e-12;
  if (first <= 1e-12 && reached >= M_PI) {
    res.unsteady = quasisteady::phase_average(res.series, 0, M_PI);
    res.unsteady_viscous = viscous_average(res.series, res.viscous, 0, M_PI);
  }
  if (first <= 4 * M_PI && reached >= 6 * M_PI) {
    res.steady = quasisteady::phase_average(res.series, 4 * M_PI, 6 * M_PI);
    res.steady_viscous = viscous_average(res.series, res.viscous, 4 * M_PI, 6 * M_PI);
  }
  res.assemblies = flow.timings().assemblies;
  res.assembly_seconds = flow.timings().assembly_seconds;
  res.orphans = flow.assembly().report.total_orphans;
  res.assembly_summary = flow.assembly().report.summary();
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace flexfly::cfd
