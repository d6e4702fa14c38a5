#pragma once
// Verification suite of the beam solver (`flexfly verify beam`): large-rotation statics,
// natural frequencies, conservation in free flight, and the rigid hawkmoth body. Quick variant
// when options.full is false.
#include <vector>

#include "flexfly/core/check.hpp"

namespace flexfly {

std::vector<CheckResult> verify_beam(const SuiteOptions& options);

namespace beam {
// The parts, one per check, so that tests can run them one by one.
std::vector<CheckResult> verify_circle(bool full);
std::vector<CheckResult> verify_bend45(bool full);
std::vector<CheckResult> verify_frequencies(bool full);
std::vector<CheckResult> verify_free_flight(bool full);
std::vector<CheckResult> verify_rigid_hawkmoth(bool full);
}  // namespace beam

}  // namespace flexfly
