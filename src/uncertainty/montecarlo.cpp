#include "uncertainty/montecarlo.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/quantile.hpp"
#include "common/units.hpp"
#include "uncertainty/sobol.hpp"

namespace sitfly::uncertainty {
namespace {

constexpr const char* kShardFormat = "sitfly-montecarlo-shard/1";
constexpr const char* kSummaryFormat = "sitfly-montecarlo/1";

Json draw_to_json(const DrawResult& d) {
  Json j;
  j["draw"] = d.index;
  j["seed"] = d.seed;
  add_metrics_json(d.metrics, &j);
  if (!d.inputs.empty()) {
    Json inputs = Json::array();
    for (const double v : d.inputs) {
      inputs.push_back(number_or_null(v));
    }
    j["inputs"] = inputs;
  }
  return j;
}

DrawResult draw_from_json(const Json& r, const Json& /*key*/) {
  DrawResult d;
  d.index = r.at("draw").get<long>();
  d.seed = r.at("seed").get<std::uint64_t>();
  d.metrics = metrics_from_json(r);
  if (r.contains("inputs")) {
    for (const auto& v : r.at("inputs")) {
      d.inputs.push_back(number_or_nan(v));
    }
  }
  return d;
}

/// What every shard of one run must agree on (and the merge restores).
Json run_key(const MonteCarloOptions& o, const Json& provenance) {
  Json k = {{"seed", o.seed},
            {"draws", o.draws},
            {"inputs", to_string(o.inputs)},
            {"sobol_base", o.sobol_base},
            {"altitudes_m", o.altitudes_m},
            {"provenance", provenance}};
  if (o.inputs.list() != InputSet::fit_only().list()) {
    k["spreads"] = spreads_json(o.spreads);
  }
  return k;
}

InputSpreads spreads_from_json(const Json& j) {
  InputSpreads s;
  s.mass_kg = j.at("mass_kg").get<double>();
  s.stature_m = j.at("stature_m").get<double>();
  for (int i = 0; i < body::kJointCount; ++i) {
    s.joint_deg[static_cast<std::size_t>(i)] =
        j.at("joints_deg").at(std::string(body::name(static_cast<body::Joint>(i)))).get<double>();
  }
  s.scale_log = j.at("scale_log").get<double>();
  s.temperature_K = j.at("temperature_K").get<double>();
  s.wind_scale_log = j.at("wind_scale_log").get<double>();
  s.wind_direction_deg = j.at("wind_direction_deg").get<double>();
  return s;
}

}  // namespace

std::vector<std::pair<std::string, Input>> input_columns(const InputSet& inputs) {
  static const std::vector<std::pair<std::string, Input>> kAll = {
      {"mass_kg", Input::kMass},
      {"stature_m", Input::kStature},
      {"coefficient_scale", Input::kScale},
      {"temperature_offset_K", Input::kTemperature},
      {"wind_scale", Input::kWindScale},
      {"wind_direction_deg", Input::kWindDirection}};
  std::vector<std::pair<std::string, Input>> out;
  for (const auto& c : kAll) {
    if (inputs.has(c.second)) {
      out.push_back(c);
    }
  }
  return out;
}

std::vector<double> input_values(const simulation::FlightRequest& d, const InputSet& inputs) {
  std::vector<double> out;
  for (const auto& [column, input] : input_columns(inputs)) {
    switch (input) {
      case Input::kMass:
        out.push_back(d.jumper.mass_kg);
        break;
      case Input::kStature:
        out.push_back(d.jumper.stature_m);
        break;
      case Input::kScale:
        out.push_back(d.aero.coefficient_scale);
        break;
      case Input::kTemperature:
        out.push_back(d.environment.temperature_offset_K);
        break;
      case Input::kWindScale:
        out.push_back(d.environment.wind_scale);
        break;
      case Input::kWindDirection:
        out.push_back(rad_to_deg(d.environment.wind_direction_rad));
        break;
      default:
        break;
    }
  }
  return out;
}

SobolDesign design(const MonteCarloOptions& o) {
  SobolDesign d;
  d.draws = o.draws;
  d.base = o.sobol_base;
  d.inputs = o.inputs.list();
  d.check();
  return d;
}

ShardRange shard_range(const MonteCarloOptions& o) {
  return shard_range(o.shard_index, o.shard_count, design(o).total_runs());
}

std::vector<DrawResult> run_draws(const simulation::FlightRequest& nominal,
                                  const DrawSimulator& simulator, const MonteCarloOptions& o) {
  const SobolDesign plan = design(o);
  const ShardRange shard = shard_range(o);
  std::vector<DrawResult> results(static_cast<std::size_t>(shard.last - shard.first));
  const auto fly = [&](long k) {
    DrawResult& r = results[static_cast<std::size_t>(k - shard.first)];
    r.index = k;
    const InputSeeds seeds = plan.seeds(o.seed, k);
    r.seed = seeds[0];
    try {
      const simulation::FlightRequest draw = draw_jumper(nominal, o.spreads, o.inputs, seeds);
      r.inputs = input_values(draw, o.inputs);
      r.metrics = simulator(draw);
    } catch (const std::exception& e) {
      r.metrics = DrawMetrics{};
      r.metrics.ok = false;
      r.metrics.message = e.what();
    }
  };
  run_shared(shard.first, shard.last, o.threads, fly, o.progress);
  return results;
}

std::vector<MetricSummary> summarise(const std::vector<DrawResult>& draws,
                                     const std::vector<double>& altitudes_m, long n_draws) {
  const std::size_t n =
      n_draws < 0 ? draws.size() : std::min(draws.size(), static_cast<std::size_t>(n_draws));
  std::vector<MetricSummary> out;
  for (const auto& def : metric_definitions(altitudes_m)) {
    MetricSummary m{def.name, def.column, def.unit};
    std::vector<double> v;
    for (std::size_t k = 0; k < n; ++k) {
      if (draws[k].metrics.ok) {
        v.push_back(def.get(draws[k].metrics));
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
  }
  return out;
}

Json montecarlo_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& o,
                     const Json& provenance) {
  Json j;
  j["format"] = kSummaryFormat;
  j["seed"] = o.seed;
  j["draws"] = o.draws;
  j["inputs"] = to_string(o.inputs);
  if (run_key(o, provenance).contains("spreads")) {
    j["spreads"] = spreads_json(o.spreads);
  }
  long failed = 0;
  long failed_sobol = 0;
  Json failures = Json::array();
  for (const auto& d : draws) {
    if (!d.metrics.ok) {
      if (d.index < o.draws) {
        ++failed;
      } else {
        ++failed_sobol;
      }
      failures.push_back({{"run", d.index}, {"message", d.metrics.message}});
    }
  }
  j["succeeded"] = o.draws - failed;
  j["failed"] = failed;
  j["altitudes_m"] = o.altitudes_m;
  Json metrics = Json::array();
  for (const auto& m : summarise(draws, o.altitudes_m, o.draws)) {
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
  if (o.sobol_base > 0) {
    const SobolDesign plan = design(o);
    Json shares = Json::array();
    for (const auto& m : variance_shares(plan, draws, o.altitudes_m)) {
      Json per = Json::array();
      for (const auto& v : m.shares) {
        per.push_back({{"input", std::string(name(v.input))},
                       {"first_order", number_or_null(v.first_order)},
                       {"first_order_se", number_or_null(v.first_order_se)},
                       {"total", number_or_null(v.total)},
                       {"total_se", number_or_null(v.total_se)}});
      }
      shares.push_back({{"name", m.name},
                        {"column", m.column},
                        {"rows", m.rows},
                        {"variance", number_or_null(m.variance)},
                        {"shares", per}});
    }
    j["variance_shares"] = {
        {"method",
         "first-order Sobol indices by the Saltelli et al. (2010) estimator, total indices by "
         "Jansen's (1999), from samples A, B and A_B^(i) of the base size"},
        {"base_draws", o.sobol_base},
        {"runs", plan.total_runs() - o.draws},
        {"failed_runs", failed_sobol},
        {"metrics", shares}};
  }
  j["failures"] = failures;
  j["provenance"] = provenance;
  return j;
}

std::string montecarlo_csv(const std::vector<DrawResult>& draws,
                           const std::vector<double>& altitudes_m, const InputSet& inputs,
                           long n_draws) {
  const std::size_t n =
      n_draws < 0 ? draws.size() : std::min(draws.size(), static_cast<std::size_t>(n_draws));
  const auto columns = input_columns(inputs);
  std::string out = "draw,seed,ok";
  for (const double h : altitudes_m) {
    out += "," + speed_column(h);
  }
  out += ",fall_time_s,drift_m";
  for (const auto& c : columns) {
    out += "," + c.first;
  }
  out += "\n";
  for (std::size_t k = 0; k < n; ++k) {
    const DrawResult& d = draws[k];
    out += fmt::format("{},{},{}", d.index, d.seed, d.metrics.ok ? 1 : 0);
    for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
      out += "," + format_double(i < d.metrics.speed_at_altitude_mps.size()
                                     ? d.metrics.speed_at_altitude_mps[i]
                                     : kNaN);
    }
    out += "," + format_double(d.metrics.fall_time_s) + "," + format_double(d.metrics.drift_m);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      out += "," + format_double(i < d.inputs.size() ? d.inputs[i] : kNaN);
    }
    out += "\n";
  }
  return out;
}

Json shard_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& o,
                const Json& provenance) {
  const ShardRange shard = shard_range(o);
  Json j = run_key(o, provenance);
  j["format"] = kShardFormat;
  j["runs"] = design(o).total_runs();
  j["shard"] = shard_range_json(shard);
  Json results = Json::array();
  for (const auto& d : draws) {
    results.push_back(draw_to_json(d));
  }
  j["results"] = results;
  return j;
}

