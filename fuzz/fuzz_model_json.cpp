// Fuzz target: the identified-model JSON reader (aero/model.hpp) on arbitrary text.
#include "aero/model.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sitfly;
  fuzz::MemoryFile file(data, size);
  fuzz::expect_only_sitfly_errors([&] {
    const aero::Model model = aero::read_model_json(file.path());
    // A model that reads must also evaluate without trouble across its range.
    const auto [lo, hi] = model.alpha_range_rad();
    for (int i = 0; i <= 8; ++i) {
      (void)model.evaluate(lo + (hi - lo) * i / 8.0);
    }
  });
  return 0;
}
