#include "simulation/body_crossflow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "body/solids.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::simulation {

double finite_cylinder_drag_coefficient(double length_over_diameter) {
  // Hoerner 1965 ch. 3 (header): C_D against d/l, linear between the table's points.
  struct Point {
    double d_over_l, cd;
  };
  static constexpr std::array<Point, 6> kTable = {
      {{0.0, 1.20}, {1.0 / 40.0, 0.98}, {0.1, 0.82}, {0.2, 0.74}, {0.5, 0.68}, {1.0, 0.63}}};
  const double x = length_over_diameter > 1.0 ? 1.0 / length_over_diameter : 1.0;
  for (std::size_t i = 1; i < kTable.size(); ++i) {
    if (x <= kTable[i].d_over_l) {
      const Point& a = kTable[i - 1];
      const Point& b = kTable[i];
      return a.cd + (b.cd - a.cd) * (x - a.d_over_l) / (b.d_over_l - a.d_over_l);
    }
  }
  return kTable.back().cd;
}

BodyCrossflow::BodyCrossflow(std::vector<CrossflowTube> tubes, const Options& options)
    : tubes_(std::move(tubes)), options_(options) {
  if (options_.strips_per_element < 1) {
    throw Error("body cross-flow: strips_per_element must be at least 1");
  }
  const int n = options_.strips_per_element;
  for (const CrossflowTube& t : tubes_) {
    if (!(t.length_m > 0.0) || !(t.b_m > 0.0) || !(t.c_m > 0.0) || !(t.taper > 0.0)) {
      throw Error(fmt::format(
          "body cross-flow: element '{}' needs a positive length, semi-axes and taper", t.name));
    }
    const double tol = 1e-9;
    if (std::abs(t.axis_B.norm() - 1.0) > tol || std::abs(t.section_b_B.norm() - 1.0) > tol ||
        std::abs(t.section_c_B.norm() - 1.0) > tol || std::abs(t.axis_B.dot(t.section_b_B)) > tol ||
        std::abs(t.axis_B.dot(t.section_c_B)) > tol ||
        std::abs(t.section_b_B.dot(t.section_c_B)) > tol) {
      throw Error(fmt::format(
          "body cross-flow: element '{}': axis and section axes must be orthonormal", t.name));
    }
    const double cd = finite_cylinder_drag_coefficient(t.length_m / (t.b_m + t.c_m));
    const double ds = t.length_m / n;
    Tube tube;
    tube.p_RoStart_B = t.p_RoStart_B_m;
    tube.axis_B = t.axis_B;
    tube.b_dir_B = t.section_b_B;
    tube.c_dir_B = t.section_c_B;
    tube.axis_x_b_B = t.axis_B.cross(t.section_b_B);
    tube.axis_x_c_B = t.axis_B.cross(t.section_c_B);
    tube.start_x_b_B = t.p_RoStart_B_m.cross(t.section_b_B);
    tube.start_x_c_B = t.p_RoStart_B_m.cross(t.section_c_B);
    tube.b_m = t.b_m;
    tube.c_m = t.c_m;
    tube.first = strips_.size();
    tube.count = static_cast<std::size_t>(n);
    for (int k = 0; k < n; ++k) {
      const double u = (k + 0.5) / n;
      double sigma = 1.0;
      if (t.profile == CrossflowTube::Profile::kFrustum) {
        sigma = 1.0 + (t.taper - 1.0) * u;
      } else if (t.profile == CrossflowTube::Profile::kEllipsoid) {
        sigma = std::sqrt(std::max(0.0, 1.0 - (2.0 * u - 1.0) * (2.0 * u - 1.0)));
      }
      Strip s;
      s.s_m = u * t.length_m;
      s.g_m2 = cd * ds * sigma;
      tube.sum_g_m2 += s.g_m2;
      tube.sum_gs_m3 += s.g_m2 * s.s_m;
      strips_.push_back(s);
    }
    tube.centroid_m = tube.sum_gs_m3 / tube.sum_g_m2;
    for (std::size_t k = tube.first; k < tube.first + tube.count; ++k) {
      const double x = strips_[k].s_m - tube.centroid_m;
      double xn = strips_[k].g_m2;
      for (double& m : tube.moment) {
        m += xn;
        xn *= x;
      }
      tube.max_offset2_m2 = std::max(tube.max_offset2_m2, x * x);
    }
    tube_strips_.push_back(tube);
  }
}

