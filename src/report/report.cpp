// Rendering of the HTML report (figures and tables); reading is in report_io.cpp.
#include "report/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "report/svg_plot.hpp"

namespace sitfly::report {
namespace {

constexpr int kCurvePoints = 181;  // samples of each fitted curve over its alpha range
constexpr int kHistogramBins = 12;

std::string esc(const std::string& s) {
  return xml_escape(s);
}

/// Human-facing number: 4 significant digits (tables), "-" when not defined (NaN).
std::string num(double x, int digits = 4) {
  return std::isnan(x) ? std::string("-") : format_double(x, digits);
}

/// A count as the tables show it (4 significant digits, as every number there).
std::string count(std::int64_t n) {
  return format_double(static_cast<double>(n), 4);
}

struct Page {
  std::string html;
  std::vector<std::pair<std::string, std::string>> figures;

  void figure(const std::string& id, const Plot& plot, const std::string& caption) {
    std::string svg = plot.svg();
    html += fmt::format("<figure id=\"{}-figure\">\n{}<figcaption>{}</figcaption>\n</figure>\n", id,
                        svg, esc(caption));
    figures.emplace_back(id, std::move(svg));
  }
};

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows,
                  const std::vector<std::string>& row_classes = {}) {
  std::string o = "<table>\n<thead><tr>";
  for (const auto& h : header) {
    o += "<th>" + esc(h) + "</th>";
  }
  o += "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool cls = i < row_classes.size() && !row_classes[i].empty();
    o += cls ? "<tr class=\"" + row_classes[i] + "\">" : std::string("<tr>");
    for (const auto& c : rows[i]) {
      o += "<td>" + esc(c) + "</td>";
    }
    o += "</tr>\n";
  }
  o += "</tbody>\n</table>\n";
  return o;
}

bool has_points(const ReportData& data) {
  return std::any_of(data.configurations.begin(), data.configurations.end(),
                     [](const ConfigurationReport& c) { return !c.points.empty(); });
}

/// What a coefficient figure's caption says when it has no tunnel point to draw.
std::string points_missing(const ReportData& data) {
  return has_points(data) ? ""
                          : " No reduced tunnel points: their coefficients.csv was not found "
                            "(sitfly report --reduction DIR).";
}

/// Cx, Cz or Cm vs alpha for every configuration (paper figs. 8-10).
void coefficient_figure(Page& page, const ReportData& data, aero::Coefficient c,
                        const std::string& id, const std::string& what) {
  const std::string cname(aero::name(c));
  Plot plot({.title = cname + " vs approach angle",
             .x_label = "approach angle alpha (deg)",
             .y_label = cname + " (-)",
             .id = id});
  int k = 0;
  for (const auto& cfg : data.configurations) {
    const std::string col = color(k++);
    if (cfg.model && cfg.model->has(c)) {
      const auto& cm = cfg.model->coefficients.at(c);
      std::vector<double> a, v, lo, hi;
      for (int i = 0; i < kCurvePoints; ++i) {
        const double alpha =
            cm.alpha_min_rad + (cm.alpha_max_rad - cm.alpha_min_rad) * i / (kCurvePoints - 1);
        const double y = cfg.model->value(c, alpha);
        const double u = cfg.model->standard_uncertainty(c, alpha);
        a.push_back(rad_to_deg(alpha));
        v.push_back(y);
        lo.push_back(y - u);
        hi.push_back(y + u);
      }
      plot.band("", a, lo, hi, col);
      plot.line(cfg.id + " fit (" + cm.structure.label() + ")", a, v, col);
    }
    std::vector<double> a, v, u;
    for (const auto& p : cfg.points) {
      a.push_back(p.alpha_deg);
      v.push_back(p.C[c]);
      u.push_back(p.u[c]);
    }
    if (!a.empty()) {
      plot.points(cfg.id + " tunnel", a, v, u, col);
    }
  }
  page.figure(id, plot,
              what + " vs approach angle: " +
                  (has_points(data) ? "reduced tunnel points (error bars: combined standard "
                                      "uncertainty), "
                                    : "") +
                  "identified curve and its 1-sigma band." + points_missing(data));
}

void polar_figure(Page& page, const ReportData& data) {
  Plot plot({.title = "Polar Cz vs Cx",
             .x_label = "drag coefficient Cx (-)",
             .y_label = "lift coefficient Cz (-)",
             .id = "fig-polar"});
  int k = 0;
  for (const auto& cfg : data.configurations) {
    const std::string col = color(k++);
    if (cfg.model && cfg.model->has(aero::Coefficient::Cx) &&
        cfg.model->has(aero::Coefficient::Cz)) {
      const auto [lo, hi] = cfg.model->alpha_range_rad();
      std::vector<double> x, y;
      for (int i = 0; i < kCurvePoints; ++i) {
        const auto co = cfg.model->evaluate(lo + (hi - lo) * i / (kCurvePoints - 1));
        x.push_back(co.C[aero::Coefficient::Cx]);
        y.push_back(co.C[aero::Coefficient::Cz]);
      }
      plot.line(cfg.id + " fit", x, y, col);
    }
    std::vector<double> x, y;
    for (const auto& p : cfg.points) {
      x.push_back(p.C[aero::Coefficient::Cx]);
      y.push_back(p.C[aero::Coefficient::Cz]);
    }
    if (!x.empty()) {
      plot.points(cfg.id + " tunnel", x, y, {}, col);
    }
  }
  page.figure(
      "fig-polar", plot,
      "Polar: lift coefficient against drag coefficient (paper fig. 11)." + points_missing(data));
}

