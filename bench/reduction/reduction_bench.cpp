// End-to-end throughput of `sitfly reduce` (read_campaign + reduce_campaign + write_outputs:
// parsing, zeros, calibration, tares, corrections, statistics, coverage factors, SHA-256
// provenance and the two output files) on a generated campaign, and the
// process's peak memory (getrusage ru_maxrss) after each size, to show that memory does
// not grow with the number of runs (run files are streamed).
//
// The campaign is written by a small generator of its own in the setup (not by the synth
// stage): one tare run and N wind runs of P points of 1000 samples each (AR(1) noise on
// every channel), a calibration with quadratic terms. BM_ReduceCampaign/N/P/F: F = 0 a
// direct calibration of a body-axis balance, F = 1 an iterative one (a Newton solve per
// sample, the quadratic terms ~2 % of the readings) of a tunnel-axis balance.
// 1 x 1000 points (1 M samples), 10 x 1000 (10 M) and 200 x 50 (10 M in 200 runs): if
// samples/s stays the same from 1 to 200 runs, nothing in the reduction grows with the
// number of runs or of samples (nothing is quadratic).
// BM_ReadLayoutFile / BM_ReduceLayoutCampaign: the same campaign as a facility export
// read through a [[layout]] (semicolon, decimal comma, a units line checked by file_unit,
// clock times, p in hPa, T in deg C), against BM_ReadRunFile / BM_ReduceCampaign/1/1000/0
// on the run files: the layout's cost per sample. BM_ReadLvmFile: the same run as a
// LabVIEW LVM file (tab-separated, a segment per point, X_Value times, p in kPa).
// Run: build-*/bench/reduction/bench_reduction   (SITFLY_BENCH_DIR overrides /tmp;
// SITFLY_BENCH_KEEP=1 keeps the generated campaigns, e.g. to profile `sitfly reduce` on them)
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "campaign/campaign.hpp"
#include "campaign/run_reader.hpp"
#include "campaign/run_source.hpp"
#include "common/csv_table.hpp"
#include "reduction/reduce.hpp"
#include "reduction/statistics.hpp"
#include "reduction/writer.hpp"

namespace {

constexpr int kSamplesPerPoint = 1000;

double peak_rss_MiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: KiB
}

// Uniform in [-1, 1) from a seeded mt19937_64 (no std:: distributions: portable output).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
}

void write_run(const std::filesystem::path& path, bool wind, int points_per_run,
               std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf),
                 "# generator: bench_reduction\n"
                 "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,"
                 "N1,N2,AF,S1,S2,RM\n");
  double t = 0.0;
  double noise[6] = {};
  const int points = wind ? points_per_run : 41;
  for (int p = -1; p <= points; ++p) {
    const bool zero = p < 0 || p == points;
    const int n = zero ? 200 : (wind ? kSamplesPerPoint : 200);
    const double alpha =
        zero ? 0.0 : -30.0 + 70.0 * std::max(0, std::min(p, points - 1)) / std::max(1, points - 1);
    const double q = (zero || !wind) ? 0.05 : 980.0;
    const double a = alpha * M_PI / 180.0;
    // Readings (mV/V) of weight change and aerodynamic loads, roughly.
    const double base[6] = {
        0.02 * std::sin(a) + (wind && !zero ? 0.3 : 0.0), 0.01, 0.05 * (1 - std::cos(a)), 0.001,
        wind && !zero ? 0.2 * std::cos(a) : 0.0,          0.002};
    for (int k = 0; k < n; ++k) {
      t += 0.001;
      fmt::format_to(std::back_inserter(buf), "{:.3f},{},{},{:.2f},0,{:.2f},101325,288.15", t,
                     zero ? 0 : p + 1, zero ? "zero" : "data", alpha, q + 2.0 * uniform(rng));
      for (int c = 0; c < 6; ++c) {
        noise[c] = 0.8 * noise[c] + 0.002 * uniform(rng);  // AR(1): correlated samples
        fmt::format_to(std::back_inserter(buf), ",{:.5f}", base[c] + noise[c]);
      }
      buf.push_back('\n');
      if (buf.size() > (1U << 20)) {
        std::fwrite(buf.data(), 1, buf.size(), f);
        buf.clear();
      }
    }
  }
  std::fwrite(buf.data(), 1, buf.size(), f);
  std::fclose(f);
}

