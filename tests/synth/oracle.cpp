#include "oracle.hpp"

#include <cmath>
#include <map>

#include <Eigen/Geometry>

#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "synth/calibration.hpp"

namespace sitfly::synth::testing {
namespace {

struct Sample {
  double t = 0.0;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double q = 0.0;
  Vector6d raw = Vector6d::Zero();
};
struct Point {
  long id = 0;
  bool zero = false;
  std::vector<Sample> samples;
};

std::vector<Point> read_points(const Spec& spec, const std::filesystem::path& file) {
  const CsvTable t = read_csv_file(file);
  std::vector<std::size_t> ch;
  for (const auto& c : spec.balance.channels) {
    ch.push_back(t.require_column(c));
  }
  const auto col = [&](const char* n) { return t.require_column(n); };
  const auto num = [](const std::string& s) { return parse_double(s).value(); };
  std::vector<Point> points;
  for (const auto& row : t.rows) {
    const long id = static_cast<long>(num(row.fields[col("point")]));
    if (points.empty() || points.back().id != id) {
      points.push_back({id, row.fields[col("phase")] == "zero", {}});
    }
    Sample s;
    s.t = num(row.fields[col("time_s")]);
    s.alpha_deg = num(row.fields[col("alpha_deg")]);
    s.beta_deg = num(row.fields[col("beta_deg")]);
    s.q = num(row.fields[col("q_Pa")]);
    for (int i = 0; i < 6; ++i) {
      s.raw[i] = num(row.fields[ch[static_cast<std::size_t>(i)]]);
    }
    points.back().samples.push_back(s);
  }
  return points;
}

/// Steps 1-2: loads per sample, per data point.
struct LoadPoint {
  long id = 0;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  std::vector<Vector6d> loads;
  std::vector<double> q;
  Vector6d mean_loads = Vector6d::Zero();
  double mean_q = 0.0;
};

struct ZeroMean {
  Vector6d raw = Vector6d::Zero();
  double t = 0.0;
};

ZeroMean zero_of(const Point& p) {
  ZeroMean z;
  for (const auto& s : p.samples) {
    z.raw += s.raw;
    z.t += s.t;
  }
  const auto n = static_cast<double>(p.samples.size());
  z.raw /= n;
  z.t /= n;
  return z;
}

std::vector<LoadPoint> loads_of_run(const Spec& spec, const std::filesystem::path& file) {
  const auto points = read_points(spec, file);
  const ZeroMean z0 = zero_of(points.front());
  const bool has_end = points.size() > 1 && points.back().zero;
  const ZeroMean z1 = has_end ? zero_of(points.back()) : z0;
  const Calibration cal = declared_calibration(spec.balance);
  std::vector<LoadPoint> out;
  for (const auto& p : points) {
    if (p.zero) {
      continue;
    }
    LoadPoint lp;
    lp.id = p.id;
    lp.alpha_deg = p.samples.front().alpha_deg;
    lp.beta_deg = p.samples.front().beta_deg;
    for (const auto& s : p.samples) {
      const double w = has_end ? (s.t - z0.t) / (z1.t - z0.t) : 0.0;
      const Vector6d zero = z0.raw + w * (z1.raw - z0.raw);         // step 1
      lp.loads.push_back(*loads_from_readings(cal, s.raw - zero));  // step 2
      lp.q.push_back(s.q);
      lp.mean_loads += lp.loads.back() / static_cast<double>(p.samples.size());
      lp.mean_q += s.q / static_cast<double>(p.samples.size());
    }
    out.push_back(std::move(lp));
  }
  return out;
}

/// Linear interpolation of per-point values in alpha (steps 3 and 4).
template <typename Get>
Vector6d interpolate(const std::vector<LoadPoint>& sweep, double alpha_deg, Get get) {
  if (alpha_deg <= sweep.front().alpha_deg) {
    return get(sweep.front());
  }
  for (std::size_t i = 1; i < sweep.size(); ++i) {
    if (alpha_deg <= sweep[i].alpha_deg) {
      const double w =
          (alpha_deg - sweep[i - 1].alpha_deg) / (sweep[i].alpha_deg - sweep[i - 1].alpha_deg);
      return (1.0 - w) * get(sweep[i - 1]) + w * get(sweep[i]);
    }
  }
  return get(sweep.back());
}

}  // namespace

std::vector<OraclePoint> oracle_reduce(const Spec& spec, const std::filesystem::path& dir) {
  std::map<std::string, std::vector<LoadPoint>> by_run;
  for (const auto& r : spec.runs) {
    by_run[r.id] = loads_of_run(spec, dir / r.file);
  }
  const auto& f = spec.facility;
  const auto& m = spec.model;
  const double C = f.section_area_m2();
  const double S = m.reference_area_m2;
  std::vector<OraclePoint> out;
  for (const auto& r : spec.runs) {
    if (r.kind != RunKind::kWind) {
      continue;
    }
    for (const auto& p : by_run[r.id]) {
      OraclePoint o{r.id, p.id, p.alpha_deg, 0.0, {}, 0};
      Vector6d sum = Vector6d::Zero();  // Cx..Cn in the spec's order
      const Vector6d tare =
          interpolate(by_run[r.tare], p.alpha_deg, [](const LoadPoint& x) { return x.mean_loads; });
      for (std::size_t n = 0; n < p.loads.size(); ++n) {
        Vector6d F = p.loads[n] - tare;  // step 3
        if (!r.support.empty()) {        // step 4
          F -= interpolate(by_run[r.support], p.alpha_deg, [&](const LoadPoint& x) {
            return Vector6d(x.mean_loads * (p.q[n] / x.mean_q));
          });
        }
        const double as = deg_to_rad(p.alpha_deg);
        const double b = deg_to_rad(p.beta_deg);
        Eigen::Vector3d force = F.head<3>();
        Eigen::Vector3d moment = F.tail<3>();
        if (spec.balance.axes == BalanceAxes::kTunnel) {  // step 5, rotate to body axes
          // Body components of tunnel vectors: v_B = R_BT v_T with R_BT's first column
          // (cos a cos b, sin b, sin a cos b).
          Eigen::Matrix3d R_BT;
          R_BT << std::cos(as) * std::cos(b), -std::cos(as) * std::sin(b), -std::sin(as),
              std::sin(b), std::cos(b), 0.0, std::sin(as) * std::cos(b),
              -std::sin(as) * std::sin(b), std::cos(as);
          force = R_BT * force;
          moment = R_BT * moment;
        }
        moment -= m.mrc_from_bmc_m.cross(force);         // step 5
        const double a = as + deg_to_rad(f.upflow_deg);  // step 6
        const double X = force[0];
        const double Y = force[1];
        const double Z = force[2];
        const double D =
            -(X * std::cos(a) * std::cos(b) + Y * std::sin(b) + Z * std::sin(a) * std::cos(b));
        const double side =
            -X * std::cos(a) * std::sin(b) + Y * std::cos(b) - Z * std::sin(a) * std::sin(b);
        const double lift = X * std::sin(a) - Z * std::cos(a);
        const double q = p.q[n];
        Vector6d c;  // step 7
        c << D / (q * S), side / (q * S), lift / (q * S),
            moment[0] / (q * S * m.reference_length_m), moment[1] / (q * S * m.reference_length_m),
            moment[2] / (q * S * m.reference_length_m);
        double eps = 0.0;  // step 8
        if (f.closed) {
          eps = f.solid_blockage_factor * m.volume_m3 / std::pow(C, 1.5) +
                (f.maskell_theta / 2.0) * c[index(Coefficient::Cx)] * S / C;
        }
        c /= (1.0 + eps) * (1.0 + eps);
        const double k = f.lift_interference_delta * S / C;
        const double alpha = a + k * c[index(Coefficient::Cz)];
        c[index(Coefficient::Cx)] += k * c[index(Coefficient::Cz)] * c[index(Coefficient::Cz)];
        sum += c;  // step 9 (means only)
        o.alpha_deg += rad_to_deg(alpha);
        ++o.n;
      }
      for (const Coefficient k : kAllCoefficients) {
        o.C[k] = sum[static_cast<Eigen::Index>(index(k))] / o.n;
      }
      o.alpha_deg /= o.n;
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace sitfly::synth::testing
