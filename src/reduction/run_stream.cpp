// Streaming a run file: run_stream.hpp.
#include "reduction/run_stream.hpp"

#include <cmath>
#include <limits>
#include <unordered_set>

#include <fmt/format.h>

#include "campaign/run_source.hpp"
#include "common/error.hpp"
#include "reduction/transfer.hpp"
#include "reduction/zeros.hpp"

namespace sitfly::reduction {

using campaign::RunSpec;

std::string point_id(const RunSpec& run, long long point) {
  return fmt::format("{}/{}", run.id, point);
}

void RunStream::diag(const RunSpec& run, long line, std::string point, std::string rule,
                     std::string message) {
  diagnostics_.push_back(
      Diagnostic{run.file, line, std::move(point), std::move(rule), std::move(message)});
}

void RunStream::reject_run(const RunSpec& run, RunReport& rep, const std::string& rule,
                           const std::string& message) {
  rep.status = RunStatus::kRejected;
  rep.reason = message;
  diag(run, 0, run.id, rule, fmt::format("run '{}' rejected: {}", run.id, message));
}

bool RunStream::read(const RunSpec& run, RunReport& rep,
                     const std::function<void(PointBlock&)>& on_point) {
  return read_zeros(run, rep) && read_data(run, rep, on_point);
}

bool RunStream::read_zeros(const RunSpec& run, RunReport& rep) {
  campaign::RunSample s;
  Diagnostic d;
  {
    campaign::RunSource zeros_pass(c_, run);
    if (!zeros_pass.has_header()) {
      reject_run(run, rep, "empty_run", "the run file has no header line and no samples");
      return false;
    }
    ZeroPoint current;
    Vector6d sum = Vector6d::Zero();
    double time_sum = 0.0;
    long other_phase = 0;
    auto flush = [&] {
      if (current.samples > 0) {
        current.reading = sum / static_cast<double>(current.samples);
        current.time_s = time_sum / static_cast<double>(current.samples);
        rep.zeros.push_back(current);
      }
      current = ZeroPoint{};
      sum.setZero();
      time_sum = 0.0;
    };
    while (const auto st = zeros_pass.next(s, d, campaign::PhaseFilter::kZeroOnly)) {
      ++rep.samples_read;
      if (st == campaign::RunFileReader::kRejected) {
        ++rep.samples_rejected;
        diagnostics_.push_back(d);
        continue;
      }
      if (current.samples > 0 &&
          (s.point != current.point || zeros_pass.other_phase_lines() != other_phase)) {
        flush();
      }
      other_phase = zeros_pass.other_phase_lines();
      if (current.samples == 0) {
        current.point = s.point;
        current.first_line = s.line;
      }
      ++current.samples;
      time_sum += s.time_s;
      sum += Eigen::Map<const Vector6d>(s.raw.data());
    }
    flush();
  }
  if (run.zero) {
    // The run's start and end zero are another run's readings (spec, layouts section).
    if (!rep.zeros.empty()) {
      std::size_t own = 0;
      for (const ZeroPoint& z : rep.zeros) {
        own += z.samples;
      }
      diag(run, rep.zeros.front().first_line, run.id, "zero_lines_unused",
           fmt::format("the run takes its zero from run '{}' (zero = {{ run = ... }}); its own {} "
                       "zero-phase lines are not used",
                       run.zero->run, own));
    }
    rep.zeros = {borrowed_zero(run)};
  }
  return true;
}

bool RunStream::calibrate(const RunSpec& run, RunReport& rep, PointBlock& block,
                          const campaign::RunSample& s, NewtonWarmStart& warm, Vector6d& loads) {
  // Step 1: zero-referenced readings; step 2: loads; capacity check.
  const Vector6d r = Eigen::Map<const Vector6d>(s.raw.data()) - zero_at(rep.zeros, s.time_s);
  // Direct calibrations take the check-free hot path (the same loads, without a
  // result struct and its message string per sample).
  if (c_.balance.form == campaign::CalibrationForm::kDirect) {
    loads = calibrator_.direct(r);
  } else {
    const CalibrationResult cal = calibrator_.loads(r, &warm);
    if (!cal.ok) {
      ++rep.samples_rejected;
      ++block.rejected;
      diag(run, s.line, point_id(run, s.point), "calibration_failed", cal.message);
      return false;
    }
    loads = cal.loads;
  }
  if (const auto k = over_capacity(loads, c_.balance.capacity)) {
    ++rep.samples_rejected;
    ++block.rejected;
    diag(run, s.line, point_id(run, s.point), "over_capacity",
         fmt::format("load {} = {} exceeds the balance capacity {}", load_name(*k), loads[*k],
                     c_.balance.capacity[*k]));
    return false;
  }
  if (c_.has_mount_rotation) {
    loads = rotate_loads(c_.mount_rotation, loads);  // balance -> campaign axes, after step 2
  }
  return true;
}

bool RunStream::read_data(const RunSpec& run, RunReport& rep,
                          const std::function<void(PointBlock&)>& on_point) {
  campaign::RunSample s;
  Diagnostic d;
  campaign::RunSource data_pass(c_, run, /*hash_content=*/true);
  PointBlock block;
  bool in_point = false;
  bool any_data = false;
  double previous_time = -std::numeric_limits<double>::infinity();
  std::unordered_set<long long> seen;
  long other_phase_at_last = 0;  // zero lines skipped when the block's last sample was read
  NewtonWarmStart warm;          // iterative form: the last solve's Jacobian serves the next sample
  auto finish = [&] {
    if (in_point) {
      on_point(block);
    }
    in_point = false;
  };
  while (const auto st = data_pass.next(s, d, campaign::PhaseFilter::kDataOnly)) {
    ++rep.samples_read;
    any_data = true;
    if (st == campaign::RunFileReader::kRejected) {
      ++rep.samples_rejected;
      if (d.rule == "truncated_line") {
        attribute_cut(run, data_pass.cut(),
                      in_point && data_pass.other_phase_lines() == other_phase_at_last, block, d);
      } else if (in_point) {
        ++block.rejected;
      }
      diagnostics_.push_back(d);
      continue;
    }
    if (!run.zero && (rep.zeros.empty() || rep.zeros.front().first_line > s.line)) {
      reject_run(run, rep, "no_zero",
                 rep.zeros.empty()
                     ? std::string("the run has no usable zero point (spec: every run starts "
                                   "with a zero point)")
                     : fmt::format("the run does not start with a zero point (data at line "
                                   "{}, first zero at line {})",
                                   s.line, rep.zeros.front().first_line));
      return false;
    }
    if (!in_point || s.point != block.point) {
      finish();
      block.point = s.point;
      block.first_line = s.line;
      block.rejected = 0;
      block.truncated = false;
      block.samples.clear();
      in_point = true;
      if (!seen.insert(s.point).second) {
        // Not contiguous: the DAQ wrote this point twice. Reject the later block.
        block.rejected = PointBlock::kDuplicate;
      }
    }
    block.last_line = s.line;
    other_phase_at_last = data_pass.other_phase_lines();
    if (block.rejected == PointBlock::kDuplicate) {
      continue;
    }
    if (!(s.time_s > previous_time)) {
      ++rep.samples_rejected;
      ++block.rejected;
      diag(run, s.line, point_id(run, s.point), "time_not_increasing",
           fmt::format("time_s {} s does not increase (previous sample {} s)", s.time_s,
                       previous_time));
      continue;
    }
    previous_time = s.time_s;
    Vector6d loads;
    if (!calibrate(run, rep, block, s, warm, loads)) {
      continue;
    }
    block.samples.push_back(
        SampleRecord{s.line, s.time_s, s.alpha_deg, s.beta_deg, s.q_Pa, s.p_Pa, s.T_K, loads});
  }
  finish();
  if (any_data && !rep.zeros.empty() && rep.zeros.back().first_line < block.last_line) {
    // Spec step 1 interpolates the zero between the start and the end zero; without an
    // end zero the last one is held (zero_at), and its drift goes uncorrected.
    diag(run, block.last_line, "", "no_end_zero",
         fmt::format("the run does not end with a zero point (last zero at line {}, data up "
                     "to line {}): the zero drift after it is not corrected",
                     rep.zeros.back().first_line, block.last_line));
  }
  if (const auto& digest = data_pass.content_sha256()) {
    rep.file_sha256 = *digest;
  }
  if (!any_data) {
    reject_run(run, rep, "empty_run",
               rep.zeros.empty() ? "the run file has no samples"
                                 : "the run has zero points but no data samples");
    return false;
  }
  return true;
}

ZeroPoint RunStream::borrowed_zero(const RunSpec& run) {
  const RunSpec::ZeroFrom& from = *run.zero;
  const std::string key =
      from.alpha_deg ? fmt::format("{}@{}", from.run, *from.alpha_deg) : from.run;
  if (const auto it = borrowed_.find(key); it != borrowed_.end()) {
    return it->second;
  }
  const RunSpec& source_run = *c_.find_run(from.run);  // read_campaign checked it exists
  const double tolerance = c_.facility.tare_angle_tolerance_deg;
  campaign::RunSource source(c_, source_run);
  campaign::RunSample s;
  Diagnostic d;
  ZeroPoint z;
  Vector6d sum = Vector6d::Zero();
  bool done = false;
  while (const auto st = source.next(s, d, campaign::PhaseFilter::kDataOnly)) {
    if (st != campaign::RunFileReader::kSample) {
      continue;  // reported when that run itself is reduced
    }
    if (from.alpha_deg) {
      const bool at =
          std::abs(s.alpha_deg - *from.alpha_deg) <= tolerance && std::abs(s.beta_deg) <= tolerance;
      if (z.samples > 0 && (!at || s.point != z.point)) {
        done = true;  // the first point at that attitude, whole
      }
      if (!at || done) {
        continue;
      }
    }
    if (z.samples == 0) {
      z.point = s.point;
      z.first_line = s.line;
    }
    ++z.samples;
    z.time_s += s.time_s;
    sum += Eigen::Map<const Vector6d>(s.raw.data());
  }
  if (z.samples == 0) {
    throw Error(fmt::format(
        "campaign.toml: {}.zero: run '{}' has no {}: no zero for run '{}'", run.key, from.run,
        from.alpha_deg ? fmt::format("data point at alpha = {} deg, beta = 0 (within "
                                     "tare_angle_tolerance_deg {} deg)",
                                     *from.alpha_deg, tolerance)
                       : std::string("data line"),
        run.id));
  }
  z.reading = sum / static_cast<double>(z.samples);
  z.time_s /= static_cast<double>(z.samples);
  borrowed_.emplace(key, z);
  return z;
}

/// The run file was cut inside its final line (`d`, rule truncated_line). The cut line
/// belongs to the data point being read (`block`) when no zero line came after that
/// point's last sample (`block_is_current`), the cut line does not say it is a zero line,
/// and its point field, when whole, names the same point: that point is then partial
/// (flag "truncated"). `d` gets the point and what happens to it.
void RunStream::attribute_cut(const RunSpec& run, const campaign::RunFileReader::Cut& cut,
                              bool block_is_current, PointBlock& block, Diagnostic& d) {
  const bool zero_line = cut.phase && *cut.phase == campaign::Phase::kZero;
  if (block_is_current && !zero_line && (!cut.point || *cut.point == block.point) &&
      block.rejected != PointBlock::kDuplicate) {
    ++block.rejected;
    block.truncated = true;
    d.point = point_id(run, block.point);
    d.message += fmt::format(
        "; point {} is partial: reduced from the {} samples before the cut, flagged "
        "'truncated'",
        block.point, block.samples.size());
    return;
  }
  if (cut.point) {
    d.point = point_id(run, *cut.point);
  }
  d.message += zero_line   ? "; it is a zero line: no data point is partial"
               : cut.point ? "; no sample of that point precedes the cut: no data point is partial"
                           : "; it follows a zero line: no data point is partial";
}

}  // namespace sitfly::reduction