void parameters_section(Page& page, const ConfigurationReport& cfg) {
  if (!cfg.model) {
    page.html += "<p>No identified model.</p>\n";
    return;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [c, cm] : cfg.model->coefficients) {
    for (Eigen::Index i = 0; i < cm.parameters.size(); ++i) {
      const double var = i < cm.covariance.rows() ? cm.covariance(i, i) : 0.0;
      rows.push_back({std::string(aero::name(c)), cm.structure.label(),
                      static_cast<std::size_t>(i) < cm.parameter_names.size()
                          ? cm.parameter_names[static_cast<std::size_t>(i)]
                          : fmt::format("p{}", i),
                      format_double(cm.parameters(i), 6),
                      format_double(std::sqrt(std::max(var, 0.0)), 3),
                      fmt::format("[{}, {}]", format_double(rad_to_deg(cm.alpha_min_rad), 4),
                                  format_double(rad_to_deg(cm.alpha_max_rad), 4))});
    }
  }
  page.html += "<h3>Identified parameters</h3>\n";
  page.html += table(
      {"coefficient", "structure", "parameter", "value", "std. deviation", "alpha range (deg)"},
      rows);
  const auto& t = cfg.model->trim;
  page.html += "<h3>Trim about the moment reference centre (identification)</h3>\n";
  page.html += table({"found", "alpha (deg)", "u(alpha) (deg)", "dCm/dalpha (1/rad)", "statement"},
                     {{t.found ? "yes" : "no", format_double(rad_to_deg(t.alpha_rad), 4),
                       format_double(rad_to_deg(t.u_alpha_rad), 3),
                       format_double(t.dCm_dalpha_per_rad, 4), t.statement}});
}

void validation_section(Page& page, const ConfigurationReport& cfg) {
  const Validation& v = *cfg.validation;
  const Validation::QuasiSteady& qs = v.quasi_steady;
  page.html += "<h3>Quasi-steady prediction (trim about the centre of mass)</h3>\n";
  page.html +=
      table({"trim alpha (deg)", "dCm/dalpha (1/rad)", "Cx", "Cz", "C_R", "L/D",
             "glide angle (deg)", "fall time at v_t (s)", "drift at v_t (m)",
             "fall time from rest (s)", "drift from rest (m)"},
            {{num(qs.trim_alpha_deg), num(qs.dCm_dalpha_per_rad), num(qs.Cx), num(qs.Cz),
              num(qs.C_R), num(qs.lift_to_drag), num(qs.glide_angle_deg), num(qs.fall_time_s),
              num(qs.drift_m), num(qs.point_mass_fall_time_s), num(qs.point_mass_drift_m)}});
  const Validation::Simulation& sim = v.simulation;
  page.html += "<p>Full 6-DOF (estimated lateral derivatives): fall time " + num(sim.fall_time_s) +
               " s, drift " + num(sim.drift_m) + " m. " + esc(sim.lateral_divergence) + "</p>\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> classes;
  for (const auto& c : v.checks) {
    rows.push_back({c.name, c.unit, num(c.identified, 5), num(c.simulated, 5), num(c.deviation, 3),
                    c.tolerance_kind == "relative"
                        ? fmt::format("{} %", format_double(100.0 * c.tolerance, 3))
                        : num(c.tolerance, 3) + " " + c.unit,
                    c.pass ? "pass" : "FAIL"});
    classes.emplace_back(c.pass ? "pass" : "fail");
  }
  page.html += fmt::format(
      "<h3>Agreement: identified vs simulated (verdict: <span class=\"{}\">{}"
      "</span>)</h3>\n",
      v.verdict == "pass" ? "pass" : "fail", esc(v.verdict));
  page.html +=
      table({"check", "unit", "identified", "simulated", "deviation", "tolerance", "verdict"}, rows,
            classes);
  const Validation::Stability& st = v.stability;
  page.html += "<h3>Stability of the steady fall (linearised 6-DOF)</h3>\n";
  page.html += "<p>" + esc(st.statement) + "</p>\n";
  std::vector<std::vector<std::string>> modes;
  for (const auto& m : st.modes) {
    modes.push_back({num(m.re_per_s), num(m.im_radps), num(m.period_s), num(m.time_to_half_s),
                     num(m.time_to_double_s), m.kind});
  }
  page.html += table(
      {"Re (1/s)", "Im (rad/s)", "period (s)", "time to half (s)", "time to double (s)", "mode"},
      modes);
}

