#include "synth/truth.hpp"

#include <cmath>

namespace sitfly::synth {

double FourierSeries::value(double alpha_rad) const {
  double v = cos.empty() ? 0.0 : cos[0];
  for (std::size_t k = 1; k < cos.size(); ++k) {
    v += cos[k] * std::cos(static_cast<double>(k) * alpha_rad);
  }
  for (std::size_t k = 1; k <= sin.size(); ++k) {
    v += sin[k - 1] * std::sin(static_cast<double>(k) * alpha_rad);
  }
  return v;
}

double FourierSeries::derivative(double alpha_rad) const {
  double d = 0.0;
  for (std::size_t k = 1; k < cos.size(); ++k) {
    const auto kd = static_cast<double>(k);
    d -= kd * cos[k] * std::sin(kd * alpha_rad);
  }
  for (std::size_t k = 1; k <= sin.size(); ++k) {
    const auto kd = static_cast<double>(k);
    d += kd * sin[k - 1] * std::cos(kd * alpha_rad);
  }
  return d;
}

PerCoefficient<double> TruthModel::evaluate(double alpha_rad) const {
  PerCoefficient<double> c;
  for (const Coefficient k : kAllCoefficients) {
    c[k] = series[k].value(alpha_rad);
  }
  return c;
}

PerCoefficient<double> TruthModel::derivative(double alpha_rad) const {
  PerCoefficient<double> c;
  for (const Coefficient k : kAllCoefficients) {
    c[k] = series[k].derivative(alpha_rad);
  }
  return c;
}

}  // namespace sitfly::synth
