#include "uncertainty/metrics.hpp"

#include <cmath>

#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::uncertainty {

std::string speed_column(double altitude_m) {
  return "speed_" + format_double(altitude_m) + "m_mps";
}

void add_metrics_json(const DrawMetrics& m, Json* j) {
  (*j)["ok"] = m.ok;
  (*j)["message"] = m.message;
  Json speeds = Json::array();
  for (const double v : m.speed_at_altitude_mps) {
    speeds.push_back(number_or_null(v));
  }
  (*j)["speeds_mps"] = speeds;
  (*j)["fall_time_s"] = number_or_null(m.fall_time_s);
  (*j)["drift_m"] = number_or_null(m.drift_m);
}

DrawMetrics metrics_from_json(const Json& j) {
  DrawMetrics m;
  m.ok = j.at("ok").get<bool>();
  m.message = j.at("message").get<std::string>();
  for (const auto& v : j.at("speeds_mps")) {
    m.speed_at_altitude_mps.push_back(number_or_nan(v));
  }
  m.fall_time_s = number_or_nan(j.at("fall_time_s"));
  m.drift_m = number_or_nan(j.at("drift_m"));
  return m;
}

std::vector<MetricDefinition> metric_definitions(const std::vector<double>& altitudes_m) {
  std::vector<MetricDefinition> out;
  for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
    out.push_back({"speed at " + format_double(altitudes_m[i]) + " m", speed_column(altitudes_m[i]),
                   "m/s", [i](const DrawMetrics& d) {
                     return i < d.speed_at_altitude_mps.size() ? d.speed_at_altitude_mps[i] : kNaN;
                   }});
  }
  out.push_back(
      {"fall time", "fall_time_s", "s", [](const DrawMetrics& d) { return d.fall_time_s; }});
  out.push_back({"drift", "drift_m", "m", [](const DrawMetrics& d) { return d.drift_m; }});
  return out;
}

}  // namespace sitfly::uncertainty