BodyCrossflow::Sums BodyCrossflow::tube_sums(const Tube& t, const Eigen::Vector3d& v_start,
                                             const Eigen::Vector3d* dv) const {
  // Header: per strip |v_n| w/2 = sigma sqrt(b^2 vc^2 + c^2 vb^2) with v_n = vb b + vc c,
  // summed into A_b, A_c and their first moments along the axis S_b, S_c.
  const double vb0 = v_start.dot(t.b_dir_B);
  const double vc0 = v_start.dot(t.c_dir_B);
  Sums out;
  if (dv == nullptr) {
    // Uniform flow along the tube: every strip has the same section components.
    const double w = std::sqrt(t.b_m * t.b_m * vc0 * vc0 + t.c_m * t.c_m * vb0 * vb0);
    out.A_b = t.sum_g_m2 * w * vb0;
    out.A_c = t.sum_g_m2 * w * vc0;
    out.S_b = t.sum_gs_m3 * w * vb0;
    out.S_c = t.sum_gs_m3 * w * vc0;
    return out;
  }
  // d v / d s = w x e (rigid body): its section components.
  const double dvb = dv->dot(t.b_dir_B);
  const double dvc = dv->dot(t.c_dir_B);
  for (std::size_t k = t.first; k < t.first + t.count; ++k) {
    const Strip& s = strips_[k];
    const double vb = vb0 + s.s_m * dvb;
    const double vc = vc0 + s.s_m * dvc;
    // |v_n| times the projected width / 2 (header): sqrt(b^2 vc^2 + c^2 vb^2).
    const double gw = s.g_m2 * std::sqrt(t.b_m * t.b_m * vc * vc + t.c_m * t.c_m * vb * vb);
    out.A_b += gw * vb;
    out.A_c += gw * vc;
    out.S_b += gw * vb * s.s_m;
    out.S_c += gw * vc * s.s_m;
  }
  return out;
}

BodyCrossflow::Loads BodyCrossflow::loads(const Eigen::Vector3d& v_air_Ro_B,
                                          const Eigen::Vector3d& w_WB_B,
                                          double density_kgm3) const {
  // Header: F_k = -rho g_k |v_n| w_k/2 v_n per strip, summed about Ro. Per tube, with
  // v_n = vb b + vc c, the sums are four scalars (A_b, A_c, and their first moments
  // along the axis S_b, S_c):
  //   F = -rho (A_b b + A_c c),  M_Ro = p_start x F - rho e x (S_b b + S_c c).
  Loads out;
  const bool rotating = !w_WB_B.isZero(0.0);
  for (const Tube& t : tube_strips_) {
    const Eigen::Vector3d v_start = v_air_Ro_B + w_WB_B.cross(t.p_RoStart_B);
    const Eigen::Vector3d dv = w_WB_B.cross(t.axis_B);
    const Sums m = tube_sums(t, v_start, rotating ? &dv : nullptr);
    const Eigen::Vector3d F = -density_kgm3 * (m.A_b * t.b_dir_B + m.A_c * t.c_dir_B);
    out.F_B += F;
    out.M_Ro_B +=
        t.p_RoStart_B.cross(F) - density_kgm3 * (m.S_b * t.axis_x_b_B + m.S_c * t.axis_x_c_B);
  }
  return out;
}

