#include "validation/montecarlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::validation {
namespace {

constexpr const char* kShardFormat = "sitfly-montecarlo-shard/1";
constexpr const char* kSummaryFormat = "sitfly-montecarlo/1";

std::uint64_t splitmix64(std::uint64_t x) {
  // SplitMix64 finaliser (Steele, Lea & Flood 2014).
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

std::string speed_column(double altitude_m) {
  return "speed_" + format_double(altitude_m) + "m_mps";
}

/// JSON has no NaN: non-finite numbers are written as null and read back as NaN.
Json number_or_null(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}
double number_from(const Json& j) {
  return j.is_null() ? std::nan("") : j.get<double>();
}

Json draw_to_json(const DrawResult& d) {
  Json j;
  j["draw"] = d.index;
  j["seed"] = d.seed;
  j["ok"] = d.metrics.ok;
  j["message"] = d.metrics.message;
  Json speeds = Json::array();
  for (const double v : d.metrics.speed_at_altitude_mps) {
    speeds.push_back(number_or_null(v));
  }
  j["speeds_mps"] = speeds;
  j["fall_time_s"] = number_or_null(d.metrics.fall_time_s);
  j["drift_m"] = number_or_null(d.metrics.drift_m);
  return j;
}

}  // namespace

std::uint64_t draw_seed(std::uint64_t seed, long index) {
  return splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(index));
}

double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Uniforms in (0, 1) from the 53 high bits; u1 > 0 keeps the log finite.
  const auto uniform = [this] { return (static_cast<double>(engine_() >> 11U) + 0.5) * 0x1.0p-53; };
  const double u1 = uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return radius * std::cos(2.0 * kPi * u2);
}

aero::Model perturbed_model(const aero::Model& model, std::uint64_t seed) {
  // One draw from the identification uncertainty: structure member and parameters
  // (aero::draw_parameters, model.hpp), so averaged and joint Cx+Cz models spread as
  // their unconditional bands.
  GaussianSource gauss(seed);
  return aero::draw_parameters(model, [&gauss] { return gauss.next(); });
}

std::pair<long, long> shard_range(const MonteCarloOptions& o) {
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count) {
    throw Error(fmt::format("--shard {}/{}: need 1 <= i <= n", o.shard_index, o.shard_count));
  }
  const long first = (o.shard_index - 1) * o.draws / o.shard_count;
  const long last = o.shard_index * o.draws / o.shard_count;
  return {first, last};
}

std::vector<DrawResult> run_draws(const aero::Model& model, const DrawSimulator& simulator,
                                  const MonteCarloOptions& o) {
  const auto [first, last] = shard_range(o);
  std::vector<DrawResult> results(static_cast<std::size_t>(last - first));
  std::atomic<long> next{first};
  std::atomic<long> done{0};
  std::mutex error_mutex;
  std::string first_error;
  const auto worker = [&] {
    for (long k = next++; k < last; k = next++) {
      DrawResult& r = results[static_cast<std::size_t>(k - first)];
      r.index = k;
      r.seed = draw_seed(o.seed, k);
      try {
        r.metrics = simulator(perturbed_model(model, r.seed));
      } catch (const std::exception& e) {
        r.metrics = DrawMetrics{};
        r.metrics.ok = false;
        r.metrics.message = e.what();
      }
      if (o.progress) {
        o.progress(++done, last - first);
      }
    }
  };
  const int n_threads = std::max(1, o.threads);
  std::vector<std::thread> pool;
  for (int i = 1; i < n_threads; ++i) {
    pool.emplace_back(worker);
  }
  worker();
  for (auto& t : pool) {
    t.join();
  }
  return results;
}

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) {
    return std::nan("");
  }
  // Hyndman & Fan (1996) definition 7: h = (n - 1) p, linear between order statistics.
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::vector<MetricSummary> summarise(const std::vector<DrawResult>& draws,
                                     const std::vector<double>& altitudes_m) {
  std::vector<MetricSummary> out;
  const auto add = [&](MetricSummary m, const std::function<double(const DrawMetrics&)>& get) {
    std::vector<double> v;
    for (const auto& d : draws) {
      if (d.metrics.ok) {
        v.push_back(get(d.metrics));
      }
    }
    m.count = static_cast<long>(v.size());
    if (!v.empty()) {
      double sum = 0.0;
      for (const double x : v) {
        sum += x;
      }
      m.mean = sum / static_cast<double>(v.size());
      double ss = 0.0;
      for (const double x : v) {
        ss += (x - m.mean) * (x - m.mean);
      }
      m.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
      std::sort(v.begin(), v.end());
      m.p2_5 = quantile(v, 0.025);
      m.p97_5 = quantile(v, 0.975);
    }
    out.push_back(std::move(m));
  };
  for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
    add({"speed at " + format_double(altitudes_m[i]) + " m", speed_column(altitudes_m[i]), "m/s"},
        [i](const DrawMetrics& d) {
          return i < d.speed_at_altitude_mps.size() ? d.speed_at_altitude_mps[i] : std::nan("");
        });
  }
  add({"fall time", "fall_time_s", "s"}, [](const DrawMetrics& d) { return d.fall_time_s; });
  add({"drift", "drift_m", "m"}, [](const DrawMetrics& d) { return d.drift_m; });
  return out;
}

