#include "verify_suites.hpp"

// Each module's suite is compiled in when the module exists (see CMakeLists.txt).
#ifdef FLEXFLY_HAVE_MODEL_SUITE
#include "flexfly/model/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_QUASISTEADY_SUITE
#include "flexfly/quasisteady/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_FLUID_SUITE
#include "flexfly/fluid/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_OVERSET_SUITE
#include "flexfly/overset/verify.hpp"
#include "flexfly/cfd/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_SHELL_SUITE
#include "flexfly/shell/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_BEAM_SUITE
#include "flexfly/beam/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_CAPTURE_SUITE
#include "flexfly/capture/verify.hpp"
#endif
#ifdef FLEXFLY_HAVE_COUPLING_SUITE
#include "flexfly/coupling/verify.hpp"
#endif

namespace flexfly::cli {

std::vector<Suite> verification_suites() {
  std::vector<Suite> s;
#ifdef FLEXFLY_HAVE_MODEL_SUITE
  s.push_back({"model", "wing planforms, area moments, body inertia, kinematics", model::verify_model});
#endif
#ifdef FLEXFLY_HAVE_QUASISTEADY_SUITE
  s.push_back({"quasisteady", "blade-element quasi-steady aerodynamics", quasisteady::verify_quasisteady});
#endif
#ifdef FLEXFLY_HAVE_FLUID_SUITE
  s.push_back({"fluid", "artificial-compressibility Navier-Stokes solver", fluid::verify_fluid});
#endif
#ifdef FLEXFLY_HAVE_OVERSET_SUITE
  // The grid checks of overset/ and the flow checks of the fortified coupling (cfd/).
  s.push_back({"overset", "wing and background grids, overset assembly, flow on overset grids",
               [](const SuiteOptions& o) {
                 auto rows = verify_overset(o);
                 for (auto& r : cfd::verify_overset_flow(o)) rows.push_back(std::move(r));
                 return rows;
               }});
  s.push_back({"flapping", "flapping and morphing wings in the CFD: wall velocity, GCL, mirror symmetry",
               cfd::verify_flapping});
#endif
#ifdef FLEXFLY_HAVE_SHELL_SUITE
  s.push_back({"shell", "AT/DKT wing shell finite elements", verify_shell});
#endif
#ifdef FLEXFLY_HAVE_BEAM_SUITE
  s.push_back({"beam", "large-rotation body beam and free-body dynamics", verify_beam});
#endif
#ifdef FLEXFLY_HAVE_CAPTURE_SUITE
  s.push_back({"capture", "DLT calibration, triangulation, space-time fit", capture::verify_capture});
#endif
#ifdef FLEXFLY_HAVE_COUPLING_SUITE
  s.push_back({"coupling", "coupled cases: free flight with the PD controller", verify_coupling});
  s.push_back({"freeflight", "free flight coupling: free fall without air, the body's momentum balance (quasi-steady, CFD)",
               coupling::verify_freeflight});
  s.push_back({"fsi", "flexible revolving wing: load transfer, deforming grid, vacuum and rigid limits",
               coupling::verify_fsi});
#endif
  return s;
}

}  // namespace flexfly::cli
