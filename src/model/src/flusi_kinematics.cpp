#include "flexfly/model/flusi_kinematics.hpp"

#include <fmt/format.h>
#include <numbers>

#include <cmath>
#include <map>
#include <sstream>

#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"
#include "flexfly/io/input_file.hpp"

namespace flexfly::model {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

constexpr double kMaxCoefficient = 1e6;  // deg or rad; nfft too

struct Entry {
  std::string value;
  int line = 0;
};

// key -> value of the [kinematics] section.
std::map<std::string, Entry> entries(const std::string& text, const std::string& source) {
  std::map<std::string, Entry> out;
  std::istringstream in(text);
  std::string line, section, key, value;
  int lineno = 0, key_line = 0;
  bool open = false;  // a value still waiting for its ';'
  while (std::getline(in, line)) {
    ++lineno;
    if (open) {
      const auto semi = line.find(';');
      value += " " + line.substr(0, semi);
      if (semi != std::string::npos) {
        if (section == "kinematics") out[key] = {trim(value), key_line};
        open = false;
      }
      continue;
    }
    const std::string t = trim(line);
    if (t.empty() || t[0] == ';' || t[0] == '#') continue;
    if (t[0] == '[') {
      const auto close = t.find(']');
      if (close == std::string::npos)
        throw InputError(input_message(source, lineno, "section", "[name]", t));
      section = trim(t.substr(1, close - 1));
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos)
      throw InputError(input_message(source, lineno, "line", "key=value;", t));
    key = trim(t.substr(0, eq));
    key_line = lineno;
    const std::string rest = t.substr(eq + 1);
    const auto semi = rest.find(';');
    value = rest.substr(0, semi);
    if (semi == std::string::npos) {
      open = true;
    } else if (section == "kinematics") {
      out[key] = {trim(value), key_line};
    }
  }
  if (open) throw InputError(input_message(source, key_line, key, "a value ending in ';'",
                                           "end of file"));
  return out;
}

const Entry& need(const std::map<std::string, Entry>& e, const std::string& key,
                  const std::string& source) {
  const auto it = e.find(key);
  if (it == e.end())
    throw InputError(input_message(source, 0, "kinematics." + key, "a value",
                                   "nothing (key missing)"));
  return it->second;
}

std::vector<double> parse_numbers(const Entry& en, const std::string& key,
                                  const std::string& source) {
  std::vector<double> v;
  std::istringstream in(en.value);
  std::string tok;
  while (in >> tok) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // Finite and bounded: a NaN or an absurd coefficient would only give NaN forces later.
    if (used != tok.size() || !std::isfinite(x) || std::abs(x) > kMaxCoefficient)
      throw InputError(input_message(source, en.line, "kinematics." + key,
                                     fmt::format("finite numbers of magnitude at most {:g}", kMaxCoefficient), tok));
    v.push_back(x);
  }
  return v;
}

FourierSeries series(const std::map<std::string, Entry>& e, const std::string& angle,
                     double scale, const std::string& source) {
  const Entry& n_en = need(e, "nfft_" + angle, source);
  const std::vector<double> nv = parse_numbers(n_en, "nfft_" + angle, source);
  if (nv.size() != 1 || nv[0] < 0 || nv[0] != std::floor(nv[0]))
    throw InputError(input_message(source, n_en.line, "kinematics.nfft_" + angle,
                                   "one integer >= 0", n_en.value));
  const std::size_t n = static_cast<std::size_t>(nv[0]);
  FourierSeries s;
  const std::vector<double> a0 = parse_numbers(need(e, "a0_" + angle, source), "a0_" + angle,
                                               source);
  if (a0.size() != 1)
    throw InputError(input_message(source, need(e, "a0_" + angle, source).line,
                                   "kinematics.a0_" + angle, "one number",
                                   fmt::format("{} numbers", a0.size())));
  s.a0 = scale * a0[0];
  for (const char* which : {"ai_", "bi_"}) {
    const std::string key = which + angle;
    const Entry& en = need(e, key, source);
    std::vector<double> v = parse_numbers(en, key, source);
    if (v.size() != n)
      throw InputError(input_message(source, en.line, "kinematics." + key,
                                     fmt::format("{} numbers (nfft_{})", n, angle),
                                     fmt::format("{}", v.size())));
    for (double& x : v) x *= scale;
    (which[0] == 'a' ? s.a : s.b) = std::move(v);
  }
  return s;
}
}  // namespace

FlusiKinematics parse_flusi_kinematics(const std::string& text, const std::string& source) {
  const auto e = entries(text, source);
  if (e.empty())
    throw InputError(input_message(source, 0, "[kinematics]", "a [kinematics] section with keys",
                                   "none"));
  double scale = kDeg;  // FLUSI's example files are in degrees
  if (auto it = e.find("units"); it != e.end()) {
    const std::string u = it->second.value;
    if (u == "degree" || u == "degrees" || u == "deg") scale = kDeg;
    else if (u == "radian" || u == "radians" || u == "rad") scale = 1;
    else throw InputError(input_message(source, it->second.line, "kinematics.units",
                                        "degree or radian", u));
  }
  if (auto it = e.find("type"); it != e.end() && it->second.value != "fourier")
    throw InputError(input_message(source, it->second.line, "kinematics.type",
                                   "fourier (hermite files are not supported)",
                                   it->second.value));
  FlusiKinematics k;
  k.phi = series(e, "phi", scale, source);
  k.alpha = series(e, "alpha", scale, source);
  k.theta = series(e, "theta", scale, source);
  return k;
}

FlusiKinematics read_flusi_kinematics(const std::string& path) {
  return parse_flusi_kinematics(io::read_input_file(path, io::kMaxInputFileBytes, "a FLUSI kinematics file"),
                                path);
}

}  // namespace flexfly::model
