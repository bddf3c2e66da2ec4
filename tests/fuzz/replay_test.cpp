// Feeds the seed corpus (fuzz/corpus/<target>/) and the kept crashing inputs
// (fuzz/regressions/<target>/) of one fuzz target through LLVMFuzzerTestOneInput.
// A reader that crashes, hangs or lets a foreign exception escape fails the test.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputs(const std::string& kind) {
  std::vector<std::filesystem::path> out;
  const auto dir = std::filesystem::path(SITFLY_SOURCE_DIR) / "fuzz" / kind / SITFLY_FUZZ_TARGET;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.is_regular_file()) {
        out.push_back(e.path());
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::vector<std::filesystem::path>& files) {
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
        0);
  }
}

TEST(FuzzReplay, SeedCorpus) {
  const auto files = inputs("corpus");
  EXPECT_FALSE(files.empty()) << "no seeds in fuzz/corpus/" << SITFLY_FUZZ_TARGET;
  replay(files);
}

TEST(FuzzReplay, KeptCrashingInputs) {
  replay(inputs("regressions"));
}

}  // namespace