std::filesystem::path make_campaign(int wind_runs, int points_per_run, bool iterative = false) {
  const char* root = std::getenv("SITFLY_BENCH_DIR");
  const auto dir = std::filesystem::path(root != nullptr ? root : "/tmp") /
                   fmt::format("sitfly-bench-reduction-{}-{}{}", static_cast<long>(::getpid()),
                               wind_runs, iterative ? "-iterative" : "");
  std::filesystem::create_directories(dir / "runs");
  std::string manifest = R"(format = "tunnel-campaign/1"
name = "bench"
[facility]
test_section = "closed"
width_m = 1.2
height_m = 1.2
upflow_deg = 0.3
q_uncertainty_rel = 0.003
alpha_uncertainty_deg = 0.05
[model]
reference_area_m2 = 0.25
reference_length_m = 0.5
volume_m3 = 0.0021
mrc_from_bmc_m = [0.02, 0.0, -0.015]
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
  for (int r = 0; r < wind_runs; ++r) {
    manifest += fmt::format(
        "[[run]]\nid = \"A-{}\"\nfile = \"runs/wind_{}.csv\"\nconfiguration = "
        "\"A\"\nkind = \"wind\"\ntare = \"A-tare\"\n",
        r + 1, r + 1);
  }
  std::FILE* f = std::fopen((dir / "campaign.toml").c_str(), "wb");
  std::fputs(manifest.c_str(), f);
  std::fclose(f);
  std::string q = "quadratic = [\n";
  for (int i = 0; i < 6; ++i) {
    q += "  [";
    for (int k = 0; k < 21; ++k) {
      const double v = (k == i || k == 20 - i) ? (iterative ? 2e-6 : 0.5) : 0.0;
      q += fmt::format("{}{}", k > 0 ? ", " : "", v);
    }
    q += "],\n";
  }
  q += "]\n";
  // Iterative: r = L F + Q H(F) with L the inverse of the direct form's linear matrix.
  const char* linear =
      iterative
          ? "linear = [[0,0,0.004,0,0.0666666666666667,0],[0,0,0.004,0,-0.0666666666666667,0],"
            "[0.005,0,0,0,0,0],[0,0.005,0,0,0,0.0833333333333333],"
            "[0,0.005,0,0,0,-0.0833333333333333],[0,0,0,0.125,0,0]]\n"
          : "linear = [[0,0,200,0,0,0],[0,0,0,100,100,0],[125,125,0,0,0,0],"
            "[0,0,0,0,0,8],[7.5,-7.5,0,0,0,0],[0,0,0,6,-6,0]]\n";
  f = std::fopen((dir / "balance.toml").c_str(), "wb");
  std::fputs((std::string("format = \"balance-calibration/1\"\n") +
              (iterative ? "axes = \"tunnel\"\nform = \"iterative\"\n"
                         : "axes = \"body\"\nform = \"direct\"\n") +
              "channels = [\"N1\", \"N2\", \"AF\", \"S1\", \"S2\", \"RM\"]\n" + linear + q +
              "capacity = [1000, 1000, 1000, 100, 100, 100]\n"
              "load_uncertainty = [0.08, 0.06, 0.08, 0.006, 0.008, 0.006]\n")
                 .c_str(),
             f);
  std::fclose(f);
  write_run(dir / "runs/tare.csv", false, 0, 1);
  for (int r = 0; r < wind_runs; ++r) {
    write_run(dir / fmt::format("runs/wind_{}.csv", r + 1), true, points_per_run,
              100 + static_cast<std::uint64_t>(r));
  }
  return dir;
}

