// A complete JSBSim aircraft of an identified jumper, and the paper's drop as a JSBSim
// script (`sitfly export MODEL_JSON --format jsbsim-aircraft -o DIR`, docs/jsbsim.md).
//
// Files (relative to DIR, JSBSim's --root):
//   aircraft/<name>/<name>.xml        <fdm_config>: fileheader, metrics, mass_balance,
//                                     ground_reactions, empty propulsion and flight
//                                     control, aerodynamics
//   aircraft/<name>/reset00.xml       <initialize>: the drop (2000 m, at rest, trim pitch)
//   aircraft/<name>/<name>-set.xml    FlightGear's aircraft entry (flight-model jsb)
//   scripts/<name>_drop.xml           <runscript>: use the aircraft and reset00, CSV output
//                                     of altitude, speed and drift, stop at the ground
//
// Frames (JSBSim manual, "Frames of reference"; FGMassBalance::StructuralToBody). JSBSim
// places every point in its structural frame S (x aft, y right, z up) and flies in body
// axes b obtained from S by a 180 deg rotation about y (x forward, y right, z down). The
// exported aircraft takes b = sitfly's body frame B (x from the head toward the hips, y
// to the jumper's right, z out of the back: docs/NOTATION.md), so "forward" is toward the
// feet (the jumper falls feet first into the relative wind) and JSBSim's alpha, beta and
// body rates are sitfly's. With the origin of S at Ro (the mid-hip point):
//
//   p_S = diag(-1, 1, -1) p_B          (x_S toward the head, z_S out of the belly)
//
// Mass balance: JSBSim takes the inertia tensor about the CG in S; with
// negated_crossproduct_inertia="true" (written explicitly; it is also the default of every
// JSBSim version, older ones have no such attribute) ixy = -sum m x_S y_S etc., i.e. the
// off-diagonal ELEMENTS of J_S = R J_B R^T, R = diag(-1, 1, -1). In the paper's positive
// products (J_B(0,1) = -Jxy, J_B(0,2) = -Jxz, J_B(1,2) = -Jyz, mass_properties.hpp):
//
//   ixx = Jx, iyy = Jy, izz = Jz,   ixy = +Jxy,   ixz = -Jxz,   iyz = +Jyz
//
// and JSBSim rebuilds J_b = [[ixx, -ixy, ixz], [-ixy, iyy, -iyz], [ixz, -iyz, izz]]
// (FGMassBalance::Load), which is J_B. Units as written: KG*M2, KG, M, M2, DEG (JSBSim
// converts with its own factors, e.g. 1 slug ft^2 = 1.35594 kg m^2).
//
// Aerodynamics: jsbsim_aerodynamics_element() (export.hpp), the same tables as `sitfly
// export --format jsbsim`, with the sideslip and damping derivatives the simulator flies
// and its lateral-at-zero-beta decisions (both given by the caller in `aero`). Moments
// are about the AERORP = the MRC at full scale (p_RoMrc_B = mrc_in_body_m L/h), which
// JSBSim transfers to the CG itself. Metrics: wingarea = S (L/h)^2, chord = wingspan = L
// (the tunnel's single reference length h for all three moments, scaled).
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"
#include "body/body.hpp"
#include "export/export.hpp"

namespace sitfly::exporting {

struct JsbsimAircraftOptions {
  /// Aircraft name (directory and file names; letters, digits, '-', '_'). Empty:
  /// "<campaign>-<configuration>" with other characters replaced by '_'.
  std::string name;
  ExportOptions tables;     ///< table step, deg
  JsbsimAeroOptions aero;   ///< derivatives and lateral tables (default: tables only)
  std::string pose_source;  ///< what the mass balance was computed for (for the header)
  /// Where the damping and sideslip derivatives of `aero` come from (a <note> in the
  /// fileheader; empty: none written).
  std::string derivatives_source;
  /// The drop (paper's case): altitude above sea level, terrain elevation, at rest.
  double drop_altitude_m = 2000.0;
  double ground_altitude_m = 0.0;
  /// Initial pitch (ZYX theta), rad. NaN: -90 deg (x_B straight down).
  /// jsbsim_aircraft_of_flight gives the simulator's default, alpha_trim - 90 deg
  /// (simulation/simulate.hpp).
  double theta_rad = std::numeric_limits<double>::quiet_NaN();
  double heading_deg = 0.0;
  /// Where WGS-84 normal gravity at sea level is the standard 9.80665 m/s^2 (Somigliana's
  /// formula: 45.4996 deg), so JSBSim's gravity is close to sitfly's standard gravity.
  double latitude_deg = 45.5;
  double longitude_deg = 0.0;
  double dt_s = 0.002;           ///< JSBSim integration step of the script, s
  double end_time_s = 600.0;     ///< longest run (sitfly simulate's --max-time)
  double output_rate_hz = 10.0;  ///< CSV rows per second (sitfly's 0.1 s sampling)
  /// The script stops when the CG is this high above the ground (first contact of a
  /// sitting jumper; 1 m at ~70 m/s is ~0.015 s of fall).
  double stop_height_agl_m = 1.0;
  /// Contact points: static deflection under the whole weight shared by two points, and
  /// the damping ratio of one point carrying half the mass.
  double contact_static_deflection_m = 0.05;
  double contact_damping_ratio = 1.0;
  double static_friction = 0.8;  ///< clothing on grass, an estimate
  double dynamic_friction = 0.5;
};

/// One file of the aircraft, relative to the JSBSim root directory.
struct JsbsimFile {
  std::filesystem::path relative_path;
  std::string text;
};

struct JsbsimAircraft {
  std::string name;
  std::vector<JsbsimFile> files;  ///< aircraft file, reset00, -set file, drop script
  body::MassProperties mass;      ///< what mass_balance holds (about the CoM, in B)
  double theta_rad = 0.0;         ///< the initial pitch reset00 holds
};

/// JSBSim's six mass_balance numbers (negated_crossproduct_inertia="true", S frame).
struct JsbsimInertia {
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;
};

/// p_S = diag(-1, 1, -1) p_B (origin Ro for both).
Eigen::Vector3d structural_from_body(const Eigen::Vector3d& p_B);
/// The mass_balance inertia numbers of a tensor J_B (about the CoM, body frame B).
JsbsimInertia jsbsim_inertia(const Eigen::Matrix3d& J_B_kgm2);
/// "<campaign>-<configuration>", characters outside [A-Za-z0-9_-] -> '_'.
std::string default_aircraft_name(const aero::Model& model);

/// Build every file. `jumper` and `pose` give the mass balance (body::mass_properties)
/// and the contact points and eyepoint (body::place_segments). Throws sitfly::Error for a
/// bad name, a model without Cx/Cz/Cm or a non-positive reference, or a drop altitude not
/// above the ground.
JsbsimAircraft jsbsim_aircraft(const aero::Model& model, const body::Jumper& jumper,
                               const body::Pose& pose, const JsbsimAircraftOptions& options);

/// Write the files under `dir` (one OutputSet: all or nothing). Returns their paths.
std::vector<std::filesystem::path> write_jsbsim_aircraft(const JsbsimAircraft& aircraft,
                                                         const std::filesystem::path& dir);

}  // namespace sitfly::exporting