std::vector<DrawResult> merge_shards(const std::vector<std::filesystem::path>& files,
                                     MonteCarloOptions* options, Json* provenance) {
  const ShardFormat format{
      kShardFormat, "shard", "results",
      "draw",       "run",   "seed, draws, inputs, spreads, Sobol base, altitudes or model"};
  const auto key_of = [](const Json& j) {
    Json key = {{"seed", j.at("seed")},
                {"draws", j.at("draws")},
                {"runs", j.at("runs")},
                {"inputs", j.at("inputs")},
                {"sobol_base", j.at("sobol_base")},
                {"altitudes_m", j.at("altitudes_m")},
                {"provenance", j.at("provenance")}};
    if (j.contains("spreads")) {
      key["spreads"] = j.at("spreads");
    }
    return key;
  };
  const auto runs = [](const Json& key) { return key.at("runs").get<long>(); };
  Json reference;
  std::vector<DrawResult> all =
      merge_shard_files<DrawResult>(files, format, key_of, draw_from_json, runs, &reference);
  const long n = runs(reference);
  try {
    options->seed = reference.at("seed").get<std::uint64_t>();
    options->draws = reference.at("draws").get<long>();
    options->inputs = parse_input_set(reference.at("inputs").get<std::string>());
    options->sobol_base = reference.at("sobol_base").get<long>();
    if (reference.contains("spreads")) {
      options->spreads = spreads_from_json(reference.at("spreads"));
    }
    if (design(*options).total_runs() != n) {
      throw Error(fmt::format("merge: {} runs do not match {} draws, inputs {} and Sobol base {}",
                              n, options->draws, to_string(options->inputs), options->sobol_base));
    }
  } catch (const Json::exception& e) {
    throw Error(fmt::format("{}: malformed shard ({})", files.front().string(), e.what()));
  }
  options->altitudes_m = reference.at("altitudes_m").get<std::vector<double>>();
  *provenance = reference.at("provenance");
  return all;
}

}  // namespace sitfly::uncertainty
