#pragma once
#include <cstdint>
// From a validated case to the model layer's objects. Cross-key checks live here (a mean chord
// longer than the wing, an r2 outside what r1 allows, a time step longer than the run): they
// stop with the case's file, line and key before anything is computed.
#include <memory>

#include "flexfly/capture/morphing_wing.hpp"
#include "flexfly/io/case.hpp"
#include "flexfly/model/body.hpp"
#include "flexfly/model/kinematics.hpp"
#include "flexfly/model/planform.hpp"
#include "flexfly/quasisteady/blade_element.hpp"

namespace flexfly::cli {

model::Planform case_planform(const io::Case& c);
model::BodyModel case_body(const io::Case& c);
// Kinematics of the case; for a revolving case, at the angle of attack `aoa_deg` of the sweep.
model::KinematicsParams case_kinematics(const io::Case& c, double aoa_deg);
// The blade-element model's parameters ([quasisteady] and air.rho), for every case that flies
// quasi-steady wings.
quasisteady::QuasiSteadyParams case_quasisteady_params(const io::Case& c);
// The morphing wing named by morphing.file.
capture::MorphingWing case_morphing_wing(const io::Case& c);
// End time of the run (s): time.end, or the kinematics' natural end.
double case_end_time(const io::Case& c, const model::Kinematics& k);
// The most time steps a run may take (time.end / time.dt; free flight: wingbeats times steps
// per wingbeat): its samples are kept in memory.
inline constexpr std::int64_t kMaxSteps = 2'000'000;
// Steps of the run to `end` with time.dt, checked against kMaxSteps (InputError naming the keys).
std::int64_t case_step_count(const io::Case& c, double end);

}  // namespace flexfly::cli
