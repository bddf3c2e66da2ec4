#include "simulation/identified_aero.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::simulation {
namespace {

constexpr int kMaxBlended = 8;

std::string label(const aero::Model& m) {
  return fmt::format("model {}/{}", m.campaign, m.configuration);
}

// Body z-force coefficient of the wind-axis drag and lift at beta = 0: Z = -D sin a - L cos a.
double body_z_coefficient(const aero::Model& m, double a) {
  return -m.value(aero::Coefficient::Cx, a) * std::sin(a) -
         m.value(aero::Coefficient::Cz, a) * std::cos(a);
}

Json derivatives_json(const Derivatives& d) {
  return Json{{"Cy_beta", d.Cy_beta}, {"Cl_beta", d.Cl_beta}, {"Cn_beta", d.Cn_beta},
              {"Clp", d.Clp},         {"Clr", d.Clr},         {"Cmq", d.Cmq},
              {"Cnp", d.Cnp},         {"Cnr", d.Cnr}};
}

}  // namespace

Derivatives IdentifiedAero::default_derivatives(const aero::Model& model, double alpha_rad,
                                                double pitch_extent_over_L, double span_over_L) {
  const auto [lo, hi] = model.alpha_range_rad();
  const double da = 1e-4;
  const double a1 = std::max(lo, alpha_rad - da);
  const double a2 = std::min(hi, alpha_rad + da);
  Derivatives d;
  if (!(a2 > a1)) {
    return d;
  }
  const double dCZb = (body_z_coefficient(model, a2) - body_z_coefficient(model, a1)) / (a2 - a1);
  const double dCm =
      (model.value(aero::Coefficient::Cm, a2) - model.value(aero::Coefficient::Cm, a1)) / (a2 - a1);
  // Axisymmetric analogy (header): sideslip ~ incidence after a 90 deg roll about x.
  d.Cy_beta = dCZb + model.value(aero::Coefficient::Cx, alpha_rad);
  d.Cn_beta = -dCm;
  d.Cl_beta = 0.0;
  // Strip estimate (header): Cmq = Cnr = -CN_a (l/L)^2 / 6, Clp = -CN_a (b/L)^2 / 6.
  const double cn_a = std::abs(dCZb);
  d.Cmq = -cn_a * pitch_extent_over_L * pitch_extent_over_L / 6.0;
  d.Cnr = d.Cmq;
  d.Clp = -cn_a * span_over_L * span_over_L / 6.0;
  d.Clr = 0.0;
  d.Cnp = 0.0;
  return d;
}

