// File edges of identification: read coefficients.csv (and reduction.json's campaign
// block), identify every configuration, write DIR/<configuration>.json,
// DIR/<configuration>.csv and DIR/identification.json as one set (OutputSet).
//
// coefficients.csv (contract 1) needs the columns configuration, run, alpha_deg, Cx,
// Cz, Cm, u_Cx, u_Cz, u_Cm; Cy, Cl, Cn are identified when they and their u_ columns
// are present; `point` is used in messages when present. A field that is not a number
// becomes a Diagnostic (rule "not_a_number") and the point is left out of that
// coefficient. docs/identification.md describes every output key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "identification/identify.hpp"

namespace sitfly::identification {

struct PointTable {
  std::string source;
  std::vector<Point> points;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> configurations;  ///< in order of first appearance
};

/// The points of a parsed coefficients.csv. Throws sitfly::Error for a missing required
/// column or an unreadable configuration/run/alpha field (naming file and line).
PointTable coefficients_from_csv(const CsvTable& table);
/// Parse coefficients.csv text: coefficients_from_csv(parse_csv(text, source)).
PointTable parse_coefficients_csv(std::string_view text, const std::string& source);
PointTable read_coefficients_csv(const std::filesystem::path& path);

/// The "campaign" block (contract 2) of a parsed reduction.json read from `path`.
/// Throws sitfly::Error naming the file and the key.
CampaignInfo campaign_block_from_json(const Json& reduction_json,
                                      const std::filesystem::path& path);
/// Parse reduction.json (sitfly::Error "<file>: not valid JSON: ..." when it is not).
Json read_reduction_json(const std::filesystem::path& path);
CampaignInfo read_campaign_block(const std::filesystem::path& reduction_json);

/// What `sitfly identify` reads, each file parsed once: coefficients.csv and, when
/// present, reduction.json beside it. The pipeline passes the same parsed values on to
/// the report (report/report.hpp ReportInputs).
struct IdentifyInputs {
  std::filesystem::path csv;        ///< coefficients.csv: named in the provenance
  CsvTable coefficients;            ///< its table
  std::string coefficients_sha256;  ///< of its bytes
  std::optional<Json> reduction;    ///< reduction.json beside it; nullopt when there is none
  std::string reduction_sha256;     ///< of its bytes (with `reduction`)
};
/// Read `csv` (or, given reduce's output directory, its coefficients.csv) and the
/// reduction.json beside it (when present).
IdentifyInputs read_identify_inputs(const std::filesystem::path& csv);
/// The same from the text of the two files (the text `sitfly reduce` writes, held in
/// memory: the Python module's identify() of a Reduction), as if they were at `csv` and
/// beside it. Throws as read_identify_inputs for text that does not parse.
IdentifyInputs identify_inputs_of_text(std::string_view coefficients_csv,
                                       const std::optional<std::string>& reduction_json,
                                       const std::filesystem::path& csv);

struct IdentifyFilesOptions {
  IdentifyOptions identify;
  double grid_step_deg = 1.0;  ///< step of DIR/<configuration>.csv, degrees
  std::string campaign_name;   ///< overrides the campaign name when not empty
  /// S and h as the user gave them (nullopt: not given). Without reduction.json they are
  /// the references (0.25 m^2 and 0.5 m when not given); with it, a value that differs
  /// from its campaign.model block is refused (the coefficients were made with that one).
  std::optional<double> reference_area_m2;
  std::optional<double> reference_length_m;
};

/// A configuration whose identification failed (e.g. its points at one alpha value):
/// listed in identification.json ("not_identified") and as a Diagnostic, no model.
struct NotIdentified {
  std::string configuration;
  std::string reason;  ///< the one-line message
};

struct IdentifyFilesResult {
  std::vector<ConfigurationResult> configurations;  ///< identified, in order of appearance
  std::vector<NotIdentified> not_identified;        ///< the others (none identified: Error)
  std::vector<Diagnostic> diagnostics;              ///< reading + identification, in order
  std::vector<std::filesystem::path> written;
  std::string campaign;  ///< the campaign's name (identify_inputs, identify_files)
  Json provenance;       ///< what every model carries (identify_inputs, identify_files)
};

/// Identify every configuration of `table` (in order of first appearance), each model
/// carrying `provenance`: the results and the fits' diagnostics in order (those with a
/// line but no file name table.source). What identify_files identifies and writes,
/// without the files (the Python module's identify()).
IdentifyFilesResult identify_table(const PointTable& table, const CampaignInfo& campaign,
                                   const IdentifyOptions& options, const Json& provenance);

/// The provenance every model identified from `in` carries (the one home of it: the CLI,
/// the pipeline and the Python module): tool, version, command "identify", the inputs
/// (coefficients.csv and reduction.json named relative to `out_dir`, or as given when
/// it is empty, with the SHA-256 of
/// their bytes), where the references came from, the options and reduction.json's own
/// provenance.
Json identify_provenance(const IdentifyInputs& in, const std::filesystem::path& out_dir,
                         const std::string& reference_source, const IdentifyFilesOptions& options);

/// What identify_files identifies from `in`, without writing: the campaign block
/// (reduction.json's, the options' references checked against it, or the options'
/// without it), identify_table with identify_provenance. Throws sitfly::Error when no
/// configuration can be identified.
IdentifyFilesResult identify_inputs(const IdentifyInputs& in, const std::filesystem::path& out_dir,
                                    const IdentifyFilesOptions& options);

/// The whole `sitfly identify`: reads `csv` (and reduction.json beside it when present),
/// identifies every configuration, writes the outputs into `out_dir` atomically. A
/// configuration that cannot be identified is left out (IdentifyFilesResult::
/// not_identified); when none can, sitfly::Error and nothing is written.
IdentifyFilesResult identify_files(const std::filesystem::path& csv,
                                   const std::filesystem::path& out_dir,
                                   const IdentifyFilesOptions& options);
/// The same from inputs already read (read_identify_inputs): identify_inputs, then the
/// files written as one set.
IdentifyFilesResult identify_files(const IdentifyInputs& inputs,
                                   const std::filesystem::path& out_dir,
                                   const IdentifyFilesOptions& options);

}  // namespace sitfly::identification