// A run file as a facility export: semicolon, decimal comma, names and units lines,
// clock times from 23:59:00 (the run files' times have 3 decimals), hPa, deg C.
void write_export(const std::filesystem::path& run_file, const std::filesystem::path& out) {
  std::FILE* in = std::fopen(run_file.c_str(), "rb");
  std::FILE* f = std::fopen(out.c_str(), "wb");
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf),
                 "Time;Pt;Phase;Alpha;Beta;Q;P_bar;T;N1;N2;AF;S1;S2;RM\n"
                 "hh:mm:ss;-;-;deg;deg;Pa;hPa;degC;mV/V;mV/V;mV/V;mV/V;mV/V;mV/V\n");
  char line[512];
  while (std::fgets(line, sizeof line, in) != nullptr) {
    std::string text(line);
    if (text.empty() || text[0] < '0' || text[0] > '9') {
      continue;  // metadata and header
    }
    text.pop_back();
    std::vector<std::string> fields;
    for (const std::string_view f : sitfly::split_fields(text)) {
      fields.emplace_back(f);
    }
    const long long ms =
        std::llround(std::stod(fields[0]) * 1000.0) + (23 * 3600 + 59 * 60) * 1000LL;
    const long long day_ms = ms % (86400 * 1000LL);
    fmt::format_to(std::back_inserter(buf), "{:02}:{:02}:{:02},{:03};{};{};", day_ms / 3600000,
                   day_ms / 60000 % 60, day_ms / 1000 % 60, day_ms % 1000, fields[1],
                   fields[2] == "zero" ? "Z" : "D");
    fields[6] = "1013,25";  // 101325 Pa
    fields[7] = "15,00";    // 288.15 K
    for (std::size_t i = 3; i < fields.size(); ++i) {
      std::replace(fields[i].begin(), fields[i].end(), '.', ',');
      fmt::format_to(std::back_inserter(buf), "{}{}", fields[i],
                     i + 1 < fields.size() ? ";" : "\n");
    }
  }
  std::fwrite(buf.data(), 1, buf.size(), f);
  std::fclose(f);
  std::fclose(in);
}

// The campaign of make_campaign(1, P) with its runs rewritten by `write` as
// runs/<run>.<extension>, read through the layout `layout_toml` (its id `layout_id`).
std::filesystem::path make_layout_campaign(int points_per_run, const char* extension,
                                           const char* layout_id,
                                           void (*write)(const std::filesystem::path&,
                                                         const std::filesystem::path&),
                                           const char* layout_toml) {
  const auto dir = make_campaign(1, points_per_run);
  std::string manifest;
  {
    std::FILE* f = std::fopen((dir / "campaign.toml").c_str(), "rb");
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
      manifest.append(buffer, n);
    }
    std::fclose(f);
  }
  for (const char* run : {"tare", "wind_1"}) {
    write(dir / fmt::format("runs/{}.csv", run), dir / fmt::format("runs/{}.{}", run, extension));
    const std::string from = fmt::format("file = \"runs/{}.csv\"", run);
    manifest.replace(
        manifest.find(from), from.size(),
        fmt::format("file = \"runs/{}.{}\"\nlayout = \"{}\"", run, extension, layout_id));
  }
  manifest += layout_toml;
  std::FILE* f = std::fopen((dir / "campaign.toml").c_str(), "wb");
  std::fputs(manifest.c_str(), f);
  std::fclose(f);
  return dir;
}

// The campaign of make_campaign(1, P) with its runs as facility exports.
std::filesystem::path make_export_campaign(int points_per_run) {
  return make_layout_campaign(points_per_run, "txt", "export", write_export, R"(
[[layout]]
id = "export"
format = "delimited"
delimiter = "semicolon"
decimal = ","
header_line = 1
units_line = 2

[layout.columns]
time_s = { column = "Time", unit = "clock", file_unit = "hh:mm:ss" }
point = "Pt"
phase = "Phase"
alpha_deg = { column = "Alpha", unit = "deg", file_unit = "deg" }
beta_deg = { column = "Beta", unit = "deg" }
q_Pa = { column = "Q", unit = "Pa", file_unit = "Pa" }
p_Pa = { column = "P_bar", unit = "hPa", file_unit = "hPa" }
T_K = { column = "T", unit = "degC", file_unit = "degC" }
N1 = "N1"
N2 = "N2"
AF = "AF"
S1 = "S1"
S2 = "S2"
RM = "RM"

[layout.phase_values]
zero = ["Z"]
data = ["D"]
)");
}