void trajectory_figures(Page& page, const ConfigurationReport& cfg) {
  const Trajectory& tr = *cfg.trajectory;
  const std::string base = "fig-" + cfg.id;
  {
    Plot p({.title = "Configuration " + cfg.id + ": body angles",
            .x_label = "time t (s)",
            .y_label = "angle (deg)",
            .id = base + "-body-angle"});
    p.line("pitch angle theta", tr.t_s, tr.theta_deg, color(0));
    p.line("angle of attack alpha", tr.t_s, tr.alpha_deg, color(1), true);
    page.figure(base + "-body-angle", p, "Body angle and angle of attack vs time (paper fig. 14).");
  }
  {
    std::vector<double> horizontal;
    for (std::size_t i = 0; i < tr.north_m.size(); ++i) {
      horizontal.push_back(std::hypot(tr.north_m[i], tr.east_m[i]));
    }
    Plot p({.title = "Configuration " + cfg.id + ": trajectory",
            .x_label = "horizontal distance from the drop point (m)",
            .y_label = "altitude h (m)",
            .height_px = 480.0,
            .id = base + "-trajectory"});
    p.line("6-DOF", horizontal, tr.altitude_m, color(0));
    page.figure(base + "-trajectory", p,
                "Trajectory: altitude vs horizontal drift (paper fig. 15).");
  }
  {
    Plot p({.title = "Configuration " + cfg.id + ": body-axis velocities",
            .x_label = "time t (s)",
            .y_label = "velocity (m/s)",
            .id = base + "-velocity"});
    p.line("U (along x_B)", tr.t_s, tr.U_mps, color(0));
    p.line("W (along z_B)", tr.t_s, tr.W_mps, color(1));
    page.figure(base + "-velocity", p, "Body-axis velocities U(t) and W(t) (paper fig. 16).");
  }
  {
    Plot p({.title = "Configuration " + cfg.id + ": speed vs altitude",
            .x_label = "altitude h (m)",
            .y_label = "airspeed (m/s)",
            .y_from_zero = true,
            .id = base + "-speed"});
    p.line("6-DOF", tr.altitude_m, tr.airspeed_mps, color(0));
    if (cfg.validation) {
      std::vector<double> h, vt;
      for (const auto& row : cfg.validation->quasi_steady.table) {
        h.push_back(row.altitude_m);
        vt.push_back(row.v_t_mps);
      }
      p.points("quasi-steady v_t(h)", h, vt, {}, color(1));
    }
    page.figure(base + "-speed", p,
                "Speed vs altitude: 6-DOF against the quasi-steady terminal velocity "
                "v_t(h) = sqrt(2 m g / (rho(h) S C_R)).");
  }
}

void montecarlo_section(Page& page, const ConfigurationReport& cfg) {
  const MonteCarloSummary& mc = *cfg.montecarlo;
  const std::string& inputs = mc.inputs;
  page.html += fmt::format("<h3>Monte Carlo ({} draws of {}, seed {})</h3>\n", count(mc.draws),
                           esc(inputs), mc.seed);  // the seed exactly
  if (mc.spreads) {
    const MonteCarloSummary::Spreads& s = *mc.spreads;
    page.html += fmt::format(
        "<p>Jumper-level inputs drawn jointly with the fit covariance, one sigma: exit mass {} "
        "kg, stature {} m, each joint angle of the pose {} deg, model-to-full-scale factor on "
        "the coefficients lognormal with sigma(ln f) = {}, temperature offset from US 1976 {} "
        "K; {}. Sources: docs/validation.md.</p>\n",
        num(s.mass_kg), num(s.stature_m), num(s.neck_flexion_deg), num(s.scale_log),
        num(s.temperature_K),
        inputs.find("wind") == std::string::npos
            ? "no wind inputs (calm air)"
            : fmt::format("wind profile scaled (sigma(ln k) = {}) and turned ({} deg)",
                          num(s.wind_scale_log), num(s.wind_direction_deg)));
  }
  const bool beside = cfg.montecarlo_fit.has_value();
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mc.metrics) {
    std::vector<std::string> row = {m.name,     m.unit,      num(m.mean),
                                    num(m.std), num(m.p2_5), num(m.p97_5)};
    if (beside) {
      const MonteCarloSummary::Metric* f = cfg.montecarlo_fit->metric(m.column);
      for (const double MonteCarloSummary::Metric::*k :
           {&MonteCarloSummary::Metric::mean, &MonteCarloSummary::Metric::std,
            &MonteCarloSummary::Metric::p2_5, &MonteCarloSummary::Metric::p97_5}) {
        row.push_back(f != nullptr ? num(f->*k) : "-");
      }
    }
    row.push_back(count(m.count));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header = {"quantity",       "unit",  "mean",
                                     "std. deviation", "2.5 %", "97.5 %"};
  if (beside) {
    page.html += fmt::format(
        "<p>Left: {} ({} draws); right: the tunnel fit's covariance alone ({} draws, same "
        "seed).</p>\n",
        esc(inputs), count(mc.draws), count(cfg.montecarlo_fit->draws));
    for (const char* h : {"fit only: mean", "std. deviation", "2.5 %", "97.5 %"}) {
      header.emplace_back(h);
    }
  }
  header.emplace_back("draws");
  page.html += table(header, rows);
  if (mc.variance_shares) {
    const MonteCarloSummary::VarianceShares& vs = *mc.variance_shares;
    page.html += fmt::format(
        "<p>Share of the variance of each output by input: first-order Sobol index S (the "
        "share the input explains alone; Saltelli et al. 2010 estimator) with its standard "
        "error, and the total index ST (with interactions; Jansen 1999), from samples A, B "
        "and A_B^(i) of {} jumpers ({} more flights).</p>\n",
        count(vs.base_draws), count(vs.runs));
    std::vector<std::string> sh = {"quantity"};
    std::vector<std::vector<std::string>> srows;
    bool first = true;
    for (const auto& m : vs.metrics) {
      std::vector<std::string> row = {m.name};
      for (const auto& v : m.shares) {
        if (first) {
          sh.push_back(v.input + ": S (ST)");
        }
        row.push_back(fmt::format("{} ± {} ({})", num(v.first_order, 2), num(v.first_order_se, 1),
                                  num(v.total, 2)));
      }
      first = false;
      srows.push_back(std::move(row));
    }
    page.html += table(sh, srows);
  }
  if (!cfg.montecarlo_draws) {
    return;
  }
  const CsvTable& t = *cfg.montecarlo_draws;
  int k = 0;
  for (const auto& m : mc.metrics) {
    const std::string& column = m.column;
    const auto col = t.column(column);
    if (!col) {
      continue;
    }
    std::vector<double> values;
    for (const auto& row : t.rows) {
      if (const auto v = parse_double(row.fields[*col])) {
        values.push_back(*v);
      }
    }
    const Histogram h = make_histogram(values, kHistogramBins);
    const std::string id = "fig-" + cfg.id + "-mc-" + column;
    const std::string label = m.name + " (" + m.unit + ")";
    Plot p({.title = "Configuration " + cfg.id + ": " + m.name,
            .x_label = label,
            .y_label = "draws (-)",
            .id = id});
    p.histogram("draws", h.edges, h.counts, color(k++));
    if (!std::isnan(m.mean)) {
      p.vline("mean", m.mean, color(6), false);
    }
    if (!std::isnan(m.p2_5) && !std::isnan(m.p97_5)) {
      p.vline("2.5-97.5 %", m.p2_5, color(1));
      p.vline("", m.p97_5, color(1));
    }
    page.figure(id, p, "Monte Carlo histogram of " + label + ".");
  }
}

