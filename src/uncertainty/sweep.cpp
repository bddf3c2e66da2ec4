#include "uncertainty/sweep.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::uncertainty {
namespace {

constexpr const char* kSweepFormat = "sitfly-sweep/1";
constexpr const char* kSweepShardFormat = "sitfly-sweep-shard/1";
constexpr long kMaxValues = 100000;

Json point_json(const SweepPoint& p) {
  Json j = {
      {"point", p.index}, {"mass_kg", p.mass_kg}, {"stature_m", p.stature_m}, {"pose", p.pose}};
  add_metrics_json(p.nominal, &j);
  if (!p.montecarlo.empty()) {
    Json mc = Json::array();
    for (const auto& m : p.montecarlo) {
      mc.push_back({{"column", m.column},
                    {"count", m.count},
                    {"mean", number_or_null(m.mean)},
                    {"std", number_or_null(m.std)},
                    {"p2_5", number_or_null(m.p2_5)},
                    {"p97_5", number_or_null(m.p97_5)}});
    }
    j["montecarlo"] = mc;
  }
  return j;
}

SweepPoint point_from_json(const Json& j, const std::vector<double>& altitudes_m) {
  SweepPoint p;
  p.index = j.at("point").get<long>();
  p.mass_kg = j.at("mass_kg").get<double>();
  p.stature_m = j.at("stature_m").get<double>();
  p.pose = j.at("pose").get<std::string>();
  p.nominal = metrics_from_json(j);
  if (j.contains("montecarlo")) {
    const auto defs = metric_definitions(altitudes_m);
    std::size_t i = 0;
    for (const auto& m : j.at("montecarlo")) {
      MetricSummary s;
      s.column = m.at("column").get<std::string>();
      if (i < defs.size()) {
        s.name = defs[i].name;
        s.unit = defs[i].unit;
      }
      ++i;
      s.count = m.at("count").get<long>();
      s.mean = number_or_nan(m.at("mean"));
      s.std = number_or_nan(m.at("std"));
      s.p2_5 = number_or_nan(m.at("p2_5"));
      s.p97_5 = number_or_nan(m.at("p97_5"));
      p.montecarlo.push_back(std::move(s));
    }
  }
  return p;
}

/// One item of a list: a value or "a:b:step" (header); `text` is the whole argument.
std::vector<double> parse_range_item(const std::string& item, const std::string& text,
                                     const std::string& option) {
  const std::string expected = fmt::format(
      "{} '{}': expected a number, a:b:step or a comma-separated list of them", option, text);
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = item.find(':', start);
    const auto x = parse_double(
        item.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (!x || !std::isfinite(*x)) {
      throw Error(expected);
    }
    v.push_back(*x);
    if (colon == std::string::npos) {
      break;
    }
    start = colon + 1;
  }
  if (v.size() == 1) {
    return v;
  }
  if (v.size() != 3) {
    throw Error(expected);
  }
  const double a = v[0];
  const double b = v[1];
  const double step = v[2];
  if (!(step > 0.0) || b < a) {
    throw Error(fmt::format("{} '{}': need step > 0 and b >= a", option, text));
  }
  const double count = std::floor((b - a) / step + 1e-9) + 1.0;
  if (count > kMaxValues) {
    throw Error(fmt::format("{} '{}': more than {} values", option, text, kMaxValues));
  }
  std::vector<double> out;
  for (long i = 0; i < static_cast<long>(count); ++i) {
    // 12 digits: the grid's decimals, without the binary noise of a + i step.
    out.push_back(round_significant(a + static_cast<double>(i) * step, 12));
  }
  return out;
}

}  // namespace

std::vector<double> parse_range(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    for (const double v : parse_range_item(item, text, option)) {
      if (static_cast<long>(out.size()) >= kMaxValues) {
        throw Error(fmt::format("{} '{}': more than {} values", option, text, kMaxValues));
      }
      out.push_back(v);
    }
    if (comma == std::string::npos) {
      return out;
    }
    start = comma + 1;
  }
}

long sweep_size(const SweepOptions& o) {
  return static_cast<long>(o.masses_kg.size() * o.statures_m.size() * o.poses.size());
}

ShardRange sweep_shard_range(const SweepOptions& o) {
  return shard_range(o.shard_index, o.shard_count, sweep_size(o));
}

