// `sitfly validate`: identified vs simulated, stability, Monte Carlo (docs/validation.md).
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/montecarlo_options.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "validation/validate.hpp"

namespace sitfly::cli {
namespace {

namespace fs = std::filesystem;

void print_montecarlo(const std::vector<uncertainty::DrawResult>& draws,
                      const uncertainty::MonteCarloOptions& mc) {
  for (const auto& m : uncertainty::summarise(draws, mc.altitudes_m, mc.draws)) {
    std::cout << fmt::format("monte carlo {:<20} mean {:>10} {}  95% [{}, {}]  ({} draws)\n",
                             m.name, format_double(m.mean, 5), m.unit, format_double(m.p2_5, 5),
                             format_double(m.p97_5, 5), m.count);
  }
  if (mc.sobol_base <= 0) {
    return;
  }
  std::cout << fmt::format("variance shares (first-order Sobol index, Saltelli 2010; base {}):\n",
                           mc.sobol_base);
  for (const auto& m :
       uncertainty::variance_shares(uncertainty::design(mc), draws, mc.altitudes_m)) {
    std::string line = fmt::format("  {:<20}", m.name);
    for (const auto& v : m.shares) {
      line += fmt::format(" {} {:.2f}", uncertainty::name(v.input), v.first_order);
    }
    std::cout << line << "\n";
  }
}

void print_checks(const validation::ValidationResult& r) {
  std::cout << fmt::format("{:<48} {:>12} {:>12} {:>11} {:>10}  {}\n", "check", "identified",
                           "simulated", "deviation", "tolerance", "verdict");
  for (const auto& c : r.checks) {
    const std::string tol = c.tolerance_kind == "relative"
                                ? format_double(100.0 * c.tolerance, 3) + " %"
                                : format_double(c.tolerance, 3) + " " + c.unit;
    const std::string dev = c.tolerance_kind == "relative"
                                ? format_double(100.0 * c.deviation, 3) + " %"
                                : format_double(c.deviation, 3);
    std::cout << fmt::format("{:<48} {:>12} {:>12} {:>11} {:>10}  {}\n",
                             c.name + " (" + c.unit + ")", format_double(c.identified, 6),
                             format_double(c.simulated, 6), dev, tol, c.pass ? "pass" : "FAIL");
  }
  std::cout << r.stability.statement << "\n";
  std::cout << "verdict: " << (r.pass ? "pass" : "FAIL") << "\n";
}

}  // namespace

int run_validate(const Args& args) {
  validation::ValidateOptions vo;
  uncertainty::MonteCarloOptions mc;
  uncertainty::MonteCarloNumerics mc_numerics;
  MonteCarloCli mco;
  std::string out_dir;
  bool no_table = false;
  po::options_description od("validate options");
  add_flight_options(od, kAllFlightOptions);
  od.add_options()                                                       //
      ("output,o", po::value(&out_dir)->required(), "output directory")  //
      ("check-table", po::value<std::string>(),
       "tabulated model to check (default: <configuration>.csv beside the model)")(
          "no-check-table", po::bool_switch(&no_table), "do not check a tabulated model")  //
      ("max-mach",
       checked(&vo.flight.numerics.max_mach, positive())
           ->default_value(vo.flight.numerics.max_mach),
       "report the time above this Mach number")  //
      ("stability-altitude",
       checked(&vo.stability.altitude_m, finite())->default_value(vo.stability.altitude_m),
       "altitude of the linearisation, m")  //
      ("tol-speed",
       checked(&vo.tolerances.speed_rel, positive())->default_value(vo.tolerances.speed_rel),
       "relative tolerance of the speeds")  //
      ("tol-fall-time",
       checked(&vo.tolerances.fall_time_rel, positive())
           ->default_value(vo.tolerances.fall_time_rel),
       "relative tolerance of the fall time")  //
      ("tol-drift",
       checked(&vo.tolerances.drift_rel, positive())->default_value(vo.tolerances.drift_rel),
       "relative tolerance of the drift")  //
      ("tol-alpha",
       checked(&vo.tolerances.trim_alpha_deg, positive())
           ->default_value(vo.tolerances.trim_alpha_deg),
       "tolerance of the mean angle of attack, deg");
  mco.add_to(od, true);
  po::positional_options_description pos;
  po::variables_map vm;
  if (!parse_options(args, "sitfly validate --model FILE.json [options] -o DIR", od, pos, vm)) {
    return 0;
  }
  const fs::path out(out_dir);
  if (!mco.merge.empty()) {
    std::vector<fs::path> files(mco.merge.begin(), mco.merge.end());
    Json provenance;
    const auto draws = uncertainty::merge_shards(files, &mc, &provenance);
    uncertainty::write_montecarlo(out, draws, mc, provenance);
    std::cout << fmt::format("merged {} shard files, {} runs -> {}\n", files.size(), draws.size(),
                             (out / "montecarlo.json").string());
    return 0;
  }
  if (vm.count("model") == 0U) {
    throw Error("--model is required (unless --merge)");
  }
  const FlightArguments flight = flight_arguments(vm, kAllFlightOptions);
  vo.flight.request = flight.request;
  apply_integrator_options(vm, &vo.flight.numerics);
  mco.apply(&mc, &mc_numerics, vo.flight.numerics.step_s, flight.request.environment.wind);
  const fs::path model_file(flight.model_files.front());
  const aero::Model& model = flight.request.aero.models.front();
  if (vm.count("check-table") != 0U) {
    vo.table_csv = vm["check-table"].as<std::string>();
  } else if (!no_table) {
    const fs::path beside = model_file.parent_path() / (model.configuration + ".csv");
    if (fs::exists(beside)) {
      vo.table_csv = beside;
    }
  }
  if (mc.draws > 0) {
    (void)uncertainty::nominal_request(model, vo.flight);  // refused before any output
  }
  const Json provenance =
      validation::validation_provenance(model, model_file, vo.table_csv, out, vo.flight);
  Json mc_provenance = provenance;
  mc_provenance["montecarlo"] = uncertainty::montecarlo_flight_json(vo.flight.request, mc_numerics);
  if (!mco.shard.empty()) {
    if (mc.draws <= 0) {
      throw Error("--shard needs --montecarlo N > 0");
    }
    mc.progress = progress_reporter(
        fmt::format("monte carlo shard {}/{}", mc.shard_index, mc.shard_count), mco.quiet);
    const auto draws = uncertainty::run_montecarlo(model, vo.flight, mc, mc_numerics);
    const fs::path file = uncertainty::write_montecarlo_shard(out, draws, mc, mc_provenance);
    std::cout << fmt::format("shard {}/{}: {} runs -> {}\n", mc.shard_index, mc.shard_count,
                             draws.size(), file.string());
    return 0;
  }
  const validation::ValidationResult result = validation::validate(model, vo);
  validation::write_validation(out, model, result, vo, provenance);
  print_checks(result);
  if (mc.draws > 0) {
    mc.progress = progress_reporter("monte carlo", mco.quiet);
    const auto draws = uncertainty::run_montecarlo(model, vo.flight, mc, mc_numerics);
    uncertainty::write_montecarlo(out, draws, mc, mc_provenance);
    print_montecarlo(draws, mc);
  } else {
    OutputSet(out, "montecarlo").commit();  // an earlier run's Monte Carlo goes
  }
  return result.pass ? 0 : 4;
}

}  // namespace sitfly::cli
