#include "reduction/reduce.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <unordered_set>

#include <fmt/format.h>

#include "campaign/run_reader.hpp"
#include "common/units.hpp"
#include "reduction/statistics.hpp"

namespace sitfly::reduction {
namespace {

using campaign::BalanceAxes;
using campaign::Campaign;
using campaign::RunKind;
using campaign::RunSpec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
  long long point = 0;
  long first_line = 0;
  long last_line = 0;
  std::size_t rejected = 0;  ///< samples of this point rejected before this stage
  bool truncated = false;    ///< the file was cut while this point was being written
  std::vector<SampleRecord> samples;
};

/// Net balance loads (tares removed) -> corrected coefficients of one sample (steps 5-8),
/// with the attitude trigonometry cached between samples at the same set angles.
class CoefficientModel {
 public:
  explicit CoefficientModel(const Campaign& c)
      : tunnel_axes_(c.balance.axes == BalanceAxes::kTunnel),
        d_m_(c.model.mrc_from_bmc_m),
        S_m2_(c.model.reference_area_m2),
        per_h_(1.0 / c.model.reference_length_m),
        upflow_rad_(deg_to_rad(c.facility.upflow_deg)),
        walls_(WallGeometry{c.facility.test_section, c.facility.section_area_m2(),
                            c.model.volume_m3, c.model.reference_area_m2, c.facility.corrections}) {
  }

  struct Output {
    WallCorrected wc;
    double alpha_rad = 0.0;  ///< corrected flow angle
  };

  Output evaluate(const Vector6d& net_loads, double alpha_set_rad, double beta_set_rad,
                  double q_Pa) {
    if (alpha_set_rad != cached_alpha_ || beta_set_rad != cached_beta_) {
      cached_alpha_ = alpha_set_rad;
      cached_beta_ = beta_set_rad;
      R_BT_ = rotation_body_from_tunnel(alpha_set_rad, beta_set_rad);  // model attitude
      // Step 6: the flow angle is the set angle plus upflow; D, Side, Lift rows.
      const Eigen::Matrix3d R_flow =
          rotation_body_from_tunnel(alpha_set_rad + upflow_rad_, beta_set_rad);
      wind_.row(0) = -R_flow.col(0).transpose();
      wind_.row(1) = R_flow.col(1).transpose();
      wind_.row(2) = -R_flow.col(2).transpose();
    }
    Vector6d F = tunnel_axes_ ? rotate_loads(R_BT_, net_loads) : net_loads;  // step 5
    F = transfer_moments(F, d_m_);
    const double per_qS = 1.0 / (q_Pa * S_m2_);
    const double per_qSh = per_qS * per_h_;
    const Eigen::Vector3d w = wind_ * F.head<3>();  // D, Side, Lift
    Vector6d Cu;                                    // step 7
    Cu[0] = w[0] * per_qS;
    Cu[1] = w[1] * per_qS;
    Cu[2] = w[2] * per_qS;
    Cu[3] = F[3] * per_qSh;
    Cu[4] = F[4] * per_qSh;
    Cu[5] = F[5] * per_qSh;
    Output out;
    out.wc = walls_.apply(Cu, q_Pa);  // step 8
    out.alpha_rad = alpha_set_rad + upflow_rad_ + out.wc.dalpha_rad;
    return out;
  }

 private:
  bool tunnel_axes_;
  Eigen::Vector3d d_m_;
  double S_m2_;
  double per_h_;  ///< 1 / h, 1/m
  double upflow_rad_;
  WallCorrector walls_;
  double cached_alpha_ = kNaN;
  double cached_beta_ = kNaN;
  Eigen::Matrix3d R_BT_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d wind_ = Eigen::Matrix3d::Identity();
};

std::string point_id(const RunSpec& run, long long point) {
  return fmt::format("{}/{}", run.id, point);
}

class Reducer {
 public:
  Reducer(const Campaign& c, const Options& o, Result& result)
      : c_(c), calibrator_(c.balance, o.newton), result_(result) {}

