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
//   jsbsim-aircraft  a whole JSBSim aircraft directory (export/jsbsim_aircraft.hpp); its
//           <aerodynamics> is jsbsim_aerodynamics_element() below, the same code.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "aero/lateral.hpp"
#include "aero/model.hpp"

namespace sitfly::exporting {

enum class Format { kCsv, kJson, kJsbsim, kJsbsimAircraft };
/// "csv", "json", "jsbsim", "jsbsim-aircraft"; nullopt otherwise.
std::optional<Format> format_from_name(std::string_view name);

struct ExportOptions {
  double step_deg = 1.0;  ///< table step, degrees (> 0)
};

/// Sideslip and rate derivatives written beside the identified tables, per radian, rates
/// made dimensionless by L/(2V) (JSBSim's aero/ci2vel with chord = L), as the simulator
/// flies them (aero/lateral.hpp). A zero derivative is not written.
using JsbsimDerivatives = aero::Derivatives;

/// What the JSBSim <aerodynamics> element flies besides the identified tables.
struct JsbsimAeroOptions {
  JsbsimDerivatives derivatives;  ///< default: none (the tables alone, beta = 0 model)
  /// Write the identified Cy, Cl, Cn(alpha) tables (false: that coefficient is flown as 0,
  /// the simulator's --lateral-zero-beta decision for a symmetric jumper).
  bool table_Cy = true, table_Cl = true, table_Cn = true;
};

/// What the simulator flies without a body model (simulation/identified_aero.hpp), from
/// aero/lateral.hpp: the default derivatives at aero::default_derivative_alpha_rad and
/// the lateral tables that `rule` keeps there (kAuto: where |C| > 3 u).
JsbsimAeroOptions simulator_aero_options(const aero::Model& model, aero::LateralAtZeroBeta rule);

/// The <aerodynamics> element, every line prefixed by `indent`: one <axis> per
/// coefficient (DRAG, SIDE, LIFT, ROLL, PITCH, YAW, in that order) holding the
/// function aero/coefficient/<C> = qbar S [L] table(alpha) and the derivative functions
/// aero/coefficient/<name> = qbar S [L] beta | (ci2vel rate) value.
std::string jsbsim_aerodynamics_element(const aero::Model& model, const ExportOptions& options,
                                        const JsbsimAeroOptions& extra, const std::string& indent);

std::string export_csv(const aero::Model& model, const ExportOptions& options);
std::string export_json(const aero::Model& model, const ExportOptions& options);
std::string export_jsbsim(const aero::Model& model, const ExportOptions& options);

/// Read `model_json`, write `out` atomically in `format` (csv, json, jsbsim). Throws
/// sitfly::Error (also for kJsbsimAircraft, which writes a directory: see
/// export/jsbsim_aircraft.hpp).
void export_file(const std::filesystem::path& model_json, Format format,
                 const std::filesystem::path& out, const ExportOptions& options);

}  // namespace sitfly::exporting
