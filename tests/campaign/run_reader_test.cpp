// The streaming run-file reader: samples with line numbers, each per-line problem as a
// Diagnostic, phase filters, buffer refills across long files.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>

#include "campaign/run_reader.hpp"
#include "tiny_campaign.hpp"

namespace sitfly::campaign {
namespace {

const std::array<std::string, 6> kChannels = {"N1", "N2", "AF", "S1", "S2", "RM"};
const std::string kHeader = "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,S2,RM";

RunColumns columns() {
  std::vector<std::string> header;
  std::string h = kHeader;
  std::size_t pos = 0;
  while (true) {
    const auto c = h.find(',', pos);
    header.push_back(h.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) {
      break;
    }
    pos = c + 1;
  }
  RunColumns cols;
  EXPECT_TRUE(locate_columns(header, kChannels, cols).empty());
  return cols;
}

TEST(ParseRunLine, ReadsEveryColumn) {
  RunSample s;
  std::string rule;
  std::string message;
  ASSERT_EQ(parse_run_line("1.5, 7 ,data,-2.5,1,980.5,101325,288.15,1,2,3,4,5,+6e-1", columns(),
                           PhaseFilter::kAll, s, rule, message),
            LineStatus::kSample);
  EXPECT_DOUBLE_EQ(s.time_s, 1.5);
  EXPECT_EQ(s.point, 7);
  EXPECT_EQ(s.phase, Phase::kData);
  EXPECT_DOUBLE_EQ(s.alpha_deg, -2.5);
  EXPECT_DOUBLE_EQ(s.q_Pa, 980.5);
  EXPECT_DOUBLE_EQ(s.T_K, 288.15);
  EXPECT_DOUBLE_EQ(s.raw[5], 0.6);
}

TEST(ParseRunLine, Problems) {
  RunSample s;
  std::string rule;
  std::string message;
  const RunColumns cols = columns();
  EXPECT_EQ(
      parse_run_line("1,1,data,0,0,abc,1,1,1,2,3,4,5,6", cols, PhaseFilter::kAll, s, rule, message),
      LineStatus::kRejected);
  EXPECT_EQ(rule, "non_numeric");
  EXPECT_EQ(message, "column 'q_Pa': 'abc' is not a number");
  EXPECT_EQ(
      parse_run_line("1,1,data,0,0,1,1,1,1,nan,3,4,5,6", cols, PhaseFilter::kAll, s, rule, message),
      LineStatus::kRejected);
  EXPECT_EQ(rule, "not_finite");
  EXPECT_EQ(message, "column 'N2': 'nan' is not a finite number (NaN or infinite)");
  EXPECT_EQ(parse_run_line("1,1,data,0,0,1,1,1,1,2,3", cols, PhaseFilter::kAll, s, rule, message),
            LineStatus::kRejected);
  EXPECT_EQ(rule, "field_count");
  EXPECT_EQ(message, "line has 11 fields, the header has 14");
  EXPECT_EQ(
      parse_run_line("1,1,wind,0,0,1,1,1,1,2,3,4,5,6", cols, PhaseFilter::kAll, s, rule, message),
      LineStatus::kRejected);
  EXPECT_EQ(rule, "bad_phase");
  EXPECT_EQ(
      parse_run_line("1,1.5,data,0,0,1,1,1,1,2,3,4,5,6", cols, PhaseFilter::kAll, s, rule, message),
      LineStatus::kRejected);
  EXPECT_EQ(message, "column 'point': '1.5' is not an integer");
  EXPECT_EQ(parse_run_line("1,1,data,0,0,1e999,1,1,1,2,3,4,5,6", cols, PhaseFilter::kAll, s, rule,
                           message),
            LineStatus::kRejected);
  EXPECT_EQ(rule, "not_finite");
  EXPECT_EQ(
      parse_run_line("1,1,data,0,0,,1,1,1,2,3,4,5,6", cols, PhaseFilter::kAll, s, rule, message),
      LineStatus::kRejected);
  EXPECT_EQ(rule, "non_numeric");
}

TEST(ParseRunNumber, FastPathGivesTheSameDoubleAsFromChars) {
  // Random decimals of every length the fast path takes (and some it hands over).
  std::mt19937_64 rng(42);
  for (int i = 0; i < 200000; ++i) {
    const int int_digits = static_cast<int>(rng() % 8);
    const int frac_digits = static_cast<int>(rng() % 14);
    std::string text = (rng() % 2 != 0U) ? "-" : "";
    for (int k = 0; k < int_digits; ++k) {
      text += static_cast<char>('0' + rng() % 10);
    }
    if (int_digits == 0) {
      text += '0';
    }
    if (frac_digits > 0) {
      text += '.';
      for (int k = 0; k < frac_digits; ++k) {
        text += static_cast<char>('0' + rng() % 10);
      }
    }
    double fast = 0.0;
    double reference = 0.0;
    ASSERT_TRUE(parse_run_number(text, fast)) << text;
    std::from_chars(text.data(), text.data() + text.size(), reference);
    ASSERT_EQ(fast, reference) << text;
    ASSERT_EQ(std::signbit(fast), std::signbit(reference)) << text;
  }
  double v = 0.0;
  EXPECT_TRUE(parse_run_number(" +1.5e-3 ", v));
  EXPECT_EQ(v, 1.5e-3);
  EXPECT_TRUE(parse_run_number("12345678901234567890123.5", v));  // long: from_chars
  EXPECT_EQ(v, 12345678901234567890123.5);
  EXPECT_TRUE(parse_run_number("0.1000000000000000055511151231257827", v));
  EXPECT_EQ(v, 0.1);
  EXPECT_TRUE(parse_run_number(".5", v));
  EXPECT_EQ(v, 0.5);
  EXPECT_FALSE(parse_run_number("1.2.3", v));
  EXPECT_FALSE(parse_run_number("-", v));
  EXPECT_FALSE(parse_run_number(".", v));
  EXPECT_FALSE(parse_run_number("inf", v));
  EXPECT_FALSE(parse_run_number("1e400", v));
}

TEST(ParseRunLine, PhaseFilters) {
  RunSample s;
  std::string rule;
  std::string message;
  const RunColumns cols = columns();
  const std::string zero = "1,0,zero,0,0,0,1,1,1,2,3,4,5,6";
  const std::string bad = "1,0,zero,0";
  EXPECT_EQ(parse_run_line(zero, cols, PhaseFilter::kDataOnly, s, rule, message),
            LineStatus::kOtherPhase);
  EXPECT_EQ(parse_run_line(zero, cols, PhaseFilter::kZeroOnly, s, rule, message),
            LineStatus::kSample);
  // Structural problems are reported by the data pass only (once).
  EXPECT_EQ(parse_run_line(bad, cols, PhaseFilter::kZeroOnly, s, rule, message),
            LineStatus::kSkipped);
  EXPECT_EQ(parse_run_line(bad, cols, PhaseFilter::kDataOnly, s, rule, message),
            LineStatus::kRejected);
}

class RunReaderFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            fmt::format("sitfly-run-reader-{}-{}.csv", static_cast<long>(::getpid()),
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void put(const std::string& text) { std::ofstream(path_, std::ios::binary) << text; }
  std::filesystem::path path_;
};

TEST_F(RunReaderFile, MetadataLineNumbersAndDiagnostics) {
  put("# facility: T1\r\n# note\r\n" + kHeader + "\r\n" +
      "0,0,zero,0,0,0,101325,288,1,2,3,4,5,6\r\n"
      "\r\n"
      "0.1,1,data,0,0,980,101325,288,1,2,x,4,5,6\r\n"
      "0.2,1,data,0,0,980,101325,288,1,2,3,4,5,6");  // no final newline
  RunFileReader reader(path_, "runs/r.csv", kChannels);
  ASSERT_TRUE(reader.has_header());
  ASSERT_EQ(reader.metadata().size(), 2U);
  EXPECT_EQ(reader.metadata()[0].first, "facility");
  EXPECT_EQ(reader.metadata()[0].second, "T1");
  RunSample s;
  Diagnostic d;
  ASSERT_EQ(reader.next(s, d), RunFileReader::kSample);
  EXPECT_EQ(s.line, 4);
  EXPECT_EQ(s.phase, Phase::kZero);
  ASSERT_EQ(reader.next(s, d), RunFileReader::kRejected);
  EXPECT_EQ(d.file, "runs/r.csv");
  EXPECT_EQ(d.line, 6);
  EXPECT_EQ(d.rule, "non_numeric");
  EXPECT_EQ(to_string(d), "runs/r.csv:6: column 'AF': 'x' is not a number (non_numeric)");
  ASSERT_EQ(reader.next(s, d), RunFileReader::kSample);
  EXPECT_EQ(s.line, 7);
  EXPECT_DOUBLE_EQ(s.raw[5], 6.0);
  EXPECT_EQ(reader.next(s, d), RunFileReader::kEnd);
}

TEST_F(RunReaderFile, EmptyFileHasNoHeader) {
  put("# only metadata\n\n");
  RunFileReader reader(path_, "runs/e.csv", kChannels);
  EXPECT_FALSE(reader.has_header());
  RunSample s;
  Diagnostic d;
  EXPECT_EQ(reader.next(s, d), RunFileReader::kEnd);
}

TEST_F(RunReaderFile, MissingChannelThrows) {
  put("time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,S2\n");
  EXPECT_THROW(RunFileReader(path_, "runs/m.csv", kChannels), Error);
}

TEST_F(RunReaderFile, StreamsAcrossBufferRefillsAndCountsOtherPhase) {
  // ~6 MiB: many refills of the 1 MiB buffer, plus one line longer than the buffer.
  std::string text = kHeader + ",comment\n";
  const int n = 80000;
  for (int i = 0; i < n; ++i) {
    text +=
        fmt::format("{},{},{},1.25,0,980,101325,288.15,{},2,3,4,5,6,{}\n", i, i / 100,
                    i % 100 == 0 ? "zero" : "data", i, i == 5000 ? std::string(1500000, 'c') : "x");
  }
  put(text);
  RunFileReader reader(path_, "runs/big.csv", kChannels);
  RunSample s;
  Diagnostic d;
  long count = 0;
  double sum = 0.0;
  while (const auto st = reader.next(s, d, PhaseFilter::kDataOnly)) {
    ASSERT_EQ(st, RunFileReader::kSample) << to_string(d);
    EXPECT_EQ(s.line, static_cast<long>(s.raw[0]) + 2);
    sum += s.raw[0];
    ++count;
  }
  EXPECT_EQ(count, n - n / 100);
  EXPECT_EQ(reader.other_phase_lines(), n / 100);
  EXPECT_EQ(reader.lines_read(), n + 1);
  double expected = 0.0;
  for (int i = 0; i < n; ++i) {
    expected += i % 100 == 0 ? 0.0 : i;
  }
  EXPECT_DOUBLE_EQ(sum, expected);
}

}  // namespace
}  // namespace sitfly::campaign
