// Occlusion rows of `flexfly verify capture`: 2-D points removed at random with one marker
// hidden for a quarter cycle, and (full variant) markers hidden by the wing itself. The filled
// gaps are measured against the 3-D error of the complete 0.5 px recording.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "verify_parts.hpp"

namespace flexfly::capture::verify_parts {

// 20 % of the 2-D points removed, one marker hidden for a quarter cycle.
std::vector<CheckResult> gap_rows(const SynthOptions& noisy, const Run& complete) {
  SynthOptions gappy = noisy;
  gappy.drop_fraction = 0.2;
  gappy.hidden_point = 20;  // pt21: upper surface, 0.8 R, 90 % chord (large deformation)
  gappy.hidden_frames =
      static_cast<int>(std::ceil(gappy.fps / (4 * gappy.frequency)));  // a quarter cycle
  gappy.hidden_start = noisy.frames / 2 - gappy.hidden_frames / 2;
  const Run r = run_pipeline(gappy);
  const GapErrors g = gap_errors(r, &complete.fit.fitted);
  const double e_gap = std::sqrt(g.filled / g.n), e_fit_complete = std::sqrt(g.reference / g.n);
  const double e_complete = rms_point_error(complete.tri, complete.rec.truth, 4);
  const std::string note = fmt::format(
      "{} gaps ({} of them the hidden marker); gap RMS {:.4g} mm; complete-data 3-D RMS "
      "{:.4g} mm; complete-data fit at the gaps {:.4g} mm",
      g.n, gappy.hidden_frames, e_gap * 1e3, e_complete * 1e3, e_fit_complete * 1e3);
  return {
      check_max("capture.gaps.rms_over_complete_data_error", e_gap / e_complete, 2.0, kSrcGaps,
                note),
      check_max("capture.gaps.rms_over_complete_fit_error", e_gap / e_fit_complete, 2.0, kSrcGaps,
                "against the complete-data fit at the same points; " + note),
      check_max("capture.gaps.angle_error_deg", angle_errors(r).largest(), 1.0, kSrcAngles,
                "kinematic angles with the gaps"),
  };
}

// Occlusion by the wing itself (each marker hidden from the cameras on the other side of the
// wing), about a fifth of the 3-D positions missing in long stretches.
std::vector<CheckResult> surface_visibility_rows(const SynthOptions& noisy, const Run& complete) {
  SynthOptions vis = noisy;
  vis.surface_visibility = true;
  const Run r = run_pipeline(vis);
  const GapErrors g = gap_errors(r);
  const double e_complete = rms_point_error(complete.tri, complete.rec.truth, 4);
  const std::string note =
      fmt::format("{} of {} wing-marker positions missing", g.n,
                  r.tri.frames * static_cast<int>(r.rec.layout.markers.size()));
  const auto [derr, dmax] = deformation_errors(r);
  return {
      check_max("capture.surface_visibility.gap_rms_over_complete_data_error",
                std::sqrt(g.filled / std::max(g.n, 1)) / e_complete, 2.0, kSrcGaps, note),
      check_max("capture.surface_visibility.angle_error_deg", angle_errors(r).largest(), 1.0,
                kSrcAngles, note),
      check_max("capture.surface_visibility.deformation_error_over_max", derr / dmax, 0.10,
                kSrcDeformation, note),
  };
}

}  // namespace flexfly::capture::verify_parts
