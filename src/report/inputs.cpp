// Typed reads of the report's JSON inputs: inputs.hpp.
#include "report/inputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::report {

void JsonField::fail(std::string_view what) const {
  throw Error(fmt::format("{}: key '{}' {}", file_, path_.empty() ? "(top level)" : path_, what));
}

JsonField JsonField::at(std::string_view key) const {
  const std::string path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  if (!j_->is_object()) {
    fail("is not an object");
  }
  const auto it = j_->find(key);
  if (it == j_->end()) {
    throw Error(fmt::format("{}: missing key '{}'", file_, path));
  }
  return JsonField(*it, file_, path);
}

std::optional<JsonField> JsonField::find(std::string_view key) const {
  if (!j_->is_object()) {
    fail("is not an object");
  }
  if (!j_->contains(key)) {
    return std::nullopt;
  }
  return at(key);
}

std::vector<JsonField> JsonField::elements() const {
  if (!j_->is_array()) {
    fail("is not an array");
  }
  std::vector<JsonField> out;
  for (std::size_t i = 0; i < j_->size(); ++i) {
    out.emplace_back((*j_)[i], file_, fmt::format("{}[{}]", path_, i));
  }
  return out;
}

double JsonField::number() const {
  if (!j_->is_number()) {
    fail("is not a number");
  }
  return j_->get<double>();
}

double JsonField::number_or_nan() const {
  return j_->is_null() ? std::numeric_limits<double>::quiet_NaN() : number();
}

std::int64_t JsonField::integer() const {
  if (!j_->is_number_integer()) {
    fail("is not an integer");
  }
  return j_->get<std::int64_t>();
}

std::uint64_t JsonField::unsigned_integer() const {
  if (!j_->is_number_unsigned()) {
    fail("is not a non-negative integer");
  }
  return j_->get<std::uint64_t>();
}

std::string JsonField::string() const {
  if (!j_->is_string()) {
    fail("is not a string");
  }
  return j_->get<std::string>();
}

bool JsonField::boolean() const {
  if (!j_->is_boolean()) {
    fail("is not true or false");
  }
  return j_->get<bool>();
}

std::string JsonField::text() const {
  if (j_->is_string()) {
    return j_->get<std::string>();
  }
  if (j_->is_boolean()) {
    return j_->get<bool>() ? "yes" : "no";
  }
  if (j_->is_number()) {
    return format_double(j_->get<double>(), 4);
  }
  return j_->dump();
}

CampaignBlock campaign_block_from_json(const JsonField& reduction_json) {
  const JsonField c = reduction_json.at("campaign");
  CampaignBlock b;
  b.name = c.at("name").string();
  b.description = c.at("description").string();
  for (const auto& cfg : c.at("configurations").elements()) {
    b.configurations.push_back(
        {cfg.at("id").string(), cfg.at("description").string(), cfg.at("pose").string()});
  }
  return b;
}

Validation validation_from_json(const JsonField& j) {
  Validation v;
  v.verdict = j.at("verdict").string();
  const JsonField qs = j.at("quasi_steady");
  auto& q = v.quasi_steady;
  for (const auto& [key, out] : std::initializer_list<std::pair<const char*, double*>>{
           {"trim_alpha_deg", &q.trim_alpha_deg},
           {"dCm_dalpha_per_rad", &q.dCm_dalpha_per_rad},
           {"Cx", &q.Cx},
           {"Cz", &q.Cz},
           {"C_R", &q.C_R},
           {"lift_to_drag", &q.lift_to_drag},
           {"glide_angle_deg", &q.glide_angle_deg},
           {"fall_time_s", &q.fall_time_s},
           {"drift_m", &q.drift_m},
           {"point_mass_fall_time_s", &q.point_mass_fall_time_s},
           {"point_mass_drift_m", &q.point_mass_drift_m}}) {
    *out = qs.at(key).number_or_nan();
  }
  for (const auto& row : qs.at("table").elements()) {
    q.table.push_back({row.at("altitude_m").number(), row.at("v_t_mps").number()});
  }
  const JsonField sim = j.at("simulation");
  v.simulation = {sim.at("fall_time_s").number_or_nan(), sim.at("drift_m").number_or_nan(),
                  sim.at("lateral_divergence").string()};
  for (const auto& c : j.at("checks").elements()) {
    v.checks.push_back({c.at("name").string(), c.at("unit").string(),
                        c.at("tolerance_kind").string(), c.at("identified").number_or_nan(),
                        c.at("simulated").number_or_nan(), c.at("deviation").number_or_nan(),
                        c.at("tolerance").number(), c.at("pass").boolean()});
  }
  const JsonField st = j.at("stability");
  v.stability.statement = st.at("statement").string();
  for (const auto& m : st.at("modes").elements()) {
    v.stability.modes.push_back(
        {m.at("re_per_s").number_or_nan(), m.at("im_rad_per_s").number_or_nan(),
         m.at("period_s").number_or_nan(), m.at("time_to_half_s").number_or_nan(),
         m.at("time_to_double_s").number_or_nan(), m.at("kind").string()});
  }
  return v;
}

