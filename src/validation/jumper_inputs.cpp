#include "validation/jumper_inputs.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/sutherland.hpp"
#include "common/units.hpp"
#include "validation/montecarlo.hpp"

namespace sitfly::validation {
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
  seeds[0] = draw_seed;  // fit: as before the jumper inputs existed
  for (int i = 1; i < kInputCount; ++i) {
    seeds[static_cast<std::size_t>(i)] = validation::draw_seed(draw_seed, i);
  }
  return seeds;
}

JumperDraw draw_jumper(const JumperDraw& nominal, const InputSpreads& s, const InputSet& drawn,
                       const InputSeeds& seeds) {
  JumperDraw d = nominal;
  const auto normal = [&](Input i) {
    GaussianSource g(seeds[static_cast<std::size_t>(i)]);
    return g.next();
  };
  if (drawn.has(Input::kFit)) {
    d.model = perturbed_model(nominal.model, seeds[0]);
  }
  if (drawn.has(Input::kMass)) {
    d.mass_kg = nominal.mass_kg + s.mass_kg * normal(Input::kMass);
  }
  if (drawn.has(Input::kStature)) {
    d.stature_m = nominal.stature_m + s.stature_m * normal(Input::kStature);
  }
  if (drawn.has(Input::kPose)) {
    GaussianSource g(seeds[static_cast<std::size_t>(Input::kPose)]);
    for (int j = 0; j < body::kJointCount; ++j) {
      d.pose.angles_rad(j) += deg_to_rad(s.joint_deg[static_cast<std::size_t>(j)]) * g.next();
    }
  }
  if (drawn.has(Input::kScale)) {
    d.coefficient_scale = nominal.coefficient_scale * std::exp(s.scale_log * normal(Input::kScale));
  }
  if (drawn.has(Input::kTemperature)) {
    d.temperature_offset_K =
        nominal.temperature_offset_K + s.temperature_K * normal(Input::kTemperature);
  }
  if (drawn.has(Input::kWindScale)) {
    d.wind_scale = nominal.wind_scale * std::exp(s.wind_scale_log * normal(Input::kWindScale));
  }
  if (drawn.has(Input::kWindDirection)) {
    d.wind_direction_rad = nominal.wind_direction_rad +
                           deg_to_rad(s.wind_direction_deg) * normal(Input::kWindDirection);
  }
  return d;
}

atmosphere::AirState OffsetAtmosphere::at(double altitude_m) const {
  atmosphere::AirState s = standard_.at(altitude_m);
  const double t0 = s.temperature_K;
  const double t1 = t0 + offset_K_;
  if (!(t1 > 0.0)) {
    throw Error(fmt::format("temperature offset {} K gives {} K at {} m", format_double(offset_K_),
                            format_double(t1), format_double(altitude_m)));
  }
  // Pressure of the standard at the (pressure) altitude; perfect gas (US 1976 eqs. 42, 50).
  s.temperature_K = t1;
  s.density_kgm3 *= t0 / t1;
  s.speed_of_sound_mps *= std::sqrt(t1 / t0);
  s.dynamic_viscosity_Pas = sutherland_viscosity_Pas(t1);  // US 1976 eq. 51
  return s;
}

atmosphere::WindProfile transformed_wind(const atmosphere::WindProfile& profile, double scale,
                                         double direction_rad) {
  std::vector<atmosphere::WindKnot> knots = profile.knots();
  const double c = std::cos(direction_rad);
  const double s = std::sin(direction_rad);
  for (auto& k : knots) {
    const double n = k.wind_W_mps.x();
    const double e = k.wind_W_mps.y();
    // A heading turned clockwise by psi: (n, e) -> (n cos psi - e sin psi, n sin psi + e cos psi).
    k.wind_W_mps.x() = scale * (c * n - s * e);
    k.wind_W_mps.y() = scale * (s * n + c * e);
    k.wind_W_mps.z() *= scale;
  }
  return atmosphere::WindProfile(std::move(knots), "transformed wind profile");
}

}  // namespace sitfly::validation
