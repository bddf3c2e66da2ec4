// `sitfly sweep`: a grid of jumpers flown (and optionally Monte Carlo'd), written as
// sweep.csv, sweep.json and sweep.svg (docs/validation.md, "Sweeps").
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/montecarlo_options.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "common/error.hpp"
#include "report/sweep_figure.hpp"
#include "uncertainty/sweep.hpp"
#include "validation/validate.hpp"

namespace sitfly::cli {

int run_sweep(const Args& args) {
  namespace fs = std::filesystem;
  validation::FlightSetup setup;
  uncertainty::SweepOptions so;
  MonteCarloCli mco;
  std::string out_dir;
  std::vector<std::string> poses;
  // The flight options of simulate but the jumper's mass, stature and pose (the grid's)
  // and the mode (the sweep flies the vertical plane, as the Monte Carlo).
  constexpr unsigned kGroups = kAllFlightOptions & ~kJumper & ~kMode;
  po::options_description od("sweep options");
  add_flight_options(od, kGroups);
  od.add_options()                                                       //
      ("output,o", po::value(&out_dir)->required(), "output directory")  //
      ("mass", po::value<std::string>()->default_value("70"),
       "exit masses, kg: a value, a:b:step, or a list of them (60,80,100)")  //
      ("height", po::value<std::string>(),
       "statures, m: a value, a:b:step, or a list of them (default: the model's "
       "full_scale_length_m)")  //
      ("pose", po::value(&poses)->multitoken(),
       "body poses: names in data/poses or .toml files (default: the model's)");
  mco.add_to(od, false);
  po::positional_options_description pos;
  po::variables_map vm;
  if (!parse_options(args, "sitfly sweep --model FILE.json --mass LIST --height LIST -o DIR", od,
                     pos, vm)) {
    return 0;
  }
  const fs::path out(out_dir);
  if (!mco.merge.empty()) {
    const std::vector<fs::path> files(mco.merge.begin(), mco.merge.end());
    Json key;
    const auto points = uncertainty::merge_sweep_shards(files, &key);
    report::write_sweep(out, uncertainty::sweep_csv(points, key),
                        uncertainty::sweep_json(points, key));
    std::cout << fmt::format("merged {} shard files, {} points -> {}\n", files.size(),
                             points.size(), (out / "sweep.json").string());
    return 0;
  }
  if (vm.count("model") == 0U) {
    throw Error("--model is required (unless --merge)");
  }
  const FlightArguments flight = flight_arguments(vm, kGroups);
  setup.request = flight.request;
  apply_integrator_options(vm, &setup.numerics);
  const fs::path model_file(flight.model_files.front());
  const aero::Model& model = flight.request.aero.models.front();
  so.masses_kg = uncertainty::parse_range(vm["mass"].as<std::string>(), "--mass");
  so.statures_m = vm.count("height") != 0U
                      ? uncertainty::parse_range(vm["height"].as<std::string>(), "--height")
                      : std::vector<double>{simulation::stature_m(setup.request)};
  mco.apply(&so.montecarlo, &so.numerics, setup.numerics.step_s, setup.request.environment.wind);
  so.montecarlo.sobol_base = 0;
  so.threads = so.montecarlo.threads;
  so.shard_index = so.montecarlo.shard_index;
  so.shard_count = so.montecarlo.shard_count;
  so.montecarlo.shard_index = so.montecarlo.shard_count = 1;
  so.poses = poses.empty() ? std::vector<std::string>{model.pose} : poses;
  if (so.poses.front().empty()) {
    throw Error(fmt::format("{}: the model names no pose (give --pose)", model_file.string()));
  }
  Json provenance = validation::validation_provenance(model, model_file, {}, out, setup);
  provenance.erase("flight");  // mass, stature and pose are the grid's, numerics so.numerics
  provenance["drop_altitude_m"] = setup.request.initial.altitude_m;
  provenance["ground_altitude_m"] = setup.request.ground_altitude_m;
  Json choices = simulation::request_json(validation::flying(model, setup.request));
  for (const char* key : {"mass_kg", "stature_m", "pose", "drop_altitude_m", "ground_altitude_m",
                          "rate_model", "mode"}) {
    choices.erase(key);  // the grid's, above, in "montecarlo", the vertical plane
  }
  if (!choices.empty()) {
    provenance["flight"] = choices;  // the other choices that are not the defaults
  }
  provenance["montecarlo"] = uncertainty::montecarlo_flight_json(setup.request, so.numerics);
  so.progress = progress_reporter(
      so.shard_count > 1 ? fmt::format("sweep shard {}/{}", so.shard_index, so.shard_count)
                         : std::string("sweep"),
      mco.quiet);
  const auto points = uncertainty::run_sweep(model, setup, so);
  if (!mco.shard.empty()) {
    const fs::path file = uncertainty::write_sweep_shard(out, points, so, provenance);
    std::cout << fmt::format("shard {}/{}: {} points -> {}\n", so.shard_index, so.shard_count,
                             points.size(), file.string());
    return 0;
  }
  const Json key = uncertainty::sweep_key(so, provenance);
  const Json sweep = uncertainty::sweep_json(points, key);
  report::write_sweep(out, uncertainty::sweep_csv(points, key), sweep);
  std::cout << fmt::format("{} points ({} failed) -> {}\n", points.size(),
                           sweep.at("failed").get<long>(), (out / "sweep.json").string());
  return sweep.at("failed").get<long>() == 0 ? 0 : 1;
}

}  // namespace sitfly::cli
