#include "synth/synth.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "synth/calibration.hpp"
#include "synth/random.hpp"
#include "synth/tunnel.hpp"
#include "synth/writer.hpp"

namespace sitfly::synth {

namespace {

/// Everything a run generator needs, computed once per campaign.
struct Context {
  const Spec& spec;
  Calibration truth_calibration;
  WallCorrections wall;
  std::uint64_t seed = 0;
  std::vector<Diagnostic>* diagnostics = nullptr;
};

/// The writer of one run file: metadata, header, and sample (or pre-averaged) lines.
class RunWriter {
 public:
  RunWriter(const Context& ctx, const RunSpec& run, std::size_t run_index)
      : ctx_(ctx),
        run_(run),
        config_(ctx.spec.configuration(run.configuration)),
        rng_(derive_seed(ctx.seed, run_index)),
        dt_s_(1.0 / ctx.spec.acquisition.sample_rate_Hz),
        wander_(ctx.spec.noise.q_wander_rel, ctx.spec.noise.q_wander_time_s, dt_s_),
        fluctuation_(ctx.spec.noise.q_fluctuation_rel, ctx.spec.noise.q_fluctuation_time_s, dt_s_) {
    for (const Coefficient k : kAllCoefficients) {
      wake_.emplace_back(ctx.spec.noise.wake_std[k], ctx.spec.noise.wake_time_s, dt_s_);
    }
    mass_kg_ = config_.mass_kg.value_or(ctx.spec.model.mass_kg);
    cg_from_bmc_m_ = config_.cg_from_bmc_m.value_or(ctx.spec.model.cg_from_bmc_m);
  }

  std::string write(long& samples) {
    const auto& b = ctx_.spec.balance;
    out_ += fmt::format("# run: {}\n# configuration: {}\n# generator: {} {} synth\n", run_.id,
                        run_.configuration, kToolName, kToolVersion);
    out_ += fmt::format("# seed: {}\n# pre_averaged: {}\n", ctx_.seed,
                        run_.pre_averaged ? "true" : "false");
    out_ += "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K";
    for (const auto& c : b.channels) {
      out_ += "," + c;
    }
    out_ += "\n";
    wander_.reset(rng_);
    const int zero_samples = ctx_.spec.acquisition.zero_samples;
    const int data_samples =
        run_.samples_per_point.value_or(ctx_.spec.acquisition.samples_per_point);
    long point = 0;
    point_(point++, /*zero=*/true, 0.0, zero_samples);
    for (const double alpha_deg : run_.alpha_deg) {
      time_s_ += ctx_.spec.acquisition.point_gap_s;
      point_(point++, /*zero=*/false, alpha_deg, data_samples);
    }
    if (run_.end_zero) {
      time_s_ += ctx_.spec.acquisition.point_gap_s;
      point_(point, /*zero=*/true, 0.0, zero_samples);
    }
    samples += lines_;
    return std::move(out_);
  }

 private:
  struct Sample {
    double q_measured_Pa = 0.0;
    Vector6d raw = Vector6d::Zero();
  };

  bool wind_on() const { return run_.kind != RunKind::kTare; }

  Sample sample_(bool zero, double alpha_set_rad, double beta_set_rad, bool& over_capacity) {
    const auto& spec = ctx_.spec;
    const auto& noise = spec.noise;
    Sample s;
    Vector6d loads = Vector6d::Zero();
    if (zero || !wind_on()) {
      s.q_measured_Pa = std::abs(noise.wind_off_q_noise_Pa * rng_.normal());
    } else {
      const double q_set = run_.q_Pa.value_or(spec.facility.q_Pa);
      const double q_facility = q_set * (1.0 + wander_.next(rng_));
      s.q_measured_Pa = q_facility * (1.0 + noise.q_pitot_noise_rel * rng_.normal());
      const double q_model =
          q_facility * (1.0 + fluctuation_.next(rng_)) * (1.0 + noise.q_bias_rel);
      if (run_.kind == RunKind::kWind) {
        PerCoefficient<double> wake;
        for (const Coefficient k : kAllCoefficients) {  // the spec's order, one draw each
          wake[k] = wake_[index(k)].next(rng_);
        }
        const double alpha_flow = alpha_set_rad + deg_to_rad(spec.facility.upflow_deg);
        const double alpha =
            corrected_alpha(config_.truth, alpha_flow, ctx_.wall.k_lift, wake[Coefficient::Cz]);
        const PerCoefficient<double> corrected = config_.truth.evaluate(alpha) + wake;
        const PerCoefficient<double> uncorrected = uncorrect(corrected, ctx_.wall);
        loads += to_balance_axes(
            aero_loads_body(uncorrected, q_model, alpha_flow, beta_set_rad, spec.model),
            spec.balance.axes, alpha_set_rad, beta_set_rad);
      }
      loads += q_model * (spec.balance.support_loads_per_Pa +
                          spec.balance.support_loads_per_Pa_per_rad * alpha_set_rad);
    }
    if (!zero && run_.kind != RunKind::kSupport) {
      loads +=
          gravity_loads(mass_kg_, cg_from_bmc_m_, spec.balance.axes, alpha_set_rad, beta_set_rad);
    }
    over_capacity = over_capacity || (loads.array().abs() > spec.balance.capacity.array()).any();
    const auto readings = readings_from_loads(ctx_.truth_calibration, loads);
    if (!readings) {
      throw Error(
          fmt::format("{}: run '{}': the true calibration cannot be inverted for the "
                      "loads at alpha = {} deg",
                      spec.source.string(), run_.id, format_double(rad_to_deg(alpha_set_rad))));
    }
    s.raw = *readings + noise.zero_offset_mV_per_V + noise.zero_drift_mV_per_V_per_s * time_s_;
    for (int i = 0; i < 6; ++i) {
      s.raw[i] += noise.electrical_mV_per_V[i] * rng_.normal();
    }
    return s;
  }