/// What the figures of one jump log share: its ids and its event times.
struct LogContext {
  const LogReport& log;
  const JumpSummary& j;
  std::string id;  ///< "log-<k>"
  double t_exit, t_deploy, t_land;
  const std::optional<JumpSummary::Identified>& fit;
  const std::optional<JumpSummary::Comparison>& cmp;
  std::string unit;  ///< of the drag area

  LogContext(const LogReport& l, int k)
      : log(l),
        j(l.jump),
        id(fmt::format("log-{}", k)),
        t_exit(j.exit ? j.exit->t_s : kNaN),
        t_deploy(j.deployment ? j.deployment->t_s : kNaN),
        t_land(j.landing ? j.landing->t_s : kNaN),
        fit(j.identified),
        cmp(j.comparison),
        unit(l.per_kg ? "m^2/kg" : "m^2") {}
  /// The usable samples of the freefall (exit to deployment).
  bool in_freefall(std::size_t i) const {
    return log.usable[i] && log.t_s[i] >= t_exit && log.t_s[i] <= t_deploy;
  }
  /// Two of jump.csv's columns over the usable samples of the freefall.
  std::pair<std::vector<double>, std::vector<double>> freefall(const std::vector<double>& a,
                                                               const std::vector<double>& b) const {
    std::pair<std::vector<double>, std::vector<double>> out;
    for (std::size_t i = 0; i < log.t_s.size(); ++i) {
      if (in_freefall(i)) {
        out.first.push_back(a[i]);
        out.second.push_back(b[i]);
      }
    }
    return out;
  }
};

/// Vertical speed vs altitude: the log, and with --model the tunnel model flown from the
/// exit, its quasi-steady speed and the 6-DOF at the matching mass (comparison.csv).
void log_vertical_speed_figure(Page& page, const LogContext& x) {
  const LogReport& log = x.log;
  const auto& cmp = x.cmp;
  const std::string id_v = "fig-" + x.id + "-vertical-speed";
  Plot v({.title = "Vertical speed vs altitude",
          .x_label = "vertical speed v_D (m/s)",
          .y_label = "altitude hMSL (m)",
          .id = id_v});
  if (!log.comparison.empty()) {
    std::vector<std::vector<double>> col(5);
    for (const auto& row : log.comparison) {
      for (std::size_t c = 0; c < 5; ++c) {
        col[c].push_back(row[c]);
      }
    }
    v.line("log", col[1], col[0], color(0));
    v.line(fmt::format("tunnel model {}, 6-DOF from the exit at {} kg",
                       cmp ? cmp->configuration : std::string("-"), num(cmp ? cmp->mass_kg : kNaN)),
           col[2], col[0], color(1));
    v.line("quasi-steady v_t cos gamma", col[3], col[0], color(2), true);
    if (cmp && !std::isnan(cmp->matching_mass_kg)) {
      v.line(fmt::format("6-DOF at the matching mass {} kg", num(cmp->matching_mass_kg)), col[4],
             col[0], color(3));
    }
  } else {
    const auto [h, vd] = x.freefall(log.altitude_m, log.v_down_mps);
    v.line("log", vd, h, color(0));
  }
  page.figure(id_v, v,
              log.comparison.empty()
                  ? "Vertical speed vs altitude in freefall, from the log."
                  : "Vertical speed vs altitude from the exit to the deployment: the log, the "
                    "tunnel-identified jumper flown by the 6-DOF from the log's exit through the "
                    "identified wind, its quasi-steady speed, and the 6-DOF at the exit mass "
                    "that matches the steady speeds (comparison.csv).");
}

