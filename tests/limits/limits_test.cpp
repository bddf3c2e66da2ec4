// Limits of `sitfly reduce`, through the real binary (SITFLY_EXE, set by ctest):
//   (a) one run file of 10 million data samples,
//   (b) a campaign of 200 runs (against the same run reduced alone),
//   (c) one run file of more than 1 GiB (1.1 million lines of 1 kB: an extra, ignored
//       text column).
// Each campaign is generated in a temporary directory of its own (removed at the end) by
// a streaming generator in this file (never held in memory), reduced by a child process,
// and the child's peak resident memory is read from wait4() (ru_maxrss).
//
// The memory bound, 64 MiB: the binary itself starts at about 13 MiB (code, libraries,
// the bundled campaign peaks at 13 MiB); the reduction streams each run file through one
// 1 MiB buffer and keeps one point's samples (1000 here, ~100 KiB); what grows is the
// output, about 1.5 KiB per reduced point (Result, coefficients.csv row, JSON), i.e.
// ~15 MiB for the 10,000 points of (a). Keeping anything per sample would break the bound:
// 8 bytes x 10 million samples is 76 MiB. (b) must also stay the same order as one run:
// at most twice the peak of one run reduced alone.
//
// Runtime (RelWithDebInfo, 2 shared cores): about a minute in all, mostly writing and
// reading 2 GB of text; the label "limits" lets slow builds skip it (ctest -LE limits),
// which the sanitizer run should do. Throughput is not asserted here (no timed tests):
// bench/reduction measures it, for 1, 10 and 200 runs.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/csv_table.hpp"
#include "common/json.hpp"

namespace sitfly {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxPeakRss_MiB = 64.0;

// ---- A streaming run-file generator --------------------------------------------------

/// Appends fixed-point decimal text fast (fmt per number would make the generator
/// slower than the reduction): `scaled` / 10^decimals with exactly `decimals` digits.
void append_fixed(std::string& out, long long scaled, int decimals) {
  if (scaled < 0) {
    out += '-';
    scaled = -scaled;
  }
  char digits[24];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + scaled % 10);
    scaled /= 10;
  } while (scaled > 0 || n <= decimals);
  for (int i = n - 1; i >= 0; --i) {
    out += digits[i];
    if (i == decimals && decimals > 0) {
      out += '.';
    }
  }
}

struct RunShape {
  int points = 10;  ///< data points
  int samples_per_point = 1000;
  int zero_samples = 100;      ///< start and end zero
  std::size_t note_chars = 0;  ///< length of an extra, ignored text column (0: none)
  bool tare = false;           ///< wind-off sweep, loads of the model's weight only
};

/// Writes a run file line by line through a 1 MiB buffer; returns its size in bytes.
/// Identity calibration: readings are loads in N and N m. alpha sweeps -10..10 deg.
std::uintmax_t write_run(const fs::path& path, const RunShape& shape, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  EXPECT_NE(f, nullptr) << path;
  std::string buf;
  buf.reserve((1U << 20) + 4096);
  buf =
      "# generator: test_limits\ntime_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,"
      "N1,N2,AF,S1,S2,RM";
  buf += shape.note_chars > 0 ? ",note\n" : "\n";
  const std::string note = shape.note_chars > 0 ? "," + std::string(shape.note_chars, 'n') : "";
  long long t_ms = 0;
  for (int p = -1; p <= shape.points; ++p) {
    const bool zero = p < 0 || p == shape.points;
    const int n = zero ? shape.zero_samples : shape.samples_per_point;
    const int alpha_deg = zero ? 0 : -10 + (p % 21);
    const bool wind = !zero && !shape.tare;
    const double a = alpha_deg * std::numbers::pi / 180.0;
    // Weight change with attitude (39 N model) plus, wind on, the air loads.
    const double base[6] = {-39.0 * std::sin(a) + (wind ? -49.0 : 0.0),
                            0.0,
                            39.0 * (std::cos(a) - 1.0) + (wind ? -24.5 : 0.0),
                            0.0,
                            wind ? 6.125 : 0.0,
                            0.0};
    // Everything but time, q and the channels is constant over a point.
    const std::string middle =
        fmt::format(",{},{},{},0,", zero ? 0 : p + 1, zero ? "zero" : "data", alpha_deg);
    for (int k = 0; k < n; ++k) {
      t_ms += 1;
      append_fixed(buf, t_ms, 3);
      buf += middle;
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
      append_fixed(buf, wind ? 97000 + static_cast<long long>(400 * u) : 0, 2);
      buf += ",101325,288.15";
      for (const double b : base) {
        const double noise = 0.01 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);
        buf += ',';
        append_fixed(buf, std::llround((b + noise) * 1e5), 5);
      }
      buf += note;
      buf += '\n';
      if (buf.size() >= (1U << 20)) {
        std::fwrite(buf.data(), 1, buf.size(), f);
        buf.clear();
      }
    }
  }
  std::fwrite(buf.data(), 1, buf.size(), f);
  std::fclose(f);
  return fs::file_size(path);
}

