// One run's samples in either file form: run_source.hpp.
#include "campaign/run_source.hpp"

namespace sitfly::campaign {
namespace {

std::variant<RunFileReader, LayoutReader> open(const Campaign& c, const RunSpec& run, bool hash) {
  if (const Layout* layout = c.layout_of(run)) {
    return std::variant<RunFileReader, LayoutReader>(std::in_place_type<LayoutReader>,
                                                     c.run_path(run), run.file, *layout, run.set,
                                                     c.balance.channels, hash);
  }
  return std::variant<RunFileReader, LayoutReader>(
      std::in_place_type<RunFileReader>, c.run_path(run), run.file, c.balance.channels, hash);
}

}  // namespace

RunSource::RunSource(const Campaign& c, const RunSpec& run, bool hash_content)
    : reader_(open(c, run, hash_content)) {}

}  // namespace sitfly::campaign
