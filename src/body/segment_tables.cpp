// The two anthropometric tables (paper, de Leva 1996) and the uniform solids that give
// the paper's segments their own inertia.
#include <array>
#include <cmath>
#include <string>

#include "body/body.hpp"
#include "body/solids.hpp"

namespace sitfly::body {

double frustum_taper_for_centroid(double com_fraction) {
  // (3 - 4f) k^2 + (2 - 4f) k + (1 - 4f) = 0, the positive root (f in (0.25, 0.5]).
  const double f = com_fraction;
  const double a = 3.0 - 4.0 * f;
  const double b = 2.0 - 4.0 * f;
  const double c = 1.0 - 4.0 * f;
  return (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

Eigen::Vector3d frustum_radii_of_gyration(double length, double b1, double c1,
                                          double com_fraction) {
  const double k = frustum_taper_for_centroid(com_fraction);
  // 3-point Gauss-Legendre on u in [0, 1]: exact for polynomials of degree <= 5.
  const std::array<double, 3> nodes = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const std::array<double, 3> weights = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  const double uc = com_fraction;  // centroid, by construction of k
  double m = 0.0, ix = 0.0, iy = 0.0, iz = 0.0;
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    const double u = nodes[q];
    const double sigma = 1.0 + (k - 1.0) * u;      // linear taper of both semi-axes
    const double dm = weights[q] * sigma * sigma;  // lamina area ~ b c ~ sigma^2
    const double b = b1 * sigma;
    const double c = c1 * sigma;
    const double d2 = (u - uc) * (u - uc) * length * length;
    m += dm;
    ix += dm * (b * b + c * c) / 4.0;
    iy += dm * (c * c / 4.0 + d2);
    iz += dm * (b * b / 4.0 + d2);
  }
  return Eigen::Vector3d(std::sqrt(ix / m), std::sqrt(iy / m), std::sqrt(iz / m));
}

Eigen::Vector3d ellipsoid_radii_of_gyration(double a, double b, double c) {
  return Eigen::Vector3d(std::sqrt((b * b + c * c) / 5.0), std::sqrt((a * a + c * c) / 5.0),
                         std::sqrt((a * a + b * b) / 5.0));
}

Eigen::Vector3d elliptic_cylinder_radii_of_gyration(double length, double b, double c) {
  const double l2 = length * length / 12.0;
  return Eigen::Vector3d(std::sqrt((b * b + c * c) / 4.0), std::sqrt(l2 + c * c / 4.0),
                         std::sqrt(l2 + b * b / 4.0));
}

Eigen::Vector3d box_radii_of_gyration(double lx, double ly, double lz) {
  return Eigen::Vector3d(std::sqrt((ly * ly + lz * lz) / 12.0),
                         std::sqrt((lx * lx + lz * lz) / 12.0),
                         std::sqrt((lx * lx + ly * ly) / 12.0));
}

std::string_view name(SegmentKind k) {
  static constexpr std::array<std::string_view, kSegmentKindCount> kNames = {
      "head", "trunk", "upper_arm", "forearm", "hand", "thigh", "shank", "foot"};
  return kNames[static_cast<std::size_t>(k)];
}

std::string_view name(Segment s) {
  static constexpr std::array<std::string_view, kSegmentCount> kNames = {
      "head",         "trunk",      "right_upper_arm", "left_upper_arm", "right_forearm",
      "left_forearm", "right_hand", "left_hand",       "right_thigh",    "left_thigh",
      "right_shank",  "left_shank", "right_foot",      "left_foot",      "rig"};
  return kNames[static_cast<std::size_t>(s)];
}

std::string_view name(TableSource source) {
  return source == TableSource::kDeLeva ? "de-leva" : "paper";
}

std::optional<TableSource> table_source_from_name(std::string_view name) {
  if (name == "paper") {
    return TableSource::kPaper;
  }
  if (name == "de-leva") {
    return TableSource::kDeLeva;
  }
  return std::nullopt;
}

namespace {

SegmentParameters entry(double mass_fraction, double length_fraction, double com_fraction,
                        const Eigen::Vector3d& radii) {
  SegmentParameters p;
  p.mass_fraction = mass_fraction;
  p.length_fraction = length_fraction;
  p.com_fraction = com_fraction;
  p.radius_of_gyration_fraction = radii;
  return p;
}

}  // namespace

SegmentTable paper_segment_table(const Proportions& pr) {
  SegmentTable t;
  t.source = TableSource::kPaper;
  t.name = "paper";
  t.citation =
      "paper's segment table (mass %, CoM fractions); segment inertia from uniform solids "
      "(docs/body.md): head ellipsoid, trunk elliptic cylinder, limbs circular frusta "
      "tapered so their centroid is the table's CoM, hand and foot boxes";
  const auto& d = kPaperSolids;
  // Every reference length is the chain's (length_fraction 0); radii of gyration are
  // computed from the solid and divided by that length.
  auto frustum = [](double mass_fraction, double com_fraction, double length, double radius) {
    const Eigen::Vector3d r =
        frustum_radii_of_gyration(length, radius, radius, com_fraction) / length;
    return entry(mass_fraction, 0.0, com_fraction, r);
  };
  using K = SegmentKind;
  auto& k = t.kinds;
  k[static_cast<int>(K::kHead)] =
      entry(0.07, 0.0, 0.50,
            ellipsoid_radii_of_gyration(0.5 * pr.head_neck, d.head_half_width, d.head_half_depth) /
                pr.head_neck);
  // Trunk: an elliptic cylinder (a frustum tapered to put its centroid at 0.44 would
  // narrow the hips to 0.14 H, far below the 0.19 H hip breadth); its inertia about its
  // own centre is used about the table's CoM (0.06 L away, documented approximation).
  k[static_cast<int>(K::kTrunk)] =
      entry(0.43, 0.0, 0.44,
            elliptic_cylinder_radii_of_gyration(pr.trunk, d.trunk_half_width, d.trunk_half_depth) /
                pr.trunk);
  k[static_cast<int>(K::kUpperArm)] = frustum(0.03, 0.47, pr.upper_arm, d.upper_arm_radius);
  k[static_cast<int>(K::kForearm)] = frustum(0.02, 0.42, pr.forearm, d.forearm_radius);
  k[static_cast<int>(K::kHand)] = entry(
      0.01, 0.0, 0.47, box_radii_of_gyration(pr.hand, d.hand_width, d.hand_thickness) / pr.hand);
  k[static_cast<int>(K::kThigh)] = frustum(0.12, 0.44, pr.thigh, d.thigh_radius);
  k[static_cast<int>(K::kShank)] = frustum(0.05, 0.42, pr.shank, d.shank_radius);
  // The foot's long axis is z (pointing forward when standing), its height x.
  k[static_cast<int>(K::kFoot)] =
      entry(0.02, 0.0, 0.44, box_radii_of_gyration(d.foot_height, d.foot_width, pr.foot) / pr.foot);
  return t;
}

SegmentTable de_leva_segment_table() {
  // de Leva (1996), J. Biomech. 29(9):1223-1230, Table 4, males (stature 1741 mm, mass
  // 73.0 kg). Columns: mass %, CoM % from the proximal (cranial) endpoint, radii of
  // gyration % of the segment length: sagittal, transverse, longitudinal. We read the
  // "sagittal" radius as about the anteroposterior axis (z_B) and the "transverse" one as
  // about the mediolateral axis (y_B): the trunk, wider than deep, then has the larger
  // moment about the AP axis as it must (the paper's labels are ambiguous; the two differ
  // by < 10 %). Endpoints used (Table 4 and its alternatives):
  //   head   VERT-CERV      242.9 mm  6.94  50.02  30.3 31.5 26.1
  //   trunk  mid-shoulder (joint centres)-MIDH   43.46  43.10  38.4 35.8 19.7
  //   upper arm SJC-EJC              2.71  57.72  28.5 26.9 15.8
  //   forearm   EJC-WJC              1.62  45.74  27.6 26.5 12.1
  //   hand      WJC-MET3   86.2 mm   0.61  79.00  62.8 51.3 40.1
  //   thigh     HJC-KJC             14.16  40.95  32.9 32.9 14.9
  //   shank     KJC-LMAL             4.33  44.59  25.5 24.9 10.3
  //   foot      HEEL-TTIP 258.1 mm   1.37  44.15  25.7 24.5 12.4
  // Joint-to-joint segments (trunk, arms, legs) take the chain's length; head, hand and
  // foot keep de Leva's own length (fraction of his 1741 mm stature) because their
  // landmarks are not joints of the chain.
  SegmentTable t;
  t.source = TableSource::kDeLeva;
  t.name = "de-leva";
  t.citation =
      "de Leva P. (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. "
      "J. Biomech. 29(9):1223-1230, Table 4 (males)";
  constexpr double kStature_mm = 1741.0;
  using K = SegmentKind;
  auto& k = t.kinds;
  // radii vector = (about x_S, about y_S, about z_S) = (long, transverse, sagittal)
  k[static_cast<int>(K::kHead)] =
      entry(0.0694, 242.9 / kStature_mm, 0.5002, Eigen::Vector3d(0.261, 0.315, 0.303));
  k[static_cast<int>(K::kTrunk)] = entry(0.4346, 0.0, 0.4310, Eigen::Vector3d(0.197, 0.358, 0.384));
  k[static_cast<int>(K::kUpperArm)] =
      entry(0.0271, 0.0, 0.5772, Eigen::Vector3d(0.158, 0.269, 0.285));
  k[static_cast<int>(K::kForearm)] =
      entry(0.0162, 0.0, 0.4574, Eigen::Vector3d(0.121, 0.265, 0.276));
  k[static_cast<int>(K::kHand)] =
      entry(0.0061, 86.2 / kStature_mm, 0.7900, Eigen::Vector3d(0.401, 0.513, 0.628));
  k[static_cast<int>(K::kThigh)] = entry(0.1416, 0.0, 0.4095, Eigen::Vector3d(0.149, 0.329, 0.329));
  k[static_cast<int>(K::kShank)] = entry(0.0433, 0.0, 0.4459, Eigen::Vector3d(0.103, 0.249, 0.255));
  // Foot: long axis z_S; x_S (vertical when standing) takes the sagittal column.
  k[static_cast<int>(K::kFoot)] =
      entry(0.0137, 258.1 / kStature_mm, 0.4415, Eigen::Vector3d(0.257, 0.245, 0.124));
  return t;
}

}  // namespace sitfly::body
