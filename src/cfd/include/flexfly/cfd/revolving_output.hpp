#pragma once
// What a revolving-wing CFD run writes, as observers of RevolvingWingCfd (core/simulation.hpp):
// forces.csv rows, the flow and the wing's surface and sections at given angles, checkpoints.
// forces.csv is also read back here: a restart continues the rows of the run it continues.
#include <map>
#include <string>
#include <vector>

#include "flexfly/cfd/revolving_wing.hpp"
#include "flexfly/core/simulation.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/io/vtk.hpp"

namespace flexfly::cfd {

using RevolvingObserver = Observer<RevolvingWingCfd>;

// forces.csv: one row per sample (time s, angle deg, force N, torque N m, power W, C_v, C_h and
// their viscous shares, sub-iterations, residual).
std::vector<std::string> forces_columns();
std::vector<double> forces_row(const RevolvingSample& s);

// The rows that the run of `checkpoint` wrote before it (forces.csv in the checkpoint's folder;
// none when there is no such file). The viscous shares are NaN in files without those columns.
std::vector<RevolvingSample> read_earlier_samples(const std::string& checkpoint);

// Writes `earlier` (the rows of the run a restart continues), then every sample later than them.
// The rows grow in forces.csv.part (each one flushed) and become forces.csv at the end.
class ForcesCsv : public RevolvingObserver {
public:
  ForcesCsv(const std::string& path, std::vector<RevolvingSample> earlier);
  void begin(const RevolvingWingCfd& sim) override;
  void after_step(const RevolvingWingCfd& sim) override;
  void end(const RevolvingWingCfd&) override { csv_.close(); }

private:
  bool is_new(const RevolvingSample& s) const;
  io::CsvWriter csv_;
  std::vector<RevolvingSample> earlier_;
};

// The flow (flow.pvd, every block), the wing's surface pressure and the chordwise sections at
// 0.5 R and 0.8 R (Figs. 2.8-2.11; surface.pvd, section_0.5R.pvd, ...) at the first step at or
// past each of `angles` (rad) still ahead of the run.
class FlowSnapshots : public RevolvingObserver {
public:
  FlowSnapshots(std::string dir, std::vector<double> angles);
  void begin(const RevolvingWingCfd& sim) override;
  void after_step(const RevolvingWingCfd& sim) override;

private:
  void write(const RevolvingWingCfd& sim);
  void add_to_series(const std::string& kind, double t, const std::string& file);
  std::string dir_;
  std::vector<double> angles_;
  std::size_t next_ = 0;
  io::PvdWriter flow_pvd_;
  std::map<std::string, io::PvdWriter> series_;
};

// The fluid state to continue from: every `every` steps (0: never) and at the end of the run.
class Checkpoints : public RevolvingObserver {
public:
  Checkpoints(std::string path, int every) : path_(std::move(path)), every_(every) {}
  void after_step(const RevolvingWingCfd& sim) override;
  void end(const RevolvingWingCfd& sim) override;

private:
  std::string path_;
  int every_;
};

}  // namespace flexfly::cfd