bool BodyCrossflow::series_sums(const Tube& t, double vb0, double vc0, double dvb, double dvc,
                                Sums* out) {
  // The strip sums in closed form. About the strips' centroid, x = s - s_bar, the section
  // velocity is U + x d (U = v(s_bar)) and the strip's factor is
  //   sqrt(b^2 vc^2 + c^2 vb^2) = sqrt(Q0) sqrt(1 + 2 a x + bb x^2),
  //   Q0 = b^2 Uc^2 + c^2 Ub^2,  a = (b^2 Uc dc + c^2 Ub db)/Q0,  bb = (b^2 dc^2 + c^2 db^2)/Q0.
  // With z = sqrt(bb) x and t = -a/sqrt(bb) this is (1 - 2 t z + z^2)^(1/2), the generating
  // function of the Gegenbauer polynomials C_n^(-1/2)(t) (Abramowitz & Stegun 22.9.3), so
  //   sqrt(1 + 2 a x + bb x^2) = sum_n c_n x^n,  c_0 = 1, c_1 = a,
  //   c_n = -(2n - 3)/n a c_(n-1) - (n - 3)/n bb c_(n-2)    (A&S 22.7.3, c_n = C_n bb^(n/2)),
  // and the tube's four sums are those of the moments m_n = sum_k g_k x_k^n:
  //   A = sqrt(Q0) (U T0 + d T1),  S = s_bar A + sqrt(Q0) (U T1 + d T2),
  //   T_j = sum_n c_n m_(n+j).
  // Bound: |t| <= 1 (Cauchy-Schwarz for the form b^2 vc^2 + c^2 vb^2) and, on [-1, 1],
  // |C_n^(-1/2)| = |P_(n-2) - P_n|/(2n - 1) <= 1 (Legendre P), so after N terms each strip's
  // factor is off by at most rho^(N+1)/(1 - rho), rho = sqrt(bb) max|x|, relative to
  // sqrt(Q0) <= sqrt(Q(x))/(1 - rho): relative to the strip's load, rho^(N+1)/(1 - rho)^2.
  // The series is summed until that is below kTolerance, for rho <= kMaxRho.
  constexpr double kTolerance = 1e-15;
  constexpr double kMaxRho = 0.25;
  constexpr double kStop = kTolerance * (1.0 - kMaxRho) * (1.0 - kMaxRho);  // on rho^(N+1)
  // The recurrence's factors -(2n - 3)/n and -(n - 3)/n (n = 1 gives c_1 = a).
  static constexpr auto kRecurrence = [] {
    std::array<std::pair<double, double>, kSeriesMaxOrder + 1> f{};
    for (int n = 1; n <= kSeriesMaxOrder; ++n) {
      f[static_cast<std::size_t>(n)] = {-(2.0 * n - 3.0) / n, -(n - 3.0) / n};
    }
    return f;
  }();
  const double x0 = t.centroid_m;
  const double Ub = vb0 + x0 * dvb, Uc = vc0 + x0 * dvc;
  const double b2 = t.b_m * t.b_m, c2 = t.c_m * t.c_m;
  const double Q0 = b2 * Uc * Uc + c2 * Ub * Ub;
  if (!(Q0 > 0.0)) {
    return false;  // no cross-flow at the centroid: the strips
  }
  const double inv = 1.0 / Q0;
  const double a = (b2 * Uc * dvc + c2 * Ub * dvb) * inv;
  const double bb = (b2 * dvc * dvc + c2 * dvb * dvb) * inv;
  const double rho2 = bb * t.max_offset2_m2;
  if (!(rho2 <= kMaxRho * kMaxRho)) {
    return false;
  }
  // rho^(2(n+1)) against kStop^2: no square root for rho.
  double bound2 = rho2;
  double c_prev = 0.0, c = 1.0;
  double T0 = t.moment[0], T1 = t.moment[1], T2 = t.moment[2];
  std::size_t n = 0;
  while (bound2 > kStop * kStop) {
    if (++n > kSeriesMaxOrder) {
      return false;
    }
    const double next = kRecurrence[n].first * a * c + kRecurrence[n].second * bb * c_prev;
    c_prev = c;
    c = next;
    T0 += c * t.moment[n];
    T1 += c * t.moment[n + 1];
    T2 += c * t.moment[n + 2];
    bound2 *= rho2;
  }
  const double r = std::sqrt(Q0);
  out->A_b = r * (Ub * T0 + dvb * T1);
  out->A_c = r * (Uc * T0 + dvc * T1);
  out->S_b = x0 * out->A_b + r * (Ub * T1 + dvb * T2);
  out->S_c = x0 * out->A_c + r * (Uc * T1 + dvc * T2);
  return true;
}

