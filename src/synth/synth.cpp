#include "synth/synth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/number_format.hpp"
#include "common/random.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "synth/calibration.hpp"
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
  FileForm form = FileForm::kRunFile;
};

// Facility forms: every run's clock starts at 23:59:30 (so a run crosses midnight, as
// the layouts' clock rule allows once); times are written in ticks of 1e-4 s, the run
// files' resolution.
constexpr long long kTicksPerSecond = 10000;
constexpr long long kTicksPerDay = 86400 * kTicksPerSecond;
constexpr long long kStartTicks = (23 * 3600 + 59 * 60 + 30) * kTicksPerSecond;

// The ticks of a time as the run files write it (fixed, 4 decimals).
long long ticks_of(double time_s) {
  const std::string text = fixed(time_s, 4);
  long long ticks = 0;
  for (const char c : text) {
    if (c >= '0' && c <= '9') {
      ticks = ticks * 10 + (c - '0');
    }
  }
  return ticks;
}

// Time of day "HH:MM:SS<sep>ffff" of a run time in ticks.
std::string clock_text(long long ticks, char separator) {
  const long long t = (kStartTicks + ticks) % kTicksPerDay;
  const long long seconds = t / kTicksPerSecond;
  return fmt::format("{:02}:{:02}:{:02}{}{:04}", seconds / 3600, seconds / 60 % 60, seconds % 60,
                     separator, t % kTicksPerSecond);
}

