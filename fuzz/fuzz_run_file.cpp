// Fuzz target: the streaming run-file reader (campaign/run_reader.hpp) on arbitrary text.
// Every line must come back as a sample or a Diagnostic; nothing else may happen.
#include <array>
#include <string>

#include "campaign/run_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sitfly;
  const std::array<std::string, 6> channels = {"N1", "N2", "AF", "S1", "S2", "RM"};
  fuzz::MemoryFile file(data, size);
  fuzz::expect_only_sitfly_errors([&] {
    campaign::RunFileReader reader(file.path(), "fuzz.csv", channels);
    campaign::RunSample sample;
    Diagnostic diagnostic;
    long n = 0;
    while (reader.next(sample, diagnostic) != campaign::RunFileReader::kEnd) {
      ++n;
    }
    (void)n;
  });
  return 0;
}