BodyCrossflow::Loads BodyCrossflow::increment(const Eigen::Vector3d& v_air_Ro_B,
                                              const Eigen::Vector3d& w_WB_B,
                                              const Eigen::Vector3d& v_ref_B,
                                              double density_kgm3) const {
  // The sums of loads() for the motion (in closed form where the series converges to its
  // bound, series_sums; else strip by strip) minus those of the uniform reference flow,
  // per tube; F and M are linear in them: F = -rho (dA_b b + dA_c c),
  // M_Ro = -rho (dA_b p_start x b + dA_c p_start x c + dS_b e x b + dS_c e x c).
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  for (const Tube& t : tube_strips_) {
    // v(s) = v + w x (p_start + s e): section components by triple products.
    const double vb0 = v_air_Ro_B.dot(t.b_dir_B) + w_WB_B.dot(t.start_x_b_B);
    const double vc0 = v_air_Ro_B.dot(t.c_dir_B) + w_WB_B.dot(t.start_x_c_B);
    const double dvb = w_WB_B.dot(t.axis_x_b_B);
    const double dvc = w_WB_B.dot(t.axis_x_c_B);
    Sums m;
    if (!series_sums(t, vb0, vc0, dvb, dvc, &m)) {
      const Eigen::Vector3d v_start = v_air_Ro_B + w_WB_B.cross(t.p_RoStart_B);
      const Eigen::Vector3d dv = w_WB_B.cross(t.axis_B);
      m = tube_sums(t, v_start, &dv);
    }
    const Sums r = tube_sums(t, v_ref_B, nullptr);
    const double dA_b = m.A_b - r.A_b, dA_c = m.A_c - r.A_c;
    const double dS_b = m.S_b - r.S_b, dS_c = m.S_c - r.S_c;
    F += dA_b * t.b_dir_B + dA_c * t.c_dir_B;
    M += dA_b * t.start_x_b_B + dA_c * t.start_x_c_B + dS_b * t.axis_x_b_B + dS_c * t.axis_x_c_B;
  }
  return Loads{-density_kgm3 * F, -density_kgm3 * M};
}

