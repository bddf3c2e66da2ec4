#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "campaign/campaign.hpp"
#include "common/atomic_write.hpp"
#include "common/text.hpp"
#include "common/units.hpp"
#include "identification/io.hpp"
#include "reduction/reduce.hpp"
#include "reduction/writer.hpp"
#include "report/report.hpp"
#include "uncertainty/montecarlo_flight.hpp"

namespace sitfly::pipeline {

namespace fs = std::filesystem;

namespace {

/// The Monte Carlo runs of one validated configuration into `out`: the jumper-level run
/// (montecarlo.json) and the fit alone beside it (montecarlo-fit.json), same seed,
/// default numerics, the flight's air (calm by default).
void run_montecarlos(const aero::Model& model, const fs::path& out, const Json& provenance,
                     const PipelineOptions& o, const std::function<void(const std::string&)>& say) {
  const uncertainty::MonteCarloNumerics mc_numerics;
  const simulation::FlightRequest& request = o.flight.request;
  Json mc_provenance = provenance;
  mc_provenance["montecarlo"] = uncertainty::montecarlo_flight_json(request, mc_numerics);
  const struct {
    long draws;
    long sobol;
    uncertainty::InputSet inputs;
    const char* stem;
  } runs[] = {{o.montecarlo_draws, std::min(o.sobol_base, o.montecarlo_draws),
               uncertainty::drawable_inputs(uncertainty::InputSet::all(), request.environment.wind),
               "montecarlo"},
              {o.fit_draws, 0, uncertainty::InputSet::fit_only(), "montecarlo-fit"}};
  for (const auto& run : runs) {
    if (run.draws <= 0) {
      OutputSet(out, run.stem).commit();  // an earlier run's draws go
      continue;
    }
    uncertainty::MonteCarloOptions mc;
    mc.draws = run.draws;
    mc.sobol_base = run.sobol;
    mc.inputs = run.inputs;
    mc.seed = o.seed;
    mc.threads = o.threads;
    mc.progress = o.montecarlo_progress;
    if (mc.progress) {
      mc.progress(0, mc.draws);  // this run's clock starts here (cli/progress.hpp)
    }
    const auto draws = uncertainty::run_montecarlo(model, o.flight, mc, mc_numerics);
    uncertainty::write_montecarlo(out, draws, mc, mc_provenance, run.stem);
    // The draws asked for, and the flights of the variance-share design beside them
    // (docs/validation.md: base x (inputs + 1) more), so the counts add up.
    const long flights = static_cast<long>(draws.size());
    say(fmt::format("monte carlo ({}): configuration {}: {}{} -> {}",
                    uncertainty::to_string(mc.inputs), model.configuration,
                    counted(run.draws, "draw"),
                    flights == run.draws
                        ? std::string()
                        : fmt::format(" (with the variance-share design of base {}: {} in all)",
                                      run.sobol, counted(flights, "flight")),
                    (out / (std::string(run.stem) + ".json")).string()));
  }
}

}  // namespace

PipelineResult run_pipeline(const fs::path& campaign_dir, const PipelineOptions& o) {
  const auto say = [&](const std::string& line) {
    if (o.progress) {
      o.progress(line);
    }
  };
  PipelineResult res;

  // 1. reduce
  const campaign::Campaign campaign = campaign::read_campaign(campaign_dir);
  res.campaign = campaign.name;
  res.identification_dir = o.output_root / "identification" / campaign.name;
  res.report_dir = o.output_root / "reports" / campaign.name;
  say(fmt::format("reduce: campaign {} ({})", campaign.name,
                  counted(static_cast<long long>(campaign.runs.size()), "run")));
  const reduction::Options reduce_options;
  const reduction::Result reduced = reduction::reduce_campaign(campaign, reduce_options);
  reduction::write_outputs(campaign, reduced, reduce_options, res.identification_dir);
  say(fmt::format("reduce: {} reduced, {} rejected, {} -> {}",
                  counted(static_cast<long long>(reduced.counts.points_reduced), "point"),
                  reduced.counts.points_rejected,
                  counted(static_cast<long long>(reduced.diagnostics.size()), "diagnostic"),
                  (res.identification_dir / "coefficients.csv").string()));

  // 2. identify. coefficients.csv and reduction.json are parsed once, here, and passed on
  // to the report.
  const fs::path coefficients = res.identification_dir / "coefficients.csv";
  const identification::IdentifyInputs reduced_files =
      identification::read_identify_inputs(coefficients);
  const identification::IdentifyFilesResult identified =
      identification::identify_files(reduced_files, res.identification_dir, {});
  for (const auto& c : identified.configurations) {
    const auto& t = c.model.trim;
    say(fmt::format(
        "identify: configuration {}: {} coefficients, trim {}", c.model.configuration,
        c.model.coefficients.size(),
        t.found ? fmt::format("{:.3f} deg (MRC)", rad_to_deg(t.alpha_rad)) : t.statement));
  }
  for (const auto& f : identified.not_identified) {
    res.not_identified.push_back(f.configuration);
    say(fmt::format("identify: configuration {}: not identified: {}", f.configuration, f.reason));
  }

  // 3. validate (+ Monte Carlo) each configuration
  const fs::path validation_dir = res.report_dir / "validation";
  res.pass = !identified.configurations.empty();
  for (const auto& c : identified.configurations) {
    const aero::Model& model = c.model;
    const fs::path model_file = res.identification_dir / (model.configuration + ".json");
    const fs::path table_file = res.identification_dir / (model.configuration + ".csv");
    const fs::path out = validation_dir / model.configuration;
    validation::ValidateOptions vo;
    vo.flight = o.flight;
    vo.table_csv = table_file;
    const Json provenance =
        validation::validation_provenance(model, model_file, table_file, out, o.flight);
    const validation::ValidationResult v = validation::validate(model, vo);
    validation::write_validation(out, model, v, vo, provenance);
    int passed = 0;
    for (const auto& check : v.checks) {
      passed += check.pass ? 1 : 0;
    }
    say(fmt::format("validate: configuration {}: {} ({} of {} checks pass); {}",
                    model.configuration, v.pass ? "pass" : "FAIL", passed, v.checks.size(),
                    v.stability.statement));
    res.verdicts.push_back({model.configuration, v.pass, v.stability.statement});
    res.pass = res.pass && v.pass;
    run_montecarlos(model, out, provenance, o, say);
  }

  // 4. report
  report::ReportInputs in;
  in.coefficients_csv = coefficients;
  in.reduction_json = res.identification_dir / "reduction.json";
  in.coefficients = reduced_files.coefficients;
  in.reduction = reduced_files.reduction;
  in.models_dir = res.identification_dir;
  in.validation_dirs = {validation_dir};
  in.provenance_base = res.report_dir;  // as `sitfly report -o DIR`
  res.report_html = report::write_report(in, res.report_dir);
  say("report: " + res.report_html.string());
  return res;
}

}  // namespace sitfly::pipeline