IdentifiedAero::IdentifiedAero(aero::Model model, const Options& options)
    : model_(std::move(model)), options_(options) {
  if (!model_.has(aero::Coefficient::Cx) || !model_.has(aero::Coefficient::Cz)) {
    throw Error(fmt::format("{}: the simulator needs identified Cx and Cz", label(model_)));
  }
  const auto& ref = model_.reference;
  if (!(ref.area_m2 > 0.0) || !(ref.length_m > 0.0)) {
    throw Error(fmt::format("{}: reference area and length must be positive", label(model_)));
  }
  if (!(options_.stature_m > 0.0) || !std::isfinite(options_.stature_m)) {
    throw Error(fmt::format("{}: the jumper's stature must be positive (got {} m)", label(model_),
                            options_.stature_m));
  }
  const double scale = options_.stature_m / ref.length_m;  // L/h
  area_m2_ = std::isnan(options_.reference_area_m2) ? ref.area_m2 * scale * scale
                                                    : options_.reference_area_m2;
  length_m_ =
      std::isnan(options_.reference_length_m) ? options_.stature_m : options_.reference_length_m;
  if (!(area_m2_ > 0.0) || !(length_m_ > 0.0)) {
    throw Error(
        fmt::format("{}: full-scale reference area and length must be positive", label(model_)));
  }
  p_RoMrc_B_ = ref.mrc_in_body_m * scale;
  range_ = model_.alpha_range_rad();
  derivative_alpha_rad_ =
      model_.trim.found ? model_.trim.alpha_rad : 0.5 * (range_.first + range_.second);
  const Derivatives def = default_derivatives(model_, derivative_alpha_rad_,
                                              options_.pitch_extent_over_L, options_.span_over_L);
  {
    using L = Options::LateralAtZeroBeta;
    const std::pair<aero::Coefficient, bool*> lateral[] = {{aero::Coefficient::Cy, &use_cy_},
                                                           {aero::Coefficient::Cl, &use_cl_},
                                                           {aero::Coefficient::Cn, &use_cn_}};
    for (const auto& [c, use] : lateral) {
      const std::string key(aero::name(c));
      if (!model_.has(c)) {
        *use = false;
        lateral_decisions_[key] = "not identified: 0";
        continue;
      }
      const double v = model_.value(c, derivative_alpha_rad_);
      const double u = model_.standard_uncertainty(c, derivative_alpha_rad_);
      if (options_.lateral_at_zero_beta == L::kIdentified) {
        *use = true;
        lateral_decisions_[key] = "identified";
      } else if (options_.lateral_at_zero_beta == L::kZero) {
        *use = false;
        lateral_decisions_[key] = "zero (symmetric jumper)";
      } else {
        const double k = options_.lateral_significance_sigma;
        *use = std::abs(v) > k * u;
        lateral_decisions_[key] = fmt::format(
            "{}: |{}| {} {} u = {} at the trim alpha", *use ? "identified" : "zero",
            format_double(v, 4), *use ? ">" : "<=", format_double(k), format_double(k * u, 4));
      }
    }
  }
  if (options_.table_step_deg > 0.0) {
    tabulated_ = true;
    for (std::size_t i = 0; i < aero::kAllCoefficients.size(); ++i) {
      const aero::Coefficient c = aero::kAllCoefficients[i];
      const auto it = model_.coefficients.find(c);
      if (it == model_.coefficients.end()) {
        continue;
      }
      Table& t = tables_[i];
      const double lo = it->second.alpha_min_rad, hi = it->second.alpha_max_rad;
      t.lo = lo;
      t.cells =
          std::max(1, static_cast<int>(std::ceil((hi - lo) / deg_to_rad(options_.table_step_deg))));
      t.step = (hi - lo) / t.cells;
      const double h = 1e-5;
      for (int k = 0; k <= t.cells; ++k) {
        const double a = k == t.cells ? hi : lo + k * t.step;
        t.value.push_back(model_.value(c, a));
        // Slope by central difference inside the range, one-sided at its ends (value()
        // clamps outside).
        const double a1 = std::max(lo, a - h), a2 = std::min(hi, a + h);
        t.slope.push_back((model_.value(c, a2) - model_.value(c, a1)) / (a2 - a1));
      }
    }
  }
  const Derivatives& given = options_.derivatives;
  auto pick = [](double g, double d) { return std::isnan(g) ? d : g; };
  derivatives_.Cy_beta = pick(given.Cy_beta, def.Cy_beta);
  derivatives_.Cl_beta = pick(given.Cl_beta, def.Cl_beta);
  derivatives_.Cn_beta = pick(given.Cn_beta, def.Cn_beta);
  derivatives_.Clp = pick(given.Clp, def.Clp);
  derivatives_.Clr = pick(given.Clr, def.Clr);
  derivatives_.Cmq = pick(given.Cmq, def.Cmq);
  derivatives_.Cnp = pick(given.Cnp, def.Cnp);
  derivatives_.Cnr = pick(given.Cnr, def.Cnr);
}

double IdentifiedAero::Table::at(double alpha_rad) const {
  if (cells == 0) {
    return 0.0;
  }
  // Clamped to the range like aero::Model::value; cubic Hermite inside a cell.
  const double u_total = std::clamp((alpha_rad - lo) / step, 0.0, static_cast<double>(cells));
  const int k = std::min(static_cast<int>(u_total), cells - 1);
  const double u = u_total - k;
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  const auto i = static_cast<std::size_t>(k);
  return h00 * value[i] + h10 * step * slope[i] + h01 * value[i + 1] + h11 * step * slope[i + 1];
}

