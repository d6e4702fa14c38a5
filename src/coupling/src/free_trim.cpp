#include <fmt/format.h>

#include <numbers>

#include "flexfly/core/error.hpp"
#include "flexfly/core/log.hpp"
#include "flexfly/core/simulation.hpp"
#include "flexfly/coupling/free_flight.hpp"
#include "flexfly/coupling/pitch_stability.hpp"
#include "flexfly/coupling/wingbeat.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::coupling::detail {

// Free-flight trim (FreeFlightParams::free_trim): offsets (positional, feathering, stroke plane,
// frequency) to the tethered baseline.
Eigen::Vector4d free_trim_offsets(const FreeFlightParams& P, const model::Planform& planform) {
  if (P.free_trim_wingbeats < 3 || P.free_trim_iterations < 1)
    throw InputError(fmt::format("free flight: free_trim_wingbeats must be >= 3 and "
                                 "free_trim_iterations >= 1, found {} and {}",
                                 P.free_trim_wingbeats, P.free_trim_iterations));
  const LongitudinalModel lin = linearise_hover(P, planform);
  // The disturbance enters like a constant generalised acceleration: a model with B = [0; I].
  LongitudinalModel dist = lin;
  dist.B.setZero();
  dist.B.block<3, 3>(3, 0).setIdentity();
  const SampledModel sd = sample(dist, lin.period);
  const int nb = P.free_trim_wingbeats;
  // Beat means (X, Z in mm, pitch in deg: comparable sizes) for each unknown: initial
  // velocities u, w, q and the three disturbance accelerations.
  Eigen::MatrixXd H(3 * nb, 6);
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Vector4d d = Eigen::Vector4d::Zero();
    if (j < 3) x(3 + j) = 1; else d(j - 3) = 1;
    for (int b = 0; b < nb; ++b) {
      const Eigen::Matrix<double, 6, 1> mean = sd.Mbar * x + sd.Nbar * d;
      x = sd.Phi * x + sd.Gam * d;
      for (int k = 0; k < 3; ++k) H(3 * b + k, j) = mean(k) * (k < 2 ? 1e3 : 1 / kDeg);
    }
  }
  // Controls that cancel a disturbance: positional offset (pitch), stroke plane (X), frequency (Z).
  Eigen::Matrix3d Bc;
  Bc << lin.B.block<3, 1>(3, 0), lin.B.block<3, 1>(3, 2), lin.B.block<3, 1>(3, 3);
  Eigen::Vector4d offsets = Eigen::Vector4d::Zero();
  for (int it = 0; it < P.free_trim_iterations; ++it) {
    FreeFlightParams q = P;
    q.free_trim = false;
    q.controller = false;
    q.wingbeats = P.tethered_wingbeats + nb;
    q.open_loop_changes.assign(q.wingbeats, offsets);
    FreeFlight open_loop(q, planform);  // writes nothing
    run_simulation(open_loop, Observers<FreeFlight>{});
    const FreeFlightResult& r = open_loop.result();
    Eigen::VectorXd y(3 * nb);
    for (int b = 0; b < nb; ++b) {
      const WingbeatRecord& w = r.beats[P.tethered_wingbeats + b];
      y(3 * b) = (w.mean_com.x() - r.com0.x()) * 1e3;
      y(3 * b + 1) = (w.mean_com.z() - r.com0.z()) * 1e3;
      y(3 * b + 2) = (w.mean_thoracic_angle - r.thoracic0) / kDeg;
    }
    const Eigen::Matrix<double, 6, 1> fit = H.colPivHouseholderQr().solve(y);
    const Eigen::Vector3d c = Bc.fullPivLu().solve(-fit.tail<3>());
    if (!c.allFinite()) throw SolverError("free flight free trim: singular control matrix");
    offsets(0) += c(0);
    offsets(2) += c(1);
    offsets(3) += c(2);
    log::info("free trim {}: disturbance ({:.3f}, {:.3f}) m/s^2, {:.2f} rad/s^2; offsets "
              "positional {:.3f} deg, stroke plane {:.3f} deg, frequency {:.3f} Hz", it,
              fit(3), fit(4), fit(5), offsets(0) / kDeg, offsets(2) / kDeg, offsets(3));
  }
  return offsets;
}

}  // namespace flexfly::coupling::detail