/// The flight phases of the freefall (jump.json's phases) as named spans on a figure of
/// time.
void phase_spans(Plot& plot, const JumpSummary& j) {
  static const std::array<const char*, 5> kKinds = {"exit", "exit_transient", "steady",
                                                    "transition", "track_off"};
  for (const auto& phase : j.phases) {
    const auto at = std::find(kKinds.begin(), kKinds.end(), phase.kind);
    plot.span(phase.kind, phase.t_start_s, phase.t_end_s,
              color(static_cast<int>(at - kKinds.begin()) + 1));
  }
}

/// The drag-area caption's words on the phases.
std::string phases_caption(const JumpSummary& j) {
  if (j.phases.empty()) {
    return ", no flight phases (" + j.phases_statement + ")";
  }
  return ", and the flight phases found shaded and named (" + j.phases_statement + ")";
}

/// Drag area vs time over the freefall, with the flight phases shaded and named.
void log_drag_area_figure(Page& page, const LogContext& x) {
  const LogReport& log = x.log;
  const auto& fit = x.fit;
  const auto& cmp = x.cmp;
  const std::string& unit = x.unit;
  const double t_exit = x.t_exit;
  const double t_deploy = x.t_deploy;
  const std::string id_d = "fig-" + x.id + "-drag-area";
  const double cd_fit = fit ? fit->drag_area : kNaN;
  const double u_fit = fit ? fit->u_drag_area : kNaN;
  Plot::Options dopt{
      .title = "Drag area vs time",
      .x_label = "time since the log's first row t (s)",
      .y_label =
          std::string(log.per_kg ? "drag area per kg CdS/m (" : "drag area CdS (") + unit + ")",
      .id = id_d};
  if (std::isfinite(cd_fit)) {
    dopt.y_min = 0.0;  // the per-sample values near the exit (low speed) are noise
    dopt.y_max = 3.0 * cd_fit;
  }
  Plot d(dopt);
  phase_spans(d, x.j);
  const auto [t, cd] = x.freefall(log.t_s, log.drag_area_m2);
  d.line("per sample (smoothed accelerations)", t, cd, color(0));
  if (std::isfinite(cd_fit)) {
    const std::vector<double> span = {fit->t_start_s, fit->t_end_s};
    d.band("", span, {cd_fit - u_fit, cd_fit - u_fit}, {cd_fit + u_fit, cd_fit + u_fit}, color(1));
    d.line("identified (fit window, 1-sigma band)", span, {cd_fit, cd_fit}, color(1));
  }
  if (cmp && !log.per_kg) {
    const double tunnel = cmp->tunnel_drag_area_m2;
    d.line("tunnel Cx S at trim", {t_exit, t_deploy}, {tunnel, tunnel}, color(2), true);
  }
  page.figure(
      id_d, d,
      "Drag area vs time in freefall: per sample from the smoothed GNSS accelerations, "
      "the output-error fit's mean over its window with its 1-sigma band" +
          phases_caption(x.j) +
          std::string(cmp && !log.per_kg ? ", and the tunnel model's drag area at trim." : "."));
}

/// The ground track from the exit with the identified wind at its knots.
void log_ground_track_figure(Page& page, const LogContext& x) {
  const LogReport& log = x.log;
  const auto& fit = x.fit;
  const double t_exit = x.t_exit;
  const double t_deploy = x.t_deploy;
  const double t_land = x.t_land;
  const std::string id_g = "fig-" + x.id + "-ground-track";
  Plot g({.title = "Ground track and wind",
          .x_label = "east (m)",
          .y_label = "north (m)",
          .equal_aspect = true,
          .id = id_g});
  const double t_end = std::isfinite(t_land) ? t_land : log.t_s.back();
  std::vector<double> fe, fn, ce, cn;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (!log.usable[i] || log.t_s[i] < t_exit || log.t_s[i] > t_end) {
      continue;
    }
    (log.t_s[i] <= t_deploy ? fe : ce).push_back(log.east_m[i]);
    (log.t_s[i] <= t_deploy ? fn : cn).push_back(log.north_m[i]);
  }
  g.line("freefall", fe, fn, color(0));
  g.line("under canopy", ce, cn, color(4));
  constexpr double kWindArrow_s = 10.0;  // each wind vector drawn as 10 s of drift
  std::vector<double> we, wn;
  for (const auto& knot : fit ? fit->wind : std::vector<JumpSummary::WindKnot>{}) {
    const double h = knot.altitude_m;
    std::size_t best = log.t_s.size();
    for (std::size_t i = 0; i < log.t_s.size(); ++i) {
      if (x.in_freefall(i) && (best == log.t_s.size() || std::abs(log.altitude_m[i] - h) <
                                                             std::abs(log.altitude_m[best] - h))) {
        best = i;
      }
    }
    if (best == log.t_s.size()) {
      continue;
    }
    we.insert(we.end(),
              {log.east_m[best], log.east_m[best] + kWindArrow_s * knot.east_mps, std::nan("")});
    wn.insert(wn.end(),
              {log.north_m[best], log.north_m[best] + kWindArrow_s * knot.north_mps, std::nan("")});
  }
  if (!we.empty()) {
    g.line("identified wind at its knots (10 s of drift)", we, wn, color(5));
  }
  page.figure(id_g, g,
              "Ground track from the exit (north and east of the log's first usable sample), "
              "the identified wind at each knot drawn from the track point at its altitude as "
              "the drift of 10 s.");
}

