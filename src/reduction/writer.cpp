#include "reduction/writer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/coefficients.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "reduction/statistics.hpp"

namespace sitfly::reduction {
namespace {

std::string join_flags(const std::vector<std::string>& flags) {
  std::string out;
  for (const auto& f : flags) {
    if (!out.empty()) {
      out += ';';
    }
    out += f;
  }
  return out;
}

Json vec3(const Eigen::Vector3d& v) {
  return Json::array({v[0], v[1], v[2]});
}

Json channels_object(const campaign::Campaign& c, const Vector6d& v) {
  Json o = Json::object();
  for (int k = 0; k < 6; ++k) {
    o[c.balance.channels[static_cast<std::size_t>(k)]] = v[k];
  }
  return o;
}

/// Welch-Satterthwaite nu_eff of u (GUM G.4.1) and U95 = t_0.975(nu_eff) u (GUM G.4.1).
struct Expanded {
  double nu_eff = kInfiniteDegreesOfFreedom;
  double U95 = 0.0;
};

Expanded expanded_uncertainty(const ReducedPoint& p, Coefficient c) {
  Expanded e;
  if (p.has_type_a) {
    e.nu_eff = welch_satterthwaite(p.u[c], p.uA[c], p.nu_A[c]);
  }
  e.U95 = student_t_coverage_factor(e.nu_eff) * p.u[c];
  return e;
}

}  // namespace

std::string coefficients_csv_header() {
  std::string h =
      "configuration,run,point,alpha_set_deg,alpha_deg,beta_deg,q_Pa,q_corr_Pa,V_mps,Re,n,"
      "Cx,Cy,Cz,Cl,Cm,Cn,u_Cx,u_Cy,u_Cz,u_Cl,u_Cm,u_Cn,eps_sb,eps_wb,dalpha_deg,dCx_lift";
  for (const char* prefix : {"uA_", "uB_"}) {
    for (const Coefficient c : kAllCoefficients) {
      h += fmt::format(",{}{}", prefix, name(c));
    }
  }
  h += ",flags";
  for (const char* prefix : {"nu_", "U95_"}) {
    for (const Coefficient c : kAllCoefficients) {
      h += fmt::format(",{}{}", prefix, name(c));
    }
  }
  return h;
}

std::string coefficients_csv(const Result& result) {
  std::string out = coefficients_csv_header() + "\n";
  for (const ReducedPoint& p : result.points) {
    out += fmt::format("{},{},{}", p.configuration, p.run, p.point);
    for (const double v :
         {p.alpha_set_deg, p.alpha_deg, p.beta_deg, p.q_Pa, p.q_corr_Pa, p.V_mps, p.Re}) {
      out += ',' + format_double(v);
    }
    out += fmt::format(",{}", p.n);
    for (const double v : p.C) {
      out += ',' + format_double(v);
    }
    for (const double v : p.u) {
      out += ',' + format_double(v);
    }
    for (const double v : {p.eps_sb, p.eps_wb, p.dalpha_deg, p.dCx_lift}) {
      out += ',' + format_double(v);
    }
    for (const double v : p.uA) {
      out += ',' + (p.has_type_a ? format_double(v) : std::string());
    }
    for (const double v : p.uB) {
      out += ',' + format_double(v);
    }
    out += ',' + join_flags(p.flags);
    PerCoefficient<Expanded> e;
    for (const Coefficient c : kAllCoefficients) {
      e[c] = expanded_uncertainty(p, c);
    }
    for (const auto& x : e) {  // empty: infinite (Type B only)
      out += ',' + (std::isinf(x.nu_eff) ? std::string() : format_double(x.nu_eff));
    }
    for (const auto& x : e) {
      out += ',' + format_double(x.U95);
    }
    out += '\n';
  }
  return out;
}

namespace {

// Contract 2: the campaign block identify passes on.
Json campaign_block(const campaign::Campaign& c) {
  Json model = Json::object();
  model["name"] = c.model.name;
  model["reference_area_m2"] = c.model.reference_area_m2;
  model["reference_length_m"] = c.model.reference_length_m;
  model["volume_m3"] = c.model.volume_m3;
  model["mrc_from_bmc_m"] = vec3(c.model.mrc_from_bmc_m);
  model["mrc_in_body_m"] = vec3(c.model.p_RoMrc_B_m);
  model["full_scale_length_m"] = c.model.full_scale_length_m;
  Json configs = Json::array();
  for (const auto& cfg : c.configurations) {
    configs.push_back({{"id", cfg.id}, {"description", cfg.description}, {"pose", cfg.pose}});
  }
  return {{"name", c.name},
          {"description", c.description},
          {"model", model},
          {"configurations", configs}};
}

// Every input file by digest: run files read to their end were hashed as they were parsed
// (RunReport::file_sha256); the others, and the manifest and calibration, are hashed here.
Json input_digests(const campaign::Campaign& c, const Result& result) {
  Json inputs = Json::object();
  std::map<std::string, std::string> digest_of;
  for (const RunReport& r : result.runs) {
    if (!r.file_sha256.empty()) {
      digest_of.emplace(r.file, r.file_sha256);
    }
  }
  std::set<std::string> done;
  std::vector<std::string> files = {"campaign.toml", c.balance_file};
  for (const auto& r : c.runs) {
    files.push_back(r.file);
  }
  for (const auto& f : files) {
    if (done.insert(f).second) {
      const auto it = digest_of.find(f);
      inputs[f] = it != digest_of.end() ? it->second : sha256_hex_of_file(c.directory / f);
    }
  }
  return inputs;
}

Json facility_settings(const campaign::Facility& fac) {
  Json facility = {{"name", fac.name},
                   {"test_section", std::string(campaign::to_string(fac.test_section))},
                   {"section_area_m2", fac.section_area_m2()},
                   {"upflow_deg", fac.upflow_deg},
                   {"q_uncertainty_rel", fac.q_uncertainty_rel},
                   {"alpha_uncertainty_deg", fac.alpha_uncertainty_deg},
                   {"tare_angle_tolerance_deg", fac.tare_angle_tolerance_deg},
                   {"min_q_Pa", fac.min_q_Pa},
                   {"corrections",
                    {{"solid_blockage_factor", fac.corrections.solid_blockage_factor},
                     {"maskell_theta", fac.corrections.maskell_theta},
                     {"lift_interference_delta", fac.corrections.lift_interference_delta}}}};
  if (fac.diameter_m) {
    facility["diameter_m"] = *fac.diameter_m;
  } else {
    facility["width_m"] = fac.width_m.value_or(0.0);
    facility["height_m"] = fac.height_m.value_or(0.0);
  }
  return facility;
}

// The settings in force: facility, balance, Newton solve, weight tare, uncertainty methods.
Json settings_block(const campaign::Campaign& c, const Options& options) {
  Json analytic = nullptr;
  if (c.model.mass_kg && c.model.cg_from_bmc_m) {
    analytic = {{"mass_kg", *c.model.mass_kg}, {"cg_from_bmc_m", vec3(*c.model.cg_from_bmc_m)}};
  }
  return {{"facility", facility_settings(c.facility)},
          {"balance",
           {{"file", c.balance_file},
            {"name", c.balance.name},
            {"axes", std::string(campaign::to_string(c.balance.axes))},
            {"form", std::string(campaign::to_string(c.balance.form))},
            {"channels", c.balance.channels},
            {"capacity", to_json_array(c.balance.capacity)},
            {"load_uncertainty", to_json_array(c.balance.load_uncertainty)}}},
          {"newton",
           {{"max_iterations", options.newton.max_iterations},
            {"relative_tolerance", options.newton.relative_tolerance}}},
          {"analytic_weight_tare", analytic},
          {"type_a",
           "mean of per-sample coefficients; u_A = s sqrt(tau/n), tau from Geyer's "
           "initial monotone sequence estimator, tau >= 1; where the campaign "
           "repeats a set condition (same configuration, alpha and beta within "
           "tare_angle_tolerance_deg, q within 5 %), u_A is the configuration's "
           "pooled standard deviation of the repeated points (GUM 4.2.8), flag "
           "'repeatability'"},
          {"type_b",
           "first-order propagation (central differences, one standard uncertainty) "
           "of load_uncertainty, q_uncertainty_rel and alpha_uncertainty_deg (alpha "
           "and beta)"}};
}

Json counts_block(const Result& result) {
  const Counts& n = result.counts;
  return {{"runs", n.runs},
          {"runs_reduced", n.runs_reduced},
          {"runs_rejected", n.runs_rejected},
          {"samples_read", n.samples_read},
          {"samples_rejected", n.samples_rejected},
          {"points_reduced", n.points_reduced},
          {"points_rejected", n.points_rejected},
          {"diagnostics", result.diagnostics.size()}};
}

// One run's report: counts and its zero points, with the drift between first and last.
Json run_block(const campaign::Campaign& c, const RunReport& r) {
  Json zero_points = Json::array();
  for (const ZeroPoint& z : r.zeros) {
    zero_points.push_back({{"point", z.point},
                           {"first_line", z.first_line},
                           {"samples", z.samples},
                           {"time_s", z.time_s},
                           {"reading", channels_object(c, z.reading)}});
  }
  Json drift = nullptr;
  Json drift_rate = nullptr;
  if (r.zeros.size() >= 2) {
    const Vector6d d = r.zeros.back().reading - r.zeros.front().reading;
    drift = channels_object(c, d);
    const double dt = r.zeros.back().time_s - r.zeros.front().time_s;
    if (dt > 0.0) {
      drift_rate = channels_object(c, d / dt);
    }
  }
  Json run = {{"id", r.id},
              {"kind", std::string(campaign::to_string(r.kind))},
              {"configuration", r.configuration},
              {"file", r.file},
              {"status", r.status == RunStatus::kReduced ? "reduced" : "rejected"}};
  if (r.status == RunStatus::kRejected) {
    run["reason"] = r.reason;
  }
  run["samples_read"] = r.samples_read;
  run["samples_rejected"] = r.samples_rejected;
  run["points_reduced"] = r.points_reduced;
  run["points_rejected"] = r.points_rejected;
  run["zero"] = {{"points", zero_points}, {"drift", drift}, {"drift_per_s", drift_rate}};
  return run;
}

// {rule: count} of the rejections and of the notices, apart (a rejection count is of
// samples, points or runs dropped; a notice drops nothing).
void rule_counts(const Result& result, Json& j) {
  std::map<std::string, std::size_t> by_rule;
  for (const auto& d : result.diagnostics) {
    ++by_rule[d.rule];
  }
  Json rejections = Json::object();
  Json notices = Json::object();
  for (const auto& [rule, count] : by_rule) {
    (is_notice_rule(rule) ? notices : rejections)[rule] = count;
  }
  j["rejections_by_rule"] = rejections;
  j["notices_by_rule"] = notices;
}

}  // namespace

Json reduction_json(const campaign::Campaign& c, const Result& result, const Options& options) {
  Json j = Json::object();
  j["campaign"] = campaign_block(c);
  j["provenance"] = {{"tool", std::string(kToolName)},
                     {"version", std::string(kToolVersion)},
                     {"command", "reduce"},
                     {"spec", std::string(campaign::kCampaignFormat)},
                     {"inputs", input_digests(c, result)},
                     {"settings", settings_block(c, options)}};
  j["counts"] = counts_block(result);
  j["status"] = result.ok ? "reduced" : "failed";
  j["message"] = result.message;
  Json runs = Json::array();
  for (const RunReport& r : result.runs) {
    runs.push_back(run_block(c, r));
  }
  j["runs"] = runs;
  rule_counts(result, j);
  Json diags = Json::array();
  for (const auto& d : result.diagnostics) {
    Json entry = diagnostic_json(d);
    entry["kind"] = is_notice_rule(d.rule) ? "notice" : "rejection";
    diags.push_back(entry);
  }
  j["diagnostics"] = diags;
  return j;
}

void write_outputs(const campaign::Campaign& campaign, const Result& result, const Options& options,
                   const std::filesystem::path& out_dir) {
  OutputSet out(out_dir, "reduce");
  out.stage(out_dir / "coefficients.csv", coefficients_csv(result));
  out.stage(out_dir / "reduction.json", dump_json(reduction_json(campaign, result, options)));
  out.commit();
}

}  // namespace sitfly::reduction
