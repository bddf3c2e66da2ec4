// A FlySight log read (reader.cpp): the GNSS track, and FlySight 2's barometer, IMU and
// magnetometer rows from SENSOR.CSV, on one time axis.
//
// Input: a FlySight 1 CSV or a FlySight 2 TRACK.CSV (+ its SENSOR.CSV for
// the barometer). Formats: FlySight 1 firmware docs (flysight.ca, "FlySight user's
// manual", CSV columns time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,
// gpsFix,numSV) and the FlySight 2 firmware's $FLYS/$COL/$UNIT/$DATA record layout.
// Every row is kept; rows that are unfit for a fit (no 3-D fix, few satellites, poor
// accuracy, duplicate or backward time) carry flags and are left out of events and
// fits, and each stretch of them is a Diagnostic naming file:line and the rule.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/error.hpp"

namespace sitfly::jumplog {

/// Why a sample is left out of events and fits (bits of GnssSample::flags).
enum Flag : std::uint32_t {
  kNoFix = 1U << 0,          ///< gpsFix < 3 (no 3-D fix)
  kFewSatellites = 1U << 1,  ///< numSV below ReadOptions::min_satellites
  kPoorPosition = 1U << 2,   ///< hAcc above ReadOptions::max_hacc_m
  kPoorSpeed = 1U << 3,      ///< sAcc above ReadOptions::max_sacc_mps
  kDuplicateTime = 1U << 4,  ///< same time as the row before
  kTimeBackwards = 1U << 5,  ///< earlier than the row before
  kAfterGap = 1U << 6,       ///< first sample after a time gap (kept; smoother restarts)
};
/// Flags that leave a sample out of events and fits (all but kAfterGap).
inline constexpr std::uint32_t kUnusable =
    kNoFix | kFewSatellites | kPoorPosition | kPoorSpeed | kDuplicateTime | kTimeBackwards;
/// "no_fix|few_satellites|..." ("" for none), the form of jump.csv's flags column.
std::string flag_names(std::uint32_t flags);

/// One GNSS solution, SI, NED.
struct GnssSample {
  long line = 0;     ///< 1-based line in the log
  double t_s = 0.0;  ///< since the log's first row
  double lat_deg = 0.0, lon_deg = 0.0;
  double hmsl_m = 0.0;                                ///< height above mean sea level
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();  ///< velN, velE, velD
  double hacc_m = 0.0, vacc_m = 0.0, sacc_mps = 0.0;  ///< NaN when the log has none
  int gps_fix = 3;                                    ///< FlySight 2 logs only 3-D fixes: 3
  int satellites = 0;                                 ///< numSV, -1 when the log has none
  std::uint32_t flags = 0;
  bool usable() const { return (flags & kUnusable) == 0; }
};

/// One barometer reading of FlySight 2's SENSOR.CSV, on the track's time axis.
struct BaroSample {
  long line = 0;
  double t_s = 0.0;
  double pressure_Pa = 0.0;
  double sensor_temperature_K = 0.0;  ///< inside the unit: reads warm (not used for rho)
};

/// One $IMU row of FlySight 2's SENSOR.CSV on the track's time axis, in the unit's axes D:
/// the angular rate and the specific force (what the accelerometer reads: the
/// acceleration minus gravity, so +1 g up at rest).
struct ImuSample {
  long line = 0;
  double t_s = 0.0;
  Eigen::Vector3d w_D_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_D_mps2 = Eigen::Vector3d::Zero();
};

/// One $MAG row of FlySight 2's SENSOR.CSV on the track's time axis: the magnetic field
/// in the unit's axes D, gauss (as written: not calibrated).
struct MagSample {
  long line = 0;
  double t_s = 0.0;
  Eigen::Vector3d B_D_gauss = Eigen::Vector3d::Zero();
};

enum class Format { kFlySight1, kFlySight2 };
std::string_view name(Format format);  ///< "flysight1", "flysight2"

struct InputFile {
  std::string path;
  std::string sha256;
};

struct Track {
  std::string source;  ///< the log's path as given
  Format format = Format::kFlySight1;
  std::string start_time_utc;  ///< time of the first row, as written
  std::vector<GnssSample> samples;
  std::vector<BaroSample> baro;   ///< empty without a synchronised SENSOR.CSV
  std::vector<ImuSample> imu;     ///< the same
  std::vector<MagSample> mag;     ///< the same
  std::vector<InputFile> inputs;  ///< every file read, with its SHA-256
  std::vector<Diagnostic> diagnostics;
};

struct ReadOptions {
  int min_satellites = 4;  ///< a 3-D fix needs 4; poor geometry shows in hAcc and sAcc
  double max_hacc_m = 50.0;
  double max_sacc_mps = 3.0;
  /// A step longer than this many times the median step is a gap.
  double gap_factor = 3.0;
  /// Seconds to subtract from the $TIME rows' GPS week time to reach the $GNSS rows' UTC.
  /// GPS - UTC is 18 s (IERS Bulletin C), but the FlySight 2 log (firmware 2024.08) is
  /// consistent without it: under canopy the barometric altitude follows hMSL with an sd
  /// of 9 m at a shift of 0 s and 19 m at 18 s (docs/jumplog.md), so the default is 0.
  double gps_minus_utc_s = 0.0;
  bool read_sensor = true;  ///< use SENSOR.CSV beside a FlySight 2 TRACK.CSV
};

/// Read a FlySight 1 or 2 log. Throws sitfly::Error "<file>[:line]: <rule>" when the
/// file is not a track (no FlySight header, a header without the needed columns, no
/// data row); every problem confined to rows is a Diagnostic in Track::diagnostics.
Track read_track(const std::filesystem::path& path, const ReadOptions& options = {});
/// The same from text already in memory (`source` names it in messages); `sensor`
/// (may be empty) is the text of SENSOR.CSV.
Track parse_track(std::string_view text, const std::string& source, const ReadOptions& options,
                  std::string_view sensor = {}, const std::string& sensor_source = {});

}  // namespace sitfly::jumplog
