#include "flexfly/coupling/flight_aerodynamics.hpp"

namespace flexfly::coupling {

QuasiSteadyFlight::QuasiSteadyFlight(const model::Planform& planform, const quasisteady::QuasiSteadyParams& params)
    : qs_(planform, params) {}

FlightAeroLoads QuasiSteadyFlight::loads(const FlightStep& step) {
  FlightAeroLoads out;
  for (std::size_t side = 0; side < 2; ++side) {
    const quasisteady::WingLoads l = qs_.loads(step.wings[side].pose);
    out.wings[side].force = l.force;
    out.wings[side].moment = l.torque_base;
  }
  return out;
}

FlightAeroLoads NoAerodynamics::loads(const FlightStep&) { return {}; }  // zero wing loads, no body loads

}  // namespace flexfly::coupling
