#include "flexfly/capture/morphing_wing.hpp"
#include "flexfly/io/input_file.hpp"
#include "flexfly/io/output_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <toml++/toml.h>

#include "flexfly/core/error.hpp"
#include "flexfly/io/vtk.hpp"

namespace flexfly::capture {

WingAngles MorphingWing::angles(double t) const {
  return {positional(t), elevation(t), feathering(t)};
}
Mat3 MorphingWing::stroke_to_wing_rotation(double t) const { return stroke_to_wing(angles(t)); }
Vec3 MorphingWing::displacement(double x, double y, double t) const {
  return deformation.displacement(x, y, t);
}
Vec3 MorphingWing::displacement_rate(double x, double y, double t) const {
  return deformation.rate(x, y, t);
}

MorphingWing morphing_wing(const FitResult& fit) {
  MorphingWing w;
  w.frequency = fit.frequency;
  w.stroke_plane = fit.stroke_plane;
  w.positional = fit.positional;
  w.elevation = fit.elevation;
  w.feathering = fit.feathering;
  w.deformation = fit.deformation;
  w.planform = fit.planform;
  w.span = fit.deformation.basis.x_scale;
  w.chord = fit.deformation.basis.y_scale;
  return w;
}

namespace {
// A TOML float that reads back bit for bit (always with a '.' or an exponent).
std::string tf(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{:.17g}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
std::string array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + tf(v[i]);
  return s + "]";
}
void series(io::OutputFile& out, const char* name, const FourierSeries& s) {
  out << "\n[" << name << "]\na0 = " << tf(s.a0) << "\na = " << array(s.a)
      << "\nb = " << array(s.b) << "\n";
}

struct Reader {
  const toml::table& root;
  std::string path;
  const toml::node& node(const std::string& table, const std::string& key) const {
    const toml::node* n = table.empty() ? root.get(key) : nullptr;
    if (!table.empty()) {
      const toml::table* t = root[table].as_table();
      if (!t) throw InputError(fmt::format("{}: table [{}] is missing", path, table));
      n = t->get(key);
    }
    if (!n)
      throw InputError(fmt::format("{}: key '{}{}' is missing", path,
                                   table.empty() ? "" : table + ".", key));
    return *n;
  }
  std::string at(const toml::node& n) const { return fmt::format("{}:{}", path, n.source().begin.line); }
  double number(const std::string& table, const std::string& key) const {
    const toml::node& n = node(table, key);
    const auto v = n.value<double>();
    if (!v || !std::isfinite(*v))
      throw InputError(fmt::format("{}: key '{}.{}': expected a finite number", at(n), table, key));
    return *v;
  }
  // Polynomial degrees and harmonics: small non-negative integers.
  int integer(const std::string& table, const std::string& key) const {
    const toml::node& n = node(table, key);
    const auto v = n.value<std::int64_t>();
    if (!v || *v < 0 || *v > 1000)
      throw InputError(fmt::format("{}: key '{}.{}': expected an integer in [0, 1000]", at(n), table, key));
    return static_cast<int>(*v);
  }
  std::vector<double> numbers(const std::string& table, const std::string& key) const {
    const toml::array* a = node(table, key).as_array();
    if (!a)
      throw InputError(fmt::format("{}: key '{}.{}': expected an array of numbers", path, table,
                                   key));
    std::vector<double> v;
    for (const auto& e : *a) {
      const auto x = e.value<double>();
      if (!x || !std::isfinite(*x))
        throw InputError(fmt::format("{}: key '{}.{}': expected finite numbers only", at(e), table, key));
      v.push_back(*x);
    }
    return v;
  }
  FourierSeries series(const std::string& table, double f) const {
    FourierSeries s;
    s.frequency = f;
    s.a0 = number(table, "a0");
    s.a = numbers(table, "a");
    s.b = numbers(table, "b");
    if (s.a.size() != s.b.size())
      throw InputError(fmt::format("{}: [{}]: arrays a and b differ in length ({} and {})", path,
                                   table, s.a.size(), s.b.size()));
    return s;
  }
};
}  // namespace

void write_morphing_wing(const std::string& path, const MorphingWing& w) {
  io::OutputFile out(path);
  out << "# flexfly morphing wing: rigid kinematics + deformation field (docs/capture.md).\n"
         "# Angles in rad: Q(t) = a0/2 + sum_k a_k cos(2 pi k f t) + b_k sin(2 pi k f t).\n"
         "# Deformation: Eq. 3.1 of the thesis, d(x,y,t) = sum_(i,j,k) [a1 cos(k pi t/T) + a2 "
         "sin(k pi t/T)] (x/x_scale)^i (y/y_scale)^j, m.\n";
  out << "format = \"flexfly-morphing-wing\"\nversion = 1\n";
  out << "frequency_hz = " << tf(w.frequency) << "\nstroke_plane_rad = " << tf(w.stroke_plane)
      << "\nspan_m = " << tf(w.span) << "\nchord_m = " << tf(w.chord) << "\n";
  series(out, "positional", w.positional);
  series(out, "elevation", w.elevation);
  series(out, "feathering", w.feathering);
  const auto& b = w.deformation.basis;
  out << "\n[deformation]\ni_min = " << b.i_min << "\ni_max = " << b.i_max
      << "\nj_min = " << b.j_min << "\nj_max = " << b.j_max << "\nk_min = " << b.k_min
      << "\nk_max = " << b.k_max << "\nT_s = " << tf(b.T) << "\nx_scale_m = " << tf(b.x_scale)
      << "\ny_scale_m = " << tf(b.y_scale) << "\n";
  const char* comp[3] = {"u", "v", "w"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c(w.deformation.coefficients.rows());
    for (int r = 0; r < w.deformation.coefficients.rows(); ++r) c[r] = w.deformation.coefficients(r, k);
    out << comp[k] << " = " << array(c) << "\n";
  }
  out << "\n[planform]\nx_le_m = " << array(w.planform.x_le) << "\ny_le_m = "
      << array(w.planform.y_le) << "\nx_te_m = " << array(w.planform.x_te)
      << "\ny_te_m = " << array(w.planform.y_te) << "\n";
  out.commit();
}

MorphingWing read_morphing_wing(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(io::read_input_file(path, io::kMaxInputFileBytes, "a morphing-wing file (TOML)"), path);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
  }
  const Reader r{root, path};
  const auto fmt_name = r.node("", "format").value<std::string>();
  if (!fmt_name || *fmt_name != "flexfly-morphing-wing")
    throw InputError(fmt::format("{}: key 'format': expected \"flexfly-morphing-wing\"", path));
  if (r.integer("", "version") != 1)
    throw InputError(fmt::format("{}: key 'version': expected 1", path));
  MorphingWing w;
  w.frequency = r.number("", "frequency_hz");
  w.stroke_plane = r.number("", "stroke_plane_rad");
  w.span = r.number("", "span_m");
  w.chord = r.number("", "chord_m");
  if (!(w.frequency > 0 && w.span > 0 && w.chord > 0))
    throw InputError(fmt::format("{}: keys 'frequency_hz', 'span_m', 'chord_m': expected values > 0, found {}, {}, {}",
                                 path, w.frequency, w.span, w.chord));
  w.positional = r.series("positional", w.frequency);
  w.elevation = r.series("elevation", w.frequency);
  w.feathering = r.series("feathering", w.frequency);
  SpaceTimeBasis b;
  b.i_min = r.integer("deformation", "i_min");
  b.i_max = r.integer("deformation", "i_max");
  b.j_min = r.integer("deformation", "j_min");
  b.j_max = r.integer("deformation", "j_max");
  b.k_min = r.integer("deformation", "k_min");
  b.k_max = r.integer("deformation", "k_max");
  b.T = r.number("deformation", "T_s");
  b.x_scale = r.number("deformation", "x_scale_m");
  b.y_scale = r.number("deformation", "y_scale_m");
  b.validate();
  w.deformation.basis = b;
  w.deformation.coefficients.resize(b.size(), 3);
  const char* comp[3] = {"u", "v", "w"};
  for (int k = 0; k < 3; ++k) {
    const auto c = r.numbers("deformation", comp[k]);
    if (static_cast<int>(c.size()) != b.size())
      throw InputError(fmt::format("{}: key 'deformation.{}': expected {} coefficients ({}), "
                                   "found {}",
                                   path, comp[k], b.size(), b.describe(), c.size()));
    for (int i = 0; i < b.size(); ++i) w.deformation.coefficients(i, k) = c[i];
  }
  w.deformation.rank = b.size();
  w.planform.x_le = r.numbers("planform", "x_le_m");
  w.planform.y_le = r.numbers("planform", "y_le_m");
  w.planform.x_te = r.numbers("planform", "x_te_m");
  w.planform.y_te = r.numbers("planform", "y_te_m");
  if (w.planform.x_le.empty() || w.planform.x_le.size() != w.planform.y_le.size() ||
      w.planform.x_te.empty() || w.planform.x_te.size() != w.planform.y_te.size())
    throw InputError(fmt::format("{}: [planform]: expected non-empty x/y arrays of equal length",
                                 path));
  w.planform.x_min = std::min(w.planform.x_le.front(), w.planform.x_te.front());
  w.planform.x_max = std::max(w.planform.x_le.back(), w.planform.x_te.back());
  return w;
}