/// A wind component against altitude as points with 1-sigma bars: the determined bands
/// of a circling profile. `north` picks the component.
void circling_points(Plot& plot, const JumpSummary::Circling& c, bool north, int colour) {
  std::vector<double> h, w, u;
  for (const auto& b : c.bands) {
    if (b.determined) {
      h.push_back(b.altitude_m);
      w.push_back(north ? b.north_mps : b.east_mps);
      u.push_back(north ? b.u_north_mps : b.u_east_mps);
    }
  }
  if (!h.empty()) {
    plot.points(c.flight + (north ? " north" : " east") + " (1-sigma)", h, w, u, color(colour));
  }
}

/// The wind against altitude: the climb's and the canopy's circling winds per band (points,
/// 1-sigma bars; the bands they did not determine shaded as spans), the freefall fit's
/// knots (lines, 1-sigma bands), north and east; and the table of every band.
void log_wind_figure(Page& page, const LogContext& x) {
  const std::string id_w = "fig-" + x.id + "-wind";
  Plot w({.title = "Wind vs altitude",
          .x_label = "altitude hMSL (m)",
          .y_label = "wind toward north / east (m/s)",
          .id = id_w});
  std::vector<std::vector<std::string>> rows;
  int k = 0;
  for (const auto& c : x.j.circling) {
    for (const auto& b : c.bands) {
      if (!b.determined) {
        w.span(c.flight + ": not determined", b.altitude_lo_m, b.altitude_hi_m, color(7));
      }
      rows.push_back({c.flight, num(b.altitude_lo_m) + "-" + num(b.altitude_hi_m),
                      b.determined ? "yes" : "no", num(b.north_mps), num(b.u_north_mps, 2),
                      num(b.east_mps), num(b.u_east_mps, 2)});
    }
    circling_points(w, c, true, 2 * k);
    circling_points(w, c, false, 2 * k + 1);
    ++k;
  }
  if (x.fit && !x.fit->wind.empty()) {
    for (const bool north : {true, false}) {
      std::vector<double> h, v, lo, hi;
      for (const auto& knot : x.fit->wind) {
        const double value = north ? knot.north_mps : knot.east_mps;
        const double u = north ? knot.u_north_mps : knot.u_east_mps;
        h.push_back(knot.altitude_m);
        v.push_back(value);
        lo.push_back(value - u);
        hi.push_back(value + u);
      }
      const int colour = north ? 4 : 5;
      w.band("", h, lo, hi, color(colour));
      w.line(std::string("freefall fit ") + (north ? "north" : "east") + " (1-sigma band)", h, v,
             color(colour), !north);
    }
  }
  page.figure(id_w, w,
              "Wind against altitude, north and east components: the climb's and the canopy's "
              "circling winds per altitude band with their 1-sigma bars (the bands they did not "
              "determine shaded and named), and the freefall fit's wind at its knots with its "
              "1-sigma band (a knot held at the circling wind carries that wind's u).");
  if (!rows.empty()) {
    page.html += table({"circling wind", "band (m)", "determined", "north (m/s)", "u (m/s)",
                        "east (m/s)", "u (m/s)"},
                       rows);
  }
}

