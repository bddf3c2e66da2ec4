// Streaming reader of tunnel run files (spec "Run files").
//
// A run file is comma-separated text: `# key: value` metadata lines, one header line,
// then one line per sample:
//
//     time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,<six balance channels>[,extra]
//
// Run files can hold millions of samples, so they are never loaded whole: the reader
// holds one buffer (1 MiB, grown only for a longer line) and yields one sample at a
// time with its 1-based line number. Numbers are parsed with std::from_chars. A line
// that cannot be read (wrong number of fields, a non-numeric field, NaN or infinity,
// an unknown phase) is yielded as a Diagnostic naming the file, the line, the column and
// the rule, never silently dropped. Blank lines are skipped; extra columns are ignored.
// A final line without a line end is a write that was cut (see cut()).
//
// Speed: a well-formed line is parsed in one left-to-right walk (column roles, Clinger's
// fast path, no copies, no allocation); any unusual line is parsed again by the general
// path, which gives the same values and the diagnostics.
//
// With `hash_content`, the reader also takes the SHA-256 of every byte it reads, so a caller
// that reads the file to its end gets the provenance digest of exactly what it parsed,
// without reading the file once more (content_sha256()).
//
// A phase filter lets a caller make two passes cheaply (the reduction reads the zero
// points first, then the data): lines of the other phase are skipped after splitting,
// without parsing their numbers, and structural problems (field count, phase text) are
// reported only by passes that include data lines, so every problem is reported once.
//
// Usage:
//   RunFileReader reader(path, "runs/A_1.csv", calibration.channels);
//   RunSample s; Diagnostic d;
//   while (auto st = reader.next(s, d)) { if (st == RunFileReader::kSample) ...; else ... }
//
// parse_run_line() is the pure per-line parser (the fuzzing entry point).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "campaign/line_reader.hpp"
#include "common/error.hpp"

namespace sitfly::campaign {

enum class Phase { kZero, kData };
enum class PhaseFilter { kAll, kZeroOnly, kDataOnly };

/// One sample of a run file, values as written (degrees, Pa, K, mV/V).
struct RunSample {
  long line = 0;  ///< 1-based line number in the file
  double time_s = 0.0;
  long long point = 0;
  Phase phase = Phase::kData;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double q_Pa = 0.0;
  double p_Pa = 0.0;
  double T_K = 0.0;
  std::array<double, 6> raw{};  ///< balance readings in calibration channel order
};

/// Where the needed columns are in a run file's header.
struct RunColumns {
  std::size_t field_count = 0;
  std::size_t time = 0, point = 0, phase = 0, alpha = 0, beta = 0, q = 0, p = 0, T = 0;
  std::array<std::size_t, 6> channel{};
  std::array<std::string, 6> channel_name;  ///< for messages
  /// What each header field is, for the one-pass parser (filled by locate_columns();
  /// empty, e.g. when two roles share a column: every line takes the general path).
  std::vector<std::uint8_t> role;
};

/// Locate the standard columns and the channels in a header. Returns the names that are
/// missing (empty when all are present); `columns` is valid only then.
std::vector<std::string> locate_columns(const std::vector<std::string>& header,
                                        const std::array<std::string, 6>& channels,
                                        RunColumns& columns);

/// Parse one numeric field as the reader does (blanks trimmed, optional '+'): false for
/// text that is not a finite number. Simple decimals take Clinger's exact fast path, the
/// rest std::from_chars; both give the correctly rounded double.
bool parse_run_number(std::string_view text, double& value);

/// Outcome of parsing one line.
enum class LineStatus { kSample, kRejected, kSkipped, kOtherPhase };

/// Parse one sample line (without the newline). On kRejected, `rule` and `message` say
/// why (rules: field_count, non_numeric, not_finite, bad_phase). kOtherPhase: the line
/// belongs to a phase the filter excludes; kSkipped: it is structurally bad and the
/// filter is kZeroOnly (the data pass reports it).
LineStatus parse_run_line(std::string_view line, const RunColumns& columns, PhaseFilter filter,
                          RunSample& sample, std::string& rule, std::string& message);

/// Streams one run file.
class RunFileReader {
 public:
  enum Status { kEnd = 0, kSample, kRejected };

  /// Opens `path` and reads the metadata and header lines. `display_name` is the name
  /// used in diagnostics (the path relative to the campaign). Throws sitfly::Error when
  /// the file cannot be opened or a header lacks a column (naming the columns).
  RunFileReader(const std::filesystem::path& path, std::string display_name,
                const std::array<std::string, 6>& channels, bool hash_content = false);

  /// False when the file ends before a header line (an empty run).
  bool has_header() const { return has_header_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::pair<std::string, std::string>>& metadata() const { return metadata_; }

  /// Next sample (kSample, `sample` filled), rejected line (kRejected, `diagnostic`
  /// filled) or end of file (kEnd). Lines the filter excludes are skipped.
  Status next(RunSample& sample, Diagnostic& diagnostic, PhaseFilter filter = PhaseFilter::kAll);

  /// The final line of a file that does not end with a line end: the acquisition was cut
  /// mid-write. That line is never used as a sample (its last field may have lost
  /// digits): passes that include data lines yield it as kRejected with the rule
  /// `truncated_line`; the zero pass skips it (so it is reported once).
  struct Cut {
    long line = 0;                   ///< its line number; 0: no cut (seen so far)
    std::optional<long long> point;  ///< the point written on it, when that field is whole
    std::optional<Phase> phase;      ///< its phase, when that field is whole
  };
  const Cut& cut() const { return cut_; }

  /// SHA-256 (lower-case hex) of the whole file, once next() has returned kEnd on a reader
  /// made with `hash_content`; nullopt before that or without hashing.
  const std::optional<std::string>& content_sha256() { return lines_.content_sha256(); }

  /// Number of lines read so far.
  long lines_read() const { return lines_.number(); }
  /// Number of well-formed lines skipped so far because the filter excluded their phase.
  long other_phase_lines() const { return other_phase_; }

 private:
  Status cut_line(std::string_view line, RunSample& sample, Diagnostic& diagnostic);

  LineReader lines_;
  std::string name_;
  Cut cut_;
  long other_phase_ = 0;
  bool has_header_ = false;
  std::vector<std::string> header_;
  std::vector<std::pair<std::string, std::string>> metadata_;
  RunColumns columns_;
  std::string rule_;
  std::string message_;
};

}  // namespace sitfly::campaign
