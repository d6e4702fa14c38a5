#include "flexfly/model/fourier_series.hpp"

#include <cmath>
#include <numbers>

namespace flexfly::model {

double FourierSeries::value(double tau) const {
  double q = 0.5 * a0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double w = 2 * std::numbers::pi * static_cast<double>(k + 1);
    q += a[k] * std::cos(w * tau) + b[k] * std::sin(w * tau);
  }
  return q;
}

double FourierSeries::d1(double tau) const {
  double q = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double w = 2 * std::numbers::pi * static_cast<double>(k + 1);
    q += w * (-a[k] * std::sin(w * tau) + b[k] * std::cos(w * tau));
  }
  return q;
}

double FourierSeries::d2(double tau) const {
  double q = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double w = 2 * std::numbers::pi * static_cast<double>(k + 1);
    q -= w * w * (a[k] * std::cos(w * tau) + b[k] * std::sin(w * tau));
  }
  return q;
}

FourierSeries harmonic(double mean, double amp_cos, double amp_sin) {
  return FourierSeries{2 * mean, {amp_cos}, {amp_sin}};
}

}  // namespace flexfly::model
