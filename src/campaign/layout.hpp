// A facility's own files: how a campaign describes the layout of the files its
// acquisition system wrote, so that they are read as they came off the system (spec
// ../shared/spec/tunnel-campaign-format.md, "A facility's own files: layouts").
//
// A [[layout]] maps each campaign quantity (time_s, point, phase, the set conditions and
// the balance channels) to a column of the file, by name or by 1-based position, with a
// unit converted to the quantity's campaign unit (SI, degrees for angles), or a scale
// and offset. Two file forms: "delimited" text tables (comma, semicolon, tab or runs of
// blanks; decimal point or comma; a names line, an optional units line checked against
// `file_unit`, comment lines) and "labview-lvm" measurement files (header blocks closed
// by ***End_of_Header***, several segments). Rows are samples or pre-averaged points.
//
// This header holds the value types and the unit table; the manifest reader fills them
// (campaign.cpp, every rule checked there) and the streaming reader applies them
// (layout_reader.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sitfly::campaign {

enum class LayoutFormat { kDelimited, kLabviewLvm };
enum class Delimiter { kComma, kSemicolon, kTab, kWhitespace };
enum class RowForm { kSample, kPoint };

/// The quantities a layout maps, in this order: the eight standard ones, then the six
/// balance channels (kChannel0 + c, in the calibration's channel order).
enum Quantity : std::size_t {
  kTimeQ = 0,
  kPointQ,
  kPhaseQ,
  kAlphaQ,
  kBetaQ,
  kQQ,
  kPQ,
  kTQ,
  kChannel0Q,
  kQuantityCount = kChannel0Q + 6
};

/// The set conditions a run may give as constants (`set`), in Quantity order from kAlphaQ.
inline constexpr std::array<std::string_view, 5> kSetQuantities = {"alpha_deg", "beta_deg", "q_Pa",
                                                                   "p_Pa", "T_K"};

/// What physical kind a unit measures; a quantity accepts units of its kind only.
enum class UnitKind { kNone, kAngle, kPressure, kTemperature, kTime };

/// A known unit: campaign value = scale * x + offset. `pow10` and `offset_hundredths`,
/// when `decimal_exact`, say the same exactly in decimal (scale = 10^pow10, offset =
/// offset_hundredths / 100), so that a decimal in the file converts to the one double
/// nearest the converted decimal (the value a file written in the campaign unit gives).
struct UnitDef {
  std::string_view name;
  UnitKind kind = UnitKind::kNone;
  double scale = 1.0;
  double offset = 0.0;
  bool decimal_exact = false;
  int pow10 = 0;
  long long offset_hundredths = 0;
};

/// The units the spec lists. Pressures: NIST SP 811 (2008), Appendix B.8, conventional
/// values (mmHg = 13.5951 g/cm^3 * g_n * 1 mm = 133.322387415 Pa, inHg = 25.4 mmHg,
/// inH2O = 1000 kg/m^3 * g_n * 25.4 mm = 249.08891 Pa, psi = 6894.757293168 Pa exactly,
/// psf = psi / 144); temperatures: ITS-90 offsets (degC + 273.15, degF (x + 459.67) 5/9,
/// degR x 5/9). `clock` (time of day) is read by the layout reader, not by scale.
const UnitDef* find_unit(std::string_view name);
/// The unit names of a kind, for messages ("deg, rad").
std::string unit_names(UnitKind kind);
std::string_view to_string(UnitKind kind);

/// Where one quantity is in the file and how its text becomes the campaign value.
struct ColumnMap {
  std::string name;                      ///< the column's name in the names line, or ...
  std::size_t index = 0;                 ///< ... its 1-based position (0: by name)
  std::string unit;                      ///< as written in the manifest; empty: the campaign unit
  std::optional<std::string> file_unit;  ///< the text the units line must hold
  double scale = 1.0;                    ///< campaign value = scale * x + offset
  double offset = 0.0;
  const UnitDef* unit_def = nullptr;  ///< the unit, when `unit` is given
  bool clock = false;                 ///< time of day H:M:S[.f] (unit "clock")

  /// The column as the manifest names it, for messages: "'Q'" or "#3".
  std::string describe() const;
};

/// One [[layout]] table.
struct Layout {
  std::string id;
  std::string key;  ///< its manifest key, "layout[0]", for messages
  LayoutFormat format = LayoutFormat::kDelimited;
  Delimiter delimiter = Delimiter::kComma;
  char decimal = '.';
  long header_line = 1;  ///< 1-based line of the column names (delimited)
  long units_line = 0;   ///< 1-based line of the units, 0: none
  std::string comment_prefix;
  RowForm rows = RowForm::kSample;
  std::array<std::optional<ColumnMap>, kQuantityCount> columns;  ///< by Quantity
  std::vector<std::string> zero_values = {"zero"};               ///< phase texts of zero lines
  std::vector<std::string> data_values = {"data"};               ///< phase texts of data lines

  bool maps(std::size_t quantity) const { return columns[quantity].has_value(); }
};

std::string_view to_string(LayoutFormat f);

}  // namespace sitfly::campaign
