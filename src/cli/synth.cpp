// `sitfly synth SPEC -o CAMPAIGN_DIR [--seed N] [--layout export|lvm]`: the virtual tunnel
// (docs/synth.md).
#include <cstdint>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "synth/synth.hpp"

namespace sitfly::cli {

int run_synth(const Args& args) {
  po::options_description options("sitfly synth options");
  std::string spec_path;
  std::string out_dir;
  std::uint64_t seed = 0;
  options.add_options()("spec", po::value(&spec_path)->required(), "synth spec (TOML)")(
      "output,o", po::value(&out_dir)->required(), "campaign directory to write")(
      "seed", checked(&seed, integer_at_least(0)),
      "random seed (default: the spec's `seed`, else 1)")(
      "layout", po::value<std::string>(),
      "write the run files in a facility's form, described by a [[layout]]: export "
      "(semicolon, decimal comma, units line, clock times) or lvm (LabVIEW measurement files)");
  po::variables_map vm;
  if (!parse_options_with_positional(args, "sitfly synth SPEC -o CAMPAIGN_DIR [--seed N]", options,
                                     "spec", vm)) {
    return 0;
  }
  const synth::Spec spec = synth::read_spec(spec_path);
  synth::Options synth_options;
  synth_options.seed = vm.count("seed") != 0U ? seed : spec.seed;
  if (vm.count("layout") != 0U) {
    const auto& layout = vm["layout"].as<std::string>();
    if (layout != "export" && layout != "lvm") {
      throw Error("--layout: unknown '" + layout + "' (export, lvm)");
    }
    synth_options.form = layout == "export" ? synth::FileForm::kExport : synth::FileForm::kLvm;
  }
  const synth::Result result = synth::synthesize(spec, synth_options);
  synth::write_campaign(result, out_dir);
  for (const auto& d : result.diagnostics) {
    std::cerr << to_string(d) << "\n";
  }
  std::cout << "sitfly synth: wrote " << out_dir << ": " << result.message << "\n";
  return result.ok ? 0 : 1;
}

}  // namespace sitfly::cli
