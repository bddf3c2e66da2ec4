// `sitfly log LOG -o DIR [--mass KG] [--model M.json [--height M]]`: a real jump log
// (FlySight 1 CSV or FlySight 2 TRACK.CSV) read, cut into events, its drag and lift areas
// and the wind identified (src/jumplog/jumplog.hpp); with --model, the tunnel-identified
// jumper flown from its exit and held against it (src/validation/log_comparison.hpp;
// docs/jumplog.md). Writes DIR/jump.csv, DIR/jump.json (and DIR/comparison.csv) together.
// Exit status 3 when the log holds no jump (the files are still written).
#include <iostream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"
#include "jumplog/jumplog.hpp"
#include "jumplog/wind_comparison.hpp"
#include "validation/log_comparison.hpp"
#include "validation/log_files.hpp"

namespace sitfly::cli {

/// Exit status of `sitfly log` for a log without a jump (README, "Bad input").
constexpr int kNoJumpStatus = 3;

namespace {

/// The console's account of one analysed log (stdout: results; diagnostics go to stderr).
void print_summary(const jumplog::Analysis& a, const validation::LogComparison* comparison,
                   const std::string& dir) {
  std::cout << fmt::format("{}: {} rows, {}\n", a.track.source, a.track.samples.size(),
                           a.events.statement);
  if (a.events.jump) {
    std::cout << fmt::format(
        "exit {} s at {} m, deployment {} s at {} m, freefall {} s\n",
        format_double(a.events.exit.t_s, 5), format_double(a.events.exit.altitude_m, 5),
        format_double(a.events.deployment.t_s, 5), format_double(a.events.deployment.altitude_m, 5),
        format_double(a.events.freefall_time_s, 4));
    for (const auto& c : a.circling) {
      std::cout << fmt::format("{} wind: {}\n", jumplog::name(c.flight), c.statement);
    }
    std::cout << "phases: " << a.phases.statement << "\n";
  }
  if (a.fit && a.fit->ok) {
    const jumplog::FitResult& f = *a.fit;
    // The quantity asked for: m^2 with --mass, else the mass-free area per kg.
    std::cout << (a.mass_kg ? fmt::format("drag area {} +- {} m^2 at {} kg",
                                          format_double(*a.mass_kg * f.drag_area_per_kg_m2pkg, 4),
                                          format_double(*a.mass_kg * f.u_drag_area_per_kg_m2pkg, 2),
                                          format_double(*a.mass_kg, 4))
                            : fmt::format("drag area per kg {} +- {} m^2/kg",
                                          format_double(f.drag_area_per_kg_m2pkg, 4),
                                          format_double(f.u_drag_area_per_kg_m2pkg, 2)))
              << "; " << f.residual_statement << "\n";
  }
  if (comparison != nullptr) {
    std::cout << "comparison: " << comparison->statement << "\n";
  }
  std::cout << fmt::format("{}: jump.csv, jump.json{}\n", dir,
                           comparison != nullptr ? ", comparison.csv" : "");
}

}  // namespace

int run_log(const Args& args) {
  po::options_description opts("log options");
  std::vector<std::string> logs;
  std::string out_dir;
  double mass_kg = 0.0;
  bool no_baro = false;
  std::string drag = "per-band";
  std::string model_file;
  std::string comparison_wind = "identified";
  double height_m = std::numeric_limits<double>::quiet_NaN();
  jumplog::AnalysisOptions o;
  opts.add_options()("log", po::value(&logs)->required()->multitoken(),
                     "FlySight 1 CSV or FlySight 2 TRACK.CSV (SENSOR.CSV beside it is used); "
                     "several: each into DIR/jump-<k>, their winds side by side in DIR/winds.csv "
                     "and DIR/winds.json")("output,o", po::value(&out_dir)->required(),
                                           "output directory")(
      "mass", checked(&mass_kg, positive()),
      "exit mass, kg (drag and lift areas in m^2; else per kg)")(
      "no-baro", po::bool_switch(&no_baro), "density from US 1976 even when BARO is present")(
      "drag", po::value(&drag)->default_value(drag),
      "drag area per-band (piecewise linear in altitude on the wind's knots) | constant")(
      "wind-knot-spacing", checked(&o.fit.wind_knot_spacing_m, positive())->default_value(500.0),
      "altitude between the identified wind's knots, m")(
      "smoothing", checked(&o.events.smoothing_half_window_s, positive())->default_value(1.0),
      "half window of the acceleration smoother, s")(
      "model", po::value(&model_file),
      "identified model <configuration>.json: fly it from the log's exit and compare")(
      "comparison-wind", po::value(&comparison_wind)->default_value(comparison_wind),
      "wind the --model jumper is flown through: identified | calm")(
      "height", checked(&height_m, positive()),
      "stature of the jumper flown with --model, m (default: the model's full_scale_length_m)");
  po::positional_options_description pos;
  pos.add("log", -1);
  po::variables_map vm;
  if (!parse_options(args,
                     "sitfly log LOG [LOG...] -o DIR [--mass KG] [--model M.json [--height M]]",
                     opts, pos, vm)) {
    return 0;
  }
  if (vm.count("mass") != 0U) {
    o.mass_kg = mass_kg;
  }
  if (drag != "per-band" && drag != "constant") {
    throw Error(fmt::format("--drag: unknown '{}' (per-band, constant)", drag));
  }
  o.fit.drag_per_band = drag == "per-band";
  o.use_baro = !no_baro;
  if (vm.count("height") != 0U && model_file.empty()) {
    throw Error("--height needs --model");
  }
  if (comparison_wind != "identified" && comparison_wind != "calm") {
    throw Error(fmt::format("--comparison-wind: unknown '{}' (identified, calm)", comparison_wind));
  }
  const std::optional<aero::Model> model =
      model_file.empty() ? std::nullopt : std::optional(aero::read_model_json(model_file));
  const Json provenance{{"tool", std::string(kToolName)},
                        {"version", std::string(kToolVersion)},
                        {"arguments", args}};
  const std::filesystem::path top(out_dir);
  OutputSet out(top, "log");  // a rerun without --model removes comparison.csv
  std::vector<jumplog::Analysis> analyses;
  analyses.reserve(logs.size());
  bool all_jumps = true;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const std::string& log = logs[k];
    const std::filesystem::path dir = logs.size() == 1 ? top : top / fmt::format("jump-{}", k + 1);
    jumplog::Analysis& a = analyses.emplace_back(jumplog::analyse(jumplog::read_track(log), o));
    validation::LogComparisonSetup setup;
    setup.flight.aero.model_source = model_file;
    setup.flight.jumper.stature_m = height_m;
    setup.calm_air = comparison_wind == "calm";
    const validation::LoggedJump files =
        validation::logged_jump(a, model ? &*model : nullptr, setup, provenance);
    const std::optional<validation::LogComparison>& comparison = files.comparison;
    out.stage(dir / "jump.csv", files.jump_csv);
    out.stage(dir / "jump.json", dump_json(files.jump_json));
    if (files.comparison_csv) {
      out.stage(dir / "comparison.csv", *files.comparison_csv);
    }
    for (const auto& d : a.diagnostics) {
      std::cerr << to_string(d) << "\n";
    }
    print_summary(a, comparison ? &*comparison : nullptr, dir.string());
    all_jumps = all_jumps && a.events.jump;
  }
  if (logs.size() > 1) {
    std::vector<const jumplog::Analysis*> ptrs;
    for (const auto& a : analyses) {
      ptrs.push_back(&a);
    }
    const jumplog::WindComparison winds = jumplog::compare_winds(ptrs);
    out.stage(top / "winds.csv", jumplog::winds_csv(winds));
    out.stage(top / "winds.json", dump_json(jumplog::winds_json(winds, provenance)));
    for (std::size_t k = 0; k + 1 < winds.jumps.size(); ++k) {
      std::cout << fmt::format(
          "winds of {} and {} ({} h apart): rms difference {} m/s over {} altitudes, rms z {}\n",
          winds.jumps[k], winds.jumps[k + 1],
          format_double(winds.hours_after_first[k + 1] - winds.hours_after_first[k], 3),
          format_double(winds.rms_difference_mps[k], 3), winds.rows_compared[k],
          format_double(winds.rms_z[k], 3));
    }
  }
  out.commit();
  std::cout << fmt::format("wrote {}\n", out_dir);
  return all_jumps ? 0 : kNoJumpStatus;
}

}  // namespace sitfly::cli
