#pragma once
// Verification suite of the coupling layer (`flexfly verify coupling`): free
// flight of the hawkmoth body with quasi-steady aerodynamics and the PD controller.
#include <vector>

#include "flexfly/cfd/revolving_wing.hpp"
#include "flexfly/coupling/flight_cfd.hpp"
#include "flexfly/core/check.hpp"

namespace flexfly {

std::vector<CheckResult> verify_coupling(const SuiteOptions& options);

}  // namespace flexfly

namespace flexfly::coupling {

// The small grid of the quick fsi checks and of the coupled-run tests (wing grid 32 x 16 x 12
// cells, a coarse background, dt 0.1, 8 sub-iterations): they test the coupling, not the flow.
cfd::RevolvingCfdSettings fsi_check_grid();

// The coarse grids of the quick CFD free-flight checks and tests (wing grids 24 x 10 x 8 cells
// per wing, body 16 x 8 x 16, background spacing 0.6 c_m, 6 sub-iterations): they test the
// coupling, not the flow.
FlightCfdSettings flight_cfd_check_grid();

// `flexfly verify fsi`: the flexible revolving wing's coupling (transfer, deforming grid, the
// vacuum and the rigid limits).
std::vector<CheckResult> verify_fsi(const SuiteOptions& options);

// `flexfly verify freeflight`: the free flight's coupling with any aerodynamics (no air: free
// fall; the momentum balance of the body with quasi-steady and with CFD loads).
std::vector<CheckResult> verify_freeflight(const SuiteOptions& options);

}  // namespace flexfly::coupling
