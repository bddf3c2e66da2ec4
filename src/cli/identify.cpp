// `sitfly identify COEFFICIENTS_CSV -o DIR`: identified models per configuration
// (src/identification/io.hpp; docs/identification.md).
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "common/text.hpp"
#include "identification/io.hpp"

namespace sitfly::cli {
namespace {

/// Exit status when some configurations could not be identified (README "Bad input").
constexpr int kNotIdentifiedStatus = 5;

std::vector<aero::StructureKind> parse_families(const std::string& text) {
  std::vector<aero::StructureKind> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto family = identification::family_from_name(item);
    if (!family) {
      throw Error(
          fmt::format("--candidates: unknown family '{}' (fourier, polynomial, "
                      "crossflow, polar)",
                      item));
    }
    out.push_back(*family);
  }
  if (out.empty()) {
    throw Error("--candidates: give at least one family");
  }
  return out;
}

}  // namespace

int run_identify(const Args& args) {
  po::options_description opts("identify options");
  std::string csv;
  std::string out_dir;
  std::string campaign;
  std::string candidates = "fourier,polynomial,crossflow,polar";
  std::string criterion = "bic";
  std::string loss = "none";
  std::string averaging = "bic";
  bool no_zero = false;
  bool no_joint = false;
  std::vector<std::string> fixed;
  identification::IdentifyFilesOptions o;
  double reference_area_m2 = 0.25;
  double reference_length_m = 0.5;
  opts.add_options()("coefficients", po::value(&csv)->required(), "coefficients.csv")(
      "output,o", po::value(&out_dir)->required(), "output directory")(
      "campaign", po::value(&campaign), "campaign name (default: from reduction.json)")(
      "candidates", po::value(&candidates)->default_value(candidates),
      "structure families tried, comma separated")(
      "max-fourier-order",
      checked(&o.identify.selection.max_fourier_order, integer_at_least(0))->default_value(4),
      "highest harmonic tried")(
      "max-polynomial-order",
      checked(&o.identify.selection.max_polynomial_order, integer_at_least(0))->default_value(5),
      "highest polynomial degree tried")(
      "criterion", po::value(&criterion)->default_value(criterion), "bic | aicc | cv | pse")(
      "parsimony", checked(&o.identify.selection.parsimony, non_negative())->default_value(1.0),
      "multiplier of the parsimony margin (0: plain minimum)")(
      "averaging", po::value(&averaging)->default_value(averaging),
      "model-averaging weights: bic | aicc | none (none: fly the selected structure alone)")(
      "min-weight",
      checked(&o.identify.min_weight, interval(0.0, 1.0, false, true))->default_value(1e-3),
      "members of the average below this weight are left out")("no-zero", po::bool_switch(&no_zero),
                                                               "do not offer the zero structure")(
      "no-joint-crossflow", po::bool_switch(&no_joint),
      "do not try the joint cross-flow fit of Cx and Cz")(
      "loss", po::value(&loss)->default_value(loss), "none | huber | cauchy")(
      "loss-scale", checked(&o.identify.selection.fit.loss_scale, positive())->default_value(2.0),
      "robust-loss scale in units of each point's u")(
      "structure", po::value(&fixed)->composing(),
      "fix a structure, e.g. Cm=fourier-2, Cy=zero, Cx=crossflow-joint (repeatable)")(
      "grid-step", checked(&o.grid_step_deg, positive())->default_value(1.0),
      "step of DIR/<configuration>.csv, deg")(
      "reference-area", checked(&reference_area_m2, positive())->default_value(0.25),
      "S, m^2, without reduction.json (with it: must equal its value)")(
      "reference-length", checked(&reference_length_m, positive())->default_value(0.5),
      "h, m, without reduction.json (with it: must equal its value)");
  po::variables_map vm;
  if (!parse_options_with_positional(args, "sitfly identify COEFFICIENTS_CSV -o DIR [options]",
                                     opts, "coefficients", vm)) {
    return 0;
  }
  o.campaign_name = campaign;
  if (!vm["reference-area"].defaulted()) {
    o.reference_area_m2 = reference_area_m2;
  }
  if (!vm["reference-length"].defaulted()) {
    o.reference_length_m = reference_length_m;
  }
  o.identify.selection.families = parse_families(candidates);
  const auto crit = identification::criterion_from_name(criterion);
  if (!crit) {
    throw Error(fmt::format("--criterion: unknown '{}' (bic, aicc, cv, pse)", criterion));
  }
  o.identify.selection.criterion = *crit;
  const auto averaging_kind = identification::averaging_from_name(averaging);
  if (!averaging_kind) {
    throw Error(fmt::format("--averaging: unknown '{}' (bic, aicc, none)", averaging));
  }
  o.identify.averaging = *averaging_kind;
  o.identify.selection.include_zero = !no_zero;
  o.identify.joint_crossflow = !no_joint;
  const auto loss_kind = identification::loss_from_name(loss);
  if (!loss_kind) {
    throw Error(fmt::format("--loss: unknown '{}' (none, huber, cauchy)", loss));
  }
  o.identify.selection.fit.loss = *loss_kind;
  for (const auto& f : fixed) {
    const auto eq = f.find('=');
    const auto c = aero::coefficient_from_name(f.substr(0, eq));
    const auto s = eq == std::string::npos ? std::nullopt : aero::parse_structure(f.substr(eq + 1));
    if (!c || !s) {
      throw Error(
          fmt::format("--structure '{}': expected COEFFICIENT=STRUCTURE, e.g. "
                      "Cm=fourier-2",
                      f));
    }
    o.identify.fixed[*c] = *s;
  }
  const auto res = identification::identify_files(csv, out_dir, o);
  for (const auto& d : res.diagnostics) {
    std::cerr << to_string(d) << "\n";
  }
  for (const auto& r : res.configurations) {
    std::string line = fmt::format("{}:", r.model.configuration);
    for (const auto& [c, cm] : r.model.coefficients) {
      line += fmt::format(" {}={}", aero::name(c), cm.structure.label());
    }
    std::cout << line << "; " << r.model.trim.statement << "\n";
  }
  std::cout << fmt::format("wrote {} to {} ({})\n",
                           counted(static_cast<long long>(res.written.size()), "file"), out_dir,
                           counted(static_cast<long long>(res.diagnostics.size()), "diagnostic"));
  if (!res.not_identified.empty()) {
    std::string names;
    for (const auto& f : res.not_identified) {
      names += (names.empty() ? "" : ", ") + f.configuration;
    }
    std::cerr << fmt::format(
        "sitfly identify: not identified: {} (listed in {}/identification.json)\n", names, out_dir);
    return kNotIdentifiedStatus;
  }
  return 0;
}

}  // namespace sitfly::cli