Json montecarlo_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& o,
                     const Json& provenance) {
  Json j;
  j["format"] = kSummaryFormat;
  j["seed"] = o.seed;
  j["draws"] = static_cast<long>(draws.size());
  long failed = 0;
  Json failures = Json::array();
  for (const auto& d : draws) {
    if (!d.metrics.ok) {
      ++failed;
      failures.push_back({{"draw", d.index}, {"message", d.metrics.message}});
    }
  }
  j["succeeded"] = static_cast<long>(draws.size()) - failed;
  j["failed"] = failed;
  j["altitudes_m"] = o.altitudes_m;
  Json metrics = Json::array();
  for (const auto& m : summarise(draws, o.altitudes_m)) {
    metrics.push_back({{"name", m.name},
                       {"column", m.column},
                       {"unit", m.unit},
                       {"count", m.count},
                       {"mean", m.mean},
                       {"std", m.std},
                       {"p2_5", m.p2_5},
                       {"p97_5", m.p97_5}});
  }
  j["metrics"] = metrics;
  j["failures"] = failures;
  j["provenance"] = provenance;
  return j;
}

std::string montecarlo_csv(const std::vector<DrawResult>& draws,
                           const std::vector<double>& altitudes_m) {
  std::string out = "draw,seed,ok";
  for (const double h : altitudes_m) {
    out += "," + speed_column(h);
  }
  out += ",fall_time_s,drift_m\n";
  for (const auto& d : draws) {
    out += fmt::format("{},{},{}", d.index, d.seed, d.metrics.ok ? 1 : 0);
    for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
      out += "," + format_double(i < d.metrics.speed_at_altitude_mps.size()
                                     ? d.metrics.speed_at_altitude_mps[i]
                                     : std::nan(""));
    }
    out +=
        "," + format_double(d.metrics.fall_time_s) + "," + format_double(d.metrics.drift_m) + "\n";
  }
  return out;
}

Json shard_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& o,
                const Json& provenance) {
  const auto [first, last] = shard_range(o);
  Json j;
  j["format"] = kShardFormat;
  j["seed"] = o.seed;
  j["draws"] = o.draws;
  j["shard"] = {
      {"index", o.shard_index}, {"count", o.shard_count}, {"first", first}, {"last", last}};
  j["altitudes_m"] = o.altitudes_m;
  j["provenance"] = provenance;
  Json results = Json::array();
  for (const auto& d : draws) {
    results.push_back(draw_to_json(d));
  }
  j["results"] = results;
  return j;
}

std::vector<DrawResult> merge_shards(const std::vector<std::filesystem::path>& files,
                                     MonteCarloOptions* options, Json* provenance) {
  if (files.empty()) {
    throw Error("merge: no shard files given");
  }
  std::vector<DrawResult> all;
  std::set<long> seen;
  Json reference;
  for (const auto& file : files) {
    Json j;
    try {
      j = Json::parse(read_text_file(file));
    } catch (const Json::exception& e) {
      throw Error(fmt::format("{}: not a valid shard file ({})", file.string(), e.what()));
    }
    if (j.value("format", std::string()) != kShardFormat) {
      throw Error(fmt::format("{}: key 'format' must be \"{}\"", file.string(), kShardFormat));
    }
    try {
      const Json key = {{"seed", j.at("seed")},
                        {"draws", j.at("draws")},
                        {"altitudes_m", j.at("altitudes_m")},
                        {"provenance", j.at("provenance")}};
      if (reference.is_null()) {
        reference = key;
      } else if (key != reference) {
        throw Error(fmt::format("{}: seed, draws, altitudes or model differ from {}", file.string(),
                                files.front().string()));
      }
      for (const auto& r : j.at("results")) {
        DrawResult d;
        d.index = r.at("draw").get<long>();
        d.seed = r.at("seed").get<std::uint64_t>();
        d.metrics.ok = r.at("ok").get<bool>();
        d.metrics.message = r.at("message").get<std::string>();
        for (const auto& v : r.at("speeds_mps")) {
          d.metrics.speed_at_altitude_mps.push_back(number_from(v));
        }
        d.metrics.fall_time_s = number_from(r.at("fall_time_s"));
        d.metrics.drift_m = number_from(r.at("drift_m"));
        if (!seen.insert(d.index).second) {
          throw Error(fmt::format("{}: draw {} is also in another shard", file.string(), d.index));
        }
        all.push_back(std::move(d));
      }
    } catch (const Json::exception& e) {
      throw Error(fmt::format("{}: malformed shard ({})", file.string(), e.what()));
    }
  }
  const long n = reference.at("draws").get<long>();
  if (static_cast<long>(all.size()) != n) {
    throw Error(
        fmt::format("merge: the shards hold {} of the {} draws (missing shard?)", all.size(), n));
  }
  std::sort(all.begin(), all.end(),
            [](const DrawResult& a, const DrawResult& b) { return a.index < b.index; });
  for (long k = 0; k < n; ++k) {
    if (all[static_cast<std::size_t>(k)].index != k) {
      throw Error(fmt::format("merge: draw {} is missing", k));
    }
  }
  options->seed = reference.at("seed").get<std::uint64_t>();
  options->draws = n;
  options->altitudes_m = reference.at("altitudes_m").get<std::vector<double>>();
  *provenance = reference.at("provenance");
  return all;
}

}  // namespace sitfly::validation