MonteCarloSummary montecarlo_from_json(const JsonField& j) {
  MonteCarloSummary s;
  s.draws = j.at("draws").integer();
  s.seed = j.at("seed").unsigned_integer();
  s.inputs = j.at("inputs").string();
  if (const auto sp = j.find("spreads")) {
    s.spreads = MonteCarloSummary::Spreads{sp->at("mass_kg").number(),
                                           sp->at("stature_m").number(),
                                           sp->at("joints_deg").at("neck_flexion").number(),
                                           sp->at("scale_log").number(),
                                           sp->at("temperature_K").number(),
                                           sp->at("wind_scale_log").number(),
                                           sp->at("wind_direction_deg").number()};
  }
  for (const auto& m : j.at("metrics").elements()) {
    s.metrics.push_back({m.at("name").string(), m.at("column").string(), m.at("unit").string(),
                         m.at("count").integer(), m.at("mean").number_or_nan(),
                         m.at("std").number_or_nan(), m.at("p2_5").number_or_nan(),
                         m.at("p97_5").number_or_nan()});
  }
  if (const auto vs = j.find("variance_shares")) {
    MonteCarloSummary::VarianceShares v{
        vs->at("base_draws").integer(), vs->at("runs").integer(), {}};
    for (const auto& m : vs->at("metrics").elements()) {
      MonteCarloSummary::ShareMetric sm{m.at("name").string(), {}};
      for (const auto& sh : m.at("shares").elements()) {
        sm.shares.push_back({sh.at("input").string(), sh.at("first_order").number_or_nan(),
                             sh.at("first_order_se").number_or_nan(),
                             sh.at("total").number_or_nan()});
      }
      v.metrics.push_back(std::move(sm));
    }
    s.variance_shares = std::move(v);
  }
  return s;
}

const MonteCarloSummary::Metric* MonteCarloSummary::metric(const std::string& column) const {
  for (const auto& m : metrics) {
    if (m.column == column) {
      return &m;
    }
  }
  return nullptr;
}

namespace {

std::optional<JumpSummary::Event> event(const JsonField& e) {
  if (e.is_null()) {
    return std::nullopt;
  }
  return JumpSummary::Event{e.at("t_s").number_or_nan(), e.at("altitude_m").number_or_nan()};
}

/// jump.json's circling_wind: every profile and its bands.
std::vector<JumpSummary::Circling> circling_from_json(const JsonField& list) {
  std::vector<JumpSummary::Circling> out;
  for (const auto& c : list.elements()) {
    JumpSummary::Circling p{
        c.at("flight").string(), c.at("available").boolean(), c.at("statement").string(), {}};
    for (const auto& b : c.at("bands").elements()) {
      const bool determined = b.at("determined").boolean();
      const auto value = [&](const char* key) {
        return determined ? b.at(key).number() : std::nan("");
      };
      p.bands.push_back({b.at("altitude_lo_m").number(), b.at("altitude_hi_m").number(),
                         b.at("altitude_m").number(), determined, value("north_mps"),
                         value("east_mps"), value("u_north_mps"), value("u_east_mps")});
    }
    out.push_back(std::move(p));
  }
  return out;
}

/// A wind of winds.json's rows (null: not determined).
std::optional<WindsComparison::Wind> comparison_wind(const JsonField& w) {
  if (w.is_null()) {
    return std::nullopt;
  }
  const auto source = w.find("source");
  return WindsComparison::Wind{w.at("north_mps").number(), w.at("east_mps").number(),
                               w.at("u_north_mps").number(), w.at("u_east_mps").number(),
                               source ? source->string() : std::string()};
}

}  // namespace

WindsComparison winds_from_json(const JsonField& j) {
  WindsComparison c;
  for (const auto& x : j.at("jumps").elements()) {
    c.jumps.push_back(x.at("log").string());
    c.exit_time_utc.push_back(x.at("exit_time_utc").text());
  }
  for (const auto& p : j.at("pairs").elements()) {
    c.pairs.push_back({p.at("hours_apart").number_or_nan(),
                       p.at("rms_difference_mps").number_or_nan(), p.at("rms_z").number_or_nan(),
                       static_cast<int>(p.at("altitudes_compared").integer())});
  }
  const std::size_t n = c.jumps.size();
  for (const auto& r : j.at("rows").elements()) {
    WindsComparison::Row row{r.at("altitude_m").number(), {}, {}};
    for (const auto& w : r.at("winds").elements()) {
      row.winds.push_back(comparison_wind(w));
    }
    for (const auto& d : r.at("differences").elements()) {
      row.differences.push_back(comparison_wind(d));
    }
    if (row.winds.size() != n || row.differences.size() + 1 != std::max<std::size_t>(n, 1)) {
      throw Error(fmt::format(
          "{}: the row at {} m holds {} winds and {} differences for {} jumps "
          "(one wind per jump, one difference per pair)",
          j.file(), format_double(row.altitude_m), row.winds.size(), row.differences.size(), n));
    }
    c.rows.push_back(std::move(row));
  }
  return c;
}

