#pragma once
// Verification suite of the coupling layer (`flexfly verify coupling`): free
// flight of the hawkmoth body with quasi-steady aerodynamics and the PD controller.
#include <vector>

#include "flexfly/core/check.hpp"

namespace flexfly {

std::vector<CheckResult> verify_coupling(const SuiteOptions& options);

}  // namespace flexfly
