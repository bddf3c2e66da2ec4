// The winds of several jumps side by side (wind_comparison.hpp).
#include "jumplog/wind_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/LU>

#include "common/number_format.hpp"
#include "jumplog/utc_time.hpp"

namespace sitfly::jumplog {
namespace {

std::string field(double x) {
  return std::isfinite(x) ? format_double(x) : std::string();
}

/// UTC microseconds of the log's exit (its first row's time + the exit's t); the first
/// row's time alone when the exit is unknown; nullopt without a readable time.
std::optional<long long> exit_utc_us(const Analysis& a) {
  const auto t0 = detail::parse_utc_us(a.track.start_time_utc);
  if (!t0) {
    return std::nullopt;
  }
  return *t0 + (a.events.jump ? std::llround(a.events.exit.t_s * 1e6) : 0LL);
}

}  // namespace

std::optional<JumpWind> jump_wind_at(const Analysis& a, double h) {
  if (const auto w = combined_wind(a.circling, h)) {
    return JumpWind{*w, "climb_canopy"};
  }
  if (!a.fit || !a.fit->ok) {
    return std::nullopt;
  }
  const FitResult& f = *a.fit;
  const auto& k = f.wind.altitude_m;
  if (k.empty() || h < k.front() || h > k.back()) {
    return std::nullopt;
  }
  std::size_t j = 0;
  while (j + 2 < k.size() && k[j + 1] < h) {
    ++j;
  }
  const double x = k.size() == 1 ? 0.0 : (h - k[j]) / (k[j + 1] - k[j]);
  const std::size_t j1 = k.size() == 1 ? j : j + 1;
  WindEstimate e;
  e.wind_NE_mps = (1.0 - x) * f.wind.wind_NE_mps[j] + x * f.wind.wind_NE_mps[j1];
  const Eigen::Vector2d u0 = f.u_wind_NE_mps[j], u1 = f.u_wind_NE_mps[j1];
  e.cov_NE_mps2 = ((1.0 - x) * (1.0 - x) * u0.array().square() + x * x * u1.array().square())
                      .matrix()
                      .asDiagonal();
  return JumpWind{e, "freefall"};
}

WindComparison compare_winds(const std::vector<const Analysis*>& in, double step) {
  std::vector<const Analysis*> a = in;
  std::stable_sort(a.begin(), a.end(), [](const Analysis* x, const Analysis* y) {
    return exit_utc_us(*x).value_or(0) < exit_utc_us(*y).value_or(0);
  });
  WindComparison c;
  const auto first = a.empty() ? std::nullopt : exit_utc_us(*a.front());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Analysis* x : a) {
    c.jumps.push_back(x->track.source);
    const auto t = exit_utc_us(*x);
    c.exit_time_utc.push_back(t ? detail::format_utc_ms(*t) : std::string());
    c.hours_after_first.push_back(t && first ? static_cast<double>(*t - *first) / 3.6e9
                                             : std::nan(""));
    for (const auto& s : x->track.samples) {
      if (s.usable()) {
        lo = std::min(lo, s.hmsl_m);
        hi = std::max(hi, s.hmsl_m);
      }
    }
  }
  const std::size_t pairs = a.size() > 1 ? a.size() - 1 : 0;
  c.rms_difference_mps.assign(pairs, 0.0);
  c.rms_z.assign(pairs, 0.0);
  c.rows_compared.assign(pairs, 0);
  if (!(hi >= lo)) {
    return c;
  }
  for (double h = std::ceil(lo / step) * step; h <= hi; h += step) {
    WindComparisonRow row;
    row.altitude_m = h;
    bool any = false;
    for (const Analysis* x : a) {
      row.winds.push_back(jump_wind_at(*x, h));
      any = any || row.winds.back().has_value();
    }
    for (std::size_t k = 0; k < pairs; ++k) {
      const auto& w0 = row.winds[k];
      const auto& w1 = row.winds[k + 1];
      if (!w0 || !w1) {
        row.difference_NE_mps.emplace_back();
        row.u_difference_NE_mps.emplace_back();
        continue;
      }
      const Eigen::Vector2d d = w1->wind.wind_NE_mps - w0->wind.wind_NE_mps;
      const Eigen::Matrix2d cov = w0->wind.cov_NE_mps2 + w1->wind.cov_NE_mps2;
      row.difference_NE_mps.emplace_back(d);
      row.u_difference_NE_mps.emplace_back(
          Eigen::Vector2d(std::sqrt(cov(0, 0)), std::sqrt(cov(1, 1))));
      // z of the difference vector: its Mahalanobis length (chi with 2 dof).
      const double z2 = d.dot(cov.inverse() * d);
      c.rms_difference_mps[k] += d.squaredNorm();
      c.rms_z[k] += z2;
      ++c.rows_compared[k];
    }
    if (any) {
      c.rows.push_back(row);
    }
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const int n = c.rows_compared[k];
    c.rms_difference_mps[k] = n > 0 ? std::sqrt(c.rms_difference_mps[k] / n) : std::nan("");
    c.rms_z[k] = n > 0 ? std::sqrt(c.rms_z[k] / (2.0 * n)) : std::nan("");
  }
  return c;
}