int write_surface_vtk(const std::string& dir, const FitResult& fit, int n_span, int n_chord) {
  std::filesystem::create_directories(dir);
  io::PvdWriter pvd(dir + "/surface.pvd");
  io::PvdWriter pvd_markers(dir + "/markers.pvd");
  const Planform& pl = fit.planform;
  const double x0 = pl.x_min + 1e-3 * (pl.x_max - pl.x_min);
  for (int f = 0; f < fit.frames; ++f) {
    io::SurfaceMesh m;
    io::DataArray disp{"displacement_m", 3, {}};
    for (int i = 0; i < n_span; ++i) {
      const double x = x0 + (pl.x_max - x0) * i / (n_span - 1);
      const double yl = pl.leading_edge(x), yt = pl.trailing_edge(x);
      for (int j = 0; j < n_chord; ++j) {
        const double y = yt + (yl - yt) * j / (n_chord - 1);
        m.points.push_back(fit.wing_point(f, x, y, 0));
        const Vec3 d = fit.deformation.displacement(x, y, fit.time[f]);
        disp.values.insert(disp.values.end(), {d.x(), d.y(), d.z()});
      }
    }
    for (int i = 0; i + 1 < n_span; ++i)
      for (int j = 0; j + 1 < n_chord; ++j) {
        const int a = i * n_chord + j, b = a + 1, c = a + n_chord, d = c + 1;
        m.triangles.push_back({a, c, d});
        m.triangles.push_back({a, d, b});
      }
    m.point_data.push_back(disp);
    const std::string name = fmt::format("surface_{:04d}.vtp", f);
    io::write_vtp(dir + "/" + name, m);
    pvd.add(fit.time[f], name);

    // Markers as bare points (no cells), flagged where the fit filled a gap.
    io::SurfaceMesh mk;
    io::DataArray filled{"gap_filled", 1, {}};
    for (int p = 0; p < fit.filled.points; ++p) {
      if (!fit.filled.valid(f, p)) continue;
      mk.points.push_back(fit.filled.at(f, p));
      filled.values.push_back(fit.gap[fit.filled.index(f, p)] ? 1.0 : 0.0);
    }
    mk.point_data.push_back(filled);
    const std::string mname = fmt::format("markers_{:04d}.vtp", f);
    io::write_vtp(dir + "/" + mname, mk);
    pvd_markers.add(fit.time[f], mname);
  }
  pvd.write();
  pvd_markers.write();
  return fit.frames;
}

}  // namespace flexfly::capture
