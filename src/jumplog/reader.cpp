// FlySight 1 and FlySight 2 logs (reader.hpp; the rules are in docs/jumplog.md).
//
// FlySight 1: a header line naming the columns, a units line, then one row per GNSS
// solution with an ISO 8601 UTC time. FlySight 2 TRACK.CSV: "$FLYS,1", "$VAR" lines,
// "$COL,GNSS,<columns>" and "$UNIT,GNSS,<units>", "$DATA", then "$GNSS,<fields>" rows;
// SENSOR.CSV the same with $BARO, $IMU, ..., and $TIME rows (device uptime, GPS time of
// week, GPS week) that tie the uptime to GPS time.
//
// Both: lines may end in LF, CRLF or CR CR LF; a file re-saved by a spreadsheet may
// quote fields, add trailing commas and drop FlySight 2's '$'; a header block may be
// repeated (a log appended to); the last line may be cut mid-write.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "common/units.hpp"
#include "jumplog/median.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/utc_time.hpp"

namespace sitfly::jumplog {
namespace {

struct Line {
  long number = 0;
  std::string_view text;
  bool ended = true;  ///< false: the file ends inside this line
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  long n = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    std::string_view line =
        end == std::string_view::npos ? text.substr(pos) : text.substr(pos, end - pos);
    while (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    lines.push_back({++n, line, end != std::string_view::npos});
    if (end == std::string_view::npos) {
      break;
    }
    pos = end + 1;
  }
  return lines;
}

/// Fields of a line: comma separated, blanks trimmed, surrounding double quotes removed
/// (a quoted field holds no comma in a FlySight log), trailing empty fields dropped
/// (a spreadsheet's trailing commas).
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out = sitfly::split_fields(line);  // common/csv_table.hpp
  for (std::string_view& f : out) {
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') {
      f = trim_blanks(f.substr(1, f.size() - 2));
    }
  }
  while (!out.empty() && out.back().empty()) {
    out.pop_back();
  }
  return out;
}

std::string_view record_name(std::string_view first_field) {
  if (!first_field.empty() && first_field.front() == '$') {
    first_field.remove_prefix(1);
  }
  return first_field;
}