  void run_all() {
    result_.runs.resize(c_.runs.size());
    for (std::size_t i = 0; i < c_.runs.size(); ++i) {
      const RunSpec& r = c_.runs[i];
      RunReport& rep = result_.runs[i];
      rep.id = r.id;
      rep.file = r.file;
      rep.configuration = r.configuration;
      rep.kind = r.kind;
    }
    // Tare and support runs first: wind runs need their tables.
    for (std::size_t i = 0; i < c_.runs.size(); ++i) {
      if (c_.runs[i].kind != RunKind::kWind) {
        reduce_table_run(c_.runs[i], result_.runs[i]);
      }
    }
    for (std::size_t i = 0; i < c_.runs.size(); ++i) {
      if (c_.runs[i].kind == RunKind::kWind) {
        reduce_wind_run(c_.runs[i], result_.runs[i]);
      }
    }
  }

 private:
  void diag(const RunSpec& run, long line, std::string point, std::string rule,
            std::string message) {
    result_.diagnostics.push_back(
        Diagnostic{run.file, line, std::move(point), std::move(rule), std::move(message)});
  }

  void reject_run(const RunSpec& run, RunReport& rep, const std::string& rule,
                  const std::string& message) {
    rep.status = RunStatus::kRejected;
    rep.reason = message;
    diag(run, 0, run.id, rule, fmt::format("run '{}' rejected: {}", run.id, message));
  }

  /// Pass 1 (zeros) and pass 2 (data points, handed to `on_point`). Returns false when
  /// the run as a whole was rejected.
  bool stream_run(const RunSpec& run, RunReport& rep,
                  const std::function<void(PointBlock&)>& on_point) {
    const auto path = c_.run_path(run);
    campaign::RunSample s;
    Diagnostic d;
    {
      campaign::RunFileReader zeros_pass(path, run.file, c_.balance.channels);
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
          result_.diagnostics.push_back(d);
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

    campaign::RunFileReader data_pass(path, run.file, c_.balance.channels, /*hash_content=*/true);
    PointBlock block;
    bool in_point = false;
    bool any_data = false;
    double previous_time = -std::numeric_limits<double>::infinity();
    std::unordered_set<long long> seen;
    long other_phase_at_last = 0;  // zero lines skipped when the block's last sample was read
    const bool direct = c_.balance.form == campaign::CalibrationForm::kDirect;
    NewtonWarmStart warm;  // iterative form: the last solve's Jacobian serves the next sample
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
        result_.diagnostics.push_back(d);
        continue;
      }
      if (rep.zeros.empty() || rep.zeros.front().first_line > s.line) {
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
          block.rejected = std::numeric_limits<std::size_t>::max();
        }
      }
      block.last_line = s.line;
      other_phase_at_last = data_pass.other_phase_lines();
      if (block.rejected == std::numeric_limits<std::size_t>::max()) {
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
      // Step 1: zero-referenced readings; step 2: loads; capacity check.
      const Vector6d r = Eigen::Map<const Vector6d>(s.raw.data()) - zero_at(rep.zeros, s.time_s);
      // Direct calibrations take the check-free hot path (the same loads, without a
      // result struct and its message string per sample).
      Vector6d loads;
      if (direct) {
        loads = calibrator_.direct(r);
      } else {
        const CalibrationResult cal = calibrator_.loads(r, &warm);
        if (!cal.ok) {
          ++rep.samples_rejected;
          ++block.rejected;
          diag(run, s.line, point_id(run, s.point), "calibration_failed", cal.message);
          continue;
        }
        loads = cal.loads;
      }
      if (const auto k = over_capacity(loads, c_.balance.capacity)) {
        ++rep.samples_rejected;
        ++block.rejected;
        diag(run, s.line, point_id(run, s.point), "over_capacity",
             fmt::format("load {} = {} exceeds the balance capacity {}", load_name(*k), loads[*k],
                         c_.balance.capacity[*k]));
        continue;
      }
      block.samples.push_back(
          SampleRecord{s.line, s.time_s, s.alpha_deg, s.beta_deg, s.q_Pa, s.p_Pa, s.T_K, loads});
    }
    finish();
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