/// The tables of the fit and of the tunnel comparison.
void log_tables(Page& page, const LogContext& x) {
  const auto& fit = x.fit;
  const auto& cmp = x.cmp;
  const std::string& unit = x.unit;
  const double cd_fit = fit ? fit->drag_area : kNaN;
  const double u_fit = fit ? fit->u_drag_area : kNaN;
  if (fit) {
    page.html +=
        table({"identified", "value", "u"},
              {{"drag area (" + unit + ")", format_double(cd_fit, 4), format_double(u_fit, 2)},
               {"sea-level terminal speed (m/s)", num(fit->sea_level_terminal_speed_mps), ""},
               {"chi2/dof", num(fit->chi2_per_dof), ""},
               {"residual check", fit->residual_check, ""}});
  }
  if (cmp) {
    page.html += table({"tunnel model vs flight", "value", "u"},
                       {{"flight/tunnel drag-area ratio", num(cmp->drag_area_ratio),
                         num(cmp->u_drag_area_ratio, 2)},
                        {"steady sea-level vertical speed, flight (m/s)", num(cmp->flight_mps),
                         num(cmp->u_flight_mps, 2)},
                        {"steady sea-level vertical speed, tunnel (m/s)", num(cmp->tunnel_mps),
                         num(cmp->u_tunnel_mps, 2)},
                        {"exit mass that matches (kg)", num(cmp->matching_mass_kg),
                         num(cmp->u_matching_mass_kg, 2)},
                        {"6-DOF vs log, vertical speed rms (m/s)",
                         num(cmp->rms_vertical_speed_difference_mps), ""}});
    page.html += "<p>" + esc(cmp->statement) + "</p>\n";
  }
}

/// The page of one jump log (`sitfly log` outputs, docs/jumplog.md): vertical speed vs
/// altitude (the log, the tunnel model flown from its exit, the quasi-steady speed), drag
/// area vs time with the flight phases, the ground track with the identified wind, the
/// wind against altitude, and the tables of jump.json.
void log_section(Page& page, const LogReport& log, int k) {
  const LogContext x(log, k);
  const JumpSummary& j = log.jump;
  page.html += fmt::format("<h2 id=\"{}\">Jump log {}</h2>\n", x.id, esc(log.dir));
  page.html += "<p>" + esc(j.log_file) + ": " + esc(j.statement) + "</p>\n";
  if (!j.jump) {
    page.html += "<p>No jump in this log: no figures.</p>\n";
    return;
  }
  std::vector<std::vector<std::string>> events;
  for (const auto& [e, ev] : {std::pair{"exit", &j.exit}, std::pair{"deployment", &j.deployment},
                              std::pair{"landing", &j.landing}}) {
    events.push_back({e, num(*ev ? (*ev)->t_s : kNaN, 5), num(*ev ? (*ev)->altitude_m : kNaN)});
  }
  page.html += table({"event", "t (s)", "altitude hMSL (m)"}, events);
  log_vertical_speed_figure(page, x);
  log_drag_area_figure(page, x);
  log_ground_track_figure(page, x);
  log_wind_figure(page, x);
  log_tables(page, x);
}

/// The page of one `sitfly log` run over several jumps (winds.json): their winds against
/// altitude on one figure with 1-sigma bands, each pair's difference with its 1-sigma band
/// u_d = sqrt(u_1^2 + u_2^2) (winds.json; GUM eq. 10), and the pairs' table.
void winds_section(Page& page, const WindsReport& r, int k) {
  const WindsComparison& c = r.winds;
  const std::string id = fmt::format("winds-{}", k);
  page.html +=
      fmt::format("<h2 id=\"{}\">Winds of {} jumps {}</h2>\n", id, c.jumps.size(), esc(r.dir));
  // One series per jump (or pair) and component; NaN where not determined breaks the line.
  const auto draw = [&](Plot& plot, bool differences, std::size_t n, const std::string& label) {
    for (std::size_t m = 0; m < n; ++m) {
      for (const bool north : {true, false}) {
        std::vector<double> h, v, lo, hi;
        for (const auto& row : c.rows) {
          const auto& w = differences ? row.differences[m] : row.winds[m];
          const double value = !w ? kNaN : north ? w->north_mps : w->east_mps;
          const double u = !w ? kNaN : north ? w->u_north_mps : w->u_east_mps;
          h.push_back(row.altitude_m);
          v.push_back(value);
          lo.push_back(value - u);
          hi.push_back(value + u);
        }
        const int colour = static_cast<int>(m % 4) * 2 + (north ? 0 : 1);
        plot.band("", h, lo, hi, color(colour));
        plot.line(fmt::format(fmt::runtime(label), m + 1, m + 2) + (north ? " north" : " east"), h,
                  v, color(colour), !north);
      }
    }
  };
  const std::string id_w = "fig-" + id + "-winds";
  Plot w({.title = fmt::format("Winds of {} jumps vs altitude", c.jumps.size()),
          .x_label = "altitude hMSL (m)",
          .y_label = "wind toward north / east (m/s)",
          .id = id_w});
  draw(w, false, c.jumps.size(), "jump {}");
  page.figure(id_w, w,
              "The jumps' winds against altitude (winds.json: the circling winds where they "
              "determine it, else the freefall fit's knots), north and east, each with its "
              "1-sigma band; gaps where neither determines the wind.");
  const std::string id_d = "fig-" + id + "-differences";
  Plot d({.title = "Wind differences of consecutive jumps",
          .x_label = "altitude hMSL (m)",
          .y_label = "difference of the wind (m/s)",
          .id = id_d});
  draw(d, true, c.pairs.size(), "jump {1} - jump {0}");
  page.figure(id_d, d,
              "Each pair of consecutive jumps (in time order): the difference of their winds "
              "against altitude, north and east, with its 1-sigma band.");
  std::vector<std::vector<std::string>> jumps;
  for (std::size_t m = 0; m < c.jumps.size(); ++m) {
    jumps.push_back({fmt::format("{}", m + 1), c.jumps[m], c.exit_time_utc[m]});
  }
  page.html += table({"jump", "log", "exit (UTC)"}, jumps);
  std::vector<std::vector<std::string>> pairs;
  for (std::size_t m = 0; m < c.pairs.size(); ++m) {
    const auto& p = c.pairs[m];
    pairs.push_back({fmt::format("{} - {}", m + 2, m + 1), num(p.hours_apart),
                     fmt::format("{}", p.altitudes_compared), num(p.rms_difference_mps),
                     num(p.rms_z)});
  }
  page.html += table(
      {"pair", "hours apart", "altitudes compared", "rms |difference| (m/s)", "rms z"}, pairs);
}

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:2px solid #0072B2;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.5em 0 1em;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}th{background:#eef3f8}
td:first-child,th:first-child{text-align:left}
tr.fail td,span.fail{color:#b00020;font-weight:bold}tr.pass td:last-child,span.pass{color:#007a3d;font-weight:bold}
figure{margin:1em 0;display:inline-block;vertical-align:top}figcaption{font-size:.85em;color:#555;max-width:640px}
nav a{margin-right:1em})";

}  // namespace

