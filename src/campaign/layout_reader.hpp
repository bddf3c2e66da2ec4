// Streaming reader of a facility's own files, as a [[layout]] describes them (spec
// ../shared/spec/tunnel-campaign-format.md, "A facility's own files: layouts";
// the types: campaign/layout.hpp). It yields the same RunSample, with the same rules
// and interface, as the run-file reader (run_reader.hpp), so the reduction streams both
// alike (run_source.hpp).
//
//   - delimited text: lines before `header_line` are a preamble; the names line gives
//     the columns (by name, or a column by its 1-based position); the units line, when
//     the layout has one, must hold each column's `file_unit` or the file is refused;
//     comment lines and blank lines are skipped anywhere; fields split at the delimiter
//     (or at runs of blanks); a decimal comma is read as a decimal point.
//   - labview-lvm: `LabVIEW Measurement` first; the file header (closed by
//     ***End_of_Header***) gives Separator (Tab, Comma) and Decimal_Separator; each
//     segment opens with a header block (its `Time`, the segment's start as a time of
//     day) and a names line; data lines follow until the next segment. The `X_Value`
//     column is the time in s, counted from the first segment's start (the segment's
//     Time minus the first's, plus X_Value), unless the layout maps time_s itself.
//     Missing trailing fields (an empty Comment column) are allowed.
//
// Values: a unit's factor and offset turn the text into the campaign value; for
// decimal-exact units (deg, Pa, hPa, kPa, mbar, K, degC, s, ms) and for clock times the
// conversion is done on the decimal digits, so the value is the double nearest the
// converted decimal, the one a file written in the campaign unit gives (a run file and
// its facility export reduce to identical bits). Clock times H:M:S[.f] are resolved to
// 1 ns; the run's time counts from its first line and may cross midnight once.
//
// Without a point column, a `rows = "point"` line is a point of its own (numbered from 0
// in file order) and a `rows = "sample"` file is one point (an LVM file one point per
// segment, numbered from 0). Without a phase column every line is a data line. Without a
// time column the line's ordinal (0, 1, ... in s) stands for time (acquisition order).
// Quantities the run sets (`set`) are those constants on every sample.
//
// Fatal problems (a mapped column missing from the names line, a units line that
// disagrees, a file that is not what its layout says) throw sitfly::Error
// "<file>: layout '<id>': <rule>"; a line that cannot be read is a rejected sample as
// in the run-file reader (rules field_count, non_numeric, not_finite, bad_phase,
// truncated_line).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/layout.hpp"
#include "campaign/line_reader.hpp"
#include "campaign/run_reader.hpp"
#include "common/error.hpp"

namespace sitfly::campaign {

/// A clock text H:M:S[.f] (hours 0-23, minutes and seconds 0-59, fraction '.' or
/// `decimal`) as nanoseconds since midnight; nullopt when it is not of that form.
/// Fraction digits past the ninth are dropped (1 ns resolution).
std::optional<long long> parse_clock_ns(std::string_view text, char decimal = '.');

class LayoutReader {
 public:
  /// Opens `path` and reads it up to its first data line (names, units, LVM headers).
  /// `set`: the run's constants (kSetQuantities order). Throws sitfly::Error.
  LayoutReader(const std::filesystem::path& path, std::string display_name, const Layout& layout,
               const std::array<std::optional<double>, 5>& set,
               const std::array<std::string, 6>& channels, bool hash_content = false);

  /// False when the file ends before its names line (an empty run).
  bool has_header() const { return has_header_; }
  /// As RunFileReader::next.
  RunFileReader::Status next(RunSample& sample, Diagnostic& diagnostic,
                             PhaseFilter filter = PhaseFilter::kAll);
  const RunFileReader::Cut& cut() const { return cut_; }
  const std::optional<std::string>& content_sha256() { return lines_.content_sha256(); }
  long other_phase_lines() const { return other_phase_; }