  /// The run file was cut inside its final line (`d`, rule truncated_line). The cut line
  /// belongs to the data point being read (`block`) when no zero line came after that
  /// point's last sample (`block_is_current`), the cut line does not say it is a zero line,
  /// and its point field, when whole, names the same point: that point is then partial
  /// (flag "truncated"). `d` gets the point and what happens to it.
  void attribute_cut(const RunSpec& run, const campaign::RunFileReader::Cut& cut,
                     bool block_is_current, PointBlock& block, Diagnostic& d) {
    const bool zero_line = cut.phase && *cut.phase == campaign::Phase::kZero;
    if (block_is_current && !zero_line && (!cut.point || *cut.point == block.point) &&
        block.rejected != std::numeric_limits<std::size_t>::max()) {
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
    d.message += zero_line ? "; it is a zero line: no data point is partial"
                 : cut.point
                     ? "; no sample of that point precedes the cut: no data point is partial"
                     : "; it follows a zero line: no data point is partial";
  }

  /// Common checks at the end of a point; false (and a diagnostic) when it is rejected.
  bool accept_point(const RunSpec& run, RunReport& rep, const PointBlock& b, bool needs_wind,
                    double& mean_q) {
    const std::string id = point_id(run, b.point);
    if (b.rejected == std::numeric_limits<std::size_t>::max()) {
      diag(run, b.first_line, id, "duplicate_point",
           fmt::format("point {} appears again (lines {}-{}) after other points; the later "
                       "block is rejected",
                       b.point, b.first_line, b.last_line));
      ++rep.points_rejected;
      return false;
    }
    if (b.samples.empty()) {
      diag(run, b.first_line, id, "no_valid_samples",
           fmt::format("all {} samples of the point were rejected", b.rejected));
      ++rep.points_rejected;
      return false;
    }
    mean_q = 0.0;
    for (const auto& s : b.samples) {
      mean_q += s.q_Pa;
    }
    mean_q /= static_cast<double>(b.samples.size());
    if (needs_wind && mean_q < c_.facility.min_q_Pa) {
      diag(run, b.first_line, id, "wind_off",
           fmt::format("mean q {} Pa is below min_q_Pa {} Pa: the wind was off", mean_q,
                       c_.facility.min_q_Pa));
      ++rep.points_rejected;
      return false;
    }
    return true;
  }

  void reduce_table_run(const RunSpec& run, RunReport& rep) {
    std::vector<TarePoint> points;
    const bool support = run.kind == RunKind::kSupport;
    const bool ok = stream_run(run, rep, [&](PointBlock& b) {
      double mean_q = 0.0;
      if (!accept_point(run, rep, b, support, mean_q)) {
        return;
      }
      TarePoint p;
      for (const auto& s : b.samples) {
        p.alpha_deg += s.alpha_deg;
        p.beta_deg += s.beta_deg;
        p.loads += s.loads;
      }
      const auto n = static_cast<double>(b.samples.size());
      p.alpha_deg /= n;
      p.beta_deg /= n;
      p.loads /= n;
      if (support) {
        p.loads /= mean_q;  // N/Pa: scaled back up by each wind sample's q (step 4)
      }
      points.push_back(p);
      ++rep.points_reduced;
    });
    if (ok && points.empty()) {
      reject_run(run, rep, "no_points", "no point of the run could be reduced");
    }
    if (rep.status == RunStatus::kReduced) {
      tables_[run.id] = TareTable(std::move(points), c_.facility.tare_angle_tolerance_deg);
    }
  }

  void reduce_wind_run(const RunSpec& run, RunReport& rep) {
    const TareTable* weight = nullptr;
    const TareTable* support = nullptr;
    for (const auto& [ref, table, rule] :
         {std::tuple{run.tare, &weight, "tare_unavailable"},
          std::tuple{run.support, &support, "support_unavailable"}}) {
      if (ref.empty()) {
        continue;
      }
      const auto it = tables_.find(ref);
      if (it == tables_.end()) {
        reject_run(run, rep, rule, fmt::format("run '{}' could not be reduced", ref));
        return;
      }
      *table = &it->second;
    }
    CoefficientModel model(c_);
    const double u_angle_rad = deg_to_rad(c_.facility.alpha_uncertainty_deg);
    std::vector<double> series[6];
    std::vector<double> alpha_rad;
    stream_run(run, rep, [&](PointBlock& b) {
      double mean_q = 0.0;
      if (!accept_point(run, rep, b, true, mean_q)) {
        return;
      }
      const std::string id = point_id(run, b.point);
      const std::size_t n = b.samples.size();
      for (auto& v : series) {
        v.resize(n);
      }
      alpha_rad.resize(n);
      ReducedPoint p;
      p.configuration = run.configuration;
      p.run = run.id;
      p.point = b.point;
      p.first_line = b.first_line;
      p.last_line = b.last_line;
      p.n = n;
      Vector6d mean_net = Vector6d::Zero();
      double cached_a = kNaN;
      double cached_b = kNaN;
      Vector6d weight_tare = Vector6d::Zero();
      Vector6d support_per_q = Vector6d::Zero();
      std::string why;
      for (std::size_t i = 0; i < n; ++i) {
        const SampleRecord& s = b.samples[i];
        if (s.alpha_deg != cached_a || s.beta_deg != cached_b) {
          // Step 3: weight tare; step 4: support tare per unit q.
          if (weight != nullptr) {
            const auto t = weight->at(s.alpha_deg, s.beta_deg, why);
            if (!t) {
              diag(run, s.line, id, "outside_tare_sweep",
                   fmt::format("{} (tare run '{}')", why, run.tare));
              ++rep.points_rejected;
              return;
            }
            weight_tare = *t;
          } else {
            weight_tare = analytic_weight_tare(*c_.model.mass_kg, *c_.model.cg_from_bmc_m,
                                               deg_to_rad(s.alpha_deg), deg_to_rad(s.beta_deg),
                                               c_.balance.axes);
          }
          if (support != nullptr) {
            const auto t = support->at(s.alpha_deg, s.beta_deg, why);
            if (!t) {
              diag(run, s.line, id, "outside_support_sweep",
                   fmt::format("{} (support run '{}')", why, run.support));
              ++rep.points_rejected;
              return;
            }
            support_per_q = *t;
          }
          cached_a = s.alpha_deg;
          cached_b = s.beta_deg;
        }
        const Vector6d net = s.loads - weight_tare - support_per_q * s.q_Pa;
        mean_net += net;
        const auto out =
            model.evaluate(net, deg_to_rad(s.alpha_deg), deg_to_rad(s.beta_deg), s.q_Pa);
        for (int k = 0; k < 6; ++k) {
          series[k][i] = out.wc.C[k];
        }
        alpha_rad[i] = out.alpha_rad;
        p.alpha_set_deg += s.alpha_deg;
        p.beta_deg += s.beta_deg;
        p.q_Pa += s.q_Pa;
        p.p_Pa += s.p_Pa;
        p.T_K += s.T_K;
        p.q_corr_Pa += out.wc.q_corr_Pa;
        p.eps_sb += out.wc.eps_sb;
        p.eps_wb += out.wc.eps_wb;
        p.dalpha_deg += rad_to_deg(out.wc.dalpha_rad);
        p.dCx_lift += out.wc.dCx_lift;
      }
      const auto nd = static_cast<double>(n);
      for (double* v : {&p.alpha_set_deg, &p.beta_deg, &p.q_Pa, &p.p_Pa, &p.T_K, &p.q_corr_Pa,
                        &p.eps_sb, &p.eps_wb, &p.dalpha_deg, &p.dCx_lift}) {
        *v /= nd;
      }
      mean_net /= nd;
      double alpha_sum = 0.0;
      for (const double a : alpha_rad) {
        alpha_sum += a;
      }
      p.alpha_deg = rad_to_deg(alpha_sum / nd);
      // Step 9: means and Type A.
      p.has_type_a = n > 1;
      for (int k = 0; k < 6; ++k) {
        const SeriesStatistics st = autocorrelated_mean(series[k]);
        p.C[k] = st.mean;
        p.uA[k] = st.standard_uncertainty;
        p.tau[k] = st.autocorrelation_time;
        p.nu_A[k] = st.degrees_of_freedom;
      }
      // Type B: first-order propagation with central differences (GUM 5.1.3), one
      // standard uncertainty per input: six loads, q, alpha and beta.
      const double a0 = deg_to_rad(p.alpha_set_deg);
      const double b0 = deg_to_rad(p.beta_deg);
      Vector6d var_b = Vector6d::Zero();
      auto contribute = [&](const Vector6d& dF, double dq, double da, double db) {
        const Vector6d plus = model.evaluate(mean_net + dF, a0 + da, b0 + db, p.q_Pa + dq).wc.C;
        const Vector6d minus = model.evaluate(mean_net - dF, a0 - da, b0 - db, p.q_Pa - dq).wc.C;
        var_b += (0.5 * (plus - minus)).cwiseAbs2();
      };
      for (int k = 0; k < 6; ++k) {
        if (c_.balance.load_uncertainty[k] > 0.0) {
          contribute(Vector6d::Unit(k) * c_.balance.load_uncertainty[k], 0.0, 0.0, 0.0);
        }
      }
      if (c_.facility.q_uncertainty_rel > 0.0) {
        contribute(Vector6d::Zero(), c_.facility.q_uncertainty_rel * p.q_Pa, 0.0, 0.0);
      }
      if (u_angle_rad > 0.0) {
        contribute(Vector6d::Zero(), 0.0, u_angle_rad, 0.0);
        contribute(Vector6d::Zero(), 0.0, 0.0, u_angle_rad);
      }
      p.uB = var_b.cwiseSqrt();
      p.u = (p.uA.cwiseAbs2() + var_b).cwiseSqrt();
      // Step 10: air state from the point means.
      p.rho_kgm3 = air_density_kgm3(p.p_Pa, p.T_K);
      p.V_mps = std::sqrt(2.0 * p.q_corr_Pa / p.rho_kgm3);
      p.Re = p.rho_kgm3 * p.V_mps * c_.model.reference_length_m / sutherland_viscosity_Pas(p.T_K);
      if (!p.has_type_a) {
        p.flags.emplace_back("single_sample");
      }
      if (b.rejected > 0) {
        p.flags.emplace_back("samples_rejected");
      }
      if (b.truncated) {
        p.flags.emplace_back("truncated");
      }
      ++rep.points_reduced;
      result_.points.push_back(std::move(p));
    });
  }

  const Campaign& c_;
  Calibrator calibrator_;
  Result& result_;
  std::map<std::string, TareTable> tables_;
};

}  // namespace

Result reduce_campaign(const Campaign& campaign, const Options& options) {
  Result result;
  Reducer(campaign, options, result).run_all();
  Counts& n = result.counts;
  n.runs = result.runs.size();
  for (const auto& r : result.runs) {
    (r.status == RunStatus::kReduced ? n.runs_reduced : n.runs_rejected) += 1;
    n.samples_read += r.samples_read;
    n.samples_rejected += r.samples_rejected;
    n.points_rejected += r.points_rejected;
  }
  n.points_reduced = result.points.size();
  result.ok = !result.points.empty();
  result.message = fmt::format(
      "campaign '{}': {} points reduced from {} of {} runs; {} of {} samples, {} points and {} "
      "runs rejected",
      campaign.name, n.points_reduced, n.runs_reduced, n.runs, n.samples_rejected, n.samples_read,
      n.points_rejected, n.runs_rejected);
  if (!result.ok) {
    result.message = fmt::format(
        "campaign '{}': no data point could be reduced ({} runs, {} "
        "of {} samples rejected)",
        campaign.name, n.runs, n.samples_rejected, n.samples_read);
  }
  return result;
}

}  // namespace sitfly::reduction
