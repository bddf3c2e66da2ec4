// The HTML report of a campaign: one self-contained page (inline CSS and inline SVG
// figures, no scripts, no network) that shows the whole chain from tunnel to flight.
//
// Contents, per the paper (Hacker et al., sit-fly study) where a figure has a number:
//   - Cx, Cz, Cm vs approach angle for every configuration: reduced tunnel points with
//     their combined standard uncertainty as error bars, the identified curve and its
//     1-sigma band (figs. 8-10), and the polar Cz vs Cx (fig. 11);
//   - per validated configuration: body angle (theta) and angle of attack vs time
//     (fig. 14), the trajectory, altitude vs horizontal distance (fig. 15), the body-axis
//     velocities U(t) and W(t) (fig. 16), speed vs altitude against the quasi-steady
//     terminal velocity, and Monte Carlo histograms;
//   - tables: identified parameters with standard deviations, trim, the agreement table
//     (identified vs simulated, tolerance, verdict), stability eigenvalues, Monte Carlo
//     statistics: the jumper-level interval beside the fit-only one, and each input's
//     share of the variance (first-order and total Sobol indices);
//   - per jump log (`sitfly log` outputs, docs/jumplog.md): vertical speed vs altitude
//     (the log, the tunnel model flown from its exit, the quasi-steady speed), drag area
//     vs time with the freefall's flight phases as named spans, the ground track with the
//     identified wind, the wind against altitude (the climb's and the canopy's circling
//     winds per band, the freefall's knots, each with its 1-sigma band), and the tables of
//     jump.json;
//   - per run of `sitfly log` over several jumps (winds.json): their winds against altitude
//     on one figure with their 1-sigma bands, and each pair's difference with its band.
//
// The stage reads only files the other stages write (report_io.cpp) into ReportData,
// and renders that (report.cpp); the same data give the same bytes. Every figure is an
// <svg> with an id listed in ReportData::figure_ids() order, so tests can check that
// the page holds every figure it promises.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aero/model.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "report/inputs.hpp"

namespace sitfly::report {

/// The coefficients the report draws from the tunnel points: Cx, Cz, Cm (figs. 8-11).
inline constexpr std::array<aero::Coefficient, 3> kReportedCoefficients = {
    aero::Coefficient::Cx, aero::Coefficient::Cz, aero::Coefficient::Cm};

/// One reduced tunnel point (columns of coefficients.csv, contract 1): the coefficients
/// of kReportedCoefficients and their combined standard uncertainties (the others 0).
struct ReducedPoint {
  double alpha_deg = 0.0;
  aero::PerCoefficient<double> C;
  aero::PerCoefficient<double> u;
};

/// The columns of trajectory.csv the figures use (SI, angles in degrees).
struct Trajectory {
  std::vector<double> t_s, north_m, east_m, altitude_m, U_mps, W_mps, theta_deg, alpha_deg,
      airspeed_mps;
};

struct ConfigurationReport {
  std::string id;
  std::string description;
  std::string pose;
  std::optional<aero::Model> model;
  std::vector<ReducedPoint> points;
  std::optional<Validation> validation;             ///< validation.json (docs/validation.md)
  std::optional<Trajectory> trajectory;             ///< the 6-DOF run of the validation
  std::optional<MonteCarloSummary> montecarlo;      ///< montecarlo.json (summary)
  std::optional<CsvTable> montecarlo_draws;         ///< montecarlo.csv (one row per draw)
  std::optional<MonteCarloSummary> montecarlo_fit;  ///< montecarlo-fit.json (the fit alone)
};

/// The outputs of one `sitfly log` run (docs/jumplog.md): its page of the report.
struct LogReport {
  std::string dir;   ///< the directory as given (the section's title)
  JumpSummary jump;  ///< jump.json
  /// jump.csv columns the figures use (NaN where a field is empty: not defined).
  std::vector<double> t_s, altitude_m, v_down_mps, drag_area_m2, north_m, east_m;
  std::vector<bool> usable;  ///< the flags column is empty
  bool per_kg = false;       ///< no mass: drag_area_m2 holds CdS/m (m^2/kg) (jump.per_kg)
  /// comparison.csv (with --model): altitude_m, log, simulated, quasi-steady, matched.
  std::vector<std::vector<double>> comparison;
};

/// The outputs of one `sitfly log LOG1 LOG2 ... -o DIR` run of several jumps: winds.json,
/// the page that puts their winds side by side (each jump's own page is a LogReport of
/// DIR/jump-<k>).
struct WindsReport {
  std::string dir;  ///< the directory as given
  WindsComparison winds;
};

struct ReportData {
  std::string campaign;
  std::string description;
  std::vector<ConfigurationReport> configurations;
  std::vector<LogReport> logs;       ///< `sitfly report --log DIR`, in the order given
  std::vector<WindsReport> winds;    ///< each --log DIR of several jumps, in the order given
  Json provenance = Json::object();  ///< inputs and their SHA-256, tool version
  /// What the page would show but whose input was not found, one line each (e.g.
  /// "reduced tunnel points: no coefficients.csv ..."): listed on the page and by
  /// `sitfly report` on stderr; the captions of the figures concerned say it too.
  std::vector<std::string> missing;

