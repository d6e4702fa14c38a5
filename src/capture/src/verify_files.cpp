// File rows of `flexfly verify capture`: every format written and read back bit for bit, and the
// column layout that DLTdv expects.
#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "flexfly/capture/dltdv_files.hpp"
#include "flexfly/capture/morphing_wing.hpp"
#include "verify_parts.hpp"

namespace flexfly::capture::verify_parts {
namespace {

const char* kSrcDltdv = "DLTdv 5 usage notes";

std::string read_first_line(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void dlt_coefficient_rows(const Run& r, const Scratch& s, std::vector<CheckResult>& rows) {
  const auto& cams = r.cameras;
  write_dlt_coefficients(s.file("coefficients.csv"), cams);
  const auto cams2 = read_dlt_coefficients(s.file("coefficients.csv"));
  bool ok = cams2.size() == cams.size();
  for (std::size_t c = 0; ok && c < cams.size(); ++c)
    for (int k = 0; k < 11; ++k) ok = ok && cams[c].L[k] == cams2[c].L[k];
  rows.push_back(check_min("capture.roundtrip.dlt_coefficients", ok, 1, kSrcDltdv,
                           "11 rows x 5 cameras, bit for bit"));
  int lines = 0;
  bool numeric_first = false;
  std::ifstream in(s.file("coefficients.csv"));
  for (std::string line; std::getline(in, line); ++lines)
    if (lines == 0)
      numeric_first = line.find_first_not_of("0123456789.-+eE,") == std::string::npos;
  rows.push_back(check_min("capture.layout.dlt_coefficients_11_rows_no_header",
                           lines == 11 && numeric_first, 1, kSrcDltdv,
                           fmt::format("{} lines, first line numeric: {}", lines, numeric_first)));
}

void xypts_rows(const Run& r, const Scratch& s, std::vector<CheckResult>& rows) {
  Tracks2D gappy2d = r.rec.tracks;
  gappy2d.uv[7] = kNaN;
  write_xypts(s.file("xypts.csv"), gappy2d);
  const Tracks2D back = read_xypts(s.file("xypts.csv"));
  bool ok = back.frames == gappy2d.frames && back.points == gappy2d.points &&
            back.cameras == gappy2d.cameras;
  for (std::size_t i = 0; ok && i < back.uv.size(); ++i) ok = same(back.uv[i], gappy2d.uv[i]);
  rows.push_back(
      check_min("capture.roundtrip.xypts", ok, 1, kSrcDltdv, "38 points x 5 cameras, NaN kept"));
  const std::string hx = read_first_line(s.file("xypts.csv"));
  rows.push_back(check_min(
      "capture.layout.xypts_header",
      hx.rfind("pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,pt1_cam3_X", 0) == 0 &&
          hx.find(",pt2_cam1_X,pt2_cam1_Y,") != std::string::npos,
      1, "DLTdv 5 usage notes; DLTdv8 xypts header", hx.substr(0, 60) + "..."));
}

void xyzpts_rows(const Run& r, const Scratch& s, std::vector<CheckResult>& rows) {
  write_xyzpts(s.file("xyzpts.csv"), r.tri);
  write_xyzres(s.file("xyzres.csv"), r.tri);
  Tracks3D t3 = read_xyzpts(s.file("xyzpts.csv"));
  read_xyzres(s.file("xyzres.csv"), t3);
  bool ok = t3.frames == r.tri.frames && t3.points == r.tri.points;
  for (int f = 0; ok && f < t3.frames; ++f)
    for (int p = 0; p < t3.points; ++p)
      for (int k = 0; k < 3; ++k)
        ok = ok && same(t3.at(f, p)(k), r.tri.at(f, p)(k)) &&
             same(t3.residual[t3.index(f, p)], r.tri.residual[r.tri.index(f, p)]);
  rows.push_back(check_min("capture.roundtrip.xyzpts_xyzres", ok, 1, kSrcDltdv, "bit for bit"));
  const std::string h3 = read_first_line(s.file("xyzpts.csv")),
                    hr = read_first_line(s.file("xyzres.csv"));
  rows.push_back(check_min("capture.layout.xyzpts_xyzres_header",
                           h3.rfind("pt1_X,pt1_Y,pt1_Z,pt2_X,", 0) == 0 &&
                               hr.rfind("pt1_dltres,pt2_dltres,", 0) == 0,
                           1, "DLTdv 5 usage notes; DLTdv8 output",
                           h3.substr(0, 30) + " | " + hr.substr(0, 30)));
}

CheckResult frame_and_layout_row(const Run& r, const Scratch& s) {
  write_frame_points(s.file("frame.csv"), r.rec.frame_points);
  const auto fp = read_frame_points(s.file("frame.csv"));
  bool ok = fp.size() == r.rec.frame_points.size();
  for (std::size_t i = 0; ok && i < fp.size(); ++i) ok = fp[i] == r.rec.frame_points[i];
  write_marker_layout(s.file("layout.csv"), r.rec.layout);
  const MarkerLayout lay = read_marker_layout(s.file("layout.csv"));
  const auto& markers = r.rec.layout.markers;
  ok = ok && lay.markers.size() == markers.size();
  for (std::size_t i = 0; ok && i < lay.markers.size(); ++i)
    ok = lay.markers[i].position == markers[i].position &&
         lay.markers[i].point == markers[i].point &&
         lay.markers[i].frame_marker == markers[i].frame_marker &&
         lay.markers[i].surface == markers[i].surface;
  return check_min("capture.roundtrip.frame_and_layout", ok, 1, kSrcSynth,
                   "calibration frame and marker layout, bit for bit");
}

CheckResult morphing_wing_row(const Run& r, const Scratch& s) {
  const MorphingWing mw = morphing_wing(r.fit);
  write_morphing_wing(s.file("morphing_wing.toml"), mw);
  const MorphingWing mw2 = read_morphing_wing(s.file("morphing_wing.toml"));
  double dev = 0;
  for (int f = 0; f < r.fit.frames; f += 3) {
    const double t = r.fit.time[f];
    dev = std::max(dev, (mw.stroke_to_wing_rotation(t) - mw2.stroke_to_wing_rotation(t))
                            .cwiseAbs()
                            .maxCoeff());
    for (const auto& m : r.rec.layout.markers)
      dev = std::max(dev, (mw.displacement(m.position.x(), m.position.y(), t) -
                           mw2.displacement(m.position.x(), m.position.y(), t))
                              .cwiseAbs()
                              .maxCoeff());
  }
  const bool exact = mw2.deformation.coefficients == mw.deformation.coefficients &&
                     mw2.frequency == mw.frequency && mw2.stroke_plane == mw.stroke_plane &&
                     mw2.positional.a == mw.positional.a && mw2.feathering.b == mw.feathering.b;
  return check_min("capture.roundtrip.morphing_wing_toml", exact && dev == 0, 1, kSrcSynth,
                   fmt::format("coefficients bit for bit; largest difference of evaluated "
                               "motion {:.3g}",
                               dev));
}

}  // namespace

std::vector<CheckResult> file_rows(const Run& complete, const Scratch& scratch) {
  std::vector<CheckResult> rows;
  dlt_coefficient_rows(complete, scratch, rows);
  xypts_rows(complete, scratch, rows);
  xyzpts_rows(complete, scratch, rows);
  rows.push_back(frame_and_layout_row(complete, scratch));
  rows.push_back(morphing_wing_row(complete, scratch));
  return rows;
}

}  // namespace flexfly::capture::verify_parts