std::string winds_csv(const WindComparison& c) {
  std::string out = "altitude_m";
  for (std::size_t k = 0; k < c.jumps.size(); ++k) {
    out +=
        fmt::format(",{0}_north_mps,{0}_east_mps,{0}_u_north_mps,{0}_u_east_mps,{0}_source", k + 1);
  }
  for (std::size_t k = 0; k + 1 < c.jumps.size(); ++k) {
    out += fmt::format(
        ",{0}-{1}_d_north_mps,{0}-{1}_d_east_mps,{0}-{1}_u_d_north_mps,{0}-{1}_u_d_east_mps", k + 1,
        k + 2);
  }
  out += "\n";
  for (const auto& r : c.rows) {
    out += field(r.altitude_m);
    for (const auto& w : r.winds) {
      if (w) {
        out +=
            fmt::format(",{},{},{},{},{}", field(w->wind.wind_NE_mps.x()),
                        field(w->wind.wind_NE_mps.y()), field(std::sqrt(w->wind.cov_NE_mps2(0, 0))),
                        field(std::sqrt(w->wind.cov_NE_mps2(1, 1))), w->source);
      } else {
        out += ",,,,,";
      }
    }
    for (std::size_t k = 0; k < r.difference_NE_mps.size(); ++k) {
      if (r.difference_NE_mps[k]) {
        out += fmt::format(",{},{},{},{}", field(r.difference_NE_mps[k]->x()),
                           field(r.difference_NE_mps[k]->y()), field(r.u_difference_NE_mps[k]->x()),
                           field(r.u_difference_NE_mps[k]->y()));
      } else {
        out += ",,,,";
      }
    }
    out += "\n";
  }
  return out;
}

Json winds_json(const WindComparison& c, const Json& provenance) {
  const auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  Json jumps = Json::array();
  for (std::size_t k = 0; k < c.jumps.size(); ++k) {
    jumps.push_back(Json{{"log", c.jumps[k]},
                         {"exit_time_utc", c.exit_time_utc[k]},
                         {"hours_after_first", num(c.hours_after_first[k])}});
  }
  Json pairs = Json::array();
  for (std::size_t k = 0; k + 1 < c.jumps.size(); ++k) {
    pairs.push_back(Json{{"first", k + 1},
                         {"second", k + 2},
                         {"hours_apart", num(c.hours_after_first[k + 1] - c.hours_after_first[k])},
                         {"altitudes_compared", c.rows_compared[k]},
                         {"rms_difference_mps", num(c.rms_difference_mps[k])},
                         {"rms_z", num(c.rms_z[k])}});
  }
  Json rows = Json::array();
  for (const auto& r : c.rows) {
    Json winds = Json::array();
    for (const auto& w : r.winds) {
      winds.push_back(w ? Json{{"north_mps", w->wind.wind_NE_mps.x()},
                               {"east_mps", w->wind.wind_NE_mps.y()},
                               {"u_north_mps", std::sqrt(w->wind.cov_NE_mps2(0, 0))},
                               {"u_east_mps", std::sqrt(w->wind.cov_NE_mps2(1, 1))},
                               {"source", w->source}}
                        : Json(nullptr));
    }
    Json diffs = Json::array();
    for (std::size_t k = 0; k < r.difference_NE_mps.size(); ++k) {
      diffs.push_back(r.difference_NE_mps[k] ? Json{{"north_mps", r.difference_NE_mps[k]->x()},
                                                    {"east_mps", r.difference_NE_mps[k]->y()},
                                                    {"u_north_mps", r.u_difference_NE_mps[k]->x()},
                                                    {"u_east_mps", r.u_difference_NE_mps[k]->y()}}
                                             : Json(nullptr));
    }
    rows.push_back(Json{{"altitude_m", r.altitude_m}, {"winds", winds}, {"differences", diffs}});
  }
  return Json{{"format", "sitfly-winds/1"},
              {"jumps", jumps},
              {"pairs", pairs},
              {"rows", rows},
              {"provenance", provenance}};
}

}  // namespace sitfly::jumplog