/// A campaign of one tare run and `wind_runs` wind runs of `shape`.
class Campaign {
 public:
  Campaign(const std::string& tag, int wind_runs, const RunShape& shape) {
    dir = fs::temp_directory_path() /
          fmt::format("sitfly-limits-{}-{}", tag, static_cast<long>(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "runs");
    std::string manifest = R"(format = "tunnel-campaign/1"
name = "limits"
[facility]
test_section = "closed"
width_m = 1.5
height_m = 1.5
q_uncertainty_rel = 0.003
alpha_uncertainty_deg = 0.05
[model]
reference_area_m2 = 0.25
reference_length_m = 0.5
volume_m3 = 0.0105
[balance]
calibration = "balance.toml"
[[configuration]]
id = "A"
[[run]]
id = "A-tare"
file = "runs/tare.csv"
configuration = "A"
kind = "tare"
)";
    for (int r = 1; r <= wind_runs; ++r) {
      manifest += fmt::format(
          "[[run]]\nid = \"A-{0}\"\nfile = \"runs/wind_{0}.csv\"\nconfiguration = \"A\"\n"
          "kind = \"wind\"\ntare = \"A-tare\"\n",
          r);
    }
    put("campaign.toml", manifest);
    put("balance.toml", R"(format = "balance-calibration/1"
axes = "body"
form = "direct"
channels = ["N1", "N2", "AF", "S1", "S2", "RM"]
linear = [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]
capacity = [400.0, 200.0, 600.0, 30.0, 40.0, 30.0]
load_uncertainty = [0.3, 0.2, 0.4, 0.02, 0.03, 0.02]
)");
    RunShape tare;
    tare.points = 21;
    tare.samples_per_point = 50;
    tare.tare = true;
    write_run(dir / "runs/tare.csv", tare, 1);
    for (int r = 1; r <= wind_runs; ++r) {
      largest_run_bytes =
          std::max(largest_run_bytes, write_run(dir / fmt::format("runs/wind_{}.csv", r), shape,
                                                100 + static_cast<std::uint64_t>(r)));
    }
    expected_points = static_cast<std::size_t>(wind_runs) * static_cast<std::size_t>(shape.points);
    expected_samples = 21U * 50U + 200U +
                       static_cast<std::size_t>(wind_runs) *
                           static_cast<std::size_t>(shape.points * shape.samples_per_point +
                                                    2 * shape.zero_samples);
  }
  Campaign(const Campaign&) = delete;
  Campaign& operator=(const Campaign&) = delete;
  ~Campaign() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  void put(const std::string& file, const std::string& text) const {
    std::FILE* f = std::fopen((dir / file).c_str(), "wb");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }

  fs::path dir;
  std::uintmax_t largest_run_bytes = 0;
  std::size_t expected_points = 0;
  std::size_t expected_samples = 0;
};

// ---- The child process ------------------------------------------------------------------

struct Reduced {
  int exit_status = -1;
  double peak_rss_MiB = 0.0;
  std::string err;
};