/// Fast strict double of a field (the whole field, finite).
bool number(std::string_view s, double& out) {
  if (s.empty()) {
    return false;
  }
  if (s.front() == '+') {
    s.remove_prefix(1);
  }
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool integer(std::string_view s, int& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Column roles of a GNSS row.
enum Col { kTime, kLat, kLon, kHmsl, kVelN, kVelE, kVelD, kHacc, kVacc, kSacc, kFix, kSats, kCols };
constexpr std::array<std::string_view, kCols> kColNames = {"time", "lat",  "lon",    "hMSL",
                                                           "velN", "velE", "velD",   "hAcc",
                                                           "vAcc", "sAcc", "gpsFix", "numSV"};
constexpr int kRequired = kVelD + 1;  // time..velD are required

struct Columns {
  std::array<int, kCols> index{};
  std::size_t count = 0;  ///< fields of a row (without the record name in FlySight 2)
};

/// Map header names to roles; returns the missing required names.
std::vector<std::string> map_columns(const std::vector<std::string_view>& names, Columns& cols) {
  cols.index.fill(-1);
  cols.count = names.size();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (int c = 0; c < kCols; ++c) {
      if (names[i] == kColNames[static_cast<std::size_t>(c)] &&
          cols.index[static_cast<std::size_t>(c)] < 0) {
        cols.index[static_cast<std::size_t>(c)] = static_cast<int>(i);
      }
    }
  }
  std::vector<std::string> missing;
  for (int c = 0; c < kRequired; ++c) {
    if (cols.index[static_cast<std::size_t>(c)] < 0) {
      missing.emplace_back(kColNames[static_cast<std::size_t>(c)]);
    }
  }
  return missing;
}

struct RawRow {
  long line = 0;
  long long utc_us = 0;
  GnssSample s;
};

class Reader {
 public:
  Reader(const std::string& source, const ReadOptions& options, Track& track)
      : source_(source), options_(options), track_(track) {}

  void diag(long line, std::string rule, std::string message) {
    track_.diagnostics.push_back({source_, line, "", std::move(rule), std::move(message)});
  }

  /// Parse one data row given its fields (without a FlySight 2 record name).
  void row(const Line& line, const std::vector<std::string_view>& f, const Columns& cols) {
    const auto field = [&](Col c) -> std::string_view {
      const int i = cols.index[static_cast<std::size_t>(c)];
      return i >= 0 && static_cast<std::size_t>(i) < f.size() ? f[static_cast<std::size_t>(i)]
                                                              : std::string_view{};
    };
    if (f.size() < cols.count) {
      if (!line.ended) {
        diag(line.number, "truncated_line",
             fmt::format("the file ends inside this line ({} of {} fields): the log was cut "
                         "mid-write and the line is not used",
                         f.size(), cols.count));
      } else {
        diag(line.number, "short_row",
             fmt::format("{} fields, the header has {}: row left out", f.size(), cols.count));
      }
      return;
    }
    RawRow r;
    r.line = line.number;
    const auto utc = detail::parse_utc_us(field(kTime));
    if (!utc) {
      diag(line.number, line.ended ? "bad_time" : "truncated_line",
           fmt::format("time '{}' is not an ISO 8601 UTC time: row left out", field(kTime)));
      return;
    }
    r.utc_us = *utc;
    if (rows_.empty()) {
      first_time_ = std::string(field(kTime));
    }
    GnssSample& s = r.s;
    s.line = line.number;
    double* targets[] = {&s.lat_deg,     &s.lon_deg,     &s.hmsl_m,
                         &s.v_W_mps.x(), &s.v_W_mps.y(), &s.v_W_mps.z()};
    for (int c = kLat; c <= kVelD; ++c) {
      if (!number(field(static_cast<Col>(c)), *targets[c - kLat])) {
        diag(line.number, line.ended ? "bad_number" : "truncated_line",
             fmt::format("{} '{}' is not a number: row left out",
                         kColNames[static_cast<std::size_t>(c)], field(static_cast<Col>(c))));
        return;
      }
    }
    double* acc[] = {&s.hacc_m, &s.vacc_m, &s.sacc_mps};
    for (int c = kHacc; c <= kSacc; ++c) {
      *acc[c - kHacc] = kNaN;
      if (cols.index[static_cast<std::size_t>(c)] >= 0 &&
          !number(field(static_cast<Col>(c)), *acc[c - kHacc])) {
        diag(line.number, line.ended ? "bad_number" : "truncated_line",
             fmt::format("{} '{}' is not a number: row left out",
                         kColNames[static_cast<std::size_t>(c)], field(static_cast<Col>(c))));
        return;
      }
    }
    s.gps_fix = 3;
    if (cols.index[kFix] >= 0 && !integer(field(kFix), s.gps_fix)) {
      diag(line.number, "bad_number",
           fmt::format("gpsFix '{}' is not an integer: row left out", field(kFix)));
      return;
    }
    s.satellites = -1;
    if (cols.index[kSats] >= 0 && !integer(field(kSats), s.satellites)) {
      diag(line.number, line.ended ? "bad_number" : "truncated_line",
           fmt::format("numSV '{}' is not an integer: row left out", field(kSats)));
      return;
    }
    rows_.push_back(r);
  }

  void read_flysight1(const std::vector<Line>& lines) {
    track_.format = Format::kFlySight1;
    Columns cols;
    std::size_t i = 0;
    while (i < lines.size() && trim_blanks(lines[i].text).empty()) {
      ++i;
    }
    const auto header = split_fields(lines[i].text);
    const auto missing = map_columns(header, cols);
    if (!missing.empty()) {
      throw Error(fmt::format(
          "{}:{}: not a FlySight track: the FlySight 1 header lacks column(s) '{}' (needs {})",
          source_, lines[i].number, fmt::join(missing, "', '"),
          "time,lat,lon,hMSL,velN,velE,velD[,hAcc,vAcc,sAcc,gpsFix,numSV]"));
    }
    for (++i; i < lines.size(); ++i) {
      const Line& line = lines[i];
      if (trim_blanks(line.text).empty()) {
        continue;
      }
      const auto f = split_fields(line.text);
      if (f.empty()) {
        continue;
      }
      if (f[0] == "time") {  // a header block again (a log appended to)
        Columns again;
        const auto miss = map_columns(f, again);
        if (!miss.empty()) {
          throw Error(fmt::format("{}:{}: repeated header lacks column(s) '{}'", source_,
                                  line.number, fmt::join(miss, "', '")));
        }
        cols = again;
        diag(line.number, "repeated_header",
             "the header is repeated here (a log appended to): read on with its columns");
        continue;
      }
      if (f[0].empty() && f.size() > 1 && !f[1].empty() && f[1].front() == '(') {
        continue;  // the units line
      }
      row(line, f, cols);
    }
  }

  void read_flysight2(const std::vector<Line>& lines) {
    track_.format = Format::kFlySight2;
    std::optional<Columns> cols;
    bool data = false;
    for (const Line& line : lines) {
      if (trim_blanks(line.text).empty()) {
        continue;
      }
      auto f = split_fields(line.text);
      if (f.empty()) {
        continue;
      }
      const std::string_view rec = record_name(f[0]);
      f.erase(f.begin());
      if (rec == "FLYS" || rec == "VAR" || rec == "UNIT") {
        if (rec == "FLYS" && data) {
          diag(line.number, "repeated_header",
               "a header block starts again here (a log appended to): read on");
          data = false;
        }
        continue;
      }
      if (rec == "DATA") {
        data = true;
        continue;
      }
      if (rec == "COL") {
        if (!f.empty() && f[0] == "GNSS") {
          Columns c;
          const std::vector<std::string_view> names(f.begin() + 1, f.end());
          const auto missing = map_columns(names, c);
          if (!missing.empty()) {
            throw Error(fmt::format("{}:{}: not a FlySight track: $COL,GNSS lacks column(s) '{}'",
                                    source_, line.number, fmt::join(missing, "', '")));
          }
          cols = c;
        }
        continue;
      }
      if (rec == "GNSS") {
        if (!cols) {
          throw Error(
              fmt::format("{}:{}: $GNSS row before any $COL,GNSS line", source_, line.number));
        }
        row(line, f, *cols);
        continue;
      }
      diag(line.number, "unknown_record",
           fmt::format("record '{}' is not part of a TRACK.CSV: line left out", rec));
    }
    if (!cols) {
      throw Error(fmt::format("{}: not a FlySight track: no $COL,GNSS line", source_));
    }
  }

  /// Flags, gaps and the diagnostics of flagged stretches; rows -> samples.
  void finish() {
    if (rows_.empty()) {
      throw Error(fmt::format("{}: not a FlySight track: no GNSS row", source_));
    }
    const long long t0 = rows_.front().utc_us;
    auto& out = track_.samples;
    out.reserve(rows_.size());
    long long last_us = std::numeric_limits<long long>::min();
    for (RawRow& r : rows_) {
      GnssSample s = r.s;
      // A division, so that t_s is the double nearest the decimal microseconds (x 1e-6
      // would give 0.19999999999999998 s for 200000 us).
      s.t_s = static_cast<double>(r.utc_us - t0) / 1e6;
      if (s.gps_fix < 3) {
        s.flags |= kNoFix;
      }
      if (s.satellites >= 0 && s.satellites < options_.min_satellites) {
        s.flags |= kFewSatellites;
      }
      if (s.hacc_m > options_.max_hacc_m) {
        s.flags |= kPoorPosition;
      }
      if (s.sacc_mps > options_.max_sacc_mps) {
        s.flags |= kPoorSpeed;
      }
      if (r.utc_us == last_us) {
        s.flags |= kDuplicateTime;
      } else if (r.utc_us < last_us) {
        s.flags |= kTimeBackwards;
      }
      last_us = std::max(last_us, r.utc_us);
      out.push_back(s);
    }
    // Gaps: steps between usable samples longer than gap_factor x the median step.
    std::vector<double> steps;
    double prev = kNaN;
    for (const auto& s : out) {
      if (s.usable()) {
        if (std::isfinite(prev)) {
          steps.push_back(s.t_s - prev);
        }
        prev = s.t_s;
      }
    }
    if (!steps.empty()) {
      const double median = detail::median(steps);
      prev = kNaN;
      for (auto& s : out) {
        if (!s.usable()) {
          continue;
        }
        if (std::isfinite(prev) && s.t_s - prev > options_.gap_factor * median) {
          s.flags |= kAfterGap;
          diag(s.line, "time_gap",
               fmt::format("{} s without a usable solution before this row (median step {} s): "
                           "the smoother does not reach across",
                           format_double(s.t_s - prev, 4), format_double(median, 3)));
        }
        prev = s.t_s;
      }
    }
    struct Rule {
      Flag flag;
      const char* rule;
      std::string what;
    };
    const std::vector<Rule> rules = {
        {kNoFix, "no_fix", "gpsFix < 3 (no 3-D fix)"},
        {kFewSatellites, "few_satellites",
         fmt::format("numSV < {} satellites", options_.min_satellites)},
        {kPoorPosition, "poor_position_accuracy",
         fmt::format("hAcc > {} m", format_double(options_.max_hacc_m))},
        {kPoorSpeed, "poor_speed_accuracy",
         fmt::format("sAcc > {} m/s", format_double(options_.max_sacc_mps))},
        {kDuplicateTime, "duplicate_time", "the same time as the row before"},
        {kTimeBackwards, "time_backwards", "earlier than a row before"},
    };
    for (const Rule& rule : rules) {
      std::size_t i = 0;
      while (i < out.size()) {
        if ((out[i].flags & rule.flag) == 0) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j + 1 < out.size() && (out[j + 1].flags & rule.flag) != 0) {
          ++j;
        }
        const std::size_t n = j - i + 1;
        diag(out[i].line, rule.rule,
             n == 1 ? fmt::format("{}: row flagged, left out of events and fits", rule.what)
                    : fmt::format("lines {}-{}, {} rows: {}: flagged, left out of events and fits",
                                  out[i].line, out[j].line, n, rule.what));
        i = j + 1;
      }
    }
  }

  long long first_utc_us() const { return rows_.front().utc_us; }
  const std::string& first_time_text() const { return first_time_; }

 private:
  const std::string& source_;
  const ReadOptions& options_;
  Track& track_;
  std::vector<RawRow> rows_;
  std::string first_time_;
};