RenderedReport render_report(const ReportData& data) {
  Page page;
  page.html +=
      "<!DOCTYPE html>\n<html lang=\"en\" xmlns=\"http://www.w3.org/1999/xhtml\">\n<head>\n"
      "<meta charset=\"utf-8\"/>\n";
  page.html += "<title>sitfly report: " + esc(data.campaign) + "</title>\n";
  page.html += std::string("<style>\n") + kStyle + "\n</style>\n</head>\n<body>\n";
  page.html += "<h1>sitfly report: campaign " + esc(data.campaign) + "</h1>\n";
  page.html += "<p>" + esc(data.description) + "</p>\n";
  page.html += fmt::format("<p>Generated by {} {}.</p>\n", kToolName, kToolVersion);
  page.html += "<nav><a href=\"#coefficients\">Coefficients</a>";
  for (const auto& cfg : data.configurations) {
    page.html += fmt::format("<a href=\"#configuration-{0}\">Configuration {0}</a>", esc(cfg.id));
  }
  for (std::size_t k = 0; k < data.logs.size(); ++k) {
    page.html += fmt::format("<a href=\"#log-{}\">Jump log {}</a>", k + 1, k + 1);
  }
  for (std::size_t k = 0; k < data.winds.size(); ++k) {
    page.html += fmt::format("<a href=\"#winds-{}\">Winds {}</a>", k + 1, k + 1);
  }
  page.html += "<a href=\"#provenance\">Provenance</a></nav>\n";
  if (!data.missing.empty()) {
    page.html += "<p>Not shown, their inputs were not found:</p>\n<ul class=\"missing\">\n";
    for (const auto& m : data.missing) {
      page.html += "<li>" + esc(m) + "</li>\n";
    }
    page.html += "</ul>\n";
  }

  page.html += "<h2 id=\"coefficients\">Aerodynamic coefficients</h2>\n";
  coefficient_figure(page, data, aero::Coefficient::Cx, "fig-cx",
                     "Drag coefficient Cx (paper fig. 8)");
  coefficient_figure(page, data, aero::Coefficient::Cz, "fig-cz",
                     "Lift coefficient Cz (paper fig. 9)");
  coefficient_figure(
      page, data, aero::Coefficient::Cm, "fig-cm",
      "Pitching-moment coefficient Cm about the moment reference centre (paper fig. 10)");
  polar_figure(page, data);

  for (const auto& cfg : data.configurations) {
    page.html += fmt::format("<h2 id=\"configuration-{0}\">Configuration {0}</h2>\n", esc(cfg.id));
    page.html += "<p>" + esc(cfg.description) +
                 (cfg.pose.empty() ? "" : " (pose " + esc(cfg.pose) + ")") + "</p>\n";
    parameters_section(page, cfg);
    if (cfg.validation) {
      validation_section(page, cfg);
    } else {
      page.html += "<p>Not validated by simulation.</p>\n";
    }
    if (cfg.trajectory) {
      trajectory_figures(page, cfg);
    }
    if (cfg.montecarlo) {
      montecarlo_section(page, cfg);
    }
  }
  for (std::size_t k = 0; k < data.logs.size(); ++k) {
    log_section(page, data.logs[k], static_cast<int>(k) + 1);
  }
  for (std::size_t k = 0; k < data.winds.size(); ++k) {
    winds_section(page, data.winds[k], static_cast<int>(k) + 1);
  }
  page.html += "<h2 id=\"provenance\">Provenance</h2>\n<pre>" + esc(data.provenance.dump(2)) +
               "</pre>\n</body>\n</html>\n";
  return {std::move(page.html), std::move(page.figures)};
}

std::vector<std::string> ReportData::figure_ids() const {
  std::vector<std::string> ids;
  for (const auto& f : render_report(*this).figures) {
    ids.push_back(f.first);
  }
  return ids;
}

}  // namespace sitfly::report
