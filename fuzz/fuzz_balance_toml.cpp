// Fuzz target: the balance-calibration reader (campaign/campaign.hpp) on arbitrary text.
#include "campaign/campaign.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sitfly;
  fuzz::MemoryFile file(data, size);
  fuzz::expect_only_sitfly_errors([&] { (void)campaign::read_balance_calibration(file.path()); });
  return 0;
}