 private:
  enum class LineKind { kSample, kRejected, kSkipped, kOtherPhase };
  [[noreturn]] void fail(const std::string& rule) const;
  std::string quantity_name(std::size_t quantity) const;
  void read_delimited_header();
  /// The entries (key, first value) of an LVM header block, up to ***End_of_Header***;
  /// false when the file ends first.
  bool read_header_block(const std::function<void(std::string_view, std::string_view)>& entry);
  void read_lvm_file_header();
  void read_lvm_segment_header(std::string_view first_line);
  void resolve_columns(std::string_view names_line, long line);
  std::size_t split(std::string_view line, std::size_t max_fields);
  /// The general path (after the one-pass parser gave up): split, then every rule in turn.
  LineKind parse(std::string_view line, PhaseFilter filter, RunSample& s);
  bool number(std::size_t quantity, double& value);
  bool short_value(std::size_t quantity, std::int64_t mantissa, int fraction, double& value) const;
  double clock_seconds(long long clock_ns);
  bool x_value_seconds(std::int64_t mantissa, int fraction, double& time_s) const;
  /// The one-pass parser: true when it read the line (its kind set), false when the
  /// general path must parse it.
  bool parse_fast(std::string_view line, PhaseFilter filter, RunSample& s, LineKind& kind);
  /// A phase field's text: false when it is neither a zero nor a data value; a zero
  /// value sets `phase` to kZero (else it is left as it is).
  bool phase_of(std::string_view text, Phase& phase) const;
  /// Zero pass: true (kind set) when the line is a data line, read up to its phase and clock.
  bool skip_data_line(std::string_view line, LineKind& kind);
  template <bool kWhitespace>
  bool parse_fields(std::string_view line, PhaseFilter filter, RunSample& s, LineKind& kind);
  bool time_of(RunSample& s);
  RunFileReader::Status cut_line(std::string_view line, RunSample& sample, Diagnostic& d);

  LineReader lines_;
  std::string name_;
  const Layout& layout_;
  std::array<std::optional<double>, 5> set_;
  std::array<std::string, 6> channels_;
  bool has_header_ = false;
  char separator_ = ',';
  bool whitespace_ = false;
  char decimal_ = '.';
  std::array<std::size_t, kQuantityCount> position_{};  ///< 0-based field; npos: none
  std::size_t needed_fields_ = 0;                       ///< fields a data line must have
  std::size_t x_value_ = static_cast<std::size_t>(-1);  ///< LVM X_Value column
  static constexpr std::uint8_t kIgnoreRole = 255;
  static constexpr std::uint8_t kXValueRole = 254;
  std::vector<std::uint8_t> plain_;   ///< per field: a decimal taken as it is (no conversion)
  std::vector<std::uint8_t> role_;    ///< per field up to the needed: its Quantity or a role
  bool fast_ = false;                 ///< the one-pass parser may be tried
  bool clock_ = false;                ///< time_s is a clock column
  bool single_phase_values_ = false;  ///< one zero and one data value
  bool uses_ordinal_ = false;         ///< the line's ordinal stands for time or point
  /// Each quantity's unit conversion, as short_value() applies it.
  struct Conversion {
    bool exact = false;  ///< decimal-exact with a power of ten or an offset
    int pow10 = 0;
    long long offset_hundredths = 0;
    bool linear = false;  ///< scale or offset other than 1, 0
    double scale = 1.0;
    double offset = 0.0;
  };
  std::array<Conversion, kQuantityCount> conversion_{};
  std::vector<std::string_view> fields_;
  std::size_t field_count_ = 0;  ///< fields of the line split last (up to the needed)
  // Time state.
  std::optional<long long> first_clock_ns_;
  long long previous_clock_ns_ = 0;
  bool crossed_midnight_ = false;
  std::optional<long long> first_segment_ns_;
  long long segment_offset_ns_ = 0;
  long long segment_ = -1;  ///< LVM segment index (0-based)
  long long ordinal_ = 0;   ///< sample lines seen (zero and data)
  Phase phase_ = Phase::kData;
  RunFileReader::Cut cut_;
  long other_phase_ = 0;
  std::string rule_;
  std::string message_;
};

}  // namespace sitfly::campaign
