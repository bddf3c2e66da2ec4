// Flight phases of a freefall by binary segmentation of the per-sample drag area and glide
// angle (phases.hpp).
#include "jumplog/phases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "jumplog/median.hpp"

namespace sitfly::jumplog {
namespace {

constexpr std::size_t kChannels = 2;  // ln CdS/m, atan(ClS/CdS)
using Block = std::array<double, kChannels>;

struct Piece {
  std::size_t a = 0, b = 0;  // blocks [a, b)
};

/// Sum of squares about the mean of blocks [a, b), channels weighted by 1/sigma^2.
double sse(const std::vector<Block>& x, std::size_t a, std::size_t b, const Block& sigma) {
  double total = 0.0;
  for (std::size_t c = 0; c < kChannels; ++c) {
    double mean = 0.0;
    for (std::size_t i = a; i < b; ++i) {
      mean += x[i][c] / static_cast<double>(b - a);
    }
    for (std::size_t i = a; i < b; ++i) {
      total += (x[i][c] - mean) * (x[i][c] - mean) / (sigma[c] * sigma[c]);
    }
  }
  return total;
}

Block mean_of(const std::vector<Block>& x, std::size_t a, std::size_t b) {
  Block m{};
  for (std::size_t i = a; i < b; ++i) {
    for (std::size_t c = 0; c < kChannels; ++c) {
      m[c] += x[i][c] / static_cast<double>(b - a);
    }
  }
  return m;
}

/// Binary segmentation (phases.hpp): split [a, b) at the best point when it passes both
/// rules, and recurse into the halves.
void segment(const std::vector<Block>& x, std::size_t a, std::size_t b, std::size_t min_len,
             const Block& sigma, double penalty, const Block& min_change, std::vector<Piece>& out) {
  double best_gain = 0.0;
  std::size_t best = 0;
  if (b - a >= 2 * min_len) {
    const double whole = sse(x, a, b, sigma);
    for (std::size_t t = a + min_len; t + min_len <= b; ++t) {
      const double gain = whole - sse(x, a, t, sigma) - sse(x, t, b, sigma);
      if (gain > best_gain) {
        const Block l = mean_of(x, a, t), r = mean_of(x, t, b);
        bool changed = false;
        for (std::size_t c = 0; c < kChannels; ++c) {
          changed = changed || std::abs(l[c] - r[c]) > min_change[c];
        }
        if (changed) {
          best_gain = gain;
          best = t;
        }
      }
    }
  }
  if (best == 0 || best_gain <= penalty) {
    out.push_back({a, b});
    return;
  }
  segment(x, a, best, min_len, sigma, penalty, min_change, out);
  segment(x, best, b, min_len, sigma, penalty, min_change, out);
}

/// The sea-level-equivalent vertical speed at the first usable sample from t on (`from`)
/// or at the last one up to t; NaN where there is none.
double sea_level_speed_at(const Track& track, const std::vector<AirSample>& air, double t,
                          bool from) {
  const auto& s = track.samples;
  double v = std::nan("");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].usable() && std::isfinite(air[i].sea_level_vertical_speed_mps) &&
        (from ? s[i].t_s >= t : s[i].t_s <= t)) {
      v = air[i].sea_level_vertical_speed_mps;
      if (from) {
        break;
      }
    }
  }
  return v;
}

/// The statement of phases with a steady piece: the steady body position, and whether it
/// is a steady fall (the events' steady stretch, a constant sea-level speed) or a speed the
/// jumper keeps changing through it.
std::string steady_statement(const Phases& out, const Events& e, double steady_s) {
  const Phase& p = *out.steady();
  const std::string head =
      fmt::format("{} phases; the steady body position [{}, {}] s ({} s, the drag area constant)",
                  out.phases.size(), format_double(p.t_start_s, 5), format_double(p.t_end_s, 5),
                  format_double(steady_s, 3));
  if (e.steady) {
    return head +
           fmt::format(
               ", a steady fall at {} m/s sea-level speed in [{}, {}] s, is the fit's window",
               format_double(e.steady->sea_level_equivalent_vertical_speed_mps, 3),
               format_double(e.steady->t_start_s, 5), format_double(e.steady->t_end_s, 5));
  }
  return head + fmt::format(
                    " is the fit's window; not a steady fall: the sea-level speed goes from {} "
                    "to {} m/s in it (no steady stretch: the jumper's speed changes throughout)",
                    format_double(p.sea_level_vertical_speed_start_mps, 3),
                    format_double(p.sea_level_vertical_speed_end_mps, 3));
}

}  // namespace

const Phase* Phases::steady() const {
  for (const auto& p : phases) {
    if (p.kind == "steady") {
      return &p;
    }
  }
  return nullptr;
}