// A run file as LabVIEW LVM: tab-separated, one segment per point (a header block with
// the segment's start as Time, then a names line; X_Value the time within the segment),
// the phase as 0/1, p in kPa (the layout of tunnel_data/sitfly-2010-lvm).
void write_lvm(const std::filesystem::path& run_file, const std::filesystem::path& out) {
  std::FILE* in = std::fopen(run_file.c_str(), "rb");
  std::FILE* f = std::fopen(out.c_str(), "wb");
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf),
                 "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
                 "Decimal_Separator\t.\nMulti_Headings\tNo\nX_Columns\tOne\n"
                 "Time_Pref\tAbsolute\nDate\t2010/06/01\nTime\t23:59:00.0000\n"
                 "***End_of_Header***\t\n\n");
  char line[512];
  std::string segment;  // point and phase of the open segment
  long long segment_ms = 0;
  while (std::fgets(line, sizeof line, in) != nullptr) {
    std::string text(line);
    if (text.empty() || text[0] < '0' || text[0] > '9') {
      continue;  // metadata and header
    }
    text.pop_back();
    std::vector<std::string> fields;
    for (const std::string_view f : sitfly::split_fields(text)) {
      fields.emplace_back(f);
    }
    const long long ms = std::llround(std::stod(fields[0]) * 1000.0);
    if (fields[1] + fields[2] != segment) {
      segment = fields[1] + fields[2];
      segment_ms = ms;
      const long long day_ms = (ms + (23 * 3600 + 59 * 60) * 1000LL) % (86400 * 1000LL);
      fmt::format_to(std::back_inserter(buf),
                     "Channels\t12\nTime\t{:02}:{:02}:{:02}.{:03}0\n***End_of_Header***\n"
                     "X_Value\tPhase\tAlpha\tBeta\tQ\tP\tT\tN1\tN2\tAF\tS1\tS2\tRM\tComment\n",
                     day_ms / 3600000, day_ms / 60000 % 60, day_ms / 1000 % 60, day_ms % 1000);
    }
    fmt::format_to(std::back_inserter(buf), "{}.{:03}\t{}", (ms - segment_ms) / 1000,
                   (ms - segment_ms) % 1000, fields[2] == "zero" ? "0" : "1");
    fields[6] = "101.325";  // 101325 Pa in kPa
    for (std::size_t i = 3; i < fields.size(); ++i) {
      fmt::format_to(std::back_inserter(buf), "\t{}", fields[i]);
    }
    buf.push_back('\n');
  }
  std::fwrite(buf.data(), 1, buf.size(), f);
  std::fclose(f);
  std::fclose(in);
}

// The campaign of make_campaign(1, P) with its runs as LVM files.
std::filesystem::path make_lvm_campaign(int points_per_run) {
  return make_layout_campaign(points_per_run, "lvm", "lvm", write_lvm, R"(
[[layout]]
id = "lvm"
format = "labview-lvm"
rows = "sample"

[layout.columns]
phase = "Phase"
alpha_deg = "Alpha"
beta_deg = "Beta"
q_Pa = "Q"
p_Pa = { column = "P", unit = "kPa" }
T_K = { index = 7, unit = "K" }
N1 = "N1"
N2 = "N2"
AF = "AF"
S1 = "S1"
S2 = "S2"
RM = "RM"

[layout.phase_values]
zero = ["0"]
data = ["1"]
)");
}

void remove_campaign(const std::filesystem::path& dir) {
  const char* keep = std::getenv("SITFLY_BENCH_KEEP");
  if (keep != nullptr && std::string(keep) == "1") {
    std::fprintf(stderr, "bench_reduction: kept %s\n", dir.c_str());
    return;
  }
  std::filesystem::remove_all(dir);
}

