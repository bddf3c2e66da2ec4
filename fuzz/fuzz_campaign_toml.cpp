// Fuzz target: the campaign manifest reader (campaign/campaign.hpp). The input becomes
// campaign.toml of a scratch campaign directory that also holds a valid balance.toml and
// two small run files (runs/A_tare.csv, runs/A_1.csv), so that manifests which parse get
// their references, calibration and run headers checked too.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "campaign/campaign.hpp"
#include "fuzz_input.hpp"

namespace {

constexpr std::string_view kBalance = R"toml(format = "balance-calibration/1"
name = "seed balance"
axes = "body"
form = "iterative"
channels = ["N1", "N2", "AF", "S1", "S2", "RM"]
linear = [ [100.0, 0, 0, 0, 0, 0], [0, 100.0, 0, 0, 0, 0], [0, 0, 100.0, 0, 0, 0],
           [0, 0, 0, 5.0, 0, 0], [0, 0, 0, 0, 5.0, 0], [0, 0, 0, 0, 0, 5.0] ]
quadratic = [ [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.01],
              [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
              [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
              [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
              [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
              [0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0] ]
capacity = [400.0, 200.0, 600.0, 30.0, 40.0, 30.0]
load_uncertainty = [0.30, 0.20, 0.40, 0.02, 0.03, 0.02]
)toml";
constexpr std::string_view kRun = R"csv(# facility: seed
# run: A-1
time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,S2,RM
0.00,0,zero,0,0,0.1,101325,288.15,0.01,0.02,0.03,0.04,0.05,0.06
0.01,0,zero,0,0,0.2,101325,288.15,0.01,0.02,0.03,0.04,0.05,0.06
0.02,1,data,-5,0,980.2,101320,288.2,0.5,0.4,0.3,0.2,0.1,0.05
0.03,1,data,-5,0,979.9,101320,288.2,0.51,0.41,0.31,0.21,0.11,0.051
0.04,2,zero,0,0,0.0,101325,288.15,0.011,0.021,0.031,0.041,0.051,0.061
)csv";

void write(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

const std::filesystem::path& scratch_campaign() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("sitfly-fuzz-campaign-" + std::to_string(::getpid()));
    write(d / "balance.toml", kBalance);
    write(d / "runs" / "A_tare.csv", kRun);
    write(d / "runs" / "A_1.csv", kRun);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sitfly;
  const auto& dir = scratch_campaign();
  write(dir / "campaign.toml", std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz::expect_only_sitfly_errors([&] { (void)campaign::read_campaign(dir); });
  return 0;
}