std::vector<SweepPoint> run_sweep(const aero::Model& model, const validation::FlightSetup& setup,
                                  const SweepOptions& o) {
  if (o.masses_kg.empty() || o.statures_m.empty() || o.poses.empty()) {
    throw Error("sweep: the grid needs at least one mass, stature and pose");
  }
  // Every pose resolved (and the grid's corner jumper checked) before any flight.
  std::vector<simulation::FlightRequest> nominals;
  for (const auto& pose : o.poses) {
    validation::FlightSetup s = setup;
    s.request.jumper.pose = pose;
    s.request.jumper.mass_kg = o.masses_kg.front();
    s.request.jumper.stature_m = o.statures_m.front();
    nominals.push_back(nominal_request(model, s));
  }
  const std::vector<double>& altitudes_m = o.montecarlo.altitudes_m;
  MonteCarloOptions mc = o.montecarlo;
  mc.threads = 1;
  mc.shard_index = 1;
  mc.shard_count = 1;
  mc.sobol_base = 0;
  mc.progress = {};
  const DrawSimulator simulator = [&o, &altitudes_m](const simulation::FlightRequest& d) {
    return fly_draw(d, o.numerics, altitudes_m);
  };

  const ShardRange shard = sweep_shard_range(o);
  const auto n_mass = static_cast<long>(o.masses_kg.size());
  const auto n_stature = static_cast<long>(o.statures_m.size());
  std::vector<SweepPoint> points(static_cast<std::size_t>(shard.last - shard.first));
  const auto fly = [&](long k) {
    SweepPoint& p = points[static_cast<std::size_t>(k - shard.first)];
    p.index = k;
    const auto pose_index = static_cast<std::size_t>(k / (n_mass * n_stature));
    p.mass_kg = o.masses_kg[static_cast<std::size_t>(k % n_mass)];
    p.stature_m = o.statures_m[static_cast<std::size_t>((k / n_mass) % n_stature)];
    p.pose = o.poses[pose_index];
    simulation::FlightRequest d = nominals[pose_index];
    d.jumper.mass_kg = p.mass_kg;
    d.jumper.stature_m = p.stature_m;
    try {
      p.nominal = simulator(d);
    } catch (const std::exception& e) {
      p.nominal = DrawMetrics{};
      p.nominal.ok = false;
      p.nominal.message = e.what();
    }
    if (mc.draws > 0) {
      p.montecarlo = summarise(run_draws(d, simulator, mc), mc.altitudes_m, mc.draws);
    }
  };
  run_shared(shard.first, shard.last, o.threads, fly, o.progress);
  return points;
}

Json sweep_key(const SweepOptions& o, const Json& provenance) {
  Json k = {{"masses_kg", o.masses_kg},
            {"statures_m", o.statures_m},
            {"poses", o.poses},
            {"altitudes_m", o.montecarlo.altitudes_m},
            {"provenance", provenance}};
  if (o.montecarlo.draws > 0) {
    k["montecarlo"] = {{"draws", o.montecarlo.draws},
                       {"seed", o.montecarlo.seed},
                       {"inputs", to_string(o.montecarlo.inputs)},
                       {"spreads", spreads_json(o.montecarlo.spreads)}};
  }
  return k;
}

std::string sweep_csv(const std::vector<SweepPoint>& points, const Json& key) {
  const auto defs = metric_definitions(key.at("altitudes_m").get<std::vector<double>>());
  std::string out = "point,pose,mass_kg,stature_m,ok";
  for (const auto& d : defs) {
    out += "," + d.column;
  }
  if (key.contains("montecarlo")) {
    for (const auto& d : defs) {
      out += fmt::format(",{0}_mean,{0}_p2_5,{0}_p97_5", d.column);
    }
  }
  out += "\n";
  for (const auto& p : points) {
    out += fmt::format("{},{},{},{},{}", p.index, p.pose, format_double(p.mass_kg),
                       format_double(p.stature_m), p.nominal.ok ? 1 : 0);
    for (const auto& d : defs) {
      out += "," + format_double(d.get(p.nominal));
    }
    for (const auto& m : p.montecarlo) {
      out +=
          "," + format_double(m.mean) + "," + format_double(m.p2_5) + "," + format_double(m.p97_5);
    }
    out += "\n";
  }
  return out;
}

Json sweep_json(const std::vector<SweepPoint>& points, const Json& key) {
  Json j = key;
  j["format"] = kSweepFormat;
  long failed = 0;
  Json list = Json::array();
  for (const auto& p : points) {
    failed += p.nominal.ok ? 0 : 1;
    list.push_back(point_json(p));
  }
  j["points"] = list;
  j["failed"] = failed;
  return j;
}

Json sweep_shard_json(const std::vector<SweepPoint>& points, const SweepOptions& o,
                      const Json& provenance) {
  Json j;
  j["format"] = kSweepShardFormat;
  j["key"] = sweep_key(o, provenance);
  j["shard"] = shard_range_json(sweep_shard_range(o));
  Json list = Json::array();
  for (const auto& p : points) {
    list.push_back(point_json(p));
  }
  j["points"] = list;
  return j;
}

std::vector<SweepPoint> merge_sweep_shards(const std::vector<std::filesystem::path>& files,
                                           Json* key) {
  const ShardFormat format{kSweepShardFormat, "sweep shard", "points",
                           "point",           "point",       "grid, Monte Carlo settings or model"};
  const auto key_of = [](const Json& j) { return j.at("key"); };
  const auto read = [](const Json& p, const Json& k) {
    return point_from_json(p, k.at("altitudes_m").get<std::vector<double>>());
  };
  const auto points = [](const Json& k) {
    return static_cast<long>(k.at("masses_kg").size() * k.at("statures_m").size() *
                             k.at("poses").size());
  };
  return merge_shard_files<SweepPoint>(files, format, key_of, read, points, key);
}

}  // namespace sitfly::uncertainty
