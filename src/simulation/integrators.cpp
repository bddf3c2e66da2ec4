#include "simulation/integrators.hpp"

namespace sitfly::simulation {

std::string_view name(Integrator integrator) {
  return integrator == Integrator::kRk4 ? "rk4" : "dormand-prince";
}
std::optional<Integrator> integrator_from_name(std::string_view name) {
  if (name == "dopri5") {
    return Integrator::kDormandPrince;
  }
  for (const auto i : {Integrator::kRk4, Integrator::kDormandPrince}) {
    if (simulation::name(i) == name) {
      return i;
    }
  }
  return std::nullopt;
}

namespace {

// Dormand-Prince 5(4) tableau (Dormand & Prince 1980; Hairer I, Table II.5.2).
constexpr double kC2 = 1.0 / 5, kC3 = 3.0 / 10, kC4 = 4.0 / 5, kC5 = 8.0 / 9;
constexpr double kA21 = 1.0 / 5;
constexpr double kA31 = 3.0 / 40, kA32 = 9.0 / 40;
constexpr double kA41 = 44.0 / 45, kA42 = -56.0 / 15, kA43 = 32.0 / 9;
constexpr double kA51 = 19372.0 / 6561, kA52 = -25360.0 / 2187, kA53 = 64448.0 / 6561,
                 kA54 = -212.0 / 729;
constexpr double kA61 = 9017.0 / 3168, kA62 = -355.0 / 33, kA63 = 46732.0 / 5247, kA64 = 49.0 / 176,
                 kA65 = -5103.0 / 18656;
constexpr double kB1 = 35.0 / 384, kB3 = 500.0 / 1113, kB4 = 125.0 / 192, kB5 = -2187.0 / 6784,
                 kB6 = 11.0 / 84;
// e = b(5th) - b(4th): b4th = (5179/57600, 0, 7571/16695, 393/640, -92097/339200,
// 187/2100, 1/40).
constexpr double kE1 = kB1 - 5179.0 / 57600, kE3 = kB3 - 7571.0 / 16695, kE4 = kB4 - 393.0 / 640,
                 kE5 = kB5 + 92097.0 / 339200, kE6 = kB6 - 187.0 / 2100, kE7 = -1.0 / 40;

}  // namespace

StateVector rk4_step(const Dynamics& d, double t, const StateVector& x, double h,
                     const StateVector& k1) {
  const StateVector k2 = d.derivative(t + 0.5 * h, x + 0.5 * h * k1);
  const StateVector k3 = d.derivative(t + 0.5 * h, x + 0.5 * h * k2);
  const StateVector k4 = d.derivative(t + h, x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

StateVector dormand_prince_step(const Dynamics& d, double t, const StateVector& x, double h,
                                const StateVector& k1, StateVector* error, StateVector* k7_out,
                                Sample* end_sample) {
  const StateVector k2 = d.derivative(t + kC2 * h, x + h * (kA21 * k1));
  const StateVector k3 = d.derivative(t + kC3 * h, x + h * (kA31 * k1 + kA32 * k2));
  const StateVector k4 = d.derivative(t + kC4 * h, x + h * (kA41 * k1 + kA42 * k2 + kA43 * k3));
  const StateVector k5 =
      d.derivative(t + kC5 * h, x + h * (kA51 * k1 + kA52 * k2 + kA53 * k3 + kA54 * k4));
  const StateVector k6 =
      d.derivative(t + h, x + h * (kA61 * k1 + kA62 * k2 + kA63 * k3 + kA64 * k4 + kA65 * k5));
  StateVector x_new = x + h * (kB1 * k1 + kB3 * k3 + kB4 * k4 + kB5 * k5 + kB6 * k6);
  if (error != nullptr || k7_out != nullptr) {
    const StateVector k7 = d.derivative(t + h, x_new, end_sample);
    if (error != nullptr) {
      *error = h * (kE1 * k1 + kE3 * k3 + kE4 * k4 + kE5 * k5 + kE6 * k6 + kE7 * k7);
    }
    if (k7_out != nullptr) {
      *k7_out = k7;
    }
  }
  return x_new;
}

StateVector integrator_step(const Dynamics& dynamics, Integrator integrator, double t_s,
                            const StateVector& x, double h_s, StateVector* error) {
  const StateVector k1 = dynamics.derivative(t_s, x);
  if (integrator == Integrator::kRk4) {
    if (error != nullptr) {
      error->setZero();
    }
    return rk4_step(dynamics, t_s, x, h_s, k1);
  }
  return dormand_prince_step(dynamics, t_s, x, h_s, k1, error, nullptr, nullptr);
}

}  // namespace sitfly::simulation