BodyCrossflow BodyCrossflow::of_jumper(const body::Jumper& jumper,
                                       const body::JointVector& angles_rad,
                                       const Options& options) {
  using body::Segment;
  using body::SegmentKind;
  const body::Proportions& pr = jumper.options.proportions;
  const body::PaperSolids& d = body::kPaperSolids;
  const double H = jumper.stature_m;
  // The paper's CoM fractions fix the limb tapers (body/solids.hpp), whatever table
  // gives the inertia: the outer shape is the same body.
  const body::SegmentTable paper = body::paper_segment_table(pr);
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ey = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  using Profile = CrossflowTube::Profile;
  // A tube in the segment frame S (origin at the proximal joint).
  struct Local {
    Eigen::Vector3d start, axis, b_dir, c_dir;
    double length, b, c;
    Profile profile;
    double taper;
  };
  auto frustum = [&](SegmentKind kind, double length_fraction, double radius_fraction) {
    const double k = body::frustum_taper_for_centroid(paper[kind].com_fraction);
    return Local{Eigen::Vector3d::Zero(),
                 ex,
                 ey,
                 ez,
                 length_fraction * H,
                 radius_fraction * H,
                 radius_fraction * H,
                 Profile::kFrustum,
                 k};
  };
  auto local = [&](Segment s) -> Local {
    switch (s) {
      case Segment::kHead:
        return {Eigen::Vector3d::Zero(),
                -ex,
                ey,
                ez,
                pr.head_neck * H,
                d.head_half_width * H,
                d.head_half_depth * H,
                Profile::kEllipsoid,
                1.0};
      case Segment::kTrunk:
        return {Eigen::Vector3d::Zero(),
                -ex,
                ey,
                ez,
                pr.trunk * H,
                d.trunk_half_width * H,
                d.trunk_half_depth * H,
                Profile::kCylinder,
                1.0};
      case Segment::kRightUpperArm:
      case Segment::kLeftUpperArm:
        return frustum(SegmentKind::kUpperArm, pr.upper_arm, d.upper_arm_radius);
      case Segment::kRightForearm:
      case Segment::kLeftForearm:
        return frustum(SegmentKind::kForearm, pr.forearm, d.forearm_radius);
      case Segment::kRightHand:
      case Segment::kLeftHand:
        return {Eigen::Vector3d::Zero(),
                ex,
                ey,
                ez,
                pr.hand * H,
                0.5 * d.hand_width * H,
                0.5 * d.hand_thickness * H,
                Profile::kCylinder,
                1.0};
      case Segment::kRightThigh:
      case Segment::kLeftThigh:
        return frustum(SegmentKind::kThigh, pr.thigh, d.thigh_radius);
      case Segment::kRightShank:
      case Segment::kLeftShank:
        return frustum(SegmentKind::kShank, pr.shank, d.shank_radius);
      case Segment::kRightFoot:
      case Segment::kLeftFoot:
        // Heel-to-toe along -z of S from the heel (jumper.cpp), height along x.
        return {0.5 * pr.ankle_height * H * ex + pr.heel_behind_ankle * H * ez,
                -ez,
                ey,
                ex,
                pr.foot * H,
                0.5 * d.foot_width * H,
                0.5 * d.foot_height * H,
                Profile::kCylinder,
                1.0};
      case Segment::kRig: {
        const Eigen::Vector3d e = jumper.options.rig_size_per_stature * H;
        const Eigen::Vector3d c = jumper.options.rig_position_per_stature * H;
        return {c - 0.5 * e.x() * ex, ex, ey, ez, e.x(), 0.5 * e.y(), 0.5 * e.z(),
                Profile::kCylinder,   1.0};
      }
    }
    return {};
  };
  const auto placed = body::place_segments(jumper, angles_rad);
  std::vector<CrossflowTube> tubes;
  for (const auto& p : placed) {
    const Local l = local(p.segment);
    CrossflowTube t;
    t.name = std::string(body::name(p.segment));
    t.p_RoStart_B_m = p.p_RoJoint_B_m + p.R_BS * l.start;
    t.axis_B = p.R_BS * l.axis;
    t.section_b_B = p.R_BS * l.b_dir;
    t.section_c_B = p.R_BS * l.c_dir;
    t.length_m = l.length;
    t.b_m = l.b;
    t.c_m = l.c;
    t.profile = l.profile;
    t.taper = l.taper;
    tubes.push_back(std::move(t));
  }
  return BodyCrossflow(std::move(tubes), options);
}

Json BodyCrossflow::describe() const {
  Json elements = Json::array();
  for (const CrossflowTube& t : tubes_) {
    elements.push_back(
        Json{{"name", t.name},
             {"length_m", t.length_m},
             {"semi_axes_m", Json::array({t.b_m, t.c_m})},
             {"drag_coefficient", finite_cylinder_drag_coefficient(t.length_m / (t.b_m + t.c_m))}});
  }
  return Json{{"kind", "segment cross-flow drag"},
              {"source",
               "Allen & Perkins (NACA TR 1048, 1951) cross-flow; finite-cylinder C_D(l/d) of "
               "Hoerner, Fluid-Dynamic Drag (1965) ch. 3"},
              {"strips_per_element", options_.strips_per_element},
              {"elements", elements}};
}

}  // namespace sitfly::simulation
