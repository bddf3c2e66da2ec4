// `sitfly reduce CAMPAIGN_DIR -o OUT_DIR`: reduce a tunnel campaign to coefficients
// (reduction/reduce.hpp). Writes OUT_DIR/coefficients.csv and OUT_DIR/reduction.json;
// rejections and notices are summarised on stderr. Exit 0 when points were reduced, 1
// otherwise.
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "reduction/reduce.hpp"
#include "reduction/writer.hpp"

namespace sitfly::cli {

int run_reduce(const Args& args) {
  std::string campaign_dir;
  std::string out_dir;
  std::size_t max_listed = 20;
  reduction::Options options;
  po::options_description desc("sitfly reduce options");
  desc.add_options()("campaign", po::value(&campaign_dir)->required(),
                     "campaign directory (holds campaign.toml)")(
      "output,o", po::value(&out_dir)->required(), "output directory")(
      "max-listed", checked(&max_listed, integer_at_least(0))->default_value(20),
      "number of diagnostics (rejections, notices) printed on stderr (all are in "
      "reduction.json)")(
      "newton-max-iterations",
      checked(&options.newton.max_iterations, integer_at_least(1))->default_value(50),
      "iterative calibration: Newton steps before a sample fails");
  po::variables_map vm;
  if (!parse_options_with_positional(args, "sitfly reduce CAMPAIGN_DIR -o OUT_DIR", desc,
                                     "campaign", vm)) {
    return 0;
  }
  const campaign::Campaign campaign = campaign::read_campaign(campaign_dir);
  const reduction::Result result = reduction::reduce_campaign(campaign, options);
  reduction::write_outputs(campaign, result, options, out_dir);

  // The result on stdout, the diagnostics on stderr (as every command).
  (result.ok ? std::cout : std::cerr) << "sitfly reduce: " << result.message << "\n";
  if (!result.diagnostics.empty()) {
    std::map<std::string, std::size_t> by_rule;
    for (const auto& d : result.diagnostics) {
      ++by_rule[d.rule];
    }
    std::string rejections;  // samples, points or runs dropped
    std::string notices;     // nothing dropped
    for (const auto& [rule, n] : by_rule) {
      std::string& summary = reduction::is_notice_rule(rule) ? notices : rejections;
      summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", n, rule);
    }
    for (const auto& [label, summary] :
         {std::pair{"rejections", &rejections}, std::pair{"notices", &notices}}) {
      if (!summary->empty()) {
        std::cerr << "sitfly reduce: " << label << ": " << *summary << "\n";
      }
    }
    for (std::size_t i = 0; i < result.diagnostics.size() && i < max_listed; ++i) {
      std::cerr << "  " << to_string(result.diagnostics[i]) << "\n";
    }
    if (result.diagnostics.size() > max_listed) {
      std::cerr << fmt::format("  ... and {} more (see {}/reduction.json)\n",
                               result.diagnostics.size() - max_listed, out_dir);
    }
  }
  return result.ok ? 0 : 1;
}

}  // namespace sitfly::cli