Phases find_phases(const Track& track, const std::vector<AirSample>& air, const Events& e,
                   double t_start_s, double t_end_s, bool wind_known, const PhaseOptions& o) {
  Phases out;
  const auto& s = track.samples;
  const auto altitude_at = [&](double t) {
    double h = s.front().hmsl_m;
    for (const auto& x : s) {
      if (x.usable() && x.t_s <= t) {
        h = x.hmsl_m;
      }
    }
    return h;
  };
  // 1 s blocks of the per-sample ln CdS/m and glide angle over the window.
  struct Acc {
    Block sum{};
    int n = 0;
  };
  const auto blocks =
      static_cast<std::size_t>(std::max(0.0, std::floor((t_end_s - t_start_s) / o.block_s)));
  std::vector<Acc> acc(blocks);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double k = air[i].drag_area_per_kg_m2pkg;
    const double l = air[i].lift_area_per_kg_m2pkg;
    if (!s[i].usable() || s[i].t_s < t_start_s || !(k > 0.0) || !std::isfinite(l)) {
      continue;
    }
    const auto b = static_cast<std::size_t>((s[i].t_s - t_start_s) / o.block_s);
    if (b >= blocks) {
      continue;
    }
    acc[b].sum[0] += std::log(k);
    acc[b].sum[1] += wind_known ? std::atan2(l, k) : 0.0;
    ++acc[b].n;
  }
  std::vector<Block> x;
  std::vector<double> t0;  // start time of each kept block
  std::vector<int> count;
  for (std::size_t b = 0; b < blocks; ++b) {
    if (acc[b].n > 0) {
      x.push_back({acc[b].sum[0] / acc[b].n, acc[b].sum[1] / acc[b].n});
      t0.push_back(t_start_s + static_cast<double>(b) * o.block_s);
      count.push_back(acc[b].n);
    }
  }
  out.phases.push_back({"exit", e.exit.t_s, t_start_s, e.exit.altitude_m, altitude_at(t_start_s), 0,
                        std::nan(""), std::nan(""), std::nan(""), std::nan("")});
  const auto min_len = static_cast<std::size_t>(std::ceil(o.min_phase_s / o.block_s));
  if (x.size() < 2 * min_len) {
    out.statement = fmt::format("{} s of freefall with air data: too short for phases",
                                format_double(static_cast<double>(x.size()) * o.block_s, 3));
    return out;
  }
  // Each channel's noise from its block-to-block differences (robust to the steps).
  Block sigma{};
  for (std::size_t c = 0; c < kChannels; ++c) {
    std::vector<double> channel;
    for (const Block& b : x) {
      channel.push_back(b[c]);
    }
    sigma[c] = std::max(detail::difference_noise_sigma(channel), 1e-6);
  }
  const double penalty = (kChannels + 1) * std::log(static_cast<double>(x.size()));
  std::vector<Piece> pieces;
  const double glide_change =
      wind_known ? o.min_glide_change : std::numeric_limits<double>::infinity();
  segment(x, 0, x.size(), min_len, sigma, penalty, {o.min_drag_change, glide_change}, pieces);
  std::size_t longest = 0;
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    longest = pieces[k].b - pieces[k].a > pieces[longest].b - pieces[longest].a ? k : longest;
  }
  const auto piece_end = [&](const Piece& p) { return p.b < x.size() ? t0[p.b] : t_end_s; };
  const auto piece_start = [&](const Piece& p) { return p.a == 0 ? t_start_s : t0[p.a]; };
  const double steady_s = piece_end(pieces[longest]) - piece_start(pieces[longest]);
  out.found = steady_s >= o.min_steady_s;
  const Block steady_mean = mean_of(x, pieces[longest].a, pieces[longest].b);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const Block m = mean_of(x, p.a, p.b);
    Phase ph;
    if (out.found && k == longest) {
      ph.kind = "steady";
    } else if (k == 0) {
      ph.kind = "exit_transient";
    } else if (k + 1 == pieces.size() && out.found &&
               (m[1] - steady_mean[1] > glide_change ||
                steady_mean[0] - m[0] > o.min_drag_change)) {
      ph.kind = "track_off";
    } else {
      ph.kind = "transition";
    }
    ph.t_start_s = piece_start(p);
    ph.t_end_s = piece_end(p);
    ph.altitude_start_m = altitude_at(ph.t_start_s);
    ph.altitude_end_m = altitude_at(ph.t_end_s);
    for (std::size_t i = p.a; i < p.b; ++i) {
      ph.samples += count[i];
    }
    ph.drag_area_per_kg_m2pkg = std::exp(m[0]);
    ph.glide_angle_rad = wind_known ? m[1] : std::nan("");
    ph.sea_level_vertical_speed_start_mps = sea_level_speed_at(track, air, ph.t_start_s, true);
    ph.sea_level_vertical_speed_end_mps = sea_level_speed_at(track, air, ph.t_end_s, false);
    out.phases.push_back(ph);
  }
  out.statement = out.found ? steady_statement(out, e, steady_s)
                            : fmt::format(
                                  "no piece of constant drag area and glide as long as {} s (the "
                                  "longest {} s): the whole freefall is the fit's window",
                                  format_double(o.min_steady_s, 3), format_double(steady_s, 3));
  return out;
}

Json phases_json(const Phases& p) {
  const auto finite_or_null = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  Json list = Json::array();
  for (const auto& x : p.phases) {
    list.push_back(Json{
        {"kind", x.kind},
        {"t_start_s", x.t_start_s},
        {"t_end_s", x.t_end_s},
        {"altitude_start_m", x.altitude_start_m},
        {"altitude_end_m", x.altitude_end_m},
        {"samples", x.samples},
        {"drag_area_per_kg_m2pkg",
         std::isfinite(x.drag_area_per_kg_m2pkg) ? Json(x.drag_area_per_kg_m2pkg) : Json(nullptr)},
        {"glide_angle_deg",
         std::isfinite(x.glide_angle_rad) ? Json(rad_to_deg(x.glide_angle_rad)) : Json(nullptr)},
        {"sea_level_vertical_speed_start_mps",
         finite_or_null(x.sea_level_vertical_speed_start_mps)},
        {"sea_level_vertical_speed_end_mps", finite_or_null(x.sea_level_vertical_speed_end_mps)}});
  }
  return Json{{"found", p.found}, {"statement", p.statement}, {"phases", list}};
}

}  // namespace sitfly::jumplog
