// The virtual tunnel: writes a tunnel campaign (spec "tunnel-campaign/1",
// /work/shared/spec/tunnel-campaign-format.md) from a documented truth model, facility,
// model and balance, with realistic noise. Users plan tests with it; the tests use it.
//
// For every sample of every run the tunnel walks the reduction of the spec backwards
// (tunnel.hpp): set alpha -> flow angle alpha_g = set + upflow -> corrected alpha from
// alpha = alpha_g + k Cz(alpha) -> truth coefficients + unsteady-wake noise (AR(1) per
// coefficient) -> undo the lift-interference and blockage corrections -> wind-axis loads
// at alpha_g with the q the model really sees (q fluctuation, q bias) -> body axes ->
// moments about the balance centre -> balance axes -> + gravity loads relative to the
// zero attitude (+ support loads) -> readings through the TRUE calibration -> + zero
// offset with linear drift + electrical noise. The declared calibration (balance.toml)
// differs from the true one by balance.calibration_error_rel (calibration.hpp).
//
// Outputs, all in the campaign directory: campaign.toml, balance.toml, runs/*.csv (the
// spec format), truth.csv (the truth of every configuration on a fine alpha grid) and
// synth.json (seed, spec digest, true and declared calibrations, wall corrections).
// The same spec and seed give byte-identical files (mt19937_64 + own Box-Muller, fixed
// number formats: docs/synth.md).
//
// Usage:
//   const synth::Spec spec = synth::read_spec("tunnel_data/sitfly-2010.synth.toml");
//   const synth::Result r = synth::synthesize(spec, {.seed = spec.seed});
//   synth::write_campaign(r, "tunnel_data/sitfly-2010");
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "synth/spec.hpp"
#include "synth/truth.hpp"

namespace sitfly::synth {

/// The form the run files are written in: the spec's run files, or a facility's own
/// files described by a [[layout]] in campaign.toml (docs/synth.md, "Layouts"): a
/// semicolon-separated, decimal-comma export with a units line, clock times, p in hPa
/// and T in deg C (runs/*.txt), or LabVIEW measurement files, one segment per point
/// (runs/*.lvm). The numbers are the same digits in every form, so the three reduce to
/// identical coefficients.
enum class FileForm { kRunFile, kExport, kLvm };

struct Options {
  std::uint64_t seed = 1;  ///< drives every random stream (one stream per run)
  FileForm form = FileForm::kRunFile;
};

/// The path a run's file has in `form` (runs/A_1.csv, runs/A_1.txt, runs/A_1.lvm).
std::string run_file_path(const RunSpec& run, FileForm form);

/// One generated file: path relative to the campaign directory and its content.
struct File {
  std::string path;
  std::string content;
};

struct Result {
  bool ok = false;
  std::string message;                  ///< one-line summary
  std::vector<File> files;              ///< campaign.toml first, then the rest
  std::vector<Diagnostic> diagnostics;  ///< e.g. loads over capacity, per point
  long samples = 0;                     ///< sample lines written over all runs
};

/// Generate a whole campaign in memory. Throws sitfly::Error when the spec cannot be
/// realised (e.g. a calibration solve that does not converge).
Result synthesize(const Spec& spec, const Options& options);

/// Publish the files of `result` under `directory` together (common/atomic_write.hpp).
void write_campaign(const Result& result, const std::filesystem::path& directory);

/// truth.csv: configuration,alpha_deg,Cx,Cy,Cz,Cl,Cm,Cn on the spec's truth_table grid.
std::string truth_table_csv(const Spec& spec);

}  // namespace sitfly::synth
