#include "simulation/jumper_flight.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "common/error.hpp"

namespace sitfly::simulation {
namespace {

bool looks_like_file(const std::string& arg) {
  return arg.find('/') != std::string::npos || std::filesystem::path(arg).extension() == ".toml";
}

// A configuration schedule over configurations of different poses, flown with one
// pose's mass geometry (header, "Schedules that disagree").
void schedule_pose_diagnostic(const JumperFlightSetup& setup, const std::string& pose_flown,
                              std::vector<Diagnostic>* out) {
  if (setup.models.size() < 2) {
    return;
  }
  // Without a schedule the first configuration is flown throughout.
  std::vector<bool> blended(setup.models.size(), false);
  blended[0] = true;
  if (setup.schedule) {
    blended[0] = setup.schedule->knots.empty();
    for (const auto& [t, idx] : setup.schedule->knots) {
      blended.at(static_cast<std::size_t>(idx)) = true;
    }
  }
  std::string list;
  const std::string* first_pose = nullptr;
  bool differ = false;  // the blended configurations name different poses
  for (std::size_t i = 0; i < setup.models.size(); ++i) {
    if (!blended[i]) {
      continue;
    }
    const aero::Model& m = setup.models[i];
    list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", m.configuration,
                        m.pose.empty() ? "no pose" : m.pose);
    differ = differ || (first_pose != nullptr && m.pose != *first_pose);
    first_pose = first_pose == nullptr ? &m.pose : first_pose;
  }
  if (differ) {
    out->push_back(
        {"", 0, "", "schedule_without_pose_schedule",
         fmt::format("the configuration schedule flies {} but the mass geometry is the pose {} "
                     "throughout (no pose schedule): the aerodynamics change, the inertia and "
                     "the centre of mass do not; give --pose-schedule to move the body too",
                     list, pose_flown)});
  }
}

}  // namespace

std::shared_ptr<const AeroModel> make_identified_aero(const aero::Model& model,
                                                      IdentifiedAero::Options options,
                                                      double stature_m,
                                                      Compressibility compressibility) {
  options.stature_m = stature_m;
  auto identified = std::make_shared<const IdentifiedAero>(model, options);
  if (compressibility == Compressibility::kNone) {
    return identified;
  }
  const Eigen::Vector3d p_RoMrc_B_m = identified->p_RoMrc_B_m();
  return std::make_shared<const CompressibleAero>(std::move(identified), p_RoMrc_B_m);
}

IdentifiedAero::Options with_body_rate_model(IdentifiedAero::Options options,
                                             const body::Jumper& jumper,
                                             const body::JointVector& angles_rad,
                                             const Eigen::Vector3d& p_RoCm_B_m) {
  options.body =
      std::make_shared<const BodyCrossflow>(BodyCrossflow::of_jumper(jumper, angles_rad));
  options.p_RoCm_B_m = p_RoCm_B_m;
  return options;
}

JumperFlight build_jumper_flight(const JumperFlightSetup& setup) {
  if (setup.models.empty()) {
    throw Error("jumper flight: no identified model given");
  }
  const aero::Model& first = setup.models.front();
  JumperFlight f;
  f.stature_m = std::isnan(setup.stature_m) ? first.reference.full_scale_length_m : setup.stature_m;

  // Mass geometry: a fixed pose, or a pose schedule.
  const auto jumper = std::make_shared<const body::Jumper>(
      body::make_jumper(setup.mass_kg, f.stature_m, setup.jumper));
  const std::filesystem::path pose_dir =
      setup.pose_directory.empty() ? body::default_pose_directory() : setup.pose_directory;
  std::optional<MassModel> mass;
  if (!setup.pose_schedule.empty()) {
    const auto schedule = std::make_shared<const body::PoseSchedule>(
        body::read_pose_schedule(setup.pose_schedule, pose_dir));
    f.mass_input_file = setup.pose_schedule;
    mass.emplace(std::function<body::MassState(double)>(
        [jumper, schedule](double t) { return body::mass_state(*jumper, *schedule, t); }));
  } else {
    const std::string pose_name = setup.pose.empty() ? first.pose : setup.pose;
    if (pose_name.empty()) {
      throw Error(fmt::format("{}: the model names no pose; give --pose",
                              setup.model_source.empty() ? "configuration " + first.configuration
                                                         : setup.model_source));
    }
    schedule_pose_diagnostic(setup, pose_name, &f.diagnostics);
    const bool file = looks_like_file(pose_name);
    f.pose = file ? body::read_pose(pose_name) : body::find_pose(pose_name, pose_dir);
    f.mass_input_file = file ? std::filesystem::path(pose_name) : pose_dir / (pose_name + ".toml");
    body::MassState ms;
    ms.properties = body::mass_properties(*jumper, *f.pose);
    mass.emplace(ms);
  }

  // The rate and sideslip loads: the body's own segments in the flown pose, with the
  // derivatives taken at the static trim about its centre of mass (identified_aero.hpp,
  // "Body model"), or the linear estimates.
  IdentifiedAero::Options aero_options = setup.aero;
  if (setup.rate_model == RateModel::kBody) {
    if (f.pose) {
      aero_options = with_body_rate_model(aero_options, *jumper, f.pose->angles_rad,
                                          mass->at(0.0).properties.com_m);
    } else {
      f.diagnostics.push_back(
          {"", 0, "", "rate_model_strip",
           "the body's cross-flow model needs a fixed pose: with a pose schedule the rate and "
           "sideslip loads are the linear strip and axisymmetric estimates (--rate-model strip)"});
    }
  }

  // Aerodynamics at the jumper's scale.
  std::vector<std::shared_ptr<const AeroModel>> adapters;
  std::vector<std::string> names;
  for (const auto& m : setup.models) {
    adapters.push_back(make_identified_aero(m, aero_options, f.stature_m, setup.compressibility));
    names.push_back(m.configuration);
  }
  std::shared_ptr<const AeroModel> aero = adapters.front();
  if (adapters.size() > 1 || setup.schedule) {
    aero = std::make_shared<const BlendedAero>(adapters, names,
                                               setup.schedule.value_or(ConfigurationSchedule{}));
  }

  f.scenario.dynamics =
      std::make_shared<const Dynamics>(std::move(*mass), aero, setup.environment, setup.mode);
  f.scenario.initial = setup.initial;
  f.scenario.open_altitude_m = setup.open_altitude_m;
  f.scenario.ground_altitude_m = setup.ground_altitude_m;
  f.mass = f.scenario.dynamics->mass().at(0.0).properties;
  return f;
}

}  // namespace sitfly::simulation
