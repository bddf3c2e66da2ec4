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
  std::string validation;
  std::string out;
  std::vector<std::string> logs;
  po::options_description od("report options");
  od.add_options()  //
      ("identification", po::value(&identification)->required(),
       "directory with coefficients.csv, reduction.json and <configuration>.json")  //
      ("validation", po::value(&validation),
       "directory with <configuration>/validation.json, trajectory.csv, montecarlo.*")  //
      ("log", po::value(&logs)->composing(),
       "`sitfly log` output directory (jump.json, jump.csv, comparison.csv): its page; repeat")  //
      ("output,o", po::value(&out)->required(), "output directory (report.html, figures/)");
  po::positional_options_description pos;
  pos.add("identification", 1);
  po::variables_map vm;
  if (!parse_options(args,
                     "sitfly report IDENTIFICATION_DIR [--validation DIR] [--log DIR ...] -o DIR",
                     od, pos, vm)) {
    return 0;
  }
  const std::filesystem::path dir(identification);
  // A mistyped directory would otherwise give an empty page and exit 0; an existing but
  // empty directory still gives the empty page (docs/report.md).
  for (const auto& [given, what] :
       {std::pair{identification, "identification"}, std::pair{validation, "validation"}}) {
    if (!given.empty() && !std::filesystem::is_directory(given)) {
      throw Error(given + ": no such " + what + " directory");
    }
  }
  if (std::filesystem::exists(dir / "coefficients.csv")) {
    in.coefficients_csv = dir / "coefficients.csv";
  }
  if (std::filesystem::exists(dir / "reduction.json")) {
    in.reduction_json = dir / "reduction.json";
  }
  in.models_dir = dir;
  in.validation_dir = validation;
  for (const auto& l : logs) {
    if (!std::filesystem::is_directory(l)) {
      throw Error(l + ": no such log directory");
    }
    in.log_dirs.emplace_back(l);
  }
  in.provenance_base = out;
  std::cout << "report: " << report::write_report(in, out).string() << "\n";
  return 0;
}

}  // namespace sitfly::cli
