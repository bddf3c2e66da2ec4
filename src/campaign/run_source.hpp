// The samples of one run, whatever form its file is in: a run file (run_reader.hpp) or a
// facility's own file read through its [[layout]] (layout_reader.hpp). Both yield the
// same RunSample with the same rules; the reduction streams a RunSource.
//
// Usage:
//   RunSource source(campaign, run, /*hash_content=*/true);
//   while (auto st = source.next(sample, diagnostic, PhaseFilter::kDataOnly)) { ... }
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "campaign/campaign.hpp"
#include "campaign/layout_reader.hpp"
#include "campaign/run_reader.hpp"

namespace sitfly::campaign {

class RunSource {
 public:
  /// Opens the run's file in its form; throws sitfly::Error as the readers do.
  RunSource(const Campaign& c, const RunSpec& run, bool hash_content = false);

  bool has_header() const {
    return std::visit([](const auto& r) { return r.has_header(); }, reader_);
  }
  RunFileReader::Status next(RunSample& sample, Diagnostic& diagnostic,
                             PhaseFilter filter = PhaseFilter::kAll) {
    if (auto* run_file = std::get_if<RunFileReader>(&reader_)) {
      return run_file->next(sample, diagnostic, filter);
    }
    return std::get<LayoutReader>(reader_).next(sample, diagnostic, filter);
  }
  const RunFileReader::Cut& cut() const {
    return std::visit([](const auto& r) -> const RunFileReader::Cut& { return r.cut(); }, reader_);
  }
  long other_phase_lines() const {
    return std::visit([](const auto& r) { return r.other_phase_lines(); }, reader_);
  }
  const std::optional<std::string>& content_sha256() {
    return std::visit(
        [](auto& r) -> const std::optional<std::string>& { return r.content_sha256(); }, reader_);
  }

 private:
  std::variant<RunFileReader, LayoutReader> reader_;
};

}  // namespace sitfly::campaign