/// `sitfly reduce DIR -o DIR/out` as a child; its exit status and peak RSS (wait4).
Reduced reduce(const Campaign& c) {
  const char* exe = std::getenv("SITFLY_EXE");
  const std::string campaign = c.dir.string();
  const std::string out = (c.dir / "out").string();
  const std::string err_path = (c.dir / "stderr.txt").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::dup2(fd, 1);
    const char* argv[] = {exe, "reduce", campaign.c_str(), "-o", out.c_str(), nullptr};
    ::execv(exe, const_cast<char* const*>(argv));
    ::_exit(127);
  }
  Reduced r;
  int status = 0;
  rusage usage{};
  EXPECT_EQ(::wait4(pid, &status, 0, &usage), pid);
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peak_rss_MiB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
  r.err = read_text_file(err_path);
  return r;
}

/// Every point reduced, nothing rejected: the CSV rows and the log's counts.
void expect_all_reduced(const Campaign& c) {
  const Json log = Json::parse(read_text_file(c.dir / "out" / "reduction.json"));
  const Json& counts = log.at("counts");
  EXPECT_EQ(counts.at("points_reduced").get<std::size_t>(), c.expected_points);
  EXPECT_EQ(counts.at("points_rejected").get<std::size_t>(), 0U);
  EXPECT_EQ(counts.at("samples_read").get<std::size_t>(), c.expected_samples);
  EXPECT_EQ(counts.at("samples_rejected").get<std::size_t>(), 0U);
  EXPECT_EQ(counts.at("runs_rejected").get<std::size_t>(), 0U);
  EXPECT_EQ(read_csv_file(c.dir / "out" / "coefficients.csv").rows.size(), c.expected_points);
}

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("SITFLY_EXE") == nullptr) {
      GTEST_SKIP() << "SITFLY_EXE not set (run under ctest)";
    }
  }
};

TEST_F(Limits, TenMillionSampleRunIsStreamedInBoundedMemory) {
  RunShape shape;
  shape.points = 10000;  // x 1000 samples = 10 million data samples
  const Campaign c("10M", 1, shape);
  ASSERT_GE(c.expected_samples, 10'000'000U);
  const Reduced r = reduce(c);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  expect_all_reduced(c);
  EXPECT_LT(r.peak_rss_MiB, kMaxPeakRss_MiB);
  std::fprintf(stderr, "limits: 1 run, %zu samples, %.0f MB: peak RSS %.1f MiB\n",
               c.expected_samples, static_cast<double>(c.largest_run_bytes) / 1e6, r.peak_rss_MiB);
}

TEST_F(Limits, TwoHundredRunsTakeTheMemoryOfOne) {
  RunShape shape;
  shape.points = 20;
  shape.samples_per_point = 250;
  const Campaign one("1run", 1, shape);
  const Reduced r1 = reduce(one);
  ASSERT_EQ(r1.exit_status, 0) << r1.err;
  expect_all_reduced(one);
  const Campaign many("200runs", 200, shape);
  const Reduced r200 = reduce(many);
  ASSERT_EQ(r200.exit_status, 0) << r200.err;
  expect_all_reduced(many);
  EXPECT_LT(r200.peak_rss_MiB, kMaxPeakRss_MiB);
  EXPECT_LT(r200.peak_rss_MiB, 2.0 * r1.peak_rss_MiB);
  std::fprintf(stderr, "limits: peak RSS %.1f MiB for 1 run, %.1f MiB for 200 runs (%zu samples)\n",
               r1.peak_rss_MiB, r200.peak_rss_MiB, many.expected_samples);
}

TEST_F(Limits, RunFileOverOneGibibyte) {
  RunShape shape;
  shape.points = 1100;     // x 1000 lines of ~1 kB
  shape.note_chars = 900;  // an extra column, ignored by the reader
  const Campaign c("1GiB", 1, shape);
  ASSERT_GT(c.largest_run_bytes, std::uintmax_t{1} << 30);
  const Reduced r = reduce(c);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  expect_all_reduced(c);
  EXPECT_LT(r.peak_rss_MiB, kMaxPeakRss_MiB);
  std::fprintf(stderr, "limits: run file of %.2f GiB (%zu samples): peak RSS %.1f MiB\n",
               static_cast<double>(c.largest_run_bytes) / (1U << 30), c.expected_samples,
               r.peak_rss_MiB);
}

}  // namespace
}  // namespace sitfly
