// Bad-input rows of `flexfly verify capture`: broken files are rejected before computing, with
// the file and the column or camera named.
#include <functional>

#include "flexfly/capture/dltdv_files.hpp"
#include "flexfly/capture/pipeline.hpp"
#include "flexfly/core/error.hpp"
#include "verify_parts.hpp"

namespace flexfly::capture::verify_parts {
namespace {

const char* kSrcBadInput =
    "requirement: bad input rejected before computing, naming the file and the column or camera";

// A bad input must raise InputError whose message names every string of `must_name`.
CheckResult bad_input(const std::string& name, const std::function<void()>& f,
                      const std::vector<std::string>& must_name) {
  double ok = 0;
  std::string note;
  try {
    f();
    note = "no error raised";
  } catch (const InputError& e) {
    note = e.what();
    ok = 1;
    for (const auto& s : must_name)
      if (note.find(s) == std::string::npos) ok = 0;
  } catch (const std::exception& e) {
    note = std::string("wrong error type: ") + e.what();
  }
  return check_min("capture.bad_input." + name, ok, 1, kSrcBadInput, note);
}

// Calibration from a frame file and an xypts file written from `frame` and `pixels`.
CheckResult bad_calibration(const std::string& name, const Scratch& s,
                            const std::string& frame_file, const std::vector<Vec3>& frame,
                            const std::string& xypts_file, const Tracks2D& pixels,
                            const std::vector<std::string>& must_name) {
  write_frame_points(s.file(frame_file), frame);
  write_xypts(s.file(xypts_file), pixels);
  return bad_input(
      name, [&] { calibrate_files({s.file(frame_file), s.file(xypts_file), 0, ""}, {}); },
      must_name);
}

void calibration_rows(const Run& r, const Scratch& s, std::vector<CheckResult>& rows) {
  // Camera 3 sees only 5 of the 8 calibration points.
  Tracks2D few = r.rec.calibration;
  for (int p = 0; p < 3; ++p) few.set(0, p, 2, Vec2(kNaN, kNaN));
  rows.push_back(bad_calibration("fewer_than_6_points", s, "cal_frame.csv", r.rec.frame_points,
                                 "cal_few_xypts.csv", few, {"cal_few_xypts.csv", "cam3"}));
  std::vector<Vec3> flat = r.rec.frame_points;
  for (auto& p : flat) p.z() = 0.01;
  rows.push_back(bad_calibration("coplanar_points", s, "cal_flat_frame.csv", flat,
                                 "cal_xypts.csv", r.rec.calibration,
                                 {"cal_flat_frame.csv", "coplanar"}));
}

// Reads coefficients.csv and xyzpts.csv that file_rows wrote.
void track_rows(const Run& r, const Scratch& s, std::vector<CheckResult>& rows) {
  // xypts of 4 cameras with coefficients of 5.
  Tracks2D four(r.rec.tracks.frames, r.rec.tracks.points, 4);
  for (int f = 0; f < four.frames; ++f)
    for (int p = 0; p < four.points; ++p)
      for (int c = 0; c < 4; ++c) four.set(f, p, c, r.rec.tracks.get(f, p, c));
  write_xypts(s.file("four_xypts.csv"), four);
  rows.push_back(bad_input(
      "camera_missing",
      [&] { triangulate_files(s.file("coefficients.csv"), s.file("four_xypts.csv"), "", {}); },
      {"four_xypts.csv", "pt1_cam5_X"}));
  Tracks2D empty_col = r.rec.tracks;
  for (int f = 0; f < empty_col.frames; ++f) empty_col.set(f, 2, 1, Vec2(kNaN, kNaN));
  write_xypts(s.file("emptycol_xypts.csv"), empty_col);
  rows.push_back(bad_input(
      "all_nan_column",
      [&] { triangulate_files(s.file("coefficients.csv"), s.file("emptycol_xypts.csv"), "", {}); },
      {"emptycol_xypts.csv", "pt3_cam2_X"}));
  Tracks3D shorter(r.tri.frames - 1, r.tri.points);
  write_xyzres(s.file("short_xyzres.csv"), shorter);
  rows.push_back(bad_input(
      "frame_count_mismatch",
      [&] {
        Tracks3D t = read_xyzpts(s.file("xyzpts.csv"));
        read_xyzres(s.file("short_xyzres.csv"), t);
      },
      {"short_xyzres.csv", "frame"}));
}

}  // namespace

std::vector<CheckResult> bad_input_rows(const Run& complete, const Scratch& scratch) {
  std::vector<CheckResult> rows;
  calibration_rows(complete, scratch, rows);
  track_rows(complete, scratch, rows);
  return rows;
}

}  // namespace flexfly::capture::verify_parts