/// One $TIME row of SENSOR.CSV: the unit's uptime and the GPS time (week * 604800 + tow).
struct TimeSync {
  double uptime_s, gps_s;
};

/// gps = mean_gps + slope (uptime - mean_uptime), the least-squares line over the $TIME rows.
struct TimeLine {
  double mean_uptime_s, mean_gps_s, slope;
};

/// The line above; nullopt when the rows share one uptime.
std::optional<TimeLine> fit_time_line(const std::vector<TimeSync>& sync) {
  double mu = 0, mg = 0;
  for (const auto& s : sync) {
    mu += s.uptime_s;
    mg += s.gps_s;
  }
  mu /= static_cast<double>(sync.size());
  mg /= static_cast<double>(sync.size());
  double suu = 0, sug = 0;
  for (const auto& s : sync) {
    suu += (s.uptime_s - mu) * (s.uptime_s - mu);
    sug += (s.uptime_s - mu) * (s.gps_s - mg);
  }
  if (!(suu > 0)) {
    return std::nullopt;
  }
  return TimeLine{mu, mg, sug / suu};
}

/// $BARO, $IMU and $MAG rows of SENSOR.CSV on the track's time axis, through its $TIME
/// rows.
void read_sensor(std::string_view text, const std::string& source, long long track_utc0_us,
                 const ReadOptions& options, Track& track) {
  std::map<std::string, std::vector<std::string>, std::less<>> columns;
  std::vector<TimeSync> sync;
  /// One row of a record: its line, uptime and the named fields' values.
  struct Raw {
    long line;
    double uptime_s;
    std::array<double, 6> x;
  };
  // The fields read of each record (after `time`); BARO's temperature may be absent.
  struct Record {
    std::string_view name;
    std::vector<std::string_view> fields;
    std::size_t required;
    std::vector<Raw> rows;
  };
  std::array<Record, 3> records = {{{"BARO", {"pressure", "temperature"}, 1, {}},
                                    {"IMU", {"wx", "wy", "wz", "ax", "ay", "az"}, 6, {}},
                                    {"MAG", {"x", "y", "z"}, 3, {}}}};
  long bad = 0;
  long first_bad = 0;
  const auto col = [&](std::string_view rec, std::string_view name) -> int {
    const auto it = columns.find(rec);
    if (it == columns.end()) {
      return -1;
    }
    for (std::size_t i = 0; i < it->second.size(); ++i) {
      if (it->second[i] == name) {
        return static_cast<int>(i);
      }
    }
    return -1;
  };
  int tt = -1, ttow = -1, tweek = -1;
  for (const Line& line : split_lines(text)) {
    auto f = split_fields(line.text);
    if (f.empty()) {
      continue;
    }
    const std::string_view rec = record_name(f[0]);
    f.erase(f.begin());
    if (rec == "COL" && !f.empty()) {
      columns[std::string(f[0])] = std::vector<std::string>(f.begin() + 1, f.end());
      tt = col("TIME", "time"), ttow = col("TIME", "tow"), tweek = col("TIME", "week");
      continue;
    }
    const auto get = [&](int i, double& v) {
      return i >= 0 && static_cast<std::size_t>(i) < f.size() &&
             number(f[static_cast<std::size_t>(i)], v);
    };
    if (rec == "TIME" && tt >= 0 && ttow >= 0 && tweek >= 0) {
      double up = 0, tow = 0, week = 0;
      if (!get(tt, up) || !get(ttow, tow) || !get(tweek, week)) {
        first_bad = bad++ == 0 ? line.number : first_bad;
        continue;
      }
      sync.push_back({up, week * 604800.0 + tow});
      continue;
    }
    for (Record& r : records) {
      if (rec != r.name || col(r.name, "time") < 0) {
        continue;
      }
      Raw raw{line.number, 0, {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN}};
      bool ok = get(col(r.name, "time"), raw.uptime_s);
      for (std::size_t k = 0; k < r.fields.size(); ++k) {
        const int c = col(r.name, r.fields[k]);
        if (c < 0) {
          ok = ok && k >= r.required;
        } else {
          ok = ok && get(c, raw.x[k]);
        }
      }
      if (!ok) {
        first_bad = bad++ == 0 ? line.number : first_bad;
        continue;
      }
      r.rows.push_back(raw);
    }
  }
  if (bad > 0) {
    track.diagnostics.push_back(
        {source, first_bad, "", "bad_sensor_row",
         fmt::format("{} $BARO/$IMU/$MAG/$TIME row(s) with a field that is not a number or a "
                     "column missing (first here, or cut mid-write): left out",
                     bad)});
  }
  if (std::all_of(records.begin(), records.end(), [](const Record& r) { return r.rows.empty(); })) {
    return;
  }
  if (sync.size() < 2) {
    track.diagnostics.push_back(
        {source, 0, "", "no_time_sync",
         "fewer than two $TIME rows: the barometer, IMU and magnetometer cannot be put on the "
         "GNSS time axis; density from US 1976, no attitude"});
    return;
  }
  const std::optional<TimeLine> time_line = fit_time_line(sync);
  if (!time_line) {
    track.diagnostics.push_back({source, 0, "", "no_time_sync",
                                 "the $TIME rows share one uptime: density from US 1976, no "
                                 "attitude"});
    return;
  }
  const double mu = time_line->mean_uptime_s, mg = time_line->mean_gps_s, b = time_line->slope;
  // GPS epoch 1980-01-06T00:00:00 = 315964800 s Unix; UTC = GPS - leap seconds.
  constexpr double kGpsEpochUnix_s = 315964800.0;
  const double utc0_s = static_cast<double>(track_utc0_us) * 1e-6;
  const auto track_time = [&](double uptime_s) {
    const double gps_s = mg + b * (uptime_s - mu);
    return kGpsEpochUnix_s + gps_s - options.gps_minus_utc_s - utc0_s;
  };
  track.baro.reserve(records[0].rows.size());
  for (const Raw& r : records[0].rows) {
    track.baro.push_back({r.line, track_time(r.uptime_s), r.x[0], r.x[1] + 273.15});
  }
  // FlySight 2 units: deg/s and g (standard gravity) for $IMU, gauss for $MAG.
  constexpr double kDeg_rad = kPi / 180.0;
  for (const Raw& r : records[1].rows) {
    track.imu.push_back({r.line, track_time(r.uptime_s),
                         Eigen::Vector3d(r.x[0], r.x[1], r.x[2]) * kDeg_rad,
                         Eigen::Vector3d(r.x[3], r.x[4], r.x[5]) * kStandardGravity_mps2});
  }
  for (const Raw& r : records[2].rows) {
    track.mag.push_back({r.line, track_time(r.uptime_s), Eigen::Vector3d(r.x[0], r.x[1], r.x[2])});
  }
}

}  // namespace

