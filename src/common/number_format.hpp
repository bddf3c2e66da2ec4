// Number text in and out, the same on every machine (byte-identical outputs).
//
// format_double() gives the shortest text that reads back to the same double (fmt's
// Dragonbox), so outputs are exact and deterministic. parse_double() is strict: the
// whole field must be a finite decimal number.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sitfly {

/// Shortest round-trip decimal text of x; "nan", "inf", "-inf" for non-finite values.
std::string format_double(double x);
/// Fixed number of significant digits (for human-facing tables), e.g. 6 -> "%.6g".
std::string format_double(double x, int significant_digits);

/// x rounded to `significant_digits` decimal digits and read back: the double nearest
/// that decimal. For values computed from decimal inputs whose resolution is far coarser,
/// e.g. a grid a + i step: 1.1 + 6 x 0.1 = 1.7000000000000002 -> 1.7 (12 digits).
double round_significant(double x, int significant_digits);

/// Strict parse: the whole (trimmed) field must be a number; NaN and inf are refused.
std::optional<double> parse_double(std::string_view text);
/// Strict parse of a whole integer field.
std::optional<long long> parse_integer(std::string_view text);

}  // namespace sitfly
