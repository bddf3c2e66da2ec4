#include "uncertainty/jumper_inputs.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/sutherland.hpp"
#include "common/units.hpp"
#include "uncertainty/draws.hpp"

namespace sitfly::uncertainty {
namespace {

constexpr std::array<std::string_view, kInputCount> kNames = {
    "fit", "mass", "stature", "pose", "scale", "temperature", "wind-scale", "wind-direction"};

}  // namespace

std::string_view name(Input input) {
  return kNames[static_cast<std::size_t>(input)];
}

std::optional<Input> input_from_name(std::string_view n) {
  for (int i = 0; i < kInputCount; ++i) {
    if (kNames[static_cast<std::size_t>(i)] == n) {
      return static_cast<Input>(i);
    }
  }
  return std::nullopt;
}

std::vector<Input> InputSet::list() const {
  std::vector<Input> out;
  for (int i = 0; i < kInputCount; ++i) {
    if (drawn[static_cast<std::size_t>(i)]) {
      out.push_back(static_cast<Input>(i));
    }
  }
  return out;
}

InputSet InputSet::fit_only() {
  InputSet s;
  s.set(Input::kFit);
  return s;
}

InputSet InputSet::all() {
  InputSet s;
  s.drawn.fill(true);
  return s;
}

InputSet parse_input_set(const std::string& text) {
  if (text == "all") {
    return InputSet::all();
  }
  InputSet s;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const auto input = input_from_name(item);
    if (!input) {
      std::string known = "all";
      for (const auto n : kNames) {
        known += fmt::format(", {}", n);
      }
      throw Error(fmt::format("--inputs '{}': unknown input '{}' (known: {})", text, item, known));
    }
    s.set(*input);
    start = comma + 1;
  }
  return s;
}

std::string to_string(const InputSet& set) {
  std::string out;
  for (const Input i : set.list()) {
    out += (out.empty() ? "" : ",") + std::string(name(i));
  }
  return out;
}

void apply_spread_override(InputSpreads* s, const std::string& text) {
  const auto eq = text.find('=');
  const std::string key = text.substr(0, eq);
  const auto value = eq == std::string::npos ? std::nullopt : parse_double(text.substr(eq + 1));
  if (!value || !std::isfinite(*value) || *value < 0.0) {
    throw Error(fmt::format("--spread '{}': expected NAME=VALUE with a finite VALUE >= 0", text));
  }
  const double v = *value;
  if (key == "mass") {
    s->mass_kg = v;
  } else if (key == "stature") {
    s->stature_m = v;
  } else if (key == "scale") {
    s->scale_log = v;
  } else if (key == "temperature") {
    s->temperature_K = v;
  } else if (key == "wind-scale") {
    s->wind_scale_log = v;
  } else if (key == "wind-direction") {
    s->wind_direction_deg = v;
  } else if (key == "joints") {
    s->joint_deg.fill(v);
  } else if (const auto j = body::joint_from_name(key)) {
    s->joint_deg[static_cast<std::size_t>(*j)] = v;
  } else if (const auto r = body::joint_from_name("right_" + key)) {
    const auto l = body::joint_from_name("left_" + key);
    s->joint_deg[static_cast<std::size_t>(*r)] = v;
    s->joint_deg[static_cast<std::size_t>(*l)] = v;
  } else {
    throw Error(fmt::format(
        "--spread '{}': unknown input '{}' (mass, stature, scale, temperature, wind-scale, "
        "wind-direction, joints or a joint name)",
        text, key));
  }
}

Json spreads_json(const InputSpreads& s) {
  Json joints = Json::object();
  for (int j = 0; j < body::kJointCount; ++j) {
    joints[std::string(body::name(static_cast<body::Joint>(j)))] =
        s.joint_deg[static_cast<std::size_t>(j)];
  }
  return {{"mass_kg", s.mass_kg},
          {"stature_m", s.stature_m},
          {"joints_deg", joints},
          {"scale_log", s.scale_log},
          {"temperature_K", s.temperature_K},
          {"wind_scale_log", s.wind_scale_log},
          {"wind_direction_deg", s.wind_direction_deg}};
}

InputSeeds input_seeds(std::uint64_t draw_seed) {
  InputSeeds seeds{};
  seeds[0] = draw_seed;  // fit: the draw's own seed (header)
  for (int i = 1; i < kInputCount; ++i) {
    seeds[static_cast<std::size_t>(i)] = uncertainty::draw_seed(draw_seed, i);
  }
  return seeds;
}

simulation::FlightRequest draw_jumper(const simulation::FlightRequest& nominal,
                                      const InputSpreads& s, const InputSet& drawn,
                                      const InputSeeds& seeds) {
  simulation::FlightRequest d = nominal;
  const auto normal = [&](Input i) {
    GaussianSource g(seeds[static_cast<std::size_t>(i)]);
    return g.next();
  };
  if (drawn.has(Input::kFit)) {
    for (std::size_t i = 0; i < d.aero.models.size(); ++i) {
      d.aero.models[i] = perturbed_model(
          nominal.aero.models[i], i == 0 ? seeds[0] : draw_seed(seeds[0], static_cast<long>(i)));
    }
  }
  if (drawn.has(Input::kMass)) {
    d.jumper.mass_kg = nominal.jumper.mass_kg + s.mass_kg * normal(Input::kMass);
  }
  if (drawn.has(Input::kStature)) {
    d.jumper.stature_m = nominal.jumper.stature_m + s.stature_m * normal(Input::kStature);
  }
  if (drawn.has(Input::kPose)) {
    if (!d.jumper.pose_angles) {
      throw std::logic_error(
          "draw_jumper: the nominal pose is not resolved (with_resolved_jumper)");
    }
    GaussianSource g(seeds[static_cast<std::size_t>(Input::kPose)]);
    for (int j = 0; j < body::kJointCount; ++j) {
      d.jumper.pose_angles->angles_rad(j) +=
          deg_to_rad(s.joint_deg[static_cast<std::size_t>(j)]) * g.next();
    }
  }
  if (drawn.has(Input::kScale)) {
    d.aero.coefficient_scale =
        nominal.aero.coefficient_scale * std::exp(s.scale_log * normal(Input::kScale));
  }
  simulation::EnvironmentRequest& e = d.environment;
  if (drawn.has(Input::kTemperature)) {
    e.temperature_offset_K =
        nominal.environment.temperature_offset_K + s.temperature_K * normal(Input::kTemperature);
  }
  if (drawn.has(Input::kWindScale)) {
    e.wind_scale =
        nominal.environment.wind_scale * std::exp(s.wind_scale_log * normal(Input::kWindScale));
  }
  if (drawn.has(Input::kWindDirection)) {
    e.wind_direction_rad = nominal.environment.wind_direction_rad +
                           deg_to_rad(s.wind_direction_deg) * normal(Input::kWindDirection);
  }
  return d;
}

}  // namespace sitfly::uncertainty
