// The layout reader (campaign/layout_reader.hpp) on small files: every unit of the spec
// converted to the campaign unit, decimal-exact units giving the same doubles as the
// campaign unit's text, clock times across midnight, decimal commas, comment and
// preamble lines, and LVM files of several segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "campaign/campaign.hpp"
#include "campaign/layout_reader.hpp"
#include "campaign/run_source.hpp"
#include "common/units.hpp"
#include "tiny_campaign.hpp"

namespace sitfly::campaign {
namespace {

using sitfly::testing::replace_all;
using sitfly::testing::TinyCampaign;

/// A tiny campaign whose wind run A-1 is `file_text` read through `layout_text`.
Campaign layout_campaign(TinyCampaign& t, const std::string& layout_text,
                         const std::string& file_text, const std::string& file = "runs/A_1.txt") {
  replace_all(t.manifest, "file = \"runs/A_1.csv\"", "file = \"" + file + "\"\nlayout = \"f\"");
  t.manifest += layout_text;
  t.runs.erase("runs/A_1.csv");
  t.raw_runs[file] = file_text;
  t.write();
  return read_campaign(t.dir);
}

std::vector<RunSample> samples(const Campaign& c, PhaseFilter filter = PhaseFilter::kAll) {
  RunSource source(c, *c.find_run("A-1"));
  std::vector<RunSample> out;
  RunSample s;
  Diagnostic d;
  while (const auto st = source.next(s, d, filter)) {
    EXPECT_EQ(st, RunFileReader::kSample) << to_string(d);
    out.push_back(s);
  }
  return out;
}

constexpr const char* kChannels = R"(N1 = { index = 9 }
N2 = { index = 10 }
AF = { index = 11 }
S1 = { index = 12 }
S2 = { index = 13 }
RM = { index = 14, scale = 2.0, offset = -1.0 }
)";

TEST(LayoutUnits, EveryUnitConvertsToTheCampaignUnit) {
  struct Case {
    std::string quantity;
    std::string unit;
    std::string text;
    double expected;  // campaign unit
  };
  const double psi = 6894.757293168;
  const std::vector<Case> cases = {
      {"alpha_deg", "rad", "0.5", 0.5 * 180.0 / kPi},
      {"beta_deg", "deg", "-3.25", -3.25},
      {"q_Pa", "psi", "0.1", 0.1 * psi},
      {"q_Pa", "psf", "20", 20.0 * psi / 144.0},
      {"q_Pa", "kPa", "0.98", 980.0},
      {"q_Pa", "mbar", "9.8", 980.0},
      {"q_Pa", "inH2O", "4", 4.0 * 249.08891},
      {"q_Pa", "mmHg", "7.5", 7.5 * 133.322387415},
      {"p_Pa", "inHg", "29.92", 29.92 * 25.4 * 133.322387415},
      {"p_Pa", "hPa", "1013.25", 101325.0},
      {"T_K", "degF", "59", 288.15},
      {"T_K", "degR", "518.67", 288.15},
      {"T_K", "degC", "15", 288.15},
      {"time_s", "ms", "2500", 2.5},
      {"time_s", "s", "2.5", 2.5},
  };
  for (const Case& k : cases) {
    TinyCampaign t("units");
    std::string layout =
        "\n[[layout]]\nid = \"f\"\nformat = \"delimited\"\ndelimiter = \"tab\"\n\n"
        "[layout.columns]\nphase = { index = 3 }\n";
    const char* quantities[] = {"time_s", "point", "alpha_deg", "beta_deg", "q_Pa", "p_Pa", "T_K"};
    const int positions[] = {1, 2, 4, 5, 6, 7, 8};
    for (int i = 0; i < 7; ++i) {
      layout += fmt::format("{} = {{ index = {}{} }}\n", quantities[i], positions[i],
                            k.quantity == quantities[i] ? ", unit = \"" + k.unit + "\"" : "");
    }
    layout += kChannels;
    std::string row[14] = {"0",      "0", "zero", "0", "0", "0", "101325",
                           "288.15", "1", "2",    "3", "4", "5", "6"};
    for (int i = 0; i < 7; ++i) {
      if (k.quantity == quantities[i]) {
        row[positions[i] - 1] = k.text;
      }
    }
    std::string line = row[0];
    for (int i = 1; i < 14; ++i) {
      line += "\t" + row[i];
    }
    const Campaign c =
        layout_campaign(t, layout, "a\tb\tc\td\te\tf\tg\th\ti\tj\tk\tl\tm\tn\n" + line + "\n");
    const auto s = samples(c);
    ASSERT_EQ(s.size(), 1U) << k.unit;
    const double got = k.quantity == "alpha_deg"  ? s[0].alpha_deg
                       : k.quantity == "beta_deg" ? s[0].beta_deg
                       : k.quantity == "q_Pa"     ? s[0].q_Pa
                       : k.quantity == "p_Pa"     ? s[0].p_Pa
                       : k.quantity == "T_K"      ? s[0].T_K
                                                  : s[0].time_s;
    EXPECT_NEAR(got, k.expected, 1e-9 * std::max(1.0, std::abs(k.expected))) << k.unit;
    EXPECT_EQ(s[0].raw[5], 2.0 * 6.0 - 1.0);  // scale and offset of a channel
    EXPECT_EQ(s[0].phase, Phase::kZero);
  }
}

TEST(LayoutUnits, DecimalExactUnitsGiveTheDoublesOfTheCampaignUnitsText) {
  // hPa and deg C (decimal comma) read to the very doubles the Pa and K texts give.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<long> p_tenths(800000, 1100000);  // 80000.0 .. 110000.0 Pa
  std::uniform_int_distribution<long> t_cents(24000, 32000);      // 240.00 .. 320.00 K
  std::string file = "P;T;Q\n";
  std::vector<std::pair<std::string, std::string>> si;
  for (int i = 0; i < 2000; ++i) {
    const long p = p_tenths(rng);
    const long t = t_cents(rng);
    const std::string p_Pa = fmt::format("{}.{}", p / 10, p % 10);
    const std::string T_K = fmt::format("{}.{:02}", t / 100, t % 100);
    const long c = t - 27315;  // deg C in hundredths
    const std::string T_C =
        fmt::format("{}{},{:02}", c < 0 ? "-" : "", std::abs(c) / 100, std::abs(c) % 100);
    file += fmt::format("{},{:03};{};980\n", p / 1000, p % 1000 * 1, T_C);
    si.emplace_back(p_Pa, T_K);
  }
  TinyCampaign t("exact");
  const std::string layout = std::string(R"(
[[layout]]
id = "f"
format = "delimited"
delimiter = "semicolon"
decimal = ","

[layout.columns]
alpha_deg = { index = 3, scale = 0.0001 }
p_Pa = { column = "P", unit = "hPa" }
T_K = { column = "T", unit = "degC" }
q_Pa = "Q"
)") + "N1 = \"Q\"\nN2 = \"Q\"\nAF = \"Q\"\nS1 = \"Q\"\nS2 = \"Q\"\nRM = \"Q\"\n";
  replace_all(t.manifest, "kind = \"wind\"",
              "kind = \"wind\"\nzero = { run = \"A-tare\" }\nset = { "
              "beta_deg = 0.0 }");
  const Campaign c = layout_campaign(t, layout, file);
  const auto s = samples(c);
  ASSERT_EQ(s.size(), si.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    double p = 0.0;
    double T = 0.0;
    ASSERT_TRUE(parse_run_number(si[i].first, p));
    ASSERT_TRUE(parse_run_number(si[i].second, T));
    ASSERT_EQ(s[i].p_Pa, p) << si[i].first;
    ASSERT_EQ(s[i].T_K, T) << si[i].second;
    EXPECT_EQ(s[i].time_s, static_cast<double>(i));  // no time column: acquisition order
    EXPECT_EQ(s[i].point, 0);                        // no point column, sample rows: one point
  }
}

TEST(LayoutClock, ParsesTimesOfDay) {
  EXPECT_EQ(parse_clock_ns("00:00:00"), 0);
  EXPECT_EQ(parse_clock_ns("1:02:03.5"), ((3600LL + 120 + 3) * 1000000000LL) + 500000000LL);
  EXPECT_EQ(parse_clock_ns("23:59:59,25", ','), 86399250000000LL);
  EXPECT_EQ(parse_clock_ns("12:00:00.1234567891"), 43200123456789LL);  // 1 ns resolution
  for (const char* bad :
       {"24:00:00", "12:60:00", "12:00:60", "12:00", "12:00:00.", "a:b:c", "12:00:00.5x", ""}) {
    EXPECT_FALSE(parse_clock_ns(bad).has_value()) << bad;
  }
}

TEST(LayoutClock, RunTimeCountsFromTheFirstLineAndCrossesMidnightOnce) {
  TinyCampaign t("clock");
  const std::string layout = std::string(R"(
[[layout]]
id = "f"
format = "delimited"
delimiter = "whitespace"
header_line = 3
comment_prefix = "//"

[layout.columns]
time_s = { column = "Time", unit = "clock" }
phase = "Ph"
alpha_deg = "A"
q_Pa = "Q"
)") + kChannels + "\n[layout.phase_values]\nzero = [\"Z\", \"z\"]\ndata = [\"D\"]\n";
  replace_all(t.manifest, "kind = \"wind\"",
              "kind = \"wind\"\nset = { beta_deg = 0.0, p_Pa = 101325.0, T_K = 288.15 }");
  const std::string file =
      "facility export, run 7\n"
      "operator: x\n"
      "  Time     Ph  A   Q  c5 c6 c7 c8 n1 n2 n3 n4 n5 n6\n"
      "// comment\n"
      "23:59:59.5 Z   0   0  x  x  x  x  1  1  1  1  1  1\n"
      "\n"
      "00:00:00.5 D   5 980  x  x  x  x  2  2  2  2  2  2\n"
      "00:00:02.0 z   0   0  x  x  x  x  1  1  1  1  1  1\n"
      "23:59:59.9 D   5 980  x  x  x  x  2  2  2  2  2  2\n";
  const Campaign c = layout_campaign(t, layout, file);
  const auto s = samples(c);
  ASSERT_EQ(s.size(), 4U);
  EXPECT_EQ(s[0].time_s, 0.0);
  EXPECT_EQ(s[1].time_s, 1.0);
  EXPECT_EQ(s[2].time_s, 2.5);
  EXPECT_EQ(s[2].phase, Phase::kZero);
  // A clock that goes forward again is read forward: the same time a day on.
  EXPECT_NEAR(s[3].time_s, 86400.4, 1e-9);
  EXPECT_EQ(s[1].alpha_deg, 5.0);
  EXPECT_EQ(s[1].line, 7);
  // The zero pass follows the clock through the data lines it skips.
  const auto zeros = samples(c, PhaseFilter::kZeroOnly);
  ASSERT_EQ(zeros.size(), 2U);
  EXPECT_EQ(zeros[1].time_s, 2.5);
}

std::string lvm_segment(const std::string& time, const std::string& rows) {
  return "Channels\t8\t\t\t\t\t\t\t\t\nSamples\t2\t2\t2\t2\t2\t2\t2\t2\t\nTime\t" + time + "\t" +
         time + "\t\nX0\t0.0\t\n***End_of_Header***\t\t\t\t\t\t\t\t\t\n" +
         "X_Value\tPh\tAlpha\tQ\tB1\tB2\tB3\tB4\tB5\tB6\tComment\n" + rows;
}

TEST(LabviewLvmReader, SegmentsAreReadOneAfterTheOtherAsPointsOnOneClock) {
  TinyCampaign t("lvm");
  const std::string layout = R"(
[[layout]]
id = "f"
format = "labview-lvm"

[layout.columns]
phase = "Ph"
alpha_deg = "Alpha"
q_Pa = "Q"
N1 = "B1"
N2 = "B2"
AF = "B3"
S1 = "B4"
S2 = "B5"
RM = "B6"

[layout.phase_values]
zero = ["0"]
data = ["1"]
)";
  replace_all(t.manifest, "kind = \"wind\"",
              "kind = \"wind\"\nset = { beta_deg = 0.0, p_Pa = 101325.0, T_K = 288.15 }");
  const std::string file =
      "LabVIEW Measurement\t\r\nSeparator\tTab\r\nDecimal_Separator\t,\r\n"
      "***End_of_Header***\t\r\n\t\r\n" +
      lvm_segment("23:59:59,5",
                  "0,0\t0\t0\t0\t1\t1\t1\t1\t1\t1\n0,25\t0\t0\t0\t1\t1\t1\t1\t1\t1\n") +
      lvm_segment("00:00:02,0",
                  "0,0\t1\t5\t980\t2\t2\t2\t2\t2\t2,5\n0,25\t1\t5\t980\t2\t2\t2\t2\t2\t2\n");
  const Campaign c = layout_campaign(t, layout, file, "runs/A_1.lvm");
  const auto s = samples(c);
  ASSERT_EQ(s.size(), 4U);
  EXPECT_EQ(s[0].point, 0);
  EXPECT_EQ(s[2].point, 1);  // one point per segment
  EXPECT_EQ(s[1].time_s, 0.25);
  EXPECT_EQ(s[2].time_s, 2.5);  // the second segment 2.5 s after the first, past midnight
  EXPECT_EQ(s[3].time_s, 2.75);
  EXPECT_EQ(s[2].raw[5], 2.5);  // decimal comma
  EXPECT_EQ(s[3].line, 21);
}

// A delimited file of `lines` random lines (clock time, point, phase, alpha, beta, q,
// p in hPa, T in deg C, six channels, the last scaled), its fields padded with blanks,
// signed and unsigned, as `separator` and `decimal` write them; with `exponent`, one
// channel field of every line is written with an exponent (the same decimal), so that
// the one-pass parser gives the line up to the general path.
std::string random_export(std::uint64_t seed, int lines, char separator, char decimal,
                          bool exponent) {
  std::mt19937_64 rng(seed);
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const std::string sep(1, separator);
  const bool blanks = separator != ' ';  // padding only where blanks do not separate
  const auto pad = [&](const std::string& text) {
    return blanks ? std::string(static_cast<std::size_t>(pick(2)), ' ') + text +
                        std::string(static_cast<std::size_t>(pick(2)), ' ')
                  : text;
  };
  // A decimal of `digits` digits with `fraction` after the mark; or its exponent form.
  const auto number = [&](int digits, int fraction, bool signed_, bool as_exponent) {
    long long m = 0;
    for (int k = 0; k < digits; ++k) {
      m = m * 10 + pick(10);
    }
    const bool negative = signed_ && pick(2) == 1 && m != 0;
    const bool plus = signed_ && !negative && pick(4) == 0;
    if (as_exponent) {  // the same draws either way: the two files differ in this field only
      return fmt::format("{}{}E-{}", negative ? "-" : "", m, fraction);
    }
    std::string text = fmt::format("{:0{}}", m, fraction + 1);
    if (fraction > 0) {
      text.insert(text.size() - static_cast<std::size_t>(fraction), 1, decimal);
    }
    return (negative ? "-" : (plus ? "+" : "")) + text;
  };
  std::string out =
      fmt::format("Time{0}Pt{0}Ph{0}A{0}B{0}Q{0}P{0}T{0}N1{0}N2{0}AF{0}S1{0}S2{0}RM\n", sep);
  long long ms = (23 * 3600 + 59 * 60) * 1000LL;
  for (int i = 0; i < lines; ++i) {
    ms += 1 + pick(900);
    const long long day = ms % (86400 * 1000LL);
    std::vector<std::string> f = {
        fmt::format("{}:{:02}:{:02}{}{:03}", day / 3600000, day / 60000 % 60, day / 1000 % 60,
                    pick(2) == 0 ? '.' : decimal, day % 1000),
        std::to_string(pick(40)),
        pick(5) == 0 ? "Z" : "D",
        number(1 + pick(4), pick(3), true, false),
        number(1, 0, true, false),
        number(3 + pick(3), pick(3), false, false),
        number(6, 2, false, false),
        number(1 + pick(4), pick(3), true, false)};
    const int exponent_field = pick(6);
    for (int c = 0; c < 6; ++c) {
      f.push_back(number(1 + pick(7), pick(7), true, exponent && c == exponent_field));
    }
    for (std::size_t k = 0; k < f.size(); ++k) {
      out += pad(f[k]) + (k + 1 < f.size() ? sep : "\n");
    }
  }
  return out;
}

TEST(LayoutReader, OnePassParserAgreesWithTheGeneralPath) {
  // Each form read twice: as written (the one-pass parser) and with one field per line
  // in exponent form (every line through the general path): the same samples, bit for bit.
  struct Form {
    const char* delimiter;
    char separator;
    char decimal;
  };
  for (const Form form : {Form{"semicolon", ';', ','}, Form{"tab", '\t', '.'},
                          Form{"comma", ',', '.'}, Form{"whitespace", ' ', ','}}) {
    const std::string layout = fmt::format(R"(
[[layout]]
id = "f"
format = "delimited"
delimiter = "{}"
decimal = "{}"
header_line = 1

[layout.columns]
time_s = {{ column = "Time", unit = "clock" }}
point = "Pt"
phase = "Ph"
alpha_deg = "A"
beta_deg = "B"
q_Pa = "Q"
p_Pa = {{ column = "P", unit = "hPa" }}
T_K = {{ column = "T", unit = "degC" }}
N1 = "N1"
N2 = "N2"
AF = "AF"
S1 = "S1"
S2 = "S2"
RM = {{ column = "RM", scale = 2.0, offset = -1.0 }}

[layout.phase_values]
zero = ["Z"]
data = ["D"]
)",
                                           form.delimiter, form.decimal);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(fmt::format("{}, seed {}", form.delimiter, seed));
      TinyCampaign plain_dir("one-pass");
      TinyCampaign general_dir("general");
      const Campaign plain = layout_campaign(
          plain_dir, layout, random_export(seed, 400, form.separator, form.decimal, false));
      const Campaign general = layout_campaign(
          general_dir, layout, random_export(seed, 400, form.separator, form.decimal, true));
      for (const PhaseFilter filter :
           {PhaseFilter::kAll, PhaseFilter::kDataOnly, PhaseFilter::kZeroOnly}) {
        const auto a = samples(plain, filter);
        const auto b = samples(general, filter);
        ASSERT_EQ(a.size(), b.size());
        ASSERT_GT(a.size(), 20U);
        for (std::size_t i = 0; i < a.size(); ++i) {
          SCOPED_TRACE(fmt::format("sample {} (line {})", i, a[i].line));
          EXPECT_EQ(a[i].line, b[i].line);
          EXPECT_EQ(a[i].point, b[i].point);
          EXPECT_EQ(a[i].phase, b[i].phase);
          const double va[] = {a[i].time_s, a[i].alpha_deg, a[i].beta_deg,
                               a[i].q_Pa,   a[i].p_Pa,      a[i].T_K};
          const double vb[] = {b[i].time_s, b[i].alpha_deg, b[i].beta_deg,
                               b[i].q_Pa,   b[i].p_Pa,      b[i].T_K};
          for (std::size_t k = 0; k < 6; ++k) {
            EXPECT_EQ(va[k], vb[k]) << "quantity " << k;
          }
          for (std::size_t c = 0; c < 6; ++c) {
            EXPECT_EQ(a[i].raw[c], b[i].raw[c]) << "channel " << c;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace sitfly::campaign
