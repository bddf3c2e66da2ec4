// Wall corrections of the coefficients: solid and Maskell wake blockage (closed sections)
// and lift interference (spec ../shared/spec/tunnel-campaign-format.md, "Reduction, in
// order", step 8). Each correction is kept so that it can be checked.
#pragma once

#include "campaign/campaign.hpp"
#include "common/coefficients.hpp"

namespace sitfly::reduction {

/// What the wall corrections need to know about the section and the model.
struct WallGeometry {
  campaign::TestSection section = campaign::TestSection::kClosed;
  double section_area_m2 = 1.0;  ///< C
  double volume_m3 = 0.0;
  double reference_area_m2 = 1.0;  ///< S
  campaign::Corrections corrections;
};

/// Coefficients after the wall corrections, with each correction kept (spec step 8).
struct WallCorrected {
  PerCoefficient<double> C;
  double q_corr_Pa = 0.0;
  double eps_sb = 0.0;      ///< solid blockage
  double eps_wb = 0.0;      ///< Maskell wake blockage
  double dalpha_rad = 0.0;  ///< lift-interference upwash, added to the flow angle
  double dCx_lift = 0.0;    ///< lift-interference drag increment
};

/// Spec step 8. Closed: eps_sb = K V / C^1.5, eps_wb = (theta/2) Cx_u S / C (Maskell
/// 1963, ARC R&M 3400), q_c = q (1 + eps)^2, C = C_u q / q_c; then with k = delta S / C:
/// dalpha = k Cz, dCx = k Cz^2 (Glauert; Barlow, Rae & Pope, "Low-Speed Wind Tunnel
/// Testing", 3rd ed., sec. 10.5). Open: no blockage, lift interference only.
WallCorrected correct_for_walls(const PerCoefficient<double>& C_uncorrected, double q_Pa,
                                const WallGeometry& g);

/// correct_for_walls() with the per-geometry factors (eps_sb, the Maskell factor, k)
/// worked out once: the per-sample form. correct_for_walls(C, q, g) is
/// WallCorrector(g).apply(C, q).
class WallCorrector {
 public:
  explicit WallCorrector(const WallGeometry& g);
  WallCorrected apply(const PerCoefficient<double>& C_uncorrected, double q_Pa) const;

 private:
  bool closed_;
  double eps_sb_;       ///< K V / C^1.5 (closed), 0 (open)
  double wake_factor_;  ///< (theta / 2) S / C: eps_wb = wake_factor Cx_u
  double k_;            ///< delta S / C
};

// Defined here so that the reduction's sample loop inlines it.
inline WallCorrected WallCorrector::apply(const PerCoefficient<double>& Cu, double q_Pa) const {
  WallCorrected out;
  if (closed_) {
    out.eps_sb = eps_sb_;
    out.eps_wb = wake_factor_ * Cu[Coefficient::Cx];
  }
  const double f = 1.0 + out.eps_sb + out.eps_wb;
  const double q_ratio = f * f;  // q_c / q
  const double per_ratio = 1.0 / q_ratio;
  out.q_corr_Pa = q_Pa * q_ratio;
  const double Cz = Cu[Coefficient::Cz] * per_ratio;
  out.dalpha_rad = k_ * Cz;
  out.dCx_lift = k_ * Cz * Cz;
  out.C[Coefficient::Cx] = Cu[Coefficient::Cx] * per_ratio + out.dCx_lift;
  out.C[Coefficient::Cy] = Cu[Coefficient::Cy] * per_ratio;
  out.C[Coefficient::Cz] = Cz;
  out.C[Coefficient::Cl] = Cu[Coefficient::Cl] * per_ratio;
  out.C[Coefficient::Cm] = Cu[Coefficient::Cm] * per_ratio;
  out.C[Coefficient::Cn] = Cu[Coefficient::Cn] * per_ratio;
  return out;
}

}  // namespace sitfly::reduction