  void point_(long point, bool zero, double alpha_deg, int samples) {
    const double alpha_rad = deg_to_rad(alpha_deg);
    const double beta_deg = zero ? 0.0 : run_.beta_deg;
    const double beta_rad = deg_to_rad(beta_deg);
    for (auto& w : wake_) {
      w.reset(rng_);  // each point starts from the stationary wake
    }
    fluctuation_.reset(rng_);
    bool over_capacity = false;
    Sample mean;
    double mean_time_s = 0.0;
    for (int n = 0; n < samples; ++n) {
      const Sample s = sample_(zero, alpha_rad, beta_rad, over_capacity);
      if (run_.pre_averaged) {
        mean.q_measured_Pa += s.q_measured_Pa / samples;
        mean.raw += s.raw / samples;
        mean_time_s += time_s_ / samples;
      } else {
        line_(time_s_, point, zero, alpha_deg, beta_deg, s);
      }
      time_s_ += dt_s_;
    }
    if (run_.pre_averaged) {
      line_(mean_time_s, point, zero, alpha_deg, beta_deg, mean);
    }
    if (over_capacity) {
      ctx_.diagnostics->push_back(
          {run_.file, 0, fmt::format("{}/{}", run_.id, point), "over_capacity",
           fmt::format("true loads exceed the balance capacity at alpha = {} deg",
                       format_double(alpha_deg))});
    }
  }

  void line_(double time_s, long point, bool zero, double alpha_deg, double beta_deg,
             const Sample& s) {
    const auto& spec = ctx_.spec;
    out_ +=
        fmt::format("{},{},{},{},{},{},{},{}", fixed(time_s, 4), point, zero ? "zero" : "data",
                    format_double(alpha_deg), format_double(beta_deg), fixed(s.q_measured_Pa, 3),
                    fixed(spec.facility.p_Pa, 1), fixed(spec.facility.T_K, 2));
    for (int i = 0; i < 6; ++i) {
      out_ += "," + fixed(s.raw[i], spec.acquisition.reading_decimals);
    }
    out_ += "\n";
    ++lines_;
  }

  const Context& ctx_;
  const RunSpec& run_;
  const ConfigurationSpec& config_;
  Rng rng_;
  double dt_s_;
  Ar1 wander_;
  Ar1 fluctuation_;
  std::vector<Ar1> wake_;
  double mass_kg_ = 0.0;
  Eigen::Vector3d cg_from_bmc_m_ = Eigen::Vector3d::Zero();
  double time_s_ = 0.0;
  long lines_ = 0;
  std::string out_;
};

}  // namespace

std::string truth_table_csv(const Spec& spec) {
  std::string s = "configuration,alpha_deg,Cx,Cy,Cz,Cl,Cm,Cn\n";
  const auto& t = spec.truth_table;
  const auto steps =
      static_cast<long>(std::floor((t.alpha_max_deg - t.alpha_min_deg) / t.alpha_step_deg + 1e-9));
  for (const auto& c : spec.configurations) {
    for (long i = 0; i <= steps; ++i) {
      const double alpha_deg =
          std::round((t.alpha_min_deg + static_cast<double>(i) * t.alpha_step_deg) * 1e9) / 1e9;
      const PerCoefficient<double> v = c.truth.evaluate(deg_to_rad(alpha_deg));
      s += c.id + "," + format_double(alpha_deg);
      for (const double x : v) {
        s += "," + format_double(x);
      }
      s += "\n";
    }
  }
  return s;
}

Result synthesize(const Spec& spec, const Options& options) {
  Result result;
  const Context ctx{spec, true_calibration(spec.balance),
                    wall_corrections(spec.facility, spec.model), options.seed, &result.diagnostics};
  const Calibration declared = declared_calibration(spec.balance);
  result.files.push_back({"campaign.toml", campaign_toml(spec)});
  result.files.push_back({"balance.toml", balance_toml(spec, declared)});
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    RunWriter writer(ctx, spec.runs[i], i);
    result.files.push_back({spec.runs[i].file, writer.write(result.samples)});
  }
  result.files.push_back({"truth.csv", truth_table_csv(spec)});
  result.files.push_back(
      {"synth.json", synth_json(spec, options.seed, ctx.truth_calibration, declared, ctx.wall)});
  result.ok = true;
  result.message = fmt::format(
      "{} runs, {} sample lines, {} configurations, seed {}, {} diagnostics", spec.runs.size(),
      result.samples, spec.configurations.size(), options.seed, result.diagnostics.size());
  return result;
}

void write_campaign(const Result& result, const std::filesystem::path& directory) {
  OutputSet out;
  for (const auto& f : result.files) {
    out.stage(directory / f.path, f.content);
  }
  out.commit();
}

}  // namespace sitfly::synth
