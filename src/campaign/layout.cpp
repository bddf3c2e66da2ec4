// The unit table and names of the layout types: layout.hpp.
#include "campaign/layout.hpp"

#include <fmt/format.h>

#include "common/units.hpp"

namespace sitfly::campaign {
namespace {

// layout.hpp gives the sources of the factors.
constexpr double kPsi_Pa = 6894.757293168;
constexpr double kMmHg_Pa = 133.322387415;

const std::array<UnitDef, 18> kUnits = {{
    {"deg", UnitKind::kAngle, 1.0, 0.0, true, 0, 0},
    {"rad", UnitKind::kAngle, 180.0 / kPi, 0.0, false, 0, 0},
    {"Pa", UnitKind::kPressure, 1.0, 0.0, true, 0, 0},
    {"hPa", UnitKind::kPressure, 100.0, 0.0, true, 2, 0},
    {"kPa", UnitKind::kPressure, 1000.0, 0.0, true, 3, 0},
    {"mbar", UnitKind::kPressure, 100.0, 0.0, true, 2, 0},
    {"psi", UnitKind::kPressure, kPsi_Pa, 0.0, false, 0, 0},
    {"psf", UnitKind::kPressure, kPsi_Pa / 144.0, 0.0, false, 0, 0},
    {"inHg", UnitKind::kPressure, 25.4 * kMmHg_Pa, 0.0, false, 0, 0},
    {"mmHg", UnitKind::kPressure, kMmHg_Pa, 0.0, false, 0, 0},
    {"inH2O", UnitKind::kPressure, 249.08891, 0.0, false, 0, 0},
    {"K", UnitKind::kTemperature, 1.0, 0.0, true, 0, 0},
    {"degC", UnitKind::kTemperature, 1.0, 273.15, true, 0, 27315},
    {"degF", UnitKind::kTemperature, 5.0 / 9.0, 459.67 * 5.0 / 9.0, false, 0, 0},
    {"degR", UnitKind::kTemperature, 5.0 / 9.0, 0.0, false, 0, 0},
    {"s", UnitKind::kTime, 1.0, 0.0, true, 0, 0},
    {"ms", UnitKind::kTime, 1e-3, 0.0, true, -3, 0},
    {"clock", UnitKind::kTime, 1.0, 0.0, false, 0, 0},
}};

}  // namespace

const UnitDef* find_unit(std::string_view name) {
  for (const UnitDef& u : kUnits) {
    if (u.name == name) {
      return &u;
    }
  }
  return nullptr;
}

std::string unit_names(UnitKind kind) {
  std::string out;
  for (const UnitDef& u : kUnits) {
    if (u.kind == kind) {
      out += (out.empty() ? "" : ", ") + std::string(u.name);
    }
  }
  return out;
}

std::string_view to_string(UnitKind kind) {
  switch (kind) {
    case UnitKind::kAngle:
      return "an angle";
    case UnitKind::kPressure:
      return "a pressure";
    case UnitKind::kTemperature:
      return "a temperature";
    case UnitKind::kTime:
      return "a time";
    case UnitKind::kNone:
      break;
  }
  return "none";
}

std::string_view to_string(LayoutFormat f) {
  return f == LayoutFormat::kDelimited ? "delimited" : "labview-lvm";
}

std::string ColumnMap::describe() const {
  return index > 0 ? fmt::format("#{}", index) : fmt::format("'{}'", name);
}

}  // namespace sitfly::campaign
