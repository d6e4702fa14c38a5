#include "flexfly/quasisteady/coefficients.hpp"

#include <cmath>
#include <numbers>

#include "flexfly/core/error.hpp"
#include "flexfly/core/units.hpp"

namespace flexfly::quasisteady {

Coefficients translational_coefficients(CoefficientFit fit, double aoa) {
  if (fit == CoefficientFit::dickinson1999) {
    const double a = aoa / kDeg, d = kDeg;
    return {0.225 + 1.58 * std::sin((2.13 * a - 7.20) * d),
            1.92 - 1.55 * std::cos((2.04 * a - 9.82) * d)};
  }
  const double s = std::sin(aoa), c = std::cos(aoa);
  return {1.678 * std::sin(2 * aoa), 0.07 * c * c + 3.06 * s * s};
}

CoefficientFit parse_fit(const std::string& name) {
  if (name == "dickinson1999") return CoefficientFit::dickinson1999;
  if (name == "berman_wang2007") return CoefficientFit::berman_wang2007;
  throw InputError("quasi-steady fit: expected \"dickinson1999\" or \"berman_wang2007\", found \"" +
                   name + "\"");
}

std::string fit_name(CoefficientFit fit) {
  return fit == CoefficientFit::dickinson1999 ? "dickinson1999" : "berman_wang2007";
}

}  // namespace flexfly::quasisteady
