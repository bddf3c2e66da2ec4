// The keywords of every Python function that flies a jumper (simulate, validate,
// montecarlo, sweep, compare_log): the flight options of `sitfly simulate` under Python
// names with units, read from **kwargs into the one simulation::FlightRequest
// (simulation/flight_request.hpp) that simulation::build_flight turns into a flight.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::python {

/// Keyword arguments consumed one by one; unknown() names the ones left (a TypeError).
class Keywords {
 public:
  explicit Keywords(pybind11::kwargs kwargs, std::string function);
  /// The value of `key` (removed), or nullopt when absent or None.
  template <class T>
  std::optional<T> take(const char* key) {
    if (!left_.contains(key)) {
      return std::nullopt;
    }
    const pybind11::object v = left_[key];
    PyDict_DelItemString(left_.ptr(), key);
    if (v.is_none()) {
      return std::nullopt;
    }
    return v.cast<T>();
  }
  double number(const char* key, double fallback);
  std::string text(const char* key, const std::string& fallback);
  /// TypeError "<function>() got unexpected keyword(s) 'a', 'b'" when any is left.
  void finish() const;

 private:
  pybind11::dict left_;
  std::string function_;
};

/// The request of the flight keywords flying `models` (the first one without a
/// schedule). Keywords and units: the docstring kFlightKeywords.
simulation::FlightRequest flight_request(std::vector<aero::Model> models, Keywords& kw);
/// The numerics of `sitfly simulate` (integrator, step_s, rtol, atol, max_step_s,
/// output_interval_s, max_time_s, speed_interval_m, divergence_beta_deg, max_mach),
/// starting from `defaults`.
simulation::Options flight_numerics(Keywords& kw, simulation::Options defaults = {});

/// The keywords of flight_request() and flight_numerics(), for the docstrings.
extern const char* const kFlightKeywords;
extern const char* const kNumericsKeywords;

}  // namespace sitfly::python