aero::Coefficients IdentifiedAero::coefficients(double alpha_rad) const {
  aero::Coefficients c;
  if (!tabulated_) {
    c = model_.evaluate(alpha_rad);
    c.Cy = use_cy_ ? c.Cy : 0.0;
    c.Cl = use_cl_ ? c.Cl : 0.0;
    c.Cn = use_cn_ ? c.Cn : 0.0;
    return c;
  }
  c.Cx = tables_[0].at(alpha_rad);
  c.Cy = use_cy_ ? tables_[1].at(alpha_rad) : 0.0;
  c.Cz = tables_[2].at(alpha_rad);
  c.Cl = use_cl_ ? tables_[3].at(alpha_rad) : 0.0;
  c.Cm = tables_[4].at(alpha_rad);
  c.Cn = use_cn_ ? tables_[5].at(alpha_rad) : 0.0;
  c.in_range = alpha_rad >= range_.first && alpha_rad <= range_.second;
  return c;
}

AeroLoads IdentifiedAero::loads(const AirData& air_Ro) const {
  AeroLoads out;
  // Air data at the MRC, where the coefficients and derivatives are referred: the force
  // then opposes the MRC's own motion through the air, so drag never does positive work
  // on a rotating body (at Ro it could, by w x p_RoMrc).
  const AirData air = make_air_data(air_Ro.v_air_B + air_Ro.w_WB_B.cross(p_RoMrc_B_), air_Ro.w_WB_B,
                                    air_Ro.density_kgm3, air_Ro.speed_of_sound_mps, air_Ro.t_s);
  const double V = air.airspeed_mps;
  const aero::Coefficients c = coefficients(air.alpha_rad);
  out.in_alpha_range = c.in_range;
  if (!(V > 0.0)) {
    return out;
  }
  const Derivatives& d = derivatives_;
  const double k = length_m_ / (2.0 * V);  // rate -> dimensionless rate
  const double p = air.w_WB_B.x() * k;
  const double q = air.w_WB_B.y() * k;
  const double r = air.w_WB_B.z() * k;
  const double b = air.beta_rad;
  const double cy = c.Cy + d.Cy_beta * b;
  const double cl = c.Cl + d.Cl_beta * b + d.Clp * p + d.Clr * r;
  const double cm = c.Cm + d.Cmq * q;
  const double cn = c.Cn + d.Cn_beta * b + d.Cnp * p + d.Cnr * r;
  const double qS = air.dynamic_pressure_Pa * area_m2_;
  out.F_B = wind_to_body(c.Cx * qS, cy * qS, c.Cz * qS, air.alpha_rad, b);
  const Eigen::Vector3d M_mrc(cl * qS * length_m_, cm * qS * length_m_, cn * qS * length_m_);
  out.M_Ro_B = M_mrc + p_RoMrc_B_.cross(out.F_B);  // transfer MRC -> Ro
  return out;
}

Json IdentifiedAero::describe() const {
  Json given = Json::object();
  const Derivatives& g = options_.derivatives;
  const std::pair<const char*, double> entries[] = {
      {"Cy_beta", g.Cy_beta}, {"Cl_beta", g.Cl_beta}, {"Cn_beta", g.Cn_beta}, {"Clp", g.Clp},
      {"Clr", g.Clr},         {"Cmq", g.Cmq},         {"Cnp", g.Cnp},         {"Cnr", g.Cnr}};
  Json source = Json::object();
  for (const auto& [key, v] : entries) {
    source[key] = std::isnan(v) ? "default estimate" : "given";
  }
  return Json{
      {"kind", "identified"},
      {"campaign", model_.campaign},
      {"configuration", model_.configuration},
      {"pose", model_.pose},
      {"stature_m", options_.stature_m},
      {"scale_L_over_h", options_.stature_m / model_.reference.length_m},
      {"reference_area_m2", area_m2_},
      {"reference_length_m", length_m_},
      {"p_RoMrc_B_m", to_json_array(p_RoMrc_B_)},
      {"alpha_range_deg", Json::array({rad_to_deg(range_.first), rad_to_deg(range_.second)})},
      {"outside_range", "coefficients held at the nearest end of the identified range"},
      {"model_trim_alpha_deg",
       model_.trim.found ? Json(rad_to_deg(model_.trim.alpha_rad)) : Json(nullptr)},
      {"derivatives_at_alpha_deg", rad_to_deg(derivative_alpha_rad_)},
      {"derivatives", derivatives_json(derivatives_)},
      {"derivative_source", source},
      {"strip_extent_over_L", options_.pitch_extent_over_L},
      {"strip_span_over_L", options_.span_over_L},
      {"evaluation", tabulated_ ? "cubic Hermite table of Model::value" : "Model::evaluate"},
      {"table_step_deg", options_.table_step_deg},
      {"lateral_at_zero_beta", lateral_decisions_}};
}

