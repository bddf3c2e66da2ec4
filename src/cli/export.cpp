// `sitfly export MODEL_JSON --format csv|json|jsbsim -o PATH` (src/export/export.hpp).
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "export/export.hpp"

namespace sitfly::cli {

int run_export(const Args& args) {
  po::options_description opts("export options");
  std::string model;
  std::string format;
  std::string out;
  exporting::ExportOptions o;
  opts.add_options()("model", po::value(&model)->required(), "<configuration>.json")(
      "format", po::value(&format)->required(), "csv | json | jsbsim")(
      "output,o", po::value(&out)->required(), "output file")(
      "step", po::value(&o.step_deg)->default_value(1.0), "table step, deg");
  po::positional_options_description pos;
  pos.add("model", 1);
  po::variables_map vm;
  if (!parse_options(args, "sitfly export MODEL_JSON --format csv|json|jsbsim -o PATH", opts, pos,
                     vm)) {
    return 0;
  }
  const auto f = exporting::format_from_name(format);
  if (!f) {
    throw Error(fmt::format("--format: unknown '{}' (csv, json, jsbsim)", format));
  }
  if (!(o.step_deg > 0.0)) {
    throw Error("--step must be a positive number of degrees");
  }
  exporting::export_file(model, *f, out, o);
  std::cout << fmt::format("wrote {}\n", out);
  return 0;
}

}  // namespace sitfly::cli
