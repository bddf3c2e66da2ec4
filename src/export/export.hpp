// Coefficient tables of an identified model for other tools (`sitfly export`).
//
// Every format tabulates the model (aero/table.hpp) every `step_deg` over its
// identified range; outside that range the model holds its end values (Model::value
// clamps), and so do the tables' readers (JSBSim clamps table lookups to the ends).
//
//   csv     alpha_deg, C..., u_C... (1-sigma band of the fitted mean); the same table
//           as `sitfly identify`'s <configuration>.csv
//   json    {"format": "sitfly-aero-table/1", campaign, configuration, pose,
//            reference {...}, alpha_deg [...], coefficients {C: [...]}, u {C: [...]},
//            note} (docs/formats.md)
//   jsbsim  an <aerodynamics> element JSBSim reads (include it from an aircraft file
//           with <aerodynamics file="...">). Axis mapping, sitfly -> JSBSim:
//             Cx (drag, + against the motion)  -> axis DRAG   (JSBSim negates DRAG into
//             Cy (side, + along wind y)        -> axis SIDE    wind -x and LIFT into
//             Cz (lift)                        -> axis LIFT    wind -z, as the spec's
//             Cl, Cm, Cn (body axes, about MRC)-> ROLL, PITCH, YAW     D and Lift do)
//           JSBSim body axes = sitfly body axes B (x head -> hips, y right, z out of
//           the back: docs/NOTATION.md), so aero/alpha-rad = atan2(w, u) is the
//           tunnel's alpha. Forces = aero/qbar-psf * metrics/Sw-sqft * C; moments
//           = aero/qbar-psf * metrics/Sw-sqft * metrics/cbarw-ft * C (the model's one
//           reference length h is used for all three moments, so set the aircraft's
//           <chord> to the full-scale reference length). The file's comment gives the
//           <metrics> values at full scale: S_full = S (L/h)^2, chord = L, and the
//           AERORP = MRC (mrc_in_body_m scaled by L/h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "aero/model.hpp"

namespace sitfly::exporting {

enum class Format { kCsv, kJson, kJsbsim };
std::optional<Format> format_from_name(std::string_view name);  ///< "csv", "json", "jsbsim"

struct ExportOptions {
  double step_deg = 1.0;  ///< table step, degrees (> 0)
};

std::string export_csv(const aero::Model& model, const ExportOptions& options);
std::string export_json(const aero::Model& model, const ExportOptions& options);
std::string export_jsbsim(const aero::Model& model, const ExportOptions& options);

/// Read `model_json`, write `out` atomically in `format`. Throws sitfly::Error.
void export_file(const std::filesystem::path& model_json, Format format,
                 const std::filesystem::path& out, const ExportOptions& options);

}  // namespace sitfly::exporting