// ---- Blends -------------------------------------------------------------------------------

void ConfigurationSchedule::weights(double t_s, int count, double* out) const {
  std::fill(out, out + count, 0.0);
  if (knots.empty()) {
    out[0] = 1.0;
    return;
  }
  if (t_s <= knots.front().first) {
    out[knots.front().second] = 1.0;
    return;
  }
  if (t_s >= knots.back().first) {
    out[knots.back().second] = 1.0;
    return;
  }
  std::size_t k = 0;
  while (k + 1 < knots.size() && knots[k + 1].first <= t_s) {
    ++k;
  }
  const auto& a = knots[k];
  const auto& b = knots[k + 1];
  const double f = (t_s - a.first) / (b.first - a.first);
  out[a.second] += 1.0 - f;
  out[b.second] += f;
}

BlendedAero::BlendedAero(std::vector<std::shared_ptr<const AeroModel>> models,
                         std::vector<std::string> names, ConfigurationSchedule schedule)
    : models_(std::move(models)), names_(std::move(names)), schedule_(std::move(schedule)) {
  const int n = static_cast<int>(models_.size());
  if (n == 0 || n > kMaxBlended || names_.size() != models_.size()) {
    throw Error(fmt::format("configuration blend: between 1 and {} named models needed (got {})",
                            kMaxBlended, n));
  }
  for (std::size_t i = 0; i < schedule_.knots.size(); ++i) {
    const auto& [t, idx] = schedule_.knots[i];
    if (idx < 0 || idx >= n) {
      throw Error(fmt::format("configuration schedule: knot {} names configuration #{} of {}",
                              i + 1, idx, n));
    }
    if (!std::isfinite(t) || (i > 0 && t <= schedule_.knots[i - 1].first)) {
      throw Error(fmt::format(
          "configuration schedule: knot times must be finite and increasing (knot {})", i + 1));
    }
  }
}

AeroLoads BlendedAero::loads(const AirData& air) const {
  std::array<double, kMaxBlended> w{};
  const int n = static_cast<int>(models_.size());
  schedule_.weights(air.t_s, n, w.data());
  AeroLoads out;
  for (int i = 0; i < n; ++i) {
    if (w[i] == 0.0) {
      continue;
    }
    const AeroLoads l = models_[i]->loads(air);
    out.F_B += w[i] * l.F_B;
    out.M_Ro_B += w[i] * l.M_Ro_B;
    out.in_alpha_range = out.in_alpha_range && l.in_alpha_range;
  }
  return out;
}

std::pair<double, double> BlendedAero::alpha_range_rad() const {
  std::pair<double, double> r{-kPi, kPi};
  for (const auto& m : models_) {
    const auto [lo, hi] = m->alpha_range_rad();
    r.first = std::max(r.first, lo);
    r.second = std::min(r.second, hi);
  }
  return r;
}

Json BlendedAero::describe() const {
  Json models = Json::array();
  for (std::size_t i = 0; i < models_.size(); ++i) {
    models.push_back(Json{{"name", names_[i]}, {"model", models_[i]->describe()}});
  }
  Json knots = Json::array();
  for (const auto& [t, idx] : schedule_.knots) {
    knots.push_back(Json{{"t_s", t}, {"configuration", names_[static_cast<std::size_t>(idx)]}});
  }
  return Json{{"kind", "blend"},
              {"rule", "loads = sum of w_i(t) loads_i, weights linear in time between knots"},
              {"schedule", knots},
              {"configurations", models}};
}

}  // namespace sitfly::simulation