JumpSummary jump_from_json(const JsonField& j) {
  JumpSummary s;
  s.log_file = j.at("log").at("file").string();
  s.statement = j.at("statement").string();
  s.jump = j.at("jump").boolean();
  s.per_kg = j.at("mass_kg").is_null();
  if (!s.per_kg) {
    (void)j.at("mass_kg").number();
  }
  s.exit = event(j.at("exit"));
  s.deployment = event(j.at("deployment"));
  s.landing = event(j.at("landing"));
  const JsonField id = j.at("identified");
  if (!id.is_null()) {
    JumpSummary::Identified f;
    f.t_start_s = id.at("t_start_s").number();
    f.t_end_s = id.at("t_end_s").number();
    f.drag_area = id.at(s.per_kg ? "drag_area_per_kg_m2pkg" : "drag_area_m2").number_or_nan();
    f.u_drag_area = id.at(s.per_kg ? "u_drag_area_per_kg_m2pkg" : "u_drag_area_m2").number_or_nan();
    f.sea_level_terminal_speed_mps = id.at("sea_level_terminal_speed_mps").number_or_nan();
    f.chi2_per_dof = id.at("chi2_per_dof").number_or_nan();
    f.residual_check = id.at("residual_check").text();
    for (const auto& k : id.at("wind").elements()) {
      f.wind.push_back({k.at("altitude_m").number(), k.at("north_mps").number(),
                        k.at("east_mps").number(), k.at("u_north_mps").number_or_nan(),
                        k.at("u_east_mps").number_or_nan(), k.at("source").string()});
    }
    s.identified = std::move(f);
  }
  s.circling = circling_from_json(j.at("circling_wind"));
  if (const JsonField p = j.at("phases"); !p.is_null()) {
    s.phases_statement = p.at("statement").string();
    for (const auto& x : p.at("phases").elements()) {
      s.phases.push_back(
          {x.at("kind").string(), x.at("t_start_s").number(), x.at("t_end_s").number()});
    }
  }
  if (const auto c = j.find("comparison"); c && !c->is_null()) {
    const JsonField sv = c->at("steady_sea_level_vertical_speed");
    s.comparison =
        JumpSummary::Comparison{c->at("configuration").string(),
                                c->at("mass_kg").number(),
                                c->at("matching_mass_kg").number_or_nan(),
                                c->at("u_matching_mass_kg").number_or_nan(),
                                c->at("tunnel").at("drag_area_m2").number_or_nan(),
                                c->at("drag_area_ratio").number_or_nan(),
                                c->at("u_drag_area_ratio").number_or_nan(),
                                sv.at("flight_mps").number_or_nan(),
                                sv.at("u_flight_mps").number_or_nan(),
                                sv.at("tunnel_mps").number_or_nan(),
                                sv.at("u_tunnel_mps").number_or_nan(),
                                c->at("rms_vertical_speed_difference_mps").number_or_nan(),
                                c->at("statement").string()};
  }
  return s;
}

Sweep sweep_from_json(const JsonField& j) {
  Sweep s;
  for (const auto& a : j.at("altitudes_m").elements()) {
    s.altitudes_m.push_back(a.number());
  }
  for (const auto& p : j.at("poses").elements()) {
    s.poses.push_back(p.string());
  }
  s.montecarlo = j.find("montecarlo").has_value();
  for (const auto& p : j.at("points").elements()) {
    Sweep::Point point{p.at("pose").string(),
                       p.at("mass_kg").number(),
                       p.at("stature_m").number(),
                       {},
                       p.at("fall_time_s").number_or_nan(),
                       {}};
    const JsonField speeds = p.at("speeds_mps");
    for (const auto& v : speeds.elements()) {
      point.speeds_mps.push_back(v.number_or_nan());
    }
    if (point.speeds_mps.size() != s.altitudes_m.size()) {
      throw Error(fmt::format("{}: key '{}' has {} values, one per altitudes_m ({}) expected",
                              speeds.file(), speeds.path(), point.speeds_mps.size(),
                              s.altitudes_m.size()));
    }
    if (s.montecarlo) {
      const JsonField mc = p.at("montecarlo");
      for (const auto& m : mc.elements()) {
        point.montecarlo.push_back({m.at("p2_5").number_or_nan(), m.at("p97_5").number_or_nan()});
      }
      if (point.montecarlo.size() <= s.altitudes_m.size()) {
        throw Error(
            fmt::format("{}: key '{}' has {} metrics, the speeds' and the fall time's ({}) "
                        "expected",
                        mc.file(), mc.path(), point.montecarlo.size(), s.altitudes_m.size() + 1));
      }
    }
    s.points.push_back(std::move(point));
  }
  return s;
}

}  // namespace sitfly::report