// `sitfly reduce` of `dir` per iteration; its samples, points and rate.
void reduce_every_time(benchmark::State& state, const std::filesystem::path& dir) {
  std::size_t samples = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto campaign = sitfly::campaign::read_campaign(dir);
    const auto result = sitfly::reduction::reduce_campaign(campaign);
    sitfly::reduction::write_outputs(campaign, result, {}, dir / "out");
    samples = result.counts.samples_read;
    points = result.points.size();
    benchmark::DoNotOptimize(result.points.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["points"] = static_cast<double>(points);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_ReduceCampaign(benchmark::State& state) {
  const int runs = static_cast<int>(state.range(0));
  const auto dir = make_campaign(runs, static_cast<int>(state.range(1)), state.range(2) == 1);
  reduce_every_time(state, dir);
  remove_campaign(dir);
  state.counters["peak_rss_MiB"] = peak_rss_MiB();
  std::fprintf(stderr,
               "bench_reduction: %d wind runs, %.0f samples, %.0f points, peak RSS %.1f MiB\n",
               runs, static_cast<double>(state.counters["samples"]),
               static_cast<double>(state.counters["points"]), peak_rss_MiB());
}

// Every sample of one pass of `open()`'s reader, timed, with its rate.
template <typename Open>
void read_every_sample(benchmark::State& state, const Open& open) {
  std::size_t samples = 0;
  for (auto _ : state) {
    auto reader = open();
    sitfly::campaign::RunSample s;
    sitfly::Diagnostic d;
    samples = 0;
    double sum = 0.0;
    while (reader.next(s, d, static_cast<sitfly::campaign::PhaseFilter>(state.range(0))) != 0) {
      sum += s.raw[0];
      ++samples;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

// The streaming reader alone (one data pass over one 1M-sample run file): the parsing
// share of the end-to-end figure.
void BM_ReadRunFile(benchmark::State& state) {
  const auto dir = make_campaign(1, 1000);
  const std::array<std::string, 6> channels = {"N1", "N2", "AF", "S1", "S2", "RM"};
  read_every_sample(state, [&] {
    return sitfly::campaign::RunFileReader(dir / "runs/wind_1.csv", "wind_1.csv", channels);
  });
  remove_campaign(dir);
}

// Every sample of run A-1 of the layout campaign in `dir` through the layout reader; the
// campaign is removed after.
void read_layout_run(benchmark::State& state, const std::filesystem::path& dir) {
  const auto campaign = sitfly::campaign::read_campaign(dir);
  read_every_sample(
      state, [&] { return sitfly::campaign::RunSource(campaign, *campaign.find_run("A-1")); });
  remove_campaign(dir);
}

// The layout reader alone over the same run as BM_ReadRunFile, as a facility export.
void BM_ReadLayoutFile(benchmark::State& state) {
  read_layout_run(state, make_export_campaign(1000));
}

// The layout reader alone over the same run as BM_ReadRunFile, as an LVM file.
void BM_ReadLvmFile(benchmark::State& state) {
  read_layout_run(state, make_lvm_campaign(1000));
}

// End to end on the export form of BM_ReduceCampaign/1/1000/0's campaign.
void BM_ReduceLayoutCampaign(benchmark::State& state) {
  const auto dir = make_export_campaign(1000);
  reduce_every_time(state, dir);
  remove_campaign(dir);
}

// One U95 coverage factor (six per reduced point in coefficients.csv), over a sweep of
// non-integer degrees of freedom.
void BM_CoverageFactor(benchmark::State& state) {
  double nu = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sitfly::student_t_coverage_factor(nu));
    nu = nu > 5000.0 ? 1.0 : nu * 1.37;
  }
}

// One direct calibration with a full quadratic matrix (6 x 6 linear + 6 x 21 quadratic
// terms): the per-sample step 2.
void BM_DirectCalibration(benchmark::State& state) {
  sitfly::campaign::BalanceCalibration cal;
  cal.form = sitfly::campaign::CalibrationForm::kDirect;
  cal.linear = sitfly::campaign::Matrix6d::Identity() * 100.0;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 21; ++k) {
      cal.quadratic(i, k) = 0.01 * (i + 1) / (k + 1);
    }
  }
  const sitfly::reduction::Calibrator calibrator(cal);
  sitfly::campaign::Vector6d r;
  r << 0.3, 0.01, 0.05, 0.001, 0.2, 0.002;
  for (auto _ : state) {
    const auto F = calibrator.direct(r);
    benchmark::DoNotOptimize(F.data());
    r[0] += 1e-9;
  }
}

}  // namespace

BENCHMARK(BM_CoverageFactor);
BENCHMARK(BM_DirectCalibration);

BENCHMARK(BM_ReadRunFile)
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kDataOnly))
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kZeroOnly))
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReadLayoutFile)
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kDataOnly))
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kZeroOnly))
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReadLvmFile)
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kDataOnly))
    ->Arg(static_cast<int>(sitfly::campaign::PhaseFilter::kZeroOnly))
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReduceLayoutCampaign)->Iterations(1)->Unit(benchmark::kSecond);

// Smaller first: ru_maxrss is the process's peak so far, so if the 10-run campaign does not
// raise it, memory does not grow with the number of runs.
BENCHMARK(BM_ReduceCampaign)
    ->Args({1, 1000, 0})
    ->Args({10, 1000, 0})
    ->Args({200, 50, 0})
    ->Args({10, 1000, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