// A number's text with a decimal comma.
std::string comma(std::string text) {
  std::replace(text.begin(), text.end(), '.', ',');
  return text;
}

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
    if (ctx_.form == FileForm::kLvm) {
      out_ +=
          "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
          "Decimal_Separator\t.\nMulti_Headings\tNo\nX_Columns\tOne\nTime_Pref\tAbsolute\n";
      out_ += fmt::format("Operator\t{} {} synth, run {}, seed {}\nDate\t2010/06/01\nTime\t{}\n",
                          kToolName, kToolVersion, run_.id, ctx_.seed, clock_text(0, '.'));
      out_ += "***End_of_Header***\t\n\t\n";
    } else {
      out_ += fmt::format("# run: {}\n# configuration: {}\n# generator: {} {} synth\n", run_.id,
                          run_.configuration, kToolName, kToolVersion);
      out_ += fmt::format("# seed: {}\n# pre_averaged: {}\n", ctx_.seed,
                          run_.pre_averaged ? "true" : "false");
    }
    if (ctx_.form == FileForm::kRunFile) {
      out_ += "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K";
      for (const auto& c : b.channels) {
        out_ += "," + c;
      }
      out_ += "\n";
    } else if (ctx_.form == FileForm::kExport) {
      out_ += "Time;Pt;Phase;Alpha;Beta;Q;P_bar;T";
      for (const auto& c : b.channels) {
        out_ += ";" + c;
      }
      out_ += "\nhh:mm:ss;-;-;deg;deg;Pa;hPa;degC";
      for (std::size_t c = 0; c < b.channels.size(); ++c) {
        out_ += ";mV/V";
      }
      out_ += "\n";
    }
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
          wake[k] = wake_[index(k)].next(rng_) + point_offset_[k];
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
    point_offset_ = PerCoefficient<double>{};
    if (!zero && run_.kind == RunKind::kWind) {
      for (const Coefficient k : kAllCoefficients) {  // drawn only when asked for
        if (ctx_.spec.noise.point_offset_std[k] > 0.0) {
          point_offset_[k] = ctx_.spec.noise.point_offset_std[k] * rng_.normal();
        }
      }
    }
    segment_open_ = false;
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
    const int decimals = spec.acquisition.reading_decimals;
    if (ctx_.form == FileForm::kRunFile) {
      out_ +=
          fmt::format("{},{},{},{},{},{},{},{}", fixed(time_s, 4), point, zero ? "zero" : "data",
                      format_double(alpha_deg), format_double(beta_deg), fixed(s.q_measured_Pa, 3),
                      fixed(spec.facility.p_Pa, 1), fixed(spec.facility.T_K, 2));
      for (int i = 0; i < 6; ++i) {
        out_ += "," + fixed(s.raw[i], decimals);
      }
    } else if (ctx_.form == FileForm::kExport) {
      // The same digits: p in hPa (p has one decimal), T in deg C (T has two).
      out_ += fmt::format("{};{};{};{};{};{};{};{}", clock_text(ticks_of(time_s), ','), point,
                          zero ? "Z" : "D", comma(format_double(alpha_deg)),
                          comma(format_double(beta_deg)), comma(fixed(s.q_measured_Pa, 3)),
                          comma(fixed(spec.facility.p_Pa / 100.0, 3)),
                          comma(fixed(spec.facility.T_K - 273.15, 2)));
      for (int i = 0; i < 6; ++i) {
        out_ += ";" + comma(fixed(s.raw[i], decimals));
      }
    } else {
      lvm_line_(time_s, zero, alpha_deg, beta_deg, s);
    }
    out_ += "\n";
    ++lines_;
  }

  // One LVM data line; a point's first line opens its segment (header block, names).
  void lvm_line_(double time_s, bool zero, double alpha_deg, double beta_deg, const Sample& s) {
    const auto& spec = ctx_.spec;
    const long long ticks = ticks_of(time_s);
    if (!segment_open_) {
      segment_open_ = true;
      segment_ticks_ = ticks;
      const int samples = run_.pre_averaged ? 1
                          : zero
                              ? spec.acquisition.zero_samples
                              : run_.samples_per_point.value_or(spec.acquisition.samples_per_point);
      auto row = [&](std::string_view key, const std::string& value) {
        out_ += key;
        for (int c = 0; c < 12; ++c) {
          out_ += "\t" + value;
        }
        out_ += "\t\n";
      };
      out_ += "Channels\t12" + std::string(12, '\t') + "\n";
      row("Samples", std::to_string(samples));
      row("Date", "2010/06/01");
      row("Time", clock_text(ticks, '.'));
      row("X_Dimension", "Time");
      row("X0", "0.0000000000000000E+0");
      row("Delta_X", fixed(1.0 / spec.acquisition.sample_rate_Hz, 6));
      row("***End_of_Header***", "");
      out_ += "X_Value\tPhase\tAlpha\tBeta\tQ\tP\tT";
      for (const auto& c : spec.balance.channels) {
        out_ += "\t" + c;
      }
      out_ += "\tComment\n";
    }
    const long long x = ticks - segment_ticks_;
    out_ += fmt::format("{}.{:04}\t{}\t{}\t{}\t{}\t{}\t{}", x / kTicksPerSecond,
                        x % kTicksPerSecond, zero ? 0 : 1, format_double(alpha_deg),
                        format_double(beta_deg), fixed(s.q_measured_Pa, 3),
                        fixed(spec.facility.p_Pa / 1000.0, 4), fixed(spec.facility.T_K, 2));
    for (int i = 0; i < 6; ++i) {
      out_ += "\t" + fixed(s.raw[i], spec.acquisition.reading_decimals);
    }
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
  PerCoefficient<double> point_offset_{};
  bool segment_open_ = false;
  long long segment_ticks_ = 0;
  std::string out_;
};

}  // namespace

std::string run_file_path(const RunSpec& run, FileForm form) {
  if (form == FileForm::kRunFile) {
    return run.file;
  }
  return std::filesystem::path(run.file)
      .replace_extension(form == FileForm::kExport ? ".txt" : ".lvm")
      .generic_string();
}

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
  const Context ctx{spec,
                    true_calibration(spec.balance),
                    wall_corrections(spec.facility, spec.model),
                    options.seed,
                    &result.diagnostics,
                    options.form};
  const Calibration declared = declared_calibration(spec.balance);
  result.files.push_back({"campaign.toml", campaign_toml(spec, options.form)});
  result.files.push_back({"balance.toml", balance_toml(spec, declared)});
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    RunWriter writer(ctx, spec.runs[i], i);
    result.files.push_back(
        {run_file_path(spec.runs[i], options.form), writer.write(result.samples)});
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
