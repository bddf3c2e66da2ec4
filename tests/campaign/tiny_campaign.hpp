// Tiny campaigns written into temporary directories by the tests (campaign and
// reduction). Everything is noise-free unless a test adds noise, so results can be
// computed by hand: the default balance has an identity calibration (readings in mV/V
// equal the loads in N and N*m), the default facility is an open section with no
// corrections, and loads are given per point.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "common/error.hpp"

namespace sitfly::testing {

/// One point of a run file: `samples` lines with the same set condition.
struct PointSpec {
  long long point = 0;
  std::string phase = "data";
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double q_Pa = 0.0;
  std::array<double, 6> raw{};  ///< channel readings (before any drift added by the run)
  int samples = 4;
};

/// Readings that drift linearly in time: raw(t) = raw + drift_per_s * t.
struct RunText {
  std::vector<PointSpec> points;
  std::array<double, 6> drift_per_s{};
  double dt_s = 0.1;
  double p_Pa = 101325.0;
  double T_K = 288.15;
  std::string header = "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,S2,RM";

  std::string text() const {
    std::string out = "# facility: test\n# operator: unit test\n" + header + "\n";
    double t = 0.0;
    for (const PointSpec& p : points) {
      for (int k = 0; k < p.samples; ++k) {
        out += fmt::format("{},{},{},{},{},{},{},{}", t, p.point, p.phase, p.alpha_deg, p.beta_deg,
                           p.q_Pa, p_Pa, T_K);
        for (int c = 0; c < 6; ++c) {
          out += fmt::format(",{}", p.raw[static_cast<std::size_t>(c)] +
                                        drift_per_s[static_cast<std::size_t>(c)] * t);
        }
        out += "\n";
        t += dt_s;
      }
    }
    return out;
  }
};

inline std::string default_balance() {
  return R"(format = "balance-calibration/1"
name = "unit balance"
axes = "body"
form = "direct"
channels = ["N1", "N2", "AF", "S1", "S2", "RM"]
linear = [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]
capacity = [400.0, 200.0, 600.0, 30.0, 40.0, 30.0]
load_uncertainty = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
)";
}

/// A manifest with configuration "A", tare run "A-tare" and wind run "A-1". Tests edit
/// the text (replace_all) to change it.
inline std::string default_manifest() {
  return R"(format = "tunnel-campaign/1"
name = "tiny"
description = "unit-test campaign"

[facility]
name = "unit tunnel"
test_section = "open"
width_m = 2.0
height_m = 2.0
upflow_deg = 0.0
q_uncertainty_rel = 0.0
alpha_uncertainty_deg = 0.0
tare_angle_tolerance_deg = 0.05
min_q_Pa = 20.0

[facility.corrections]
solid_blockage_factor = 0.9
maskell_theta = 2.5
lift_interference_delta = 0.0

[model]
name = "unit model"
reference_area_m2 = 0.25
reference_length_m = 0.5
volume_m3 = 0.0105
mrc_from_bmc_m = [0.0, 0.0, 0.0]
mrc_in_body_m = [0.0, 0.0, 0.0]
full_scale_length_m = 1.7

[balance]
calibration = "balance.toml"

[[configuration]]
id = "A"
description = "config A"
pose = "sitfly-a"

[[run]]
id = "A-tare"
file = "runs/A_tare.csv"
configuration = "A"
kind = "tare"

[[run]]
id = "A-1"
file = "runs/A_1.csv"
configuration = "A"
kind = "wind"
tare = "A-tare"
)";
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  std::size_t pos = 0;
  bool found = false;
  while ((pos = s.find(from, pos)) != std::string::npos) {
    s.replace(pos, from.size(), to);
    pos += to.size();
    found = true;
  }
  if (!found) {
    throw std::runtime_error("replace_all: '" + from + "' not found");
  }
}

/// A campaign directory under the system temporary directory, removed at destruction.
class TinyCampaign {
 public:
  explicit TinyCampaign(const std::string& tag) {
    static int counter = 0;
    dir = std::filesystem::temp_directory_path() /
          fmt::format("sitfly-test-{}-{}-{}", tag, static_cast<long>(::getpid()), counter++);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "runs");
    manifest = default_manifest();
    balance = default_balance();
    // Tare sweep (wind off) at alpha -10..10 deg with zero loads, and a wind run.
    RunText tare;
    tare.points.push_back({0, "zero", 0, 0, 0, {}, 4});
    for (int i = 0; i < 5; ++i) {
      tare.points.push_back({i + 1, "data", -10.0 + 5.0 * i, 0, 0, {}, 4});
    }
    runs["runs/A_tare.csv"] = tare;
    RunText wind;
    wind.points.push_back({0, "zero", 0, 0, 0, {}, 4});
    wind.points.push_back({1, "data", 0, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 4});
    wind.points.push_back({2, "data", 5, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 4});
    runs["runs/A_1.csv"] = wind;
  }
  TinyCampaign(const TinyCampaign&) = delete;
  TinyCampaign& operator=(const TinyCampaign&) = delete;
  ~TinyCampaign() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }

  /// Write manifest, balance and runs; `raw_runs` (file -> text) override `runs`.
  void write() const {
    put("campaign.toml", manifest);
    put("balance.toml", balance);
    for (const auto& [file, run] : runs) {
      if (raw_runs.count(file) == 0) {
        put(file, run.text());
      }
    }
    for (const auto& [file, text] : raw_runs) {
      put(file, text);
    }
  }
  void put(const std::string& file, const std::string& text) const {
    std::filesystem::create_directories((dir / file).parent_path());
    std::ofstream(dir / file, std::ios::binary) << text;
  }

  std::filesystem::path dir;
  std::string manifest;
  std::string balance;
  std::map<std::string, RunText> runs;
  std::map<std::string, std::string> raw_runs;
};

// The diagnostics other than no_end_zero: a TinyCampaign's runs end on data, without an
// end zero, which the reduction names (no_end_zero) and which most tests do not test.
inline std::vector<Diagnostic> besides_no_end_zero(const std::vector<Diagnostic>& all) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : all) {
    if (d.rule != "no_end_zero") {
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace sitfly::testing
