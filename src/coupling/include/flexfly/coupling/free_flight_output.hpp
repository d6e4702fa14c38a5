#pragma once
// What a free flight writes, as observers of FreeFlight (core/simulation.hpp):
// free_flight_steps.csv (a row per step), free_flight_wingbeats.csv (a row per wingbeat: its
// kinematics and means) and vtk/free_flight.pvd (body and wings, ten frames per wingbeat).
#include <string>
#include <vector>

#include "flexfly/core/simulation.hpp"
#include "flexfly/coupling/free_flight.hpp"
#include "flexfly/io/csv.hpp"
#include "flexfly/io/vtk.hpp"
#include "flexfly/model/wing_mesh.hpp"

namespace flexfly::coupling {

class StepsCsv : public Observer<FreeFlight> {
public:
  explicit StepsCsv(const std::string& path);
  void begin(const FreeFlight& sim) override;
  void after_step(const FreeFlight& sim) override;
  void end(const FreeFlight&) override { csv_.close(); }

private:
  void write(const StepRecord& sr);
  io::CsvWriter csv_;
};

class WingbeatsCsv : public Observer<FreeFlight> {
public:
  explicit WingbeatsCsv(const std::string& path);
  void begin(const FreeFlight& sim) override;
  void after_step(const FreeFlight& sim) override;
  void end(const FreeFlight&) override { csv_.close(); }

private:
  void write(const WingbeatRecord& rec);
  io::CsvWriter csv_;
};

class FlightFrames : public Observer<FreeFlight> {
public:
  FlightFrames(std::string dir, const model::Planform& planform);
  void after_step(const FreeFlight& sim) override;
  void end(const FreeFlight& sim) override;

private:
  std::string dir_;
  model::WingMesh mesh_;
  io::PvdWriter pvd_;
};

// The three above, writing into `dir` (created).
Observers<FreeFlight> free_flight_observers(const std::string& dir, const model::Planform& planform);

// A CFD free flight (flight_cfd.hpp) also writes what a flapping-wing CFD run writes, from its
// flow: forces.csv (each wing's and the body's loads per step) and the flow and wing surfaces at
// `phases` (t/T of the first wingbeat's period: flow.pvd, surface_<wing>.pvd). Nothing for
// other aerodynamics.
Observers<FreeFlight> flight_cfd_observers(const std::string& dir, const std::vector<double>& phases);

}  // namespace flexfly::coupling
