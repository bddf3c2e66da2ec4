#include "reduction/reduce.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/text.hpp"
#include "common/units.hpp"
#include "reduction/air.hpp"
#include "reduction/repeatability.hpp"
#include "reduction/run_stream.hpp"
#include "reduction/sample.hpp"
#include "reduction/tare_lookup.hpp"
#include "reduction/tares.hpp"
#include "reduction/uncertainty.hpp"

namespace sitfly::reduction {
namespace {

using campaign::Campaign;
using campaign::RunKind;
using campaign::RunSpec;

/// The order of the reduction (reduce.hpp): the runs, their points and what becomes of
/// them. The steps themselves are the step functions (steps.hpp lists them); this class
/// holds what links them: the tare tables of the reduced tare runs and the Result.
class Reducer {
 public:
  Reducer(const Campaign& c, const Options& o, Result& result)
      : c_(c),
        calibrator_(c.balance, o.newton),
        result_(result),
        stream_(c, calibrator_, result.diagnostics) {}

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
    stream_.diag(run, line, std::move(point), std::move(rule), std::move(message));
  }

  void reject_run(const RunSpec& run, RunReport& rep, const std::string& rule,
                  const std::string& message) {
    stream_.reject_run(run, rep, rule, message);
  }

  /// Common checks at the end of a point; false (and a diagnostic) when it is rejected.
  bool accept_point(const RunSpec& run, RunReport& rep, const PointBlock& b, bool needs_wind,
                    double& mean_q) {
    const std::string id = point_id(run, b.point);
    if (b.rejected == PointBlock::kDuplicate) {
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
    const bool ok = stream_.read(run, rep, [&](PointBlock& b) {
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
    TareLookup tares(c_, run, weight, support);
    SampleReduction sample(c_);
    PerCoefficient<std::vector<double>> series;  // per-sample corrected coefficients
    std::vector<double> alpha_rad;
    stream_.read(run, rep, [&](PointBlock& b) {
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
      for (std::size_t i = 0; i < n; ++i) {
        const SampleRecord& s = b.samples[i];
        if (const auto miss = tares.at(s.alpha_deg, s.beta_deg)) {  // steps 3, 4
          diag(run, s.line, id, miss->rule, miss->message);
          ++rep.points_rejected;
          return;
        }
        const Vector6d net = tares.net(s.loads, s.q_Pa);
        mean_net += net;
        const auto out =
            sample.evaluate(net, deg_to_rad(s.alpha_deg), deg_to_rad(s.beta_deg), s.q_Pa);
        for (const Coefficient c : kAllCoefficients) {
          series[c][i] = out.wc.C[c];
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
      // Step 9: means, Type A, Type B, combined.
      p.has_type_a = n > 1;
      const TypeA a = type_a(series);
      p.C = a.mean;
      p.uA = a.u;
      p.tau = a.tau;
      p.nu_A = a.nu;
      const PerCoefficient<double> var_b =
          type_b_variance(sample, mean_net, deg_to_rad(p.alpha_set_deg), deg_to_rad(p.beta_deg),
                          p.q_Pa, c_.balance, c_.facility);
      for (const Coefficient c : kAllCoefficients) {
        p.uB[c] = std::sqrt(var_b[c]);
      }
      p.u = combined_uncertainty(p.uA, var_b);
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
  RunStream stream_;
  TareTables tables_;
};

}  // namespace

bool is_notice_rule(std::string_view rule) {
  return rule == "no_end_zero" || rule == "zero_lines_unused";
}

Result reduce_campaign(const Campaign& campaign, const Options& options) {
  Result result;
  Reducer(campaign, options, result).run_all();
  apply_repeatability(result.points, campaign.facility);  // step 9, across points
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
  const auto count = [](std::size_t k, const char* noun) {
    return counted(static_cast<long long>(k), noun);
  };
  result.message =
      fmt::format("campaign '{}': {} reduced from {} of {}; {} of {} samples, {} and {} rejected",
                  campaign.name, count(n.points_reduced, "point"), n.runs_reduced,
                  count(n.runs, "run"), n.samples_rejected, n.samples_read,
                  count(n.points_rejected, "point"), count(n.runs_rejected, "run"));
  if (!result.ok) {
    result.message =
        fmt::format("campaign '{}': no data point could be reduced ({}, {} of {} samples rejected)",
                    campaign.name, count(n.runs, "run"), n.samples_rejected, n.samples_read);
  }
  return result;
}

}  // namespace sitfly::reduction
