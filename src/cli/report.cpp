// `sitfly report`: the self-contained HTML report of a campaign (docs/report.md).
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "report/report.hpp"

namespace sitfly::cli {

int run_report(const Args& args) {
  report::ReportInputs in;
  std::string identification;
  std::string reduction;
  std::vector<std::string> validations;
  std::string out;
  std::vector<std::string> logs;
  po::options_description od("report options");
  od.add_options()  //
      ("identification", po::value(&identification)->required(),
       "identify's output directory (<configuration>.json, identification.json)")  //
      ("reduction", po::value(&reduction),
       "reduce's output directory or its coefficients.csv (default: beside the models, or "
       "where identification.json says identify read it)")  //
      ("validation", po::value(&validations)->composing(),
       "validate's output directory (validation.json, trajectory.csv, montecarlo.*), or a "
       "directory of <configuration>/ ones; repeat")  //
      ("log", po::value(&logs)->composing(),
       "`sitfly log` output directory (jump.json, jump.csv, comparison.csv): its page; repeat")  //
      ("output,o", po::value(&out)->required(), "output directory (report.html, figures/)");
  po::variables_map vm;
  if (!parse_options_with_positional(
          args,
          "sitfly report IDENTIFICATION_DIR [--reduction DIR] [--validation DIR ...] "
          "[--log DIR ...] -o DIR",
          od, "identification", vm)) {
    return 0;
  }
  // A mistyped directory would otherwise give an empty page and exit 0; an existing but
  // empty directory still gives the empty page (docs/report.md).
  if (!std::filesystem::is_directory(identification)) {
    throw Error(identification + ": no such identification directory");
  }
  in.models_dir = identification;
  for (const auto& v : validations) {
    if (!std::filesystem::is_directory(v)) {
      throw Error(v + ": no such validation directory");
    }
    in.validation_dirs.emplace_back(v);
  }
  if (!reduction.empty()) {
    const std::filesystem::path given(reduction);
    in.coefficients_csv = std::filesystem::is_directory(given) ? given / "coefficients.csv" : given;
    if (!std::filesystem::is_regular_file(in.coefficients_csv)) {
      throw Error(in.coefficients_csv.string() +
                  ": no such file (--reduction: reduce's output "
                  "directory or its coefficients.csv)");
    }
    if (std::filesystem::exists(in.coefficients_csv.parent_path() / "reduction.json")) {
      in.reduction_json = in.coefficients_csv.parent_path() / "reduction.json";
    }
  }
  report::find_reduction_files(in);
  for (const auto& l : logs) {
    if (!std::filesystem::is_directory(l)) {
      throw Error(l + ": no such log directory");
    }
    in.log_dirs.emplace_back(l);
  }
  in.provenance_base = out;
  std::vector<std::string> missing;
  const auto page = report::write_report(in, out, &missing);
  for (const auto& m : missing) {
    std::cerr << "sitfly report: not found: " << m << "\n";
  }
  std::cout << "report: " << page.string() << "\n";
  return 0;
}

}  // namespace sitfly::cli
