// Streaming a run file into calibrated data points: pass 1 averages its zero points
// (zeros.hpp, spec ../shared/spec/tunnel-campaign-format.md, "Reduction, in order",
// step 1), pass 2 reads its data samples, zero-references them, applies the calibration
// and the capacity check (calibration.hpp, step 2) and hands each data point's samples
// on. Rejected samples, points and runs become Diagnostics (reduce.hpp).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"
#include "campaign/run_reader.hpp"
#include "common/error.hpp"
#include "reduction/calibration.hpp"
#include "reduction/reduce.hpp"
#include "reduction/zeros.hpp"

namespace sitfly::reduction {

/// A calibrated, capacity-checked sample of a data point (balance axes, before tares).
struct SampleRecord {
  long line = 0;
  double time_s = 0.0;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double q_Pa = 0.0;
  double p_Pa = 0.0;
  double T_K = 0.0;
  Vector6d loads = Vector6d::Zero();
};

/// The samples of one data point, as streamed.
struct PointBlock {
  /// `rejected` of a point block that repeats an earlier point (rejected as a whole).
  static constexpr std::size_t kDuplicate = static_cast<std::size_t>(-1);
  long long point = 0;
  long first_line = 0;
  long last_line = 0;
  std::size_t rejected = 0;  ///< samples of this point rejected before this stage
  bool truncated = false;    ///< the file was cut while this point was being written
  std::vector<SampleRecord> samples;
};

/// "run/point", the point field of a point's Diagnostics.
std::string point_id(const campaign::RunSpec& run, long long point);

/// The two passes over a run file, with the campaign's calibration.
class RunStream {
 public:
  /// Diagnostics are appended to `diagnostics`, in file order.
  RunStream(const campaign::Campaign& c, const Calibrator& calibrator,
            std::vector<Diagnostic>& diagnostics)
      : c_(c), calibrator_(calibrator), diagnostics_(diagnostics) {}

  /// Pass 1 (zeros, into rep.zeros) and pass 2 (data points, handed to `on_point`).
  /// A run with `zero = { run, alpha_deg }` takes the other run's readings as its start
  /// and end zero (borrowed_zero). Loads of a turned balance are rotated into the
  /// campaign axes right after the calibration and its capacity check ([balance]
  /// mount_rotation). Returns false when the run as a whole was rejected.
  bool read(const campaign::RunSpec& run, RunReport& rep,
            const std::function<void(PointBlock&)>& on_point);

  /// A Diagnostic of `run`.
  void diag(const campaign::RunSpec& run, long line, std::string point, std::string rule,
            std::string message);
  /// Mark the run rejected, with a run-level Diagnostic.
  void reject_run(const campaign::RunSpec& run, RunReport& rep, const std::string& rule,
                  const std::string& message);

 private:
  /// Pass 1: the run's zero points into rep.zeros (or the borrowed zero of `run.zero`);
  /// false when the run was rejected (no header).
  bool read_zeros(const campaign::RunSpec& run, RunReport& rep);
  /// Pass 2: the data points, each handed to `on_point`; false when the run was rejected.
  bool read_data(const campaign::RunSpec& run, RunReport& rep,
                 const std::function<void(PointBlock&)>& on_point);
  /// Steps 1 and 2 of one data sample, the capacity check and the mount rotation: false
  /// (the sample rejected, with its Diagnostic) when the calibration fails or a load is
  /// over capacity.
  bool calibrate(const campaign::RunSpec& run, RunReport& rep, PointBlock& block,
                 const campaign::RunSample& s, NewtonWarmStart& warm, Vector6d& loads);
  /// The zero `run.zero` names: the mean readings of the first data point of that run at
  /// alpha_deg (beta 0, both within tare_angle_tolerance_deg), or of all its data lines.
  /// Throws sitfly::Error when there is no such point (a fatal manifest problem).
  ZeroPoint borrowed_zero(const campaign::RunSpec& run);
  void attribute_cut(const campaign::RunSpec& run, const campaign::RunFileReader::Cut& cut,
                     bool block_is_current, PointBlock& block, Diagnostic& d);

  const campaign::Campaign& c_;
  const Calibrator& calibrator_;
  std::vector<Diagnostic>& diagnostics_;
  std::map<std::string, ZeroPoint> borrowed_;  ///< borrowed zeros, by "run@alpha"
};

}  // namespace sitfly::reduction