std::string_view name(Format format) {
  return format == Format::kFlySight1 ? "flysight1" : "flysight2";
}

std::string flag_names(std::uint32_t flags) {
  static constexpr std::array<std::pair<Flag, std::string_view>, 7> kNames = {{
      {kNoFix, "no_fix"},
      {kFewSatellites, "few_satellites"},
      {kPoorPosition, "poor_position_accuracy"},
      {kPoorSpeed, "poor_speed_accuracy"},
      {kDuplicateTime, "duplicate_time"},
      {kTimeBackwards, "time_backwards"},
      {kAfterGap, "after_gap"},
  }};
  std::string out;
  for (const auto& [flag, text] : kNames) {
    if ((flags & flag) != 0) {
      if (!out.empty()) {
        out += '|';
      }
      out += text;
    }
  }
  return out;
}

Track parse_track(std::string_view text, const std::string& source, const ReadOptions& options,
                  std::string_view sensor, const std::string& sensor_source) {
  Track track;
  track.source = source;
  const auto lines = split_lines(text);
  std::size_t first = 0;
  while (first < lines.size() && trim_blanks(lines[first].text).empty()) {
    ++first;
  }
  if (first == lines.size()) {
    throw Error(fmt::format("{}: not a FlySight track: the file is empty", source));
  }
  const auto head = split_fields(lines[first].text);
  Reader reader(source, options, track);
  if (!head.empty() && record_name(head[0]) == "FLYS") {
    reader.read_flysight2(lines);
  } else {
    bool any_column = false;
    for (const auto f : head) {
      for (const auto n : kColNames) {
        any_column = any_column || f == n || f.starts_with(n);
      }
    }
    if (!any_column) {
      throw Error(
          fmt::format("{}:{}: not a FlySight track: the first line is neither a FlySight 1 header "
                      "(time,lat,lon,hMSL,velN,velE,velD,...) nor FlySight 2's $FLYS line",
                      source, lines[first].number));
    }
    reader.read_flysight1(lines);
  }
  reader.finish();
  track.start_time_utc = reader.first_time_text();
  if (!sensor.empty() && track.format == Format::kFlySight2) {
    read_sensor(sensor, sensor_source, reader.first_utc_us(), options, track);
  }
  return track;
}

Track read_track(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string text = read_text_file(path);
  std::string sensor;
  std::string sensor_source;
  std::vector<InputFile> inputs{{path.string(), sha256_hex(text)}};
  const auto sensor_path = path.parent_path() / "SENSOR.CSV";
  if (options.read_sensor && path.filename() != "SENSOR.CSV" &&
      std::filesystem::is_regular_file(sensor_path)) {
    sensor = read_text_file(sensor_path);
    sensor_source = sensor_path.string();
  }
  Track track = parse_track(text, path.string(), options, sensor, sensor_source);
  if (!sensor_source.empty() && track.format == Format::kFlySight2) {
    inputs.push_back({sensor_source, sha256_hex(sensor)});
  }
  track.inputs = std::move(inputs);
  return track;
}

}  // namespace sitfly::jumplog