  /// Ids of every figure the page will hold, in page order.
  std::vector<std::string> figure_ids() const;
};

/// Where the report's inputs are. Missing optional files leave sections out (the page
/// says so, ReportData::missing); a file that exists but cannot be read, or lacks a key
/// its format writes, throws sitfly::Error naming the file and the key (typed reads:
/// inputs.hpp). Inputs whose provenance disagrees are refused (sitfly::Error naming both
/// files): a coefficients.csv or reduction.json whose SHA-256 is not the one a model's
/// provenance names, a validation or Monte Carlo output of another model than the
/// configuration's <configuration>.json, a validation of a configuration not
/// identified, a `sitfly log` folder whose comparison.csv jump.json does not announce.
struct ReportInputs {
  std::filesystem::path coefficients_csv;  ///< reduce's coefficients.csv (may be empty)
  std::filesystem::path reduction_json;    ///< reduce's reduction.json (may be empty)
  /// The same two files already parsed (the pipeline parses each once, for identify and
  /// the report): when set, read instead of the file at the path above, which still names
  /// the input in messages and is hashed into the provenance.
  std::optional<CsvTable> coefficients;
  std::optional<Json> reduction;
  std::filesystem::path models_dir;  ///< identify's output: <configuration>.json
  /// validate's outputs, each either one `sitfly validate -o DIR` folder (validation.json
  /// names its configuration) or a folder of <configuration>/ subfolders (the pipeline's).
  std::vector<std::filesystem::path> validation_dirs;
  /// `sitfly log` output directories (jump.json, jump.csv, comparison.csv when present), or
  /// of a run over several logs (winds.json and jump-1/ ... jump-N/, one per jump of it).
  std::vector<std::filesystem::path> log_dirs;
  /// Input paths in the provenance are written relative to this directory (so the
  /// report's bytes do not depend on where the tree lives); empty: as given.
  std::filesystem::path provenance_base;
};

/// Fill in coefficients_csv and reduction_json when they are empty: the files in
/// models_dir when there, else those identification.json's provenance names (identify
/// records its inputs relative to its output folder), when they exist. reduction.json
/// is taken beside the coefficients.csv found, else beside the models.
void find_reduction_files(ReportInputs& inputs);

/// Read everything the report shows. Configurations are those of the campaign block of
/// reduction.json when given, else every model file found, sorted by id.
ReportData load_report_data(const ReportInputs& inputs);

/// The rendered page and its figures.
struct RenderedReport {
  std::string html;  ///< UTF-8, XHTML-style well formed (every element closed)
  std::vector<std::pair<std::string, std::string>> figures;  ///< (id, SVG text), page order
};

/// Render the page; each figure is inlined in the page and also returned on its own.
RenderedReport render_report(const ReportData& data);

/// load_report_data + render + write `out_dir/report.html` and each figure as
/// `out_dir/figures/<id>.svg` (atomically, as one OutputSet owning out_dir's "report"
/// set: the figures of an earlier report that this one does not draw are removed).
/// Returns the page path; `missing` (when given) receives ReportData::missing.
std::filesystem::path write_report(const ReportInputs& inputs, const std::filesystem::path& out_dir,
                                   std::vector<std::string>* missing = nullptr);

}  // namespace sitfly::report
